"""The three answer-set oracles on the classic cases, and the definition's pieces."""

from __future__ import annotations

import pytest
from clingo import Function

from reduction_lab.grounding import ground
from reduction_lab.semantics import (
    ORACLES,
    AnswerSetSolver,
    is_answer_set,
    is_model,
    sorted_answer_sets,
)
from reduction_lab.semantics.reduct import least_model, reduct
from reduction_lab.syntax import parse_program

CLASSIC_CASES = {
    # A positive loop alone is unfounded: its only answer set is empty.
    "positive loop": ("p :- q. q :- p.", [[]]),
    # ... and with an external support it is founded.
    "supported positive loop": ("p :- q. q :- p. p :- not r. r :- not p.", [["p", "q"], ["r"]]),
    "even negative cycle": ("a :- not b. b :- not a.", [["a"], ["b"]]),
    "odd negative cycle": ("a :- not b. b :- not c. c :- not a.", []),
    "self-negation": ("a :- not a.", []),
    "constraint kills one answer set": ("a :- not b. b :- not a. :- a.", [["b"]]),
    "choice with bounds": (
        "1 { x; y; z } 2. :- x, y.",
        [["x"], ["x", "z"], ["y"], ["y", "z"], ["z"]],
    ),
    "choice inside a loop": (
        "{ p }. q :- p. p :- q. r :- q, not s. s :- not r.",
        [["p", "q", "r"], ["p", "q", "s"], ["s"]],
    ),
    "no rules": ("", [[]]),
    "classical negation": ("-p :- not p. p :- q. {q}.", [["p", "q"], ["-p"]]),
    "loop through two choices": (
        "{a}. b :- a. c :- b, d. d :- c. d :- b, not a.",
        [[], ["a", "b"]],
    ),
}


@pytest.mark.parametrize("oracle", ORACLES)
@pytest.mark.parametrize("case", sorted(CLASSIC_CASES))
def test_classic_cases(case: str, oracle: str) -> None:
    text, expected = CLASSIC_CASES[case]
    answers = sorted_answer_sets(ground(parse_program(text)), oracle)
    assert [[str(atom) for atom in answer] for answer in answers] == expected


def test_reduct_and_least_model() -> None:
    program = ground(parse_program("a :- not b. b :- not a. c :- a. d :- c, not a."))
    a, b, c = Function("a"), Function("b"), Function("c")
    rules = reduct(program, {a, c})
    assert sorted((str(h), tuple(map(str, body))) for h, body in rules) == [
        ("a", ()),
        ("c", ("a",)),
    ]
    assert least_model(rules) == {a, c}
    assert is_answer_set(program, {a, c})
    assert not is_answer_set(program, {a})  # not a model: c :- a is violated
    assert not is_model(program, {a})
    assert is_model(program, {a, b, c}) and not is_answer_set(program, {a, b, c})


def test_sat_solver_counts_loop_formulas_and_accepts_assumptions() -> None:
    program = ground(parse_program("p :- q. q :- p. {q}. r :- p."))
    with AnswerSetSolver(program) as solver:
        r = Function("r")
        answer = solver.solve([solver.literal(r)])
        assert answer == {Function("p"), Function("q"), r}
        assert solver.solve([solver.literal(Function("q"), False), solver.literal(r)]) is None
        assert solver.sat_calls >= 2


def test_sat_solver_learns_the_loop_formula_of_an_unfounded_loop() -> None:
    # The completion has the model {p, q} besides {}: only the loop formula excludes it.
    program = ground(parse_program("p :- q. q :- p."))
    with AnswerSetSolver(program) as solver:
        p = Function("p")
        assert solver.solve([solver.literal(p)]) is None
        assert solver.loop_formulas_added == 1
