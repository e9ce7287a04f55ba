"""Hypothesis strategies for property tests of claims about grounding reductions.

The same generators as ``reduction-lab verify`` (:mod:`reduction_lab.generators`), for a
user's own pytest suite: random safe normal programs of the paper's fragment (facts,
rules and constraints with default negation and comparisons), sets D ⊆ HU(Π) of
constants, (Π, D) pairs, and small planning problems with a skeleton plan in the
encoding of the paper's Listing. Every strategy shrinks to the simplest input (fewer
rules and literals, the first constant), so a failing test reports a small program.

* :func:`programs`, :func:`program_texts`, :func:`program_specs`: a program Π (parsed,
  as clingo text, or as the readable :class:`~reduction_lab.generators.specs.ProgramSpec`);
  ``shape`` is a :class:`ProgramShape` or ``"uniform"``, ``"positive"`` (loops),
  ``"negative"`` (even negative cycles), keyword arguments override its fields;
* :func:`domains`: a set D ⊆ HU(Π), of a program or of a given universe;
* :func:`programs_with_domains`: a :class:`ProgramWithDomain` (``.program()``, ``.domain``);
* :func:`planning_problems`: a :class:`PlanningProblem` (``.program()`` is Π ∪ Π_P).

>>> from hypothesis import given, settings, strategies as st
>>> from reduction_lab.herbrand import herbrand_universe
>>> @settings(max_examples=20, database=None, deadline=None)
... @given(st.data())
... def test_d_is_inside_the_herbrand_universe(data):
...     program = data.draw(programs("positive", max_rules=3))
...     domain = data.draw(domains(program))
...     assert domain <= herbrand_universe(program)
>>> test_d_is_inside_the_herbrand_universe()
>>> @settings(max_examples=10, database=None, deadline=None)
... @given(programs_with_domains())
... def test_pairs(pair):
...     assert pair.domain <= herbrand_universe(pair.program())
>>> test_pairs()
"""

from __future__ import annotations

from collections.abc import Collection

from clingo import Symbol
from hypothesis import strategies as st

from reduction_lab.generators import domains as _domains
from reduction_lab.generators import planning as _planning
from reduction_lab.generators.domains import ProgramWithDomain
from reduction_lab.generators.planning import MAX_HORIZON, PlanningProblem
from reduction_lab.generators.programs import (
    SHAPES,
    ProgramShape,
    ProgramSpec,
    program_specs,
    program_texts,
    programs,
)
from reduction_lab.generators.shapes import resolve_shape
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.syntax import Program


def domains(
    of: Program | Collection[Symbol], min_size: int = 1
) -> st.SearchStrategy[frozenset[Symbol]]:
    """Sets D ⊆ HU(Π) with at least ``min_size`` constants (shrinking to the first one).

    ``of`` is a program (D is drawn from its Herbrand universe) or the universe itself.
    ``min_size=0`` allows D = ∅, which the reduction checker refuses; D is ∅ anyway
    when HU(Π) is (a program without constants): ``assume(domain)`` skips those.
    """
    universe = herbrand_universe(of) if isinstance(of, Program) else of
    return _domains.domains(universe, min_size)


def programs_with_domains(
    shape: ProgramShape | str | None = None, min_size: int = 1, **overrides: object
) -> st.SearchStrategy[ProgramWithDomain]:
    """(Π, D) pairs, both shrinking: Π of ``shape`` (as for :func:`programs`), D ⊆ HU(Π)
    (∅ when HU(Π) is, as for :func:`domains`)."""
    return _domains.programs_with_domains(resolve_shape(shape, overrides), min_size)


def planning_problems(
    max_objects: int = 3, max_horizon: int = MAX_HORIZON
) -> st.SearchStrategy[PlanningProblem]:
    """Planning problems with a skeleton plan (shrinking to one object, ``find o1``,
    horizon 1); ``problem.program()`` is the encoding Π ∪ Π_P of the paper's Listing,
    ``problem.closure(universe)`` the paper's D*."""
    return _planning.problems(max_objects, max_horizon)


__all__ = [
    "SHAPES",
    "PlanningProblem",
    "ProgramShape",
    "ProgramSpec",
    "ProgramWithDomain",
    "domains",
    "planning_problems",
    "program_specs",
    "program_texts",
    "programs",
    "programs_with_domains",
]
