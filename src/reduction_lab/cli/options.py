"""Options and helpers shared by the command modules (program files, --domain, --mode, ...)."""

from __future__ import annotations

import json
import sys
from collections.abc import Callable, Iterable
from typing import Any, TypeVar

import click
from clingo import Symbol

from reduction_lab.errors import ReductionLabError
from reduction_lab.ground_program import GroundingMode, GroundProgram
from reduction_lab.grounding import DEFAULT_MAX_GROUND_RULES, ground
from reduction_lab.herbrand import herbrand_universe, parse_domain
from reduction_lab.syntax import Program, load_program

F = TypeVar("F", bound=Callable[..., Any])


def program_arguments(function: F) -> F:
    """``PROG.lp...``: one or more program files read as one program."""
    return click.argument(
        "files", nargs=-1, required=True, type=click.Path(dir_okay=False), metavar="PROG.lp..."
    )(function)


def domain_option(function: F) -> F:
    return click.option(
        "--domain",
        "domain_text",
        default=None,
        metavar="C1,C2,...",
        help="The set D of constants (clingo terms, comma-separated); default HU(Π).",
    )(function)


def mode_option(function: F) -> F:
    return click.option(
        "--mode",
        type=click.Choice(["exact", "clingo"]),
        default="exact",
        show_default=True,
        help="exact: the paper's Π|_D read literally; clingo: clingo's grounding guarded by D.",
    )(function)


def max_rules_option(function: F) -> F:
    return click.option(
        "--max-ground-rules",
        "max_rules",
        type=click.IntRange(min=1),
        default=DEFAULT_MAX_GROUND_RULES,
        show_default=True,
        help="Refuse ground programs larger than this.",
    )(function)


def format_option(*choices: str) -> Callable[[F], F]:
    def decorate(function: F) -> F:
        return click.option(
            "--format",
            "output_format",
            type=click.Choice(list(choices)),
            default=choices[0],
            show_default=True,
            help="Output format (JSON goes to stdout, errors to stderr).",
        )(function)

    return decorate


def data_dir_option(purpose: str = "") -> Callable[[F], F]:
    """``--data-dir``: the VirtualHome data directory, ``purpose`` saying what it is for."""
    what = f"VirtualHome data{', ' + purpose if purpose else ''}"

    def decorate(function: F) -> F:
        return click.option(
            "--data-dir",
            default=None,
            help=f"{what} (default: $REDUCTION_LAB_DATA_DIR, else ../shared/virtualhome).",
        )(function)

    return decorate


def processes_option(flag: str) -> Callable[[F], F]:
    """The number of worker processes, under the command's own flag name."""

    def decorate(function: F) -> F:
        return click.option(
            flag,
            type=click.IntRange(min=1),
            default=1,
            show_default=True,
            help="Worker processes.",
        )(function)

    return decorate


def read_program(files: Iterable[str]) -> Program:
    return load_program(list(files))


def resolve_domain(
    program: Program, domain_text: str | None, flag: str = "--domain"
) -> frozenset[Symbol] | None:
    """Parse --domain against HU(Π); ``None`` (meaning HU(Π)) when the flag is absent."""
    if domain_text is None:
        return None
    return parse_domain(domain_text, herbrand_universe(program), flag)


def ground_from_options(
    files: Iterable[str], domain_text: str | None, mode: GroundingMode, max_rules: int
) -> tuple[Program, GroundProgram]:
    program = read_program(files)
    domain = resolve_domain(program, domain_text)
    return program, ground(program, domain, mode, max_rules)


def symbols(atoms: Iterable[Symbol]) -> list[str]:
    """Atoms as sorted clingo-syntax strings (clingo's term order)."""
    return [str(atom) for atom in sorted(atoms)]


def emit_json(data: object) -> None:
    json.dump(data, sys.stdout, indent=2, ensure_ascii=False)
    sys.stdout.write("\n")


def positive_int(value: int | None, flag: str) -> int | None:
    if value is not None and value < 1:
        raise ReductionLabError(f"{flag}: must be a positive integer, got {value}")
    return value
