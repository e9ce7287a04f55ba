"""The battery runner and ``reduction-lab verify``: reproducible whatever the workers."""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from reduction_lab.cli import _register_commands, main_group
from reduction_lab.theory.base import sample_seed
from reduction_lab.theory.battery import chunks, run_battery
from reduction_lab.theory.claims import CLAIMS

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
    result = CliRunner().invoke(main_group, ["verify", "--claim", "example-pi-prime"])
    assert result.exit_code == 0
    assert "holds on all samples" in result.output and "example-pi-prime" in result.output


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
        assert outcome.exit_code == 0, outcome.output
        (tmp_path / f"batch.{seed}.json").write_text(outcome.output)
    (tmp_path / "batch.5.json.part").write_text(outcome.output[:40])  # cut short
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
    assert claims["conp-reduction"].verdict == "holds on all samples"
    table = summariser.table(list(claims.values()))
    assert "| `conp-reduction` | 90 | 0 | 1–2, 4 | 0 |" in table
