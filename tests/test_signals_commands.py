"""Ctrl-C and SIGTERM end ``verify``, ``vh instances`` and ``vh agree`` with two workers
at once: within :data:`BOUND` seconds, exit 130, one line on stderr, no worker's
traceback, no process of the run left, and an output file, if any, of whole records.

Each command runs in a subprocess in its own session, as a terminal's foreground job;
Ctrl-C is a SIGINT to its process group (the parent and its workers), SIGTERM goes to
the parent alone (what ``kill PID`` does). The signal is sent once the workers are busy.
``eval``'s interruption and resumption are tested in ``test_evaluation_interrupt.py``.
The ``vh`` commands need the VirtualHome data and simulator, and skip without them.
"""

from __future__ import annotations

import gzip
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import session_processes, virtualhome_simulator_or_skip

BOUND = 2.0
"""Seconds from the signal to the exit of the whole run."""

WORKERS = ("--workers", "2")


def _start(argv: list[str], data_dir: Path | None = None) -> subprocess.Popen[str]:
    environment = dict(os.environ)
    if data_dir is not None:
        environment["REDUCTION_LAB_DATA_DIR"] = str(data_dir)
    return subprocess.Popen(
        [sys.executable, "-c", "from reduction_lab.cli import main; main()", *argv],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
        env=environment,
    )


def _wait_until_busy(process: subprocess.Popen[str], workers: int = 2) -> None:
    """Until the run has its worker processes (and a moment more for them to start work)."""
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if process.poll() is not None:
            pytest.fail(f"the run ended before it was interrupted: {process.communicate()}")
        if len(session_processes(process.pid)) >= 1 + workers:
            time.sleep(1.0)
            return
        time.sleep(0.05)
    process.kill()
    pytest.fail("the workers did not start within 60 s")


def _stop(process: subprocess.Popen[str], how: signal.Signals) -> tuple[str, str, float]:
    sent = time.monotonic()
    if how == signal.SIGINT:
        os.killpg(process.pid, signal.SIGINT)
    else:
        os.kill(process.pid, how)
    try:
        stdout, stderr = process.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        stdout, stderr = process.communicate()
        pytest.fail(f"still running 30 s after {how.name}: {stderr}")
    return stdout, stderr, time.monotonic() - sent


def _assert_stopped_cleanly(
    process: subprocess.Popen[str], how: signal.Signals, outputs: tuple[Path, ...] = ()
) -> None:
    _stdout, stderr, seconds = _stop(process, how)
    assert "Traceback" not in stderr, stderr
    assert process.returncode == 130, stderr
    lines = stderr.strip().splitlines()
    assert lines and lines[-1].startswith("reduction-lab: interrupted"), stderr
    assert [line for line in lines if line.startswith("reduction-lab")] == lines[-1:], stderr
    assert seconds < BOUND, f"took {seconds:.2f} s to stop after {how.name}"
    deadline = time.monotonic() + 5
    while session_processes(process.pid) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert session_processes(process.pid) == [], "processes of the run are left"
    for path in outputs:  # what was finished is kept, in whole records
        if path.exists():
            with gzip.open(path, "rt") as handle:
                for line in handle.read().splitlines():
                    json.loads(line)
        assert [p.name for p in path.parent.iterdir()] in ([], [path.name]), "a stray file"


SIGNALS = [pytest.param(signal.SIGINT, id="ctrl-c"), pytest.param(signal.SIGTERM, id="sigterm")]


@pytest.mark.parametrize("how", SIGNALS)
def test_verify_stops_at_once(how: signal.Signals) -> None:
    process = _start(["verify", "--samples", "100000", "--seed", "1", *WORKERS])
    _wait_until_busy(process)
    _assert_stopped_cleanly(process, how)


@pytest.fixture(scope="module")
def instances_file(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    located = virtualhome_simulator_or_skip()
    path = tmp_path_factory.mktemp("signals") / "instances.jsonl.gz"
    process = _start(
        ["vh", "instances", "--scene", "1", "--sample", "20", "--seed", "0", "--out", str(path)],
        located.root,
    )
    _stdout, stderr = process.communicate(timeout=300)
    assert process.returncode == 0, stderr
    return path, located.root


@pytest.mark.parametrize("how", SIGNALS)
def test_vh_instances_stops_at_once(how: signal.Signals, tmp_path: Path) -> None:
    located = virtualhome_simulator_or_skip()
    out = tmp_path / "instances.jsonl.gz"
    argv = ["vh", "instances", "--sample", "200", "--seed", "0", "--out", str(out), *WORKERS]
    process = _start(argv, located.root)
    _wait_until_busy(process)
    _assert_stopped_cleanly(process, how, (out,))


@pytest.mark.parametrize("how", SIGNALS)
def test_vh_agree_stops_at_once(how: signal.Signals, instances_file: tuple[Path, Path]) -> None:
    path, data_dir = instances_file
    argv = ["vh", "agree", "--instances", str(path), "--perturb", "200", *WORKERS]
    process = _start(argv, data_dir)
    _wait_until_busy(process)
    _assert_stopped_cleanly(process, how)
