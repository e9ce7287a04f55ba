"""Property tests of the engine on generated programs.

* the three oracles give exactly the same answer sets (the paper's Theorem 1, Lin and Zhao);
* the `exact` and `clingo` groundings give the same answer sets, and clingo's ground
  program is a subset of the exact one;
* the printed ground program is valid clingo with the same answer sets.
"""

from __future__ import annotations

from hypothesis import example, given, settings
from hypothesis import strategies as st

from reduction_lab.generators import programs
from reduction_lab.grounding import ground
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.semantics import sorted_answer_sets
from reduction_lab.syntax import Program, parse_program

PI_PRIME = parse_program("f(a). f(b). g(a,b). :- g(X,Y), f(X), f(Y).")
SUPPORTED_LOOP = parse_program(
    "d(a). p(X) :- q(X). q(X) :- p(X). p(X) :- d(X), not r(X). r(X) :- d(X), not p(X)."
)
ODD_CYCLE = parse_program(
    "d(a). d(b). p(X) :- d(X), not q(X). q(X) :- d(X), not r(X). r(X) :- d(X), not p(X), X != b."
)

ANY_PROGRAM = st.one_of(programs("uniform"), programs("positive"), programs("negative"))


@st.composite
def programs_with_domains(draw: st.DrawFn) -> tuple[Program, frozenset | None]:
    program = draw(ANY_PROGRAM)
    universe = sorted(herbrand_universe(program))
    if not universe or draw(st.booleans()):
        return program, None
    subset = draw(st.lists(st.sampled_from(universe), min_size=1, unique=True))
    return program, frozenset(subset)


@settings(max_examples=150)
@given(programs_with_domains())
@example((PI_PRIME, None))
@example((SUPPORTED_LOOP, None))
@example((ODD_CYCLE, None))
def test_three_oracles_agree(case: tuple[Program, frozenset | None]) -> None:
    program, domain = case
    ground_program = ground(program, domain)
    by_clingo = sorted_answer_sets(ground_program, "clingo")
    assert sorted_answer_sets(ground_program, "sat") == by_clingo
    assert sorted_answer_sets(ground_program, "reduct") == by_clingo


@settings(max_examples=150)
@given(programs_with_domains())
@example((PI_PRIME, None))
@example((SUPPORTED_LOOP, None))
def test_exact_and_clingo_modes_have_the_same_answer_sets(case) -> None:
    program, domain = case
    exact = ground(program, domain, mode="exact")
    intelligent = ground(program, domain, mode="clingo")
    assert intelligent.is_subprogram_of(exact)
    assert sorted_answer_sets(intelligent) == sorted_answer_sets(exact)


@settings(max_examples=60)
@given(programs_with_domains())
def test_printed_ground_program_is_clingo_with_the_same_answer_sets(case) -> None:
    program, domain = case
    ground_program = ground(program, domain)
    reparsed = ground(parse_program(ground_program.text()))
    assert sorted_answer_sets(reparsed) == sorted_answer_sets(ground_program)
