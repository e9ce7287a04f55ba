"""A tempting claim that is false, to see how reduction-lab reports one.

Claim (false): grounding over any D ⊆ HU(Π) keeps the answer sets, i.e. Π|_D and
Π|_HU(Π) have the same answer sets. Hypothesis finds a counterexample and shrinks it to
a short program; ``verify --claim-module`` reports the smallest one found and exits 1,
since the claim records that it holds.

    python -m pytest docs/examples/test_false_claim.py        # fails: a falsifying example
    reduction-lab verify --claim-module docs/examples/test_false_claim.py \\
        --claim reduction-keeps-answer-sets                   # exit 1: a counterexample
"""

from __future__ import annotations

from clingo import Symbol
from hypothesis import given, settings
from hypothesis import strategies as st

from reduction_lab.claims import ClaimVerdict, program_claim, run_battery
from reduction_lab.grounding import ground
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.semantics import answer_sets
from reduction_lab.strategies import domains, programs
from reduction_lab.syntax import Program


def keeps_answer_sets(program: Program, domain: frozenset[Symbol]) -> str | None:
    reduced = {frozenset(a) for a in answer_sets(ground(program, domain, "exact"))}
    full = {frozenset(a) for a in answer_sets(ground(program, None, "exact"))}
    if reduced == full:
        return None
    return f"Π|_D has {len(reduced)} answer set(s), Π|_HU(Π) {len(full)}, not the same"


REDUCTION_KEEPS_ANSWER_SETS = program_claim(
    "reduction-keeps-answer-sets",
    "For every D ⊆ HU(Π), Π|_D and Π|_HU(Π) have the same answer sets.",
    keeps_answer_sets,
)


@st.composite
def programs_and_domains(draw: st.DrawFn) -> tuple[Program, frozenset[Symbol]]:
    program = draw(programs(max_rules=3, min_constants=2))
    universe = herbrand_universe(program)
    return program, draw(domains(universe).filter(lambda domain: domain != universe))


@settings(max_examples=100, derandomize=True, deadline=None)
@given(programs_and_domains())
def test_the_reduction_keeps_the_answer_sets(pair: tuple[Program, frozenset[Symbol]]) -> None:
    assert keeps_answer_sets(*pair) is None


def test_the_battery_confirms_the_claim() -> None:
    [result] = run_battery([REDUCTION_KEEPS_ANSWER_SETS], samples=30, seed=0)
    assert result.verdict is ClaimVerdict.HOLDS, result.counterexample
