"""CI's run of the whole battery: every claim on a few hundred samples, with the verdicts
documented in docs/theory-findings.md. A change of verdict here is a finding, not a flaky
test: the seed is fixed, so the samples are too. The planning claims run on 300 samples
(about 0.5 s per sample of the three together on one core: docs/benchmarks.md, "Theory
battery"), and most of them have solutions, so the claims are not vacuous there."""

from __future__ import annotations

from reduction_lab.theory.battery import run_battery
from reduction_lab.theory.claims import CLAIMS
from reduction_lab.theory.report import EXIT_AS_EXPECTED, exit_status

PLANNING = ["skeleton-property", "skeleton-property-repaired", "planning-reduction-property"]
EXPECTED = {
    "lin-zhao": "holds",
    "example-pi-prime": "holds",
    "conp-reduction": "holds",
    "definitions": "holds",
    "loop-admissible-implies-admissible": "counterexample",
    "loop-admissible-repaired": "holds",
    "loop-admissible-not-safe": "witnessed",
    "skeleton-property": "counterexample",
    "skeleton-property-repaired": "holds",
    "planning-reduction-property": "holds",
}


def test_every_claim_on_a_few_hundred_samples() -> None:
    others = [name for name in CLAIMS if name not in PLANNING]
    results = run_battery(others, samples=300, seed=0, workers=2)
    results += run_battery(PLANNING, samples=300, seed=0, workers=2)
    verdicts = {r.name: r.verdict for r in results}
    assert verdicts == EXPECTED
    # The registry records the same verdicts, so `verify` exits 0 on this run.
    assert {name: claim.expectation for name, claim in CLAIMS.items()} == EXPECTED
    assert exit_status(results) == EXIT_AS_EXPECTED
    assert all(r.coverage.complete and r.coverage.seed == 0 for r in results if r.samples > 1)
    assert all(r.errors == 0 for r in results), [r.first_error for r in results]
    by_definition = {r.name: r.by_definition for r in results}
    # Only Property 2 has samples that hold by definition (D* = HU(Π*)), and not all.
    assert 0 < by_definition.pop("planning-reduction-property") < 300
    assert set(by_definition.values()) == {0}
    for r in results:
        if r.verdict in ("counterexample", "witnessed"):
            assert r.counterexample is not None and r.counterexample.program
