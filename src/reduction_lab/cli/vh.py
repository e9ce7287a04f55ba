"""``reduction-lab vh``: VirtualHome task instances, the world model's agreement with
VirtualHome's simulator, and running a script in that simulator."""

from __future__ import annotations

import json
import sys
from collections.abc import Iterator
from pathlib import Path

import click

from reduction_lab.cli import main_group
from reduction_lab.cli.options import data_dir_option, format_option, processes_option
from reduction_lab.errors import ReductionLabError
from reduction_lab.jobs import progress_bar


@main_group.group("vh")
def vh() -> None:
    """VirtualHome world model (CLMASP, Section "Evaluation")."""


@vh.command("instances")
@data_dir_option()
@click.option(
    "--scene",
    "scenes",
    type=int,
    multiple=True,
    help="Scene number 1-6 (repeatable; default: all six).",
)
@click.option(
    "--limit",
    type=click.IntRange(min=1),
    default=None,
    help="Map only this many programs, drawn with --seed.",
)
@click.option("--seed", type=int, default=0, show_default=True)
@processes_option("--jobs")
@click.option("--out", "out", type=click.Path(dir_okay=False, path_type=Path), required=True)
def instances_command(
    data_dir: str | None,
    scenes: tuple[int, ...],
    limit: int | None,
    seed: int,
    jobs: int,
    out: Path,
) -> None:
    """Map programs onto scenes with VirtualHome's check_script; keep executable ones."""
    from reduction_lab.virtualhome import data, instances

    located = data.resolve_data_dir(data_dir)
    chosen = scenes or data.SCENES
    programs = instances.select_programs(data.load_programs(located), limit, seed)
    if not out.parent.exists():
        raise ReductionLabError(f"--out: directory {out.parent} does not exist")
    outcomes: list[instances.Outcome] = []

    def executable() -> Iterator[instances.Instance]:
        # Stream: an instance is ~0.7 MB of graphs; keep only the outcomes' reasons.
        with progress_bar("preparing", len(programs) * len(chosen)) as bar:
            for outcome in instances.generate(located, chosen, limit, seed, processes=jobs):
                outcomes.append(
                    instances.Outcome(outcome.program_id, outcome.scene, None, outcome.reason)
                )
                bar.advance()
                if outcome.instance is not None:
                    yield outcome.instance

    written = instances.write_jsonl(executable(), out)
    summary = instances.summarize(outcomes)
    for scene, entry in sorted(summary.items()):
        click.echo(
            f"scene {scene}: {entry['executable']} of {entry['programs']} programs executable",
            err=True,
        )
        for reason, count in entry["reasons"].most_common():
            click.echo(f"    {count:5d}  {reason}", err=True)
    click.echo(f"wrote {written} instances to {out}", err=True)


@vh.command("agree")
@click.option(
    "--instances", "instances_file", required=True, type=click.Path(dir_okay=False, path_type=Path)
)
@click.option(
    "--perturb",
    type=click.IntRange(min=0),
    default=3,
    show_default=True,
    help="Perturbed scripts per instance.",
)
@click.option("--seed", type=int, default=0, show_default=True)
@format_option("json", "text")
@processes_option("--jobs")
@data_dir_option("for the simulator's resource files")
def agree_command(
    instances_file: Path,
    perturb: int,
    seed: int,
    output_format: str,
    jobs: int,
    data_dir: str | None,
) -> None:
    """Replay and perturbation agreement of the world model with VirtualHome."""
    from reduction_lab.virtualhome import agreement, data, instances

    total = instances.count_jsonl(instances_file)
    located = data.resolve_data_dir(data_dir)
    agreement.configure_simulator(located)
    with progress_bar("agreement", total) as bar:
        report = agreement.run(
            instances.iter_jsonl(instances_file),
            perturb,
            seed,
            progress=bar.advance,
            processes=jobs,
            data_dir=located,
        )
    if output_format == "json":
        click.echo(json.dumps(report.to_json(), indent=2))
    else:
        click.echo(report.to_text())


@vh.command("execute")
@click.argument("script_file", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--instance", "instance_id", required=True, help="Instance id.")
@click.option(
    "--instances", "instances_file", required=True, type=click.Path(dir_okay=False, path_type=Path)
)
@data_dir_option("for the simulator's resource files")
def execute_command(
    script_file: Path, instance_id: str, instances_file: Path, data_dir: str | None
) -> None:
    """Run a script in VirtualHome's simulator; print the first failing line and why."""
    from reduction_lab.virtualhome import agreement, data, instances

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
