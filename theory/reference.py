"""Independent references for the reduction notions, through answer-set oracles only.

These do not use the reduction checker (:mod:`reduction_lab.reductions`); the
theory suite cross-checks the two. They rest on two observations, each
property-tested against enumeration in ``tests/test_theory_reference.py``:

* **Condition 1 of loop-admissibility is an answer-set question.** For an answer
  set I_D of Π|_D there is an I′ with I_D ∪ I′ ⊨ Π|_HU(Π) and LF(L′, Π) for
  every loop L′ ⊆ I′ iff the program Π|_HU(Π) ∪ {a. | a ∈ I_D} has an answer
  set. (I′ may be taken disjoint from I_D; a loop meeting I_D has the fact of
  one of its atoms as a true external support; the other loops have the same
  external supports in both programs; then Theorem 1.)
* **Condition 2 only needs singletons as L′.** If R⁻(L′, Π|_D) ≠ ∅ then some
  r has head h ∈ L′ and body⁺(r) ∩ L′ = ∅, so r ∈ R⁻({h}, Π|_D). Hence
  condition 2 fails iff some loop L of Π that is not a loop of Π|_D contains
  an atom h of Π|_D with a rule h ← B in Π|_D, h ∉ B⁺.

Admissible and safe are evaluated by enumerating the answer sets of both
ground programs with clingo.
"""

from __future__ import annotations

from collections.abc import Iterable
from functools import lru_cache

import clingo
from clingo import Symbol

from reduction_lab.dependency_graph import dependency_graph, is_nontrivial
from reduction_lab.dependency_graph import strongly_connected_components as sccs
from reduction_lab.ground_program import GroundProgram, GroundRule
from reduction_lab.loops import is_loop, loops_in_component
from reduction_lab.semantics import Oracle, answer_sets
from reduction_lab.semantics.clingo_oracle import load_into_backend

LOOP_LIMIT = 20_000
"""Condition 2 enumerates the loops of non-trivial SCCs; beyond this it gives up."""


class TooManyLoops(Exception):
    """Condition 2 would enumerate more than :data:`LOOP_LIMIT` loops."""


@lru_cache(maxsize=8)
def all_answer_sets(program: GroundProgram) -> list[frozenset[Symbol]]:
    """Every answer set, from clingo (memoised: the claims of a family ask repeatedly)."""
    return sorted(answer_sets(program, Oracle.CLINGO), key=sorted)


def has_answer_set(program: GroundProgram) -> bool:
    return next(iter(answer_sets(program, Oracle.CLINGO, limit=1)), None) is not None


def with_rules(program: GroundProgram, extra: Iterable[GroundRule]) -> GroundProgram:
    return GroundProgram.from_rules([*program.rules, *extra], program.domain, program.mode)


def unextendable(full: GroundProgram, reduced: GroundProgram) -> frozenset[Symbol] | None:
    """An answer set of Π|_D in no answer set of Π|_HU(Π) (admissibility fails), or None.

    Π|_HU(Π) is loaded into clingo once; "some answer set contains I_D" is a solve under
    the assumptions a (a ∈ I_D), which is clingo's meaning of adding ``:- not a.`` for
    each a ∈ I_D (one solve per answer set of Π|_D, not one grounding).
    """
    atoms = set(full.atoms)
    smalls = all_answer_sets(reduced)
    if not smalls:
        return None
    control = clingo.Control(["--warn=none"])
    literals = load_into_backend(full, control)
    for small in smalls:
        if not small <= atoms:
            return small
        assumptions = [literals[a] for a in sorted(small)]
        if not control.solve(assumptions=assumptions).satisfiable:
            return small
    return None


def uncovered(full: GroundProgram, reduced: GroundProgram) -> frozenset[Symbol] | None:
    """An answer set of Π|_HU(Π) containing no answer set of Π|_D, or None."""
    smalls = all_answer_sets(reduced)
    for answer in all_answer_sets(full):
        if not any(small <= answer for small in smalls):
            return answer
    return None


def is_admissible(full: GroundProgram, reduced: GroundProgram) -> bool:
    return unextendable(full, reduced) is None


def is_safe(full: GroundProgram, reduced: GroundProgram) -> bool:
    return is_admissible(full, reduced) and uncovered(full, reduced) is None


def supporting_negatives(reduced: GroundProgram, answer: frozenset[Symbol]) -> frozenset[Symbol]:
    """The atoms under ``not`` in the rules of Π|_D whose body I_D satisfies."""
    atoms: set[Symbol] = set()
    for rule in reduced.rules:
        if set(rule.positive) <= answer and answer.isdisjoint(rule.negative):
            atoms.update(rule.negative)
    return frozenset(atoms - answer)


def completion_of(
    full: GroundProgram, answer: frozenset[Symbol], avoid: Iterable[Symbol] = ()
) -> bool:
    """Whether some J ⊇ I_D is an answer set of Π|_HU(Π) ∪ I_D (J avoiding ``avoid``)."""
    extra = [GroundRule.normal(a) for a in sorted(answer)]
    extra += [GroundRule.constraint(positive=[a]) for a in sorted(set(avoid) - answer)]
    return has_answer_set(with_rules(full, extra))


def uncompletable(
    full: GroundProgram, reduced: GroundProgram, preserve_supports: bool = False
) -> frozenset[Symbol] | None:
    """An answer set I_D of Π|_D for which condition 1 has no I′, or None.

    ``preserve_supports``: I′ must also leave true the bodies of the rules of
    Π|_D that I_D satisfies (the repaired condition 1*).
    """
    for small in all_answer_sets(reduced):
        avoid = supporting_negatives(reduced, small) if preserve_supports else frozenset()
        if not completion_of(full, small, avoid):
            return small
    return None


def loop_conflict(full: GroundProgram, reduced: GroundProgram) -> frozenset[Symbol] | None:
    """A loop L of Π violating condition 2, or None."""
    graph = dependency_graph(full)
    small_graph = dependency_graph(reduced)
    supported = {atom for rule in reduced.rules for atom in rule.head if atom not in rule.positive}
    count = 0
    for component in sccs(graph):
        if not is_nontrivial(graph, component) or len(component) == 1:
            continue  # a singleton {h} is a loop of Π|_D whenever h is an atom of it
        for loop in loops_in_component(graph, component):
            count += 1
            if count > LOOP_LIMIT:
                raise TooManyLoops(f"more than {LOOP_LIMIT} loops")
            if len(loop) > 1 and not is_loop(small_graph, loop) and loop & supported:
                return loop
    return None


def is_loop_admissible(full: GroundProgram, reduced: GroundProgram) -> bool:
    return uncompletable(full, reduced) is None and loop_conflict(full, reduced) is None
