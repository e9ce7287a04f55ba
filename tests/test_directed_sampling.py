"""Random sampling that finds what exists: the directed shapes and the hit rate.

At ``verify``'s default of 200 samples, every master seed 0-19 must find the
counterexample of "loop-admissible implies admissible", the witness of
"loop-admissible need not be safe" and the failure of Property 1 (the search stops at
the first hit, :func:`~reduction_lab.theory.hit_rate.first_hit`); the claims that hold
must still hold on the directed samples; and the structural shapes must still draw
the samples they drew before the directed ones were added.
"""

from __future__ import annotations

import pytest
from clingo import Function
from hypothesis import HealthCheck, find, settings

from reduction_lab.generators.choices import RandomChooser
from reduction_lab.generators.domains import (
    build_program_with_domain,
    build_strict_domain,
    fact_constants,
    programs_with_domains,
)
from reduction_lab.generators.shapes import DIRECTED_BIASES, SHAPES, SUPPORT_GAP
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.theory import loop_admissible_implies_admissible
from reduction_lab.theory.battery import run_battery
from reduction_lab.theory.common import (
    SHAPE_NAMES,
    STRUCTURAL_SHAPE_NAMES,
    sample_program_with_domain,
)
from reduction_lab.theory.hit_rate import first_hit, hit_rate, hit_rates, wilson_interval

DEFAULT_SAMPLES = 200
TARGETS = ("loop-admissible-implies-admissible", "loop-admissible-not-safe", "skeleton-property")


@pytest.mark.parametrize("claim", TARGETS)
def test_the_default_run_finds_the_known_failure_at_every_seed(claim: str) -> None:
    missed = [seed for seed in range(20) if first_hit(claim, DEFAULT_SAMPLES, seed) is None]
    assert missed == []


def test_the_first_hit_is_the_first_failing_sample_of_the_run() -> None:
    claim = "loop-admissible-implies-admissible"
    index, _found = first_hit(claim, DEFAULT_SAMPLES, 3) or (None, None)
    assert index is not None
    assert first_hit(claim, index, 3) is None  # nothing before it
    [result] = run_battery([claim], samples=index + 1, seed=3)
    assert result.failures == 1


def test_the_hit_rate_counts_what_the_battery_counts() -> None:
    names = ["loop-admissible-implies-admissible", "loop-admissible-not-safe"]
    rates = hit_rates(names, 60, seed=1)
    results = run_battery(names, samples=60, seed=1)
    assert [r.hits for r in rates] == [r.failures for r in results]
    assert all(r.hits > 0 for r in rates)  # about 6 in 100 samples
    assert hit_rate(names[0], 60, seed=1).hits == rates[0].hits


def test_the_claims_that_hold_still_hold_on_the_directed_samples() -> None:
    names = ["definitions", "loop-admissible-repaired"]
    directed = SHAPE_NAMES.index(DIRECTED_BIASES[0])
    # 150 samples of the three directed shapes, in turn
    rates = hit_rates(
        names,
        150,
        seed=0,
        samplers={
            "program-with-domain": lambda s, k: sample_program_with_domain(
                s, k, SHAPE_NAMES[directed:]
            )
        },
    )
    assert [(r.hits, r.errors) for r in rates] == [(0, 0), (0, 0)]


def test_the_structural_shapes_draw_the_samples_they_drew_before() -> None:
    # seed ≡ 0, 1, 2 (mod 6) gives the shape seed mod 3 gave when only those three existed
    for seed in range(36):
        old = sample_program_with_domain(seed, 4, STRUCTURAL_SHAPE_NAMES)
        if seed % 6 < 3:
            assert sample_program_with_domain(seed, 4) == old
        else:
            assert sample_program_with_domain(seed, 4).spec.rules != old.spec.rules


@pytest.mark.parametrize("bias", DIRECTED_BIASES)
def test_a_directed_program_negates_the_head_of_a_rule_with_variables(bias: str) -> None:
    shape = SHAPES[bias]
    for seed in range(40):
        sample = build_program_with_domain(RandomChooser.from_seed(seed), shape)
        rules = sample.spec.rules
        sources = {r.head.predicate for r in rules if r.head and r.variables and r.positive}
        assert any(a.predicate in sources for r in rules for a in r.negative), sample
        universe = herbrand_universe(sample.program())
        if len(universe) >= 2:  # D a strict subset, missing a constant of a fact
            assert sample.domain < universe, sample
            assert fact_constants(sample.spec) - sample.domain, sample


def test_a_strict_domain_leaves_out_a_constant_it_is_given() -> None:
    a, b, c = Function("a"), Function("b"), Function("c")
    for seed in range(30):
        domain = build_strict_domain(RandomChooser.from_seed(seed), {a, b, c}, outside={c})
        assert domain and c not in domain
    assert build_strict_domain(RandomChooser.from_seed(0), {a}, outside={a}) == {a}


def test_hypothesis_shrinks_a_directed_counterexample_to_three_rules() -> None:
    found = find(
        programs_with_domains(SUPPORT_GAP),
        lambda sample: loop_admissible_implies_admissible.check(sample) is not None,
        settings=settings(
            derandomize=True, max_examples=200, suppress_health_check=list(HealthCheck)
        ),
    )
    assert len(found.spec.rules) <= 3, found


def test_wilson_intervals() -> None:
    low, high = wilson_interval(5, 10)
    assert (round(low, 4), round(high, 4)) == (0.2366, 0.7634)
    assert wilson_interval(0, 0) == (0.0, 1.0)
    assert wilson_interval(10, 10)[1] == 1.0
    assert wilson_interval(1, 1000)[0] > 0
