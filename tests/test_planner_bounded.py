"""The hard deadline: a task in a forked child, killed when its time is up."""

from __future__ import annotations

import multiprocessing
import os
import re
import signal
import threading
import time

import pytest

from reduction_lab.errors import ReductionLabError
from reduction_lab.planning import bounded, incremental
from reduction_lab.planning import examples as home
from reduction_lab.planning import planner as pipeline
from reduction_lab.planning.status import Ended, Status, Work
from reduction_lab.skeletons.parsing import parse_skeleton
from reduction_lab.virtualhome import environment

OFFLINE = environment.offline()

needs_fork = pytest.mark.skipif(
    not bounded.isolation_available(), reason="no fork start method here"
)


def _sleeper(report: bounded.Report) -> str:
    report("about to sleep")
    time.sleep(60)  # stands for a clingo grounding step, which cannot be interrupted
    return "woke up"


@needs_fork
def test_a_task_past_its_deadline_is_killed_and_its_last_report_kept() -> None:
    began = time.perf_counter()
    run = bounded.run_bounded(_sleeper, 0.5)
    elapsed = time.perf_counter() - began
    assert isinstance(run, bounded.Killed)
    assert run.last == "about to sleep"
    assert 0.5 <= elapsed < 0.5 + bounded.KILL_GRACE + 0.5
    assert run.since_last <= run.elapsed


@needs_fork
def test_a_result_an_input_error_and_a_bug_come_back() -> None:
    def done(report: bounded.Report) -> tuple[str, int]:
        report(1)
        return ("done", 42)

    finished = bounded.run_bounded(done, 10)
    assert isinstance(finished, bounded.Finished) and finished.isolated
    assert finished.value == ("done", 42)

    def bad_input(report: bounded.Report) -> None:
        raise ReductionLabError("--skeleton: no such thing")

    with pytest.raises(ReductionLabError, match="--skeleton: no such thing"):
        bounded.run_bounded(bad_input, 10)

    def bug(report: bounded.Report) -> None:
        raise KeyError("oops")

    with pytest.raises(RuntimeError, match="KeyError"):
        bounded.run_bounded(bug, 10)


def test_in_process_when_isolation_is_off() -> None:
    finished = bounded.run_bounded(lambda report: "here", 10, isolate=False)
    assert isinstance(finished, bounded.Finished) and not finished.isolated


def test_no_widening_after_the_deadline(monkeypatch: pytest.MonkeyPatch) -> None:
    # a level-0 search that finds nothing and ends after the deadline: no level 1
    real = incremental.solve

    def slow_unsolvable(ctl, **options):  # type: ignore[no-untyped-def]
        outcome = real(ctl, **options)
        time.sleep(options["timeout"] + 0.05)
        return incremental.Outcome(Status.UNSOLVABLE, (), 1, outcome.t_ground, 0.0, 0)

    monkeypatch.setattr(incremental, "solve", slow_unsolvable)
    result = pipeline.plan_instance(
        home.home_instance(),
        parse_skeleton("switchon(7)"),
        environment=OFFLINE,
        timeout=1.0,
        isolate=False,
        strict_skeleton=True,
    )
    assert result.status == Status.TIMEOUT and result.ended == Ended.DEADLINE
    assert re.match(r"deadline reached before widening to level \d \(\d+ objects\)", result.reason)
    assert result.widenings == 1


@needs_fork
def test_the_planner_reports_where_it_was_stopped(monkeypatch: pytest.MonkeyPatch) -> None:
    # grounding that never ends (the fork inherits the patched module)
    def endless(ctl, **options):  # type: ignore[no-untyped-def]
        options["on_phase"](incremental.Phase(Work.GROUND, 2, "step(2)", 0.0, 0.0, 0))
        time.sleep(60)

    monkeypatch.setattr(incremental, "solve", endless)
    began = time.perf_counter()
    result = pipeline.plan_instance(
        home.home_instance(), parse_skeleton("switchon(7)"), environment=OFFLINE, timeout=1
    )
    assert time.perf_counter() - began < 1 + pipeline.TIMEOUT_SLACK
    assert result.status == Status.TIMEOUT and result.ended == Ended.DEADLINE
    assert result.reason.startswith("stopped at the deadline (1 s) while grounding step(2) over")
    # the time since the last report is counted as grounding (what it was doing)
    assert 0.5 < result.t_ground == result.t_asp <= result.t_wall
    assert result.t_wall < 1 + pipeline.TIMEOUT_SLACK


@needs_fork
def test_ctrl_c_in_the_parent_stops_the_child() -> None:
    def interrupt() -> None:
        time.sleep(0.5)
        os.kill(os.getpid(), signal.SIGINT)

    threading.Thread(target=interrupt, daemon=True).start()
    began = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        bounded.run_bounded(_sleeper, 30)
    assert time.perf_counter() - began < 5
    assert not multiprocessing.active_children()  # killed and reaped
