"""Each claim of the paper, as a property test with explicit examples and a fixed seed.

Claims that hold are tested on hypothesis samples; claims that fail keep their
smallest counterexample as a test asserting that the claim fails on it.
"""

from __future__ import annotations

from clingo import Function
from hypothesis import example, given, settings
from hypothesis import strategies as st

from reduction_lab.generators.domains import ProgramWithDomain, programs_with_domains
from reduction_lab.generators.planning import PlanningProblem, problems, satisfies
from reduction_lab.generators.programs import SHAPES, ProgramSpec, program_specs
from reduction_lab.generators.sat_reduction import Formula, formulas
from reduction_lab.reductions import Property
from reduction_lab.syntax import parse_program
from reduction_lab.theory import (
    conp_reduction,
    definitions,
    example_pi_prime,
    lin_zhao,
    loop_admissible_implies_admissible,
    loop_admissible_not_safe,
    loop_admissible_repaired,
    planning_reduction_property,
    skeleton_property,
)
from reduction_lab.theory.common import Case

A, B = Function("a"), Function("b")
FAST = settings(max_examples=40, derandomize=True, deadline=None)
SLOW = settings(max_examples=8, derandomize=True, deadline=None)
pairs = st.sampled_from(sorted(SHAPES)).flatmap(lambda s: programs_with_domains(SHAPES[s]))


def spec(text: str) -> ProgramSpec:
    """A ProgramSpec standing for a hand-written program (only its text is used)."""
    return _TextSpec(text)


class _TextSpec(ProgramSpec):
    def __init__(self, text: str) -> None:
        object.__setattr__(self, "rules", ())
        object.__setattr__(self, "_text", text)

    def text(self) -> str:
        return self._text


# The smallest counterexample to the theorem "loop-admissible implies admissible".
SMALLEST_LOOP_ADMISSIBLE_NOT_ADMISSIBLE = ProgramWithDomain(
    spec("e(b).\nq :- e(X), X != a.\np :- not q.\n"), frozenset([A])
)


# --- Theorem 1 (Lin and Zhao) ---------------------------------------------------------


@FAST
@given(st.sampled_from(sorted(SHAPES)).flatmap(lambda s: program_specs(s)))
@example(spec("p :- q.\nq :- p.\np :- not r.\nr :- not p.\n"))
@example(spec("a :- b.\nb :- a.\n"))
def test_lin_zhao_holds(program: ProgramSpec) -> None:
    assert lin_zhao.check(program) is None


def test_lin_zhao_detects_a_wrong_loop_formula() -> None:
    # The check would notice if a loop formula were evaluated wrongly: {p, q} is a
    # model of p :- q. q :- p. that is not an answer set, and only LF({p,q}) says so.
    from reduction_lab.grounding import ground

    program = ground(parse_program("p :- q. q :- p."))
    both = frozenset([Function("p"), Function("q")])
    assert not lin_zhao.loop_formula_holds(both, program, both)


# --- Example Π′ --------------------------------------------------------------------------


def test_example_pi_prime_holds() -> None:
    assert example_pi_prime.check(example_pi_prime.PI_PRIME) is None


def test_example_pi_prime_check_can_fail() -> None:
    # Without the constraint, {a} is admissible: the check reports it.
    assert example_pi_prime.check("f(a). f(b). g(a,b).\n") is not None


# --- coNP-hardness reduction ------------------------------------------------------------


@FAST
@given(formulas())
@example(Formula(1, ((1,), (-1,))))  # unsatisfiable
@example(Formula(3, ((1, 2, 3),)))  # satisfiable
@example(Formula(2, ()))  # no clause
def test_conp_reduction_holds(formula: Formula) -> None:
    assert conp_reduction.check(formula) is None


# --- definitions -------------------------------------------------------------------------


@FAST
@given(pairs)
@example(ProgramWithDomain(spec("f(a). f(b). g(a,b).\n:- g(X,Y), f(X), f(Y).\n"), frozenset([A])))
def test_definitions_hold(sample: ProgramWithDomain) -> None:
    assert definitions.check(sample) is None


# --- loop-admissible implies admissible: FALSE ----------------------------------------


def test_loop_admissible_does_not_imply_admissible_on_the_smallest_counterexample() -> None:
    sample = SMALLEST_LOOP_ADMISSIBLE_NOT_ADMISSIBLE
    case = Case.of(sample)
    assert case.holds(Property.LOOP_ADMISSIBLE)
    assert not case.holds(Property.ADMISSIBLE)
    found = loop_admissible_implies_admissible.check(sample)
    assert found is not None
    assert found.details["answer set of Π|_D in no answer set of Π"] == "{p, e(b)}"


def test_the_counterexample_breaks_case_2_of_the_proof() -> None:
    # I_D = {e(b), p}; condition 1 is met by I' = {q}; but then LF({p}, Π) = p ⊃ ¬q is
    # false in I_D ∪ I': the loop {p} ⊆ I_D is case 2, evaluated by the proof on I_D alone.
    case = Case.of(SMALLEST_LOOP_ADMISSIBLE_NOT_ADMISSIBLE)
    union = frozenset([Function("e", [B]), Function("p"), Function("q")])
    assert lin_zhao.loop_formula_holds(
        frozenset([Function("p")]), case.reduced, union - {Function("q")}
    )
    assert not lin_zhao.loop_formula_holds(frozenset([Function("p")]), case.full, union)


@SLOW
@given(pairs)
@example(SMALLEST_LOOP_ADMISSIBLE_NOT_ADMISSIBLE)
@example(ProgramWithDomain(spec("f(a). f(b).\n:- f(X), f(Y), X != Y.\n"), frozenset([A, B])))
def test_loop_admissible_implies_admissible_check_runs(sample: ProgramWithDomain) -> None:
    # Counterexamples are rare in random samples (about 1 in 1000), so the examples give
    # one of each answer; on every input the check reports exactly the checker's
    # counterexamples.
    found = loop_admissible_implies_admissible.check(sample)
    case = Case.of(sample)
    counterexample = case.holds(Property.LOOP_ADMISSIBLE) and not case.holds(Property.ADMISSIBLE)
    assert (found is not None) == counterexample


# --- the repaired theorem ----------------------------------------------------------------


# The checker's counterexample through case 4 of the proof (docs/definitions.md): the
# loop {p, q} of both Π and Π|_D meets I_D and I′.
CASE_4 = ProgramWithDomain(
    spec("p :- not z.\np :- q.\nq :- p, x(X).\nx(X) :- w(X).\nw(b).\nz :- w(X).\ns(a).\n"),
    frozenset([A]),
)


def test_loop_admissible_does_not_imply_admissible_through_case_4_either() -> None:
    assert loop_admissible_implies_admissible.check(CASE_4) is not None


@FAST
@given(pairs)
@example(SMALLEST_LOOP_ADMISSIBLE_NOT_ADMISSIBLE)
@example(CASE_4)
def test_repaired_theorem_holds(sample: ProgramWithDomain) -> None:
    assert loop_admissible_repaired.check(sample) is None


def test_the_repair_excludes_the_counterexample() -> None:
    case = Case.of(SMALLEST_LOOP_ADMISSIBLE_NOT_ADMISSIBLE)
    assert not loop_admissible_repaired.support_preserving(case)


# --- loop-admissible need not be safe: a witness ----------------------------------------

# Found by `reduction-lab verify --claim loop-admissible-not-safe --samples 100` (seed 0).
SAFE_WITNESS = ProgramWithDomain(
    spec("d(c,b).\np :- d(c,b), not p, not q.\np :- d(X,b).\n"), frozenset([B])
)


def test_a_loop_admissible_reduction_that_is_not_safe() -> None:
    found = loop_admissible_not_safe.check(SAFE_WITNESS)
    assert found is not None
    # Π|_{b} has no answer set at all: admissible and loop-admissible vacuously.
    assert found.details["also admissible and meets the repaired condition 1*"] == "yes"


# A witness where Π|_D has an answer set: {d(b), p} extends to {d(b), p, r}, but the
# answer set {d(b), q, r} of Π contains no answer set of Π|_{a} (r needs X = b).
STRONG_WITNESS = ProgramWithDomain(
    spec("d(b).\np :- not q.\nq :- not p.\n:- q, not r.\nr :- d(X), X != a.\n"),
    frozenset([A]),
)


def test_a_repaired_loop_admissible_reduction_with_answer_sets_that_is_not_safe() -> None:
    case = Case.of(STRONG_WITNESS)
    assert case.holds(Property.LOOP_ADMISSIBLE) and case.holds(Property.ADMISSIBLE)
    assert loop_admissible_repaired.support_preserving(case)
    assert not case.holds(Property.SAFE)
    found = loop_admissible_not_safe.check(STRONG_WITNESS)
    assert found is not None
    assert found.details["answer set of Π containing no answer set of Π|_D"] == "{q, r, d(b)}"


# --- Property 1: FALSE as encoded in the Listing -------------------------------------------

FIND_THEN_ANYTHING = PlanningProblem(("o1",), (), (), (("found", "o1"),), (("find", "o1"),), 2)
REPEATED = PlanningProblem(("o1",), (), (), (), (("find", "o1"), ("find", "o1")), 2)


def test_skeleton_property_fails_when_the_last_subtask_is_not_the_last_action() -> None:
    found = skeleton_property.check(FIND_THEN_ANYTHING)
    assert found is not None and found.details["failed"].startswith("(b)")


def test_skeleton_property_fails_on_a_repeated_action_even_at_the_first_horizon() -> None:
    # P = find o1; find o1 needs two finds, but T1 <= T2 lets one occurrence serve both.
    one = PlanningProblem(REPEATED.objects, (), (), (), REPEATED.skeleton, 1)
    assert not satisfies((("find", "o1"),), one.skeleton)
    found = skeleton_property.check(one)
    assert found is not None and found.details["trajectory"] == "find o1"


@SLOW
@given(problems(max_objects=2, max_horizon=4))
@example(FIND_THEN_ANYTHING)
@example(REPEATED)
def test_repaired_skeleton_property_holds(problem: PlanningProblem) -> None:
    assert skeleton_property.check_repaired(problem) is None


# --- Property 2 ------------------------------------------------------------------------------


@SLOW
@given(problems(max_objects=3, max_horizon=3))
@example(PlanningProblem(("o1", "o2"), ("o2",), (("in", "o1", "o2"),), (), (("find", "o1"),), 1))
def test_planning_reduction_property(problem: PlanningProblem) -> None:
    assert planning_reduction_property.check(problem) is None


def test_planning_reduction_property_needs_every_looked_at_object_in_r() -> None:
    # The robot holds o2 (a fluent h(held,o2,0)) but no relation fact links it: D* leaves
    # o2 out, Π*|_D* does not derive holding(0), and lets the robot grab o1 with a full hand.
    held = (("found", "o1"), ("held", "o2"))
    without = PlanningProblem(("o1", "o2"), (), (), held, (("grab", "o1"),), 1)
    found = planning_reduction_property.check(without)
    assert found is not None and "is in no answer set of Π*" in found.details["failed"]
    with_edge = PlanningProblem(
        ("o1", "o2"), (), (("holds", "r", "o2"),), held, without.skeleton, 1
    )
    assert planning_reduction_property.check(with_edge) is None
