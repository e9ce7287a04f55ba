"""Pools of workers: in this process (optionally a daemon thread per job), on local
worker processes, or on a Dask cluster (see :mod:`reduction_lab.jobs`)."""

from __future__ import annotations

import concurrent.futures
import contextlib
import itertools
import multiprocessing
import signal
import sys
import uuid
from collections import deque
from collections.abc import Callable, Generator, Iterable
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from types import TracebackType
from typing import Any, Generic, TypeVar

from reduction_lab.errors import ReductionLabError
from reduction_lab.jobs import worker_check
from reduction_lab.jobs.dask_cluster import DASK_EXTRA, OnWorker, connect
from reduction_lab.jobs.signals import (
    interrupts_deferred,
    raise_on_sigterm,
    restore_sigterm_handler,
    sigint_blocked,
)
from reduction_lab.jobs.threads import in_thread
from reduction_lab.jobs.worker_check import Check, WorkerInfo

T = TypeVar("T")
R = TypeVar("R")

IN_FLIGHT_PER_WORKER = 2
"""Jobs submitted ahead per worker: enough to keep it busy, few enough to bound memory."""
DASK_PARALLELISM = 16
"""The parallelism assumed of a Dask cluster before connecting (to split work by)."""
__all__ = ["DASK_EXTRA", "Executor", "Pool", "WorkerDied", "run"]


@dataclass(frozen=True)
class Executor:
    """Where jobs run: ``workers`` local processes (1: in this process), or the Dask
    scheduler at ``scheduler`` (``HOST:PORT``), when given.

    >>> Executor.parse("dask://localhost:8786")
    Executor(workers=1, scheduler='localhost:8786')
    >>> Executor(workers=4).parallelism, Executor().in_process
    (4, True)
    """

    workers: int = 1
    scheduler: str | None = None

    def __post_init__(self) -> None:
        if self.workers < 1:
            raise ValueError(f"workers: must be at least 1, got {self.workers}")

    @staticmethod
    def parse(url: str | None, workers: int = 1) -> Executor:
        """``url`` is ``None`` (local processes) or ``dask://HOST:PORT``; a ValueError
        saying what is expected otherwise."""
        if url is None:
            return Executor(workers)
        host, _, port = url.removeprefix("dask://").rpartition(":")
        if not url.startswith("dask://") or not host or not port.isdigit():
            raise ValueError("expected dask://HOST:PORT")
        return Executor(workers, f"{host}:{port}")

    @property
    def url(self) -> str | None:
        """The ``dask://HOST:PORT`` this was parsed from, or ``None``."""
        return None if self.scheduler is None else f"dask://{self.scheduler}"

    @property
    def in_process(self) -> bool:
        """Whether the jobs run in this process, one after the other."""
        return self.scheduler is None and self.workers == 1

    @property
    def parallelism(self) -> int:
        """How many jobs may run at once (for a Dask cluster: :data:`DASK_PARALLELISM`)."""
        return DASK_PARALLELISM if self.scheduler is not None else self.workers


class WorkerDied(ReductionLabError):
    """A worker process ended without a result (killed, or out of memory)."""


class Pool(Generic[T, R]):
    """Workers of an :class:`Executor`, started on entering, stopped on leaving.

    ``initializer(*initargs)`` runs once in every worker before its first job (in this
    process when the executor is in-process; on a Dask worker before its first job of
    this pool): loading shared read-only data, configuring a simulator. Local workers
    are spawned (not forked: this process may run threads, e.g. the progress bar's),
    ignore SIGINT (Ctrl-C is this process's to handle) and, on Linux, die with it.

    ``threaded``: when the executor is in-process, each job runs in a daemon thread
    waited for by polling (:func:`reduction_lab.jobs.threads.in_thread`), so that Ctrl-C
    interrupts a job stuck in C code (clingo) at once; the interrupted job is abandoned
    (:func:`reduction_lab.jobs.threads.abandoned` counts such jobs).

    ``check`` (:mod:`reduction_lab.jobs.worker_check`) runs on every worker on entering
    (on a Dask cluster: on each worker, and on a worker that joins later before its first
    job; otherwise once, in this process); a worker that cannot serve the run is a
    :class:`ReductionLabError` naming it. :attr:`workers` is what they reported.
    """

    def __init__(
        self,
        executor: Executor,
        *,
        initializer: Callable[..., object] | None = None,
        initargs: tuple[Any, ...] = (),
        in_flight: int = IN_FLIGHT_PER_WORKER,
        threaded: bool = False,
        check: Check | None = None,
    ) -> None:
        self.executor = executor
        self._check = check
        self.workers: tuple[WorkerInfo, ...] = ()
        self._threaded = threaded
        self._initializer = initializer
        self._initargs = initargs
        self._in_flight = max(1, in_flight)
        self._processes: concurrent.futures.ProcessPoolExecutor | None = None
        self._client: Any = None
        self._window = 1
        self._previous_sigterm: Any = None

    def __enter__(self) -> Pool[T, R]:
        self._previous_sigterm = raise_on_sigterm()
        try:
            if self.executor.scheduler is not None:
                self._client = connect(self.executor.scheduler)
                self.workers = worker_check.check_all(
                    self._client, self._check, str(self.executor.url)
                )
                threads = sum(self._client.nthreads().values()) or 1
                self._window = self._in_flight * threads
                return self
            self.workers = (worker_check.probe(self._check),)
            if self.workers[0].problems:
                raise ReductionLabError("; ".join(self.workers[0].problems))
            if self.executor.workers > 1:
                self._processes = concurrent.futures.ProcessPoolExecutor(
                    self.executor.workers,
                    mp_context=multiprocessing.get_context("spawn"),
                    initializer=_start_worker,
                    initargs=(self._initializer, self._initargs),
                )
                self._window = self._in_flight * self.executor.workers
            elif self._initializer is not None:
                self._initializer(*self._initargs)
        except BaseException:
            if self._client is not None:
                self._client.close()
                self._client = None
            self._restore_sigterm()
            raise
        return self

    def _restore_sigterm(self) -> None:
        restore_sigterm_handler(self._previous_sigterm)
        self._previous_sigterm = None

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        try:
            if self._processes is not None:
                if kind is None:
                    self._processes.shutdown()
                else:
                    _stop(self._processes)
            if self._client is not None:
                self._client.close()
        finally:
            self._processes = self._client = None
            self._restore_sigterm()

    def map(
        self,
        function: Callable[[T], R],
        items: Iterable[T],
        *,
        ordered: bool = True,
        share_first: bool = False,
    ) -> Generator[R, None, None]:
        """``function(item)`` for each item: in the items' order when ``ordered``, else
        as the jobs finish. An exception of a job is raised here (the other jobs are
        then cancelled); so is a :class:`WorkerDied`.

        ``share_first``: the items are tuples whose first element is large and repeats
        over consecutive items (an instance, with one item per variant). On a Dask
        cluster it is then sent to the cluster once (``scatter``) and to each worker
        that needs it once, not pickled into every job."""
        if self._client is not None:
            return self._dask(function, items, ordered, share_first)
        if self._processes is not None:
            return self._local(self._processes, function, items, ordered)
        if self._threaded:
            return (in_thread(function, item) for item in items)
        return (function(item) for item in items)

    def _local(
        self,
        processes: concurrent.futures.ProcessPoolExecutor,
        function: Callable[[T], R],
        items: Iterable[T],
        ordered: bool,
    ) -> Generator[R, None, None]:
        source = iter(items)
        pending: deque[concurrent.futures.Future[R]] = deque()

        def submit(count: int) -> None:
            for item in itertools.islice(source, count):
                with sigint_blocked():  # a worker spawned here starts with SIGINT blocked
                    pending.append(processes.submit(function, item))

        try:
            submit(self._window)
            while pending:
                if ordered:
                    future = pending[0]
                    future.result()  # waits
                else:
                    done, _ = concurrent.futures.wait(
                        pending, return_when=concurrent.futures.FIRST_COMPLETED
                    )
                    future = next(f for f in pending if f in done)  # the first submitted
                pending.remove(future)
                submit(1)
                yield future.result()
        except BrokenProcessPool:
            _stop(processes)
            raise WorkerDied(
                "a worker process died (killed, or out of memory); its job has no result"
            ) from None
        except BaseException:  # Ctrl-C, a job's exception, or the consumer stopped
            _stop(processes)
            raise

    def _dask(
        self, function: Callable[[T], R], items: Iterable[T], ordered: bool, share_first: bool
    ) -> Generator[R, None, None]:
        from distributed import as_completed

        client = self._client
        function = OnWorker(
            uuid.uuid4().hex,
            function,
            where=str(self.executor.url),
            check=self._check,
            here=worker_check.probe(None),
            checked=frozenset(w.address for w in self.workers),
            initializer=self._initializer,
            initargs=self._initargs,
        )
        source = iter(items)
        pending: deque[Any] = deque()
        finishing = as_completed()  # type: ignore[no-untyped-call, unused-ignore]
        shared: list[Any] = [None, None]  # the last first element sent, and its future

        def shared_item(item: Any) -> Any:
            first, *rest = item
            if shared[0] is not first:
                # Its future is dropped when the next one is sent; the jobs submitted
                # with it keep it on the cluster until they are done.
                [sent] = client.scatter([first], hash=False)  # a list: not split up
                shared[:] = [first, sent]
            return (shared[1], *rest)

        def submit(count: int) -> None:
            for item in itertools.islice(source, count):
                sent = shared_item(item) if share_first else item
                future = client.submit(function, sent, pure=False)
                pending.append(future)
                finishing.add(future)  # type: ignore[no-untyped-call, unused-ignore]

        try:
            submit(self._window)
            while pending:
                future = pending[0] if ordered else next(finishing)
                result = future.result()
                pending.remove(future)
                submit(1)
                yield result
        except BaseException:
            client.cancel(list(pending))
            raise


def run(
    function: Callable[[T], R],
    items: Iterable[T],
    executor: Executor,
    *,
    ordered: bool = True,
    initializer: Callable[..., object] | None = None,
    initargs: tuple[Any, ...] = (),
    threaded: bool = False,
    check: Check | None = None,
    share_first: bool = False,
) -> Generator[R, None, None]:
    """:meth:`Pool.map` on a pool of its own, stopped when the results are consumed
    (or the generator is closed)."""
    with Pool[T, R](
        executor, initializer=initializer, initargs=initargs, threaded=threaded, check=check
    ) as pool:
        yield from pool.map(function, items, ordered=ordered, share_first=share_first)


def _start_worker(initializer: Callable[..., object] | None, initargs: tuple[Any, ...]) -> None:
    """Start of a local worker: Ctrl-C is the parent's to handle (it stops the workers),
    and on Linux the worker dies with the parent, so a hard kill leaves no orphan."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})  # blocked when spawned
    if sys.platform.startswith("linux"):
        with contextlib.suppress(OSError, AttributeError):
            import ctypes

            ctypes.CDLL(None).prctl(1, int(signal.SIGKILL))  # PR_SET_PDEATHSIG
    if initializer is not None:
        initializer(*initargs)


def _stop(processes: concurrent.futures.ProcessPoolExecutor) -> None:
    """Cancel what has not started and end the workers now (terminate, then kill); a
    second Ctrl-C meanwhile is held back until they are gone."""
    with interrupts_deferred():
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
