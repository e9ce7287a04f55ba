"""Domains, 3-CNF formulas and planning problems: seeded, well-formed, shrinkable."""

from __future__ import annotations

from itertools import product

import clingo
from clingo import Function
from hypothesis import HealthCheck, find, given, settings

from reduction_lab.generators.domains import domains, random_domain
from reduction_lab.generators.planning import (
    PlanningProblem,
    close_under,
    problems,
    random_problem,
    satisfies,
    shortest_solution,
)
from reduction_lab.generators.programs import random_program
from reduction_lab.generators.sat_reduction import (
    Formula,
    formulas,
    is_satisfiable,
    random_formula,
    reduction_text,
)
from reduction_lab.herbrand import herbrand_universe

A, B, C = Function("a"), Function("b"), Function("c")


def test_random_domains_are_non_empty_subsets_of_hu() -> None:
    for seed in range(40):
        program = random_program(seed)
        universe = herbrand_universe(program)
        domain = random_domain(seed, program)
        assert domain <= universe
        assert bool(domain) == bool(universe)
        assert domain == random_domain(seed, program)


@settings(max_examples=30, derandomize=True, deadline=None)
@given(domains(frozenset([A, B, C]), min_size=0))
def test_domain_strategy(domain: frozenset) -> None:
    assert domain <= {A, B, C}


def test_domains_shrink_to_one_constant() -> None:
    assert find(domains(frozenset([A, B, C])), lambda d: True) == frozenset([A])


def _brute_force_sat(formula: Formula) -> bool:
    for values in product([False, True], repeat=formula.variables):
        if all(any(values[abs(x) - 1] == (x > 0) for x in c) for c in formula.clauses):
            return True
    return False


@settings(max_examples=60, derandomize=True, deadline=None)
@given(formulas())
def test_formulas_are_3cnf_and_pysat_agrees_with_enumeration(formula: Formula) -> None:
    for clause in formula.clauses:
        assert len(clause) == min(3, formula.variables)
        assert len({abs(literal) for literal in clause}) == len(clause)
    assert is_satisfiable(formula) == _brute_force_sat(formula)


def test_seeded_formulas_mix_satisfiable_and_unsatisfiable() -> None:
    verdicts = [is_satisfiable(random_formula(seed)) for seed in range(200)]
    assert 20 <= verdicts.count(False) <= 180
    assert random_formula(7) == random_formula(7)


def test_reduction_text_follows_the_proof() -> None:
    text = reduction_text(Formula(3, ((-1, 2, -3),)))
    assert ":- x1, not x2, x3." in text  # the clause ¬a ∨ b ∨ ¬c gives ← a, not b, c.
    assert "x1 :- not nx1." in text and "nx1 :- not x1." in text
    assert ":- f(X), f(Y), X != Y." in text


def test_satisfaction_of_a_skeleton_plan() -> None:
    find_o1, wash_o1, grab_o1 = ("find", "o1"), ("wash", "o1"), ("grab", "o1")
    assert satisfies((find_o1, grab_o1, wash_o1), (find_o1, wash_o1))
    assert not satisfies((find_o1, wash_o1, grab_o1), (find_o1, wash_o1))  # wash not last
    assert not satisfies((find_o1,), (find_o1, find_o1))  # one find for two subtasks
    assert satisfies((find_o1, find_o1), (find_o1, find_o1))
    assert not satisfies((), (find_o1,))


def test_closure_is_the_least_closed_superset() -> None:
    pairs = frozenset([(A, B), (B, C)])
    assert close_under(frozenset([A]), pairs) == {A, B, C}
    assert close_under(frozenset([B]), pairs) == {B, C}
    assert close_under(frozenset([C]), pairs) == {C}


def test_planning_problems_are_seeded_and_groundable() -> None:
    problem = random_problem(4)
    assert problem == random_problem(4)
    universe = herbrand_universe(problem.program())
    closure = problem.closure(universe)
    assert closure <= universe
    assert all(Function(o) in closure for _a, o in problem.skeleton)


def test_planning_problems_shrink_to_one_object_and_horizon_one() -> None:
    found = find(
        problems(),
        lambda p: len(p.skeleton) >= 1,
        settings=settings(derandomize=True, suppress_health_check=list(HealthCheck)),
    )
    assert isinstance(found, PlanningProblem)
    assert (found.objects, found.horizon, len(found.skeleton)) == (("o1",), 1, 1)


def _has_answer_set(text: str) -> bool:
    control = clingo.Control(["--warn=none"])
    control.add("base", [], text)
    control.ground([("base", [])])
    return bool(control.solve().satisfiable)


def test_the_shortest_solution_is_the_first_horizon_with_an_answer_set() -> None:
    # The generator's breadth-first search against clingo on the repaired encoding (whose
    # answer sets are the solutions of that length: skeleton-property-repaired).
    for seed in range(40):
        problem = random_problem(seed, max_horizon=7)
        shortest = shortest_solution(problem, 7)
        if shortest is None:
            assert not _has_answer_set(problem.program_text(7, strict=True)), seed
            continue
        assert _has_answer_set(problem.program_text(shortest, strict=True)), seed
        if shortest > 1:
            assert not _has_answer_set(problem.program_text(shortest - 1, strict=True)), seed


def test_most_planning_problems_have_solutions_at_their_horizon() -> None:
    seeds = range(60)
    solvable = sum(_has_answer_set(random_problem(s).program_text()) for s in seeds)
    assert solvable >= 0.8 * len(seeds)


def test_action_and_fluent_names_are_not_constants() -> None:
    # The Listing's compound terms: HU(Π*) is the objects, the robot, the numbers and p.
    problem = random_problem(4)
    universe = {str(c) for c in herbrand_universe(problem.program())}
    numbers = {str(t) for t in range(problem.horizon + 1)}
    assert universe == {*problem.objects, "r", "p", *numbers}
