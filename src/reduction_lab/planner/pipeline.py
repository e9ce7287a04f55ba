"""The CLMASP planner: skeleton plan + D* + incremental solving + certificates.

Section "Improve Efficiency of Answer Set Planning with Rough Solutions" of the
CLMASP paper, and the four variants of its Table "Ablation study on the skeleton
plan and loop-admissible reduction":

* ``full``  the skeleton plan's rules as the goal, grounded over D*;
* ``-S``    no skeleton: the task's goal condition, grounded over D*;
* ``-R``    the skeleton plan, grounded over all objects;
* ``-S-R``  the goal condition over all objects.

Every returned plan is certified (:mod:`reduction_lab.planner.certify`); when the
full-program certificate fails for a reduced domain, D* is widened and the plan is
searched again in the time left. A plan that fails a certificate is never returned.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from importlib import resources
from typing import Any

import clingo

from reduction_lab.errors import ReductionLabError
from reduction_lab.planner import certify as certificates
from reduction_lab.planner import incremental, reducer, world_model
from reduction_lab.planner.goal import goal_condition
from reduction_lab.planner.instances import Instance
from reduction_lab.planner.scripts import ScriptLine, ScriptObject
from reduction_lab.planner.skeleton import Skeleton, as_skeleton, ground_truth_skeleton
from reduction_lab.planner.skeleton_encoding import SkeletonEncoding, encode

VARIANTS = ("full", "-S", "-R", "-S-R")
DEFAULT_TMAX = 40
_PLANNING = ("domain", "step", "generate", "enforce")


@cache
def _own_encoding(name: str) -> str:
    return (
        resources.files("reduction_lab.planner")
        .joinpath(f"encodings/{name}.lp")
        .read_text(encoding="utf-8")
    )


@dataclass(frozen=True)
class PlanResult:
    """The outcome of planning one instance with one variant (the issue's JSON shape)."""

    instance: str
    variant: str
    status: str  # "solved" | "unsolvable" | "timeout"
    plan: tuple[str, ...]
    length: int
    t_ground: float
    t_solve: float
    domain_reduced: int
    domain_full: int
    ground_rules: int
    certified_full_program: bool | None
    certified_simulator: bool | None
    reason: str
    widenings: int = 0
    notes: tuple[str, ...] = ()  # plans over D* that a certificate rejected, and why

    @property
    def t_asp(self) -> float:
        return self.t_ground + self.t_solve

    def to_json(self) -> dict[str, Any]:
        return {
            "instance": self.instance,
            "variant": self.variant,
            "status": self.status,
            "plan": list(self.plan),
            "length": self.length,
            "t_asp": {
                "ground": round(self.t_ground, 4),
                "solve": round(self.t_solve, 4),
                "total": round(self.t_asp, 4),
            },
            "domain_size": {"reduced": self.domain_reduced, "full": self.domain_full},
            "ground_rules": self.ground_rules,
            "certified": {
                "full_program": self.certified_full_program,
                "simulator": self.certified_simulator,
            },
            "reason": self.reason,
            "widenings": self.widenings,
            "notes": list(self.notes),
        }


@cache
def simulator_status() -> str | None:
    """``None`` when VirtualHome's simulator is ready, else why not (configured once)."""
    from reduction_lab.planner import data, simulator

    located = data.data_dir_available()
    if located is None:
        return "no VirtualHome data directory (resource files of the simulator)"
    reason = simulator.available()
    if reason is not None:
        return reason
    simulator.configure(located.resources_dir)
    return None


def plan_lines(
    actions: Sequence[clingo.Symbol], graph: Mapping[str, Any]
) -> tuple[ScriptLine, ...]:
    """Action terms ``putin(27,41)`` as script lines ``[PUTIN] <cup> (27) <sink> (41)``."""
    classes = {int(n["id"]): str(n.get("class_name", "")) for n in graph["nodes"]}
    lines = []
    for action in actions:
        objects = tuple(
            ScriptObject(classes[a.number], a.number, a.number) for a in action.arguments
        )
        lines.append(ScriptLine(action.name.upper(), objects))
    return tuple(lines)


def build_control(
    facts: str, encoding: SkeletonEncoding, skeleton: Skeleton, all_actions: bool = False
) -> clingo.Control:
    """The planning program Π* (world model + skeleton rules) for ``incremental.solve``.

    The actions considered are those of ``skeleton_candidates.lp`` plus the skeleton's
    own action terms, or (``all_actions``) every action of ``candidates.lp``.
    """
    own = "".join(f"candidate({a.term()}).\n" for a in skeleton.actions())
    if all_actions:
        ctl = world_model.control(facts, "#show occurs/2.\n", encodings=("candidates", *_PLANNING))
    else:
        ctl = world_model.control(facts, "#show occurs/2.\n" + own, encodings=_PLANNING)
        ctl.add("base", [], _own_encoding("skeleton_candidates"))
    ctl.add("base", [], encoding.base)
    ctl.add("step", ["t"], encoding.step)
    ctl.add("check", ["t"], encoding.check)
    return ctl


def _check_objects(skeleton: Skeleton, graph: Mapping[str, Any]) -> str:
    ids = {int(n["id"]) for n in graph["nodes"]}
    missing = sorted(skeleton.objects() - ids)
    return f"the skeleton names node ids not in the graph: {missing}" if missing else ""


def plan_instance(
    instance: Instance,
    skeleton: Sequence[ScriptLine] | Skeleton | None,
    *,
    variant: str = "full",
    tmax: int = DEFAULT_TMAX,
    timeout: float = 60.0,
    certify: bool = True,
    all_actions: bool = False,
) -> PlanResult:
    """Plan one instance with one variant; ``skeleton=None`` means the ground-truth one.

    The -S variants ignore ``skeleton`` and plan for the task's goal condition.
    """
    if variant not in VARIANTS:
        raise ReductionLabError(f"--variant: {variant!r} is not one of {', '.join(VARIANTS)}")
    started = time.perf_counter()
    graph = instance.init_graph
    condition = goal_condition(instance)
    if variant in ("-S", "-S-R"):
        plan_skeleton = condition.skeleton()
        mentioned = condition.objects()
    else:
        plan_skeleton = (
            ground_truth_skeleton(instance) if skeleton is None else as_skeleton(skeleton)
        )
        mentioned = plan_skeleton.objects()
    encoding = encode(plan_skeleton)
    everything = len(graph["nodes"])
    bad = _check_objects(plan_skeleton, graph)
    if bad:
        return PlanResult(
            instance.id, variant, "unsolvable", (), 0, 0.0, 0.0, 0, everything, 0, None, None, bad
        )
    level = 0 if variant in ("full", "-S") else reducer.FULL
    t_ground = t_solve = 0.0
    reasons: list[str] = []
    widenings = 0
    full_facts: world_model.GraphFacts | None = None
    # The widening levels to try, without those that add nothing to the one before.
    ladder: list[reducer.ReducedDomain] = []
    for candidate in range(level, reducer.FULL + 1):
        domain = reducer.reduce_domain(graph, mentioned, candidate)
        if not ladder or domain.domain != ladder[-1].domain:
            ladder.append(domain)
    while True:
        domain = ladder[widenings]
        level = domain.level
        last = widenings == len(ladder) - 1
        objects = None if domain.size == everything else domain.domain
        facts = world_model.graph_facts(graph, objects)
        remaining = timeout - (time.perf_counter() - started)
        outcome = incremental.solve(
            build_control(facts.text, encoding, plan_skeleton, all_actions),
            t_min=encoding.actions,
            t_max=tmax,
            timeout=max(0.0, remaining),
        )
        t_ground += outcome.t_ground
        t_solve += outcome.t_solve

        def result(
            status: str,
            plan: tuple[str, ...] = (),
            full: bool | None = None,
            sim: bool | None = None,
            reason: str = "",
            *,
            outcome: incremental.Outcome = outcome,
            domain: reducer.ReducedDomain = domain,
            times: tuple[float, float] = (t_ground, t_solve),
            widened: int = widenings,
        ) -> PlanResult:
            return PlanResult(
                instance.id,
                variant,
                status,
                plan,
                len(plan),
                times[0],
                times[1],
                domain.size,
                everything,
                outcome.ground_rules,
                full,
                sim,
                reason if status == "solved" or not reasons else "; ".join([reason, *reasons]),
                widened,
                tuple(reasons),
            )

        if outcome.status == "unsolvable" and not last:
            # D* is admissible, not safe: a plan may need an object outside it.
            reasons.append(
                f"no plan over D* (level {level}, {domain.size} objects) of length "
                f"{encoding.actions}..{tmax}"
            )
            widenings += 1
            continue
        if outcome.status != "solved":
            return result(outcome.status, reason=outcome.reason)
        lines = plan_lines(outcome.actions, graph)
        text = tuple(line.format() for line in lines)
        if not certify:
            return result("solved", text)
        if full_facts is None:
            full_facts = facts if objects is None else world_model.graph_facts(graph)
        full_check = certificates.full_program(full_facts, lines, encoding)
        if not full_check.passed:
            reasons.append(
                f"plan over D* (level {level}, {domain.size} objects) rejected: {full_check.reason}"
            )
            if not last:
                widenings += 1
                continue
            return result("unsolvable", (), False, None, "no certified plan")
        status = simulator_status()
        if status is not None:
            return result("solved", text, True, None, f"simulator not checked: {status}")
        sim_check = certificates.executes(graph, lines)
        if not sim_check.passed:
            return result(
                "unsolvable",
                (),
                True,
                False,
                f"the world model's plan {list(text)} is rejected: {sim_check.reason}",
            )
        return result("solved", text, True, True)


def plan_variants(
    instance: Instance,
    skeleton: Sequence[ScriptLine] | Skeleton | None,
    variants: Sequence[str] = VARIANTS,
    **options: Any,
) -> list[PlanResult]:
    """The same instance under several variants (the paper's ablation)."""
    return [plan_instance(instance, skeleton, variant=v, **options) for v in variants]
