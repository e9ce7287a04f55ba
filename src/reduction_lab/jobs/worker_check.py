"""Whether a worker can serve a run, and what it had: checked on every worker before
the first job (and by a worker that joins later, before its first job), so that a
worker without what the run needs stops the run instead of giving degraded rows. A run
records every worker that made rows (:func:`current_address` names the one a job runs
on, so that a worker that joined later is recorded too).

A run supplies a *check*: a picklable callable, run on the worker, returning a
:class:`Readiness` (what is missing there, and the facts to record, e.g. whether the
simulator runs). Every worker also reports its Python, reduction-lab and clingo
versions; a worker whose reduction-lab or clingo differs from this process's cannot
serve the run either (its rows could differ).
"""

from __future__ import annotations

import platform
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib import metadata
from typing import Any

from reduction_lab.errors import ReductionLabError

Fact = bool | str | None


@dataclass(frozen=True)
class Readiness:
    """What a worker lacks to serve a run (nothing: it can), and what it has, to record."""

    problems: tuple[str, ...] = ()
    facts: tuple[tuple[str, Fact], ...] = ()


Check = Callable[[], Readiness]


@dataclass(frozen=True)
class WorkerInfo:
    """One worker as a run records it: its address and versions, and its check's facts."""

    address: str
    python: str
    reduction_lab: str
    clingo: str
    facts: tuple[tuple[str, Fact], ...] = ()
    problems: tuple[str, ...] = field(default=(), compare=False)

    def to_json(self) -> dict[str, Any]:
        """The record of ``run.json``: address, versions, then the facts."""
        versions = {"python": self.python, "reduction_lab": self.reduction_lab}
        return {"address": self.address, **versions, "clingo": self.clingo, **dict(self.facts)}


def _version(distribution: str) -> str:
    try:
        return metadata.version(distribution)
    except metadata.PackageNotFoundError:
        return "not installed"


def probe(check: Check | None, address: str = "local") -> WorkerInfo:
    """This process as a worker: its versions and its check's findings."""
    readiness = check() if check is not None else Readiness()
    return WorkerInfo(
        address,
        platform.python_version(),
        _version("reduction-lab"),
        _version("clingo"),
        readiness.facts,
        readiness.problems,
    )


def current_address() -> str:
    """The address of the Dask worker running this code, else ``local`` (this process or a
    local worker process, as :func:`probe` names them by default)."""
    distributed = sys.modules.get("distributed")  # a Dask worker has imported it
    if distributed is None:
        return "local"
    try:
        return str(distributed.get_worker().address)
    except ValueError:  # not in a Dask worker's task
        return "local"


def _dask_probe(check: Check | None, dask_worker: Any = None) -> WorkerInfo:
    """:func:`probe` on a Dask worker (``client.run`` passes the worker)."""
    address = getattr(dask_worker, "address", None) or "unknown"
    return probe(check, str(address))


def problems(worker: WorkerInfo, here: WorkerInfo) -> tuple[str, ...]:
    """What keeps ``worker`` from serving a run started here: its check's problems, and a
    reduction-lab or clingo version other than this process's."""
    found = list(worker.problems)
    for name, there, local in (
        ("reduction-lab", worker.reduction_lab, here.reduction_lab),
        ("clingo", worker.clingo, here.clingo),
    ):
        if there != local:
            found.append(f"{name} {there} there, {local} here (install the same version)")
    return tuple(found)


def refuse(worker: WorkerInfo, found: tuple[str, ...], where: str) -> ReductionLabError:
    """The one-line error of a worker that cannot serve the run (``where``: the flag's
    value, e.g. ``dask://HOST:PORT``)."""
    return ReductionLabError(
        f"worker {worker.address} cannot serve this run: {'; '.join(found)}",
        parameter="--executor",
        value=where,
    )


def check_all(client: Any, check: Check | None, where: str) -> tuple[WorkerInfo, ...]:
    """Every worker of a Dask ``client`` probed at once; the first that cannot serve the
    run (in address order) is a :class:`ReductionLabError`."""
    here = probe(None)
    found = client.run(_dask_probe, check)
    workers = tuple(found[address] for address in sorted(found))
    for worker in workers:
        if trouble := problems(worker, here):
            raise refuse(worker, trouble, where)
    return workers
