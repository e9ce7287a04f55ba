"""reduction_lab.jobs: the same results in process and on workers, in order or as they
finish, a job's exception raised to the caller, a bounded read of the items, and a
Ctrl-C that ends a run at once without tracebacks or processes left behind."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from conftest import session_processes

from reduction_lab import jobs
from reduction_lab.jobs import Executor, Pool

TWO = Executor(workers=2)


def _square(value: int) -> int:
    return value * value


def _sleep_then(value: float) -> float:
    time.sleep(value)
    return value


def _fails_on_three(value: int) -> int:
    if value == 3:
        raise ValueError("three")
    return value


_offset = 0


def _set_offset(value: int) -> None:
    global _offset
    _offset = value


def _add_offset(value: int) -> int:
    return value + _offset


def test_same_results_in_process_and_on_two_workers_in_order() -> None:
    items = list(range(40))
    expected = [v * v for v in items]
    assert list(jobs.run(_square, items, Executor())) == expected
    assert list(jobs.run(_square, items, TWO)) == expected
    assert sorted(jobs.run(_square, items, TWO, ordered=False)) == expected


def test_unordered_yields_a_quick_job_before_a_slow_one() -> None:
    assert list(jobs.run(_sleep_then, [1.0, 0.0], TWO, ordered=False)) == [0.0, 1.0]
    assert list(jobs.run(_sleep_then, [0.5, 0.0], TWO, ordered=True)) == [0.5, 0.0]


def test_the_initializer_runs_in_every_worker_and_in_process() -> None:
    for executor in (Executor(), TWO):
        got = list(
            jobs.run(_add_offset, range(6), executor, initializer=_set_offset, initargs=(100,))
        )
        assert got == list(range(100, 106))


def test_a_threaded_pool_runs_each_job_in_a_thread_and_an_interrupt_abandons_it() -> None:
    import threading

    names = list(
        jobs.run(lambda _: threading.current_thread().name, range(3), Executor(), threaded=True)
    )
    assert len(names) == 3 and threading.main_thread().name not in names
    with pytest.raises(ValueError, match="three"):
        list(jobs.run(_fails_on_three, range(5), Executor(), threaded=True))
    assert jobs.abandoned() == 0  # every finished job's thread is gone
    # Ctrl-C lands in the main thread, which waits for a job stuck (as in clingo's C code).
    release = threading.Event()
    threading.Timer(0.3, signal.raise_signal, (signal.SIGINT,)).start()
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        list(jobs.run(lambda _: release.wait(10), [0], Executor(), threaded=True))
    assert time.monotonic() - started < 2
    assert jobs.abandoned() == 1
    release.set()
    deadline = time.monotonic() + 5
    while jobs.abandoned() and time.monotonic() < deadline:
        time.sleep(0.05)
    assert jobs.abandoned() == 0


@pytest.mark.parametrize("executor", [Executor(), TWO], ids=["in-process", "two-workers"])
def test_an_exception_in_a_job_reaches_the_caller(executor: Executor) -> None:
    seen = []
    with pytest.raises(ValueError, match="three"):
        for result in jobs.run(_fails_on_three, range(8), executor):
            seen.append(result)
    assert seen == [0, 1, 2]  # the results before it stay


@pytest.mark.parametrize("workers", [1, 2])
def test_items_are_read_a_few_per_worker_ahead(workers: int) -> None:
    read = []

    def items() -> Iterator[int]:
        for value in range(1000):
            read.append(value)
            yield value

    with Pool[int, int](Executor(workers)) as pool:
        results = pool.map(_square, items())
        assert next(results) == 0
        ahead = len(read)
        assert next(results) == 1
        results.close()
    assert ahead <= jobs.IN_FLIGHT_PER_WORKER * workers + 1
    assert len(read) <= jobs.IN_FLIGHT_PER_WORKER * workers + 2


def test_executor_parse() -> None:
    assert Executor.parse(None, 3) == Executor(3)
    assert Executor.parse("dask://sched.local:8786").scheduler == "sched.local:8786"
    assert Executor.parse("dask://h:1").url == "dask://h:1"
    for bad in ("localhost:1", "dask://host", "dask://:80", "tcp://h:1"):
        with pytest.raises(ValueError, match="dask://HOST:PORT"):
            Executor.parse(bad)
    with pytest.raises(ValueError):
        Executor(0)


SLOW_RUN = textwrap.dedent(
    """
    import sys, time
    from reduction_lab import jobs

    if __name__ == "__main__":
        try:
            with jobs.Pool(jobs.Executor(workers=2)) as pool:
                for _ in pool.map(time.sleep, [0.0] + [60.0] * 20, ordered=False):
                    print("first", flush=True)
        except KeyboardInterrupt:
            print("stopped", file=sys.stderr)
            sys.exit(130)
    """
)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
@pytest.mark.parametrize("how", ["sigint-to-group", "sigterm-to-parent"])
def test_ctrl_c_stops_the_workers_at_once_without_tracebacks(tmp_path: Path, how: str) -> None:
    script = tmp_path / "slow_run.py"
    script.write_text(SLOW_RUN)
    process = subprocess.Popen(
        [sys.executable, str(script)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,  # its own process group, as a terminal's foreground job
    )
    try:
        assert process.stdout is not None
        assert process.stdout.readline() == "first\n"  # workers up, two slow jobs running
        time.sleep(0.3)
        assert len(session_processes(process.pid)) >= 3  # the parent and its two workers
        sent = time.monotonic()
        if how == "sigint-to-group":
            os.killpg(process.pid, signal.SIGINT)
        else:
            os.kill(process.pid, signal.SIGTERM)
        _, stderr = process.communicate(timeout=30)
        seconds = time.monotonic() - sent
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()
    assert process.returncode == 130, stderr
    assert seconds < 2, f"took {seconds:.1f} s to stop"
    assert stderr == "stopped\n"  # no traceback from the parent or a worker
    deadline = time.monotonic() + 5
    while session_processes(process.pid) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert session_processes(process.pid) == [], "processes of the run are left"


def test_a_dask_cluster_gives_the_same_results() -> None:
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        executor = Executor.parse("dask://" + cluster.scheduler_address.removeprefix("tcp://"))
        with Pool[int, int](executor, initializer=_set_offset, initargs=(7,)) as pool:
            assert list(pool.map(_add_offset, range(30))) == list(range(7, 37))
            assert sorted(pool.map(_square, range(30), ordered=False)) == [v * v for v in range(30)]
