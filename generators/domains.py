"""Random sets of constants D ⊆ HU(Π).

A domain is drawn as a subset of the sorted Herbrand universe; it shrinks
towards the smallest set (by default one constant, the first one). Empty sets
are allowed only when asked for (``min_size=0``): the reduction checker, like
the CLI, refuses an empty D.

>>> from reduction_lab.syntax import parse_program
>>> program = parse_program("f(a). f(b). g(a,b). :- g(X,Y), f(X), f(Y).")
>>> sorted(map(str, random_domain(1, program))) in (["a"], ["b"], ["a", "b"])
True
"""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass

from clingo import Symbol
from hypothesis import strategies as st

from reduction_lab.generators.choices import Chooser, DrawChooser, RandomChooser
from reduction_lab.generators.construction import build_program
from reduction_lab.generators.shapes import ProgramShape
from reduction_lab.generators.specs import ProgramSpec
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.syntax import Program


def build_domain(
    chooser: Chooser, universe: Collection[Symbol], min_size: int = 1
) -> frozenset[Symbol]:
    """A subset of ``universe`` with at least ``min_size`` constants (when it has them)."""
    constants = sorted(universe)
    if not constants:
        return frozenset()
    low = min(min_size, len(constants))
    # Each constant is kept or left out; the first `low` kept ones are forced.
    chosen = [c for c in constants if chooser.flag(0.5)]
    for constant in constants:
        if len(chosen) >= low:
            break
        if constant not in chosen:
            chosen.append(constant)
    return frozenset(chosen)


def random_domain(seed: int, program: Program, min_size: int = 1) -> frozenset[Symbol]:
    """The random D ⊆ HU(Π) of a seed."""
    return build_domain(RandomChooser.from_seed(seed), herbrand_universe(program), min_size)


def domains(
    universe: Collection[Symbol], min_size: int = 1
) -> st.SearchStrategy[frozenset[Symbol]]:
    """Hypothesis strategy for subsets of ``universe`` (shrinks to the smallest)."""

    @st.composite
    def strategy(draw: st.DrawFn) -> frozenset[Symbol]:
        return build_domain(DrawChooser(draw), universe, min_size)

    return strategy()


@dataclass(frozen=True)
class ProgramWithDomain:
    """A random program and a random D ⊆ HU(Π)."""

    spec: ProgramSpec
    domain: frozenset[Symbol]

    def program(self) -> Program:
        return self.spec.program()

    def domain_text(self) -> str:
        return ", ".join(str(c) for c in sorted(self.domain))

    def __repr__(self) -> str:
        return f"ProgramWithDomain<{self.spec!r} D={{{self.domain_text()}}}>"


def build_program_with_domain(
    chooser: Chooser, shape: ProgramShape, min_size: int = 1
) -> ProgramWithDomain:
    spec = build_program(chooser, shape)
    universe = herbrand_universe(spec.program())
    return ProgramWithDomain(spec, build_domain(chooser, universe, min_size))


def random_program_with_domain(
    seed: int, shape: ProgramShape, min_size: int = 1
) -> ProgramWithDomain:
    """The random (Π, D) of a seed."""
    return build_program_with_domain(RandomChooser.from_seed(seed), shape, min_size)


def programs_with_domains(
    shape: ProgramShape, min_size: int = 1
) -> st.SearchStrategy[ProgramWithDomain]:
    """Hypothesis strategy for (Π, D) pairs, both shrinking."""

    @st.composite
    def strategy(draw: st.DrawFn) -> ProgramWithDomain:
        return build_program_with_domain(DrawChooser(draw), shape, min_size)

    return strategy()
