"""The random-program generator: seeded, safe by construction, bounded, biased, shrinkable."""

from __future__ import annotations

import clingo
import pytest
from hypothesis import HealthCheck, find, given, settings
from hypothesis import strategies as st

from reduction_lab.dependency_graph import dependency_graph, strongly_connected_components
from reduction_lab.generators import (
    SHAPES,
    ProgramShape,
    ProgramSpec,
    program_specs,
    program_texts,
    programs,
    random_program,
    random_program_text,
    random_spec,
)
from reduction_lab.grounding import ground
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.semantics import sorted_answer_sets
from reduction_lab.syntax import Program


def _clingo_accepts(text: str) -> None:
    control = clingo.Control(["--warn=none"])
    control.add("base", [], text)
    control.ground([("base", [])])  # raises on an unsafe rule


@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_the_same_seed_gives_the_same_program(shape: str) -> None:
    assert [random_program_text(s, shape) for s in range(20)] == [
        random_program_text(s, shape) for s in range(20)
    ]
    assert len({random_program_text(s, shape) for s in range(50)}) > 25


@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_seeded_programs_are_safe_and_within_their_shape(shape: str) -> None:
    bounds = SHAPES[shape]
    for seed in range(60):
        spec = random_spec(seed, shape)
        assert all(rule.is_safe() for rule in spec.rules), spec
        _clingo_accepts(spec.text())
        facts = [r for r in spec.rules if r.is_fact]
        assert len(spec.rules) <= bounds.max_facts + bounds.max_rules
        assert len(facts) <= bounds.max_facts + bounds.max_rules
        for rule in spec.rules:
            assert len(rule.positive) <= bounds.max_positive
            assert len(rule.negative) <= bounds.max_negative
            assert len(rule.variables) <= bounds.max_variables
            assert all(len(a.arguments) <= bounds.max_arity for a in (*rule.positive,))
        assert len(herbrand_universe(spec.program())) <= bounds.max_constants


def test_overrides_change_the_shape() -> None:
    spec = random_spec(5, "uniform", max_rules=0, max_facts=1, min_facts=1)
    assert len(spec.rules) == 1 and spec.rules[0].is_fact
    with pytest.raises(ValueError, match="bias"):
        ProgramShape(bias="odd")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="unknown shape"):
        random_spec(1, "huge")


def test_random_program_parses_to_the_same_rules_as_its_text() -> None:
    program = random_program(11, "negative")
    assert isinstance(program, Program)
    assert program.text().count(".") >= 1
    assert random_spec(11, "negative").program().rules == program.rules


def _has_nontrivial_scc(program: Program) -> bool:
    graph = dependency_graph(ground(program))
    return any(len(c) > 1 for c in strongly_connected_components(graph))


def test_the_positive_bias_yields_loops_of_two_or_more_atoms() -> None:
    uniform = sum(_has_nontrivial_scc(random_program(s, "uniform")) for s in range(150))
    positive = sum(_has_nontrivial_scc(random_program(s, "positive")) for s in range(150))
    assert positive >= 25
    assert positive > 3 * uniform


def test_the_negative_bias_yields_many_answer_sets() -> None:
    def several(shape: str, seed: int) -> bool:
        return len(sorted_answer_sets(ground(random_program(seed, shape)))) > 1

    uniform = sum(several("uniform", s) for s in range(150))
    negative = sum(several("negative", s) for s in range(150))
    assert negative >= 25
    assert negative > 3 * uniform


@settings(max_examples=60, derandomize=True, deadline=None)
@given(programs())
def test_strategy_programs_are_safe_programs(program: Program) -> None:
    _clingo_accepts(program.text())
    assert len(ground(program).head_atoms) <= 20  # the definition oracle's limit


@settings(max_examples=30, derandomize=True, deadline=None)
@given(program_texts("positive"), program_specs("negative"))
def test_text_and_spec_strategies(text: str, spec: ProgramSpec) -> None:
    _clingo_accepts(text)
    assert repr(spec).startswith("ProgramSpec<")
    assert all(rule.is_safe() for rule in spec.rules)


def test_hypothesis_shrinks_a_program_with_a_positive_loop_to_two_rules_and_facts() -> None:
    found = find(
        program_specs("positive", max_rules=4),
        lambda spec: _has_nontrivial_scc(spec.program()),
        settings=settings(
            derandomize=True, max_examples=2000, suppress_health_check=list(HealthCheck)
        ),
    )
    rules = [rule for rule in found.rules if not rule.is_fact]
    assert len(rules) == 2 and len(found.rules) <= 4, found.text()


def test_hypothesis_shrinks_a_program_with_two_answer_sets_to_a_few_rules() -> None:
    found = find(
        program_specs("negative", max_rules=4),
        lambda spec: len(sorted_answer_sets(ground(spec.program()))) >= 2,
        settings=settings(
            derandomize=True, max_examples=2000, suppress_health_check=list(HealthCheck)
        ),
    )
    rules = [rule for rule in found.rules if not rule.is_fact]
    assert len(rules) == 2 and len(found.rules) <= 4, found.text()


@settings(max_examples=20, derandomize=True, deadline=None)
@given(st.integers(0, 10_000))
def test_random_program_is_a_function_of_the_seed(seed: int) -> None:
    assert random_program_text(seed) == random_program_text(seed)
