"""Budgets for the ∀∃ checks: a deadline and a cap on SAT calls, and interruptible SAT.

A check that runs out of budget answers ``unknown``; it raises
:class:`BudgetExhausted` internally and the caller turns that into the verdict.
SAT calls go through :func:`solve_within`, which interrupts the solver when the
deadline passes (glucose supports interruption; CaDiCaL in python-sat does not,
which is why the checker's solvers use glucose).
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable, Iterable
from typing import TypeVar

from pysat.solvers import Solver

CHECK_SAT_BACKEND = "glucose4"
"""python-sat backend used by the checker: one that supports ``interrupt()``."""


MAX_TIMER_SECONDS = 1e6
"""Deadlines further away than this (about 11 days) are not armed as timers."""


class BudgetExhausted(Exception):
    """The time or SAT-call budget ran out before the check was decided."""

    def __init__(self, reason: str) -> None:
        self.reason = reason
        super().__init__(reason)


class CheckCancelled(BudgetExhausted):
    """The user interrupted the run (Ctrl-C): every undecided property is unknown."""

    def __init__(self) -> None:
        super().__init__("the check was interrupted")


class Cancellation:
    """A flag another thread can raise to stop a check, interrupting its current SAT call."""

    def __init__(self) -> None:
        self._cancelled = threading.Event()
        self._lock = threading.Lock()
        self._solver: Solver | None = None

    @property
    def cancelled(self) -> bool:
        return self._cancelled.is_set()

    def cancel(self) -> None:
        self._cancelled.set()
        with self._lock:
            if self._solver is not None:
                self._solver.interrupt()

    def attach(self, solver: Solver | None) -> None:
        with self._lock:
            self._solver = solver
        if solver is not None and self.cancelled:
            solver.interrupt()


class Budget:
    """A deadline (seconds from now) and a maximum number of SAT calls; counts the calls."""

    def __init__(
        self,
        timeout: float | None = None,
        max_sat_calls: int | None = None,
        cancellation: Cancellation | None = None,
    ) -> None:
        if timeout is not None and (math.isnan(timeout) or timeout < 0):
            raise ValueError(f"a timeout must be a non-negative number of seconds, not {timeout}")
        if timeout is not None and math.isinf(timeout):
            timeout = None
        self.deadline = None if timeout is None else time.monotonic() + timeout
        self.timeout = timeout
        self.max_sat_calls = max_sat_calls
        self.cancellation = cancellation
        self.sat_calls = 0

    def remaining(self) -> float | None:
        if self.deadline is None:
            return None
        return self.deadline - time.monotonic()

    def check(self) -> None:
        """Raise if the run was cancelled or the deadline has passed."""
        if self.cancellation is not None and self.cancellation.cancelled:
            raise CheckCancelled
        remaining = self.remaining()
        if remaining is not None and remaining <= 0:
            raise BudgetExhausted(f"the timeout of {self.timeout:g} s was reached")

    def charge(self) -> None:
        """Account for one SAT call, or raise when the budget is spent."""
        self.check()
        if self.max_sat_calls is not None and self.sat_calls >= self.max_sat_calls:
            raise BudgetExhausted(f"the budget of {self.max_sat_calls} SAT calls was used up")
        self.sat_calls += 1


def solve_within(solver: Solver, assumptions: Iterable[int], budget: Budget) -> bool:
    """``solver.solve(assumptions)``, interrupted at the deadline or on cancellation."""
    budget.charge()
    assumptions = list(assumptions)
    remaining = budget.remaining()
    timer = None
    if remaining is not None and remaining < MAX_TIMER_SECONDS:
        timer = threading.Timer(max(remaining, 0.0), solver.interrupt)
        timer.start()
    if budget.cancellation is not None:
        budget.cancellation.attach(solver)
    try:
        outcome = solver.solve_limited(assumptions=assumptions, expect_interrupt=True)
    finally:
        if timer is not None:
            timer.cancel()
        if budget.cancellation is not None:
            budget.cancellation.attach(None)
    if outcome is None:
        solver.clear_interrupt()
        budget.check()
        raise BudgetExhausted(f"the timeout of {budget.timeout:g} s was reached")
    return bool(outcome)


T = TypeVar("T")


def run_cancellable(work: Callable[[Cancellation], T]) -> T:
    """Run ``work`` in a worker thread; Ctrl-C in the main thread cancels it and waits.

    A SAT call in C does not return to Python on SIGINT, so the main thread
    polls a flag in short sleeps (which Ctrl-C does interrupt) and, on
    KeyboardInterrupt, cancels the work, which then returns its partial result.
    The main thread takes no lock while it waits: not ``Thread.join`` (in CPython
    3.11 a join interrupted by Ctrl-C can leave ``is_alive()`` false while the
    thread still runs) and not ``Event.wait`` (a KeyboardInterrupt inside its
    ``with self._cond`` is best kept away from the lock the worker's ``set`` needs).
    """
    cancellation = Cancellation()
    finished = threading.Event()
    outcome: list[T] = []
    failure: list[BaseException] = []

    def target() -> None:
        try:
            outcome.append(work(cancellation))
        except BaseException as error:  # re-raised in the caller's thread
            failure.append(error)
        finally:
            finished.set()

    worker = threading.Thread(target=target, name="reduction-check", daemon=True)
    worker.start()
    while not finished.is_set():  # is_set() takes no lock
        try:
            time.sleep(0.02)
        except KeyboardInterrupt:
            cancellation.cancel()
    if failure:
        raise failure[0]
    return outcome[0]
