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
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

from reduction_lab.planning import bounded, incremental, precheck, reducer
from reduction_lab.planning import certify as certificates
from reduction_lab.planning.goal import goal_condition, ground_truth_skeleton
from reduction_lab.planning.program import build_control, plan_lines
from reduction_lab.planning.result import PlanResult, Progress
from reduction_lab.planning.status import Ended, Status, Work
from reduction_lab.planning.variants import Variant
from reduction_lab.skeletons.encoding import SkeletonEncoding, encode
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
class Attempt:
    """One instance, variant and level of D*, with what the levels before it left."""

    instance: str
    variant: Variant
    domain: reducer.ReducedDomain
    everything: int
    spent: _Spent
    widenings: int
    reasons: tuple[str, ...]
    outcome: incremental.Outcome | None = None  # the last search's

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
            kind, rules, t_ground, t_solve = Work.OTHER, spent.rules, spent.t_ground, spent.t_solve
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


Solver = Callable[
    [world_model.GraphFacts, Callable[[incremental.Phase], None], float], incremental.Outcome
]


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
    run = Run(instance, tmax, certify, environment, report)
    attempt, ladder, plan_skeleton = run.prepare(chosen, variant)
    impossible = precheck.impossible(plan_skeleton, instance.initial, tmax)
    if impossible:
        return attempt.result(Status.UNSOLVABLE, reason=impossible, ended=Ended.PRECHECK)
    return run.strict(attempt, ladder, plan_skeleton, all_actions, deadline)[0]


@dataclass(frozen=True)
class Run:
    """What every level of one planning run shares."""

    instance: Instance
    tmax: int
    certify: bool
    environment: Environment
    report: bounded.Report

    def prepare(
        self, chosen: Skeleton | None, variant: Variant
    ) -> tuple[Attempt, list[reducer.ReducedDomain], Skeleton]:
        """The first attempt, the ladder of D* and the skeleton planned for (the
        ground-truth one for ``None``; the goal condition without a skeleton)."""
        instance = self.instance
        if variant.skeleton:
            plan_skeleton = ground_truth_skeleton(instance) if chosen is None else chosen
            mentioned = plan_skeleton.objects()
        else:
            condition = goal_condition(instance)
            plan_skeleton = condition.skeleton()
            mentioned = condition.objects()
        ladder = self.ladder(mentioned, variant.reduction)
        everything = len(instance.initial.nodes)
        attempt = Attempt(instance.id, variant, ladder[0], everything, _Spent(), 0, ())
        self.report(attempt.progress("checking the skeleton"))
        return attempt, ladder, plan_skeleton

    def ladder(self, mentioned: frozenset[int], reduction: bool) -> list[reducer.ReducedDomain]:
        return _ladder(self.instance.initial, mentioned, 0 if reduction else reducer.FULL)

    def strict(
        self,
        attempt: Attempt,
        ladder: Sequence[reducer.ReducedDomain],
        plan_skeleton: Skeleton,
        all_actions: bool,
        deadline: float,
    ) -> tuple[PlanResult, Attempt]:
        """The paper's search: a plan satisfying the whole skeleton, shortest first."""
        encoding = encode(plan_skeleton)

        def solve(
            facts: world_model.GraphFacts,
            on_phase: Callable[[incremental.Phase], None],
            timeout: float,
        ) -> incremental.Outcome:
            return incremental.solve(
                build_control(facts.text, encoding, plan_skeleton, all_actions),
                t_min=encoding.actions,
                t_max=self.tmax,
                timeout=timeout,
                on_phase=on_phase,
            )

        lengths = f"{encoding.actions}..{self.tmax}"
        return self.descend(attempt, ladder, solve, lambda _: encoding, lengths, deadline)

    def descend(
        self,
        attempt: Attempt,
        ladder: Sequence[reducer.ReducedDomain],
        solve: Solver,
        certificate: Callable[[incremental.Outcome], SkeletonEncoding],
        lengths: str,
        deadline: float,
    ) -> tuple[PlanResult, Attempt]:
        """Search level after level of D* until a plan passes the certificates; the
        result and the attempt it ended in (its time spent and its notes)."""
        instance, graph = self.instance, self.instance.initial
        everything, report = attempt.everything, self.report
        full_facts: world_model.GraphFacts | None = None
        while True:
            domain = attempt.domain
            level, last = domain.level, attempt.widenings == len(ladder) - 1
            if time.perf_counter() >= deadline:
                # never start the search, or widen, after the deadline
                what = f"widening to level {level}" if attempt.widenings else "starting the search"
                reason = f"deadline reached before {what} ({domain.size} objects)"
                return attempt.result(Status.TIMEOUT, reason=reason, ended=Ended.DEADLINE), attempt
            objects = None if domain.size == everything else domain.domain
            facts = world_model.graph_facts(graph, objects)

            def on_phase(step: incremental.Phase, current: Attempt = attempt) -> None:
                report(current.progress(step.describe(), step))

            outcome = solve(facts, on_phase, max(0.0, deadline - time.perf_counter()))
            attempt = replace(attempt, spent=attempt.spent.plus(outcome), outcome=outcome)
            if outcome.status == Status.UNSOLVABLE and not last:
                # D* is admissible, not safe: a plan may need an object outside it.
                attempt = _widened(
                    attempt,
                    ladder,
                    f"no plan over D* (level {level}, {domain.size} objects) of length {lengths}",
                )
                continue
            if outcome.status == Status.TIMEOUT:
                ended = Ended.DEADLINE
                return attempt.result(Status.TIMEOUT, reason=outcome.reason, ended=ended), attempt
            if outcome.status != Status.SOLVED:
                ended = Ended.TMAX
                return attempt.result(outcome.status, reason=outcome.reason, ended=ended), attempt
            lines = plan_lines(outcome.actions, graph)
            text = tuple(line.format() for line in lines)
            if not self.certify:
                return attempt.result(Status.SOLVED, text, ended=Ended.PLAN), attempt
            if full_facts is None:
                full_facts = facts if objects is None else world_model.graph_facts(graph)
            report(attempt.progress("certifying the plan against the full program"))
            full_check = certificates.full_program(full_facts, lines, certificate(outcome))
            if not full_check.passed:
                rejected = (
                    f"plan over D* (level {level}, {domain.size} objects) rejected: "
                    f"{full_check.reason}"
                )
                if not last:
                    attempt = _widened(attempt, ladder, rejected)
                    continue
                attempt = replace(attempt, reasons=(*attempt.reasons, rejected))
                result = attempt.result(
                    Status.UNSOLVABLE, (), False, None, "no certified plan", Ended.CERTIFICATE
                )
                return result, attempt
            if not self.environment.simulator:
                reason = f"simulator not checked: {self.environment.simulator_problem}"
                result = attempt.result(Status.SOLVED, text, True, None, reason, ended=Ended.PLAN)
                return result, attempt
            report(attempt.progress("running the plan in the simulator"))
            sim_check = certificates.executes(instance.init_graph, lines)
            if not sim_check.passed:
                reason = f"the world model's plan {list(text)} is rejected: {sim_check.reason}"
                result = attempt.result(Status.UNSOLVABLE, (), True, False, reason, Ended.SIMULATOR)
                return result, attempt
            return attempt.result(Status.SOLVED, text, True, True, ended=Ended.PLAN), attempt


def _widened(attempt: Attempt, ladder: Sequence[reducer.ReducedDomain], why: str) -> Attempt:
    """The attempt at the next level of the ladder, remembering why."""
    widenings = attempt.widenings + 1
    return replace(
        attempt,
        domain=ladder[widenings],
        widenings=widenings,
        reasons=(*attempt.reasons, why),
    )
