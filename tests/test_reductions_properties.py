"""Property tests: the SAT checks against the brute-force references on random small programs.

Programs are drawn over HU = {a, b} with variables guarded by the domain
predicate d/1, normal rules, constraints, choices, default negation and
comparisons; D is a non-empty subset of {a, b}. Every ``fails`` witness is
re-verified with other oracles (:mod:`reduction_lab.reductions.witness_check`).
"""

from __future__ import annotations

import pytest
from clingo import Function
from hypothesis import example, given, settings
from hypothesis import strategies as st

from reduction_lab.reductions import (
    Property,
    ReductionInstance,
    Verdict,
    brute_force_admissible,
    brute_force_loop_admissible,
    brute_force_safe,
    check_instance,
    prepare_instance,
)
from reduction_lab.reductions.budget import Budget
from reduction_lab.reductions.loop_admissible import (
    WHOLE_UNIVERSE,
    ExtensionScope,
    find_loop_conflict,
    find_uncompletable_answer_set,
)
from reduction_lab.reductions.witness_check import witness_problems
from reduction_lab.syntax import parse_program

_VARIABLE_ATOMS = ["p(X)", "q(X)", "p(Y)", "q(Y)", "r(X,Y)"]
_GROUND_ATOMS = ["s", "t", "p(a)", "q(b)", "p(b)", "-p(a)"]


@st.composite
def rule_texts(draw: st.DrawFn) -> str:
    """One rule over p/1, q/1, r/2, s, t with variables X, Y guarded by d/1."""
    head = draw(
        st.sampled_from(
            [
                "p(X)",
                "q(X)",
                "q(Y)",
                "s",
                "t",
                "p(a)",
                "r(X,Y)",
                "",
                "{p(X)}",
                "{q(X); s}",
                "1 {p(X); q(X)} 1",
                "-p(X)",
            ]
        )
    )
    body = draw(
        st.lists(
            st.tuples(st.booleans(), st.sampled_from(_VARIABLE_ATOMS + _GROUND_ATOMS)),
            max_size=3,
        )
    )
    literals = [atom if positive else f"not {atom}" for positive, atom in body]
    if draw(st.integers(0, 5)) == 0:
        literals.append(draw(st.sampled_from(["X != Y", "X != a", "X = b"])))
    text = " ".join([head, *literals])
    variables = [v for v in ("X", "Y") if v in text]
    literals += [f"d({v})" for v in variables]
    if not head and not literals:
        literals = ["s"]
    body_text = ", ".join(literals)
    if not body_text:
        return f"{head}."
    return f"{head} :- {body_text}."


@st.composite
def programs_with_domains(draw: st.DrawFn) -> tuple[str, list[str]]:
    """A program over HU = {a, b} (d(a). d(b). are facts) and a non-empty D ⊆ {a, b}
    (mostly a proper one: D = HU is trivially everything)."""
    rules = draw(st.lists(rule_texts(), min_size=2, max_size=6))
    facts = draw(st.lists(st.sampled_from(["p(a).", "q(b).", "s.", "r(a,b)."]), max_size=2))
    domain = draw(st.sampled_from([["a"], ["b"], ["a"], ["b"], ["a", "b"]]))
    return "d(a). d(b).\n" + "\n".join([*facts, *rules]), domain


def instance_of(sample: tuple[str, list[str]], mode: str = "exact") -> ReductionInstance:
    text, domain = sample
    return prepare_instance(parse_program(text), [Function(c) for c in domain], mode)  # type: ignore[arg-type]


def brute_force_verdicts(instance: ReductionInstance) -> dict[Property, Verdict]:
    return {
        Property.ADMISSIBLE: brute_force_admissible(instance).verdict,
        Property.SAFE: brute_force_safe(instance).verdict,
        Property.LOOP_ADMISSIBLE: brute_force_loop_admissible(instance).verdict,
        Property.LOOP_ADMISSIBLE_GUARDED: brute_force_loop_admissible(
            instance, ExtensionScope.GUARDED
        ).verdict,
        Property.LOOP_ADMISSIBLE_FRESH: brute_force_loop_admissible(
            instance, ExtensionScope.FRESH
        ).verdict,
    }


THEOREM_COUNTEREXAMPLE = ("d(a). d(b). p :- not q. q :- r(X), d(X). r(b).", ["a"])
CONDITION_2_CASE = ("d(a). d(b). p(X) :- r(X,Y), p(Y). r(a,b). r(b,a). p(a) :- s. s.", ["a"])


@pytest.mark.parametrize("mode", ["exact", "clingo"])
@settings(max_examples=60)
@given(sample=programs_with_domains())
@example(sample=THEOREM_COUNTEREXAMPLE)
@example(sample=CONDITION_2_CASE)
@example(sample=("d(a). d(b). {p(X)} :- d(X). :- p(X), not q(X). q(a).", ["b"]))
def test_sat_checks_agree_with_brute_force(mode: str, sample: tuple[str, list[str]]) -> None:
    instance = instance_of(sample, mode)
    report = check_instance(instance, list(Property))
    expected = brute_force_verdicts(instance)
    got = {result.property: result.verdict for result in report.results}
    assert got == expected
    for result in report.results:
        if result.verdict == Verdict.FAILS:
            assert witness_problems(instance, result) == []


@settings(max_examples=80)
@given(sample=programs_with_domains())
@example(sample=THEOREM_COUNTEREXAMPLE)
def test_stricter_variants_imply_admissible_and_loop_admissible(
    sample: tuple[str, list[str]],
) -> None:
    """In exact mode (Π|_D ⊆ Π|_HU(Π)) the repaired conditions are sound; see docs."""
    report = check_instance(instance_of(sample), list(Property))
    verdict = {result.property: result.verdict for result in report.results}
    assert Verdict.UNKNOWN not in verdict.values()
    fresh = verdict[Property.LOOP_ADMISSIBLE_FRESH] == Verdict.HOLDS
    guarded = verdict[Property.LOOP_ADMISSIBLE_GUARDED] == Verdict.HOLDS
    literal = verdict[Property.LOOP_ADMISSIBLE] == Verdict.HOLDS
    assert not fresh or guarded
    assert not guarded or literal
    if guarded:
        assert verdict[Property.ADMISSIBLE] == Verdict.HOLDS
    if verdict[Property.SAFE] == Verdict.HOLDS:
        assert verdict[Property.ADMISSIBLE] == Verdict.HOLDS


def test_a_sat_call_budget_never_changes_a_decided_verdict() -> None:
    """Under a budget of 1 to 3 SAT calls a property is decided as the brute force decides
    it, or is ``unknown`` because the budget ran out; a budget of as many calls as the
    unlimited run made decides every property. Budgets this small still decide a good
    share of the properties, some of them with a SAT call, so that the agreement is
    tested on something (a checker that always gave up would fail here)."""
    decided: list[int] = []  # the SAT calls of each verdict decided under a budget
    undecided = 0

    @settings(max_examples=40)
    @given(sample=programs_with_domains(), calls=st.integers(1, 3))
    @example(sample=THEOREM_COUNTEREXAMPLE, calls=1)
    @example(sample=CONDITION_2_CASE, calls=2)
    def budgets(sample: tuple[str, list[str]], calls: int) -> None:
        nonlocal undecided
        instance = instance_of(sample)
        expected = brute_force_verdicts(instance)
        limited = check_instance(instance, list(Property), max_sat_calls=calls)
        for result in limited.results:
            assert result.sat_calls <= calls
            if result.verdict == Verdict.UNKNOWN:
                assert result.explanation.startswith("Undecided")
                undecided += 1
            else:
                assert result.verdict == expected[result.property]
                decided.append(result.sat_calls)
        needed = max(r.sat_calls for r in check_instance(instance, list(Property)).results)
        enough = check_instance(instance, list(Property), max_sat_calls=needed)
        assert {r.property: r.verdict for r in enough.results} == expected

    budgets()
    total = len(decided) + undecided
    assert len(decided) >= total / 4, (len(decided), total)
    assert sum(1 for calls in decided if calls > 0) >= total / 10, (decided, total)


@settings(max_examples=40)
@given(sample=programs_with_domains())
@example(sample=CONDITION_2_CASE)
def test_the_search_agrees_that_the_whole_universe_is_loop_admissible(
    sample: tuple[str, list[str]],
) -> None:
    """The checker decides D = HU(Π) without searching (Π|_D is Π|_HU(Π)); the search,
    run anyway, finds no witness in any scope."""
    instance = instance_of((sample[0], ["a", "b"]))
    assert instance.domain == instance.universe
    assert find_loop_conflict(instance, Budget()) is None
    for scope in ExtensionScope:
        assert find_uncompletable_answer_set(instance, Budget(), scope) is None
    (result,) = check_instance(instance, [Property.LOOP_ADMISSIBLE]).results
    assert (result.verdict, result.explanation) == (Verdict.HOLDS, WHOLE_UNIVERSE)
