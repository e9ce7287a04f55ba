"""Run a task under a hard deadline in a forked child process (the process edge).

clingo's grounding cannot be interrupted from Python, and its solver's cancel does not
interrupt every phase (preprocessing), so a deadline checked between steps can be
overrun by a whole grounding step (over every object of a VirtualHome scene, 60-115 s).
:func:`run_bounded` therefore runs the task in a child process forked from this one
(nothing is re-imported, the task and its arguments are inherited, not pickled), reads
the task's progress reports and its result from a pipe, and kills the child when the
deadline passes. The result and the reports are pickled, so they should be small
immutable values.

The fork start method is used where it exists (Linux, macOS). A daemonic process (a
Dask worker under its nanny, a ``multiprocessing.Pool`` worker) is refused children by
``multiprocessing`` (with any start method), lest they outlive it; on Linux the child
dies with its parent (``PR_SET_PDEATHSIG``) and is itself daemonic, so there the rule is
lifted while the child starts (:func:`_children_allowed`) and deadlines hold on Dask
workers too. Where fork does not exist, or in a daemonic process elsewhere, the task
runs in this process and the deadline is only as good as the task's own checks
(:attr:`Finished.isolated` is ``False``).

The caller must not hold clingo state that a fork would copy half-way (a
``clingo.Control`` solving in a thread): the planner creates every Control inside the
child.
"""

from __future__ import annotations

import contextlib
import ctypes
import multiprocessing
import os
import signal
import sys
import threading
import time
import traceback
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from reduction_lab.errors import ReductionLabError

T = TypeVar("T")
P = TypeVar("P")

# How long after the deadline the child is killed: the task's own cooperative deadline
# (e.g. an asynchronous solve cancelled at the deadline) gets this long to report a
# precise result first.
KILL_GRACE = 0.25

Report = Callable[[Any], None]


@dataclass(frozen=True)
class Finished(Generic[T]):
    """The task returned ``value`` after ``elapsed`` seconds."""

    value: T
    elapsed: float
    isolated: bool = True


@dataclass(frozen=True)
class Killed(Generic[P]):
    """The deadline passed first: the child was killed after ``elapsed`` seconds.

    ``last`` is the task's last progress report (``None`` if it sent none) and
    ``since_last`` the seconds between that report and the kill.
    """

    elapsed: float
    last: P | None
    since_last: float


def isolation_available() -> bool:
    """Whether tasks can run in a forked child here: fork exists, and this process is
    not a daemon, or is one on Linux (where the child dies with it)."""
    return "fork" in multiprocessing.get_all_start_methods() and (
        not multiprocessing.current_process().daemon or sys.platform.startswith("linux")
    )


_daemon_flag = threading.Lock()


@contextlib.contextmanager
def _children_allowed() -> Iterator[None]:
    """While a child starts: this process, if daemonic, counts as not daemonic (the
    check ``multiprocessing`` makes in ``Process.start``). Only on Linux, where the
    child is killed with this process (``PR_SET_PDEATHSIG``), so none outlives it."""
    current = multiprocessing.current_process()
    with _daemon_flag:
        if not current.daemon:
            yield
            return
        current.daemon = False
        try:
            yield
        finally:
            current.daemon = True


def run_bounded(
    task: Callable[[Report], T], timeout: float, *, isolate: bool = True
) -> Finished[T] | Killed[Any]:
    """Run ``task(report)`` and return its value, or :class:`Killed` after ``timeout`` s.

    ``report(value)`` sends a progress value to this process (the last one is kept for
    :class:`Killed`). The child is killed ``KILL_GRACE`` seconds after the deadline, so
    this returns at most about ``timeout + KILL_GRACE`` seconds after it was called
    (plus the time to reap a killed process, milliseconds). An exception of the task
    is raised here (a :class:`ReductionLabError` as it is, anything else as a
    ``RuntimeError`` with the child's traceback).
    """
    started = time.perf_counter()
    if not (isolate and isolation_available()):
        value = task(lambda _progress: None)
        return Finished(value, time.perf_counter() - started, isolated=False)
    context = multiprocessing.get_context("fork")
    receiver, sender = context.Pipe(duplex=False)
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(Exception):
            stream.flush()  # or the child would write the parent's buffered output again
    process = context.Process(target=_child, args=(task, sender, os.getpid()), daemon=True)
    # A Ctrl-C (sent to the whole process group) that reaches the child before it ignores
    # SIGINT would raise inside its start-up (multiprocessing and threading code) and
    # print a traceback: the child is forked with SIGINT blocked and unblocks it once it
    # ignores it (a pending SIGINT is then discarded).
    blocked = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        with _children_allowed():
            process.start()
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, blocked)
    sender.close()
    deadline = started + timeout + KILL_GRACE
    last: Any = None
    last_at = started
    try:
        while True:
            remaining = deadline - time.perf_counter()
            if remaining <= 0 or not receiver.poll(remaining):
                killed_at = time.perf_counter()
                return Killed(killed_at - started, last, killed_at - last_at)
            try:
                kind, payload = receiver.recv()
            except EOFError:
                process.join()
                raise RuntimeError(
                    f"the planning process ended without a result (exit code {process.exitcode})"
                ) from None
            if kind == "progress":
                last, last_at = payload, time.perf_counter()
            elif kind == "done":
                return Finished(payload, time.perf_counter() - started)
            else:
                raise payload
    finally:
        if process.is_alive():
            process.kill()
        process.join()
        receiver.close()


def _child(task: Callable[[Report], Any], sender: Any, parent: int) -> None:
    """The child's side: run the task, send its reports, its result or its error."""
    # Ctrl-C reaches the whole process group: the parent handles it (and kills this
    # child on its way out), so the child must not turn it into an error of its own.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})  # blocked by the parent
    _die_with_parent(parent)
    try:
        value = task(lambda progress: sender.send(("progress", progress)))
        message: tuple[str, Any] = ("done", value)
    except ReductionLabError as error:
        # sent as a plain ReductionLabError (a subclass's own attributes need not pickle)
        message = ("error", error.relocated(error.location))
    except BaseException as error:  # a bug: the parent raises it with this traceback
        message = ("error", RuntimeError(f"in the planning process: {error!r}\n{_trace()}"))
    try:
        sender.send(message)
    finally:
        sender.close()


def _trace() -> str:
    return "".join(traceback.format_exc())


def _die_with_parent(parent: int) -> None:
    """Linux: have the kernel kill this child when its parent dies (e.g. killed itself)."""
    if not sys.platform.startswith("linux"):
        return
    with contextlib.suppress(OSError, AttributeError):
        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        pr_set_pdeathsig = 1
        libc.prctl(pr_set_pdeathsig, signal.SIGKILL)
        if os.getppid() != parent:  # the parent died before prctl took effect
            os._exit(1)
