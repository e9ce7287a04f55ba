"""The exhaustive enumeration of small scopes, checked against the plain enumeration.

The isomorphism reduction is checked with a canonical form of its own, computed
from the program *text* (every renaming of predicate names of equal arity and
kind and of constants tried, variables renamed and bodies sorted per rule): the
reduced enumeration has exactly one member per class of the plain one, and the
verdicts of the (Π, D) claims are the same on sampled members of a class.
"""

from __future__ import annotations

import random
import re
from itertools import permutations, product

import pytest
from clingo import Function

from reduction_lab.generators.domains import ProgramWithDomain
from reduction_lab.generators.enumerate_cnf import CNF_SCOPES
from reduction_lab.generators.enumerate_planning import PLAN_SCOPES
from reduction_lab.generators.enumeration import (
    count_programs,
    enumerate_pairs,
    enumerate_programs,
    estimate_programs,
)
from reduction_lab.generators.isomorphism import Alphabet, vocabulary
from reduction_lab.generators.scopes import SCOPES, Scope, parse_scope
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.syntax import Program
from reduction_lab.theory import definitions, loop_admissible_implies_admissible
from reduction_lab.theory.claims import CLAIMS
from reduction_lab.theory.custom import program_claim
from reduction_lab.theory.exhaustive import (
    Inputs,
    NotEnumerable,
    ScopeTooLarge,
    input_kind,
    prime,
    proof_scope,
    run_exhaustive,
    smallest_text,
    split,
)
from reduction_lab.theory.report import EXIT_AS_EXPECTED, exit_status
from reduction_lab.theory.verdicts import ClaimVerdict, Mode

MICRO = SCOPES["tiny"].with_(name="micro", facts=1, rules=1, total=2)
SCOPES_UNDER_TEST = [SCOPES["tiny"], parse_scope("tiny,constants=3,comparisons=!=/<")]
TOKEN = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")


def _rename_text(rule: str, names: dict[str, str]) -> str:
    return TOKEN.sub(lambda m: names.get(m.group(0), m.group(0)), rule)


def _rule_form(rule: str) -> str:
    """A rule's text under its least variable renaming, body literals sorted."""
    head, _, body = (part.strip() for part in rule.rstrip(".").partition(":-"))
    variables = sorted(set(TOKEN.findall(rule)) - {"not"} & {"X", "Y", "Z"})
    forms = []
    for perm in permutations(["V1", "V2", "V3"][: len(variables)]):
        names = dict(zip(variables, perm, strict=True))
        literals = sorted(_rename_text(lit, names) for lit in body.split(", ") if lit)
        forms.append(f"{_rename_text(head, names)} :- {'; '.join(literals)}")
    return min(forms)


def text_canonical(scope: Scope, sample: ProgramWithDomain) -> tuple[tuple[str, ...], str]:
    """The least (rules, D) text over every renaming of predicates and constants."""
    blocks: dict[tuple[str, int], list[str]] = {}
    for predicate in vocabulary(scope):
        blocks.setdefault(predicate.block, []).append(predicate.name)
    constants = ["a", "b", "c", "i"][: scope.constants]
    const_perms = list(permutations(constants)) if scope.renames_constants else [constants]
    rules = [str(rule) for rule in sample.spec.rules]
    domain = [str(c) for c in sample.domain]
    best = None
    for parts in product(*(permutations(names) for names in blocks.values())):
        names = {
            old: new
            for block, part in zip(blocks.values(), parts, strict=True)
            for old, new in zip(block, part, strict=True)
        }
        for perm in const_perms:
            renaming = names | dict(zip(constants, perm, strict=True))
            form = tuple(sorted(_rule_form(_rename_text(r, renaming)) for r in rules))
            key = (form, ",".join(sorted(renaming[c] for c in domain)))
            best = key if best is None or key < best else best
    assert best is not None
    return best


@pytest.mark.parametrize("scope", SCOPES_UNDER_TEST, ids=lambda s: s.name)
def test_the_reduced_enumeration_has_one_member_per_class(scope: Scope) -> None:
    plain = {text_canonical(scope, s) for s in enumerate_pairs(scope, reduce=False)}
    reduced = [text_canonical(scope, s) for s in enumerate_pairs(scope)]
    assert len(reduced) == len(set(reduced))  # no two yielded pairs are isomorphic
    assert set(reduced) == plain  # and every class is yielded
    programs = {
        text_canonical(scope, ProgramWithDomain(s, frozenset()))
        for s in enumerate_programs(scope, reduce=False)
    }
    assert count_programs(scope) == len(programs)


def test_order_comparisons_keep_the_constants_apart() -> None:
    # X < a and X < b differ (clingo orders constants), so no constant renaming is used.
    scope = parse_scope("tiny,comparisons=<")
    assert not scope.renames_constants
    assert len(Alphabet.of(scope).actions) == 2  # p ↔ q only
    texts = {s.text() for s in enumerate_programs(scope)}
    assert "e(a).\np :- e(X), X < a.\n" in texts and "e(a).\np :- e(X), X < b.\n" in texts


@pytest.mark.parametrize("scope", [SCOPES["tiny"], SCOPES["small"]], ids=lambda s: s.name)
def test_every_item_is_safe_and_hu_is_the_engines(scope: Scope) -> None:
    for sample in enumerate_pairs(MICRO):
        program = sample.program()
        assert sample.domain <= herbrand_universe(program)
        assert bool(sample.domain) == bool(herbrand_universe(program))
    for rule in (Alphabet.of(scope).rule(i) for i in range(len(Alphabet.of(scope).items))):
        assert rule.is_safe()


def test_pairs_come_smallest_first() -> None:
    sizes = [
        (len(s.spec.rules), sum(_atoms(str(r)) for r in s.spec.rules), len(s.domain))
        for s in enumerate_pairs(SCOPES["tiny"])
    ]
    assert sizes == sorted(sizes)


def _atoms(rule: str) -> int:
    head, _, body = (part.strip() for part in rule.rstrip(".").partition(":-"))
    return bool(head) + (len(body.split(", ")) if body else 0)


CHECKS = {
    "definitions": definitions.check,
    "loop-admissible-implies-admissible": loop_admissible_implies_admissible.check,
}


@pytest.mark.parametrize("name", list(CHECKS))
def test_a_claims_verdict_is_the_same_on_every_member_of_a_class(name: str) -> None:
    scope = parse_scope("small,total=3,facts=1")
    members: dict[tuple[tuple[str, ...], str], list[ProgramWithDomain]] = {}
    rng = random.Random(0)
    plain = list(enumerate_pairs(MICRO, reduce=False))
    for sample in rng.sample(plain, 150):
        members.setdefault(text_canonical(MICRO, sample), []).append(sample)
    # The known counterexample and its renamings: the verdict must be "fails" on each.
    for constants in (("a", "b"), ("b", "a")):
        a, b = constants
        text = f"e({b}).\nq :- e(X), X != {a}.\np :- not q.\n"
        sample = _sample(text, {a})
        members.setdefault(text_canonical(scope, sample), []).append(sample)
    verdicts = {}
    for key, group in members.items():
        found = {CHECKS[name](s) is None for s in group}
        assert len(found) == 1, [s.spec.text() for s in group]
        verdicts[key] = found.pop()
    assert sum(len(group) > 1 for group in members.values()) >= 10  # classes really shared
    if name != "definitions":
        assert False in verdicts.values()  # the counterexample's class fails throughout


def _sample(text: str, domain: set[str]) -> ProgramWithDomain:
    from reduction_lab.generators.specs import Atom, Comparison, ProgramSpec, Rule

    rules = {
        "e(b).": Rule(Atom("e", ("b",))),
        "e(a).": Rule(Atom("e", ("a",))),
        "p :- not q.": Rule(Atom("p"), (), (Atom("q"),)),
    }
    parsed = []
    for line in text.splitlines():
        if line in rules:
            parsed.append(rules[line])
        else:
            c = line.split("!= ")[1].rstrip(".")
            parsed.append(Rule(Atom("q"), (Atom("e", ("X",)),), (), (Comparison("X", "!=", c),)))
    spec = ProgramSpec(tuple(parsed))
    assert spec.text() == text
    return ProgramWithDomain(spec, frozenset(Function(c) for c in domain))


def test_priming_builds_the_instance_the_case_would() -> None:
    shared: dict[str, object] = {}
    for sample in list(enumerate_pairs(MICRO))[:60]:
        from reduction_lab.theory.common import Case

        fresh = Case(sample.spec.text(), sample.domain).instance
        primed = prime(sample, shared).instance  # type: ignore[arg-type]
        assert primed.full.rules == fresh.full.rules
        assert primed.reduced.rules == fresh.reduced.rules
        assert primed.universe == fresh.universe


def test_the_first_counterexample_is_a_smallest_one() -> None:
    # small without constraints and with one fact: the same minimal counterexample as small
    # (3 rules, 6 atoms, |D| = 1; verify --scope small finds it at pair 8844 of 16873).
    scope = parse_scope("small,constraints=false,facts=1")
    [result] = run_exhaustive(["loop-admissible-implies-admissible"], scope)
    assert result.verdict is ClaimVerdict.COUNTEREXAMPLE and result.as_expected
    assert result.coverage.mode is Mode.EXHAUSTIVE and result.coverage.hits == 1
    assert result.smallest == (3, 6, 1)
    assert result.counterexample is not None
    assert "not q" in result.counterexample.program
    place = result.coverage.decided
    assert f"(pair {place} of {result.coverage.planned}; every pair before it holds)" in (
        result.verdict_text
    )
    assert result.proof == (
        "reduction-lab verify --claim loop-admissible-implies-admissible "
        "--scope 'small,constraints=false,facts=1,total=2'"
    )
    assert "nothing smaller exists" in (smallest_text(result) or "")
    [below] = run_exhaustive(["loop-admissible-implies-admissible"], scope.with_(total=2))
    assert below.verdict is ClaimVerdict.HOLDS and below.samples > 100
    assert below.samples < place  # the scope below is a prefix of the run that found it
    # The claim records its smallest counterexample's size (3 rules): below it, "holds"
    # is the expected verdict, so the proof of minimality exits 0.
    assert below.expected is ClaimVerdict.HOLDS and below.as_expected
    assert exit_status([result]) == EXIT_AS_EXPECTED == exit_status([below])


def test_below_the_recorded_smallest_size_a_false_claim_is_expected_to_hold() -> None:
    from reduction_lab.theory.claims import get_claim

    false = get_claim("loop-admissible-implies-admissible")
    remark = get_claim("loop-admissible-not-safe")
    assert false.expectation_within(2) is ClaimVerdict.HOLDS
    assert false.expectation_within(3) is ClaimVerdict.COUNTEREXAMPLE
    assert remark.expectation_within(2) is ClaimVerdict.NOT_WITNESSED
    assert remark.expectation_within(3) is ClaimVerdict.WITNESSED
    assert get_claim("definitions").expectation_within(0) is ClaimVerdict.HOLDS


def test_budgets_give_unknown_and_too_large_is_refused() -> None:
    [cut] = run_exhaustive(["definitions"], SCOPES["tiny"], max_pairs=None, time_limit=0.0)
    assert cut.verdict is ClaimVerdict.UNKNOWN
    assert cut.verdict_text.startswith("unknown: time limit reached after 0 of 212")
    with pytest.raises(ScopeTooLarge):
        run_exhaustive(["definitions"], SCOPES["small"], max_pairs=100)
    # The estimate (109 programs) passes a budget of 150; the exact count of pairs does not.
    assert estimate_programs(SCOPES["tiny"]) <= 150
    with pytest.raises(ScopeTooLarge, match="more than 150 pairs"):
        run_exhaustive(["definitions"], SCOPES["tiny"], max_pairs=150)
    run_exhaustive(["lin-zhao"], SCOPES["tiny"], max_pairs=150)  # 140 programs fit
    with pytest.raises(ValueError, match="conp-reduction: not enumerable"):
        run_exhaustive(["conp-reduction"], SCOPES["tiny"])


def test_what_each_claim_is_enumerated_over() -> None:
    kinds = {name: input_kind(claim) for name, claim in CLAIMS.items()}
    assert kinds["lin-zhao"] is Inputs.PROGRAMS
    assert kinds["definitions"] is kinds["loop-admissible-not-safe"] is Inputs.PAIRS
    assert isinstance(kinds["example-pi-prime"], NotEnumerable)
    assert kinds["conp-reduction"] is Inputs.FORMULAS
    for name in ("skeleton-property", "skeleton-property-repaired", "planning-reduction-property"):
        assert kinds[name] is Inputs.PROBLEMS, name
    # A scope of another input type leaves the claim out, with a one-line reason.
    [skipped] = split(["conp-reduction"], SCOPES["tiny"])[1]
    assert "3-CNF formula, not a program" in skipped.text()
    [other] = split(["lin-zhao"], CNF_SCOPES["cnf-tiny"])[1]
    assert "not a 3-CNF formula" in other.text() and "\n" not in other.text()
    runnable, none = split(["skeleton-property"], PLAN_SCOPES["plan-tiny"])
    assert [kind for _c, kind in runnable] == [Inputs.PROBLEMS] and not none


def test_a_claim_about_a_program_alone_runs_on_every_program() -> None:
    [result] = run_exhaustive(["lin-zhao"], SCOPES["tiny"])
    assert result.verdict is ClaimVerdict.HOLDS
    assert result.samples == count_programs(SCOPES["tiny"]) == result.coverage.programs
    assert result.verdict_text == "holds (exhaustive, scope tiny: 140 programs)"
    assert result.to_json()["coverage"]["pairs"] is None  # type: ignore[index]


def few_rules(program: Program, domain: frozenset) -> str | None:
    return "more than one rule" if len(program.rules) > 1 else None


def domain_in_universe(program: Program, domain: frozenset) -> str | None:
    return None if domain <= herbrand_universe(program) else "D is not a subset of HU(Π)"


def test_user_claims_run_exhaustively() -> None:
    true = program_claim("d-in-hu", "D ⊆ HU(Π) for every pair.", domain_in_universe)
    false = program_claim(
        "one-rule", "Π has at most one rule.", few_rules, expected=ClaimVerdict.COUNTEREXAMPLE
    )
    holds, fails = run_exhaustive([true, false], SCOPES["tiny"])
    assert holds.verdict_text == "holds (exhaustive, scope tiny: 140 programs / 212 pairs)"
    assert fails.verdict is ClaimVerdict.COUNTEREXAMPLE and fails.as_expected
    assert fails.smallest is not None and fails.smallest[0] == 2
    assert fails.counterexample is not None and fails.counterexample.program.count("\n") == 2
    # Every pair before it has at most one rule, so it is the first two-rule pair.
    first_two = next(
        i for i, s in enumerate(enumerate_pairs(SCOPES["tiny"])) if len(s.spec.rules) == 2
    )
    assert fails.coverage.decided == first_two + 1
    assert fails.proof is not None and fails.proof.endswith("--scope 'tiny,total=1'")


def test_proof_scopes_parse_back_to_the_scope_below() -> None:
    assert proof_scope(SCOPES["small"], 3) == "small,total=2"
    assert proof_scope(parse_scope("small,total=3"), 3) == "small,total=2"
    assert proof_scope(parse_scope("4"), 2) == "4,total=1"
    assert proof_scope(SCOPES["small"], 0) is None  # the empty program: nothing is smaller
    assert proof_scope(MICRO, 2) is None  # a name that --scope cannot parse back


def test_named_scopes_grow_and_the_estimate_is_a_lower_bound() -> None:
    counts = [count_programs(SCOPES[name]) for name in ("tiny", "small")]
    assert counts[0] < counts[1]
    for scope in (SCOPES["tiny"], SCOPES["small"]):
        assert estimate_programs(scope) <= count_programs(scope)


@pytest.mark.parametrize("text", ["tiny,depth=2", "tiny,comparisons=~", "galaxy"])
def test_bad_scopes_are_refused(text: str) -> None:
    with pytest.raises(ValueError):
        parse_scope(text)
