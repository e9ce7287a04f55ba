"""Exit codes that tell a failure from a success: ``models`` without an answer set exits
20 (clingo's UNSATISFIABLE), ``eval`` with error rows exits 1 and says how many and why."""

from __future__ import annotations

import json
from pathlib import Path

from reduction_lab.evaluation.store import RESULTS
from reduction_lab.planning import examples as home
from reduction_lab.virtualhome import instances


def test_models_exits_20_when_there_is_no_answer_set(run_cli, write_program) -> None:
    unsat = run_cli("models", write_program("p :- not p."))
    assert unsat.exit_code == 20 and "% 0 answer sets" in unsat.stdout
    as_json = run_cli("models", write_program("a :- not a."), "--format", "json")
    assert as_json.exit_code == 20 and json.loads(as_json.stdout)["answer_sets"] == []
    sat = run_cli("models", write_program("{a}."), "-n", "1")
    assert sat.exit_code == 0 and "% 1 answer set" in sat.stdout


def test_eval_exits_1_when_rows_errored_and_keeps_them(run_cli, tmp_path: Path) -> None:
    inst = tmp_path / "home.jsonl"
    instances.write_jsonl([home.home_instance()], inst)
    replay = tmp_path / "replay.jsonl"
    replay.write_text(json.dumps({"instance": "other@scene1", "output": "[WALK] <kitchen> (1)"}))
    out = tmp_path / "run"
    result = run_cli(
        "eval", "--instances", str(inst), "--skeletons", f"replay:{replay}",
        "--variants", "full,-S,-SGR", "--out", str(out), "--timeout", "30",
    )  # fmt: skip
    assert result.exit_code == 1, result.stderr
    rows = [json.loads(line) for line in (out / RESULTS).read_text().splitlines()]
    assert len(rows) == 3
    errored = [r for r in rows if r["status"] == "error"]
    assert len(errored) == 2  # full and -SGR need a skeleton; -S does not
    lines = [line for line in result.stderr.splitlines() if not line.startswith("eval ")]
    assert lines[0].startswith("reduction-lab: error: eval: 2 of 3 (instance, variant) pairs")
    assert len(lines) == 2 and lines[1].split()[0] == "2", lines  # one reason, both rows
    assert "has no plan for <instance>" in lines[1]
    assert "Traceback" not in result.stderr
    assert (out / "tables.md").is_file()
