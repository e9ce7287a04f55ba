"""Random sets of constants D ⊆ HU(Π).

A domain is drawn as a subset of the sorted Herbrand universe; it shrinks
towards the smallest set (by default one constant, the first one). Empty sets
are allowed only when asked for (``min_size=0``): the reduction checker, like
the CLI, refuses an empty D. A directed shape (``domain_bias="outside-facts"``)
draws a strict subset that leaves out a constant of a fact
(:func:`build_strict_domain`), so that Π|_D loses the instances over it.

>>> from reduction_lab.syntax import parse_program
>>> program = parse_program("f(a). f(b). g(a,b). :- g(X,Y), f(X), f(Y).")
>>> sorted(map(str, random_domain(1, program))) in (["a"], ["b"], ["a", "b"])
True
"""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass

from clingo import Symbol, parse_term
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


def build_strict_domain(
    chooser: Chooser,
    universe: Collection[Symbol],
    outside: Collection[Symbol] = (),
    min_size: int = 1,
) -> frozenset[Symbol]:
    """A strict subset of ``universe`` that leaves out one constant of ``outside`` (any
    constant when none of ``outside`` is in the universe), the others kept or left out
    as by :func:`build_domain`; the whole universe when it has fewer than two constants
    (a non-empty D cannot be a strict subset then)."""
    constants = sorted(universe)
    if len(constants) < 2 or min_size >= len(constants):
        return build_domain(chooser, universe, min_size)
    candidates = sorted(set(outside) & set(constants)) or constants
    left_out = chooser.choice(candidates)
    rest = [c for c in constants if c != left_out]
    return build_domain(chooser, rest, min_size)


def fact_constants(spec: ProgramSpec) -> frozenset[Symbol]:
    """The constants of the facts of a program."""
    names = {a for rule in spec.rules if rule.is_fact and rule.head for a in rule.head.arguments}
    return frozenset(parse_term(name) for name in names)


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
    """A random program of ``shape`` and a D drawn by its ``domain_bias``."""
    spec = build_program(chooser, shape)
    universe = herbrand_universe(spec.program())
    if shape.domain_bias == "outside-facts":
        domain = build_strict_domain(chooser, universe, fact_constants(spec), min_size)
    else:
        domain = build_domain(chooser, universe, min_size)
    return ProgramWithDomain(spec, domain)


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
