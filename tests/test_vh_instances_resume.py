"""``vh instances --out FILE`` continues what an interrupted run left in FILE: its first
line records the settings (scenes, ``--sample``, ``--seed``); the same command keeps the
whole records, drops a line cut short, and prepares only the other (program, scene)
pairs, so that an interrupted run plus its resumption gives the uninterrupted run's
records. Other settings are refused, naming the flag."""

from __future__ import annotations

import gzip
import os
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import pytest
from conftest import virtualhome_simulator_or_skip

from reduction_lab.errors import ReductionLabError
from reduction_lab.planning import examples as home
from reduction_lab.virtualhome import files, instances

SETTINGS = instances.Settings((1,), 20, 0)


def _records(path: Path) -> tuple[bytes, set[bytes]]:
    """The settings line and the set of instance records of a file."""
    found = files.read_whole_lines(path)
    assert found.clean, found
    header, *rest = found.lines
    assert len(rest) == len(set(rest)), "an instance twice"
    return header, set(rest)


def _written(path: Path, count: int = 2) -> None:
    mine = instances.Settings((0,), None, 0)
    base = home.home_instance()
    homes = [replace(base, id=f"p{k}@scene0") for k in range(count)]
    instances.write_jsonl(homes, path, mine)


def test_other_settings_are_refused_naming_the_flag(tmp_path: Path) -> None:
    path = tmp_path / "i.jsonl"
    _written(path)
    with pytest.raises(ReductionLabError, match=r"--seed 4 here, 0 there") as caught:
        instances.resume(path, instances.Settings((0,), None, 4))
    assert caught.value.parameter == "out"
    with pytest.raises(ReductionLabError, match=r"--scene 0,2 here, 0 there"):
        instances.resume(path, instances.Settings((2, 0), None, 0))
    with pytest.raises(ReductionLabError, match=r"--sample 5 here, unset there"):
        instances.resume(path, instances.Settings((0,), 5, 0))
    headerless = tmp_path / "old.jsonl"
    instances.write_jsonl([home.home_instance()], headerless)
    with pytest.raises(ReductionLabError, match="no record of the settings"):
        instances.resume(headerless, instances.Settings((0,), None, 0))


@pytest.mark.parametrize("name", ["i.jsonl", "i.jsonl.gz"])
def test_a_record_cut_short_is_dropped_with_a_notice(tmp_path: Path, name: str) -> None:
    path = tmp_path / name
    _written(path, 2)
    before = path.stat().st_size
    instances.write_jsonl([replace(home.home_instance(), id="p2@scene0")], path, append=True)
    assert [i.id for i in instances.iter_jsonl(path)] == ["p0@scene0", "p1@scene0", "p2@scene0"]
    assert instances.count_jsonl(path) == 3  # the settings line is not an instance
    whole = path.read_bytes()
    # A hard kill during the last write (in a .gz: within the gzip member it started).
    path.write_bytes(whole[: (before + len(whole)) // 2])
    resumed = instances.resume(path, instances.Settings((0,), None, 0))
    assert resumed.done == {("p0", 0), ("p1", 0)}
    assert resumed.notice is not None and "dropped" in resumed.notice
    assert resumed.notice.startswith(f"{path}:4: ")
    assert [i.id for i in instances.iter_jsonl(path)] == ["p0@scene0", "p1@scene0"]
    again = instances.resume(path, instances.Settings((0,), None, 0))
    assert again == instances.Resumed(resumed.done)  # nothing more to drop


def test_a_new_file_gets_its_settings_line(tmp_path: Path) -> None:
    path = tmp_path / "new.jsonl.gz"
    assert instances.resume(path, SETTINGS) == instances.Resumed(frozenset())
    with gzip.open(path, "rt") as handle:
        assert handle.read() == '{"vh_instances":{"scenes":[1],"sample":20,"seed":0}}\n'


def _command(out: Path) -> list[str]:
    argv = ["vh", "instances", "--scene", "1", "--sample", "20", "--seed", "0", "--out", str(out)]
    return [sys.executable, "-c", "from reduction_lab.cli import main; main()", *argv]


def test_an_interrupted_run_resumed_gives_the_uninterrupted_records(tmp_path: Path) -> None:
    located = virtualhome_simulator_or_skip()
    environment = dict(os.environ, REDUCTION_LAB_DATA_DIR=str(located.root))
    reference = tmp_path / "reference.jsonl.gz"
    done = subprocess.run(_command(reference), capture_output=True, text=True, env=environment)
    assert done.returncode == 0, done.stderr
    header, expected = _records(reference)
    assert len(expected) >= 2, "too few instances to interrupt between"

    out = tmp_path / "out.jsonl.gz"
    process = subprocess.Popen(
        _command(out),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
        env=environment,
    )
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and process.poll() is None:
        if out.exists() and len(files.read_whole_lines(out).lines) >= 2:  # one record
            break
        time.sleep(0.02)
    assert process.poll() is None, "the run ended before it was interrupted"
    os.killpg(process.pid, signal.SIGINT)
    _, stderr = process.communicate(timeout=30)
    assert process.returncode == 130, stderr
    first_header, first = _records(out)
    assert first_header == header and first and first < expected

    resumed = subprocess.run(_command(out), capture_output=True, text=True, env=environment)
    assert resumed.returncode == 0, resumed.stderr
    assert f"({len(first)} more from before)" in resumed.stderr
    assert _records(out) == (header, expected)
    # The summary counts the instances from before as executable, as the reference does.
    assert resumed.stderr.splitlines()[0] == done.stderr.splitlines()[0]
