"""The theory suite's independent references agree with the reduction checker and its
brute-force enumeration, and the answer-set characterisation of condition 1 holds."""

from __future__ import annotations

import random
from itertools import combinations

from hypothesis import assume, example, given, settings
from hypothesis import strategies as st

from reduction_lab.dependency_graph import dependency_graph
from reduction_lab.generators.domains import ProgramWithDomain, programs_with_domains
from reduction_lab.generators.programs import SHAPES
from reduction_lab.loops import enumerate_loops
from reduction_lab.reductions import Property, Verdict
from reduction_lab.reductions.brute_force import (
    brute_force_admissible,
    brute_force_loop_admissible,
    brute_force_safe,
)
from reduction_lab.semantics.reduct import IndexedProgram, is_model, least_model, reduct
from reduction_lab.theory import reference
from reduction_lab.theory.common import Case
from reduction_lab.theory.lin_zhao import loop_formula_holds
from tests.test_theory_claims import SAFE_WITNESS, SMALLEST_LOOP_ADMISSIBLE_NOT_ADMISSIBLE

pairs = st.sampled_from(["uniform", "positive", "negative"]).flatmap(
    lambda s: programs_with_domains(SHAPES[s].with_(max_rules=3, max_facts=3, max_constants=2))
)


@settings(max_examples=40, derandomize=True, deadline=None)
@given(pairs)
@example(SMALLEST_LOOP_ADMISSIBLE_NOT_ADMISSIBLE)
@example(SAFE_WITNESS)
def test_reference_agrees_with_the_checker_and_brute_force(sample: ProgramWithDomain) -> None:
    case = Case.of(sample)
    full, reduced = case.full, case.reduced
    admissible = reference.is_admissible(full, reduced)
    assert admissible == case.holds(Property.ADMISSIBLE)
    assert admissible == (brute_force_admissible(case.instance).verdict == Verdict.HOLDS)
    safe = reference.is_safe(full, reduced)
    assert safe == case.holds(Property.SAFE)
    assert safe == (brute_force_safe(case.instance).verdict == Verdict.HOLDS)
    loop_admissible = reference.is_loop_admissible(full, reduced)
    assert loop_admissible == case.holds(Property.LOOP_ADMISSIBLE)
    if len(full.atoms) <= 12:
        brute = brute_force_loop_admissible(case.instance).verdict == Verdict.HOLDS
        assert loop_admissible == brute


def _condition_1_by_enumeration(case: Case, small: frozenset, preserve_supports: bool) -> bool:
    """Some I′ (any subset of the atoms) meets condition 1 (1* when asked) for I_D."""
    full = case.full
    atoms = sorted(full.atoms)
    loops = list(enumerate_loops(dependency_graph(full)))
    avoid = reference.supporting_negatives(case.reduced, small) if preserve_supports else set()
    for k in range(len(atoms) + 1):
        for extra in combinations(atoms, k):
            other = frozenset(extra)
            if other & avoid:
                continue
            union = small | other
            if is_model(full, union) and all(
                loop_formula_holds(loop, full, union) for loop in loops if loop <= other
            ):
                return True
    return False


@settings(max_examples=30, derandomize=True, deadline=None)
@given(pairs)
@example(SMALLEST_LOOP_ADMISSIBLE_NOT_ADMISSIBLE)
def test_condition_1_is_the_answer_set_question(sample: ProgramWithDomain) -> None:
    case = Case.of(sample)
    assume(len(case.full.atoms) <= 10)  # the enumeration is over every subset of the atoms
    for small in reference.all_answer_sets(case.reduced):
        for preserve in (False, True):
            avoid = reference.supporting_negatives(case.reduced, small) if preserve else ()
            assert reference.completion_of(case.full, small, avoid) == (
                _condition_1_by_enumeration(case, small, preserve)
            )


@settings(max_examples=60, derandomize=True, deadline=None)
@given(pairs, st.randoms(use_true_random=False))
def test_indexed_least_model_is_the_definition(
    sample: ProgramWithDomain, rng: random.Random
) -> None:
    """The checker's integer LM(Π^I ∪ base) (a speed-up of the loop-admissibility search)
    equals the least model of the reduct by the definition, for random I and base."""
    full = Case.of(sample).full
    indexed = IndexedProgram(full)
    atoms = sorted(full.atoms)
    for _ in range(8):
        interpretation = frozenset(a for a in atoms if rng.random() < 0.5)
        base = frozenset(a for a in interpretation if rng.random() < 0.3)
        expected = least_model(reduct(full, interpretation) + [(a, ()) for a in base])
        assert indexed.founded(interpretation, base) == expected
