"""``reduction-lab eval``: the paper's evaluation (CLMASP, Section "Evaluation")."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import click

from reduction_lab.cli import main_group
from reduction_lab.errors import ReductionLabError


def _executor(_ctx: click.Context, _param: click.Parameter, value: str | None) -> str | None:
    if value is None:
        return None
    host, _, port = value.removeprefix("dask://").rpartition(":")
    if not value.startswith("dask://") or not host or not port.isdigit():
        raise click.BadParameter("expected dask://HOST:PORT")
    return value


@main_group.command("eval")
@click.option(
    "--instances",
    "instances_path",
    required=True,
    type=click.Path(path_type=Path),
    help="Instances file (reduction-lab vh instances).",
)
@click.option("--limit", type=click.IntRange(min=1), help="Evaluate the first N instances.")
@click.option(
    "--skeletons",
    default="synthetic:low",
    show_default=True,
    help="synthetic[:none|low|high|key=value,...], replay:FILE or llm.",
)
@click.option(
    "--variants",
    default="full,-S,-R,-S-R,-SGR,-ASP,-SGR-ASP",
    show_default=True,
    help="Comma-separated variants.",
)
@click.option(
    "--embeddings",
    type=click.Choice(["lexical", "minilm", "openai"]),
    default="lexical",
    show_default=True,
    help="SGR's embedding backend.",
)
@click.option("--workers", type=click.IntRange(min=1), default=1, show_default=True)
@click.option(
    "--executor",
    callback=_executor,
    metavar="dask://HOST:PORT",
    help="Run the jobs on an existing Dask distributed cluster.",
)
@click.option(
    "--out",
    required=True,
    type=click.Path(path_type=Path),
    help="Output directory (results.jsonl, tables.md, plots/); resumes.",
)
@click.option(
    "--timeout",
    type=click.FloatRange(min=0.1, max=86400),
    default=60.0,
    show_default=True,
    help="Planner budget per instance and variant (s).",
)
@click.option("--tmax", type=click.IntRange(min=1), default=40, show_default=True)
@click.option("--seed", type=int, default=0, show_default=True, help="Noise model seed.")
@click.option(
    "--certify/--no-certify",
    default=False,
    show_default=True,
    help="Certify each plan against the full program.",
)
@click.option("--llm-base-url", help="OpenAI-compatible endpoint ($REDUCTION_LAB_LLM_BASE_URL).")
@click.option("--llm-model", help="Model name ($REDUCTION_LAB_LLM_MODEL).")
@click.option(
    "--llm-cache",
    type=click.Path(path_type=Path),
    help="Directory of cached LLM answers (default: OUT/llm-cache).",
)
def eval_command(
    instances_path: Path,
    limit: int | None,
    skeletons: str,
    variants: str,
    embeddings: str,
    workers: int,
    executor: str | None,
    out: Path,
    timeout: float,
    tmax: int,
    seed: int,
    certify: bool,
    llm_base_url: str | None,
    llm_model: str | None,
    llm_cache: Path | None,
) -> None:
    """Every variant on every instance: results.jsonl, tables.md and plots/."""
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    from reduction_lab.planner import evaluation

    chosen = evaluation.parse_variants(variants)
    if not instances_path.is_file():
        raise ReductionLabError(f"--instances: {instances_path} does not exist")
    config = evaluation.EvalConfig(
        skeletons=skeletons,
        embeddings=embeddings,
        seed=seed,
        timeout=timeout,
        tmax=tmax,
        certify=certify,
        llm_base_url=llm_base_url,
        llm_model=llm_model,
        llm_cache=str(llm_cache or out / "llm-cache"),
        instances=str(instances_path),
    )
    console = Console(stderr=True)
    with Progress(
        TextColumn("eval"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("left"),
        TimeRemainingColumn(),
        console=console,
        transient=False,
    ) as bar:

        def progress(total: int) -> Any:
            task = bar.add_task("eval", total=total)
            return lambda _row: bar.advance(task)

        try:
            report = evaluation.run(
                instances_path, out, config, chosen, limit, workers, executor, progress
            )
        except KeyboardInterrupt:
            bar.stop()
            raise click.exceptions.Abort() from None
    click.echo(
        f"evaluated {report.evaluated} instances ({report.reserved} reserved for prompting), "
        f"{report.new_rows} new rows, {report.resumed_rows} from before; "
        f"{report.tables}, {len(report.plots)} plots in {out / 'plots'}"
    )
