"""The program-input options: ``PROG.lp...`` (``-`` for stdin), ``--domain``, ``--mode``,
``--max-ground-rules``, ``--part``, and reading and grounding the program they name.

The theory engine's commands (``ground``, ``graph``, ``loops``, ``models``) and the
reduction checker's (``check``, ``reduce``) share them: Π is read once, its intervals
sized once, HU(Π) computed once.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any, TypeVar

import click
import clingo
from clingo import Symbol

from reduction_lab.cli.params import POSITIVE
from reduction_lab.cli.universe import resolve_universe
from reduction_lab.errors import ReductionLabError, SourceLocation
from reduction_lab.ground_program import GroundingMode, GroundProgram
from reduction_lab.grounding import (
    BASE,
    DEFAULT_MAX_GROUND_RULES,
    Assignment,
    ExternalValue,
    Part,
    check_intervals,
    ground,
)
from reduction_lab.herbrand import herbrand_universe, parse_domain
from reduction_lab.syntax import Program, decode_program, load_program, parse_program
from reduction_lab.universe import UniverseKind
from reduction_lab.unsupported import Construct

F = TypeVar("F", bound=Callable[..., Any])

ModeChoice = GroundingMode | None
"""A ``--mode`` of the theory engine's commands: a grounding mode, or ``None`` for
``auto`` (the mode the program needs, :func:`resolve_mode`)."""

STDIN = "-"
"""The program file name that means standard input, as for clingo."""

STDIN_NAME = "<stdin>"
"""How errors name a program read from standard input (``<stdin>:line:col``)."""


def program_arguments(function: F) -> F:
    """``PROG.lp...``: one or more program files read as one program (``-``: stdin)."""
    return click.argument(
        "files",
        nargs=-1,
        required=True,
        type=click.Path(dir_okay=False, allow_dash=True),
        metavar="PROG.lp...",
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
        type=click.Choice([m.value for m in GroundingMode]),
        default=GroundingMode.EXACT.value,
        show_default=True,
        callback=lambda _ctx, _param, value: GroundingMode(value),
        help="exact: the paper's Π|_D read literally; clingo: clingo's grounding guarded by D.",
    )(function)


AUTO = "auto"
"""``--mode auto``: the grounding mode the program needs (:func:`resolve_mode`)."""


def engine_mode_option(function: F) -> F:
    """``--mode`` of the theory engine's commands, which also take extended programs."""
    return click.option(
        "--mode",
        type=click.Choice([AUTO, *(m.value for m in GroundingMode)]),
        default=AUTO,
        show_default=True,
        callback=lambda _ctx, _param, value: None if value == AUTO else GroundingMode(value),
        help="exact: the paper's Π|_D read literally; clingo: clingo's grounding guarded by "
        "D; auto: clingo for an extended program (aggregates, ...: grounded by clingo and "
        "translated) or one grounded with --part, exact otherwise.",
    )(function)


def resolve_mode(program: Program, mode: ModeChoice, parts: tuple[Part, ...]) -> GroundingMode:
    """The grounding mode ``--mode`` asks for: ``auto`` (``None``) is ``clingo`` for an
    extended program or other parts than ``base`` (the only mode that grounds them) and
    ``exact`` otherwise; an explicit mode is kept (``exact`` on an extended program is
    then refused with its reason by :func:`~reduction_lab.grounding.ground`)."""
    if mode is not None:
        return mode
    if program.extended or (parts and parts != BASE):
        return GroundingMode.CLINGO
    return GroundingMode.EXACT


def max_rules_option(function: F) -> F:
    return click.option(
        "--max-ground-rules",
        "max_rules",
        type=POSITIVE,
        default=DEFAULT_MAX_GROUND_RULES,
        show_default=True,
        help="Refuse ground programs larger than this.",
    )(function)


class PartType(click.ParamType):
    """``NAME`` or ``NAME(ARG,...)``: a ``#program`` part and its arguments, clingo terms."""

    name = "part"

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> Any:
        if isinstance(value, Part):
            return value
        try:
            term = clingo.parse_term(str(value))
        except RuntimeError:
            self.fail("not a part name with arguments, e.g. step(1)", param, ctx)
        if term.type is not clingo.SymbolType.Function or term.negative or not term.name:
            self.fail("not a part name with arguments, e.g. step(1)", param, ctx)
        return Part(term.name, tuple(term.arguments))


PART = PartType()


class AssignmentType(click.ParamType):
    """``ATOM=true``, ``ATOM=false`` or ``ATOM=free``: an external atom's value."""

    name = "assignment"

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> Any:
        if isinstance(value, Assignment):
            return value
        atom_text, _, value_text = str(value).rpartition("=")
        try:
            chosen = ExternalValue(value_text)
            atom = clingo.parse_term(atom_text)
        except (ValueError, RuntimeError):
            self.fail("not ATOM=true, ATOM=false or ATOM=free", param, ctx)
        if atom.type is not clingo.SymbolType.Function or not atom.name:
            self.fail("not ATOM=true, ATOM=false or ATOM=free (ATOM an atom)", param, ctx)
        return Assignment(atom, chosen)


ASSIGNMENT = AssignmentType()


def assign_option(function: F) -> F:
    return click.option(
        "--assign",
        "assignments",
        type=ASSIGNMENT,
        multiple=True,
        metavar="ATOM=true|false|free",
        help="Give an #external atom a value other than its declaration's (repeatable).",
    )(function)


def part_option(function: F) -> F:
    return click.option(
        "--part",
        "parts",
        type=PART,
        multiple=True,
        metavar="NAME(ARGS)",
        help="A #program part to ground (repeatable; default: base), as clingo's "
        "multi-shot users ground them; it makes the program an extended one.",
    )(function)


def read_program(files: Iterable[str]) -> Program:
    """The program of the files, ``-`` meaning standard input (named ``<stdin>``)."""
    paths = list(files)
    if STDIN not in paths:
        return load_program(paths)
    if paths.count(STDIN) > 1:
        raise ReductionLabError(f"{STDIN}: standard input given more than once")
    for path in paths:
        if path != STDIN and not Path(path).is_file():
            raise ReductionLabError(f"{path}: no such file")
    parts = [
        parse_program(_read_stdin(), STDIN_NAME) if path == STDIN else load_program([path])
        for path in paths
    ]
    extensions: dict[Construct, SourceLocation] = {}
    for part in parts:
        for construct, location in part.extensions:
            extensions.setdefault(construct, location)
    return Program(
        tuple(rule for part in parts for rule in part.rules),
        tuple(definition for part in parts for definition in part.definitions),
        tuple(STDIN_NAME if path == STDIN else path for path in paths),
        tuple(statement for part in parts for statement in part.statements),
        tuple(extensions.items()),
        frozenset().union(*(part.parts for part in parts)),
        any(part.has_show for part in parts),
    )


def _read_stdin() -> str:
    """Standard input as UTF-8 text (its bytes decoded here, so that bad ones are named)."""
    buffer = getattr(sys.stdin, "buffer", None)
    if buffer is None:  # a text stream without bytes (a test's StringIO)
        return sys.stdin.read()
    return decode_program(buffer.read(), STDIN_NAME)


def resolve_domain(
    program: Program,
    domain_text: str | None,
    parameter: str = "domain",
    universe: frozenset[Symbol] | None = None,
) -> frozenset[Symbol] | None:
    """Parse --domain against HU(Π); ``None`` (meaning HU(Π)) when the flag is absent."""
    if domain_text is None:
        return None
    return parse_domain(
        domain_text, herbrand_universe(program) if universe is None else universe, parameter
    )


def ground_from_options(
    files: Iterable[str],
    domain_text: str | None,
    mode: ModeChoice,
    max_rules: int,
    universe_kind: UniverseKind = UniverseKind.REACHED,
    parts: tuple[Part, ...] = (),
    assignments: tuple[Assignment, ...] = (),
) -> tuple[Program, GroundProgram]:
    """Π and Π|_D, the universe computed once (after the intervals are sized).

    An extended program (or one grounded with ``--part``) is grounded by clingo and
    translated (:mod:`reduction_lab.grounding.translate`): over the universe clingo
    reaches, so ``--domain`` is refused for it, as is ``--mode exact``. ``mode`` is
    resolved by :func:`resolve_mode` (``auto``: the mode the program needs).
    """
    program = read_program(files)
    chosen = parts or BASE
    grounding_mode = resolve_mode(program, mode, parts)
    if program.extended or chosen != BASE:
        domain_given: frozenset[Symbol] | None = None if domain_text is None else frozenset()
        return program, ground(
            program, domain_given, grounding_mode, max_rules, chosen, assignments
        )
    if assignments:
        ground(program, None, grounding_mode, max_rules, chosen, assignments)  # refuses them
    check_intervals(program, max_rules)
    universe = resolve_universe(program, universe_kind, max_rules).terms
    domain = resolve_domain(program, domain_text, universe=universe)
    return program, ground(
        program, universe if domain is None else domain, grounding_mode, max_rules
    )


def symbols(atoms: Iterable[Symbol]) -> list[str]:
    """Atoms as sorted clingo-syntax strings (clingo's term order)."""
    return [str(atom) for atom in sorted(atoms)]


__all__ = [
    "ASSIGNMENT",
    "AUTO",
    "PART",
    "STDIN",
    "STDIN_NAME",
    "ModeChoice",
    "assign_option",
    "domain_option",
    "engine_mode_option",
    "ground_from_options",
    "max_rules_option",
    "mode_option",
    "part_option",
    "program_arguments",
    "read_program",
    "resolve_domain",
    "resolve_mode",
    "symbols",
]
