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
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

import clingo

from reduction_lab.planning.status import Status, Work


@dataclass(frozen=True)
class Phase:
    """What the loop starts next, with the time spent so far (a progress report)."""

    kind: Work  # GROUND or SOLVE
    horizon: int  # the t of step(t)/check(t) or of the solver call; 0 with base
    part: str  # "base", "step(3)", "length 3"
    t_ground: float
    t_solve: float
    ground_rules: int

    def describe(self) -> str:
        """``grounding step(3)`` or ``solving for length 3``."""
        return f"grounding {self.part}" if self.kind is Work.GROUND else f"solving for {self.part}"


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

    def announce(kind: Work, horizon: int, part: str) -> None:
        if on_phase is not None:
            on_phase(Phase(kind, horizon, part, t_ground, t_solve, rules))

    def ground(parts: list[tuple[str, list[clingo.Symbol]]], horizon: int, part: str) -> None:
        nonlocal t_ground
        announce(Work.GROUND, horizon, part)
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

        announce(Work.SOLVE, t, f"length {t}")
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
    """The soft-skeleton search, anytime: the plan keeping the most skeleton items
    (``keep/1`` under ``#maximize``) over the horizons t = 0, ..., T_max, the shortest such
    plan on ties, or the best found before the deadline.

    Keeping an item only adds constraints, so no plan of length t keeps any item when
    none reaches the goal with every item dropped. Until a first plan is found, each
    horizon is therefore solved with ``keep(i)`` assumed false for every item: the
    goal-only problem (over this program's domain, which may be larger than -S's); its
    first model is a plan to fall back on. From then on a horizon asks only for plans
    keeping more items than the best so far (clingo's optimisation bound,
    ``--opt-mode=opt,-(k+1)``): a horizon that cannot beat it is one unsatisfiable
    call, never a second optimisation. The search ends when a plan keeps all
    ``items``, after T_max, or at the deadline (a grounding step is not started when
    the last one would not fit before it: grounding cannot be cut); cut short,
    the best plan found is returned with ``optimal=False``, its number of kept items a
    lower bound.
    """
    start = time.perf_counter()
    deadline = start + timeout
    t_ground = t_solve = 0.0
    rules = 0
    best: tuple[int, tuple[clingo.Symbol, ...], frozenset[int]] | None = None
    cut = ""
    dropped = [(clingo.Function("keep", [clingo.Number(i)]), False) for i in range(1, items + 1)]

    def announce(kind: Work, horizon: int, part: str) -> None:
        if on_phase is not None:
            on_phase(Phase(kind, horizon, part, t_ground, t_solve, rules))

    def run(
        t: int, part: str, assumptions: list[tuple[clingo.Symbol, bool]], first: bool
    ) -> tuple[bool, list[tuple[tuple[clingo.Symbol, ...], frozenset[int]]]]:
        """One solver call at horizon t: whether it finished, and its models (each
        better than the one before)."""
        nonlocal t_solve, rules
        found: list[tuple[tuple[clingo.Symbol, ...], frozenset[int]]] = []

        def on_model(model: clingo.Model) -> bool:
            kept = frozenset(
                s.arguments[0].number for s in model.symbols(shown=True) if s.name == "keep"
            )
            found.append((occurs_by_step(model), kept))
            return not first

        announce(Work.SOLVE, t, part)
        began = time.perf_counter()
        finished, result = _solve_assuming(ctl, on_model, deadline, assumptions)
        t_solve += time.perf_counter() - began
        rules = _rules(ctl)
        return finished and not result.interrupted, found

    announce(Work.GROUND, 0, "base")
    began = time.perf_counter()
    ctl.ground([("base", [])])
    t_ground += time.perf_counter() - began
    previous: clingo.Symbol | None = None
    last_step = 0.0  # grounding cannot be cut: a step is not started unless one fits
    for t in range(0, t_max + 1):
        if time.perf_counter() + last_step >= deadline:
            cut = f"horizons {t}..{t_max} not tried within {timeout:g} s"
            break
        parts: list[tuple[str, list[clingo.Symbol]]] = [("check", [clingo.Number(t)])]
        if t > 0:
            parts.insert(0, ("step", [clingo.Number(t)]))
        announce(Work.GROUND, t, f"step({t})")
        began = time.perf_counter()
        ctl.ground(parts)
        last_step = time.perf_counter() - began
        t_ground += last_step
        query = clingo.Function("query", [clingo.Number(t)])
        if previous is not None:
            ctl.release_external(previous)
        ctl.assign_external(query, True)
        previous = query
        if best is None:
            _opt_mode(ctl, "opt")
            finished, found = run(t, f"length {t} (every item dropped)", dropped, first=True)
            if not found:
                if not finished:
                    cut = f"length {t} undecided even with every skeleton item dropped"
                    break
                continue
            best = (0, *found[0])
        if best[0] == items:
            break
        _opt_mode(ctl, f"opt,{-(best[0] + 1)}")  # costs are negated counts
        finished, found = run(t, f"length {t} (more than {best[0]} items kept)", [], first=False)
        if found:
            actions, kept = found[-1]
            best = (len(kept), actions, kept)
        if not finished:
            cut = f"length {t} not solved to optimality, {t + 1}..{t_max} not tried"
            break
        if best[0] == items:
            break
    if best is None:
        if cut:  # the horizon reached: no goal-only plan is shorter
            return Outcome(Status.TIMEOUT, (), t, t_ground, t_solve, rules, cut, frozenset(), False)
        reason = f"no plan of length 0..{t_max} even with every skeleton item dropped"
        return Outcome(
            Status.UNSOLVABLE, (), t_max, t_ground, t_solve, rules, reason, frozenset(), False
        )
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


def _opt_mode(ctl: clingo.Control, mode: str) -> None:
    """clingo's ``--opt-mode`` for the next solver call (``opt,B``: models of cost <= B)."""
    solve_options = ctl.configuration.solve
    assert isinstance(solve_options, clingo.Configuration)
    solve_options.opt_mode = mode


def _solve_assuming(
    ctl: clingo.Control,
    on_model: Callable[[clingo.Model], bool],
    deadline: float,
    assumptions: Sequence[tuple[clingo.Symbol, bool]],
) -> tuple[bool, clingo.SolveResult]:
    """:func:`_solve_until` under ``assumptions`` (literals and their truth values)."""
    with ctl.solve(async_=True, on_model=on_model, assumptions=assumptions) as handle:
        finished = handle.wait(max(0.0, deadline - time.perf_counter()))
        if not finished:
            handle.cancel()
            handle.wait()
        return finished, handle.get()
