"""The CLMASP planner's entry point: :func:`plan_instance`, under a hard deadline.

Section "Improve Efficiency of Answer Set Planning with Rough Solutions" of the
CLMASP paper, and the four variants of its Table "Ablation study on the skeleton
plan and loop-admissible reduction" (:data:`~reduction_lab.planning.variants.PLANNER_VARIANTS`):

* ``full``  the skeleton plan's rules as the goal, grounded over D*;
* ``-S``    no skeleton: the task's goal condition, grounded over D*;
* ``-R``    the skeleton plan, grounded over all objects;
* ``-S-R``  the goal condition over all objects.

The run (:func:`reduction_lab.planning.search.search`) happens in a forked child
killed at the deadline (:mod:`reduction_lab.planning.bounded`); a killed run's result
is made here from its last progress report.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import replace
from functools import partial

from reduction_lab.errors import ReductionLabError
from reduction_lab.planning import bounded, search, soft
from reduction_lab.planning.result import PlanResult, Progress
from reduction_lab.planning.status import Ended, Status, Work
from reduction_lab.planning.variants import FULL, PLANNER_VARIANTS, Variant
from reduction_lab.skeletons.language import Item, Skeleton
from reduction_lab.skeletons.resolution import as_skeleton, resolve_for_instance
from reduction_lab.virtualhome.environment import Environment
from reduction_lab.virtualhome.instances import Instance
from reduction_lab.virtualhome.scripts import ScriptLine

__all__ = ["DEFAULT_TMAX", "TIMEOUT_SLACK", "PlanResult", "plan_instance", "script_aliases"]

DEFAULT_TMAX = 40

# How much later than its --timeout a run returns at most: the kill comes
# bounded.KILL_GRACE (0.25 s) after the deadline; reaping the child and building the
# result take milliseconds. Measured: 0.26-0.3 s (docs/planner.md).
TIMEOUT_SLACK = 1.0


def script_aliases(name: str, environment: Environment) -> list[str]:
    """The names VirtualHome's preparation may have renamed a script class to, as
    ``vh execute`` resolves them; none when the simulator is not ready."""
    from reduction_lab.virtualhome import simulator

    return simulator.script_aliases(name) if environment.simulator else []


def plan_instance(
    instance: Instance,
    skeleton: Skeleton | Sequence[ScriptLine] | Sequence[Item] | None,
    *,
    variant: Variant = FULL,
    environment: Environment,
    tmax: int = DEFAULT_TMAX,
    timeout: float = 60.0,
    certify: bool = True,
    all_actions: bool = False,
    isolate: bool = True,
    strict_skeleton: bool = False,
) -> PlanResult:
    """Plan one instance with one variant; ``skeleton=None`` means the ground-truth one.

    The variants without a skeleton ignore ``skeleton`` and plan for the task's goal
    condition. ``environment`` says whether the simulator's certificate can run (it
    must have been configured, as :func:`reduction_lab.virtualhome.environment.detect`
    does; the planning process inherits it). ``timeout`` bounds the whole run (search,
    widening, certificates): the run happens in a forked child process that is killed
    at the deadline (``isolate``; see :mod:`reduction_lab.planning.bounded`), so this
    returns within ``timeout`` plus :data:`TIMEOUT_SLACK` with status ``timeout`` when
    the run did not finish.

    When no plan satisfies the whole skeleton, the run plans for the longest
    subsequence of its items that one satisfies, and the task's goal condition
    (:mod:`reduction_lab.planning.soft`; ``PlanResult.dropped`` lists the rest);
    ``strict_skeleton`` keeps the paper's behaviour: no plan then.
    """
    if variant not in PLANNER_VARIANTS:
        known = ", ".join(v.name for v in PLANNER_VARIANTS)
        raise ReductionLabError(
            f"{str(variant)!r} does not run the planner (one of {known})", parameter="variant"
        )
    started = time.perf_counter()
    deadline = started + timeout
    # script-line items name <class> (n): resolved against the instance here, so that
    # text gives the same skeleton through the API as through the CLI
    chosen = (
        None
        if skeleton is None
        else resolve_for_instance(
            as_skeleton(skeleton), instance, partial(script_aliases, environment=environment)
        )
    )

    searcher = search.search if strict_skeleton else soft.search

    def task(report: bounded.Report) -> PlanResult:
        return searcher(
            instance,
            chosen,
            variant,
            tmax=tmax,
            deadline=deadline,
            certify=certify,
            all_actions=all_actions,
            environment=environment,
            report=report,
        )

    run = bounded.run_bounded(task, max(0.0, deadline - time.perf_counter()), isolate=isolate)
    wall = time.perf_counter() - started
    if isinstance(run, bounded.Finished):
        result = run.value
        if not run.isolated and isolate:
            note = "run in this process (no fork here): the deadline is checked between steps"
            result = replace(result, notes=(*result.notes, note))
        return replace(result, t_wall=wall)
    return _stopped(instance, variant, timeout, run, wall)


def _stopped(
    instance: Instance,
    variant: Variant,
    timeout: float,
    run: bounded.Killed[Progress],
    wall: float,
) -> PlanResult:
    """The result of a run killed at the deadline, from its last progress report."""
    everything = len(instance.initial.nodes)
    last = run.last
    if last is None:
        reason = f"stopped at the deadline ({timeout:g} s) before the search started"
        return PlanResult(
            instance.id,
            variant,
            Status.TIMEOUT,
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
            ended=Ended.DEADLINE,
            t_wall=wall,
        )
    t_ground = last.t_ground + (run.since_last if last.kind is Work.GROUND else 0.0)
    t_solve = last.t_solve + (run.since_last if last.kind is Work.SOLVE else 0.0)
    if last.standing is not None:
        # the run already held a certified plan (soft skeletons): it is the answer
        return replace(last.standing, t_ground=t_ground, t_solve=t_solve, t_wall=wall)
    reason = (
        f"stopped at the deadline ({timeout:g} s) while {last.activity} over "
        f"{last.domain} objects (level {last.level})"
    )
    return PlanResult(
        instance.id,
        variant,
        Status.TIMEOUT,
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
        ended=Ended.DEADLINE,
        t_wall=wall,
    )
