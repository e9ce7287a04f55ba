"""The click parameter types of the command line, each flag's value parsed once.

Each type turns a flag's text into a typed value (a float of seconds, a tuple of
:class:`Property` or :class:`Variant` records, a :class:`SkeletonSource`, a
``dask://`` address) or fails with a one-line usage error naming the flag.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import click

from reduction_lab.errors import ReductionLabError
from reduction_lab.jobs import Executor
from reduction_lab.planning.variants import Variant, parse_variants
from reduction_lab.reductions.domain_closure import parse_relation
from reduction_lab.reductions.verdicts import Property

MAX_SECONDS = 86_400.0
"""The largest ``--timeout`` (one day): any budget is finite, positive and at most this."""

CLINGO_INT_MAX = 2**31 - 1
"""clingo reads counts such as the number of models as a 32-bit signed integer."""

MAX_COUNT = CLINGO_INT_MAX
"""The largest value of any count flag (a limit, a number of samples, rules or SAT calls):
clingo's own 32-bit counts, the widest clingo itself takes; a run asked for more work than
that would not end anyway, so the flag refuses it instead of starting."""

MAX_WORKERS = 1024
"""The most worker processes ``--workers`` starts: a fixed bound, not one computed from
``os.cpu_count()``, so that a command line (and a test) means the same on every machine;
1024 is Linux's default soft limit on open files, and each local worker holds pipes to
its parent, so more could not be started under the default limits anyway."""

MAX_TMAX = CLINGO_INT_MAX
"""The longest plan ``--tmax`` may ask for: the planner's time steps ``0..T_max`` are
clingo numbers (``step(t)``), 32-bit signed integers."""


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


def count(minimum: int = 1, maximum: int = MAX_COUNT) -> click.IntRange:
    """An integer in ``[minimum, maximum]``: every count flag has a finite range (at most
    :data:`MAX_COUNT` unless a tighter bound is given), which ``--help`` shows."""
    return click.IntRange(min=minimum, max=maximum)


POSITIVE = count(1)
"""A positive count (a limit, a number of samples, rules or SAT calls), at most
:data:`MAX_COUNT`."""

NON_NEGATIVE = count(0)
"""A count that may be 0 (perturbed scripts per instance), at most :data:`MAX_COUNT`."""

CLINGO_COUNT = count(0, CLINGO_INT_MAX)
"""A count clingo takes as a 32-bit integer, 0 meaning all (``models -n``)."""

WORKERS = count(1, MAX_WORKERS)
"""A number of local worker processes, at most :data:`MAX_WORKERS`."""

PLAN_LENGTH = count(0, MAX_TMAX)
"""A plan length (``--tmax``), 0 to :data:`MAX_TMAX`."""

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
    """A skeleton plan given as text or as FILE: an existing file is read (as UTF-8; a
    byte that is not is an error at its line and column); a value that looks like a path
    but names no file is "no such file", not a malformed item. Blank text is passed on:
    a skeleton without items is refused where it is parsed, whatever its form."""

    name = "skeleton"

    def get_metavar(self, param: click.Parameter, ctx: click.Context | None = None) -> str:
        return "TEXT|FILE"

    def convert(
        self, value: Any, param: click.Parameter | None, ctx: click.Context | None
    ) -> SkeletonSource:
        from reduction_lab.virtualhome import files

        if isinstance(value, SkeletonSource):
            return value
        text = str(value)
        flag = param.opts[0] if param is not None and param.opts else "--skeleton"
        path = Path(text)
        if not text.strip():
            return SkeletonSource(text, flag)
        if path.is_file():
            try:
                return SkeletonSource(files.read_text(path), text)
            except ReductionLabError as error:
                self.fail(str(error), param, ctx)
        if path.exists():
            self.fail(f"{text}: not a file", param, ctx)
        if _looks_like_path(text):
            self.fail(f"{text}: no such file", param, ctx)
        return SkeletonSource(text.replace("\\n", "\n"), flag)


SKELETON = SkeletonSpec()


class DaskAddress(click.ParamType):
    """``dask://HOST:PORT``: the scheduler of an existing Dask distributed cluster, checked
    by :meth:`reduction_lab.jobs.Executor.parse`."""

    name = "dask-address"

    def get_metavar(self, param: click.Parameter, ctx: click.Context | None = None) -> str:
        return "dask://HOST:PORT"

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> str:
        text = str(value)
        try:
            Executor.parse(text)  # the one rule, kept with the executor it configures
        except ValueError as error:
            self.fail(str(error), param, ctx)
        return text


DASK_ADDRESS = DaskAddress()
