"""Running one function over many work items: in this process, on local worker
processes or on a Dask cluster, with one progress bar and a clean Ctrl-C.

:class:`Executor` says where the jobs run (parsed once, at the command line, from
``--workers`` and ``--executor dask://HOST:PORT``); :class:`Pool` runs them there,
yielding results as they finish or in the order of the items. The items are read
lazily and only a few per worker are in flight at any time, so memory does not grow
with their number. The function and the items must be picklable (module-level
functions, frozen dataclasses, tuples). A job that needs a seed derives it from its
item (e.g. ``instances.instance_seed``), so results do not depend on the executor.

Ctrl-C (a SIGINT to the process group, as a terminal sends it) and SIGTERM end the
run at once: the workers are stopped, they print nothing, and the caller gets a
``KeyboardInterrupt``; the results yielded before stay valid. In this process, a pool
made ``threaded`` runs each job in a daemon thread so that Ctrl-C does not wait for a
job in C code; :func:`abandoned` then counts the jobs left running, and the caller ends
the process at once rather than wait for them. :func:`interrupts_deferred` holds Ctrl-C
back while a result is written whole. :func:`progress_bar` is the one progress bar.

On a Dask cluster a pool first checks every worker (:mod:`reduction_lab.jobs.worker_check`:
the same reduction-lab and clingo versions, and the run's own :class:`Readiness` check)
and fails with one line naming the first that cannot serve the run; :attr:`Pool.workers`
is what they reported. A scheduler that does not answer is an error naming
``--executor`` within seconds. ``share_first`` sends the large first element of the
items (an instance, repeated over its variants) once, not once per job.

>>> from operator import neg
>>> with Pool(Executor(workers=2)) as pool:
...     list(pool.map(neg, range(5)))
[0, -1, -2, -3, -4]
>>> sorted(run(abs, [-2, 1, -3], Executor(), ordered=False, threaded=True))
[1, 2, 3]
"""

from reduction_lab.jobs.pool import (
    DASK_EXTRA,
    DASK_PARALLELISM,
    IN_FLIGHT_PER_WORKER,
    Executor,
    Pool,
    WorkerDied,
    run,
)
from reduction_lab.jobs.progress import Bar, progress_bar, time_left, time_left_column
from reduction_lab.jobs.signals import interrupts_deferred
from reduction_lab.jobs.threads import abandoned
from reduction_lab.jobs.worker_check import Readiness, WorkerInfo

__all__ = [
    "DASK_EXTRA",
    "DASK_PARALLELISM",
    "IN_FLIGHT_PER_WORKER",
    "Bar",
    "Executor",
    "Pool",
    "Readiness",
    "WorkerDied",
    "WorkerInfo",
    "abandoned",
    "interrupts_deferred",
    "progress_bar",
    "run",
    "time_left",
    "time_left_column",
]
