"""``reduction-lab vh``: VirtualHome task instances, the world model's agreement with
VirtualHome's simulator, and running a script in that simulator."""

from __future__ import annotations

import json
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

import click

from reduction_lab.cli.group import main_group
from reduction_lab.cli.options import (
    NON_NEGATIVE,
    POSITIVE,
    Format,
    data_dir_option,
    examples,
    format_option,
    sample_option,
    seed_option,
    workers_option,
)
from reduction_lab.errors import ReductionLabError
from reduction_lab.jobs import progress_bar

if TYPE_CHECKING:
    from reduction_lab.virtualhome.data import DataDir

_INSTANCES_HELP = "Instances file (from `reduction-lab vh instances`; .gz read gzipped)."


def _scenes(located: DataDir, scenes: tuple[int, ...]) -> tuple[int, ...]:
    """The ``--scene`` values (default: every scene of the data directory), each one
    whose graph the data has and is a scene graph (read now, before any work)."""
    from reduction_lab.virtualhome import data

    chosen = tuple(dict.fromkeys(scenes)) or located.scenes()
    if not chosen:
        raise ReductionLabError(
            f"no scene graphs (TrimmedTestScene<N>_graph.json) in {located.scenes_dir}",
            parameter="data_dir",
        )
    for scene in chosen:
        data.load_scene(located, scene)
    return chosen


def _require_simulator() -> None:
    """VirtualHome's simulator (the wheel and the `vh` extra), checked before any work."""
    from reduction_lab.virtualhome import simulator

    problem = simulator.available()
    if problem is not None:
        raise ReductionLabError(problem)


@main_group.group(
    "vh",
    epilog=examples(
        "vh instances --scene 1 --sample 40 --workers 2 --out inst.jsonl.gz",
        "vh agree --instances inst.jsonl.gz",
    ),
)
def vh() -> None:
    """VirtualHome world model (CLMASP, Section "Evaluation")."""


@vh.command(
    "instances",
    epilog=examples(
        "vh instances --out instances.jsonl.gz",
        "vh instances --scene 1 --scene 2 --sample 40 --seed 0 --workers 2 --out s40.jsonl.gz",
    ),
)
@data_dir_option("the scene graphs and the task programs")
@click.option(
    "--scene",
    "scenes",
    type=POSITIVE,
    multiple=True,
    metavar="N",
    help="Scene number N, one the data directory has (its TrimmedTestSceneN_graph.json; "
    "repeatable; default: every scene there).",
)
@sample_option("programs", limit_alias=True)
@seed_option("the program sample and of each instance's preparation")
@workers_option(jobs_alias=True)
@click.option(
    "--out",
    "out",
    type=click.Path(dir_okay=False, path_type=Path),
    required=True,
    help="Instances file to write, one JSON object a line (gzipped when it ends in .gz).",
)
def instances_command(
    data_dir: str | None,
    scenes: tuple[int, ...],
    sample: int | None,
    seed: int,
    workers: int,
    out: Path,
) -> None:
    """Map programs onto scenes with VirtualHome's check_script; keep executable ones.

    Resumes: rerunning the same command on an --out it was interrupted on keeps the
    instances there and prepares the others.
    """
    from reduction_lab.virtualhome import agreement, data, instances

    _require_simulator()
    located = data.resolve_data_dir(data_dir)
    chosen = _scenes(located, scenes)
    agreement.configure_simulator(located)  # a bad resource file: an error, not N failures
    programs = instances.select_programs(data.load_programs(located), sample, seed)
    if not out.parent.exists():
        raise ReductionLabError(f"--out: directory {out.parent} does not exist")
    resumed = instances.resume(out, instances.Settings(chosen, sample, seed))
    if resumed.notice is not None:
        click.echo(f"reduction-lab: notice: {resumed.notice}", err=True)
    # The pairs prepared before count as executable (only those are in the file).
    outcomes = [instances.Outcome(p, scene, None, "executable") for p, scene in resumed.done]

    def executable() -> Iterator[instances.Instance]:
        # Stream: an instance is ~0.7 MB of graphs; keep only the outcomes' reasons.
        total = len(programs) * len(chosen)
        with progress_bar("preparing", total, completed=len(resumed.done)) as bar:
            for outcome in instances.generate(
                located, chosen, sample, seed, processes=workers, skip=resumed.done
            ):
                outcomes.append(
                    instances.Outcome(outcome.program_id, outcome.scene, None, outcome.reason)
                )
                bar.advance()
                if outcome.instance is not None:
                    yield outcome.instance

    written = instances.write_jsonl(executable(), out, append=True)
    summary = instances.summarize(outcomes)
    for scene, entry in sorted(summary.items()):
        click.echo(
            f"scene {scene}: {entry['executable']} of {entry['programs']} programs executable",
            err=True,
        )
        for reason, count in entry["reasons"].most_common():
            click.echo(f"    {count:5d}  {reason}", err=True)
    before = f" ({len(resumed.done)} more from before)" if resumed.done else ""
    click.echo(f"wrote {written} instances to {out}{before}", err=True)


@vh.command(
    "agree",
    epilog=examples(
        "vh agree --instances inst.jsonl.gz",
        "vh agree --instances inst.jsonl.gz --perturb 3 --seed 1 --workers 2 --format json",
    ),
)
@click.option(
    "--instances",
    "instances_file",
    required=True,
    type=click.Path(dir_okay=False, path_type=Path),
    help=_INSTANCES_HELP,
)
@click.option(
    "--perturb",
    type=NON_NEGATIVE,
    default=3,
    show_default=True,
    help="Perturbed scripts per instance.",
)
@seed_option("the perturbations")
@format_option(Format.TEXT, Format.JSON)
@workers_option(jobs_alias=True)
@data_dir_option("for the simulator's resource files")
def agree_command(
    instances_file: Path,
    perturb: int,
    seed: int,
    output_format: Format,
    workers: int,
    data_dir: str | None,
) -> None:
    """Replay and perturbation agreement of the world model with VirtualHome."""
    from reduction_lab.virtualhome import agreement, data, instances

    _require_simulator()
    total = instances.count_jsonl(instances_file)
    located = data.resolve_data_dir(data_dir)
    agreement.configure_simulator(located)
    with progress_bar("agreement", total) as bar:
        report = agreement.run(
            instances.iter_jsonl(instances_file),
            perturb,
            seed,
            progress=bar.advance,
            processes=workers,
            data_dir=located,
        )
    if output_format is Format.JSON:
        click.echo(json.dumps(report.to_json(), indent=2))
    else:
        click.echo(report.to_text())


@vh.command(
    "execute",
    epilog=examples("vh execute wash.txt --instances inst.jsonl.gz --instance 'ID@scene1'"),
)
@click.argument("script_file", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--instance", "instance_id", required=True, help="Instance id (ID@sceneN).")
@click.option(
    "--instances",
    "instances_file",
    required=True,
    type=click.Path(dir_okay=False, path_type=Path),
    help=_INSTANCES_HELP,
)
@data_dir_option("for the simulator's resource files")
def execute_command(
    script_file: Path, instance_id: str, instances_file: Path, data_dir: str | None
) -> None:
    """Run a script in VirtualHome's simulator; print the first failing line and why."""
    from reduction_lab.virtualhome import agreement, data, instances

    _require_simulator()
    if not script_file.is_file():
        raise ReductionLabError(f"SCRIPT: {script_file} does not exist")
    found = instances.find_instance(instances_file, instance_id)
    if found is None:
        raise ReductionLabError(f"--instance: no instance {instance_id!r} in {instances_file}")
    agreement.configure_simulator(data.resolve_data_dir(data_dir))
    result = agreement.execute_file(found, script_file)
    click.echo(result.text)
    if not result.executable:
        sys.exit(1)
