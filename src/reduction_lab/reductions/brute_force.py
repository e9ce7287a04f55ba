"""Brute-force references for tiny programs: the definitions evaluated by enumeration.

They share nothing with the SAT checks except the ground programs: answer sets
come from clingo (the ``clingo`` oracle), loops from full enumeration
(:func:`reduction_lab.loops.enumerate_loops`), and condition 1 of
loop-admissibility is tried on every subset I′ of the atoms of Π|_HU(Π)
(so I′ may share atoms with I_D here), with loop formulas checked one by one.
Condition 2 is checked on every loop L of Π and every loop L′ ⊆ L of Π|_D.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from itertools import combinations

from clingo import Symbol

from reduction_lab.errors import ReductionLabError
from reduction_lab.ground_program import GroundProgram
from reduction_lab.loops import enumerate_loops, external_supports, is_loop
from reduction_lab.reductions._results import decide
from reduction_lab.reductions.budget import Budget
from reduction_lab.reductions.instance import ReductionInstance
from reduction_lab.reductions.loop_admissible import (
    SCOPE_PROPERTIES,
    ExtensionScope,
    forbidden_atoms,
)
from reduction_lab.reductions.verdicts import (
    LoopConflict,
    Property,
    PropertyResult,
    UncompletableAnswerSet,
    UncoveredAnswerSet,
    UnextendableAnswerSet,
    Witness,
)
from reduction_lab.semantics import Oracle, answer_sets
from reduction_lab.semantics.reduct import is_model

MAX_BRUTE_FORCE_ATOMS = 16
"""Condition 1 by brute force tries 2^n sets I′; refuse larger n."""


def _answer_sets(program: GroundProgram) -> list[frozenset[Symbol]]:
    return sorted(answer_sets(program, Oracle.CLINGO), key=sorted)


def brute_unextendable(instance: ReductionInstance) -> UnextendableAnswerSet | None:
    """The first answer set of Π|_D (in sorted order) inside no answer set of Π."""
    full = _answer_sets(instance.full)
    for reduced in _answer_sets(instance.reduced):
        if not any(reduced <= answer for answer in full):
            return UnextendableAnswerSet(reduced)
    return None


def brute_uncovered(instance: ReductionInstance) -> UncoveredAnswerSet | None:
    """The first answer set of Π containing no answer set of Π|_D."""
    reduced = _answer_sets(instance.reduced)
    for answer in _answer_sets(instance.full):
        if not any(small <= answer for small in reduced):
            return UncoveredAnswerSet(answer)
    return None


def _subsets(atoms: list[Symbol]) -> Iterator[frozenset[Symbol]]:
    for size in range(len(atoms) + 1):
        for chosen in combinations(atoms, size):
            yield frozenset(chosen)


def _loop_formula_holds(
    instance: ReductionInstance, loop: frozenset[Symbol], j: frozenset[Symbol]
) -> bool:
    if not loop <= j:
        return True
    return any(
        all(a in j for a in rule.positive) and not any(a in j for a in rule.negative)
        for rule in external_supports(loop, instance.full)
    )


def brute_uncompletable(
    instance: ReductionInstance, scope: ExtensionScope = ExtensionScope.ANY
) -> UncompletableAnswerSet | None:
    """The first answer set I_D of Π|_D for which no subset I′ of Π's atoms meets condition 1."""
    forbidden = forbidden_atoms(instance.reduced, scope)
    loops = list(enumerate_loops(instance.full_graph))
    for reduced in _answer_sets(instance.reduced):
        free = [a for a in instance.full.atoms if a not in forbidden or a in reduced]
        if len(free) > MAX_BRUTE_FORCE_ATOMS:
            raise ReductionLabError(
                f"brute force would try 2^{len(free)} interpretations I′ "
                f"(at most 2^{MAX_BRUTE_FORCE_ATOMS})"
            )
        if not any(
            is_model(instance.full, reduced | extra)
            and all(
                _loop_formula_holds(instance, loop, reduced | extra)
                for loop in loops
                if loop <= extra
            )
            for extra in _subsets(free)
        ):
            return UncompletableAnswerSet(reduced, forbidden - reduced)
    return None


def brute_loop_conflict(instance: ReductionInstance) -> LoopConflict | None:
    """Some loop L of Π, not of Π|_D, with a loop L′ ⊆ L of Π|_D that has external supports."""
    reduced_graph = instance.reduced_graph
    for loop in enumerate_loops(instance.full_graph):
        if is_loop(reduced_graph, loop):
            continue
        present = [a for a in loop if a in reduced_graph]
        for inner in enumerate_loops(reduced_graph.subgraph(present)):
            supports = external_supports(inner, instance.reduced)
            if supports:
                return LoopConflict(loop, inner, tuple(supports), "brute force")
    return None


def _reference(prop: Property, search: Callable[[], Witness | None]) -> PropertyResult:
    def explain(_witness: Witness) -> str:
        return f"{prop} fails (brute force)."

    return decide(prop, Budget(), search, f"{prop} holds (brute force).", explain)


def brute_force_admissible(instance: ReductionInstance) -> PropertyResult:
    """Admissibility by comparing every answer set of Π|_D with every one of Π (clingo)."""
    return _reference(Property.ADMISSIBLE, lambda: brute_unextendable(instance))


def brute_force_safe(instance: ReductionInstance) -> PropertyResult:
    """Safety: admissibility, then every answer set of Π against every one of Π|_D."""
    return _reference(
        Property.SAFE, lambda: brute_unextendable(instance) or brute_uncovered(instance)
    )


def brute_force_loop_admissible(
    instance: ReductionInstance, scope: ExtensionScope = ExtensionScope.ANY
) -> PropertyResult:
    """Loop-admissibility (or a variant): every loop pair, then every I′ for every I_D."""
    return _reference(
        SCOPE_PROPERTIES[scope],
        lambda: brute_loop_conflict(instance) or brute_uncompletable(instance, scope),
    )
