"""The vocabulary of the command line: every flag's type and option, defined once.

A flag is parsed and validated here, at the CLI edge, by a click parameter type;
a bad value is a one-line usage error naming the flag, before any file is read.
The commands take the parsed values (floats, :class:`Property` tuples,
:class:`Variant` tuples, :class:`SkeletonSource` records) and pass them down.
The types themselves live in :mod:`reduction_lab.cli.params` and are re-exported
here, so that a command module imports its whole vocabulary from one place.
Library errors name the library's parameter (``ReductionLabError.parameter``);
:func:`error_text` renders it as the flag (:data:`PARAMETER_FLAGS`).
"""

from __future__ import annotations

import json
import re
import sys
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any, TypeVar

import click
from clingo import Symbol

from reduction_lab.cli.params import (
    CLINGO_COUNT,
    CLINGO_INT_MAX,
    DASK_ADDRESS,
    MAX_SECONDS,
    POSITIVE,
    PROPERTIES,
    RELATION,
    SECONDS,
    SKELETON,
    VARIANTS,
    DaskAddress,
    PropertyList,
    RelationSignature,
    Seconds,
    SkeletonSource,
    SkeletonSpec,
    VariantList,
    count,
    parse_properties,
)
from reduction_lab.cli.universe import resolve_universe, universe_option
from reduction_lab.errors import ReductionLabError
from reduction_lab.ground_program import GroundingMode, GroundProgram
from reduction_lab.grounding import DEFAULT_MAX_GROUND_RULES, check_intervals, ground
from reduction_lab.herbrand import herbrand_universe, parse_domain
from reduction_lab.syntax import Program, decode_program, load_program, parse_program
from reduction_lab.universe import UniverseKind

F = TypeVar("F", bound=Callable[..., Any])

STDIN = "-"
"""The program file name that means standard input, as for clingo."""

STDIN_NAME = "<stdin>"
"""How errors name a program read from standard input (``<stdin>:line:col``)."""

PARAMETER_FLAGS: dict[str, str] = {
    "domain": "--domain",
    "seed": "--seed",
    "relations": "--relation",
    "mode": "--mode",
    "max_rules": "--max-ground-rules",
    "oracle": "--oracle",
    "variant": "--variant",
    "variants": "--variants",
    "skeletons": "--skeletons",
    "out": "--out",
    "instances": "--instances",
    "workers": "--workers",
    "embeddings": "--embeddings",
    "scene": "--scene",
    "data_dir": "--data-dir",
}
"""The flag of each library parameter that a :class:`ReductionLabError` may name."""


ERROR_PREFIX = "reduction-lab: error: "
"""How every error line starts: ``reduction-lab: error: WHERE: WHAT``."""


def error_text(error: ReductionLabError) -> str:
    """The one-line message of a library error, its parameter rendered as the flag:
    ``WHERE: WHAT``, WHERE being ``file:line:col``, the flag, or what the error names."""
    if error.parameter is None:
        return str(error)
    flag = PARAMETER_FLAGS.get(error.parameter, error.parameter)
    where = "" if error.location is None else f"{error.location}: "
    return f"{where}{error.subject(flag)}: {error.message}"


_OPTION_SAYS = re.compile(r"^Option '([^']+)' (.*)$", re.DOTALL)
_CLICK_SAYS = (
    (re.compile(r"^No such command '(.*)'\.?$", re.DOTALL), "{0}: no such command"),
    (re.compile(r"^Got unexpected extra arguments? \((.*)\)$", re.DOTALL), "{0}: extra argument"),
)


def _hint(error: click.BadParameter) -> str | None:
    """The flag (or argument) a click usage error is about, without quotes."""
    if isinstance(error.param_hint, str):
        return error.param_hint.split(" / ")[0].strip("'\"")
    if error.param_hint:
        return str(next(iter(error.param_hint))).strip("'\"")
    if isinstance(error.param, click.Option) and error.param.opts:
        return max(error.param.opts, key=len)
    if isinstance(error.param, click.Argument):
        return error.param.make_metavar(error.ctx) if error.ctx else error.param.name
    return None


def _sentence(text: str) -> str:
    """click's message as a clause: one line, no final period."""
    text = " ".join(text.split())
    return text[:-1] if text.endswith(".") and not text.endswith("..") else text


def usage_error_text(error: click.UsageError) -> str:
    """The one-line ``WHERE: WHAT`` of a click usage error (bad flag value, missing or
    unknown option, extra argument), WHERE being the flag when click knows it."""
    if isinstance(error, click.MissingParameter):
        where = _hint(error)
        extra = f" ({_sentence(error.message)})" if error.message else ""
        return (
            f"{where}: missing, it is required{extra}"
            if where
            else _sentence(error.format_message())
        )
    if isinstance(error, click.BadParameter):
        where = _hint(error)
        message = _sentence(error.message)
        return f"{where}: {message}" if where else message
    if isinstance(error, click.NoSuchOption):
        close = f" (did you mean {', '.join(error.possibilities)}?)" if error.possibilities else ""
        return f"{error.option_name}: no such option{close}"
    if isinstance(error, click.BadOptionUsage):
        said = _OPTION_SAYS.match(error.message)
        if said:
            return f"{said.group(1)}: {_sentence(said.group(2))}"
        return f"{error.option_name}: {_sentence(error.message)}"
    message = _sentence(error.format_message())
    for pattern, form in _CLICK_SAYS:
        said = pattern.match(message)
        if said:
            return form.format(said.group(1))
    return message


# --- options -----------------------------------------------------------------------


def examples(*lines: str) -> str:
    """A ``--help`` epilog of example command lines, each after ``reduction-lab``."""
    return "\b\nExamples:\n" + "".join(f"  reduction-lab {line}\n" for line in lines)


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
        type=click.Choice(["exact", "clingo"]),
        default="exact",
        show_default=True,
        help="exact: the paper's Π|_D read literally; clingo: clingo's grounding guarded by D.",
    )(function)


def max_rules_option(function: F) -> F:
    return click.option(
        "--max-ground-rules",
        "max_rules",
        type=POSITIVE,
        default=DEFAULT_MAX_GROUND_RULES,
        show_default=True,
        help="Refuse ground programs larger than this.",
    )(function)


def timeout_option(scope: str, default: float | None = None) -> Callable[[F], F]:
    """``--timeout SECONDS`` (:class:`Seconds`); ``scope`` says what the time is for."""

    def decorate(function: F) -> F:
        return click.option(
            "--timeout",
            type=SECONDS,
            default=default,
            show_default=default is not None,
            help=f"{scope} (more than 0, at most {MAX_SECONDS:g} s).",
        )(function)

    return decorate


def format_option(*choices: str) -> Callable[[F], F]:
    """``--format``: ``text`` first and the default, then ``json`` (then any other)."""
    if choices[:2] != ("text", "json"):
        raise ValueError(f"--format choices start with text, json; got {choices}")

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
            metavar="DIR",
            help=f"{what} (default: $REDUCTION_LAB_DATA_DIR, else ../shared/virtualhome).",
        )(function)

    return decorate


class AliasedOption(click.Option):
    """An option whose extra names are accepted but not shown in ``--help``."""

    def __init__(self, *args: Any, hidden_aliases: tuple[str, ...] = (), **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.hidden_aliases = hidden_aliases

    def get_help_record(self, ctx: click.Context) -> tuple[str, str] | None:
        shown, self.opts = self.opts, [o for o in self.opts if o not in self.hidden_aliases]
        try:
            return super().get_help_record(ctx)
        finally:
            self.opts = shown


def workers_option(*, jobs_alias: bool = False) -> Callable[[F], F]:
    """``--workers N``: local worker processes (``--jobs`` a hidden alias when asked)."""
    names = ("--workers", "--jobs") if jobs_alias else ("--workers",)

    def decorate(function: F) -> F:
        return click.option(
            *names,
            "workers",
            cls=AliasedOption,
            hidden_aliases=("--jobs",),
            type=POSITIVE,
            default=1,
            metavar="N",
            show_default=True,
            help="Worker processes on this machine.",
        )(function)

    return decorate


def limit_option(what: str) -> Callable[[F], F]:
    """``--limit N``: only the first N ``what`` (in the order the command produces them)."""

    def decorate(function: F) -> F:
        return click.option(
            "--limit",
            type=POSITIVE,
            default=None,
            metavar="N",
            help=f"Only the first N {what} (default: all).",
        )(function)

    return decorate


def sample_option(what: str, *, limit_alias: bool = False) -> Callable[[F], F]:
    """``--sample N``: N ``what`` drawn at random with ``--seed`` (``--limit`` a hidden
    alias when asked, for the command lines written before the two were told apart)."""
    names = ("--sample", "--limit") if limit_alias else ("--sample",)

    def decorate(function: F) -> F:
        return click.option(
            *names,
            "sample",
            cls=AliasedOption,
            hidden_aliases=("--limit",),
            type=POSITIVE,
            default=None,
            metavar="N",
            help=f"Only N {what}, drawn at random with --seed (default: all).",
        )(function)

    return decorate


def seed_option(what: str) -> Callable[[F], F]:
    """``--seed N``: the random seed of ``what``."""

    def decorate(function: F) -> F:
        return click.option(
            "--seed", type=int, default=0, show_default=True, help=f"Random seed of {what}."
        )(function)

    return decorate


# --- reading programs --------------------------------------------------------------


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
    return Program(
        tuple(rule for part in parts for rule in part.rules),
        tuple(definition for part in parts for definition in part.definitions),
        tuple(STDIN_NAME if path == STDIN else path for path in paths),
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
    mode: GroundingMode,
    max_rules: int,
    universe_kind: UniverseKind = UniverseKind.REACHED,
) -> tuple[Program, GroundProgram]:
    """Π and Π|_D, the universe computed once (after the intervals are sized)."""
    program = read_program(files)
    check_intervals(program, max_rules)
    universe = resolve_universe(program, universe_kind).terms
    domain = resolve_domain(program, domain_text, universe=universe)
    return program, ground(program, universe if domain is None else domain, mode, max_rules)


def symbols(atoms: Iterable[Symbol]) -> list[str]:
    """Atoms as sorted clingo-syntax strings (clingo's term order)."""
    return [str(atom) for atom in sorted(atoms)]


def emit_json(data: object) -> None:
    json.dump(data, sys.stdout, indent=2, ensure_ascii=False)
    sys.stdout.write("\n")


__all__ = [
    "CLINGO_COUNT",
    "CLINGO_INT_MAX",
    "DASK_ADDRESS",
    "ERROR_PREFIX",
    "MAX_SECONDS",
    "POSITIVE",
    "PROPERTIES",
    "RELATION",
    "SECONDS",
    "SKELETON",
    "VARIANTS",
    "AliasedOption",
    "DaskAddress",
    "PropertyList",
    "RelationSignature",
    "Seconds",
    "SkeletonSource",
    "SkeletonSpec",
    "VariantList",
    "count",
    "data_dir_option",
    "domain_option",
    "emit_json",
    "error_text",
    "examples",
    "format_option",
    "ground_from_options",
    "limit_option",
    "max_rules_option",
    "mode_option",
    "parse_properties",
    "program_arguments",
    "read_program",
    "resolve_domain",
    "resolve_universe",
    "sample_option",
    "seed_option",
    "symbols",
    "timeout_option",
    "universe_option",
    "usage_error_text",
    "workers_option",
]
