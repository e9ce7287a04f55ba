"""Running an evaluation (CLMASP, Section "Evaluation"): every chosen variant
(:mod:`reduction_lab.planning.variants`) on every instance, one job per pair, on this
process, on worker processes or on a Dask cluster; each row appended to the run's
``results.jsonl`` as it arrives (:mod:`reduction_lab.evaluation.store`), then the tables
and the plots.
"""

from __future__ import annotations

import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from reduction_lab.errors import ReductionLabError
from reduction_lab.evaluation import store
from reduction_lab.evaluation.config import EvalConfig, skeleton_source
from reduction_lab.evaluation.evaluate import evaluate, forget_sources
from reduction_lab.evaluation.plots import plot
from reduction_lab.evaluation.rows import EvalRow
from reduction_lab.evaluation.tables import summarize, tables_markdown
from reduction_lab.planning.status import Status
from reduction_lab.planning.variants import Variant
from reduction_lab.skeletons import llm
from reduction_lab.virtualhome.instances import Instance

JOB_THREAD = "reduction-lab-eval-job"


def _job(
    instance: Instance, variant: Variant, config: EvalConfig, pool: Sequence[Instance]
) -> EvalRow:
    try:
        row = evaluate(instance, variant, config, pool)
    except ReductionLabError as error:
        row = EvalRow.error(instance.id, variant, str(error))
    return row


def _init_worker() -> None:
    """Start of a worker process: Ctrl-C is the parent's to handle (it stops the workers;
    a terminal sends SIGINT to the whole process group), and on Linux a worker dies with
    its parent, so that a hard kill of the run leaves no orphan computing."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if sys.platform.startswith("linux"):
        try:
            import ctypes

            ctypes.CDLL(None).prctl(1, int(signal.SIGKILL))  # PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            pass


def _in_thread(function: Callable[..., EvalRow], *args: Any) -> EvalRow:
    """``function(*args)`` in a daemon thread, waited for so that Ctrl-C interrupts the
    wait at once: clingo grounds and solves in C code, during which the main thread
    would not see a KeyboardInterrupt before the planner's budget ran out. An
    interrupted job is abandoned (:func:`abandoned_jobs`)."""
    outcome: list[tuple[bool, Any]] = []
    finished = threading.Event()

    def target() -> None:
        try:
            outcome.append((True, function(*args)))
        except BaseException as error:  # handed to the caller
            outcome.append((False, error))
        finally:
            finished.set()

    threading.Thread(target=target, name=JOB_THREAD, daemon=True).start()
    while not finished.is_set():  # no lock held while Ctrl-C may land (budget.run_cancellable)
        time.sleep(0.05)
    ok, value = outcome[0]
    if not ok:
        raise value
    return value  # type: ignore[no-any-return]


def abandoned_jobs() -> int:
    """Jobs of this process that an interrupt left running in their threads (the CLI
    then ends the process at once rather than wait for them)."""
    return sum(1 for t in threading.enumerate() if t.name == JOB_THREAD and t.is_alive())


def _stop_processes(processes: Any) -> None:
    """Cancel what has not started and end the workers now (terminate, then kill); a
    second Ctrl-C meanwhile is held back until they are gone."""
    with _interrupts_deferred():
        children = list((getattr(processes, "_processes", None) or {}).values())
        processes.shutdown(wait=False, cancel_futures=True)
        for child in children:
            if child.is_alive():
                child.terminate()
        for child in children:
            child.join(5)
            if child.is_alive():
                child.kill()
                child.join(5)


def _results(
    jobs: list[tuple[Instance, Variant]],
    config: EvalConfig,
    pool: Sequence[Instance],
    workers: int,
    executor: str | None,
) -> Iterator[EvalRow]:
    if executor is not None:
        from distributed import Client, as_completed

        address = executor.removeprefix("dask://")
        with Client(f"tcp://{address}", timeout=30) as client:
            futures = [client.submit(_job, i, v, config, pool, pure=False) for i, v in jobs]
            try:
                for future in as_completed(futures):
                    yield future.result()
            except BaseException:
                client.cancel(futures)
                raise
        return
    if workers <= 1:
        for instance, variant in jobs:
            yield _in_thread(_job, instance, variant, config, pool)
        return
    import concurrent.futures
    import multiprocessing

    context = multiprocessing.get_context("spawn")
    processes = concurrent.futures.ProcessPoolExecutor(
        workers, mp_context=context, initializer=_init_worker
    )
    try:
        futures = [processes.submit(_job, i, v, config, pool) for i, v in jobs]
        for future in concurrent.futures.as_completed(futures):
            yield future.result()
    except concurrent.futures.process.BrokenProcessPool:
        _stop_processes(processes)
        raise ReductionLabError(
            "--workers: a worker process died (killed, or out of memory); "
            "the rows written so far stay, the same command resumes"
        ) from None
    except BaseException:
        # Ctrl-C (or the consumer gave up): stop at once; rows written so far stay.
        _stop_processes(processes)
        raise
    processes.shutdown()


@contextmanager
def _interrupts_deferred() -> Iterator[None]:
    """Hold Ctrl-C back while a row is written, so that the row is written whole; the
    interrupt is raised right after."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    received: list[int] = []
    previous = signal.signal(signal.SIGINT, lambda number, _frame: received.append(number))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
        if received and previous is not signal.SIG_IGN:
            if callable(previous):
                previous(signal.SIGINT, None)
            else:
                raise KeyboardInterrupt


def _append(descriptor: int, data: bytes) -> None:
    with _interrupts_deferred():
        view = memoryview(data)
        while view:
            view = view[os.write(descriptor, view) :]


def time_left(elapsed: float, finished: int, remaining: int) -> float | None:
    """Seconds left, from the pairs finished in this session only (pairs resumed from an
    earlier run took no time now): ``elapsed / finished * remaining``; ``None`` before
    the first pair finishes."""
    if remaining <= 0:
        return 0.0
    if finished <= 0 or elapsed <= 0:
        return None
    return elapsed / finished * remaining


@dataclass(frozen=True)
class RunReport:
    """What a run did: rows written now, rows found from before, where the outputs are."""

    evaluated: int
    reserved: int
    new_rows: int
    resumed_rows: int
    tables: Path
    plots: tuple[Path, ...]


def run(
    instances_path: Path,
    out: Path,
    config: EvalConfig,
    variants: Sequence[Variant],
    limit: int | None = None,
    workers: int = 1,
    executor: str | None = None,
    progress: Callable[[int, int], Callable[[EvalRow], None] | None] | None = None,
    notice: Callable[[str], None] | None = None,
) -> RunReport:
    """Evaluate ``variants`` on the instances of ``instances_path`` (those not reserved for
    prompting, the first ``limit``), appending rows to ``out/results.jsonl``; resumes.

    ``progress(total, done_before)`` (pairs in all, pairs found from an earlier run)
    returns a callable advanced once per finished pair (or ``None``); ``notice`` gets
    one-line notices (a truncated last line dropped). A KeyboardInterrupt leaves
    ``results.jsonl`` with whole lines only and every other output as it was.
    """
    from reduction_lab.virtualhome.instances import iter_jsonl

    everything = list(iter_jsonl(instances_path))
    pool = [i for i in everything if llm.reserved_for_prompting(i.id)]
    chosen = [i for i in everything if not llm.reserved_for_prompting(i.id)][:limit]
    if not chosen:
        raise ReductionLabError(f"--instances: {instances_path} has no instance to evaluate")
    skeleton_source(config, pool if config.skeletons == "llm" else ())  # fail early
    forget_sources()
    with store.exclusive(out):
        store.remove_temporaries(out)
        store.check_run(out, config)
        results = out / store.RESULTS
        dropped = store.drop_truncated_tail(results)
        if dropped is not None and notice is not None:
            notice(dropped)
        existing = store.read_results(results)
        # Each instance's digest is computed once (~20 ms for two scene graphs), here,
        # not once per variant in the jobs.
        by_id = {i.id: i for i in chosen}
        digests: dict[str, str] = {}

        def fingerprint(instance: Instance) -> str:
            if instance.id not in digests:
                digests[instance.id] = store.instance_fingerprint(instance)
            return digests[instance.id]

        store.check_fingerprints(existing, chosen, fingerprint, instances_path)
        # A row with status "error" (an unreachable endpoint, say) is not a result: a
        # resumed run tries its pair again, and the new row replaces it below.
        done = {(r.instance, r.variant) for r in existing if r.status is not Status.ERROR}
        jobs = [(i, v) for i in chosen for v in variants if (i.id, v) not in done]
        resumed = len(chosen) * len(variants) - len(jobs)
        advance = progress(len(chosen) * len(variants), resumed) if progress else None
        new = 0
        job_pool = pool if config.skeletons == "llm" else []
        try:
            descriptor = os.open(results, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        except OSError as error:
            raise ReductionLabError(f"{results}: {error.strerror}") from None
        try:
            for row in _results(jobs, config, job_pool, workers, executor):
                row = replace(row, instance_digest=fingerprint(by_id[row.instance]))
                line = store.row_line(row)
                try:
                    _append(descriptor, line.encode("utf-8"))
                except OSError as error:
                    raise ReductionLabError(f"{results}: {error.strerror}") from None
                new += 1
                if advance is not None:
                    advance(row)
        finally:
            os.close(descriptor)
        wanted = {i.id for i in chosen}
        written = store.read_results(results)
        latest: dict[tuple[str, Variant], EvalRow] = {}
        for r in written:
            latest[(r.instance, r.variant)] = r
        if len(latest) < len(written):  # retried error rows: keep one row per pair
            store.write_atomic(results, "".join(store.row_line(r) for r in latest.values()))
        rows = [
            r
            for (instance_id, variant), r in latest.items()
            if instance_id in wanted and variant in variants
        ]
        summaries = summarize(rows, config.timeout)
        title = (
            f"CLMASP evaluation: {len(chosen)} instances of {instances_path.name}, "
            f"skeletons {config.skeletons}, SGR backend {config.embeddings}"
        )
        tables = out / "tables.md"
        store.write_atomic(tables, tables_markdown(summaries, title))
        plots = tuple(plot(rows, summaries, out / "plots"))
    return RunReport(len(chosen), len(pool), new, resumed, tables, plots)
