"""The data directory: flag, environment variable, both program layouts, clear errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from reduction_lab.cli.options import error_text
from reduction_lab.errors import ReductionLabError
from reduction_lab.virtualhome import data


def _skeleton(root: Path) -> Path:
    (root / "scenes").mkdir(parents=True)
    (root / "resources").mkdir()
    return root


def test_reads_the_official_release_layout(tmp_path: Path) -> None:
    root = _skeleton(tmp_path / "release")
    (root / "withoutconds" / "results_a").mkdir(parents=True)
    (root / "initstate" / "results_a").mkdir(parents=True)
    (root / "withoutconds" / "results_a" / "file1_1.txt").write_text(
        "Watch TV\nsit on the sofa and watch\n\n\n[Walk] <living_room> (1)\n"
        "[Walk] <television> (1)\n[SwitchOn] <television> (1)\n"
    )
    precond = [{"is_off": ["television", "1"]}]
    (root / "initstate" / "results_a" / "file1_1.json").write_text(json.dumps(precond))
    located = data.resolve_data_dir(str(root))
    [program] = data.load_programs(located)
    assert program.id == "results_a/file1_1"
    assert program.title == "Watch TV"
    assert program.description == "sit on the sofa and watch"
    assert program.script == (
        "[Walk] <living_room> (1)",
        "[Walk] <television> (1)",
        "[SwitchOn] <television> (1)",
    )
    assert program.precond == precond


def test_reads_programs_jsonl(tmp_path: Path) -> None:
    root = _skeleton(tmp_path / "d")
    record = {"id": "s/f", "title": "T", "description": "D", "script": ["[StandUp]"], "precond": []}
    (root / "programs.jsonl").write_text(json.dumps(record) + "\n\n")
    [program] = data.load_programs(data.resolve_data_dir(str(root)))
    assert (program.id, program.script) == ("s/f", ("[StandUp]",))


def test_bad_program_record_names_file_and_line(tmp_path: Path) -> None:
    root = _skeleton(tmp_path / "d")
    (root / "programs.jsonl").write_text('{"id": "a", "script": []}\n{"title": 1}\n')
    with pytest.raises(ReductionLabError, match=r"programs.jsonl:2:1: not a program record"):
        data.load_programs(data.resolve_data_dir(str(root)))


def test_environment_variable_and_errors(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    root = _skeleton(tmp_path / "env")
    monkeypatch.setenv(data.ENV_VAR, str(root))
    assert data.resolve_data_dir(None).root == root
    monkeypatch.setenv(data.ENV_VAR, str(tmp_path / "missing"))
    with pytest.raises(ReductionLabError, match=r"^\$REDUCTION_LAB_DATA_DIR: .* is not a dir"):
        data.resolve_data_dir(None)
    with pytest.raises(ReductionLabError, match=r"^data_dir: .* is not a directory") as raised:
        data.resolve_data_dir(str(tmp_path / "missing"))
    assert error_text(raised.value).startswith("--data-dir: ")
    (tmp_path / "empty").mkdir()
    with pytest.raises(ReductionLabError, match="has no scenes/ directory"):
        data.resolve_data_dir(str(tmp_path / "empty"))
    with pytest.raises(ReductionLabError, match=r"^scene 4: .* does not exist") as raised:
        data.load_scene(data.resolve_data_dir(str(root)), 4)
    assert error_text(raised.value).startswith("--scene 4: ")
