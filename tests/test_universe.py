"""The reached universe: Π|_U has clingo's answer sets when arithmetic and compound
terms make values the program text lacks (three oracles, both modes)."""

from __future__ import annotations

import json

import clingo
import pytest
from clingo import Symbol
from hypothesis import example, given, seed, settings
from hypothesis import strategies as st

from reduction_lab.ground_program import GroundingMode
from reduction_lab.grounding import ground
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.semantics import ORACLES, sorted_answer_sets
from reduction_lab.syntax import parse_program
from reduction_lab.universe import UniverseKind, creates_values, program_universe

QUEENS = "num(1). num(X+1) :- num(X), X < 3. { q(X) } :- num(X). :- q(X), q(Y), X < Y, Y = X+1."
DEFINE = "num(1..3). sq(XX) :- XX = X*X, num(X). { pick(S) } :- sq(S)."
BW = "time(0..1). { move(T) } :- time(T). on(T+1) :- move(T). done :- on(T), T > 1."
CONSEQUENCES = (
    "atom(p(1..2);q). { holds(X) : atom(X) } 2. holds(p(X)) :- holds(p(X-1)), atom(p(X)), holds(q)."
)
GBIE = (
    "c(1). c(2). d(X, Y) :- c(Y), X = Y - 1, X >= 0. s(V) :- d(X, Y), V = 0 - Y. "
    "{ k(V) } :- s(V). fail :- not k(-1), not fail."
)


def clingo_answer_sets(text: str) -> set[frozenset[Symbol]]:
    control = clingo.Control(["0", "--warn=none"])
    control.add("base", [], text)
    control.ground([("base", [])])
    found: set[frozenset[Symbol]] = set()
    control.solve(on_model=lambda model: found.add(frozenset(model.symbols(atoms=True))))
    return found


@st.composite
def arithmetic_programs(draw: st.DrawFn) -> str:
    """Small programs whose terms make new values: counters, intervals, pools,
    assignments and compound terms, with choices and constraints over them."""
    k = draw(st.integers(1, 3))
    c = draw(st.integers(-2, 2))
    rules = [
        draw(st.sampled_from([f"n(0). n(X+1) :- n(X), X < {k}.", f"n(0..{k}).", f"n(0;{k})."]))
    ]
    optional = [
        f"m(Y) :- n(X), Y = X + {c}.",
        "m(X*2) :- n(X).",
        f"f(g(X)) :- n(X), X < {k}.",
        f"big(X) :- n(X), Y = X * X, Y > {k}.",
        "{ pick(X) : n(X) } 1.",
        "{ pick(Z) } :- f(Z).",
        "{ pick(X) } :- m(X), not n(X).",
        ":- pick(X), pick(Y), X < Y.",
        "out(X+1) :- pick(X), not big(X).",
        "p(X) :- out(X), X > 1.",
    ]
    chosen = draw(st.lists(st.sampled_from(optional), min_size=1, max_size=4, unique=True))
    return " ".join(rules + chosen)


@seed(20250)
@settings(max_examples=40, deadline=None)
@given(arithmetic_programs(), st.sampled_from(["exact", "clingo"]))
@example(QUEENS, "exact")
@example(DEFINE, "exact")
@example(BW, "exact")
@example(CONSEQUENCES, "exact")
@example(GBIE, "exact")
@example(CONSEQUENCES, "clingo")
def test_the_reached_universe_gives_clingos_answer_sets(text: str, mode: GroundingMode) -> None:
    expected = clingo_answer_sets(text)
    ground_program = ground(parse_program(text), mode=mode)
    for oracle in ORACLES:
        answers = sorted_answer_sets(ground_program, oracle)  # type: ignore[arg-type]
        assert {frozenset(answer) for answer in answers} == expected, oracle


@pytest.mark.parametrize("text", [QUEENS, DEFINE, BW, CONSEQUENCES, GBIE])
def test_the_text_universe_loses_answer_sets_on_the_five_shapes(text: str) -> None:
    program = parse_program(text)
    over_text = ground(program, herbrand_universe(program))
    answers = {frozenset(a) for a in sorted_answer_sets(over_text, "clingo")}
    assert answers != clingo_answer_sets(text)


def test_a_function_free_program_without_arithmetic_keeps_hu() -> None:
    program = parse_program("e(a,b). e(b,c). r(X,Y) :- e(X,Y). r(X,Z) :- r(X,Y), e(Y,Z).")
    assert not creates_values(program)
    universe = program_universe(program)
    assert universe.terms == universe.text == herbrand_universe(program)
    assert universe.note() is None


def test_ground_arithmetic_is_counted_by_hu_and_needs_no_reached_universe() -> None:
    assert not creates_values(parse_program("#const n=2. p(n*3). q(1..n). r(X) :- q(X)."))


def test_the_reached_universe_holds_compound_values_and_their_constants() -> None:
    universe = program_universe(parse_program("q(f(X+1)) :- r(X). r(1). s(Y) :- q(Y)."))
    assert {str(term) for term in universe.extra} == {"2", "f(2)"}


def test_the_text_kind_grounds_over_hu_and_still_says_what_it_misses() -> None:
    universe = program_universe(parse_program(QUEENS), UniverseKind.TEXT)
    assert universe.terms == universe.text
    note = universe.note()
    assert note is not None and "--universe text" in note and "\n" not in note


@pytest.mark.parametrize("command", ["ground", "graph", "loops", "models", "reduce", "check"])
def test_every_command_notes_the_difference_in_one_line(run_cli, write_program, command) -> None:
    extra = {"reduce": ["--seed", "1"], "check": ["--domain", "1"]}.get(command, [])
    result = run_cli(command, write_program(DEFINE), *extra)
    assert result.exit_code in (0, 1), result.stderr
    assert result.stderr.splitlines() == [
        "reduction-lab: note: the universe clingo reaches has 2 terms not in the program "
        "text (e.g. 4, 9); grounding over it (--universe text for HU(Π) as the paper "
        "defines it)"
    ]


def test_no_note_when_the_universes_agree(run_cli, write_program) -> None:
    result = run_cli("models", write_program("p(1). q(X+1) :- p(X). r(X) :- q(X), p(X)."))
    assert result.exit_code == 0 and result.stderr == ""


def test_models_over_the_reached_universe_derive_what_clingo_derives(
    run_cli, write_program
) -> None:
    path = write_program(DEFINE)
    reached = run_cli("models", path, "--format", "json")
    text = run_cli("models", path, "--universe", "text", "--format", "json")
    assert '"sq(9)"' in reached.stdout and '"sq(9)"' not in text.stdout
    assert "--universe text" in text.stderr and "answer sets may differ" in text.stderr


def test_check_keeps_the_given_domain(run_cli, write_program) -> None:
    result = run_cli("check", write_program(QUEENS), "--domain", "1", "--format", "json")
    data = json.loads(result.stdout)
    assert data["domain"] == ["1"]
    assert data["herbrand_universe"] == ["1", "2", "3"]


def test_an_unknown_universe_kind_is_a_usage_error(run_cli, write_program) -> None:
    result = run_cli("models", write_program(DEFINE), "--universe", "paper")
    assert result.exit_code == 2 and "--universe" in result.stderr
