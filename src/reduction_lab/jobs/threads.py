"""A job of an in-process pool run in a daemon thread, so that Ctrl-C interrupts it.

clingo grounds and solves in C code, during which the main thread would not see a
``KeyboardInterrupt`` before the planner's budget ran out. Run in a daemon thread and
waited for by polling (no lock held while Ctrl-C may land), the job is abandoned at the
interrupt: the caller gets the ``KeyboardInterrupt`` at once, and, since the thread
would hold the interpreter's exit back, ends the process with :func:`os._exit` when
:func:`abandoned` says a job is left.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import TypeVar

T = TypeVar("T")
R = TypeVar("R")

JOB_THREAD = "reduction-lab-job"
POLL_SECONDS = 0.05


def in_thread(function: Callable[[T], R], item: T) -> R:
    """``function(item)`` in a daemon thread, waited for so that Ctrl-C interrupts the
    wait at once; an exception of the job is raised here.

    >>> in_thread(abs, -3)
    3
    """
    results: list[R] = []
    errors: list[BaseException] = []
    finished = threading.Event()

    def target() -> None:
        try:
            results.append(function(item))
        except BaseException as error:  # handed to the caller
            errors.append(error)
        finally:
            finished.set()

    threading.Thread(target=target, name=JOB_THREAD, daemon=True).start()
    while not finished.is_set():
        time.sleep(POLL_SECONDS)
    if errors:
        raise errors[0]
    return results[0]


def abandoned() -> int:
    """Jobs of this process that an interrupt left running in their threads."""
    return sum(1 for t in threading.enumerate() if t.name == JOB_THREAD and t.is_alive())
