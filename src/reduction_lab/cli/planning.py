"""``reduction-lab plan``: the CLMASP planner on a VirtualHome task instance."""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING

import click

from reduction_lab.cli import main_group
from reduction_lab.cli.options import data_dir_option, format_option
from reduction_lab.errors import ReductionLabError

if TYPE_CHECKING:
    from reduction_lab.planning.planner import PlanResult
    from reduction_lab.skeletons.language import Skeleton
    from reduction_lab.virtualhome.instances import Instance


def _variant(no_skeleton: bool, no_reduction: bool) -> str:
    return {(False, False): "full", (True, False): "-S", (False, True): "-R", (True, True): "-S-R"}[
        (no_skeleton, no_reduction)
    ]


def _read_skeleton(value: str, instance: Instance) -> Skeleton:
    """``--skeleton`` as a file or as text.

    Items are separated by ``;`` or by lines, in any mixture of the forms (action terms
    ``find(2)``, script lines ``[FIND] <cup> (5)``, fluents, subtasks, or JSON). The
    ``<class> (n)`` objects of script lines are resolved against the instance (node ids
    or the program's instance numbers); action terms name node ids. Errors name the
    file, or ``--skeleton`` for text, with line and column.
    """
    from reduction_lab.planning import planner as pipeline
    from reduction_lab.skeletons.parsing import parse_skeleton
    from reduction_lab.skeletons.resolution import resolve_for_instance

    path = Path(value)
    if path.is_file():
        text, filename = path.read_text(encoding="utf-8"), str(path)
    else:
        text, filename = value.replace("\\n", "\n"), "--skeleton"
    if not text.strip():
        raise ReductionLabError(f"{filename}: the skeleton is empty")
    parsed = parse_skeleton(text, filename)
    return resolve_for_instance(parsed, instance, pipeline.script_aliases)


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
    lines.append(f"ended: {result.ended} after {result.t_wall:.3f} s")
    if result.reason:
        lines.append(f"reason: {result.reason}")
    return "\n".join(lines)


@main_group.command("plan")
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
    type=click.IntRange(min=0),
    default=None,
    help="Longest plan to look for (default 40).",
)
@click.option(
    "--timeout",
    type=click.FloatRange(min=0, min_open=True),
    default=60.0,
    show_default=True,
    help="Seconds allowed for the run (search, widening, certificates); it is stopped "
    "at the deadline and returns within about 1 s of it with status timeout.",
)
@click.option("--no-certify", is_flag=True, help="Skip the certificates.")
@format_option("text", "json")
@data_dir_option("for the simulator's resource files")
@click.option(
    "--demo",
    is_flag=True,
    help="Plan the paper's wash example and a built-in home (no data needed).",
)
def plan_command(
    instance_id: str | None,
    instances_file: Path | None,
    skeleton_value: str | None,
    no_skeleton: bool,
    no_reduction: bool,
    all_actions: bool,
    tmax: int | None,
    timeout: float,
    no_certify: bool,
    output_format: str,
    data_dir: str | None,
    demo: bool,
) -> None:
    """Plan a task with CLMASP: skeleton plan, D*, clingo multi-shot, certificates."""
    from reduction_lab.planning import examples as home
    from reduction_lab.planning import planner as pipeline
    from reduction_lab.virtualhome import data, instances

    if data_dir is not None:
        data.resolve_data_dir(data_dir)  # a bad --data-dir is an error, not "not checked"
        os.environ[data.ENV_VAR] = data_dir

    if demo:
        home.run(click.echo)
        return
    if instance_id is None or instances_file is None:
        raise click.UsageError("--instance and --instances are required (or --demo)")
    if no_skeleton and skeleton_value is not None:
        raise click.UsageError("--skeleton and --no-skeleton exclude each other")
    found = instances.find_instance(instances_file, instance_id)
    if found is None:
        raise ReductionLabError(f"--instance: no instance {instance_id!r} in {instances_file}")
    skeleton = None if skeleton_value is None else _read_skeleton(skeleton_value, found)
    result = pipeline.plan_instance(
        found,
        skeleton,
        variant=_variant(no_skeleton, no_reduction),
        tmax=pipeline.DEFAULT_TMAX if tmax is None else tmax,
        timeout=timeout,
        certify=not no_certify,
        all_actions=all_actions,
    )
    if output_format == "json":
        click.echo(json.dumps(result.to_json(), indent=2))
    else:
        click.echo(_text(result))
    if result.status != "solved":
        sys.exit(1)
