"""The Dask side of :class:`reduction_lab.jobs.Pool`: connecting to a scheduler (fast, with
a one-line error when nothing answers), checking its workers, and the wrapper that runs a
pool's initializer and check once per worker process before its first job."""

from __future__ import annotations

import socket
import threading
from collections.abc import Callable
from typing import Any, Generic, TypeVar

from reduction_lab.errors import ReductionLabError
from reduction_lab.jobs import worker_check
from reduction_lab.jobs.worker_check import Check

T = TypeVar("T")
R = TypeVar("R")

DASK_EXTRA = "reduction-lab[dask]"
CONNECT_SECONDS = 2.0
"""How long to try reaching the scheduler before the run fails."""
WORKERS_SECONDS = 10.0
"""How long a scheduler without workers is waited on for a first one."""


def connect(scheduler: str) -> Any:
    """A ``distributed.Client`` of the scheduler at ``HOST:PORT`` with at least one
    worker, or a :class:`ReductionLabError` naming ``--executor`` within a few seconds."""
    where = f"dask://{scheduler}"
    host, _, port = scheduler.rpartition(":")
    try:  # nothing listening is known at once, before Dask is even imported
        socket.create_connection((host.strip("[]"), int(port)), timeout=CONNECT_SECONDS).close()
    except OSError as error:
        raise ReductionLabError(
            f"no Dask scheduler answers there ({error.strerror or type(error).__name__}); "
            "start one with `dask scheduler` and its workers with `dask worker tcp://HOST:PORT`",
            parameter="--executor",
            value=where,
        ) from None
    try:
        from distributed import Client
    except ImportError:
        raise ReductionLabError(
            f"Dask is not installed (pip install '{DASK_EXTRA}')",
            parameter="--executor",
            value=where,
        ) from None
    try:
        client = Client(f"tcp://{scheduler}", timeout=CONNECT_SECONDS)  # type: ignore[no-untyped-call, unused-ignore]
    except (OSError, TimeoutError) as error:
        raise ReductionLabError(
            f"no Dask scheduler answers there within {CONNECT_SECONDS:g} s "
            f"({type(error).__name__}); start one with `dask scheduler` and its workers "
            "with `dask worker tcp://HOST:PORT`",
            parameter="--executor",
            value=where,
        ) from None
    try:
        client.wait_for_workers(1, timeout=WORKERS_SECONDS)
    except (OSError, TimeoutError):
        client.close()
        raise ReductionLabError(
            f"the scheduler has no worker after {WORKERS_SECONDS:g} s; "
            "start some with `dask worker tcp://HOST:PORT`",
            parameter="--executor",
            value=where,
        ) from None
    return client


_ready: set[str] = set()
"""The pools whose initializer and check ran in this (Dask worker) process."""
_ready_lock = threading.Lock()


class OnWorker(Generic[T, R]):
    """``function`` preceded, once per Dask worker process and pool (``token``), by the
    pool's check (a worker that joined after the start is checked here: one that cannot
    serve the run fails the run) and its initializer."""

    def __init__(
        self,
        token: str,
        function: Callable[[T], R],
        *,
        where: str,
        check: Check | None,
        here: worker_check.WorkerInfo,
        checked: frozenset[str] = frozenset(),
        initializer: Callable[..., object] | None = None,
        initargs: tuple[Any, ...] = (),
    ) -> None:
        self.token, self.function, self.where = token, function, where
        self.check, self.here, self.checked = check, here, checked
        self.initializer, self.initargs = initializer, initargs

    def __call__(self, item: T) -> R:
        with _ready_lock:
            if self.token not in _ready:
                self._prepare()
                _ready.add(self.token)
        return self.function(item)

    def _prepare(self) -> None:
        try:
            from distributed import get_worker

            address = str(get_worker().address)
        except (ImportError, ValueError):
            address = "unknown"
        if address not in self.checked:
            worker = worker_check.probe(self.check, address)
            if trouble := worker_check.problems(worker, self.here):
                raise worker_check.refuse(worker, trouble, self.where)
        if self.initializer is not None:
            self.initializer(*self.initargs)
