"""The reduction checker on the paper's own cases and on hand-made ones with known answers."""

from __future__ import annotations

import itertools

import pytest
from clingo import Function
from hypothesis import example, given, settings
from hypothesis import strategies as st
from pysat.solvers import Solver

from reduction_lab.reductions import (
    PAPER_PROPERTIES,
    LoopConflict,
    Property,
    PropertyResult,
    ReductionInstance,
    UncompletableAnswerSet,
    UncoveredAnswerSet,
    UnextendableAnswerSet,
    Verdict,
    check_admissible,
    check_all,
    check_instance,
    check_loop_admissible,
    check_safe,
    prepare_instance,
)
from reduction_lab.reductions.budget import Cancellation
from reduction_lab.reductions.witness_check import witness_problems
from reduction_lab.syntax import parse_program


def verify_witness(instance: ReductionInstance, result: PropertyResult) -> None:
    assert witness_problems(instance, result) == []


PI_PRIME = "f(a). f(b). g(a,b). :- g(X,Y), f(X), f(Y)."

a, b = Function("a"), Function("b")


def verdicts(text: str, domain: list[str], mode: str = "exact") -> dict[str, str]:
    program = parse_program(text)
    instance = prepare_instance(program, [Function(c) for c in domain], mode)  # type: ignore[arg-type]
    report = check_instance(instance, list(Property))
    for result in report.results:
        if result.verdict == Verdict.FAILS:
            verify_witness(instance, result)
    return {str(r.property): str(r.verdict) for r in report.results}


@pytest.mark.parametrize("mode", ["exact", "clingo"])
def test_pi_prime_with_a_is_neither_admissible_nor_safe(mode: str) -> None:
    program = parse_program(PI_PRIME)
    result = check_admissible(program, [a], mode=mode)  # type: ignore[arg-type]
    assert result.verdict == Verdict.FAILS
    assert isinstance(result.witness, UnextendableAnswerSet)
    assert sorted(map(str, result.witness.reduced_answer_set)) == ["f(a)", "f(b)", "g(a,b)"]
    assert check_safe(program, [a], mode=mode).verdict == Verdict.FAILS  # type: ignore[arg-type]
    assert verdicts(PI_PRIME, ["a"], mode)["loop-admissible"] == "fails"


@pytest.mark.parametrize("mode", ["exact", "clingo"])
def test_pi_prime_with_a_and_b_is_both(mode: str) -> None:
    report = check_all(parse_program(PI_PRIME), [a, b], mode=mode)  # type: ignore[arg-type]
    assert [r.verdict for r in report.results] == [Verdict.HOLDS] * 3
    assert report.exit_code == 0


def conp_program(clauses: list[tuple[int, ...]]) -> str:
    """The program of the coNP-hardness proof for a CNF (DIMACS literals)."""
    variables = sorted({abs(literal) for clause in clauses for literal in clause})
    lines = [f"x{v} :- not nx{v}. nx{v} :- not x{v}." for v in variables]
    for clause in clauses:
        body = [f"not x{lit}" if lit > 0 else f"x{-lit}" for lit in clause]
        lines.append(":- " + ", ".join(body) + ".")
    lines.append("f(o1). f(o2). :- f(X), f(Y), X != Y.")
    return "\n".join(lines)


clause_lists = st.lists(
    st.lists(
        st.integers(1, 4).flatmap(lambda v: st.sampled_from([v, -v])), min_size=1, max_size=3
    ).map(tuple),
    min_size=1,
    max_size=10,
)


@settings(max_examples=40)
@given(clause_lists)
@example([(1,), (-1,)])  # unsatisfiable: {o1} is admissible and safe
@example([(1, 2, 3)])  # satisfiable: neither
@example(list(itertools.product([1, -1], [2, -2], [3, -3])))  # all 8 clauses: unsatisfiable
def test_conp_reduction_o1_is_admissible_iff_formula_unsatisfiable(
    clauses: list[tuple[int, ...]],
) -> None:
    with Solver(name="minisat22", bootstrap_with=[list(c) for c in clauses]) as sat:
        satisfiable = sat.solve()
    program = parse_program(conp_program(clauses))
    report = check_all(program, [Function("o1")], [Property.ADMISSIBLE, Property.SAFE])
    expected = Verdict.FAILS if satisfiable else Verdict.HOLDS
    assert [r.verdict for r in report.results] == [expected, expected]


@pytest.mark.parametrize("mode", ["exact", "clingo"])
@pytest.mark.parametrize(
    ("clauses", "satisfiable"), [([(1, 2), (-1,), (-2, 3)], True), ([(1,), (-1, 2), (-2,)], False)]
)
def test_conp_reduction_in_both_modes(
    mode: str, clauses: list[tuple[int, ...]], satisfiable: bool
) -> None:
    program = parse_program(conp_program(clauses))
    report = check_all(program, [Function("o1")], mode=mode)  # type: ignore[arg-type]
    expected = Verdict.FAILS if satisfiable else Verdict.HOLDS
    assert report.result("admissible").verdict == expected
    assert report.result("safe").verdict == expected


def test_loop_admissible_api_refuses_other_properties() -> None:
    with pytest.raises(ValueError, match="variant"):
        check_loop_admissible(parse_program(PI_PRIME), [a], variant="safe")
    result = check_loop_admissible(parse_program(PI_PRIME), [a, b], variant="loop-admissible-fresh")
    assert result.property == Property.LOOP_ADMISSIBLE_FRESH
    assert result.verdict == Verdict.HOLDS


# The theorem "loop-admissible ⇒ admissible" fails read literally: I′ = {q} satisfies
# condition 1, condition 2 holds (no cycles), yet p, true in I_D, loses its only
# support `not q` in I_D ∪ I′.
THEOREM_COUNTEREXAMPLE = "p :- not q. q :- r(X). r(b). s(a)."
# Also a counterexample under the proof's own stronger reading of condition 1
# (loop formulas of the loops inside I_D too): the loop {p, q} crosses I_D and I′.
CROSSING_LOOP_COUNTEREXAMPLE = (
    "p :- not z. p :- q. q :- p, x(X). x(X) :- w(X). w(b). z :- w(X). s(a)."
)


@pytest.mark.parametrize("text", [THEOREM_COUNTEREXAMPLE, CROSSING_LOOP_COUNTEREXAMPLE])
@pytest.mark.parametrize("mode", ["exact", "clingo"])
def test_loop_admissible_does_not_imply_admissible(text: str, mode: str) -> None:
    got = verdicts(text, ["a"], mode)
    assert got["admissible"] == "fails"
    assert got["loop-admissible"] == "holds"
    # The stricter variants are sound: they fail here.
    assert got["loop-admissible-guarded"] == "fails"
    assert got["loop-admissible-fresh"] == "fails"


def test_loop_admissible_does_not_imply_safe() -> None:
    # The remark after the theorem: Π|_D forces c(a), Π has an answer set with only c(b).
    text = "{c(X)} :- d(X). d(a). d(b). :- not c(a), not c(b)."
    got = verdicts(text, ["a"])
    assert got == {
        "admissible": "holds",
        "safe": "fails",
        "loop-admissible": "holds",
        "loop-admissible-guarded": "holds",
        "loop-admissible-fresh": "holds",
    }
    result = check_safe(parse_program(text), [a])
    assert isinstance(result.witness, UncoveredAnswerSet)
    assert "c(b)" in map(str, result.witness.answer_set)


def test_condition_2_fails_on_a_loop_through_new_atoms() -> None:
    text = "p(X) :- e(X,Y), p(Y). e(a,b). e(b,a). p(a) :- start. start."
    result = check_loop_admissible(parse_program(text), [a])
    assert result.verdict == Verdict.FAILS
    assert isinstance(result.witness, LoopConflict)
    assert sorted(map(str, result.witness.loop)) == ["p(a)", "p(b)"]
    assert sorted(map(str, result.witness.inner_loop)) == ["p(a)"]
    assert check_admissible(parse_program(text), [a]).verdict == Verdict.HOLDS


def test_condition_2_needs_the_sat_search_inside_a_component() -> None:
    # G_D has the cycle p -> r -> q -> p; Π adds the arc p -> q (only for X = b),
    # so {p, q} is a loop of Π but not of Π|_D, and the whole SCC is a loop of both.
    text = "p :- r. r :- q. q :- p. p :- q, w(X), X != a. w(b). c(a). r :- c(a)."
    result = check_loop_admissible(parse_program(text), [a])
    assert isinstance(result.witness, LoopConflict)
    assert sorted(map(str, result.witness.loop)) == ["p", "q"]
    verify_witness(prepare_instance(parse_program(text), [a]), result)


def test_condition_2_holds_when_extra_arcs_close_no_new_loop() -> None:
    # Π|_D has p <-> q and q <-> r; Π adds the self-loop p -> p (X = b) and the arc r -> p
    # ... every loop of Π inside {p, q, r} is still a loop of Π|_D.
    text = (
        "p :- q. q :- p. q :- r. r :- q. p :- r, w(X), X != a. p :- p, w(X), X != a. "
        "r :- c(a). w(b). c(a)."
    )
    got = verdicts(text, ["a"])
    assert got["loop-admissible"] == "holds"


def test_witness_free_results_and_exit_codes() -> None:
    report = check_all(parse_program(PI_PRIME), [a])
    assert report.exit_code == 1
    assert all(r.witness is not None for r in report.results)
    assert isinstance(report.result("loop-admissible").witness, UncompletableAnswerSet)


def test_budget_of_sat_calls_gives_unknown() -> None:
    program = parse_program("{c(X)} :- d(X). d(a). d(b). d(c).")
    report = check_all(program, [a], max_sat_calls=1)
    assert {r.verdict for r in report.results} == {Verdict.UNKNOWN}
    assert report.exit_code == 3
    assert all("SAT calls" in r.explanation for r in report.results)


def test_tiny_timeout_gives_unknown() -> None:
    report = check_all(parse_program(PI_PRIME), [a], timeout=1e-9)
    assert {r.verdict for r in report.results} == {Verdict.UNKNOWN}
    # D = HU(Π′) is loop-admissible by definition, decided without a search or a SAT call.
    whole = check_all(parse_program(PI_PRIME), [a, b], timeout=1e-9)
    verdicts = {r.property: (r.verdict, r.sat_calls) for r in whole.results}
    assert verdicts[Property.LOOP_ADMISSIBLE] == (Verdict.HOLDS, 0)
    assert verdicts[Property.ADMISSIBLE][0] == verdicts[Property.SAFE][0] == Verdict.UNKNOWN


def test_cancelled_check_reports_unknown_and_interrupted() -> None:
    instance = prepare_instance(parse_program(PI_PRIME), [a])
    cancellation = Cancellation()
    cancellation.cancel()
    report = check_instance(instance, PAPER_PROPERTIES, cancellation=cancellation)
    assert report.interrupted
    assert {r.verdict for r in report.results} == {Verdict.UNKNOWN}
