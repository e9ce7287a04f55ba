"""A claim of my own about grounding reductions, tested as a user of reduction-lab would.

Claim: for a program Π without default negation and without constraints, *every*
D ⊆ HU(Π) is an admissible reduction of Π. (Π|_D ⊆ Π|_HU(Π) when every variable ranges
over D, and a positive program's single answer set, its least model, only grows with
its rules.)

Run it with pytest (hypothesis draws the programs)::

    python -m pytest docs/examples/test_my_claims.py

or through ``reduction-lab verify`` (the battery's seeded random samples)::

    reduction-lab verify --claim-module docs/examples/test_my_claims.py \\
        --claim positive-programs-admissible --samples 200
"""

from __future__ import annotations

from clingo import Function, Symbol
from hypothesis import example, given, settings
from hypothesis import strategies as st

from reduction_lab.claims import ClaimVerdict, program_claim, run_battery
from reduction_lab.reductions import Verdict, check_admissible
from reduction_lab.strategies import ProgramShape, domains, programs
from reduction_lab.syntax import Program, parse_program

POSITIVE = ProgramShape(negation_probability=0.0, max_negative=0, constraint_probability=0.0)
"""Random programs of the paper's fragment with no `not` and no integrity constraint."""

STATEMENT = (
    "For a program Π without default negation and without constraints, every non-empty "
    "D ⊆ HU(Π) is an admissible reduction of Π."
)


def positive_admissible(program: Program, domain: frozenset[Symbol]) -> str | None:
    """The claim on one (Π, D): ``None`` if it holds, else what went wrong."""
    if not domain:  # the checker refuses D = ∅ (Π without constants)
        return None
    result = check_admissible(program, domain)
    if result.verdict == Verdict.HOLDS:
        return None
    return f"D is not admissible: {result.witness}"


# The claim as a Claim object: `verify --claim-module` finds it (any module-level Claim),
# and run_battery runs it on the same random and parallel engines as the paper's claims.
POSITIVE_PROGRAMS_ADMISSIBLE = program_claim(
    "positive-programs-admissible",
    STATEMENT,
    positive_admissible,
    title="Positive programs: every reduction is admissible",
    shape=POSITIVE,
)


@st.composite
def positive_programs_with_domains(draw: st.DrawFn) -> tuple[Program, frozenset[Symbol]]:
    program = draw(programs(POSITIVE, max_rules=3))
    return program, draw(domains(program))


# A comparison drops the instance X = b from Π|_{a}: Π|_D is smaller, yet admissible.
DROPPED_INSTANCE = parse_program("e(b). q :- e(X), X != a. p :- q.")


@settings(max_examples=60, derandomize=True, deadline=None)
@given(positive_programs_with_domains())
@example((DROPPED_INSTANCE, frozenset({Function("a")})))
def test_every_reduction_of_a_positive_program_is_admissible(
    pair: tuple[Program, frozenset[Symbol]],
) -> None:
    program, domain = pair
    assert positive_admissible(program, domain) is None


def test_the_checker_api_on_the_dropped_instance() -> None:
    result = check_admissible(DROPPED_INSTANCE, [Function("a")])
    assert result.verdict == Verdict.HOLDS and result.witness is None


def test_the_claim_on_the_battery_in_two_worker_processes() -> None:
    [result] = run_battery([POSITIVE_PROGRAMS_ADMISSIBLE], samples=60, seed=0, workers=2)
    # A random run never says "holds" without saying on what.
    assert result.verdict is ClaimVerdict.HOLDS and result.as_expected
    assert result.verdict_text == "holds on 60 random samples (seed 0)"
    # No counterexample in 60 samples: the counterexample rate is below 6% (95% Wilson).
    assert result.coverage.hit_rate.hits == 0 and result.coverage.hit_rate.high < 0.07
