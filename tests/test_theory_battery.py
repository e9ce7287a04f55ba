"""The battery runner and ``reduction-lab verify``: reproducible whatever the workers."""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from reduction_lab.claims import program_claim
from reduction_lab.cli import _register_commands, main_group
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.reductions import Verdict, check_admissible
from reduction_lab.syntax import Program
from reduction_lab.theory.base import sample_seed
from reduction_lab.theory.battery import chunks, run_battery
from reduction_lab.theory.claims import CLAIMS
from reduction_lab.theory.report import EXIT_UNEXPECTED, EXIT_UNKNOWN, exit_status
from reduction_lab.theory.verdicts import (
    Z_95,
    ClaimVerdict,
    Coverage,
    HitRate,
    Mode,
    decide,
    wilson,
)

QUICK = ["lin-zhao", "example-pi-prime", "loop-admissible-not-safe"]


def _summary(results: list) -> list[tuple]:
    return [(r.name, r.samples, r.verdict, r.failures, r.counterexample) for r in results]


def test_every_claim_of_the_issue_is_registered() -> None:
    assert {
        "lin-zhao",
        "example-pi-prime",
        "conp-reduction",
        "definitions",
        "loop-admissible-implies-admissible",
        "loop-admissible-not-safe",
        "skeleton-property",
        "planning-reduction-property",
    } <= set(CLAIMS)
    for claim in CLAIMS.values():
        assert claim.statement and claim.title


def test_sample_seeds_do_not_depend_on_chunking() -> None:
    assert sample_seed(0, "x", 5) == sample_seed(0, "x", 5) != sample_seed(1, "x", 5)
    assert chunks(1000, 50) == [(k, k + 50) for k in range(0, 1000, 50)]
    assert chunks(40, 50, workers=2) == [(k, k + 5) for k in range(0, 40, 5)]


def test_same_seed_same_results_whatever_the_workers() -> None:
    serial = run_battery(QUICK, samples=100, seed=0, workers=1)
    parallel = run_battery(QUICK, samples=100, seed=0, workers=2)
    assert _summary(serial) == _summary(parallel)
    by_name = {r.name: r for r in serial}
    assert by_name["example-pi-prime"].samples == 1
    assert by_name["lin-zhao"].verdict == "holds"
    # A claim with many failing samples: the same smallest counterexample either way.
    (one,) = run_battery(["skeleton-property"], samples=16, seed=0, workers=1)
    (two,) = run_battery(["skeleton-property"], samples=16, seed=0, workers=2)
    assert one.verdict == "counterexample" and one.failures >= 1
    assert _summary([one]) == _summary([two])


def test_verify_json_output_and_exit_code() -> None:
    _register_commands()
    runner = CliRunner()
    result = runner.invoke(
        main_group,
        [
            "verify",
            "--claim",
            "example-pi-prime",
            "--claim",
            "skeleton-property",
            "--samples",
            "12",
            "--format",
            "json",
        ],
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    names = [c["name"] for c in data["claims"]]
    assert names == ["example-pi-prime", "skeleton-property"]
    for claim in data["claims"]:
        assert set(claim) >= {"name", "samples", "verdict", "counterexample", "seconds"}
        assert claim["holds_by_definition"] == 0  # neither claim has such samples
        assert claim["verdict"] in ("holds", "counterexample", "witnessed", "not witnessed")
        assert claim["as_expected"] is True
    assert data["claims"][0]["verdict"] == "holds" and data["claims"][0]["counterexample"] is None


def test_samples_that_hold_by_definition_are_counted_apart_and_hold_when_checked() -> None:
    # Property 2 on D* = HU(Π*): the battery counts such samples instead of checking them;
    # the count is exactly the samples the predicate recognises, and checking them anyway
    # (by computation, as before the shortcut) finds no counterexample.
    claim = CLAIMS["planning-reduction-property"]
    assert claim.holds_by_definition is not None
    samples = [claim.sample(sample_seed(3, claim.stream, index), 4) for index in range(24)]
    whole = [problem for problem in samples if claim.holds_by_definition(problem)]
    assert 0 < len(whole) < len(samples)  # both kinds occur: the count is informative
    assert all(claim.check(problem) is None for problem in whole)
    # A run decides a sample through Claim.evaluate: by definition exactly when the
    # predicate says so, and otherwise by the check, which finds nothing on these samples.
    for problem in samples[:8]:
        outcome = claim.evaluate(problem)
        assert outcome.by_definition == claim.holds_by_definition(problem)
        assert outcome.counterexample is None
    [result] = run_battery([claim.name], samples=24, seed=3)
    assert result.by_definition == len(whole)
    assert result.samples == 24 and result.verdict == "holds"
    assert result.to_json()["holds_by_definition"] == len(whole)


def test_verify_text_table() -> None:
    _register_commands()
    result = CliRunner().invoke(
        main_group,
        ["verify", "--claim", "example-pi-prime", "--claim", "lin-zhao", "--samples", "5"],
    )
    assert result.exit_code == 0
    assert "holds (one fixed input)" in result.output
    assert "holds on 5 random samples (seed 0)" in result.output
    assert "holds on all samples" not in result.output  # says what it covers


def test_the_json_keeps_the_old_fields_and_adds_the_coverage() -> None:
    [result] = run_battery(["lin-zhao"], samples=7, seed=2)
    data = result.to_json()
    old = ["name", "kind", "samples", "holds_by_definition", "verdict", "failing_samples"]
    old += ["counterexample", "errors", "first_error", "seconds"]
    assert list(data)[: len(old)] == old
    assert (data["samples"], data["verdict"], data["expected"], data["as_expected"]) == (
        7,
        "holds",
        "holds",
        True,
    )
    assert data["verdict_text"] == "holds on 7 random samples (seed 2)"
    coverage = data["coverage"]
    assert (coverage["mode"], coverage["samples"], coverage["seed"], coverage["left"]) == (
        "random",
        7,
        2,
        0,
    )
    assert coverage["hit_rate"]["hits"] == 0 and coverage["hit_rate"]["wilson_95"][0] == 0


def test_wilson_interval_matches_the_closed_forms() -> None:
    # At 0 hits the upper end is z²/(n+z²); the interval contains the estimate and
    # narrows with n; 144 of 100 000 (the long run of loop-admissible-implies-admissible).
    z2 = Z_95**2
    assert wilson(0, 200).high == pytest.approx(z2 / (200 + z2))
    assert wilson(200, 200).low == pytest.approx(200 / (200 + z2))
    rate = wilson(144, 100_000)
    assert rate.low < rate.estimate == 0.00144 < rate.high
    assert (rate.high - rate.low) < (wilson(14, 10_000).high - wilson(14, 10_000).low)
    assert wilson(0, 0) == HitRate(0, 0, 0.0, 1.0)
    with pytest.raises(ValueError):
        wilson(3, 2)


def test_a_time_limit_gives_unknown_never_holds() -> None:
    [cut] = run_battery(["lin-zhao"], samples=50, seed=0, time_limit=1e-6)
    assert cut.verdict is ClaimVerdict.UNKNOWN and not cut.as_expected
    assert cut.coverage.left == 50 - cut.coverage.decided > 0
    assert exit_status([cut]) == EXIT_UNKNOWN
    assert cut.verdict_text.startswith("unknown: time limit reached after")
    # A decided verdict stands even when the limit cut the rest: one counterexample is enough.
    found = Coverage(Mode.RANDOM, planned=50, decided=3, seed=0, hits=1)
    assert decide(1, found, existential=False) is ClaimVerdict.COUNTEREXAMPLE
    _register_commands()
    result = CliRunner().invoke(
        main_group, ["verify", "--claim", "lin-zhao", "--time-limit", "0.000001"]
    )
    assert result.exit_code == EXIT_UNKNOWN, result.output
    assert "unknown: time limit reached" in result.output


def test_claims_record_the_expected_verdicts() -> None:
    assert CLAIMS["loop-admissible-implies-admissible"].expectation is ClaimVerdict.COUNTEREXAMPLE
    assert CLAIMS["skeleton-property"].expectation is ClaimVerdict.COUNTEREXAMPLE
    assert CLAIMS["loop-admissible-not-safe"].expectation is ClaimVerdict.WITNESSED
    assert CLAIMS["lin-zhao"].expectation is ClaimVerdict.HOLDS
    with pytest.raises(ValueError, match="universal claim expects holds or counterexample"):
        program_claim("x", "s", never_fails, expected=ClaimVerdict.WITNESSED)


def never_fails(program: object, domain: object) -> None:
    return None


MISSED = program_claim(
    "never-found",
    "A false claim whose counterexample no sample shows.",
    never_fails,
    expected=ClaimVerdict.COUNTEREXAMPLE,
)


def test_a_missed_counterexample_is_a_failure_of_the_verifier(tmp_path: Path) -> None:
    [result] = run_battery([MISSED], samples=20, seed=0)
    assert result.verdict is ClaimVerdict.HOLDS and not result.as_expected
    assert exit_status([result]) == EXIT_UNEXPECTED
    module = tmp_path / "missed_claims.py"
    module.write_text(
        "from reduction_lab.claims import ClaimVerdict, program_claim\n"
        "def never(program, domain):\n    return None\n"
        "MISSED = program_claim('never-found', 's', never, "
        "expected=ClaimVerdict.COUNTEREXAMPLE)\n"
    )
    _register_commands()
    result = CliRunner().invoke(
        main_group,
        ["verify", "--claim-module", str(module), "--claim", "never-found", "--samples", "20"],
    )
    assert result.exit_code == EXIT_UNEXPECTED
    assert (
        "never-found: expected a counterexample, but none was found in 20 random samples "
        "(seed 0): the sampler missed it" in result.output
    )


def test_user_claims_run_the_same_serially_and_in_parallel() -> None:
    mine = program_claim("hu-is-admissible", "HU(Π) is admissible.", hu_is_admissible)
    serial = run_battery([mine, "lin-zhao"], samples=24, seed=5, workers=1)
    parallel = run_battery([mine, "lin-zhao"], samples=24, seed=5, workers=2)
    assert _summary(serial) == _summary(parallel)
    assert [r.verdict for r in serial] == [ClaimVerdict.HOLDS, ClaimVerdict.HOLDS]
    with pytest.raises(ValueError, match="given twice"):
        run_battery([mine, mine], samples=1)


def hu_is_admissible(program: Program, domain: frozenset) -> str | None:
    universe = herbrand_universe(program)
    if universe and check_admissible(program, universe).verdict != Verdict.HOLDS:
        return "HU(Π) is not admissible"
    return None


@pytest.mark.parametrize(
    "arguments",
    [["--claim", "nope"], ["--samples", "0"], ["--executor", "localhost:1"], ["--format", "xml"]],
)
def test_verify_bad_usage_exits_2(arguments: list[str]) -> None:
    from reduction_lab.cli import main

    with pytest.raises(SystemExit) as exit_info:
        main(["verify", *arguments])
    assert exit_info.value.code == 2


def test_dask_executor_gives_the_same_results() -> None:
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        address = cluster.scheduler_address.removeprefix("tcp://")
        remote = run_battery(QUICK, samples=60, seed=3, executor=f"dask://{address}")
    local = run_battery(QUICK, samples=60, seed=3, workers=1)
    assert _summary(remote) == _summary(local)


def _load_longrun_summariser():
    path = Path(__file__).resolve().parent.parent / "bench" / "theory_longrun.py"
    spec = importlib.util.spec_from_file_location("theory_longrun", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


def test_long_run_batches_add_up_and_a_cut_batch_does_not_count(tmp_path: Path) -> None:
    _register_commands()
    runner = CliRunner()
    for seed in (1, 2, 4):
        outcome = runner.invoke(
            main_group,
            [
                "verify",
                "--claim",
                "loop-admissible-not-safe",
                "--claim",
                "conp-reduction",
                "--samples",
                "30",
                "--seed",
                str(seed),
                "--format",
                "json",
            ],
        )
        # 30 samples may miss the remark's rare witness: then verify exits 1, and says so.
        report = json.loads(outcome.stdout)
        assert outcome.exit_code == report["exit_status"] in (0, 1), outcome.output
        (tmp_path / f"batch.{seed}.json").write_text(outcome.stdout)
    (tmp_path / "batch.5.json.part").write_text(outcome.stdout[:40])  # cut short
    summariser = _load_longrun_summariser()
    claims = {c.name: c for c in summariser.totals(sorted(tmp_path.glob("batch.*.json")))}
    separate = [
        run_battery(["loop-admissible-not-safe", "conp-reduction"], samples=30, seed=seed)
        for seed in (1, 2, 4)
    ]
    for index, name in enumerate(["loop-admissible-not-safe", "conp-reduction"]):
        assert claims[name].samples == 90
        assert claims[name].failing == sum(batch[index].failures for batch in separate)
        assert summariser.seed_ranges(claims[name].seeds) == "1–2, 4"
    assert claims["conp-reduction"].verdict == "holds on all these random samples"
    table = summariser.table(list(claims.values()))
    assert "| `conp-reduction` | 90 | 0 | 1–2, 4 | 0 |" in table


def _verify(arguments: list[str]) -> tuple[int, str, str]:
    """Run ``reduction-lab verify`` as the console script does: (exit code, stdout, stderr)."""
    _register_commands()
    result = CliRunner().invoke(main_group, ["verify", *arguments])
    return result.exit_code, result.stdout, result.stderr


def test_verify_scope_prints_the_random_runs_table_and_exits_by_the_records(
    tmp_path: Path,
) -> None:
    code, out, err = _verify(["--scope", "tiny", "--claim", "lin-zhao", "--claim", "definitions"])
    assert code == 0, out + err
    assert out.splitlines()[2].split()[:3] == ["claim", "inputs", "by"]  # the random table's
    assert "holds (exhaustive, scope tiny: 140 programs)" in out
    assert "holds (exhaustive, scope tiny: 140 programs / 212 pairs)" in out
    # Below the recorded size of its smallest counterexample (3 rules) a false claim is
    # expected to hold, so the proof of minimality exits 0 ...
    code, out, err = _verify(["--scope", "tiny", "--claim", "loop-admissible-implies-admissible"])
    assert code == 0 and "holds (exhaustive, scope tiny" in out, out + err
    # ... and a claim recorded false, with no recorded size, that holds is marked: exit 1.
    module = tmp_path / "never_false.py"
    module.write_text(
        "from reduction_lab.claims import ClaimVerdict, program_claim\n"
        "NEVER = program_claim('never-false', 's', lambda program, domain: None,\n"
        "                      expected=ClaimVerdict.COUNTEREXAMPLE)\n"
    )
    code, out, err = _verify(["--claim-module", str(module), "--scope", "tiny"])
    assert code == EXIT_UNEXPECTED and "a counterexample  ✗" in out, out + err
    assert "the smallest one lies outside this scope" in err
    code, out, _err = _verify(["--scope", "tiny", "--claim", "definitions", "--format", "json"])
    report = json.loads(out)
    assert report["exit_status"] == code == 0 and report["not_enumerable"] == []
    coverage = report["claims"][0]["coverage"]
    assert (coverage["mode"], coverage["scope"], coverage["programs"], coverage["pairs"]) == (
        "exhaustive",
        "tiny",
        140,
        212,
    )


def test_verify_scope_finds_the_smallest_counterexample_and_its_proof(tmp_path: Path) -> None:
    scope = "small,constraints=false,facts=1"
    name = "loop-admissible-implies-admissible"
    code, out, err = _verify(["--scope", scope, "--claim", name])
    assert code == 0, out + err
    assert "counterexample, smallest in scope small,constraints=false,facts=1 (pair" in out
    proof = f"reduction-lab verify --claim {name} --scope '{scope},total=2'"
    assert f"3 rules, 6 atoms, |D| = 1; nothing smaller exists: {proof}" in out
    data = json.loads(_verify(["--scope", scope, "--claim", name, "--format", "json"])[1])
    assert data["claims"][0]["smallest"] == {"rules": 3, "atoms": 6, "domain": 1}
    assert data["claims"][0]["proof"] == proof


def test_verify_scope_runs_user_claims(tmp_path: Path) -> None:
    module = tmp_path / "scoped_claims.py"
    module.write_text(
        "from reduction_lab.claims import ClaimVerdict, program_claim\n"
        "from reduction_lab.herbrand import herbrand_universe\n"
        "def inside(program, domain):\n"
        "    return None if domain <= herbrand_universe(program) else 'D not in HU'\n"
        "def one_rule(program, domain):\n"
        "    return 'two rules' if len(program.rules) > 1 else None\n"
        "INSIDE = program_claim('d-inside-hu', 's', inside)\n"
        "ONE = program_claim('one-rule', 's', one_rule, expected=ClaimVerdict.COUNTEREXAMPLE)\n"
    )
    arguments = ["--claim-module", str(module), "--scope", "tiny"]
    code, out, err = _verify([*arguments, "--claim", "d-inside-hu", "--claim", "one-rule"])
    assert code == 0, out + err
    assert "holds (exhaustive, scope tiny: 140 programs / 212 pairs)" in out
    assert "counterexample, smallest in scope tiny" in out
    assert f"--claim-module {module} --claim one-rule --scope 'tiny,total=1'" in out


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        (["--scope", "tiny", "--max-pairs", "10"], "more than the budget of 10"),
        (["--scope", "galaxy"], "unknown scope 'galaxy'"),
        (["--scope", "tiny", "--claim", "conp-reduction"], "no requested claim is enumerable"),
        (["--scope", "tiny", "--max-seconds", "0"], "--max-seconds"),
    ],
)
def test_verify_scope_bad_usage_is_one_line_exit_2(
    arguments: list[str], message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    from reduction_lab.cli import main

    with pytest.raises(SystemExit) as exit_info:
        main(["verify", *arguments])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1, err


def test_verify_scope_not_enumerable_claims_are_listed_and_a_cut_is_unknown() -> None:
    code, out, _err = _verify(
        ["--scope", "tiny", "--claim", "lin-zhao", "--claim", "conp-reduction"]
    )
    assert code == 0
    assert "conp-reduction: not enumerable: its input is a 3-CNF formula" in out
    assert "conp-reduction  " not in out.split("\n\n")[1]  # not a row of the table
    # --max-seconds is the old name of --time-limit: one budget for the whole run.
    for flag in ("--time-limit", "--max-seconds"):
        code, out, _err = _verify(["--scope", "tiny", "--claim", "definitions", flag, "0.000001"])
        assert code == EXIT_UNKNOWN and "unknown: time limit reached after 0 of 212" in out
