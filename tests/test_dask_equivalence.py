"""A run on a real Dask cluster (a ``LocalCluster`` of two worker processes on 127.0.0.1)
gives the rows a local run gives: ``eval`` and ``verify`` through the command line both
ways, every field compared but the timings; a worker that lacks the data directory stops
the run with one line; deadlines hold on the (daemonic) workers; a scheduler that is not
there fails at once."""

from __future__ import annotations

import json
import multiprocessing
import os
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from conftest import built_in_homes, virtualhome_data_or_skip

from reduction_lab.evaluation import store
from reduction_lab.planning import planner as pipeline
from reduction_lab.planning.planner import PlanResult
from reduction_lab.planning.status import Ended, Status
from reduction_lab.planning.variants import NO_REDUCTION
from reduction_lab.virtualhome import data, environment, instances
from reduction_lab.virtualhome.instances import Instance, write_jsonl

distributed = pytest.importorskip("distributed")

VARIANTS = "full,-S,-SGR,-ASP"
CLAIMS = ["lin-zhao", "example-pi-prime", "loop-admissible-not-safe"]
PRELOAD = Path(__file__).with_name("dask_hidden_data.py")


def _cluster(**options: Any) -> Any:
    return distributed.LocalCluster(
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
        **options,
    )


@pytest.fixture(scope="module")
def cluster() -> Iterator[str]:
    """The scheduler of two worker processes, as ``dask://HOST:PORT``."""
    with _cluster(n_workers=2) as running:
        yield "dask://" + running.scheduler_address.removeprefix("tcp://")


def _cli(*argv: str, timeout: float = 120) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "reduction_lab", *argv],
        capture_output=True,
        text=True,
        timeout=timeout,
        check=False,
    )


def _homes(count: int) -> list[Instance]:
    return built_in_homes(count)


def _data_flags() -> list[str]:
    located = data.data_dir_available()
    return [] if located is None else ["--data-dir", os.path.abspath(located.root)]


def _rows(out: Path) -> list[dict[str, Any]]:
    rows = [store.without_timing(r) for r in store.read_results(out / store.RESULTS)]
    return sorted(rows, key=lambda r: (r["instance"], r["variant"]))


def _manifest(out: Path) -> dict[str, Any]:
    return json.loads((out / store.MANIFEST).read_text())


def test_eval_on_the_cluster_gives_the_local_rows(cluster: str, tmp_path: Path) -> None:
    path = tmp_path / "homes.jsonl"
    write_jsonl(_homes(3), path)
    common = ["eval", "--instances", str(path), "--variants", VARIANTS, *_data_flags()]
    common += ["--skeletons", "synthetic:high", "--certify", "--timeout", "30"]
    local = _cli(*common, "--out", str(tmp_path / "local"))
    assert local.returncode == 0, local.stderr
    remote = _cli(*common, "--out", str(tmp_path / "dask"), "--executor", cluster)
    assert remote.returncode == 0, remote.stderr
    here, there = _rows(tmp_path / "local"), _rows(tmp_path / "dask")
    assert len(here) == 3 * 4
    assert here == there
    if _data_flags():  # the simulator executed every plan on the workers too
        assert all(r["executable"] is not None and r["gcr"] is not None for r in there)
    local_manifest, dask_manifest = _manifest(tmp_path / "local"), _manifest(tmp_path / "dask")
    assert {k: v for k, v in local_manifest.items() if k != store.WORKERS} == {
        k: v for k, v in dask_manifest.items() if k != store.WORKERS
    }
    [this_machine] = local_manifest[store.WORKERS]
    workers = dask_manifest[store.WORKERS]
    assert this_machine["address"] == "local"
    assert len(workers) == 2 and all(w["address"].startswith("tcp://127.0.0.1:") for w in workers)
    for worker in workers:
        assert {k: v for k, v in worker.items() if k != "address"} == {
            k: v for k, v in this_machine.items() if k != "address"
        }


def _without_seconds(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _without_seconds(v) for k, v in value.items() if k != "seconds"}
    if isinstance(value, list):
        return [_without_seconds(v) for v in value]
    return value


def test_verify_on_the_cluster_gives_the_local_report(cluster: str) -> None:
    argv = ["verify", *(f"--claim={c}" for c in CLAIMS), "--samples", "12", "--seed", "3"]
    argv += ["--format", "json"]
    local = _cli(*argv)
    remote = _cli(*argv, "--executor", cluster)
    assert local.returncode == remote.returncode == 0, remote.stderr
    report = json.loads(local.stdout)
    assert len(report["claims"]) == len(CLAIMS)
    assert _without_seconds(report) == _without_seconds(json.loads(remote.stdout))


def test_a_worker_without_the_data_directory_stops_the_run(tmp_path: Path) -> None:
    located = virtualhome_data_or_skip()
    root = os.path.abspath(located.root)
    path = tmp_path / "homes.jsonl"
    write_jsonl(_homes(1), path)
    out = tmp_path / "out"
    with _cluster(
        n_workers=1, preload=[str(PRELOAD)], env={"REDUCTION_LAB_TEST_HIDDEN": root}
    ) as running:
        address = "dask://" + running.scheduler_address.removeprefix("tcp://")
        argv = ["eval", "--instances", str(path), "--variants", "full", "--data-dir", root]
        outcome = _cli(*argv, "--out", str(out), "--executor", address)
    assert outcome.returncode == 2
    [line] = outcome.stderr.splitlines()
    assert line.startswith(f"reduction-lab: error: --executor {address}: worker tcp://127.0.0.1:")
    assert f"cannot serve this run: no readable VirtualHome data directory {root}" in line
    assert not (out / store.RESULTS).exists()


def test_an_absent_scheduler_fails_at_once(tmp_path: Path) -> None:
    path = tmp_path / "homes.jsonl"
    write_jsonl(_homes(1), path)
    for argv in (
        ["verify", "--claim", "example-pi-prime"],
        ["eval", "--instances", str(path), "--out", str(tmp_path / "out")],
    ):
        started = time.monotonic()
        outcome = _cli(*argv, "--executor", "dask://127.0.0.1:1", timeout=30)
        seconds = time.monotonic() - started
        assert outcome.returncode == 2
        [line] = outcome.stderr.splitlines()
        assert line.startswith("reduction-lab: error: --executor dask://127.0.0.1:1: ")
        assert seconds < 10, f"{argv[0]} took {seconds:.1f} s to fail"  # the CLI's start-up
    assert not (tmp_path / "out" / store.RESULTS).exists()


def _plan_on_worker(
    pair: tuple[Instance, environment.Environment],
) -> tuple[PlanResult, float, bool]:
    """One ``-R`` run of the planner on a worker with a 3 s budget: its result, the
    seconds the call took there, and whether the worker process is daemonic (a nanny's
    worker is)."""
    instance, env = pair
    started = time.perf_counter()
    result = pipeline.plan_instance(
        instance, None, variant=NO_REDUCTION, environment=env, timeout=3.0
    )
    return result, time.perf_counter() - started, multiprocessing.current_process().daemon


def _one_scene_instance(located: data.DataDir) -> Instance:
    outcomes = instances.generate(located, (1,), limit=2, seed=7)
    found = [o.instance for o in outcomes if o.instance is not None]
    if not found:
        pytest.skip("no instance of scene 1 prepared")
    return found[0]


def test_deadlines_hold_on_daemonic_workers(cluster: str) -> None:
    located = virtualhome_data_or_skip()
    instance = _one_scene_instance(located)
    env = environment.detect(str(located.root))
    with distributed.Client(cluster.replace("dask://", "tcp://")) as client:
        result, seconds, daemonic = client.submit(_plan_on_worker, (instance, env)).result()
    assert daemonic
    # Only a child killed mid-grounding reports this: a deadline checked in the worker's
    # own process would wait for the step over every object of the scene (60-115 s).
    assert result.status is Status.TIMEOUT and result.ended is Ended.DEADLINE
    assert result.reason.startswith("stopped at the deadline (3 s) while grounding")
    assert result.t_wall <= seconds < 3.0 + pipeline.TIMEOUT_SLACK


class _Counted:
    """A value that counts how often this process pickles it."""

    pickled = 0

    def __init__(self, payload: bytes) -> None:
        self.payload = payload

    def __reduce__(self) -> tuple[Any, ...]:
        _Counted.pickled += 1
        return (_Counted, (self.payload,))


def _size_and_variant(pair: tuple[_Counted, int]) -> tuple[int, int]:
    big, variant = pair
    return len(big.payload), variant


def test_the_first_element_is_sent_once_not_per_job(cluster: str) -> None:
    from reduction_lab.jobs import Executor, Pool

    bigs = [_Counted(bytes(100_000 + k)) for k in range(3)]
    pairs = [(big, variant) for big in bigs for variant in range(5)]
    expected = sorted((100_000 + k, v) for k in range(3) for v in range(5))
    with Pool[tuple[_Counted, int], tuple[int, int]](Executor.parse(cluster)) as pool:
        _Counted.pickled = 0
        shared = sorted(pool.map(_size_and_variant, pairs, ordered=False, share_first=True))
        once = _Counted.pickled
        _Counted.pickled = 0
        each = sorted(pool.map(_size_and_variant, pairs, ordered=False))
        per_job = _Counted.pickled
    assert shared == each == expected
    assert once == len(bigs)
    assert per_job >= len(pairs)  # what share_first saves (Dask may pickle a job twice)


@pytest.mark.parametrize("how", ["SIGINT", "SIGTERM"])
def test_a_dask_run_stops_at_once(cluster: str, how: str) -> None:
    """Ctrl-C (SIGINT to the command's process group) or SIGTERM (to the command alone)
    ends a ``verify`` on the cluster within 2 s, exit 130, one line, no traceback; the
    cluster's workers are the cluster's, and serve the next run."""
    import signal

    argv = ["verify", "--samples", "100000", "--seed", "1", "--executor", cluster]
    process = subprocess.Popen(
        [sys.executable, "-m", "reduction_lab", *argv],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    time.sleep(6)  # connected, checked the workers, and busy with samples
    assert process.poll() is None, process.communicate()
    sent = time.monotonic()
    if how == "SIGINT":
        os.killpg(process.pid, signal.SIGINT)
    else:
        process.send_signal(signal.SIGTERM)
    try:
        _stdout, stderr = process.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        pytest.fail(f"still running 30 s after {how}")
    seconds = time.monotonic() - sent
    assert "Traceback" not in stderr, stderr
    assert process.returncode == 130, stderr
    assert stderr.strip().splitlines()[-1].startswith("reduction-lab: interrupted"), stderr
    assert seconds < 2.0, f"took {seconds:.2f} s after {how}"
    again = _cli("verify", "--claim", "lin-zhao", "--samples", "5", "--executor", cluster)
    assert again.returncode == 0, again.stderr
