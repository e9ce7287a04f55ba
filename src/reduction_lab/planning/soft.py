"""Soft skeletons: when no plan satisfies the whole skeleton plan, a plan for the longest
subsequence of its items that one satisfies, and the task's goal condition.

The CLMASP paper's planner (Section "Improve Efficiency of Answer Set Planning with
Rough Solutions") returns no plan when the skeleton P = P1; ...; Pm asks the
impossible. Here the run relaxes it in four steps, all inside the one deadline, each a
fallback for the next, so that it never returns less than a simpler search would:

1. the items the precheck rules out (:func:`reduction_lab.planning.precheck.impossible_items`:
   a node id not in the scene, an action never applicable) are dropped at once;
2. if none was, the paper's search on the whole skeleton with a quarter of the time
   left (:data:`STRICT_SHARE`); a plan it finds is returned as the strict run's, at the
   strict run's cost (most skeletons are satisfiable as a whole);
3. -S's own search for the goal condition φ_goal of
   :func:`reduction_lab.planning.goal.goal_condition` alone, over -S's D*, with at most
   half of the time left (:data:`FALLBACK_SHARE`): its plan (every item dropped) is
   kept to fall back on, at -S's cost;
4. then the remaining items P_i1; ...; P_ik are searched with a choice over which
   are kept (:func:`reduction_lab.skeletons.encoding.encode_soft`): a trajectory must
   satisfy the kept items in their order, followed by φ_goal in its last state, and
   ``#maximize`` prefers more kept items
   (:func:`reduction_lab.planning.incremental.solve_optimal`, anytime: after its
   first plan each horizon only looks for plans keeping more items than the best so
   far). Cut by the deadline, the best plan found is returned, its kept count printed
   as a lower bound ``≥``; with none, step 3's plan is.

Every plan is certified against the full program with the strict encoding of the kept
items followed by φ_goal; the result lists the items dropped and why.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import replace
from functools import partial

from reduction_lab.planning import bounded, incremental, precheck
from reduction_lab.planning.goal import goal_condition
from reduction_lab.planning.program import build_control
from reduction_lab.planning.result import PlanResult, Progress
from reduction_lab.planning.search import Attempt, Run
from reduction_lab.planning.status import Ended, Status
from reduction_lab.planning.variants import Variant
from reduction_lab.skeletons.encoding import SkeletonEncoding, encode, encode_soft
from reduction_lab.skeletons.language import Formula, Part, Skeleton, Spec
from reduction_lab.virtualhome import world_model
from reduction_lab.virtualhome.environment import Environment
from reduction_lab.virtualhome.instances import Instance

# of the time left: at most this share for the paper's search on the whole skeleton, then
# at most this share of what is left for the goal-only plan; the rest for the optimisation
STRICT_SHARE, FALLBACK_SHARE = 0.25, 0.5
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
    condition = goal_condition(instance)
    goal = condition.formula()
    encoding = encode_soft(kept_parts, goal)
    soft_ladder = run.ladder(
        Skeleton(kept_parts).objects() | condition.objects(), variant.reduction
    )

    def solver(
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

    def soft_deadline() -> float:
        return deadline - min(CERTIFY_RESERVE, CERTIFY_SHARE * _left(deadline))

    spent, widenings, reasons = attempt.spent, 0, attempt.reasons
    widen_strict: Attempt | None = None
    if not ruled_out and not precheck.too_long(plan_skeleton, tmax):
        # the top rung first: the paper's search on the whole skeleton over D*, which most
        # skeletons satisfy; its plan wins, at the strict run's cost. Its widenings wait
        # until the goal-only plan is held: a wider grounding cannot be cut short
        share = _share_of_left(deadline, STRICT_SHARE)
        result, strict_attempt = run.strict(attempt, ladder[:1], plan_skeleton, all_actions, share)
        if result.status == Status.SOLVED:
            return result
        spent = strict_attempt.spent
        why = f"no plan with every skeleton item over D* ({result.ended}): {result.reason}"
        reasons = (*reasons, why)
        if result.status == Status.UNSOLVABLE and len(ladder) > 1:
            widen_strict = replace(
                strict_attempt, domain=ladder[1], widenings=1, reasons=reasons, outcome=None
            )
    # the bottom rung: -S's search for the goal alone, over -S's D*, at -S's cost (the
    # soft program over the items' objects can ground a far larger program)
    goal_ladder = run.ladder(condition.objects(), variant.reduction)
    goal_only = replace(attempt, domain=goal_ladder[0], widenings=0, outcome=None, spent=spent)
    cheap = min(soft_deadline(), _share_of_left(deadline, FALLBACK_SHARE))
    fallback = run.strict(goal_only, goal_ladder, condition.skeleton(), all_actions, cheap)
    spent = fallback[1].spent
    if not kept_parts:
        return _finish(_standing(fallback, fallback[1], ""), remaining, ruled_out, tmax, len(parts))
    if fallback[0].status == Status.SOLVED:
        if time.perf_counter() >= deadline:
            standing = _standing(fallback, fallback[1], "no time left to keep more items")
            return _finish(standing, remaining, ruled_out, tmax, len(parts), widenings)
        # a kill at the deadline (grounding cannot be interrupted) returns this plan
        why = "stopped at the deadline while looking for plans keeping more items"
        standing = _standing(fallback, fallback[1], why)
        held = _finish(standing, remaining, ruled_out, tmax, len(parts), widenings)
        run = replace(run, report=partial(_holding, report, held))
    if widen_strict is not None:
        # the whole skeleton over the wider levels of D* (admissible, not safe)
        share = _share_of_left(deadline, STRICT_SHARE)
        widened = replace(widen_strict, spent=spent)
        result, strict_attempt = run.strict(widened, ladder, plan_skeleton, all_actions, share)
        if result.status == Status.SOLVED:
            return result
        spent, widenings = strict_attempt.spent, strict_attempt.widenings
        why = f"no plan with every skeleton item ({result.ended}): {result.reason}"
        reasons = (*attempt.reasons, why)
    soft = replace(
        attempt,
        domain=soft_ladder[0],
        widenings=0,
        outcome=None,
        spent=spent,
        reasons=reasons,
    )
    # the last rung: the kept-items optimisation
    chosen_run = run.descend(soft, soft_ladder, solver, certificate, f"0..{tmax}", soft_deadline())
    if chosen_run[0].status != Status.SOLVED and fallback[0].status == Status.SOLVED:
        # the goal-only plan stands when the optimisation found nothing in its time
        why = f"no plan keeping more items: {chosen_run[0].reason}"
        standing = _standing(fallback, chosen_run[1], why)
        return _finish(standing, remaining, ruled_out, tmax, len(parts), widenings)
    return _finish(chosen_run, remaining, ruled_out, tmax, len(parts), widenings)


def _left(deadline: float) -> float:
    """The seconds left before ``deadline`` (a ``time.perf_counter()`` value), at least 0."""
    return max(0.0, deadline - time.perf_counter())


def _share_of_left(deadline: float, share: float) -> float:
    """The deadline of a rung given ``share`` of the time left before ``deadline``."""
    return time.perf_counter() + share * _left(deadline)


def _holding(report: bounded.Report, held: PlanResult, progress: Progress) -> None:
    """Report ``progress`` with the plan the run holds."""
    report(replace(progress, standing=held))


def _standing(
    fallback: tuple[PlanResult, Attempt], last: Attempt, why: str
) -> tuple[PlanResult, Attempt]:
    """The goal-only plan as the run's answer (every item dropped), with the time every
    rung took."""
    result, attempt = fallback
    spent = last.spent
    notes = (*result.notes, why) if why else result.notes
    kept = replace(result, t_ground=spent.t_ground, t_solve=spent.t_solve, notes=notes)
    if attempt.outcome is not None:
        reason = why or "the goal-only search"
        outcome = replace(attempt.outcome, kept=frozenset(), optimal=False, reason=reason)
        attempt = replace(attempt, outcome=outcome)
    return kept, attempt


def _finish(
    ran: tuple[PlanResult, Attempt],
    remaining: list[tuple[int, Part]],
    ruled_out: dict[int, str],
    tmax: int,
    items: int,
    widenings: int = 0,
) -> PlanResult:
    """The soft run's result: the dropped items and why, and how many were kept."""
    result, attempt = ran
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
            f"soft skeleton: kept {bound}{kept} of {items} items "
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
