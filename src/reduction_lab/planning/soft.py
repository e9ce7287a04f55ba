"""Soft skeletons: when no plan satisfies the whole skeleton plan, a plan for the longest
subsequence of its items that one satisfies, and the task's goal condition.

The CLMASP paper's planner (Section "Improve Efficiency of Answer Set Planning with
Rough Solutions") returns no plan when the skeleton P = P1; ...; Pm asks the
impossible. Here the run relaxes it in three steps, all inside the one deadline:

1. the items the precheck rules out (:func:`reduction_lab.planning.precheck.impossible_items`:
   a node id not in the scene, an action never applicable) are dropped at once;
2. if none was, the paper's search runs on the whole skeleton with half of the time
   left (:data:`STRICT_SHARE`); a plan it finds is returned as the strict run's;
3. otherwise the remaining items P_i1; ...; P_ik are searched with a choice over which
   are kept (:func:`reduction_lab.skeletons.encoding.encode_soft`): a trajectory must
   satisfy the kept items in their order, followed by the goal condition φ_goal of
   :func:`reduction_lab.planning.goal.goal_condition` in its last state, and
   ``#maximize`` prefers more kept items at each horizon
   (:func:`reduction_lab.planning.incremental.solve_optimal`). With every item dropped
   this is the -S variant's program, so the run solves whatever -S solves in the time.

Every plan is certified against the full program with the strict encoding of the kept
items followed by φ_goal; the result lists the items dropped and why.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import replace

from reduction_lab.planning import bounded, incremental, precheck
from reduction_lab.planning.goal import goal_condition
from reduction_lab.planning.program import build_control
from reduction_lab.planning.result import PlanResult
from reduction_lab.planning.search import Run
from reduction_lab.planning.status import Ended, Status
from reduction_lab.planning.variants import Variant
from reduction_lab.skeletons.encoding import SkeletonEncoding, encode, encode_soft
from reduction_lab.skeletons.language import Formula, Part, Skeleton, Spec
from reduction_lab.virtualhome import world_model
from reduction_lab.virtualhome.environment import Environment
from reduction_lab.virtualhome.instances import Instance

STRICT_SHARE = 0.5  # of the time left: the paper's search on the whole skeleton first
# kept back from the soft search for the certificates (the simulator's first run in a
# process loads its resources, about a second): this share of the time left, at most 5 s
CERTIFY_SHARE, CERTIFY_RESERVE = 0.3, 5.0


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
    """The planning run with a soft skeleton (in the planning process); the variants
    without a skeleton run as :func:`reduction_lab.planning.search.search` does."""
    run = Run(instance, tmax, certify, environment, report)
    attempt, ladder, plan_skeleton = run.prepare(chosen, variant)
    parts = plan_skeleton.flat()
    if not variant.skeleton:
        impossible = precheck.impossible(plan_skeleton, instance.initial, tmax)
        if impossible:
            return attempt.result(Status.UNSOLVABLE, reason=impossible, ended=Ended.PRECHECK)
        return run.strict(attempt, ladder, plan_skeleton, all_actions, deadline)[0]
    ruled_out = {
        found.item: str(found)
        for found in precheck.impossible_items(plan_skeleton, instance.initial)
    }
    remaining = [(i, p) for i, p in enumerate(parts, start=1) if i not in ruled_out]
    kept_parts = tuple(p for _, p in remaining)
    widenings = 0
    if not ruled_out and not precheck.too_long(plan_skeleton, tmax):
        now = time.perf_counter()
        share = now + STRICT_SHARE * max(0.0, deadline - now)
        result, attempt = run.strict(attempt, ladder, plan_skeleton, all_actions, share)
        if result.status == Status.SOLVED or time.perf_counter() >= deadline:
            return result
        widenings = attempt.widenings
        note = f"no plan with every skeleton item ({result.ended}): {result.reason}"
        attempt = replace(attempt, reasons=(*attempt.reasons, note))
    condition = goal_condition(instance)
    goal = condition.formula()
    encoding = encode_soft(kept_parts, goal)
    soft_ladder = run.ladder(
        Skeleton(kept_parts).objects() | condition.objects(), variant.reduction
    )
    attempt = replace(attempt, domain=soft_ladder[0], widenings=0, outcome=None)

    def solve(
        facts: world_model.GraphFacts,
        on_phase: Callable[[incremental.Phase], None],
        timeout: float,
    ) -> incremental.Outcome:
        control = build_control(facts.text, encoding, Skeleton(kept_parts), all_actions)
        return incremental.solve_optimal(
            control, items=len(kept_parts), t_max=tmax, timeout=timeout, on_phase=on_phase
        )

    def certificate(outcome: incremental.Outcome) -> SkeletonEncoding:
        return encode(_kept_skeleton(kept_parts, outcome.kept or frozenset(), goal))

    now = time.perf_counter()
    soft_deadline = deadline - min(CERTIFY_RESERVE, CERTIFY_SHARE * max(0.0, deadline - now))
    result, attempt = run.descend(
        attempt, soft_ladder, solve, certificate, f"0..{tmax}", soft_deadline
    )
    outcome = attempt.outcome
    dropped = dict(ruled_out)
    notes = list(result.notes)
    if result.status == Status.SOLVED and outcome is not None and outcome.kept is not None:
        for index, (item, part) in enumerate(remaining, start=1):
            if index not in outcome.kept:
                dropped[item] = _not_kept(item, part, tmax, outcome)
        kept = len(outcome.kept)
        bound = "" if outcome.optimal else "≥ "
        notes.append(
            f"soft skeleton: kept {bound}{kept} of {len(parts)} items "
            f"(over D* of {result.domain_reduced} objects, plans up to length {tmax})"
        )
    return replace(
        result,
        dropped=tuple(dropped[item] for item in sorted(dropped)),
        notes=tuple(notes),
        widenings=result.widenings + widenings,
    )


def _kept_skeleton(parts: tuple[Part, ...], kept: frozenset[int], goal: Formula) -> Skeleton:
    """The kept items, in their order, followed by the goal condition."""
    chosen = tuple(part for index, part in enumerate(parts, start=1) if index in kept)
    return Skeleton((*chosen, Spec(goal)))


def _not_kept(item: int, part: Part, tmax: int, outcome: incremental.Outcome) -> str:
    """Why an item the optimisation did not keep was dropped."""
    if outcome.optimal:
        kept = len(outcome.kept or ())
        why = (
            f"no plan with it up to T_max = {tmax} (no plan keeps more than {kept} items, "
            "and the one returned keeps others)"
        )
    else:
        why = f"not kept by the best plan found before the deadline ({outcome.reason})"
    return f"skeleton item {item} {part}: {why}"
