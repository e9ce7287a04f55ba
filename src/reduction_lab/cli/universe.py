"""``--universe``: which universe the variables range over, and the note when HU(Π)
and the universe clingo reaches differ (:mod:`reduction_lab.universe`) or when clingo
would reject a rule as unsafe (:mod:`reduction_lab.safety`)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar

import click

from reduction_lab.limits import DEFAULT_MAX_GROUND_RULES
from reduction_lab.safety import unsafe_note
from reduction_lab.syntax import Program
from reduction_lab.universe import Universe, UniverseKind, program_universe

F = TypeVar("F", bound=Callable[..., Any])

__all__ = ["resolve_universe", "universe_option"]


def universe_option(function: F) -> F:
    """``--universe {reached,text}``, parsed into a :class:`UniverseKind`."""
    return click.option(
        "--universe",
        "universe_kind",
        type=click.Choice([kind.value for kind in UniverseKind]),
        default=UniverseKind.REACHED.value,
        show_default=True,
        callback=lambda _ctx, _param, value: UniverseKind(value),
        help="reached: HU(Π) and the terms clingo's grounding reaches (arithmetic, compound "
        "terms); text: HU(Π) as the paper defines it, the constants of the program text.",
    )(function)


def resolve_universe(
    program: Program, kind: UniverseKind, max_rules: int = DEFAULT_MAX_GROUND_RULES
) -> Universe:
    """The universe of Π; when the two universes differ, one note line on stderr, and one
    warning line when clingo would reject a rule as unsafe (:mod:`reduction_lab.safety`)."""
    universe = program_universe(program, kind, max_rules)
    for note in (universe.note(), unsafe_note(program)):
        if note is not None:
            click.echo(f"reduction-lab: {note}", err=True)
    return universe
