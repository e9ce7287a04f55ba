"""Commands of the reduction checker: ``check`` and ``reduce``.

Exit codes: 0 every requested property holds (or ``reduce`` without
``--check``), 1 at least one fails, 3 none fails but at least one is unknown,
2 bad usage or input.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar

import click
from clingo import Symbol

from reduction_lab.cli.group import main_group
from reduction_lab.cli.options import (
    POSITIVE,
    PROPERTIES,
    RELATION,
    Format,
    emit_json,
    examples,
    format_option,
    max_rules_option,
    mode_option,
    program_arguments,
    read_program,
    resolve_universe,
    symbols,
    timeout_option,
    universe_option,
)
from reduction_lab.ground_program import GroundingMode
from reduction_lab.grounding import check_intervals
from reduction_lab.herbrand import parse_domain
from reduction_lab.reductions.check import check_instance_interruptibly
from reduction_lab.reductions.domain_closure import Signature, compute_closure
from reduction_lab.reductions.instance import prepare_instance, refuse_extended
from reduction_lab.reductions.verdicts import PAPER_PROPERTIES, CheckReport, Property
from reduction_lab.syntax import Program
from reduction_lab.universe import UniverseKind

F = TypeVar("F", bound=Callable[..., Any])

_PROPERTY_NAMES = ", ".join(str(p) for p in Property)

CHECK_EXAMPLES = examples(
    "check pi_prime.lp --domain a",
    "check pi_prime.lp --domain a,b --property safe --format json",
    "check - --domain a --timeout 10 < pi_prime.lp",
)

REDUCE_EXAMPLES = examples(
    "reduce house.lp --seed cup",
    "reduce house.lp --seed cup --relation on/2 --check --format json",
)


def _check_options(function: F) -> F:
    """The options ``check`` and ``reduce --check`` share."""
    options = [
        click.option(
            "--property",
            "properties",
            type=PROPERTIES,
            default=",".join(str(p) for p in PAPER_PROPERTIES),
            show_default=True,
            help=f"Properties to decide: {_PROPERTY_NAMES}.",
        ),
        mode_option,
        timeout_option("Seconds allowed for each property; undecided ones are 'unknown'"),
        click.option(
            "--max-sat-calls",
            type=POSITIVE,
            default=None,
            metavar="N",
            help="SAT calls allowed for each property; undecided ones are 'unknown'.",
        ),
        max_rules_option,
        format_option(Format.TEXT, Format.JSON),
    ]
    for option in reversed(options):
        function = option(function)
    return function


def _run_checks(
    program: Program,
    domain: frozenset[Symbol],
    universe: frozenset[Symbol],
    properties: tuple[Property, ...],
    mode: GroundingMode,
    timeout: float | None,
    max_sat_calls: int | None,
    max_rules: int,
) -> CheckReport:
    instance = prepare_instance(program, domain, mode, max_rules, universe=universe)
    return check_instance_interruptibly(instance, list(properties), timeout, max_sat_calls)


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


@main_group.command("check", epilog=CHECK_EXAMPLES)
@program_arguments
@click.option(
    "--domain",
    "domain_text",
    required=True,
    metavar="C1,C2,...",
    help="The set D ⊆ HU(Π) of constants (clingo terms, comma-separated).",
)
@_check_options
@universe_option
def check_command(
    files: tuple[str, ...],
    domain_text: str,
    properties: tuple[Property, ...],
    mode: GroundingMode,
    timeout: float | None,
    max_sat_calls: int | None,
    max_rules: int,
    output_format: Format,
    universe_kind: UniverseKind,
) -> int:
    """Decide whether D is an admissible, safe and loop-admissible reduction of PROG.lp.

    PROG.lp `-` reads the program from standard input.
    """
    program = read_program(files)
    refuse_extended(program)
    check_intervals(program, max_rules)
    universe = resolve_universe(program, universe_kind, max_rules).terms
    domain = parse_domain(domain_text, universe)
    report = _run_checks(
        program, domain, universe, properties, mode, timeout, max_sat_calls, max_rules
    )
    if output_format is Format.JSON:
        emit_json(report.to_json())
    else:
        print_report(report)
    return report.exit_code


@main_group.command("reduce", epilog=REDUCE_EXAMPLES)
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
    "relations",
    type=RELATION,
    multiple=True,
    help="A binary relation of facts to close under (repeatable); default: every binary "
    "predicate defined only by facts.",
)
@click.option("--check", "run_check", is_flag=True, help="Also run the checks on D*.")
@_check_options
@universe_option
def reduce_command(
    files: tuple[str, ...],
    seed_text: str,
    relations: tuple[Signature, ...],
    run_check: bool,
    properties: tuple[Property, ...],
    mode: GroundingMode,
    timeout: float | None,
    max_sat_calls: int | None,
    max_rules: int,
    output_format: Format,
    universe_kind: UniverseKind,
) -> int:
    """Compute D*, the least superset of the seed closed under the fact relations.

    PROG.lp `-` reads the program from standard input.
    """
    program = read_program(files)
    refuse_extended(program)
    check_intervals(program, max_rules)
    universe = resolve_universe(program, universe_kind, max_rules).terms
    seed = parse_domain(seed_text, universe, parameter="seed")
    closure = compute_closure(program, seed, list(relations) or None, universe=universe)
    report = None
    if run_check:
        report = _run_checks(
            program,
            closure.domain,
            universe,
            properties,
            mode,
            timeout,
            max_sat_calls,
            max_rules,
        )
    relation_names = [f"{name}/{arity}" for name, arity in closure.relations]
    if output_format is Format.JSON:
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
