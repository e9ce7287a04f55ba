"""The planning run itself, inside the bounded child: precheck, the ladder of D*,
incremental solving and the certificates.

CLMASP grounds the planning program Π* over the loop-admissible reduction D* of its
domain (paper, Section "Application to Answer Set Planning", Property 2) and solves it
shortest plan first (Algorithm 1, :mod:`reduction_lab.planning.incremental`). D* is
admissible, not safe: a plan may need an object outside it. So when no plan exists
over D*, or the plan found over D* fails the full-program certificate
(:mod:`reduction_lab.planning.certify`), D* is widened one level of the ladder
(:mod:`reduction_lab.planning.reducer`) and the plan is searched again in the time
left. A plan that fails a certificate is never returned.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, replace

from reduction_lab.planning import bounded, incremental, precheck, reducer
from reduction_lab.planning import certify as certificates
from reduction_lab.planning.goal import goal_condition, ground_truth_skeleton
from reduction_lab.planning.program import build_control, plan_lines
from reduction_lab.planning.result import PlanResult, Progress
from reduction_lab.planning.status import Ended, Status
from reduction_lab.planning.variants import Variant
from reduction_lab.skeletons.encoding import encode
from reduction_lab.skeletons.language import Skeleton
from reduction_lab.virtualhome import world_model
from reduction_lab.virtualhome.environment import Environment
from reduction_lab.virtualhome.instances import Instance
from reduction_lab.virtualhome.scene import SceneGraph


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
    variant: Variant
    domain: reducer.ReducedDomain
    everything: int
    spent: _Spent
    widenings: int
    reasons: tuple[str, ...]

    def result(
        self,
        status: Status,
        plan: tuple[str, ...] = (),
        full: bool | None = None,
        sim: bool | None = None,
        reason: str = "",
        ended: Ended = Ended.NONE,
    ) -> PlanResult:
        if status != Status.SOLVED and self.reasons:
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
    graph: SceneGraph, mentioned: frozenset[int], level: int
) -> list[reducer.ReducedDomain]:
    """The widening levels from ``level`` on, without those that add nothing."""
    ladder: list[reducer.ReducedDomain] = []
    for candidate in range(level, reducer.FULL + 1):
        domain = reducer.reduce_domain(graph, mentioned, candidate)
        if not ladder or domain.domain != ladder[-1].domain:
            ladder.append(domain)
    return ladder


def search(
    instance: Instance,
    chosen: Skeleton | None,
    variant: Variant,
    *,
    tmax: int,
    deadline: float,
    certify: bool,
    all_actions: bool,
    environment: Environment,
    report: bounded.Report,
) -> PlanResult:
    """The planning run (in the planning process): precheck, D* ladder, search,
    certificates. ``deadline`` is a ``time.perf_counter()`` value; the simulator's
    certificate runs only when ``environment.simulator``."""
    graph = instance.initial
    everything = len(graph.nodes)
    if variant.skeleton:
        plan_skeleton = ground_truth_skeleton(instance) if chosen is None else chosen
        mentioned = plan_skeleton.objects()
    else:
        condition = goal_condition(instance)
        plan_skeleton = condition.skeleton()
        mentioned = condition.objects()
    encoding = encode(plan_skeleton)
    ladder = _ladder(graph, mentioned, 0 if variant.reduction else reducer.FULL)
    attempt = _Attempt(instance.id, variant, ladder[0], everything, _Spent(), 0, ())
    report(attempt.progress("checking the skeleton"))
    impossible = precheck.impossible(plan_skeleton, graph, tmax)
    if impossible:
        return attempt.result(Status.UNSOLVABLE, reason=impossible, ended=Ended.PRECHECK)
    full_facts: world_model.GraphFacts | None = None
    while True:
        domain = attempt.domain
        level, last = domain.level, attempt.widenings == len(ladder) - 1
        if time.perf_counter() >= deadline:
            # never start the search, or widen, after the deadline
            what = f"widening to level {level}" if attempt.widenings else "starting the search"
            reason = f"deadline reached before {what} ({domain.size} objects)"
            return attempt.result(Status.TIMEOUT, reason=reason, ended=Ended.DEADLINE)
        objects = None if domain.size == everything else domain.domain
        facts = world_model.graph_facts(graph, objects)

        def on_phase(step: incremental.Phase, current: _Attempt = attempt) -> None:
            report(current.progress(step.describe(), step))

        outcome = incremental.solve(
            build_control(facts.text, encoding, plan_skeleton, all_actions),
            t_min=encoding.actions,
            t_max=tmax,
            timeout=max(0.0, deadline - time.perf_counter()),
            on_phase=on_phase,
        )
        attempt = replace(attempt, spent=attempt.spent.plus(outcome))
        if outcome.status == Status.UNSOLVABLE and not last:
            # D* is admissible, not safe: a plan may need an object outside it.
            attempt = _widened(
                attempt,
                ladder,
                f"no plan over D* (level {level}, {domain.size} objects) of length "
                f"{encoding.actions}..{tmax}",
            )
            continue
        if outcome.status == Status.TIMEOUT:
            return attempt.result(Status.TIMEOUT, reason=outcome.reason, ended=Ended.DEADLINE)
        if outcome.status != Status.SOLVED:
            return attempt.result(outcome.status, reason=outcome.reason, ended=Ended.TMAX)
        lines = plan_lines(outcome.actions, graph)
        text = tuple(line.format() for line in lines)
        if not certify:
            return attempt.result(Status.SOLVED, text, ended=Ended.PLAN)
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
            return attempt.result(
                Status.UNSOLVABLE, (), False, None, "no certified plan", Ended.CERTIFICATE
            )
        if not environment.simulator:
            reason = f"simulator not checked: {environment.simulator_problem}"
            return attempt.result(Status.SOLVED, text, True, None, reason, ended=Ended.PLAN)
        report(attempt.progress("running the plan in the simulator"))
        sim_check = certificates.executes(instance.init_graph, lines)
        if not sim_check.passed:
            reason = f"the world model's plan {list(text)} is rejected: {sim_check.reason}"
            return attempt.result(Status.UNSOLVABLE, (), True, False, reason, Ended.SIMULATOR)
        return attempt.result(Status.SOLVED, text, True, True, ended=Ended.PLAN)


def _widened(attempt: _Attempt, ladder: Sequence[reducer.ReducedDomain], why: str) -> _Attempt:
    """The attempt at the next level of the ladder, remembering why."""
    widenings = attempt.widenings + 1
    return replace(
        attempt,
        domain=ladder[widenings],
        widenings=widenings,
        reasons=(*attempt.reasons, why),
    )
