"""HU(Π) and Π|_D in both grounding modes."""

from __future__ import annotations

import time

import clingo
import pytest
from clingo import Function, Number, String

from reduction_lab.errors import DomainError, GroundingLimitError, UnsupportedConstructError
from reduction_lab.ground_program import GroundRule
from reduction_lab.grounding import check_intervals, ground
from reduction_lab.grounding.estimate import rule_sizes
from reduction_lab.grounding.plan import plan_rule
from reduction_lab.herbrand import herbrand_universe, parse_domain
from reduction_lab.semantics import sorted_answer_sets
from reduction_lab.syntax import parse_program

a, b, c = Function("a"), Function("b"), Function("c")
PI_PRIME = "f(a). f(b). g(a,b). :- g(X,Y), f(X), f(Y)."


def texts(program) -> set[str]:
    return {str(rule) for rule in program.rules}


def test_herbrand_universe_counts_constants_after_const_and_intervals() -> None:
    program = parse_program(
        '#const tmax = 2. num(0..tmax). p(X) :- num(X), X != z, q(f(b), "s"), r(X-1). t :- 7 = 3+4.'
    )
    assert herbrand_universe(program) == {
        Number(0),
        Number(1),
        Number(2),
        Function("z"),
        b,
        String("s"),
        Number(7),
    }


def test_predicate_and_function_names_are_not_constants() -> None:
    assert herbrand_universe(parse_program("wash(find(a)).")) == {a}


def test_choice_bounds_are_not_constants() -> None:
    assert herbrand_universe(parse_program("5 { p(a); p(b) } 7.")) == {a, b}


def test_pi_prime_over_a_is_the_papers_ground_program() -> None:
    program = ground(parse_program(PI_PRIME), [a])
    assert texts(program) == {"f(a).", "f(b).", "g(a,b).", ":- f(a), g(a,a)."}


def test_pi_prime_over_hu_has_all_four_instances() -> None:
    program = ground(parse_program(PI_PRIME))
    assert texts(program) == {
        "f(a).",
        "f(b).",
        "g(a,b).",
        ":- f(a), g(a,a).",
        ":- f(a), f(b), g(a,b).",
        ":- f(a), f(b), g(b,a).",
        ":- f(b), g(b,b).",
    }
    assert sorted_answer_sets(program) == []


def test_exact_keeps_instances_whose_body_cannot_hold() -> None:
    program = parse_program("d(a). d(b). p(X) :- d(X), e(X).")
    exact = ground(program, mode="exact")
    assert "p(a) :- d(a), e(a)." in texts(exact)
    # clingo drops instances whose positive body contains an underivable atom.
    assert texts(ground(program, mode="clingo")) == {"d(a).", "d(b)."}


def test_comparisons_decide_which_instances_are_kept() -> None:
    program = ground(parse_program("d(1..3). p(X,Y) :- d(X), d(Y), X < Y."))
    kept = {str(rule.head[0]) for rule in program.rules if rule.positive}
    assert kept == {"p(1,2)", "p(1,3)", "p(2,3)"}


def test_arithmetic_is_evaluated_by_clingo() -> None:
    program = ground(parse_program("t(0..2). s(T+1) :- t(T), T < 2."), [Number(0), Number(1)])
    assert "s(1) :- t(0)." in texts(program) and "s(2) :- t(1)." in texts(program)


def test_undefined_arithmetic_drops_the_instance() -> None:
    program = ground(parse_program("d(a). d(1). p(X+1) :- d(X)."))
    assert "p(2) :- d(1)." in texts(program)
    assert not any("d(a)" in str(rule) and rule.positive for rule in program.rules)


def test_ground_rules_are_kept_even_outside_d() -> None:
    program = ground(parse_program("p(b). q :- p(b). r(X) :- p(X)."), [a])
    assert {"p(b).", "q :- p(b).", "r(a) :- p(a)."} == texts(program)


def test_intervals_are_sugar_whatever_d_is() -> None:
    program = ground(parse_program("num(1..3). p(a)."), [a])
    assert {"num(1).", "num(2).", "num(3).", "p(a)."} == texts(program)


def test_choice_rule_with_domain_condition_and_bounds() -> None:
    program = ground(parse_program("d(1..3). 1 { c(X) : d(X), X != 2 } 1."))
    choice = [rule for rule in program.rules if rule.choice]
    assert [str(rule) for rule in choice] == ["1 { c(1); c(3) } 1."]


def test_choice_condition_on_a_non_domain_predicate_is_refused() -> None:
    with pytest.raises(UnsupportedConstructError, match="not decided at grounding"):
        ground(parse_program("d(1). {e(1)}. { c(X) : e(X) }."), mode="clingo")


def test_classical_negation_gets_its_consistency_constraint() -> None:
    program = ground(parse_program("-p(a). p(a) :- q. {q}."))
    assert ":- p(a), -p(a)." in texts(program)
    assert sorted_answer_sets(program) == [[clingo.parse_term("-p(a)")]]


def test_anonymous_variable_in_negative_literal_is_refused() -> None:
    with pytest.raises(UnsupportedConstructError, match=r"prog\.lp:1:12"):
        ground(parse_program("d(a). p :- not q(_), d(a).", "prog.lp"))


def test_exact_size_is_checked_before_grounding() -> None:
    program = parse_program("d(1..50). p(X,Y,Z) :- d(X), d(Y), d(Z).")
    with pytest.raises(GroundingLimitError, match="--max-ground-rules"):
        ground(program, max_rules=10_000)


def test_clingo_mode_limit() -> None:
    program = parse_program("d(1..50). p(X,Y) :- d(X), d(Y).")
    with pytest.raises(GroundingLimitError, match="--max-ground-rules"):
        ground(program, mode="clingo", max_rules=100)


def test_clingo_mode_guards_compound_values_by_their_constants() -> None:
    text = "o(a). o(b). act(w(X)) :- o(X). 1 { occ(A) : act(A) } 1."
    program = ground(parse_program(text), [a], mode="clingo")
    assert "1 { occ(w(a)) }." in texts(program)
    assert not any("w(b)" in str(rule) for rule in program.rules)


def test_printed_program_grounds_to_the_same_answer_sets() -> None:
    text = "d(1..3). 1 { c(X) : d(X) } 2. p :- c(1), not c(2). q :- p. p :- q. -r :- q. r :- c(3)."
    program = ground(parse_program(text))
    reparsed = ground(parse_program(program.text()))
    assert sorted_answer_sets(reparsed) == sorted_answer_sets(program)


def test_ground_rule_normalises_choice_bounds() -> None:
    assert str(GroundRule.choice_rule([a, b], lower=0, upper=5)) == "{ a; b }."
    assert GroundRule.choice_rule([a], lower=2).is_constraint


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", "empty"),
        ("a,", "cannot parse"),
        ("f(a)", "not a constant"),
        ("c", "c not in HU"),
    ],
)
def test_bad_domains(text: str, message: str) -> None:
    with pytest.raises(DomainError, match=message):
        parse_domain(text, frozenset([a, b]))


def test_large_universe_is_described_by_its_size() -> None:
    universe = frozenset(Number(i) for i in range(100))
    with pytest.raises(DomainError, match="a set of 100 constants"):
        parse_domain("x", universe)


def test_zero_ary_atom_named_like_a_const_is_not_substituted() -> None:
    program = ground(parse_program("#const n = 3. n :- q. q. p(n)."))
    assert texts(program) == {"n :- q.", "q.", "p(3)."}


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("1 {a;b;c} 2.", "1 { a; b; c } 2."),
        ("{a;b;c} = 2.", "2 { a; b; c } 2."),
        ("2 < {a;b;c}.", "3 { a; b; c }."),
        ("{a;b;c} < 2.", "{ a; b; c } 1."),
        ("3 > {a;b;c}.", "{ a; b; c } 2."),
        ("{a;b;c} >= 2.", "2 { a; b; c }."),
        ("n(2). N {a;b;c} :- n(N).", "2 { a; b; c } :- n(2)."),
    ],
)
def test_choice_guards_become_bounds(text: str, expected: str) -> None:
    assert expected in texts(ground(parse_program(text)))


# --- the estimate is checked before grounding ----------------------------------------


@pytest.mark.parametrize(
    ("text", "rule_at", "instances"),
    [
        ("p(1..100000000).", "1:1", "100000000"),
        ("p(1..2000000).", "1:1", "2000000"),
        ("q(X,Y) :- X=1..3000, Y=1..3000.", "1:1", "9000000"),
        ("#const n=10000000. p(1..n*2).", "1:20", "20000000"),
        ("{ a(1..2000000) }.", "1:1", "2000001"),
        ("p(a). p(1..600000). q(1..600000).", "1:21", "600000"),
    ],
)
@pytest.mark.parametrize("mode", ["exact", "clingo"])
def test_huge_intervals_are_refused_before_grounding(
    text: str, rule_at: str, instances: str, mode: str
) -> None:
    program = parse_program(text, "big.lp")
    start = time.perf_counter()
    with pytest.raises(GroundingLimitError) as raised:
        check_intervals(program)
    with pytest.raises(GroundingLimitError):
        ground(program, mode=mode)  # type: ignore[arg-type]
    assert time.perf_counter() - start < 2
    message = str(raised.value)
    assert f"the rule at big.lp:{rule_at}: {instances} instances" in message
    assert message.endswith("raise --max-ground-rules") and "\n" not in message


def test_intervals_within_the_limit_are_grounded() -> None:
    program = parse_program("#const n=3. p(1..n*2). { q(1..2) }. r(X..X+1) :- p(X).")
    sizes = rule_sizes(program, [plan_rule(i, rule) for i, rule in enumerate(program.rules)])
    assert [size.rule for size in sizes] == [6, 1, 1]  # X..X+1 is not sized
    assert [size.elements for size in sizes] == [(), (2,), ()]
    check_intervals(program, max_rules=10)  # 6 + (1 + 2) + 1
    with pytest.raises(GroundingLimitError):
        check_intervals(program, max_rules=9)
    assert len(ground(program, mode="clingo", max_rules=100)) == 6 + 1 + 6 * 2


def test_exact_mode_counts_domain_assignments_times_intervals() -> None:
    program = parse_program("p(a;b;c). q(X,1..1000) :- p(X).")
    with pytest.raises(GroundingLimitError, match=r"1003000 instances over 1003 constants"):
        ground(program, max_rules=2000)  # |HU(Π)| = 1003, times 1000 interval values
    assert len(ground(program, [clingo.Function("a")], max_rules=2000)) == 3 + 1000
