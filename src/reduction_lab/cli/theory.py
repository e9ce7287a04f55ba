"""``reduction-lab verify``: run the executable theory battery.

Prints one row per claim: its name, the samples tried, the verdict, the
counterexample (or witness) in clingo syntax and the seconds it took. The
verdicts are findings, so the exit code is 0 whatever they are (2 on bad usage).
"""

from __future__ import annotations

import json
import sys

import click

from reduction_lab.cli.group import main_group
from reduction_lab.cli.options import (
    DASK_ADDRESS,
    POSITIVE,
    count,
    examples,
    format_option,
    workers_option,
)
from reduction_lab.jobs import Executor, progress_bar
from reduction_lab.theory.base import DEFAULT_MAX_RULES
from reduction_lab.theory.battery import ClaimResult, plan, run_battery
from reduction_lab.theory.claims import CLAIMS
from reduction_lab.theory.exhaustive import DEFAULT_MAX_PAIRS, verify_scope


@main_group.command(
    "verify",
    epilog=examples(
        "verify",
        "verify --samples 20 --seed 0 --workers 2",
        "verify --claim lin-zhao --format json",
        "verify --scope small --claim loop-admissible-implies-admissible",
        "verify --executor dask://127.0.0.1:8786",
    ),
)
@click.option(
    "--claim",
    "claims",
    multiple=True,
    type=click.Choice(list(CLAIMS)),
    help="A claim to run (repeatable); default: all of them.",
)
@click.option(
    "--samples",
    type=POSITIVE,
    default=200,
    show_default=True,
    help="Samples per claim (a claim about one fixed input runs once).",
)
@click.option(
    "--seed",
    type=int,
    default=0,
    show_default=True,
    help="Master seed: each sample's seed is drawn from it, the claim and its index.",
)
@click.option(
    "--max-rules",
    type=count(0),
    default=DEFAULT_MAX_RULES,
    show_default=True,
    help="Largest number of (non-fact) rules of a sampled program.",
)
@workers_option()
@click.option(
    "--executor",
    type=DASK_ADDRESS,
    default=None,
    help="Run on an existing Dask distributed scheduler instead of local processes.",
)
@click.option(
    "--scope",
    default=None,
    metavar="NAME|k",
    help="Decide the (Π, D) claims on every pair of a scope instead of samples "
    "(tiny, small, medium, or k rules; see reduction_lab.generators.scopes).",
)
@click.option(
    "--max-pairs",
    type=POSITIVE,
    default=DEFAULT_MAX_PAIRS,
    show_default=True,
    help="With --scope: refuse a larger scope, stop (unknown) after this many pairs.",
)
@click.option(
    "--max-seconds",
    type=float,
    default=None,
    help="With --scope: stop (unknown) after this many seconds.",
)
@format_option("text", "json")
def verify_command(
    claims: tuple[str, ...],
    samples: int,
    seed: int,
    max_rules: int,
    workers: int,
    executor: str | None,
    scope: str | None,
    max_pairs: int,
    max_seconds: float | None,
    output_format: str,
) -> None:
    """Run the theory battery: every claim of the paper on seeded random samples."""
    names = list(claims) or list(CLAIMS)
    if scope is not None:
        try:
            click.echo(verify_scope(names, scope, max_pairs, max_seconds, output_format))
        except ValueError as error:  # an unknown scope, or one too large for the budget
            raise click.UsageError(f"--scope: {error}") from None
        return
    total = sum(plan(CLAIMS[n], samples) for n in names)
    where = Executor.parse(executor, workers)
    with progress_bar(
        "verifying", total, show=sys.stderr.isatty() and output_format == "text"
    ) as bar:
        results = run_battery(
            names,
            samples,
            seed,
            max_rules,
            executor=where,
            progress=lambda name, done: bar.advance(done, description=name),
        )
    if output_format == "json":
        click.echo(json.dumps({"claims": [r.to_json() for r in results]}, indent=2))
    else:
        click.echo(render_table(results))


def render_table(results: list[ClaimResult]) -> str:
    """The results as a table; the counterexamples follow it in clingo syntax."""
    rows = [("claim", "samples", "by definition", "verdict", "failing", "seconds")]
    for r in results:
        rows.append(
            (
                r.name,
                str(r.samples),
                str(r.by_definition),
                r.verdict_text,
                str(r.failures),
                f"{r.seconds:.2f}",
            )
        )
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    lines = [
        "  ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True)).rstrip()
        for row in rows
    ]
    lines.insert(1, "  ".join("-" * w for w in widths))
    for r in results:
        if r.counterexample is not None:
            label = "witness" if r.kind == "existential" else "counterexample"
            lines += [
                "",
                f"{r.name}: {label} (clingo syntax)",
                r.counterexample.clingo_text().rstrip(),
            ]
        if r.errors:
            lines += ["", f"{r.name}: {r.errors} sample(s) raised an error; first: {r.first_error}"]
    return "\n".join(lines)
