"""``reduction-lab eval``: the paper's evaluation (CLMASP, Section "Evaluation")."""

from __future__ import annotations

import os
import sys
from collections import Counter
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn

import click

from reduction_lab.cli.group import main_group
from reduction_lab.cli.options import (
    DASK_ADDRESS,
    POSITIVE,
    VARIANTS,
    data_dir_option,
    examples,
    limit_option,
    seed_option,
    timeout_option,
    workers_option,
)
from reduction_lab.errors import ReductionLabError
from reduction_lab.skeletons.embeddings import CHOICES as EMBEDDING_CHOICES

if TYPE_CHECKING:
    from reduction_lab.evaluation.rows import EvalRow
    from reduction_lab.planning.variants import Variant


@main_group.command(
    "eval",
    epilog=examples(
        "eval --instances inst.jsonl.gz --limit 20 --out results-low",
        "eval --instances inst.jsonl.gz --skeletons synthetic:high "
        "--variants full,-S,-SGR --workers 2 --out results-high",
        "eval --instances inst.jsonl.gz --executor dask://127.0.0.1:8786 --out results",
    ),
)
@click.option(
    "--instances",
    "instances_path",
    required=True,
    type=click.Path(path_type=Path),
    help="Instances file (reduction-lab vh instances).",
)
@limit_option("instances of the file, after those reserved for LLM prompting")
@data_dir_option("for the simulator's resource files and the noise vocabulary")
@click.option(
    "--skeletons",
    default="synthetic:low",
    show_default=True,
    help="synthetic[:none|low|high|key=value,...], replay:FILE or llm.",
)
@click.option(
    "--variants",
    type=VARIANTS,
    default="full,-S,-R,-S-R,-SGR,-ASP,-SGR-ASP",
    show_default=True,
    help="Comma-separated variants (docs/commands.md, eval).",
)
@click.option(
    "--embeddings",
    type=click.Choice(EMBEDDING_CHOICES),
    default="auto",
    show_default=True,
    help="SGR's embedding backend; auto: minilm where it is installed, else lexical.",
)
@workers_option()
@click.option(
    "--executor",
    type=DASK_ADDRESS,
    help="Run the jobs on an existing Dask distributed cluster.",
)
@click.option(
    "--out",
    required=True,
    type=click.Path(path_type=Path),
    help="Output directory (results.jsonl, tables.md, plots/); resumes.",
)
@timeout_option(
    "Seconds for the planner on each (instance, variant) pair, a hard deadline", default=60.0
)
@click.option(
    "--tmax", type=POSITIVE, default=40, show_default=True, help="Longest plan to look for."
)
@seed_option("the noise model of synthetic skeletons")
@click.option(
    "--certify/--no-certify",
    default=False,
    show_default=True,
    help="Certify each plan against the full program.",
)
@click.option(
    "--strict-skeleton",
    is_flag=True,
    help="The paper's planner: no plan when none satisfies the whole skeleton "
    "(default: drop the items no plan satisfies, docs/planner.md).",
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
    data_dir: str | None,
    skeletons: str,
    variants: tuple[Variant, ...],
    embeddings: str,
    workers: int,
    executor: str | None,
    out: Path,
    timeout: float,
    tmax: int,
    seed: int,
    certify: bool,
    strict_skeleton: bool,
    llm_base_url: str | None,
    llm_model: str | None,
    llm_cache: Path | None,
) -> None:
    """Every variant on every instance: results.jsonl, tables.md and plots/.

    Resumes: the pairs already in OUT/results.jsonl are skipped. Ctrl-C stops at once
    (exit 130), leaving whole rows only; rerunning the same command continues.
    """
    import contextlib

    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn

    from reduction_lab import jobs
    from reduction_lab.evaluation import run as evaluation
    from reduction_lab.evaluation.config import EvalConfig
    from reduction_lab.planning.status import Status
    from reduction_lab.skeletons import embeddings as em
    from reduction_lab.skeletons import llm
    from reduction_lab.virtualhome import environment

    _require_extras(skeletons, embeddings, executor)
    # auto is resolved here, so that run.json, the tables and every row name what ran.
    backend = em.resolve_backend(embeddings)
    if backend is em.Backend.MINILM:
        em.minilm_model_dir()  # its packages and model files: one line, before any work
    if not instances_path.is_file():
        raise ReductionLabError(f"--instances: {instances_path} does not exist")
    config = EvalConfig(
        skeletons=skeletons,
        embeddings=backend,
        seed=seed,
        timeout=timeout,
        tmax=tmax,
        certify=certify,
        strict_skeleton=strict_skeleton,
        llm_base_url=llm_base_url,
        llm_model=llm_model,
        llm_cache=str(llm_cache or out / "llm-cache"),
        instances=str(instances_path),
        environment=environment.detect(data_dir),
        # The endpoints are resolved here, from this machine's variables, and travel with
        # the jobs: a worker reads none of its own (the key is never written to run.json).
        llm_endpoint=(
            llm.endpoint_settings(llm_base_url, llm_model, environ=os.environ)
            if skeletons == "llm"
            else None
        ),
        embedding_endpoint=(
            em.openai_endpoint(environ=os.environ) if backend is em.Backend.OPENAI else None
        ),
    )
    counts = {"total": 0, "done": 0}
    errors: Counter[str] = Counter()  # the reasons of the new rows with status "error"
    # The bar starts once the work is known (after the checks), so that an error is one
    # line; it stays at the end (on a stderr that is no terminal: its last state, once).
    bar = contextlib.ExitStack()

    def progress(total: int, done_before: int) -> Any:
        counts.update(total=total, done=done_before)
        shown = bar.enter_context(
            jobs.progress_bar(
                "eval",
                total,
                show=True,
                transient=False,
                completed=done_before,
                columns=(
                    TextColumn("eval"),
                    BarColumn(),
                    MofNCompleteColumn(),
                    TextColumn("{task.fields[resumed]}"),
                    jobs.time_left_column(),
                ),
                resumed=f"({done_before} resumed)" if done_before else "",
            )
        )

        def advance(row: EvalRow) -> None:
            counts["done"] += 1
            if row.status is Status.ERROR:
                reason = row.reason or row.message or "no reason given"
                errors[reason.replace(row.instance, "<instance>")] += 1
            shown.advance()

        return advance

    def notice(text: str) -> None:
        click.echo(f"reduction-lab: notice: {text}", err=True)

    with bar:
        try:
            report = evaluation.run(
                instances_path, out, config, variants, limit, workers, executor, progress, notice
            )
        except KeyboardInterrupt:
            bar.close()
            _interrupted(out, counts["done"], counts["total"])
    click.echo(
        f"evaluated {report.evaluated} instances ({report.reserved} reserved for prompting), "
        f"{report.new_rows} new rows, {report.resumed_rows} from before; "
        f"{report.tables}, {len(report.plots)} plots in {out / 'plots'}"
    )
    if errors:
        _errored(errors, counts["total"], out)


EXIT_ROWS_ERRORED = 1
"""``eval`` when some pairs ended in an error (their rows are kept, and retried on resume)."""

_REASONS_SHOWN = 3


def _errored(errors: Counter[str], total: int, out: Path) -> NoReturn:
    """How many pairs errored and why (the commonest reasons), on stderr; exit 1."""
    from reduction_lab.evaluation.store import RESULTS

    count = sum(errors.values())
    click.echo(
        f"reduction-lab: error: eval: {count} of {total} (instance, variant) pairs ended in "
        f"an error (rows with status error in {out / RESULTS}; the same command retries them):",
        err=True,
    )
    for reason, times in errors.most_common(_REASONS_SHOWN):
        click.echo(f"    {times:5d}  {' '.join(reason.split())[:160]}", err=True)
    if len(errors) > _REASONS_SHOWN:
        rest = sum(times for _, times in errors.most_common()[_REASONS_SHOWN:])
        click.echo(f"    {rest:5d}  ({len(errors) - _REASONS_SHOWN} other reasons)", err=True)
    raise click.exceptions.Exit(EXIT_ROWS_ERRORED)


def _require_extras(skeletons: str, embeddings: str, executor: str | None) -> None:
    """The optional modules this run needs, checked before any work: the plots
    (matplotlib), an LLM (openai), a Dask cluster (the MiniLM backend's packages and model
    files are :func:`~reduction_lab.skeletons.embeddings.minilm_model_dir`'s to check)."""
    from reduction_lab.extras import Extra, require

    require(Extra.EVAL, "eval (its plots)", ("matplotlib",))
    if skeletons.split(":", 1)[0].strip() == "llm":
        require(Extra.LLM, "--skeletons llm")
    if embeddings == "openai":
        require(Extra.LLM, "--embeddings openai")
    if executor is not None:
        require(Extra.DASK, "--executor")


def _interrupted(out: Path, done: int, total: int) -> NoReturn:
    """Ctrl-C: one line, exit 130. A job abandoned in its thread (clingo's C code does
    not return before its budget) would hold the interpreter's exit back: the process
    then ends at once (results.jsonl is closed, no other output is open)."""
    from reduction_lab import jobs
    from reduction_lab.evaluation.store import RESULTS

    where = out / RESULTS
    message = (
        f"reduction-lab: interrupted: {done} of {total} (instance, variant) pairs in {where}; "
        "the same command resumes"
        if total
        else "reduction-lab: interrupted"
    )
    click.echo(message, err=True)
    if jobs.abandoned():
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(130)
    raise click.exceptions.Exit(130)
