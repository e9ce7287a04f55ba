"""Commands of the reduction checker: ``check`` and ``reduce``.

Exit codes: 0 every requested property holds (or ``reduce`` without
``--check``), 1 at least one fails, 3 none fails but at least one is unknown,
2 bad usage or input.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, TypeVar

import click
from clingo import Symbol

from reduction_lab.cli import main_group
from reduction_lab.cli.options import (
    emit_json,
    format_option,
    max_rules_option,
    mode_option,
    program_arguments,
    read_program,
    symbols,
)
from reduction_lab.errors import ReductionLabError
from reduction_lab.herbrand import herbrand_universe, parse_domain
from reduction_lab.reductions.check import check_instance_interruptibly
from reduction_lab.reductions.domain_closure import compute_closure, parse_relation
from reduction_lab.reductions.instance import prepare_instance
from reduction_lab.reductions.verdicts import PAPER_PROPERTIES, CheckReport, Property
from reduction_lab.syntax import Program

F = TypeVar("F", bound=Callable[..., Any])

_PROPERTY_NAMES = ", ".join(str(p) for p in Property)


def parse_properties(text: str) -> list[Property]:
    """``admissible,safe`` as properties, in the order given, without repeats."""
    names = [name.strip() for name in text.split(",") if name.strip()]
    if not names:
        raise ReductionLabError(f"--property: no property given (choose from {_PROPERTY_NAMES})")
    chosen: list[Property] = []
    for name in names:
        try:
            prop = Property(name)
        except ValueError:
            raise ReductionLabError(
                f"--property: unknown property '{name}' (choose from {_PROPERTY_NAMES})"
            ) from None
        if prop not in chosen:
            chosen.append(prop)
    return chosen


def _check_options(function: F) -> F:
    """The options ``check`` and ``reduce --check`` share."""
    options = [
        click.option(
            "--property",
            "properties_text",
            default=",".join(str(p) for p in PAPER_PROPERTIES),
            show_default=True,
            metavar="P1,P2,...",
            help=f"Properties to decide: {_PROPERTY_NAMES}.",
        ),
        mode_option,
        click.option(
            "--timeout",
            type=click.FloatRange(min=0, min_open=True),
            default=None,
            metavar="SECONDS",
            help="Time allowed for each property; undecided ones are 'unknown'.",
        ),
        click.option(
            "--max-sat-calls",
            type=click.IntRange(min=1),
            default=None,
            metavar="N",
            help="SAT calls allowed for each property; undecided ones are 'unknown'.",
        ),
        max_rules_option,
        format_option("text", "json"),
    ]
    for option in reversed(options):
        function = option(function)
    return function


def _check_timeout(timeout: float | None) -> None:
    if timeout is not None and not math.isfinite(timeout):
        raise ReductionLabError(f"--timeout: give a finite number of seconds, not {timeout}")


def _run_checks(
    program: Program,
    domain: frozenset[Symbol],
    properties_text: str,
    mode: str,
    timeout: float | None,
    max_sat_calls: int | None,
    max_rules: int,
) -> CheckReport:
    properties = parse_properties(properties_text)
    _check_timeout(timeout)
    instance = prepare_instance(program, domain, mode, max_rules)  # type: ignore[arg-type]
    return check_instance_interruptibly(instance, properties, timeout, max_sat_calls)


def _indent(text: str, prefix: str = "  ") -> str:
    return "\n".join(prefix + line for line in text.splitlines())


def print_report(report: CheckReport) -> None:
    """The text form: a verdict line per property, then its witness and one sentence."""
    for result in report.results:
        click.echo(f"{result.property}: {result.verdict}")
        if result.witness is not None:
            click.echo(_indent(result.witness.clingo_text()))
        click.echo(_indent(result.explanation))
    click.echo(
        f"% D = {{{', '.join(symbols(report.domain))}}}: {len(report.domain)} of "
        f"{len(report.universe)} constants of HU(Π); ground rules {report.ground_rules_full} "
        f"(HU(Π)) vs {report.ground_rules_reduced} (D); {report.sat_calls} SAT calls; "
        f"{report.seconds:.3f} s"
    )
    if report.interrupted:
        click.echo("reduction-lab: interrupted; undecided properties are unknown", err=True)


@main_group.command("check")
@program_arguments
@click.option(
    "--domain",
    "domain_text",
    required=True,
    metavar="C1,C2,...",
    help="The set D ⊆ HU(Π) of constants (clingo terms, comma-separated).",
)
@_check_options
def check_command(
    files: tuple[str, ...],
    domain_text: str,
    properties_text: str,
    mode: str,
    timeout: float | None,
    max_sat_calls: int | None,
    max_rules: int,
    output_format: str,
) -> int:
    """Decide whether D is an admissible, safe and loop-admissible reduction of PROG.lp."""
    program = read_program(files)
    parse_properties(properties_text)  # bad flags before any grounding
    _check_timeout(timeout)
    domain = parse_domain(domain_text, herbrand_universe(program))
    report = _run_checks(program, domain, properties_text, mode, timeout, max_sat_calls, max_rules)
    if output_format == "json":
        emit_json(report.to_json())
    else:
        print_report(report)
    return report.exit_code


@main_group.command("reduce")
@program_arguments
@click.option(
    "--seed",
    "seed_text",
    required=True,
    metavar="C1,C2,...",
    help="The initial set of relevant constants (comma-separated).",
)
@click.option(
    "--relation",
    "relation_texts",
    multiple=True,
    metavar="NAME/2",
    help="A binary relation of facts to close under (repeatable); default: every binary "
    "predicate defined only by facts.",
)
@click.option("--check", "run_check", is_flag=True, help="Also run the checks on D*.")
@_check_options
def reduce_command(
    files: tuple[str, ...],
    seed_text: str,
    relation_texts: tuple[str, ...],
    run_check: bool,
    properties_text: str,
    mode: str,
    timeout: float | None,
    max_sat_calls: int | None,
    max_rules: int,
    output_format: str,
) -> int:
    """Compute D*, the least superset of the seed closed under the fact relations."""
    program = read_program(files)
    if run_check:
        parse_properties(properties_text)
        _check_timeout(timeout)
    relations = [parse_relation(text) for text in relation_texts] or None
    seed = parse_domain(seed_text, herbrand_universe(program), flag="--seed")
    closure = compute_closure(program, seed, relations)
    report = None
    if run_check:
        report = _run_checks(
            program, closure.domain, properties_text, mode, timeout, max_sat_calls, max_rules
        )
    relation_names = [f"{name}/{arity}" for name, arity in closure.relations]
    if output_format == "json":
        emit_json(
            {
                "seed": symbols(closure.seed),
                "relations": relation_names,
                "domain": symbols(closure.domain),
                "domain_size": len(closure.domain),
                "herbrand_universe_size": len(closure.universe),
                "check": None if report is None else report.to_json(),
            }
        )
    else:
        click.echo(f"D* = {{{', '.join(symbols(closure.domain))}}}")
        click.echo(
            f"% {len(closure.domain)} of {len(closure.universe)} constants of HU(Π); seed "
            f"{{{', '.join(symbols(closure.seed))}}}; relations "
            f"{', '.join(relation_names) if relation_names else '(none)'}"
        )
        if report is not None:
            print_report(report)
    return 0 if report is None else report.exit_code
