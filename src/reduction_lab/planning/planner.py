"""The CLMASP planner: skeleton plan + D* + incremental solving + certificates.

Section "Improve Efficiency of Answer Set Planning with Rough Solutions" of the
CLMASP paper, and the four variants of its Table "Ablation study on the skeleton
plan and loop-admissible reduction":

* ``full``  the skeleton plan's rules as the goal, grounded over D*;
* ``-S``    no skeleton: the task's goal condition, grounded over D*;
* ``-R``    the skeleton plan, grounded over all objects;
* ``-S-R``  the goal condition over all objects.

Every returned plan is certified (:mod:`reduction_lab.planning.certify`); when the
full-program certificate fails for a reduced domain, D* is widened and the plan is
searched again in the time left. A plan that fails a certificate is never returned.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from functools import cache
from typing import Any

import clingo

from reduction_lab.errors import ReductionLabError
from reduction_lab.planning import bounded, encodings, incremental, precheck, reducer
from reduction_lab.planning import certify as certificates
from reduction_lab.planning.goal import goal_condition, ground_truth_skeleton
from reduction_lab.skeletons.encoding import SkeletonEncoding, encode
from reduction_lab.skeletons.language import Skeleton
from reduction_lab.skeletons.resolution import as_skeleton, resolve_for_instance
from reduction_lab.virtualhome import world_model
from reduction_lab.virtualhome.instances import Instance
from reduction_lab.virtualhome.scripts import ScriptLine, ScriptObject

VARIANTS = ("full", "-S", "-R", "-S-R")
DEFAULT_TMAX = 40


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
    # why the run ended: "plan" (a plan is returned), "precheck" (a skeleton item can
    # never be satisfied), "tmax" (no plan up to T_max over all objects), "certificate"
    # (no plan passed the full-program certificate), "simulator" (the simulator
    # rejected the world model's plan), "deadline" (the timeout)
    ended: str = ""
    t_wall: float = 0.0  # seconds the run took, all included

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
            "ended": self.ended,
            "t_wall": round(self.t_wall, 4),
            "widenings": self.widenings,
            "notes": list(self.notes),
        }


@cache
def simulator_status() -> str | None:
    """``None`` when VirtualHome's simulator is ready, else why not (configured once)."""
    from reduction_lab.virtualhome import data, simulator

    located = data.data_dir_available()
    if located is None:
        return "no VirtualHome data directory (resource files of the simulator)"
    reason = simulator.available()
    if reason is not None:
        return reason
    simulator.configure(located.resources_dir)
    return None


def script_aliases(name: str) -> list[str]:
    """The names VirtualHome's preparation may have renamed a script class to, as
    ``vh execute`` resolves them; none when the simulator is not ready."""
    from reduction_lab.virtualhome import simulator

    return simulator.script_aliases(name) if simulator_status() is None else []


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
    candidates = (
        encodings.load("candidates") if all_actions else own + encodings.load("skeleton_candidates")
    )
    planning = encodings.load("generate") + encodings.load("enforce")
    ctl = world_model.control(facts, "#show occurs/2.\n" + candidates + planning)
    ctl.add("base", [], encoding.base)
    ctl.add("step", ["t"], encoding.step)
    ctl.add("check", ["t"], encoding.check)
    return ctl


@dataclass(frozen=True)
class Progress:
    """Where a planning run is (sent from the planning process before each phase)."""

    activity: str  # "grounding step(3)", "solving for length 3", "certifying ..."
    kind: str  # "ground" | "solve" | "other": where time since the report goes
    level: int
    domain: int  # |D*| at this level
    ground_rules: int
    t_ground: float  # grounding and solving time of the phases before this one
    t_solve: float
    widenings: int
    notes: tuple[str, ...]


def plan_instance(
    instance: Instance,
    skeleton: Sequence[ScriptLine] | Skeleton | None,
    *,
    variant: str = "full",
    tmax: int = DEFAULT_TMAX,
    timeout: float = 60.0,
    certify: bool = True,
    all_actions: bool = False,
    isolate: bool = True,
) -> PlanResult:
    """Plan one instance with one variant; ``skeleton=None`` means the ground-truth one.

    The -S variants ignore ``skeleton`` and plan for the task's goal condition.
    ``timeout`` bounds the whole run (search, widening, certificates): the run happens
    in a forked child process that is killed at the deadline (``isolate``; see
    :mod:`reduction_lab.planning.bounded`), so this returns within ``timeout`` plus
    :data:`TIMEOUT_SLACK` with status ``timeout`` when the run did not finish.
    """
    if variant not in VARIANTS:
        raise ReductionLabError(f"--variant: {variant!r} is not one of {', '.join(VARIANTS)}")
    started = time.perf_counter()
    deadline = started + timeout
    if certify:
        simulator_status()  # configured once here; the planning processes inherit it
    # script-line items name <class> (n): resolved against the instance here, so that
    # text gives the same skeleton through the API as through the CLI
    chosen = (
        None
        if skeleton is None
        else resolve_for_instance(as_skeleton(skeleton), instance, script_aliases)
    )

    def task(report: bounded.Report) -> PlanResult:
        return _plan(instance, chosen, variant, tmax, deadline, certify, all_actions, report)

    run = bounded.run_bounded(task, max(0.0, deadline - time.perf_counter()), isolate=isolate)
    wall = time.perf_counter() - started
    if isinstance(run, bounded.Finished):
        result = run.value
        if not run.isolated and isolate:
            note = "run in this process (no fork here): the deadline is checked between steps"
            result = replace(result, notes=(*result.notes, note))
        return replace(result, t_wall=wall)
    return _stopped(instance, variant, timeout, run, wall)


# How much later than its --timeout a run returns at most: the kill comes
# bounded.KILL_GRACE (0.25 s) after the deadline; reaping the child and building the
# result take milliseconds. Measured: 0.26-0.3 s (docs/planner.md).
TIMEOUT_SLACK = 1.0


def _stopped(
    instance: Instance,
    variant: str,
    timeout: float,
    run: bounded.Killed[Progress],
    wall: float,
) -> PlanResult:
    """The result of a run killed at the deadline, from its last progress report."""
    everything = len(instance.init_graph["nodes"])
    last = run.last
    if last is None:
        reason = f"stopped at the deadline ({timeout:g} s) before the search started"
        return PlanResult(
            instance.id,
            variant,
            "timeout",
            (),
            0,
            0.0,
            0.0,
            0,
            everything,
            0,
            None,
            None,
            reason,
            ended="deadline",
            t_wall=wall,
        )
    t_ground = last.t_ground + (run.since_last if last.kind == "ground" else 0.0)
    t_solve = last.t_solve + (run.since_last if last.kind == "solve" else 0.0)
    reason = (
        f"stopped at the deadline ({timeout:g} s) while {last.activity} over "
        f"{last.domain} objects (level {last.level})"
    )
    return PlanResult(
        instance.id,
        variant,
        "timeout",
        (),
        0,
        t_ground,
        t_solve,
        last.domain,
        everything,
        last.ground_rules,
        None,
        None,
        "; ".join([reason, *last.notes]),
        last.widenings,
        last.notes,
        ended="deadline",
        t_wall=wall,
    )


@dataclass(frozen=True)
class _Spent:
    """Grounding and solving time of a run so far, and the last ground program size."""

    t_ground: float = 0.0
    t_solve: float = 0.0
    rules: int = 0

    def plus(self, outcome: incremental.Outcome) -> _Spent:
        return _Spent(
            self.t_ground + outcome.t_ground, self.t_solve + outcome.t_solve, outcome.ground_rules
        )


@dataclass(frozen=True)
class _Attempt:
    """One instance, variant and level of D*, with what the levels before it left."""

    instance: str
    variant: str
    domain: reducer.ReducedDomain
    everything: int
    spent: _Spent
    widenings: int
    reasons: tuple[str, ...]

    def result(
        self,
        status: str,
        plan: tuple[str, ...] = (),
        full: bool | None = None,
        sim: bool | None = None,
        reason: str = "",
        ended: str = "",
    ) -> PlanResult:
        if status != "solved" and self.reasons:
            reason = "; ".join([reason, *self.reasons])
        return PlanResult(
            self.instance,
            self.variant,
            status,
            plan,
            len(plan),
            self.spent.t_ground,
            self.spent.t_solve,
            self.domain.size,
            self.everything,
            self.spent.rules,
            full,
            sim,
            reason,
            self.widenings,
            self.reasons,
            ended=ended,
        )

    def progress(self, activity: str, step: incremental.Phase | None = None) -> Progress:
        spent = self.spent
        if step is None:
            kind, rules, t_ground, t_solve = "other", spent.rules, spent.t_ground, spent.t_solve
        else:
            kind, rules = step.kind, step.ground_rules
            t_ground, t_solve = spent.t_ground + step.t_ground, spent.t_solve + step.t_solve
        return Progress(
            activity,
            kind,
            self.domain.level,
            self.domain.size,
            rules,
            t_ground,
            t_solve,
            self.widenings,
            self.reasons,
        )


def _ladder(
    graph: Mapping[str, Any], mentioned: frozenset[int], level: int
) -> list[reducer.ReducedDomain]:
    """The widening levels from ``level`` on, without those that add nothing."""
    ladder: list[reducer.ReducedDomain] = []
    for candidate in range(level, reducer.FULL + 1):
        domain = reducer.reduce_domain(graph, mentioned, candidate)
        if not ladder or domain.domain != ladder[-1].domain:
            ladder.append(domain)
    return ladder


def _plan(
    instance: Instance,
    chosen: Skeleton | None,
    variant: str,
    tmax: int,
    deadline: float,
    certify: bool,
    all_actions: bool,
    report: bounded.Report,
) -> PlanResult:
    """The planning run itself (in the planning process): precheck, D* ladder, search,
    certificates. ``deadline`` is a ``time.perf_counter()`` value."""
    graph = instance.init_graph
    everything = len(graph["nodes"])
    if variant in ("-S", "-S-R"):
        condition = goal_condition(instance)
        plan_skeleton = condition.skeleton()
        mentioned = condition.objects()
    else:
        plan_skeleton = ground_truth_skeleton(instance) if chosen is None else chosen
        mentioned = plan_skeleton.objects()
    encoding = encode(plan_skeleton)
    ladder = _ladder(graph, mentioned, 0 if variant in ("full", "-S") else reducer.FULL)
    attempt = _Attempt(instance.id, variant, ladder[0], everything, _Spent(), 0, ())
    report(attempt.progress("checking the skeleton"))
    impossible = precheck.impossible(plan_skeleton, graph, tmax)
    if impossible:
        return attempt.result("unsolvable", reason=impossible, ended="precheck")
    full_facts: world_model.GraphFacts | None = None
    while True:
        domain = attempt.domain
        level, last = domain.level, attempt.widenings == len(ladder) - 1
        if time.perf_counter() >= deadline:
            # never start the search, or widen, after the deadline
            what = f"widening to level {level}" if attempt.widenings else "starting the search"
            reason = f"deadline reached before {what} ({domain.size} objects)"
            return attempt.result("timeout", reason=reason, ended="deadline")
        objects = None if domain.size == everything else domain.domain
        facts = world_model.graph_facts(graph, objects)
        current = attempt
        outcome = incremental.solve(
            build_control(facts.text, encoding, plan_skeleton, all_actions),
            t_min=encoding.actions,
            t_max=tmax,
            timeout=max(0.0, deadline - time.perf_counter()),
            on_phase=lambda step, current=current: report(current.progress(step.describe(), step)),
        )
        attempt = replace(attempt, spent=attempt.spent.plus(outcome))
        if outcome.status == "unsolvable" and not last:
            # D* is admissible, not safe: a plan may need an object outside it.
            attempt = _widened(
                attempt,
                ladder,
                f"no plan over D* (level {level}, {domain.size} objects) of length "
                f"{encoding.actions}..{tmax}",
            )
            continue
        if outcome.status == "timeout":
            return attempt.result("timeout", reason=outcome.reason, ended="deadline")
        if outcome.status != "solved":
            return attempt.result(outcome.status, reason=outcome.reason, ended="tmax")
        lines = plan_lines(outcome.actions, graph)
        text = tuple(line.format() for line in lines)
        if not certify:
            return attempt.result("solved", text, ended="plan")
        if full_facts is None:
            full_facts = facts if objects is None else world_model.graph_facts(graph)
        report(attempt.progress("certifying the plan against the full program"))
        full_check = certificates.full_program(full_facts, lines, encoding)
        if not full_check.passed:
            rejected = (
                f"plan over D* (level {level}, {domain.size} objects) rejected: {full_check.reason}"
            )
            if not last:
                attempt = _widened(attempt, ladder, rejected)
                continue
            attempt = replace(attempt, reasons=(*attempt.reasons, rejected))
            return attempt.result("unsolvable", (), False, None, "no certified plan", "certificate")
        status = simulator_status()
        if status is not None:
            reason = f"simulator not checked: {status}"
            return attempt.result("solved", text, True, None, reason, ended="plan")
        report(attempt.progress("running the plan in the simulator"))
        sim_check = certificates.executes(graph, lines)
        if not sim_check.passed:
            reason = f"the world model's plan {list(text)} is rejected: {sim_check.reason}"
            return attempt.result("unsolvable", (), True, False, reason, "simulator")
        return attempt.result("solved", text, True, True, ended="plan")


def _widened(attempt: _Attempt, ladder: Sequence[reducer.ReducedDomain], why: str) -> _Attempt:
    """The attempt at the next level of the ladder, remembering why."""
    widenings = attempt.widenings + 1
    return replace(
        attempt,
        domain=ladder[widenings],
        widenings=widenings,
        reasons=(*attempt.reasons, why),
    )


def plan_variants(
    instance: Instance,
    skeleton: Sequence[ScriptLine] | Skeleton | None,
    variants: Sequence[str] = VARIANTS,
    **options: Any,
) -> list[PlanResult]:
    """The same instance under several variants (the paper's ablation)."""
    return [plan_instance(instance, skeleton, variant=v, **options) for v in variants]
