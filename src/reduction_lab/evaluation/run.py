"""Running an evaluation (CLMASP, Section "Evaluation"): every chosen variant
(:mod:`reduction_lab.planning.variants`) on every instance, one job per pair, on this
process, on worker processes or on a Dask cluster; each row appended to the run's
``results.jsonl`` as it arrives (:mod:`reduction_lab.evaluation.store`), then the tables
and the plots.

Before any row is written every worker checks that it can serve the run
(:mod:`reduction_lab.evaluation.readiness`), and ``run.json`` records what the workers
had. On a Dask cluster each instance is sent once, not once per variant.
"""

from __future__ import annotations

import json
import os
import threading
import uuid
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

from reduction_lab import jobs
from reduction_lab.errors import ReductionLabError
from reduction_lab.evaluation import store
from reduction_lab.evaluation.config import EvalConfig, skeleton_source
from reduction_lab.evaluation.evaluate import evaluate, forget_sources
from reduction_lab.evaluation.plots import plot
from reduction_lab.evaluation.readiness import EvalReadiness, absolute
from reduction_lab.evaluation.report import write_report
from reduction_lab.evaluation.rows import EvalRow
from reduction_lab.evaluation.tables import summarize, tables_markdown
from reduction_lab.evaluation.tables import tables as tables_of
from reduction_lab.jobs import worker_check
from reduction_lab.jobs.worker_check import WorkerInfo
from reduction_lab.planning.status import Status
from reduction_lab.planning.variants import Variant
from reduction_lab.skeletons import llm
from reduction_lab.virtualhome.instances import Instance

_reported: set[tuple[str, str]] = set()
"""The (run, worker address) pairs whose worker record a job has sent back."""
_reported_lock = threading.Lock()


@dataclass(frozen=True)
class _Finished:
    """A pair's row, and with the first row a worker makes for a run, that worker's
    record (what its check found: :func:`reduction_lab.jobs.worker_check.probe`)."""

    row: EvalRow
    worker: WorkerInfo | None = None


@dataclass(frozen=True)
class _Job:
    """One (instance, variant) pair evaluated, in whichever process runs it; a library
    error becomes the pair's error row. ``run`` names the run, so that each worker sends
    its record once (a worker that joined the cluster after the start included)."""

    config: EvalConfig
    pool: Sequence[Instance]
    run: str = ""

    def __call__(self, pair: tuple[Instance, Variant]) -> _Finished:
        instance, variant = pair
        try:
            row = evaluate(instance, variant, self.config, self.pool)
        except ReductionLabError as error:
            row = EvalRow.error(instance.id, variant, str(error))
        address = worker_check.current_address()
        with _reported_lock:
            if (self.run, address) in _reported:
                return _Finished(row)
            _reported.add((self.run, address))
        return _Finished(row, worker_check.probe(EvalReadiness(self.config), address))


def _results(
    pairs: list[tuple[Instance, Variant]],
    job: _Job,
    pool: jobs.Pool[tuple[Instance, Variant], _Finished],
) -> Iterator[_Finished]:
    """The rows of the pairs as they finish. In this process each pair runs in a daemon
    thread, so that Ctrl-C interrupts clingo's C code at once (:func:`jobs.abandoned`)."""
    try:
        yield from pool.map(job, pairs, ordered=False, share_first=True)
    except jobs.WorkerDied:
        raise ReductionLabError(
            "a worker process died (killed, or out of memory); "
            "the rows written so far stay, the same command resumes",
            parameter="workers",
        ) from None


def _key(worker: WorkerInfo) -> str:
    """A worker's record as text, to tell records apart."""
    return json.dumps(worker.to_json(), sort_keys=True)


def _append(descriptor: int, data: bytes) -> None:
    """Write ``data`` whole: a Ctrl-C meanwhile is raised after it."""
    with jobs.interrupts_deferred():
        view = memoryview(data)
        while view:
            view = view[os.write(descriptor, view) :]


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
        raise ReductionLabError(
            f"{instances_path} has no instance to evaluate", parameter="instances"
        )
    config = absolute(config)
    skeleton_source(config, pool if config.skeletons == "llm" else ())  # fail early
    forget_sources()
    where = jobs.Executor.parse(executor, workers)
    workers_pool = jobs.Pool[tuple[Instance, Variant], _Finished](
        where, threaded=True, check=EvalReadiness(config)
    )
    with store.exclusive(out), workers_pool:
        store.remove_temporaries(out)
        store.check_run(out, config, workers_pool.workers)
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
        pairs = [(i, v) for i in chosen for v in variants if (i.id, v) not in done]
        resumed = len(chosen) * len(variants) - len(pairs)
        advance = progress(len(chosen) * len(variants), resumed) if progress else None
        new = 0
        job = _Job(config, pool if config.skeletons == "llm" else [], uuid.uuid4().hex)
        known = {_key(w) for w in workers_pool.workers}
        try:
            descriptor = os.open(results, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        except OSError as error:
            raise ReductionLabError(f"{results}: {error.strerror}") from None
        try:
            for finished in _results(pairs, job, workers_pool):
                if finished.worker is not None and _key(finished.worker) not in known:
                    # A worker that joined during the run: run.json lists it too.
                    known.add(_key(finished.worker))
                    with jobs.interrupts_deferred():
                        store.add_workers(out, [finished.worker])
                row = finished.row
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
        plots = tuple(plot(rows, summaries, out / "plots", config.timeout))
        write_report(out / "report.html", title, tables_of(summaries), plots)
    return RunReport(len(chosen), len(pool), new, resumed, tables, plots)
