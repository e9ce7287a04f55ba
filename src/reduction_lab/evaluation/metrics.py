"""The paper's evaluation metrics as pure functions (CLMASP, Section "Evaluation", Metrics).

- ``T_ASP``: the ASP planning time of an instance (grounding plus solving).
  :func:`time_summary` aggregates it; a run that hit its budget only gives a lower
  bound, which the paper prints as ``>2h``.
- ``R_sol``: "the proportion of instances where the final plan τ_f is successfully
  solved" (:func:`solvability_rate`).
- ``R_exec``: "the portion of τ_f successfully executed in VH". The paper reports it
  as a mean ± standard deviation over instances, so it is a per-instance number:
  :func:`executed_fraction` is the share of τ_f's lines that the simulator executes
  before the first rejected one (1 for an executable plan, 0 for no plan at all);
  :func:`mean_std` over instances gives the table's ``R_exec``. The strict reading
  (a plan counts only when it executes completely) is :func:`executable_rate`.
- ``GCR``, the goal condition recall of one instance, exactly the paper's formula::

      GCR = 1 - |(D_goal - D_initial) - (D_method - D_initial)| / |D_goal - D_initial|

  over the sets of object states and relations of the initial, achieved and goal
  graphs (:func:`gcr`); ``mean GCR`` is its mean over all instances.
- ``L_τf``: (average / median / maximum) length of the final plans
  (:func:`length_stats`).
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Callable, Collection, Hashable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from enum import StrEnum
from typing import Any

from reduction_lab.errors import ReductionLabError
from reduction_lab.planning.status import Status
from reduction_lab.statistics import wilson_bounds
from reduction_lab.virtualhome.scene import SceneGraph
from reduction_lab.virtualhome.world_model import WorldState

Condition = Hashable


@dataclass(frozen=True)
class MeanStd:
    """A mean with its (population) standard deviation over ``n`` values."""

    mean: float
    std: float
    n: int

    def percent(self, digits: int = 2) -> str:
        """``mean ± std`` in percent, as the paper's tables print rates."""
        if self.n == 0:
            return "n/a"
        return f"{100 * self.mean:.{digits}f} ± {100 * self.std:.{digits}f}%"

    def to_json(self) -> dict[str, Any]:
        return {"mean": self.mean, "std": self.std, "n": self.n}


def mean_std(values: Iterable[float]) -> MeanStd:
    """Mean and population standard deviation (``n`` in the denominator) of ``values``."""
    data = [float(v) for v in values]
    for value in data:
        if math.isnan(value):
            raise ReductionLabError("mean_std: a value is NaN")
    if not data:
        return MeanStd(math.nan, math.nan, 0)
    return MeanStd(statistics.fmean(data), statistics.pstdev(data), len(data))


def conditions(state: WorldState) -> frozenset[Condition]:
    """The set D of a state: its object states ``(node, STATE)`` and relations
    ``(from, TYPE, to)``, both as they are in the graph (BETWEEN is left out by
    :meth:`WorldState.from_graph`, being static)."""
    return frozenset(state.states) | frozenset(state.relations)


ConditionSource = WorldState | SceneGraph | Mapping[str, Any] | Collection[Condition]


def as_conditions(value: ConditionSource) -> frozenset[Condition]:
    """D from a :class:`WorldState`, a scene graph (the view or VirtualHome's JSON) or a
    set of conditions."""
    if isinstance(value, WorldState):
        return conditions(value)
    if isinstance(value, SceneGraph):
        return conditions(WorldState.from_graph(value))
    if isinstance(value, Mapping):
        if "nodes" not in value or "edges" not in value:
            raise ReductionLabError("a graph needs 'nodes' and 'edges'")
        return conditions(WorldState.from_graph(value))
    return frozenset(value)


def goal_conditions(
    initial: Collection[Condition], goal: Collection[Condition]
) -> frozenset[Condition]:
    """``D_goal - D_initial``: what the task changes."""
    return frozenset(goal) - frozenset(initial)


def gcr(initial: ConditionSource, achieved: ConditionSource, goal: ConditionSource) -> float:
    """The goal condition recall of one instance (the paper's formula, verbatim).

    ``achieved`` is D_method, the states and relations after the method's plan ran.
    When the goal changes nothing (``D_goal - D_initial`` empty) the formula is 0/0;
    every goal condition is then trivially met and GCR is 1.
    """
    d_initial = as_conditions(initial)
    wanted = goal_conditions(d_initial, as_conditions(goal))
    if not wanted:
        return 1.0
    reached = as_conditions(achieved) - d_initial
    return 1.0 - len(wanted - reached) / len(wanted)


def solvability_rate(statuses: Iterable[str]) -> float:
    """``R_sol``: the share of instances whose status is ``solved``."""
    data = list(statuses)
    if not data:
        return math.nan
    return sum(1 for s in data if s == Status.SOLVED) / len(data)


def executed_fraction(plan_length: int, failed_line: int | None, executable: bool) -> float:
    """The portion of a plan τ_f that the simulator executed.

    ``failed_line`` is the 0-based line the simulator rejected (``None`` when it does
    not say); an executable plan scores 1, an empty or missing plan 0, and a rejected
    plan without a known line 0.
    """
    if plan_length < 0:
        raise ReductionLabError(f"plan length {plan_length} is negative")
    if plan_length == 0:
        return 0.0
    if executable:
        return 1.0
    if failed_line is None:
        return 0.0
    if not 0 <= failed_line < plan_length:
        raise ReductionLabError(
            f"failed line {failed_line} is outside a plan of {plan_length} lines"
        )
    return failed_line / plan_length


def executable_rate(executable: Iterable[bool]) -> float:
    """The strict ``R_exec``: the share of instances whose whole plan executes."""
    data = list(executable)
    if not data:
        return math.nan
    return sum(1 for e in data if e) / len(data)


@dataclass(frozen=True)
class LengthStats:
    """``L_τf`` as the paper prints it: (average / median / maximum)."""

    mean: float
    median: float
    max: int
    n: int

    def format(self) -> str:
        if self.n == 0:
            return "n/a"
        median = f"{self.median:g}"
        return f"({self.mean:.2f}/{median}/{self.max})"

    def to_json(self) -> dict[str, Any]:
        return {"mean": self.mean, "median": self.median, "max": self.max, "n": self.n}


def length_stats(lengths: Iterable[int]) -> LengthStats:
    """Average, median and maximum of the final plans' lengths."""
    data = [int(n) for n in lengths]
    if any(n < 0 for n in data):
        raise ReductionLabError("a plan length is negative")
    if not data:
        return LengthStats(math.nan, math.nan, 0, 0)
    return LengthStats(statistics.fmean(data), statistics.median(data), max(data), len(data))


@dataclass(frozen=True)
class TimeSummary:
    """``T_ASP`` over instances: mean, median and maximum in seconds.

    Instances that hit the budget are counted with the budget (``timeouts`` of them),
    so that the mean is then a lower bound (``lower_bound``), the paper's ``>2h``.
    """

    mean: float
    median: float
    max: float
    n: int
    timeouts: int

    @property
    def lower_bound(self) -> bool:
        return self.timeouts > 0

    def format(self) -> str:
        if self.n == 0:
            return "n/a"
        text = f"{self.mean:.2f}s"
        return f">{text}" if self.lower_bound else text

    def to_json(self) -> dict[str, Any]:
        return {
            "mean": self.mean,
            "median": self.median,
            "max": self.max,
            "n": self.n,
            "timeouts": self.timeouts,
        }


def time_summary(
    times: Sequence[float], statuses: Sequence[str] | None = None, budget: float | None = None
) -> TimeSummary:
    """Summarise ``T_ASP`` (seconds); a ``timeout`` status counts as the budget."""
    if statuses is not None and len(statuses) != len(times):
        raise ReductionLabError("time_summary: times and statuses differ in length")
    values, timeouts = [], 0
    for index, time in enumerate(times):
        if time < 0 or math.isnan(time):
            raise ReductionLabError(f"T_ASP {time} is not a time")
        if statuses is not None and statuses[index] == Status.TIMEOUT:
            timeouts += 1
            time = max(time, budget) if budget is not None else time
        values.append(float(time))
    if not values:
        return TimeSummary(math.nan, math.nan, math.nan, 0, 0)
    return TimeSummary(
        statistics.fmean(values), statistics.median(values), max(values), len(values), timeouts
    )


@dataclass(frozen=True)
class Bounded:
    """A statistic of values some of which are only lower bounds (a run cut by its
    timeout), with whether the statistic itself is then only a lower bound."""

    value: float
    lower_bound: bool

    def format(self, digits: int = 2) -> str:
        text = f"{self.value:.{digits}f}"
        return f"≥ {text}" if self.lower_bound else text


def bounded_statistic(
    values: Sequence[float],
    censored: Sequence[bool],
    statistic: Callable[[Sequence[float]], float],
) -> Bounded:
    """``statistic`` of ``values``, where a ``censored`` value is a lower bound of the true one.

    For a statistic that does not decrease when a value grows (a mean, a median, any
    quantile), the true statistic lies between its value on ``values`` and its value
    with every censored value made infinite. When the two agree (the censored values
    lie beyond the quantile asked for) the statistic is exact; otherwise it is only a
    lower bound.

    >>> bounded_statistic([1.0, 2.0, 60.0], [False, False, True], statistics.median)
    Bounded(value=2.0, lower_bound=False)
    >>> bounded_statistic([1.0, 2.0, 60.0], [False, False, True], statistics.fmean)
    Bounded(value=21.0, lower_bound=True)
    """
    if len(values) != len(censored):
        raise ReductionLabError("bounded_statistic: values and censored differ in length")
    value = statistic(values)
    widened = [math.inf if cut else v for v, cut in zip(values, censored, strict=True)]
    return Bounded(value, statistic(widened) != value)


def relative_change(full: float, ablated: float) -> float:
    """The paper's Δ for times: ``(full - ablated) / ablated`` (e.g. -87.1%)."""
    if ablated == 0:
        return math.nan
    return (full - ablated) / ablated


class Bound(StrEnum):
    """What is known of a statistic: its value, or only a side of it (a timeout cut the
    runs it is made of), or nothing (two bounds combined the wrong way round)."""

    EXACT = ""
    LOWER = "≥ "
    UPPER = "≤ "
    UNKNOWN = "n/a (bounds)"

    def flipped(self) -> Bound:
        return {Bound.LOWER: Bound.UPPER, Bound.UPPER: Bound.LOWER}.get(self, self)


@dataclass(frozen=True)
class Estimate:
    """A statistic with what is known of it (:class:`Bound`)."""

    value: float
    bound: Bound = Bound.EXACT

    def format(
        self, digits: int = 2, unit: str = "", percent: bool = False, signed: bool = False
    ) -> str:
        """The value (times 100 and with ``%`` when ``percent``, unless ``unit`` names
        another), after its bound; ``signed`` prints a ``+``."""
        if self.bound is Bound.UNKNOWN:
            return Bound.UNKNOWN.value
        if math.isnan(self.value):
            return "n/a"
        value = 100 * self.value if percent else self.value
        sign = "+" if signed else ""
        unit = unit or ("%" if percent else "")
        return f"{self.bound.value}{value:{sign}.{digits}f}{unit}"


def _combined(increasing: Bound, decreasing: Bound) -> Bound:
    """The bound of ``f(a, b)`` that grows with ``a`` (bound ``increasing``) and shrinks
    with ``b`` (bound ``decreasing``)."""
    sides = {increasing, decreasing.flipped()} - {Bound.EXACT}
    return sides.pop() if len(sides) == 1 else Bound.EXACT if not sides else Bound.UNKNOWN


def bounded_difference(a: Estimate, b: Estimate) -> Estimate:
    """``a - b``, a bound when one side is; ``n/a (bounds)`` when both bound it apart.

    >>> bounded_difference(Estimate(0.8, Bound.LOWER), Estimate(1.0)).format(1, "pp", True, True)
    '≥ -20.0pp'
    >>> bounded_difference(Estimate(0.8, Bound.LOWER), Estimate(0.5, Bound.LOWER)).format()
    'n/a (bounds)'
    """
    return Estimate(a.value - b.value, _combined(a.bound, b.bound))


def bounded_relative_change(full: Estimate, ablated: Estimate) -> Estimate:
    """The paper's Δ for times, ``(full - ablated) / ablated``, of two estimates: with one
    a lower bound it is a bound itself; with both it is unknown."""
    return Estimate(
        relative_change(full.value, ablated.value), _combined(full.bound, ablated.bound)
    )


@dataclass(frozen=True)
class Rate:
    """A share of ``n`` instances (0/1 outcomes, or values in [0, 1] for the per-instance
    R_exec) with its 95% Wilson interval (:func:`reduction_lab.statistics.wilson_bounds`)."""

    total: float
    n: int
    low: float
    high: float

    @property
    def value(self) -> float:
        return self.total / self.n if self.n else math.nan

    def format(self, bound: Bound = Bound.EXACT) -> str:
        if self.n == 0:
            return "n/a"
        interval = f"[{100 * self.low:.1f}, {100 * self.high:.1f}]"
        return f"{bound.value}{100 * self.value:.1f}% {interval}"


def rate(values: Iterable[float | bool]) -> Rate:
    """The mean of 0/1 outcomes (or of values in [0, 1]) with its Wilson interval."""
    data = [float(v) for v in values]
    if any(not 0.0 <= v <= 1.0 for v in data):
        raise ReductionLabError("rate: a value is outside [0, 1]")
    total = math.fsum(data)
    low, high = wilson_bounds(min(total, len(data)), len(data))
    return Rate(total, len(data), low, high)
