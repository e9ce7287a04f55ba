"""Interrupting ``reduction-lab eval`` and resuming it, end to end on real instances.

The CLI runs in a subprocess in its own session; Ctrl-C is a SIGINT to its process
group (what a terminal sends: the parent and its workers), sent once the first row is
in ``results.jsonl``; a hard kill is a SIGKILL. Then the same command runs again. The
rows of the resumed runs are compared with those of an uninterrupted run, every field
but the timing ones.

Needs the VirtualHome data (``../shared/virtualhome`` or ``$REDUCTION_LAB_DATA_DIR``) and
the simulator; skips cleanly without them. Three programs are prepared on scene 1 by
the preparation ``vh instances`` runs (about 4 s); the Full and -S variants solve them
in about a second each. About 45 s in all on two loaded cores.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import session_processes, virtualhome_simulator_or_skip

from reduction_lab import jobs
from reduction_lab.evaluation import run as evaluation
from reduction_lab.evaluation import store
from reduction_lab.evaluation.config import EvalConfig
from reduction_lab.evaluation.rows import EvalRow
from reduction_lab.planning.status import Status
from reduction_lab.planning.variants import FULL, NO_SKELETON
from reduction_lab.virtualhome import data, environment, instances

PROGRAMS = (
    "results_intentions_march-13-18/file1004_2",
    "results_intentions_march-13-18/file240_2",
    "results_intentions_march-13-18/file255_2",
)
VARIANTS = (FULL, NO_SKELETON)
# A budget far above what the three need, so that the load of the machine cannot turn a
# solved row into a timeout between the reference run and the interrupted ones.
SETTINGS = (
    "--skeletons",
    "synthetic:low",
    "--seed",
    "3",
    "--timeout",
    "60",
    "--embeddings",
    "lexical",
)
# (the reference run's EvalConfig uses the lexical backend, the CLI's default may not)


@pytest.fixture(scope="module")
def real(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, dict]:
    """The instances file, the data directory, and the rows of an uninterrupted run."""
    located = virtualhome_simulator_or_skip()
    programs = [p for p in data.load_programs(located) if p.id in PROGRAMS]
    # The preparation of one (program, scene) job of `reduction-lab vh instances`.
    instances._init_worker(located, (1,))
    outcomes = [instances._prepare_one((program, 1, 0)) for program in programs]
    assert [o.reason for o in outcomes] == ["executable"] * len(PROGRAMS)
    directory = tmp_path_factory.mktemp("interrupt")
    path = directory / "instances.jsonl"
    instances.write_jsonl((o.instance for o in outcomes if o.instance is not None), path)
    reference = directory / "reference"
    config = EvalConfig(
        skeletons="synthetic:low",
        seed=3,
        timeout=60.0,
        environment=environment.detect(str(located.root)),
    )
    evaluation.run(path, reference, config, VARIANTS)
    rows = store.read_results(reference / "results.jsonl")
    assert Status.TIMEOUT not in {r.status for r in rows}, rows  # nothing near the budget
    return path, located.root, _by_pair(rows)


def _by_pair(rows: list[EvalRow]) -> dict:
    pairs = [(r.instance, r.variant.name) for r in rows]
    assert len(pairs) == len(set(pairs)), "a pair has two rows"
    return {(r.instance, r.variant.name): store.without_timing(r) for r in rows}


def _start(instances_file: Path, data_dir: Path, out: Path, *extra: str) -> subprocess.Popen:
    command = [sys.executable, "-c", "from reduction_lab.cli import main; main()", "eval"]
    return subprocess.Popen(
        [*command, "--instances", str(instances_file), "--out", str(out), *SETTINGS, *extra],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,  # its own process group, as a terminal's foreground job
        env={**os.environ, "REDUCTION_LAB_DATA_DIR": str(data_dir)},
    )


def _wait_for_first_row(process: subprocess.Popen, results: Path) -> None:
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if results.is_file() and b"\n" in results.read_bytes():
            return
        if process.poll() is not None:
            pytest.fail(f"eval ended before its first row: {process.communicate()}")
        time.sleep(0.05)
    process.kill()
    pytest.fail("no row within 60 s")


def _no_process_left(leader: int) -> None:
    deadline = time.monotonic() + 10
    while session_processes(leader) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert session_processes(leader) == [], "processes of the run are left"


def _interrupt(process: subprocess.Popen) -> tuple[str, str, float]:
    """Ctrl-C: SIGINT to the process group; the outputs and the seconds it took to end."""
    sent = time.monotonic()
    os.killpg(process.pid, signal.SIGINT)
    stdout, stderr = process.communicate(timeout=30)
    return stdout, stderr, time.monotonic() - sent


def _assert_clean_interrupt(process: subprocess.Popen, out: Path) -> None:
    stdout, stderr, seconds = _interrupt(process)
    assert process.returncode == 130, stderr
    assert seconds < 10, f"took {seconds:.1f} s to stop"
    assert "Traceback" not in stderr and stdout == ""
    last = stderr.strip().splitlines()[-1]
    assert last.startswith("reduction-lab: interrupted: ") and "the same command resumes" in last
    _no_process_left(process.pid)
    results = (out / "results.jsonl").read_bytes()
    assert results.endswith(b"\n")
    for line in results.splitlines():
        json.loads(line)  # every line a whole row
    leftovers = [p.name for p in out.rglob("*") if p.name.endswith(".tmp")]
    assert leftovers == []


def _resume(instances_file: Path, data_dir: Path, out: Path, *extra: str) -> str:
    process = _start(instances_file, data_dir, out, *extra)
    stdout, stderr = process.communicate(timeout=120)
    assert process.returncode == 0, stderr
    assert "Traceback" not in stderr
    assert "evaluated 3 instances" in stdout
    assert (out / "tables.md").is_file()
    plots = sorted(p.name for p in (out / "plots").iterdir())
    assert plots == ["gcr.png", "r_exec.png", "t_asp.png"]
    return stderr


def _assert_rows_equal_reference(out: Path, reference: dict) -> None:
    rows = store.read_results(out / "results.jsonl")
    assert _by_pair(rows) == reference


def test_ctrl_c_serial_then_the_same_command_resumes(real, tmp_path: Path, run_cli) -> None:  # type: ignore[no-untyped-def]
    instances_file, data_dir, reference = real
    out = tmp_path / "out"
    process = _start(
        instances_file, data_dir, out, "--variants", ",".join(v.name for v in VARIANTS)
    )
    _wait_for_first_row(process, out / "results.jsonl")
    _assert_clean_interrupt(process, out)
    before = len(store.read_results(out / "results.jsonl"))
    assert 1 <= before < len(reference)
    stderr = _resume(
        instances_file, data_dir, out, "--variants", ",".join(v.name for v in VARIANTS)
    )
    # The bar starts at the rows found and estimates the time left from the new ones.
    assert f"({before} resumed)" in stderr and "left 0:00:00" in stderr
    _assert_rows_equal_reference(out, reference)
    # Settings that make the old rows incomparable are refused, naming the flag.
    for flag, value in [
        ("--seed", "4"),
        ("--timeout", "30"),
        ("--tmax", "30"),
        ("--skeletons", "synthetic:high"),
    ]:
        settings = dict(zip(SETTINGS[::2], SETTINGS[1::2], strict=True)) | {flag: value}
        result = run_cli(
            "eval",
            "--instances",
            str(instances_file),
            "--out",
            str(out),
            *[item for pair in settings.items() for item in pair],
        )
        assert result.exit_code == 2, (flag, result)
        assert len(result.stderr.strip().splitlines()) == 1
        assert f"{flag} {value} here" in result.stderr and "other settings" in result.stderr


def test_ctrl_c_with_workers_and_a_truncated_last_line(real, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    instances_file, data_dir, reference = real
    out = tmp_path / "out"
    flags = ("--variants", ",".join(v.name for v in VARIANTS), "--workers", "2")
    process = _start(instances_file, data_dir, out, *flags)
    _wait_for_first_row(process, out / "results.jsonl")
    _assert_clean_interrupt(process, out)
    # A hard kill in the middle of a write: the last line is cut short.
    results = out / "results.jsonl"
    text = results.read_bytes()
    with results.open("ab") as handle:
        handle.write(text.splitlines()[0][:-25])
    stderr = _resume(instances_file, data_dir, out, *flags)
    notices = [line for line in stderr.splitlines() if "notice" in line]
    assert len(notices) == 1 and "dropped a truncated last line" in notices[0], stderr
    _assert_rows_equal_reference(out, reference)


def test_ctrl_c_stops_a_job_in_clingo_at_once_and_a_hard_kill_leaves_no_worker(  # type: ignore[no-untyped-def]
    real, tmp_path: Path
) -> None:
    """-R grounds the whole scene (a minute or more, so it runs into the 60 s budget):
    the interrupt must not wait for it. A SIGKILL of the parent alone (what the kernel's
    out-of-memory killer does) takes its workers and their planning processes along."""
    instances_file, data_dir, reference = real
    out = tmp_path / "serial"
    process = _start(instances_file, data_dir, out, "--limit", "1", "--variants", "full,-R")
    _wait_for_first_row(process, out / "results.jsonl")
    time.sleep(0.5)  # -R is grounding
    _assert_clean_interrupt(process, out)

    out = tmp_path / "killed"
    flags = ("--limit", "1", "--variants", "full,-R", "--workers", "2")
    process = _start(instances_file, data_dir, out, *flags)
    _wait_for_first_row(process, out / "results.jsonl")
    os.kill(process.pid, signal.SIGKILL)
    process.communicate(timeout=30)
    _no_process_left(process.pid)
    rows = store.read_results(out / "results.jsonl")
    assert [r.variant for r in rows] == [FULL]
    first = next(iter(reference))[0]
    assert store.without_timing(rows[0]) == reference[(first, "full")]


def test_the_time_left_comes_from_this_sessions_pairs_only() -> None:
    assert jobs.time_left(elapsed=10.0, finished=2, remaining=3) == 15.0
    assert jobs.time_left(elapsed=3.0, finished=0, remaining=3) is None
    assert jobs.time_left(elapsed=3.0, finished=4, remaining=0) == 0.0
