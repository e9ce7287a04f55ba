"""The paper's metrics (Section "Evaluation"): GCR's formula, rates, T_ASP and L_τf."""

from __future__ import annotations

import math
import statistics

import pytest
from hypothesis import given
from hypothesis import strategies as st

from reduction_lab.errors import ReductionLabError
from reduction_lab.evaluation import metrics
from reduction_lab.virtualhome.world_model import WorldState


def _graph(states: dict[int, list[str]], edges: list[tuple[int, str, int]]) -> dict:
    nodes = [{"id": n, "class_name": f"c{n}", "states": s} for n, s in states.items()]
    return {
        "nodes": nodes,
        "edges": [{"from_id": a, "relation_type": r, "to_id": b} for a, r, b in edges],
    }


def test_gcr_counts_goal_conditions_that_the_method_reached() -> None:
    initial = _graph({1: [], 2: ["CLOSED"], 3: ["OFF"]}, [(2, "INSIDE", 3), (1, "ON", 3)])
    # The task: open 2 (CLOSED -> OPEN), switch 3 on, put 1 inside 2.
    goal = _graph({1: [], 2: ["OPEN"], 3: ["ON"]}, [(2, "INSIDE", 3), (1, "INSIDE", 2)])
    # The method opened 2 and put 1 inside it, but left 3 off.
    achieved = _graph({1: [], 2: ["OPEN"], 3: ["OFF"]}, [(2, "INSIDE", 3), (1, "INSIDE", 2)])
    # D_goal - D_initial = {(2,OPEN), (3,ON), (1,INSIDE,2)}: 2 of 3 reached.
    assert metrics.gcr(initial, achieved, goal) == pytest.approx(2 / 3)
    assert metrics.gcr(initial, goal, goal) == 1.0
    assert metrics.gcr(initial, initial, goal) == 0.0


def test_gcr_ignores_conditions_that_held_initially_and_extra_changes() -> None:
    initial = {("a", "OPEN"), ("b", "OFF")}
    goal = {("a", "OPEN"), ("b", "ON")}
    # Keeping (a, OPEN) earns nothing; extra changes (c, DIRTY) cost nothing.
    assert metrics.gcr(initial, {("a", "OPEN"), ("c", "DIRTY")}, goal) == 0.0
    assert metrics.gcr(initial, {("b", "ON"), ("c", "DIRTY")}, goal) == 1.0


def test_gcr_of_a_goal_that_changes_nothing_is_one() -> None:
    state = {(1, "OPEN")}
    assert metrics.gcr(state, set(), state) == 1.0


def test_gcr_accepts_world_states_and_rejects_non_graphs() -> None:
    initial = WorldState(frozenset({(1, "OFF")}), frozenset())
    goal = WorldState(frozenset({(1, "ON")}), frozenset({(1, "CLOSE", 2)}))
    achieved = WorldState(frozenset({(1, "ON")}), frozenset())
    assert metrics.gcr(initial, achieved, goal) == 0.5
    with pytest.raises(ReductionLabError, match="nodes"):
        metrics.gcr({"nodes": []}, achieved, goal)


conditions = st.frozensets(st.integers(0, 12), max_size=10)


@given(conditions, conditions, conditions)
def test_gcr_is_the_formula(initial: frozenset, achieved: frozenset, goal: frozenset) -> None:
    value = metrics.gcr(initial, achieved, goal)
    assert 0.0 <= value <= 1.0
    wanted = goal - initial
    if not wanted:  # 0/0: a goal that changes nothing is met
        assert value == 1.0
        return
    expected = 1 - len(wanted - (achieved - initial)) / len(wanted)
    assert value == pytest.approx(expected)
    # Reaching more of the goal never lowers GCR.
    assert metrics.gcr(initial, achieved | goal, goal) == 1.0
    assert metrics.gcr(initial, achieved | {min(wanted)}, goal) >= value


@given(st.lists(st.floats(0, 1), min_size=1, max_size=30))
def test_mean_std_is_the_population_statistics(values: list[float]) -> None:
    result = metrics.mean_std(values)
    assert result.n == len(values)
    assert result.mean == pytest.approx(statistics.fmean(values))
    assert result.std == pytest.approx(statistics.pstdev(values))


def test_mean_std_formats_as_the_paper_and_handles_empty() -> None:
    assert metrics.mean_std([0.8, 1.0]).percent() == "90.00 ± 10.00%"
    empty = metrics.mean_std([])
    assert empty.n == 0 and math.isnan(empty.mean) and empty.percent() == "n/a"
    with pytest.raises(ReductionLabError):
        metrics.mean_std([math.nan])


def test_rates() -> None:
    assert metrics.solvability_rate(["solved", "timeout", "unsolvable", "solved"]) == 0.5
    assert math.isnan(metrics.solvability_rate([]))
    assert metrics.executable_rate([True, False, False, False]) == 0.25


def test_executed_fraction() -> None:
    assert metrics.executed_fraction(10, None, True) == 1.0
    assert metrics.executed_fraction(10, 3, False) == 0.3  # lines 0-2 executed
    assert metrics.executed_fraction(10, 0, False) == 0.0
    assert metrics.executed_fraction(0, None, False) == 0.0
    with pytest.raises(ReductionLabError, match="outside"):
        metrics.executed_fraction(4, 4, False)


def test_length_stats_as_the_paper_prints_them() -> None:
    stats = metrics.length_stats([4, 6, 13, 5, 6])
    assert (stats.mean, stats.median, stats.max) == (6.8, 6, 13)
    assert stats.format() == "(6.80/6/13)"
    assert metrics.length_stats([]).format() == "n/a"


def test_time_summary_counts_timeouts_at_the_budget_as_a_lower_bound() -> None:
    summary = metrics.time_summary([1.0, 3.0, 10.0], ["solved", "solved", "timeout"], budget=60.0)
    assert summary.timeouts == 1 and summary.lower_bound
    assert summary.mean == pytest.approx(64 / 3) and summary.max == 60.0
    assert summary.format().startswith(">")
    plain = metrics.time_summary([2.0, 4.0])
    assert plain.format() == "3.00s" and not plain.lower_bound
    with pytest.raises(ReductionLabError):
        metrics.time_summary([1.0], ["solved", "solved"])


def test_a_statistic_of_timed_out_runs_is_a_lower_bound_only_when_they_reach_it() -> None:
    times, cut = [0.1, 0.2, 0.3, 60.0, 60.0], [False, False, False, True, True]
    median = metrics.bounded_statistic(times, cut, statistics.median)
    assert median == metrics.Bounded(0.3, lower_bound=False)  # the timeouts lie above it
    assert median.format() == "0.30"
    mean = metrics.bounded_statistic(times, cut, statistics.fmean)
    assert mean.lower_bound and mean.format() == "≥ 24.12"
    # Most runs cut: the median is one of them, so it is only a lower bound.
    mostly = [False, True, True, True, True]
    mostly_cut = metrics.bounded_statistic(times, mostly, statistics.median)
    assert mostly_cut.lower_bound and mostly_cut.format(1) == "≥ 0.3"
    with pytest.raises(ReductionLabError):
        metrics.bounded_statistic([1.0], [True, False], statistics.median)


@given(
    st.lists(
        st.tuples(st.floats(0, 100), st.booleans(), st.floats(0, 1000)), min_size=1, max_size=12
    ),
    st.sampled_from([statistics.median, statistics.fmean, statistics.median_high]),
)
def test_an_exact_bounded_statistic_does_not_move_when_the_cut_runs_take_longer(
    rows: list[tuple[float, bool, float]], statistic
) -> None:
    values = [v for v, _cut, _extra in rows]
    cut = [c for _v, c, _extra in rows]
    truth = [v + extra if c else v for v, c, extra in rows]  # what the runs would have taken
    result = metrics.bounded_statistic(values, cut, statistic)
    assert result.value <= statistic(truth) + 1e-9 * (1 + abs(statistic(truth)))
    if result.lower_bound:  # only a cut run can make the statistic a bound
        assert any(cut)
    else:
        assert statistic(truth) == pytest.approx(result.value)


def test_relative_change_is_the_papers_delta() -> None:
    # Table 2, Clingo, Llama-3.1: 32.06s (-S) -> 4.16s (Full) is -87.0%.
    assert metrics.relative_change(4.16, 32.06) == pytest.approx(-0.8702, abs=1e-4)
    assert math.isnan(metrics.relative_change(1.0, 0.0))
