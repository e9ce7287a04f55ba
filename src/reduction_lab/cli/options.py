"""The vocabulary of the command line: every flag's type and option, defined once.

A flag is parsed and validated here, at the CLI edge, by a click parameter type;
a bad value is a one-line usage error naming the flag, before any file is read.
The commands take the parsed values (floats, :class:`Property` tuples,
:class:`Variant` tuples, :class:`SkeletonSource` records) and pass them down.
Library errors name the library's parameter (``ReductionLabError.parameter``);
:func:`error_text` renders it as the flag (:data:`PARAMETER_FLAGS`).
"""

from __future__ import annotations

import json
import math
import re
import sys
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

import click
from clingo import Symbol

from reduction_lab.errors import ReductionLabError
from reduction_lab.ground_program import GroundingMode, GroundProgram
from reduction_lab.grounding import DEFAULT_MAX_GROUND_RULES, ground
from reduction_lab.herbrand import herbrand_universe, parse_domain
from reduction_lab.planning.variants import Variant, parse_variants
from reduction_lab.reductions.domain_closure import parse_relation
from reduction_lab.reductions.verdicts import Property
from reduction_lab.syntax import Program, load_program, parse_program

F = TypeVar("F", bound=Callable[..., Any])

MAX_SECONDS = 86_400.0
"""The largest ``--timeout`` (one day): any budget is finite, positive and at most this."""

CLINGO_INT_MAX = 2**31 - 1
"""clingo reads counts such as the number of models as a 32-bit signed integer."""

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
}
"""The flag of each library parameter that a :class:`ReductionLabError` may name."""


def error_text(error: ReductionLabError) -> str:
    """The one-line message of a library error, its parameter rendered as the flag."""
    if error.parameter is None:
        return str(error)
    flag = PARAMETER_FLAGS.get(error.parameter, error.parameter)
    where = "" if error.location is None else f"{error.location}: "
    return f"{where}{flag}: {error.message}"


# --- parameter types ---------------------------------------------------------------


class Seconds(click.ParamType):
    """A duration: a finite number of seconds, more than 0 and at most :data:`MAX_SECONDS`.

    ``inf``, ``nan``, ``1e300``, ``0`` and negative numbers are usage errors.
    """

    name = "seconds"

    def get_metavar(self, param: click.Parameter, ctx: click.Context | None = None) -> str:
        return "SECONDS"

    def convert(
        self, value: Any, param: click.Parameter | None, ctx: click.Context | None
    ) -> float:
        if isinstance(value, float | int) and not isinstance(value, bool):
            number = float(value)
        else:
            try:
                number = float(str(value).strip())
            except ValueError:
                self.fail(f"{value!r} is not a number of seconds", param, ctx)
        if not math.isfinite(number):
            self.fail(f"give a finite number of seconds, not {value}", param, ctx)
        if number <= 0:
            self.fail(f"give more than 0 seconds, not {value}", param, ctx)
        if number > MAX_SECONDS:
            self.fail(f"{value} s is more than one day ({MAX_SECONDS:g} s)", param, ctx)
        return number


SECONDS = Seconds()


def count(minimum: int = 1, maximum: int | None = None) -> click.IntRange:
    """An integer in ``[minimum, maximum]`` (no upper bound when ``maximum`` is ``None``)."""
    return click.IntRange(min=minimum, max=maximum)


POSITIVE = count(1)
"""A positive integer (a limit, a number of processes, a number of samples)."""

CLINGO_COUNT = count(0, CLINGO_INT_MAX)
"""A count clingo takes as a 32-bit integer, 0 meaning all (``models -n``)."""

_PROPERTY_NAMES = ", ".join(str(p) for p in Property)


def parse_properties(text: str) -> tuple[Property, ...]:
    """``admissible,safe`` as properties, in the order given, without repeats."""
    names = [name.strip() for name in text.split(",") if name.strip()]
    if not names:
        raise ReductionLabError(f"no property given (choose from {_PROPERTY_NAMES})")
    chosen: list[Property] = []
    for name in names:
        try:
            prop = Property(name)
        except ValueError:
            raise ReductionLabError(
                f"unknown property '{name}' (choose from {_PROPERTY_NAMES})"
            ) from None
        if prop not in chosen:
            chosen.append(prop)
    return tuple(chosen)


class _Parsed(click.ParamType):
    """A parameter type from a parser that raises :class:`ReductionLabError`."""

    def parse(self, text: str) -> Any:
        raise NotImplementedError

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> Any:
        if not isinstance(value, str):
            return value  # already parsed (a default given as a parsed value)
        try:
            return self.parse(value)
        except ReductionLabError as error:
            self.fail(error.message, param, ctx)


class PropertyList(_Parsed):
    """``P1,P2,...``: properties of a reduction (admissible, safe, loop-admissible, ...)."""

    name = "properties"

    def get_metavar(self, param: click.Parameter, ctx: click.Context | None = None) -> str:
        return "P1,P2,..."

    def parse(self, text: str) -> tuple[Property, ...]:
        return parse_properties(text)


PROPERTIES = PropertyList()


class VariantList(_Parsed):
    """``V1,V2,...``: variants of the paper (full, -S, -R, ...), by
    :func:`reduction_lab.planning.variants.parse_variants`."""

    name = "variants"

    def get_metavar(self, param: click.Parameter, ctx: click.Context | None = None) -> str:
        return "V1,V2,..."

    def parse(self, text: str) -> tuple[Variant, ...]:
        return parse_variants(text)


VARIANTS = VariantList()


class RelationSignature(_Parsed):
    """``NAME/2``: a binary relation of facts (the ℛ of D*)."""

    name = "relation"

    def get_metavar(self, param: click.Parameter, ctx: click.Context | None = None) -> str:
        return "NAME/2"

    def parse(self, text: str) -> tuple[str, int]:
        return parse_relation(text)


RELATION = RelationSignature()


@dataclass(frozen=True)
class SkeletonSource:
    """A skeleton plan's text and the name its errors use (the file, or the flag)."""

    text: str
    filename: str


_PATH_LIKE = re.compile(r"[\w.~/\\-]+")


def _looks_like_path(value: str) -> bool:
    """A single word of path characters with a directory separator or a file suffix
    (``plans/wash.txt``, ``wash.json``); skeleton items have brackets or parentheses."""
    return bool(_PATH_LIKE.fullmatch(value)) and (
        "/" in value or "\\" in value or bool(re.search(r"\.[A-Za-z]\w*$", value))
    )


class SkeletonSpec(click.ParamType):
    """A skeleton plan given as text or as FILE: an existing file is read; a value that
    looks like a path but names no file is "no such file", not a malformed item."""

    name = "skeleton"

    def get_metavar(self, param: click.Parameter, ctx: click.Context | None = None) -> str:
        return "TEXT|FILE"

    def convert(
        self, value: Any, param: click.Parameter | None, ctx: click.Context | None
    ) -> SkeletonSource:
        if isinstance(value, SkeletonSource):
            return value
        text = str(value)
        path = Path(text)
        if path.is_file():
            try:
                content = path.read_text(encoding="utf-8")
            except (OSError, UnicodeDecodeError) as error:
                self.fail(f"{text}: cannot read: {error}", param, ctx)
            source = SkeletonSource(content, text)
        elif path.exists():
            self.fail(f"{text}: not a file", param, ctx)
        elif _looks_like_path(text):
            self.fail(f"{text}: no such file", param, ctx)
        else:
            flag = param.opts[0] if param is not None and param.opts else "--skeleton"
            source = SkeletonSource(text.replace("\\n", "\n"), flag)
        if not source.text.strip():
            self.fail(f"{source.filename}: the skeleton is empty", param, ctx)
        return source


SKELETON = SkeletonSpec()


class DaskAddress(click.ParamType):
    """``dask://HOST:PORT``: the scheduler of an existing Dask distributed cluster."""

    name = "dask-address"

    def get_metavar(self, param: click.Parameter, ctx: click.Context | None = None) -> str:
        return "dask://HOST:PORT"

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> str:
        text = str(value)
        host, _, port = text.removeprefix("dask://").rpartition(":")
        if not text.startswith("dask://") or not host or not port.isdigit():
            self.fail("expected dask://HOST:PORT", param, ctx)
        return text


DASK_ADDRESS = DaskAddress()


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


class _AliasedOption(click.Option):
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
            cls=_AliasedOption,
            hidden_aliases=("--jobs",),
            type=POSITIVE,
            default=1,
            show_default=True,
            help="Worker processes.",
        )(function)

    return decorate


def processes_option(flag: str) -> Callable[[F], F]:
    """The number of worker processes under ``flag`` (superseded by :func:`workers_option`)."""

    def decorate(function: F) -> F:
        return click.option(
            flag, type=POSITIVE, default=1, show_default=True, help="Worker processes."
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
        parse_program(sys.stdin.read(), STDIN_NAME) if path == STDIN else load_program([path])
        for path in paths
    ]
    return Program(
        tuple(rule for part in parts for rule in part.rules),
        tuple(definition for part in parts for definition in part.definitions),
        tuple(STDIN_NAME if path == STDIN else path for path in paths),
    )


def resolve_domain(
    program: Program,
    domain_text: str | None,
    flag: str = "--domain",
    universe: frozenset[Symbol] | None = None,
) -> frozenset[Symbol] | None:
    """Parse --domain against HU(Π); ``None`` (meaning HU(Π)) when the flag is absent."""
    if domain_text is None:
        return None
    return parse_domain(
        domain_text, herbrand_universe(program) if universe is None else universe, flag
    )


def ground_from_options(
    files: Iterable[str], domain_text: str | None, mode: GroundingMode, max_rules: int
) -> tuple[Program, GroundProgram]:
    """Π and Π|_D, HU(Π) computed once."""
    program = read_program(files)
    universe = herbrand_universe(program)
    domain = resolve_domain(program, domain_text, universe=universe)
    return program, ground(program, universe if domain is None else domain, mode, max_rules)


def symbols(atoms: Iterable[Symbol]) -> list[str]:
    """Atoms as sorted clingo-syntax strings (clingo's term order)."""
    return [str(atom) for atom in sorted(atoms)]


def emit_json(data: object) -> None:
    json.dump(data, sys.stdout, indent=2, ensure_ascii=False)
    sys.stdout.write("\n")
