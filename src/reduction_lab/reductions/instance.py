"""A reduction instance: Π, a set D ⊆ HU(Π), and the two ground programs compared.

Every check compares ``full`` = Π|_HU(Π) with ``reduced`` = Π|_D, both grounded
in the same mode (see :mod:`reduction_lab.grounding`). In ``exact`` mode
Π|_D ⊆ Π|_HU(Π) rule by rule, as the paper assumes.

An extended program (aggregates, conditional literals, disjunction, ...:
:data:`reduction_lab.syntax.TRANSLATED`) has no Π|_D in the paper's sense, so none of
Definitions 1–3 is decided for it: :func:`refuse_extended` says so, with the reason.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import cached_property

from clingo import Symbol

from reduction_lab.dependency_graph import DependencyGraph, dependency_graph
from reduction_lab.errors import DomainError, UnsupportedConstructError
from reduction_lab.ground_program import GroundingMode, GroundProgram
from reduction_lab.grounding import DEFAULT_MAX_GROUND_RULES, ground
from reduction_lab.herbrand import describe_universe, herbrand_universe
from reduction_lab.syntax import Program


@dataclass(frozen=True)
class ReductionInstance:
    """Π with D ⊆ HU(Π), and Π|_HU(Π) (``full``) and Π|_D (``reduced``)."""

    program: Program
    domain: frozenset[Symbol]
    universe: frozenset[Symbol]
    mode: GroundingMode
    full: GroundProgram
    reduced: GroundProgram

    @cached_property
    def full_graph(self) -> DependencyGraph:
        """G_Π, the positive dependency graph of Π|_HU(Π)."""
        return dependency_graph(self.full)

    @cached_property
    def reduced_graph(self) -> DependencyGraph:
        """The positive dependency graph of Π|_D (G_Π itself when Π|_D is Π|_HU(Π))."""
        if self.reduced is self.full:
            return self.full_graph
        return dependency_graph(self.reduced)


EXTENDED_REFUSAL = (
    "{construct} is not supported by check and reduce: Definitions 1-3 (admissible, safe, "
    "loop-admissible) compare Π|_D with Π|_HU(Π), and the paper defines Π|_D for normal and "
    "choice rules only, so all three are undecided for this program (docs/definitions.md)"
)


def refuse_extended(program: Program) -> None:
    """Refuse an extended program for the reduction checker, at its first extension."""
    if program.extended:
        construct, location = program.extensions[0]
        raise UnsupportedConstructError(EXTENDED_REFUSAL.format(construct=construct), location)


def validate_domain(
    domain: Iterable[Symbol], universe: frozenset[Symbol], parameter: str = "domain"
) -> frozenset[Symbol]:
    """D as a set, after checking it is non-empty and inside HU(Π); errors name
    ``parameter`` (the caller's name for D)."""
    constants = frozenset(domain)
    if not constants:
        raise DomainError("the domain is empty (give at least one constant)", parameter=parameter)
    outside = sorted(constants - universe)
    if outside:
        raise DomainError(
            f"{', '.join(map(str, outside))} not in HU(Π) = {describe_universe(universe)}",
            parameter=parameter,
        )
    return constants


def prepare_instance(
    program: Program,
    domain: Iterable[Symbol],
    mode: GroundingMode = GroundingMode.EXACT,
    max_rules: int = DEFAULT_MAX_GROUND_RULES,
    *,
    universe: frozenset[Symbol] | None = None,
) -> ReductionInstance:
    """Ground Π over HU(Π) and over D (raises the engine's errors on bad input).

    ``universe`` is HU(Π) when the caller has computed it already (it is computed
    once, here, otherwise).
    """
    refuse_extended(program)
    if universe is None:
        universe = herbrand_universe(program)
    constants = validate_domain(domain, universe)
    full = ground(program, universe, mode, max_rules)
    reduced = ground(program, constants, mode, max_rules)
    return ReductionInstance(program, constants, universe, mode, full, reduced)
