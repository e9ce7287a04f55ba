"""``reduction-lab verify``: run the executable theory battery.

Prints one row per claim: its name, the samples tried, the verdict with what it covers
(``holds on 200 random samples (seed 0)``, ``counterexample``, ``unknown``), the verdict
the claim records, the failing samples and the seconds it took; then each counterexample
(or witness) in clingo syntax. The exit code says whether every verdict is the recorded
one (:func:`~reduction_lab.theory.report.exit_status`): 0 yes, 1 no (a false claim whose
known counterexample was missed included, or a sample raised an error), 3 when a time
limit left a claim undecided and nothing else went wrong, 2 on bad usage.

With ``--scope`` the claims are decided on every input of a scope instead
(:mod:`reduction_lab.theory.exhaustive`): the same table, verdicts that name the scope, a
counterexample that is the smallest of the scope with the command that proves it, and the
same exit codes; a claim whose input no scope enumerates is listed apart, and a scope too
large for ``--max-pairs`` is a usage error.
"""

from __future__ import annotations

import json
import shlex
import sys

import click

from reduction_lab.cli.group import main_group
from reduction_lab.cli.options import (
    DASK_ADDRESS,
    MAX_SECONDS,
    POSITIVE,
    SECONDS,
    AliasedOption,
    Format,
    count,
    examples,
    format_option,
    workers_option,
)
from reduction_lab.generators.scopes import parse_any_scope
from reduction_lab.jobs import Executor, progress_bar
from reduction_lab.theory.base import DEFAULT_MAX_RULES, Claim, Kind
from reduction_lab.theory.battery import ClaimResult, plan, run_battery
from reduction_lab.theory.claims import CLAIMS, ClaimModuleError, load_claims
from reduction_lab.theory.exhaustive import (
    COMMAND,
    DEFAULT_MAX_PAIRS,
    ScopeTooLarge,
    run_exhaustive,
    smallest_text,
    split,
)
from reduction_lab.theory.report import exit_status
from reduction_lab.theory.verdicts import Mode, expectation_text


@main_group.command(
    "verify",
    epilog=examples(
        "verify",
        "verify --samples 20 --seed 0 --workers 2",
        "verify --claim lin-zhao --format json",
        "verify --scope small --claim loop-admissible-implies-admissible",
        "verify --claim-module my_claims.py --time-limit 60",
        "verify --executor dask://127.0.0.1:8786",
    ),
)
@click.option(
    "--claim",
    "claims",
    multiple=True,
    metavar="NAME",
    help="A claim to run (repeatable): a registered one or one of --claim-module's; "
    "default: all of them.",
)
@click.option(
    "--claim-module",
    "modules",
    multiple=True,
    metavar="FILE.py|MODULE",
    help="Also run the claims a Python file or module defines (repeatable; docs/api.md).",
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
@click.option(
    "--time-limit",
    "--max-seconds",
    "time_limit",
    cls=AliasedOption,
    hidden_aliases=("--max-seconds",),
    type=SECONDS,
    default=None,
    help="Stop the whole run after SECONDS (checked between samples, or between the inputs "
    "of a --scope); a claim not decided by then is unknown, exit code 3 (more than 0, at "
    f"most {MAX_SECONDS:g} s).",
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
    help="With --scope: refuse (exit 2) a scope with more (Π, D) pairs, or programs.",
)
@format_option(Format.TEXT, Format.JSON)
@click.pass_context
def verify_command(
    ctx: click.Context,
    claims: tuple[str, ...],
    modules: tuple[str, ...],
    samples: int,
    seed: int,
    max_rules: int,
    time_limit: float | None,
    workers: int,
    executor: str | None,
    scope: str | None,
    max_pairs: int,
    output_format: Format,
) -> None:
    """Run the theory battery: every claim of the paper on seeded random samples (or, with
    --scope, on every (Π, D) of a scope), and exit 0 only if each verdict is the one the
    claim records."""
    chosen = select(claims, modules)
    if scope is not None:
        verify_scope(ctx, chosen, modules, scope, max_pairs, time_limit, output_format)
        return
    total = sum(plan(claim, samples) for claim in chosen)
    where = Executor.parse(executor, workers)
    with progress_bar(
        "verifying", total, show=sys.stderr.isatty() and output_format is Format.TEXT
    ) as bar:
        results = run_battery(
            chosen,
            samples,
            seed,
            max_rules,
            executor=where,
            progress=lambda name, done: bar.advance(done, description=name),
            time_limit=time_limit,
        )
    finish(ctx, results, output_format)


def finish(
    ctx: click.Context,
    results: list[ClaimResult],
    output_format: Format,
    head: str = "",
    extra: dict[str, object] | None = None,
    tail: list[str] | None = None,
) -> None:
    """Print the report (``head`` above the table, ``tail`` below it; ``extra`` JSON
    fields), one line on stderr per problem, and exit with the run's status."""
    status = exit_status(results)
    if output_format is Format.JSON:
        report = {**(extra or {}), "claims": [r.to_json() for r in results]}
        click.echo(json.dumps(report | {"exit_status": status}, indent=2))
    else:
        click.echo("\n\n".join(part for part in (head, render_table(results)) if part))
        if tail:
            click.echo("\n" + "\n".join(tail))
    for result in results:
        problem = result.problem()
        if problem is not None:
            click.echo(f"reduction-lab verify: {problem}", err=True)
    ctx.exit(status)


def verify_scope(
    ctx: click.Context,
    chosen: list[Claim],
    modules: tuple[str, ...],
    scope: str,
    max_pairs: int,
    time_limit: float | None,
    output_format: Format,
) -> None:
    """``verify --scope``: the enumerable claims decided on every input of the scope, the
    others listed as not enumerable; a usage error (exit 2) when the scope is unknown or
    too large, or when no requested claim is enumerable."""
    try:
        parsed = parse_any_scope(scope)
    except ValueError as error:
        raise click.BadParameter(str(error), param_hint="'--scope'") from None
    runnable, skipped = split(chosen, parsed)
    if not runnable:
        reasons = "; ".join(s.text() for s in skipped)
        raise click.UsageError(f"--scope: no requested claim is enumerable ({reasons})")
    command = " ".join([COMMAND, *(f"--claim-module {shlex.quote(m)}" for m in modules)])
    try:
        results = run_exhaustive(
            [claim for claim, _kind in runnable], parsed, max_pairs, time_limit, command
        )
    except ScopeTooLarge as error:
        raise click.UsageError(f"--scope: {error}") from None
    finish(
        ctx,
        results,
        output_format,
        head=f"scope {parsed.describe()}",
        extra={"scope": parsed.describe(), "not_enumerable": [s.to_json() for s in skipped]},
        tail=[f"{s.text()} (run it without --scope)" for s in skipped],
    )


def select(names: tuple[str, ...], modules: tuple[str, ...]) -> list[Claim]:
    """The claims to run: the named ones (default: every registered claim and every
    claim of the modules), each module's claims loaded once; bad input is a usage error."""
    extra: dict[str, Claim] = {}
    for source in modules:
        try:
            loaded = load_claims(source)
        except ClaimModuleError as error:
            raise click.BadParameter(str(error), param_hint="'--claim-module'") from None
        for claim in loaded:
            if claim.name in extra:
                message = f"{source}: claim {claim.name!r} is defined by another module too"
                raise click.BadParameter(message, param_hint="'--claim-module'")
            extra[claim.name] = claim
    known = {**CLAIMS, **extra}
    if not names:
        return list(known.values())
    unknown = [name for name in names if name not in known]
    if unknown:
        raise click.BadParameter(
            f"unknown claim {unknown[0]!r} (one of {', '.join(known)})", param_hint="'--claim'"
        )
    return [known[name] for name in dict.fromkeys(names)]


def render_table(results: list[ClaimResult]) -> str:
    """The results as a table; the counterexamples follow it in clingo syntax."""
    exhaustive = any(r.coverage.mode is Mode.EXHAUSTIVE for r in results)
    inputs = "inputs" if exhaustive else "samples"
    rows = [("claim", inputs, "by definition", "verdict", "expected", "seconds")]
    for r in results:
        mark = "" if r.as_expected and not r.errors else "  ✗"
        rows.append(
            (
                r.name,
                str(r.samples),
                str(r.by_definition),
                r.verdict_text,
                expectation_text(r.expected) + mark,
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
            label = "witness" if r.kind is Kind.EXISTENTIAL else "smallest counterexample"
            lines += [
                "",
                f"{r.name}: {label} found (clingo syntax)",
                r.counterexample.clingo_text().rstrip(),
            ]
            minimal = smallest_text(r)
            if minimal is not None:
                lines.append(minimal)
        if r.errors:
            lines += ["", f"{r.name}: {r.errors} sample(s) raised an error; first: {r.first_error}"]
    return "\n".join(lines)
