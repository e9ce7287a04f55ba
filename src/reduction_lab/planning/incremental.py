"""Shortest plan first with clingo's multi-shot API (CLMASP paper, Algorithm 1).

The program has the parts of ``#include <incmode>``: ``base``, ``step(t)`` and
``check(t)`` with ``#external query(t)``. For t = t_min, ..., T_max: ground
``step(t)`` and ``check(t)``, make ``query(t)`` the only true query, solve; the
first model is a shortest plan (a model at t means no plan of a length t' < t was
found before). Parts of t below t_min are grounded without solving: t_min is a
lower bound on the plan length (e.g. the number of actions of a skeleton), so the
skipped solver calls could only have failed. They are grounded in one call, with
``base`` and the parts of t_min: the same ground program, but clingo's grounder has a
cost per call that grows with the program grounded before it, so one call is faster
than t_min + 1 (``bench/planner_tasp.py``, docs/benchmarks.md).

Grounding and solving are timed apart. Solving runs asynchronously and is
cancelled when the time is up, which gives ``timeout``, never ``unsolvable``;
grounding cannot be interrupted, so the deadline is checked between groundings. A
hard deadline needs a process that can be killed: the planner runs this loop in a
forked child (:mod:`reduction_lab.planning.bounded`) and learns where it was from the
:class:`Phase` reports of ``on_phase``.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

import clingo

from reduction_lab.planning.status import Status


@dataclass(frozen=True)
class Phase:
    """What the loop starts next, with the time spent so far (a progress report)."""

    kind: str  # "ground" | "solve"
    horizon: int  # the t of step(t)/check(t) or of the solver call; 0 with base
    part: str  # "base", "step(3)", "length 3"
    t_ground: float
    t_solve: float
    ground_rules: int

    def describe(self) -> str:
        """``grounding step(3)`` or ``solving for length 3``."""
        return f"grounding {self.part}" if self.kind == "ground" else f"solving for {self.part}"


@dataclass(frozen=True)
class Outcome:
    """The result of an incremental run: a shortest plan or why there is none."""

    status: Status
    actions: tuple[clingo.Symbol, ...]  # a_1, ..., a_n (the occurs/2 atoms by step)
    horizon: int  # the plan length n, or the last horizon tried
    t_ground: float
    t_solve: float
    ground_rules: int
    reason: str = ""
    # soft skeletons (solve_optimal): the kept items (1-based), and whether their number
    # is the maximum over every horizon up to T_max (else a lower bound)
    kept: frozenset[int] | None = None
    optimal: bool = True


def _rules(ctl: clingo.Control) -> int:
    try:
        return int(ctl.statistics["problem"]["lp"]["rules"])
    except (KeyError, RuntimeError):
        return 0


def solve(
    ctl: clingo.Control,
    *,
    t_min: int = 0,
    t_max: int = 30,
    timeout: float = 60.0,
    extract: Callable[[clingo.Model], tuple[clingo.Symbol, ...]] | None = None,
    on_phase: Callable[[Phase], None] | None = None,
) -> Outcome:
    """Run Algorithm 1 on a control with ``base``, ``step(t)`` and ``check(t)`` added.

    ``on_phase`` is called before each grounding and each solver call.
    """
    start = time.perf_counter()
    deadline = start + timeout
    t_ground = t_solve = 0.0
    rules = 0
    extract = extract or occurs_by_step

    def announce(kind: str, horizon: int, part: str) -> None:
        if on_phase is not None:
            on_phase(Phase(kind, horizon, part, t_ground, t_solve, rules))

    def ground(parts: list[tuple[str, list[clingo.Symbol]]], horizon: int, part: str) -> None:
        nonlocal t_ground
        announce("ground", horizon, part)
        began = time.perf_counter()
        ctl.ground(parts)
        t_ground += time.perf_counter() - began

    if t_min > t_max:
        return Outcome(
            Status.UNSOLVABLE, (), t_max, 0.0, 0.0, 0, f"no plan of length {t_min}..{t_max}"
        )

    first = max(0, t_min)
    ground(
        [("base", []), *_horizon_parts(range(0, first + 1))],
        first,
        f"base and step(1..{first})" if first else "base",
    )
    previous: clingo.Symbol | None = None
    for t in range(first, t_max + 1):
        if time.perf_counter() >= deadline:
            return Outcome(
                Status.TIMEOUT,
                (),
                t,
                t_ground,
                t_solve,
                rules,
                f"no plan of length < {t} within {timeout:g} s",
            )
        if t > first:
            ground(_horizon_parts([t]), t, f"step({t})")
        query = clingo.Function("query", [clingo.Number(t)])
        if previous is not None:
            ctl.release_external(previous)
        ctl.assign_external(query, True)
        previous = query
        found: list[tuple[clingo.Symbol, ...]] = []

        def on_model(model: clingo.Model, found: list[tuple[clingo.Symbol, ...]] = found) -> bool:
            found.append(extract(model))
            return False  # the first model is a shortest plan: stop

        announce("solve", t, f"length {t}")
        began = time.perf_counter()
        finished, result = _solve_until(ctl, on_model, deadline)
        t_solve += time.perf_counter() - began
        rules = _rules(ctl)
        if found:
            return Outcome(Status.SOLVED, found[0], t, t_ground, t_solve, rules)
        if not finished or result.interrupted:
            return Outcome(
                Status.TIMEOUT,
                (),
                t,
                t_ground,
                t_solve,
                rules,
                f"no plan of length < {t} found; length {t} undecided after {timeout:g} s",
            )
    return Outcome(
        Status.UNSOLVABLE,
        (),
        t_max,
        t_ground,
        t_solve,
        rules,
        f"no plan of length {t_min}..{t_max}",
    )


def _horizon_parts(horizons: Iterable[int]) -> list[tuple[str, list[clingo.Symbol]]]:
    """The parts ``step(t)`` (t > 0) and ``check(t)`` of each horizon t, in order."""
    parts: list[tuple[str, list[clingo.Symbol]]] = []
    for t in horizons:
        if t > 0:
            parts.append(("step", [clingo.Number(t)]))
        parts.append(("check", [clingo.Number(t)]))
    return parts


def occurs_by_step(model: clingo.Model) -> tuple[clingo.Symbol, ...]:
    """The actions ``occurs(A,t)`` of a model (they must be shown), in the order of t."""
    steps = sorted(
        (s.arguments[1].number, s.arguments[0])
        for s in model.symbols(shown=True)
        if s.name == "occurs" and len(s.arguments) == 2
    )
    return tuple(action for _, action in steps)


def solve_optimal(
    ctl: clingo.Control,
    *,
    items: int,
    t_max: int = 30,
    timeout: float = 60.0,
    on_phase: Callable[[Phase], None] | None = None,
) -> Outcome:
    """The soft-skeleton search: for t = 0, ..., T_max, the plan of length t keeping the
    most skeleton items (``keep/1`` under ``#maximize``); the answer keeps the most items
    over all horizons, the shortest such plan on ties.

    Every horizon is solved to optimality until one keeps all ``items`` (nothing can
    beat it) or T_max. Cut short by the deadline, the best plan found so far is returned
    with ``optimal=False``: its number of kept items is then only a lower bound.
    """
    start = time.perf_counter()
    deadline = start + timeout
    t_ground = t_solve = 0.0
    rules = 0
    best: tuple[int, tuple[clingo.Symbol, ...], frozenset[int]] | None = None
    cut = ""

    def announce(kind: str, horizon: int, part: str) -> None:
        if on_phase is not None:
            on_phase(Phase(kind, horizon, part, t_ground, t_solve, rules))

    announce("ground", 0, "base")
    began = time.perf_counter()
    ctl.ground([("base", [])])
    t_ground += time.perf_counter() - began
    previous: clingo.Symbol | None = None
    for t in range(0, t_max + 1):
        if time.perf_counter() >= deadline:
            cut = f"horizons {t}..{t_max} not tried within {timeout:g} s"
            break
        parts: list[tuple[str, list[clingo.Symbol]]] = [("check", [clingo.Number(t)])]
        if t > 0:
            parts.insert(0, ("step", [clingo.Number(t)]))
        announce("ground", t, f"step({t})")
        began = time.perf_counter()
        ctl.ground(parts)
        t_ground += time.perf_counter() - began
        query = clingo.Function("query", [clingo.Number(t)])
        if previous is not None:
            ctl.release_external(previous)
        ctl.assign_external(query, True)
        previous = query
        found: list[tuple[tuple[clingo.Symbol, ...], frozenset[int]]] = []

        def on_model(model: clingo.Model, found: list[Any] = found) -> bool:
            kept = frozenset(
                s.arguments[0].number for s in model.symbols(shown=True) if s.name == "keep"
            )
            found.append((occurs_by_step(model), kept))
            return True  # the models improve: the last one is the best

        announce("solve", t, f"length {t} (most items kept)")
        began = time.perf_counter()
        finished, result = _solve_until(ctl, on_model, deadline)
        t_solve += time.perf_counter() - began
        rules = _rules(ctl)
        if found:
            actions, kept = found[-1]
            if best is None or len(kept) > best[0]:
                best = (len(kept), actions, kept)
        if not finished or result.interrupted:
            cut = f"length {t} not solved to optimality, {t + 1}..{t_max} not tried"
            break
        if best is not None and best[0] == items:
            break
    if best is None:
        status = Status.TIMEOUT if cut else Status.UNSOLVABLE
        reason = cut or f"no plan of length 0..{t_max} even with every skeleton item dropped"
        return Outcome(status, (), t_max, t_ground, t_solve, rules, reason, frozenset(), False)
    kept_count, actions, kept = best
    optimal = not cut or kept_count == items
    return Outcome(
        Status.SOLVED,
        actions,
        len(actions),
        t_ground,
        t_solve,
        rules,
        "" if optimal else cut,
        kept,
        optimal,
    )


def _solve_until(
    ctl: clingo.Control, on_model: Callable[[clingo.Model], bool], deadline: float
) -> tuple[bool, clingo.SolveResult]:
    """Solve, cancelled at ``deadline`` (a ``time.perf_counter()`` value): whether the
    search finished, and clingo's result."""
    with ctl.solve(async_=True, on_model=on_model) as handle:
        finished = handle.wait(max(0.0, deadline - time.perf_counter()))
        if not finished:
            handle.cancel()
            handle.wait()
        return finished, handle.get()
