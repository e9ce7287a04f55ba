"""``reduction-lab eval`` on the built-in home: every variant, the rows, tables, plots,
resuming, workers and a Dask LocalCluster."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest
from conftest import built_in_homes

from reduction_lab.errors import ReductionLabError
from reduction_lab.evaluation import run as evaluation
from reduction_lab.evaluation import store
from reduction_lab.evaluation.config import EvalConfig
from reduction_lab.evaluation.rows import EvalRow
from reduction_lab.evaluation.tables import summarize, tables_markdown
from reduction_lab.planning.status import Status
from reduction_lab.planning.variants import (
    FULL,
    NEITHER,
    NO_ASP,
    NO_SGR,
    NO_SGR_NO_ASP,
    VARIANTS,
)
from reduction_lab.virtualhome import environment
from reduction_lab.virtualhome.instances import Instance, write_jsonl

ROW_FIELDS = {"instance", "variant", "status", "plan", "t_asp", "executable", "gcr", "length"}


def _homes(count: int) -> list[Instance]:
    return built_in_homes(count)


@pytest.fixture
def instances_file(tmp_path: Path) -> Path:
    path = tmp_path / "homes.jsonl"
    write_jsonl(_homes(2), path)
    return path


# No noise: every variant solves the home quickly, so the rows can be compared exactly.
# The machine as the CLI sees it (the simulator when it is installed).
CONFIG = EvalConfig(
    skeletons="synthetic:none", seed=1, timeout=20.0, environment=environment.detect()
)


def _comparable(rows: list[EvalRow]) -> list[tuple]:
    return sorted((r.instance, r.variant.name, r.status, r.plan, r.gcr) for r in rows)


def test_every_variant_writes_rows_tables_and_plots(instances_file: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    report = evaluation.run(instances_file, out, CONFIG, VARIANTS)
    rows = store.read_results(out / "results.jsonl")
    assert report.new_rows == len(rows) == 2 * len(VARIANTS)
    by = {(r.instance, r.variant): r for r in rows}
    assert len(by) == len(rows)  # one row per (instance, variant)
    assert {v for _, v in by} == set(VARIANTS)
    for row in rows:
        assert set(row.to_json()) >= ROW_FIELDS
        for line in row.plan:
            assert line.startswith("[") and line.rstrip().endswith(")")
    for (_, variant), row in by.items():
        if variant.asp:
            assert row.status is Status.SOLVED and row.length == len(row.plan) > 0, row
            assert row.t_asp is not None and row.domain is not None
        else:
            assert row.status is Status.NO_ASP and row.t_asp is None
            assert row.plan == row.skeleton
        assert (row.initial_plan is not None) == variant.skeleton
    full = [r for (_, v), r in by.items() if v == FULL]
    assert len(full) == 2
    for row in full:
        if CONFIG.environment.simulator:
            assert row.executable is True and row.executed_fraction == 1.0
            assert row.gcr is not None and 0.0 <= row.gcr <= 1.0
        else:
            assert row.executable is None and row.message.startswith("no simulator: ")
    tables = (out / "tables.md").read_text()
    for heading in ("Table 1", "Table 2", "Table 3", "| -SGR-ASP | the LLM's initial plan"):
        assert heading in tables
    assert sorted(p.name for p in report.plots) == ["gcr.png", "r_exec.png", "t_asp.png"]
    assert all(p.stat().st_size > 1000 for p in report.plots)


def test_an_interrupted_run_resumes_where_it_stopped(instances_file: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    variants = (FULL, NO_ASP, NO_SGR_NO_ASP)
    evaluation.run(instances_file, out, CONFIG, variants)
    results = out / "results.jsonl"
    before = store.read_results(results)
    # An interrupt during the last write: half a line.
    text = results.read_text()
    results.write_text(text[: len(text) - 20])
    again = evaluation.run(instances_file, out, CONFIG, variants)
    assert (again.new_rows, again.resumed_rows) == (1, 5)
    assert _comparable(store.read_results(results)) == _comparable(before)
    assert evaluation.run(instances_file, out, CONFIG, variants).new_rows == 0
    with pytest.raises(ReductionLabError, match=r"other settings .*skeletons"):
        evaluation.run(instances_file, out, replace(CONFIG, skeletons="synthetic:low"), variants)


def test_a_run_is_not_resumed_without_the_simulator_it_had(
    instances_file: Path, tmp_path: Path
) -> None:
    # Rows made with the simulator have R_exec and GCR, rows made without it have none:
    # the machine's data directory and simulator are recorded in run.json with the settings.
    out = tmp_path / "out"
    evaluation.run(instances_file, out, CONFIG, (NO_ASP,))
    recorded = json.loads((out / "run.json").read_text())
    assert {k: recorded[k] for k in ("data_dir", "simulator")} == CONFIG.environment.record()
    here = CONFIG.environment
    flipped = replace(here, simulator_problem=None if here.simulator_problem else "gone")
    with pytest.raises(ReductionLabError, match=r"other settings \(VirtualHome's simulator: "):
        evaluation.run(instances_file, out, replace(CONFIG, environment=flipped), (NO_ASP,))


def test_workers_give_the_same_rows(instances_file: Path, tmp_path: Path) -> None:
    variants = (FULL, NO_SGR, NO_ASP)
    evaluation.run(instances_file, tmp_path / "a", CONFIG, variants)
    evaluation.run(instances_file, tmp_path / "b", CONFIG, variants, workers=2)
    a = store.read_results(tmp_path / "a" / "results.jsonl")
    b = store.read_results(tmp_path / "b" / "results.jsonl")
    assert _comparable(a) == _comparable(b)


def test_a_dask_local_cluster_gives_the_same_rows(instances_file: Path, tmp_path: Path) -> None:
    distributed = pytest.importorskip("distributed")
    variants = (FULL, NO_ASP)
    evaluation.run(instances_file, tmp_path / "a", CONFIG, variants)
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        address = cluster.scheduler_address.removeprefix("tcp://")
        report = evaluation.run(
            instances_file, tmp_path / "d", CONFIG, variants, executor=f"dask://{address}"
        )
    assert report.new_rows == 4
    a = store.read_results(tmp_path / "a" / "results.jsonl")
    d = store.read_results(tmp_path / "d" / "results.jsonl")
    assert _comparable(a) == _comparable(d)


def test_summaries_follow_the_metrics() -> None:
    rows = [
        EvalRow(
            "a",
            FULL,
            Status.SOLVED,
            ("x",) * 4,
            1.0,
            4,
            "",
            executable=True,
            gcr=1.0,
            executed_fraction=1.0,
        ),
        EvalRow(
            "b",
            FULL,
            Status.TIMEOUT,
            (),
            5.0,
            0,
            "",
            executable=False,
            gcr=0.0,
            executed_fraction=0.0,
        ),
        EvalRow(
            "a",
            NO_ASP,
            Status.NO_ASP,
            ("x",) * 3,
            None,
            3,
            "",
            executable=False,
            gcr=0.5,
            executed_fraction=0.5,
        ),
    ]
    summary = summarize(rows, budget=10.0)
    assert list(summary) == [FULL, NO_ASP]
    assert summary[FULL].r_sol == 0.5
    assert summary[FULL].t_asp.mean == 5.5 and summary[FULL].t_asp.timeouts == 1
    assert summary[FULL].lengths.max == 4 and summary[FULL].lengths.n == 1
    assert summary[FULL].gcr.mean == 0.5 and summary[FULL].r_exec_strict == 0.5
    assert summary[NO_ASP].t_asp.n == 0 and summary[NO_ASP].lengths.n == 1
    text = tables_markdown(summary, "t")
    assert "(≥ 5.50 / ≥ 5.50 / ≥ 10.00) s" in text and "50.00 ± 50.00%" in text


def test_cli_usage_errors_are_one_line(run_cli, tmp_path: Path, instances_file: Path) -> None:
    for args, message in [
        (["--variants", "full,-X"], "'-X' is not one of"),
        (["--skeletons", "gpt"], "--skeletons 'gpt'"),
        (["--skeletons", "synthetic:medium"], "noise level 'medium'"),
        (["--executor", "tcp://x"], "dask://HOST:PORT"),
    ]:
        result = run_cli(
            "eval", "--instances", str(instances_file), "--out", str(tmp_path / "o"), *args
        )
        assert result.exit_code == 2, (args, result)
        assert message in result.stderr and len(result.stderr.strip().splitlines()) == 1
    missing = run_cli(
        "eval", "--instances", str(tmp_path / "none.jsonl"), "--out", str(tmp_path / "o")
    )
    assert missing.exit_code == 2 and "does not exist" in missing.stderr


def test_cli_run(run_cli, tmp_path: Path, instances_file: Path) -> None:
    out = tmp_path / "cli"
    result = run_cli(
        "eval",
        "--instances",
        str(instances_file),
        "--out",
        str(out),
        "--variants",
        "full,-ASP",
        "--limit",
        "1",
    )
    assert result.exit_code == 0, result.stderr
    assert "evaluated 1 instances" in result.stdout
    rows = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert {r["variant"] for r in rows} == {"full", "-ASP"}


def test_cli_data_dir_is_checked(run_cli, tmp_path: Path, instances_file: Path) -> None:
    result = run_cli(
        "eval",
        "--instances",
        str(instances_file),
        "--out",
        str(tmp_path / "o"),
        "--data-dir",
        str(tmp_path / "nowhere"),
    )
    assert result.exit_code == 2 and len(result.stderr.strip().splitlines()) == 1, result
    assert not (tmp_path / "o").exists()


def test_rows_round_trip_and_ablation_records_are_read() -> None:
    error = EvalRow.error("i", FULL, "no plan for i")
    line = {
        "instance": "i",
        "variant": "full",
        "status": "error",
        "plan": [],
        "t_asp": None,
        "executable": None,
        "executed_fraction": None,
        "gcr": None,
        "length": 0,
        "reason": "no plan for i",
    }
    assert error.to_json() == line and list(error.to_json()) == list(line)
    assert EvalRow.from_json(line) == error
    # The planner ablation's record (bench/planner_ablation.py), stamped.
    record = {
        "instance": "i",
        "variant": "-S-R",
        "status": "timeout",
        "plan": [],
        "length": 0,
        "t_asp": {"ground": 4.5, "solve": 0.5, "total": 5.0},
        "domain_size": {"reduced": None, "full": 491},
        "ground_rules": None,
        "certified": {"full_program": None, "simulator": None},
        "reason": "killed",
        "commit": "abc",
        "timeout": 5.0,
    }
    row = EvalRow.from_json(record)
    assert (row.variant, row.status, row.t_asp, row.t_ground) == (NEITHER, Status.TIMEOUT, 5.0, 4.5)
    assert (row.domain, row.domain_full, row.commit, row.budget) == (None, 491, "abc", 5.0)
    for broken in ([1, 2], {"instance": "i", "variant": "-X", "status": "solved"}):
        with pytest.raises(ReductionLabError, match="not a result row"):
            EvalRow.from_json(broken)  # type: ignore[arg-type]


def test_a_truncated_last_line_is_dropped_with_a_notice(
    instances_file: Path, tmp_path: Path
) -> None:
    out = tmp_path / "out"
    evaluation.run(instances_file, out, CONFIG, (NO_ASP,))
    results = out / "results.jsonl"
    whole = results.read_bytes()
    results.write_bytes(whole + whole.splitlines()[0][:-7])  # a hard kill mid-write
    notices: list[str] = []
    again = evaluation.run(instances_file, out, CONFIG, (NO_ASP,), notice=notices.append)
    assert (again.new_rows, again.resumed_rows) == (0, 2)
    assert results.read_bytes() == whole
    assert len(notices) == 1 and f"{results}:3: dropped a truncated last line" in notices[0]
    assert evaluation.run(instances_file, out, CONFIG, (NO_ASP,), notice=notices.append)
    assert len(notices) == 1  # nothing to drop the second time


def test_damaged_or_foreign_outputs_are_one_line_errors(
    run_cli, tmp_path: Path, instances_file: Path
) -> None:
    out = tmp_path / "out"
    args = ("eval", "--instances", str(instances_file), "--out", str(out), "--variants", "-ASP")
    args += ("--skeletons", "synthetic:none", "--seed", "1")
    assert run_cli(*args).exit_code == 0
    results, manifest = out / "results.jsonl", out / "run.json"
    whole = results.read_text()

    def refused(*fragments: str, extra: tuple[str, ...] = ()) -> None:
        result = run_cli(*args, *extra)
        assert result.exit_code == 2, result
        assert len(result.stderr.strip().splitlines()) == 1, result.stderr
        for fragment in fragments:
            assert fragment in result.stderr, result.stderr

    results.write_text("{not json\n" + whole)
    refused(f"{results}:1: not a result row")
    results.write_text(whole + "[1, 2]\n")
    refused(f"{results}:3: not a result row")
    results.write_text(whole)
    refused("--certify here, --no-certify there", extra=("--certify",))
    refused("--timeout 5 here, --timeout 60 there", extra=("--timeout", "5"))
    manifest.write_text("{")
    refused(f"{manifest}: not a run manifest")
    manifest.unlink()
    refused("results.jsonl without run.json")
    # The same ids, another instance (prepared with another seed, say).
    other = tmp_path / "other.jsonl"
    homes = _homes(2)
    initial = homes[0].initial
    changed = initial.to_json()  # one more state on a node: a well-formed other graph
    changed["nodes"][-1] = {**changed["nodes"][-1], "states": ["DIRTY"]}
    write_jsonl([replace(homes[0], init_graph=changed), homes[1]], other)
    run_cli(*args, "--out", str(tmp_path / "fresh"))
    result = run_cli(*args[:2], str(other), *args[3:], "--out", str(tmp_path / "fresh"))
    assert result.exit_code == 2 and f"--instances {other}: {homes[0].id} is not" in result.stderr


def test_one_run_at_a_time_on_an_out_directory(instances_file: Path, tmp_path: Path) -> None:
    import fcntl

    out = tmp_path / "out"
    out.mkdir()
    with (out / ".lock").open("w") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        with pytest.raises(ReductionLabError, match="another reduction-lab eval is running"):
            evaluation.run(instances_file, out, CONFIG, (NO_ASP,))
    assert evaluation.run(instances_file, out, CONFIG, (NO_ASP,)).new_rows == 2


def test_outputs_are_replaced_whole_or_not_at_all(
    instances_file: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    out = tmp_path / "out"
    evaluation.run(instances_file, out, CONFIG, (NO_ASP,))
    tables = (out / "tables.md").read_bytes()
    (out / "plots" / ".gcr.png.999.tmp").write_bytes(b"half")  # a hard kill's leftover

    def interrupted(_source: object, _target: object) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(store.os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        evaluation.run(instances_file, out, CONFIG, (FULL,), limit=1)
    assert (out / "tables.md").read_bytes() == tables
    assert [p.name for p in out.rglob("*.tmp")] == []
    assert store.read_results(out / "results.jsonl")[-1].variant == FULL


def test_error_rows_are_retried_when_resuming(instances_file: Path, tmp_path: Path) -> None:
    """A row with status "error" is no result: the same command tries the pair again
    and its new row replaces the error, one row per pair."""
    first, second = _homes(2)
    replay = tmp_path / "replay.jsonl"
    record = {"instance": first.id, "plan": list(first.script)}
    replay.write_text(json.dumps(record) + "\n")
    config = replace(CONFIG, skeletons=f"replay:{replay}")
    out = tmp_path / "out"
    evaluation.run(instances_file, out, config, (FULL,))
    rows = {r.instance: r for r in store.read_results(out / "results.jsonl")}
    assert rows[first.id].status is Status.SOLVED
    assert rows[second.id].status is Status.ERROR and "no plan" in rows[second.id].reason
    # The missing record arrives (the user reran the LLM for that instance).
    record_2 = {"instance": second.id, "plan": list(second.script)}
    replay.write_text(json.dumps(record) + "\n" + json.dumps(record_2) + "\n")
    again = evaluation.run(instances_file, out, config, (FULL,))
    assert (again.new_rows, again.resumed_rows) == (1, 1)
    rows_after = store.read_results(out / "results.jsonl")
    assert sorted(r.instance for r in rows_after) == sorted([first.id, second.id])
    assert {r.status for r in rows_after} == {Status.SOLVED}


def test_cli_out_that_is_a_file_says_so(run_cli, tmp_path: Path, instances_file: Path) -> None:
    out = tmp_path / "results.txt"
    out.write_text("mine\n", encoding="utf-8")
    result = run_cli("eval", "--instances", str(instances_file), "--out", str(out), "--limit", "1")
    assert result.exit_code == 2, result
    assert result.stderr.strip() == f"reduction-lab: error: --out {out}: is a file, not a directory"
    assert out.read_text(encoding="utf-8") == "mine\n"


@pytest.mark.parametrize("strict", [False, True], ids=["soft", "strict"])
def test_a_skeleton_with_no_groundable_step(tmp_path: Path, strict: bool) -> None:
    """Every step of the initial plan names an object the scene lacks, so none is left
    after -SGR's grounding: the paper's planner has nothing to plan for (unsolvable);
    a soft skeleton drops every step, each listed, and plans for the goal condition."""
    from reduction_lab.evaluation.evaluate import evaluate, forget_sources

    (instance,) = _homes(1)
    replay = tmp_path / "replay.jsonl"
    record = {"instance": instance.id, "plan": ["[WALK] <unicorn> (1)", "[GRAB] <unicorn> (1)"]}
    replay.write_text(json.dumps(record) + "\n")
    config = replace(CONFIG, skeletons=f"replay:{replay}", strict_skeleton=strict)
    forget_sources()
    row = evaluate(instance, NO_SGR, config)
    if strict:
        assert row.status is Status.UNSOLVABLE and row.plan == ()
        assert row.reason == "no step of the skeleton could be grounded"
    else:
        assert row.status is Status.SOLVED and row.plan
        assert row.dropped is not None and len(row.dropped) == 2
        assert all("could not be grounded" in text for text in row.dropped)
