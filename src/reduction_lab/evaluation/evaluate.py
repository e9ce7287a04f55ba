"""One (instance, variant) pair evaluated into a row: the skeleton source, SGR, the
planner, and VirtualHome's simulator executing the plan (R_exec, GCR).

Plans are VirtualHome script lines with node ids, executed by VirtualHome's
evolving-graph simulator from the initial graph; GCR compares the graph it leaves
(after the last executed line) with the goal graph.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from reduction_lab.evaluation import metrics
from reduction_lab.evaluation.config import EvalConfig, embedding_backend, skeleton_source
from reduction_lab.evaluation.rows import EvalRow
from reduction_lab.planning.status import Status
from reduction_lab.planning.variants import Variant, planner_variant_of
from reduction_lab.skeletons import sgr
from reduction_lab.skeletons import sources as ss
from reduction_lab.virtualhome.environment import Environment
from reduction_lab.virtualhome.instances import Instance
from reduction_lab.virtualhome.scripts import ScriptLine, parse_script


@dataclass(frozen=True)
class Execution:
    """The simulator's verdict on a plan and the GCR of the graph it leaves."""

    executable: bool | None
    executed_fraction: float | None
    gcr: float | None
    message: str


def execute(instance: Instance, lines: Sequence[ScriptLine], environment: Environment) -> Execution:
    """Run a node-id plan in VirtualHome's simulator from the initial graph; GCR of the
    graph after the last executed line (no plan: the initial graph)."""
    from reduction_lab.virtualhome import simulator

    if not lines:  # needs no simulator
        value = metrics.gcr(instance.initial, instance.initial, instance.final)
        return Execution(False, 0.0, value, "no plan")
    if environment.simulator_problem is not None:
        return Execution(None, None, None, f"no simulator: {environment.simulator_problem}")
    simulator.configure(environment.require_data().resources_dir)  # once per process
    outcome = simulator.execute([line.format() for line in lines], instance.init_graph)
    achieved = outcome.final_graph or instance.initial
    value = metrics.gcr(instance.initial, achieved, instance.final)
    fraction = metrics.executed_fraction(len(lines), outcome.failed_line, outcome.executable)
    return Execution(outcome.executable, fraction, value, outcome.message)


_sources: dict[EvalConfig, ss.SkeletonSource] = {}


def forget_sources() -> None:
    """Drop the sources made so far: a source reads its file when made, so a new run
    sees the file as it is now."""
    _sources.clear()


def evaluate(
    instance: Instance, chosen: Variant, config: EvalConfig, pool: Sequence[Instance] = ()
) -> EvalRow:
    """One row of ``results.jsonl`` (without its instance digest)."""
    from reduction_lab.planning import planner as pipeline

    if config not in _sources:
        _sources[config] = skeleton_source(config, pool)
    initial = _sources[config].initial_plan(instance) if chosen.skeleton else None
    if initial is None:
        grounded = None
    elif chosen.sgr:
        grounded = sgr.ground(initial, instance.initial, embedding_backend(config))
    else:
        grounded = sgr.ground_unrefined(initial, instance.initial)
    lines: tuple[ScriptLine, ...]
    domain = None
    dropped: tuple[str, ...] | None = None
    if not chosen.asp:  # the skeleton is the plan
        assert grounded is not None
        lines = tuple(grounded.lines)
        status, plan, t_asp, reason = Status.NO_ASP, tuple(grounded.script()), None, ""
        length = len(lines)
    elif grounded is not None and not grounded.lines and config.strict_skeleton:
        lines, status, plan, t_asp, length = (), Status.UNSOLVABLE, (), 0.0, 0
        reason = "no step of the skeleton could be grounded"
    else:
        planner_variant = chosen.planner_variant
        if grounded is not None and not grounded.lines:
            # A soft skeleton with every step dropped: what is left is the goal condition.
            planner_variant = planner_variant_of(skeleton=False, reduction=chosen.reduction)
        result = pipeline.plan_instance(
            instance,
            grounded.lines if grounded is not None else None,
            variant=planner_variant,
            environment=config.environment,
            tmax=config.tmax,
            timeout=config.timeout,
            certify=config.certify,
            strict_skeleton=config.strict_skeleton,
        )
        lines = tuple(parse_script("\n".join(result.plan)))
        status, plan, t_asp = Status(result.status), tuple(result.plan), round(result.t_asp, 4)
        length, reason, domain = result.length, result.reason, result.domain_reduced
        dropped = result.dropped if chosen.skeleton else None
        if grounded is not None and not grounded.lines and initial is not None:
            dropped = tuple(
                f"skeleton step {number} {step.format()}: could not be grounded in the scene"
                for number, step in enumerate(initial.steps, start=1)
            )
    outcome = execute(instance, lines, config.environment)
    return EvalRow(
        instance.id,
        chosen,
        status,
        plan,
        t_asp,
        length,
        reason,
        initial_plan=None if initial is None else tuple(s.format() for s in initial.steps),
        skeleton=None if grounded is None else tuple(grounded.script()),
        sgr_backend=None if grounded is None else grounded.backend,
        corrections=None if grounded is None else len(grounded.corrections),
        regrounded=None if grounded is None else tuple(map(str, grounded.regroundings)),
        domain=domain,
        executable=outcome.executable,
        executed_fraction=outcome.executed_fraction,
        gcr=outcome.gcr,
        message=outcome.message[:300],
        dropped=dropped,
    )
