"""``reduction-lab plan``: the CLMASP planner on a VirtualHome task instance."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING

import click

from reduction_lab.cli.group import main_group
from reduction_lab.cli.options import (
    SKELETON,
    Format,
    SkeletonSource,
    count,
    data_dir_option,
    examples,
    format_option,
    timeout_option,
)
from reduction_lab.errors import ReductionLabError

if TYPE_CHECKING:
    from reduction_lab.planning.result import PlanResult
    from reduction_lab.skeletons.language import Skeleton
    from reduction_lab.virtualhome.environment import Environment
    from reduction_lab.virtualhome.instances import Instance


def _read_skeleton(
    source: SkeletonSource, instance: Instance, environment: Environment
) -> Skeleton:
    """``--skeleton`` (read by :data:`SKELETON`: a file, or text) resolved against the instance.

    Items are separated by ``;`` or by lines, in any mixture of the forms (action terms
    ``find(2)``, script lines ``[FIND] <cup> (5)``, fluents, subtasks, or JSON). The
    ``<class> (n)`` objects of script lines are resolved against the instance (node ids
    or the program's instance numbers); action terms name node ids. Errors name the
    file, or ``--skeleton`` for text, with line and column; a skeleton without items
    (blank, only ``;`` or comments, ``[]``) is an error whatever its form.
    """
    from functools import partial

    from reduction_lab.planning import planner as pipeline
    from reduction_lab.skeletons.parsing import parse_skeleton, require_items
    from reduction_lab.skeletons.resolution import resolve_for_instance

    parsed = require_items(parse_skeleton(source.text, source.filename), source.filename)
    aliases = partial(pipeline.script_aliases, environment=environment)
    return resolve_for_instance(parsed, instance, aliases)


def _text(result: PlanResult) -> str:
    def mark(value: bool | None) -> str:
        return "not checked" if value is None else ("yes" if value else "NO")

    lines = [f"instance {result.instance}  variant {result.variant}  status {result.status}"]
    if result.plan:
        lines.append(f"plan ({result.length} steps):")
        lines += [f"  {line}" for line in result.plan]
    lines.append(
        f"T_ASP {result.t_asp:.3f} s (ground {result.t_ground:.3f} s, solve {result.t_solve:.3f} s)"
    )
    lines.append(
        f"|D*| {result.domain_reduced} of {result.domain_full} objects; "
        f"ground rules {result.ground_rules}"
    )
    lines.append(
        f"certified: full program {mark(result.certified_full_program)}, "
        f"simulator {mark(result.certified_simulator)}"
    )
    if result.dropped:
        lines.append(f"dropped skeleton items ({len(result.dropped)}):")
        lines += [f"  {item}" for item in result.dropped]
    lines.append(f"ended: {result.ended} after {result.t_wall:.3f} s")
    if result.reason:
        lines.append(f"reason: {result.reason}")
    return "\n".join(lines)


@main_group.command(
    "plan",
    epilog=examples(
        "plan --demo",
        "plan --instances inst.jsonl.gz --instance 'ID@scene1'",
        "plan --instances inst.jsonl.gz --instance 'ID@scene1' "
        "--skeleton 'find(2); wash(2)' --format json",
    ),
)
@click.option("--instance", "instance_id", default=None, help="Instance id.")
@click.option(
    "--instances",
    "instances_file",
    default=None,
    type=click.Path(dir_okay=False, path_type=Path),
    help="Instances file (from `reduction-lab vh instances`).",
)
@click.option(
    "--skeleton",
    "skeleton_value",
    type=SKELETON,
    default=None,
    help="Skeleton plan: a file or text, items joined by ';' or newlines "
    "(`find(2); wash(2)`, `[WALK] <kitchen> (11); [FIND] <cup> (5)`, JSON); "
    "default: the ground-truth skeleton of the instance.",
)
@click.option("--no-skeleton", is_flag=True, help="Plan for the task's goal condition (-S).")
@click.option("--no-reduction", is_flag=True, help="Ground over all objects (-R).")
@click.option(
    "--all-actions",
    is_flag=True,
    help="Consider every action of the world model, not only the state-changing "
    "ones and the skeleton's.",
)
@click.option(
    "--tmax",
    type=count(0),
    default=None,
    help="Longest plan to look for (default 40).",
)
@timeout_option(
    "Seconds for the whole run (search, widening, certificates); stopped at the "
    "deadline, it returns within about 1 s of it with status timeout",
    default=60.0,
)
@click.option("--no-certify", is_flag=True, help="Skip the certificates.")
@click.option(
    "--strict-skeleton",
    is_flag=True,
    help="The paper's planner: no plan when none satisfies the whole skeleton "
    "(default: drop the items no plan satisfies, listed as dropped).",
)
@format_option(Format.TEXT, Format.JSON)
@data_dir_option("for the simulator's resource files")
@click.option(
    "--demo",
    is_flag=True,
    help="Plan the paper's wash example and a built-in home (no data needed); "
    "with --format json, the demo's plans and results as one JSON object.",
)
def plan_command(
    instance_id: str | None,
    instances_file: Path | None,
    skeleton_value: SkeletonSource | None,
    no_skeleton: bool,
    no_reduction: bool,
    all_actions: bool,
    tmax: int | None,
    timeout: float,
    no_certify: bool,
    strict_skeleton: bool,
    output_format: Format,
    data_dir: str | None,
    demo: bool,
) -> None:
    """Plan a task with CLMASP: skeleton plan, D*, clingo multi-shot, certificates."""
    from reduction_lab.planning import examples as home
    from reduction_lab.planning import planner as pipeline
    from reduction_lab.planning.status import Status
    from reduction_lab.planning.variants import planner_variant_of
    from reduction_lab.virtualhome import environment, instances

    # a bad --data-dir is an error, not "not checked"
    located = environment.detect(data_dir)

    if demo:
        if output_format is Format.JSON:
            click.echo(json.dumps(home.demo_record(located), indent=2))
        else:
            home.run(click.echo, located)
        return
    if instance_id is None or instances_file is None:
        raise click.UsageError("--instance and --instances are required (or --demo)")
    if no_skeleton and skeleton_value is not None:
        raise click.UsageError("--skeleton and --no-skeleton exclude each other")
    found = instances.find_instance(instances_file, instance_id)
    if found is None:
        raise ReductionLabError(f"--instance: no instance {instance_id!r} in {instances_file}")
    skeleton = None if skeleton_value is None else _read_skeleton(skeleton_value, found, located)
    result = pipeline.plan_instance(
        found,
        skeleton,
        variant=planner_variant_of(skeleton=not no_skeleton, reduction=not no_reduction),
        environment=located,
        tmax=pipeline.DEFAULT_TMAX if tmax is None else tmax,
        timeout=timeout,
        certify=not no_certify,
        all_actions=all_actions,
        strict_skeleton=strict_skeleton,
    )
    if output_format is Format.JSON:
        click.echo(json.dumps(result.to_json(), indent=2))
    else:
        click.echo(_text(result))
    if result.status != Status.SOLVED:
        sys.exit(1)
