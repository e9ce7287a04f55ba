"""The exhaustive scopes of 3-CNF formulas and planning problems, checked against the plain
enumeration: one member per class (counted with a canonical form computed here, by
brute force), the claims' verdicts constant on each class, and the verdicts the claims
record (``conp-reduction`` holds, ``skeleton-property``'s smallest counterexample and the
proof that nothing smaller exists).
"""

from __future__ import annotations

from itertools import permutations, product

from reduction_lab.generators.enumerate_cnf import (
    CNF_SCOPES,
    count_formulas,
    enumerate_formulas,
)
from reduction_lab.generators.enumerate_planning import (
    PLAN_SCOPES,
    count_problems,
    enumerate_problems,
)
from reduction_lab.generators.planning import PlanningProblem
from reduction_lab.generators.sat_reduction import O1, Formula, is_satisfiable, reduction_text
from reduction_lab.generators.scopes import parse_any_scope
from reduction_lab.reductions import Property
from reduction_lab.theory.claims import get_claim
from reduction_lab.theory.common import Case
from reduction_lab.theory.exhaustive import run_exhaustive, smallest_text
from reduction_lab.theory.verdicts import ClaimVerdict


def _lit(perm: tuple[int, ...], signs: tuple[int, ...], x: int) -> int:
    y = signs[abs(x) - 1] * perm[abs(x) - 1]
    return y if x > 0 else -y


def cnf_class(formula: Formula) -> tuple[int, tuple[tuple[int, ...], ...]]:
    """The least image under every signed permutation, computed independently."""
    v = formula.variables
    best = None
    for perm in permutations(range(1, v + 1)):
        for signs in product((1, -1), repeat=v):
            image = tuple(
                sorted(
                    tuple(sorted((_lit(perm, signs, x) for x in c), key=abs))
                    for c in formula.clauses
                )
            )
            best = image if best is None or image < best else best
    assert best is not None
    return (v, best)


def test_cnf_scopes_have_one_formula_per_class_of_the_plain_enumeration() -> None:
    for name, expected in (("cnf-tiny", (9, 20)), ("cnf-small", (31, 276))):
        scope = CNF_SCOPES[name]
        reduced = list(enumerate_formulas(scope))
        plain = list(enumerate_formulas(scope, reduce=False))
        assert (
            (len(reduced), len(plain))
            == expected
            == (
                count_formulas(scope),
                count_formulas(scope, reduce=False),
            )
        )
        classes = {cnf_class(f) for f in plain}
        assert len(classes) == len(reduced) == len({cnf_class(f) for f in reduced})
        sizes = [(len(f.clauses), f.variables) for f in reduced]
        assert sizes == sorted(sizes)  # increasing size: the first hit is a smallest one
        assert any(not is_satisfiable(f) for f in reduced)  # the scope holds unsat ones


def test_the_conp_claim_is_constant_on_each_class_of_cnf_small() -> None:
    """What the check computes (satisfiability, admissibility and safety of {o1}) is the
    same on every member of a class: the polarity flips are symmetries of the claim."""
    seen: dict[object, tuple[bool, bool, bool]] = {}
    for formula in enumerate_formulas(CNF_SCOPES["cnf-small"], reduce=False):
        case = Case(reduction_text(formula), frozenset([O1]))
        facts = (
            is_satisfiable(formula),
            case.holds(Property.ADMISSIBLE),
            case.holds(Property.SAFE),
        )
        assert seen.setdefault(cnf_class(formula), facts) == facts, formula


def test_conp_reduction_holds_on_cnf_tiny_and_small() -> None:
    for name in ("cnf-tiny", "cnf-small"):
        [result] = run_exhaustive(["conp-reduction"], CNF_SCOPES[name])
        assert result.verdict is ClaimVerdict.HOLDS and result.as_expected
        count = count_formulas(CNF_SCOPES[name])
        assert result.verdict_text == f"holds (exhaustive, scope {name}: {count} formulas)"


def plan_class(problem: PlanningProblem) -> tuple[object, ...]:
    objects = problem.objects
    images = []
    for perm in permutations(objects):
        m = dict(zip(objects, perm, strict=True))
        t = m.get
        images.append(
            (
                tuple(sorted(t(c, c) for c in problem.containers)),
                tuple(sorted((r, t(a, a), t(b, b)) for r, a, b in problem.relations)),
                tuple(sorted((f, t(o, o)) for f, o in problem.initial)),
                tuple((a, t(o, o)) for a, o in problem.skeleton),
                problem.horizon,
                len(objects),
            )
        )
    return min(images)


def test_plan_scopes_have_one_problem_per_class_of_the_plain_enumeration() -> None:
    for name, expected in (("plan-tiny", (300, 300)), ("plan-small", (2244, 4368))):
        scope = PLAN_SCOPES[name]
        reduced = list(enumerate_problems(scope))
        assert (len(reduced), count_problems(scope, reduce=False)) == expected
        plain_classes = {plan_class(p) for p in enumerate_problems(scope, reduce=False)}
        assert len(plain_classes) == len(reduced) == len({plan_class(p) for p in reduced})
        assert len(set(reduced)) == len(reduced)


def test_skeleton_property_smallest_counterexample_and_its_proof() -> None:
    [found] = run_exhaustive(["skeleton-property"], PLAN_SCOPES["plan-tiny"])
    assert found.verdict is ClaimVerdict.COUNTEREXAMPLE and found.as_expected
    assert found.smallest == (1, 2, 1, 0)  # horizon 1, P = find o1; find o1, no fact
    assert found.counterexample is not None
    assert found.counterexample.details["skeleton plan P"] == "find o1; find o1"
    assert found.proof == (
        "reduction-lab verify --claim skeleton-property --scope 'plan-tiny,horizon=0'"
    )
    assert "nothing smaller exists" in (smallest_text(found) or "")
    [below] = run_exhaustive(["skeleton-property"], parse_any_scope("plan-tiny,horizon=0"))
    assert below.verdict is ClaimVerdict.HOLDS and below.as_expected
    # The repaired claim holds where the Listing's encoding fails.
    [repaired] = run_exhaustive(["skeleton-property-repaired"], PLAN_SCOPES["plan-tiny"])
    assert repaired.verdict is ClaimVerdict.HOLDS
    assert get_claim("skeleton-property").expectation_within(0) is ClaimVerdict.HOLDS


def _verify(arguments: list[str]) -> tuple[int, str]:
    from click.testing import CliRunner

    from reduction_lab.cli import _register_commands, main_group

    _register_commands()
    result = CliRunner().invoke(main_group, ["verify", *arguments])
    return result.exit_code, result.stdout


def test_verify_takes_the_cnf_and_plan_scopes_and_leaves_out_the_other_inputs() -> None:
    code, out = _verify(["--scope", "cnf-tiny", "--claim", "conp-reduction", "--claim", "lin-zhao"])
    assert code == 0, out
    assert "holds (exhaustive, scope cnf-tiny: 9 formulas)" in out
    assert "lin-zhao: not enumerable: its input is a program of the fragment, not a 3-CNF" in out
    code, out = _verify(["--scope", "plan-tiny,horizon=0", "--claim", "skeleton-property"])
    assert code == 0 and "holds (exhaustive, scope plan-tiny,horizon=0: 100 problems)" in out
