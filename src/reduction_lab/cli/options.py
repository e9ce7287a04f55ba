"""The vocabulary of the command line: every flag's type and option, defined once.

A flag is parsed and validated at the CLI edge, by a click parameter type; a bad value
is a one-line usage error naming the flag, before any file is read. The commands take
the parsed values (floats, :class:`Property` tuples, :class:`Variant` tuples,
:class:`SkeletonSource` records) and pass them down. The vocabulary is split by concept:

* :mod:`reduction_lab.cli.params`: the parameter types and their ranges;
* :mod:`reduction_lab.cli.program_options`: the program input (``PROG.lp...``,
  ``--domain``, ``--mode``, ``--max-ground-rules``) and reading it;
* :mod:`reduction_lab.cli.messages`: the error lines (a library parameter as its flag);
* this module: the options of runs and their output (``--timeout``, ``--format``,
  ``--workers``, ``--limit``, ``--sample``, ``--seed``, ``--data-dir``).

Everything is re-exported here, so that a command module imports its whole vocabulary
from one place.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Callable
from enum import StrEnum
from typing import Any, TypeVar

import click

from reduction_lab.cli.messages import (
    ERROR_PREFIX,
    PARAMETER_FLAGS,
    error_text,
    usage_error_text,
)
from reduction_lab.cli.params import (
    CLINGO_COUNT,
    CLINGO_INT_MAX,
    DASK_ADDRESS,
    MAX_COUNT,
    MAX_SECONDS,
    MAX_TMAX,
    MAX_WORKERS,
    NON_NEGATIVE,
    PLAN_LENGTH,
    POSITIVE,
    PROPERTIES,
    RELATION,
    SECONDS,
    SKELETON,
    VARIANTS,
    WORKERS,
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
from reduction_lab.cli.program_options import (
    STDIN,
    STDIN_NAME,
    domain_option,
    ground_from_options,
    max_rules_option,
    mode_option,
    program_arguments,
    read_program,
    resolve_domain,
    symbols,
)
from reduction_lab.cli.universe import resolve_universe, universe_option

F = TypeVar("F", bound=Callable[..., Any])


def examples(*lines: str) -> str:
    """A ``--help`` epilog of example command lines, each after ``reduction-lab``."""
    return "\b\nExamples:\n" + "".join(f"  reduction-lab {line}\n" for line in lines)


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


class Format(StrEnum):
    """A command's ``--format``."""

    TEXT = "text"  # for a reader
    JSON = "json"  # for a program: one JSON document on stdout
    DOT = "dot"  # Graphviz (``graph``)


def format_option(*choices: Format) -> Callable[[F], F]:
    """``--format``: ``text`` first and the default, then ``json`` (then any other),
    parsed into a :class:`Format`."""
    if choices[:2] != (Format.TEXT, Format.JSON):
        raise ValueError(f"--format choices start with text, json; got {choices}")

    def decorate(function: F) -> F:
        return click.option(
            "--format",
            "output_format",
            type=click.Choice([choice.value for choice in choices]),
            default=choices[0].value,
            show_default=True,
            callback=lambda _ctx, _param, value: Format(value),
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
            type=WORKERS,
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


def emit_json(data: object) -> None:
    json.dump(data, sys.stdout, indent=2, ensure_ascii=False)
    sys.stdout.write("\n")


__all__ = [
    "CLINGO_COUNT",
    "CLINGO_INT_MAX",
    "DASK_ADDRESS",
    "ERROR_PREFIX",
    "MAX_COUNT",
    "MAX_SECONDS",
    "MAX_TMAX",
    "MAX_WORKERS",
    "NON_NEGATIVE",
    "PARAMETER_FLAGS",
    "PLAN_LENGTH",
    "POSITIVE",
    "PROPERTIES",
    "RELATION",
    "SECONDS",
    "SKELETON",
    "STDIN",
    "STDIN_NAME",
    "VARIANTS",
    "WORKERS",
    "AliasedOption",
    "DaskAddress",
    "Format",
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
