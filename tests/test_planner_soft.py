"""Soft skeletons: items no plan satisfies are dropped and listed, the rest keep their
order, the goal condition stays required, and --strict-skeleton is the paper's planner."""

from __future__ import annotations

import itertools
import json
import time
from collections.abc import Iterable

import clingo
from hypothesis import example, given, settings
from hypothesis import strategies as st

from reduction_lab.evaluation.rows import EvalRow
from reduction_lab.planning import bounded, certify, goal, incremental, soft
from reduction_lab.planning import examples as home
from reduction_lab.planning import planner as pipeline
from reduction_lab.planning.program import build_control, plan_lines
from reduction_lab.planning.result import PlanResult, Progress
from reduction_lab.planning.status import Ended, Status
from reduction_lab.planning.variants import FULL, NO_SKELETON
from reduction_lab.skeletons.encoding import encode, encode_soft
from reduction_lab.skeletons.language import Formula, Part, Skeleton, Spec
from reduction_lab.skeletons.parsing import parse_skeleton
from reduction_lab.virtualhome import world_model
from reduction_lab.virtualhome.environment import offline
from reduction_lab.virtualhome.scripts import parse_script

OFFLINE = offline()


def _plan(text: str, *, strict: bool = False, tmax: int = 40) -> PlanResult:
    return pipeline.plan_instance(
        home.home_instance(),
        parse_skeleton(text),
        environment=OFFLINE,
        tmax=tmax,
        timeout=120,  # a budget, not a bound: under load the optimisation needs time
        strict_skeleton=strict,
    )


def _certified(result: PlanResult, skeleton: Skeleton) -> bool:
    lines = parse_script("\n".join(result.plan))
    facts = world_model.graph_facts(home.home_instance().initial)
    return certify.full_program(facts, lines, encode(skeleton)).passed


def test_an_impossible_item_is_dropped_and_listed() -> None:
    # a lamp (node 7) cannot be opened: the precheck rules item 2 out
    result = _plan("switchon(7); open(7)")
    assert result.status == Status.SOLVED and result.ended == Ended.PLAN
    assert len(result.dropped) == 1
    assert result.dropped[0].startswith("skeleton item 2 open(7): [OPEN] is never applicable")
    assert "[SWITCHON] <lamp> (7)" in result.plan
    assert result.certified_full_program is True
    # the goal condition is still required: the home's task is done by the plan
    condition = goal.goal_condition(home.home_instance())
    kept = Skeleton((*parse_skeleton("switchon(7)").flat(), Spec(condition.formula())))
    assert _certified(result, kept)
    # strict: the paper's planner, unsolvable at once
    strict = _plan("switchon(7); open(7)", strict=True)
    assert strict.status == Status.UNSOLVABLE and strict.ended == Ended.PRECHECK
    assert strict.dropped == () and strict.plan == ()


def test_an_item_the_search_rules_out_is_dropped_with_why() -> None:
    # no action opens the lamp: the precheck cannot tell, the search finds no plan with it
    text = "switchon(7); {state(7,open)}; grab(10)"
    result = _plan(text, tmax=10)
    assert result.status == Status.SOLVED
    assert [d.split(":")[0] for d in result.dropped] == ["skeleton item 2 {state(7,open)}"]
    assert "no plan with it up to T_max = 10" in result.dropped[0]
    # the kept items in their order: switchon(7) before grab(10)
    plan = list(result.plan)
    assert plan.index("[SWITCHON] <lamp> (7)") < plan.index("[GRAB] <pillow> (10)")
    assert result.certified_full_program is True
    assert _plan(text, tmax=10, strict=True).status == Status.UNSOLVABLE


def test_a_satisfiable_skeleton_keeps_every_item_and_the_strict_plan() -> None:
    text = "grab(4); grab(9); grab(10)"
    soft, strict = _plan(text), _plan(text, strict=True)
    assert soft.status == strict.status == Status.SOLVED
    assert soft.dropped == () and soft.plan == strict.plan


def test_the_kept_items_keep_their_order() -> None:
    # grab(999) is gone; switchon(7) must come before putin(4,5), as written
    result = _plan("switchon(7); grab(999); putin(4,5)")
    assert [d.split(":")[0] for d in result.dropped] == ["skeleton item 2 grab(999)"]
    plan = list(result.plan)
    assert plan.index("[SWITCHON] <lamp> (7)") < plan.index("[PUTIN] <cup> (4) <fridge> (5)")
    assert result.certified_full_program is True


def test_dropped_items_in_json_and_rows() -> None:
    result = _plan("grab(999); switchon(7)")
    record = result.to_json()
    assert record["dropped"] == ["skeleton item 1 grab(999): node id 999 is not in the scene"]
    assert PlanResult.from_json(json.loads(json.dumps(record))).dropped == result.dropped
    del record["dropped"]  # a record written before the field existed
    assert PlanResult.from_json(record).dropped == ()
    row = EvalRow("i", FULL, Status.SOLVED, dropped=result.dropped)
    assert EvalRow.from_json(row.to_json()) == row
    old = EvalRow("i", FULL, Status.SOLVED).to_json()
    assert "dropped" not in old and EvalRow.from_json(old).dropped is None


def test_the_optimisation_keeps_the_most_items_over_all_horizons() -> None:
    # two items, a(1) and b(2), but only one action per step and each needs two steps
    # after the other: keeping both needs length 3, keeping one needs length 1
    program = (
        "#program base. #show occurs/2. act(a). act(b). { keep(1..2) }. "
        "#maximize { 1,I : keep(I) }. #show keep/1. ready(0,0).\n"
        "ready(1,0) :- ready(0,0), not keep(1). ready(2,0) :- ready(1,0), not keep(2).\n"
        "#program step(t). 1 { occurs(A,t) : act(A) } 1. ready(0,t).\n"
        "g(1,t) :- ready(0,t-1), occurs(a,t), keep(1). ready(1,t) :- g(1,t).\n"
        "ready(1,t) :- ready(1,t-1). ready(1,t) :- ready(0,t), not keep(1).\n"
        "g(2,t) :- ready(1,t-2), t > 1, occurs(b,t), keep(2). ready(2,t) :- g(2,t).\n"
        "ready(2,t) :- ready(1,t), not keep(2).\n"
        "#program check(t). #external query(t). :- query(t), not ready(2,t).\n"
    )
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], program)
    outcome = incremental.solve_optimal(ctl, items=2, t_max=4, timeout=10)
    assert outcome.status == Status.SOLVED and outcome.kept == frozenset({1, 2})
    assert outcome.optimal and outcome.horizon == 3
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], program)
    short = incremental.solve_optimal(ctl, items=2, t_max=2, timeout=10)
    assert short.optimal and len(short.kept or ()) == 1
    assert short.horizon == 1  # the shortest plan keeping one item, not a longer one


def test_plan_shows_the_dropped_items_and_strict_is_the_old_result(
    run_cli,  # type: ignore[no-untyped-def]
    tmp_path,
) -> None:
    from reduction_lab.virtualhome import instances

    path = str(tmp_path / "home.jsonl")
    instances.write_jsonl([home.home_instance()], path)
    where = ("plan", "--instance", "builtin/home", "--instances", path)
    text = run_cli(*where, "--skeleton", "switchon(7); open(7)")
    assert text.exit_code == 0, text.stderr
    assert "dropped skeleton items (1):\n  skeleton item 2 open(7): [OPEN]" in text.stdout
    strict = run_cli(*where, "--skeleton", "switchon(7); open(7)", "--strict-skeleton")
    assert strict.exit_code == 1 and "ended: precheck" in strict.stdout
    assert "dropped" not in strict.stdout
    record = json.loads(run_cli(*where, "--skeleton", "grab(999)", "--format", "json").stdout)
    assert record["status"] == "solved" and record["dropped"] == [
        "skeleton item 1 grab(999): node id 999 is not in the scene"
    ]


# Items of the built-in home for the soft search's ladder: some cannot be kept at all
# (nothing opens the lamp), some exclude each other within a short T_max (two hands, the
# lamp switched off must be switched on again for the goal).
HOME_ITEMS = (
    "grab(9)",
    "grab(10)",
    "switchoff(7)",
    "{state(7,open)}",
    "close(5)",
    "grab(4)",
    "putin(10,5)",
)


def _soft_outcome(parts: tuple[Part, ...], tmax: int) -> incremental.Outcome:
    facts = world_model.graph_facts(home.home_instance().initial)
    encoding = encode_soft(parts, _home_goal())
    ctl = build_control(facts.text, encoding, Skeleton(parts))
    return incremental.solve_optimal(ctl, items=len(parts), t_max=tmax, timeout=120)


def _home_goal() -> Formula:
    return goal.goal_condition(home.home_instance()).formula()


def _kept(parts: tuple[Part, ...], kept: Iterable[int]) -> Skeleton:
    return Skeleton((*(parts[i - 1] for i in sorted(kept)), Spec(_home_goal())))


def _shortest(parts: tuple[Part, ...], kept: Iterable[int], tmax: int) -> int | None:
    """The length of the shortest plan satisfying the kept items, then the goal (the
    strict search, with the same action candidates as the soft one)."""
    facts = world_model.graph_facts(home.home_instance().initial)
    encoding = encode(_kept(parts, kept))
    ctl = build_control(facts.text, encoding, Skeleton(parts))
    outcome = incremental.solve(ctl, t_min=encoding.actions, t_max=tmax, timeout=120)
    assert outcome.status != Status.TIMEOUT
    return outcome.horizon if outcome.status == Status.SOLVED else None


@settings(max_examples=2)
@example(items=["switchon(7)", "{state(7,open)}", "grab(10)"], tmax=9)
@example(items=["{state(7,open)}"], tmax=9)  # nothing can be kept: the -S plan
@example(items=["grab(9)", "grab(10)", "switchoff(7)"], tmax=8)
@given(
    items=st.lists(st.sampled_from(HOME_ITEMS), min_size=1, max_size=3, unique=True),
    tmax=st.integers(min_value=7, max_value=8),
)
def test_the_soft_search_keeps_what_the_best_subsequence_keeps(items: list[str], tmax: int) -> None:
    # the ladder: the soft search returns as many items as the best subsequence the
    # strict search solves (whole skeleton, fewer items, down to the goal alone, -S),
    # and the shortest plan among those keeping that many
    parts = tuple(parse_skeleton("; ".join(items)).flat())
    lengths = {
        kept: _shortest(parts, kept, tmax)
        for size in range(len(parts) + 1)
        for kept in itertools.combinations(range(1, len(parts) + 1), size)
    }
    solvable = {kept: n for kept, n in lengths.items() if n is not None}
    outcome = _soft_outcome(parts, tmax)
    if not solvable:
        assert outcome.status == Status.UNSOLVABLE
        return
    most = max(len(kept) for kept in solvable)
    assert outcome.status == Status.SOLVED and outcome.optimal
    assert outcome.kept is not None and len(outcome.kept) == most
    assert outcome.horizon == min(n for kept, n in solvable.items() if len(kept) == most)
    # the plan satisfies the kept items in their order and then the goal
    facts = world_model.graph_facts(home.home_instance().initial)
    lines = plan_lines(outcome.actions, home.home_instance().initial)
    assert certify.full_program(facts, lines, encode(_kept(parts, outcome.kept))).passed


def test_with_nothing_kept_the_soft_search_finds_the_goal_only_plan() -> None:
    # no item can be kept: the answer is -S's shortest plan for the goal alone
    parts = tuple(parse_skeleton("{state(7,open)}; {state(5,on)}").flat())
    outcome = _soft_outcome(parts, 9)
    assert outcome.status == Status.SOLVED and outcome.kept == frozenset()
    assert outcome.optimal and outcome.horizon == _shortest(parts, (), 9)


def test_the_run_never_returns_less_than_the_goal_only_search() -> None:
    # neither item can be kept (nothing opens the lamp; the fridge has no on state):
    # the soft run returns -S's plan, every item dropped, the bound printed as such
    result = _plan("{state(7,open)}; {state(5,on)}", tmax=9)
    goal_only = pipeline.plan_instance(
        home.home_instance(), None, variant=NO_SKELETON, environment=OFFLINE, tmax=9, timeout=120
    )
    assert goal_only.status == result.status == Status.SOLVED
    assert result.length == goal_only.length and result.certified_full_program is True
    assert [d.split(":")[0] for d in result.dropped] == [
        "skeleton item 1 {state(7,open)}",
        "skeleton item 2 {state(5,on)}",
    ]
    assert any("kept ≥ 0 of 2 items" in note or "kept 0 of 2" in note for note in result.notes)


def test_a_run_killed_while_keeping_more_items_returns_the_goal_only_plan() -> None:
    # the precheck rules item 2 out, so the goal-only plan is found first; every report
    # of the optimisation after it carries that plan, and a kill returns it
    reports: list[Progress] = []
    result = soft.search(
        home.home_instance(),
        parse_skeleton("switchon(7); open(7)"),
        FULL,
        tmax=40,
        deadline=time.perf_counter() + 120,
        certify=True,
        all_actions=False,
        environment=OFFLINE,
        report=reports.append,
    )
    assert result.status == Status.SOLVED
    holding = [report for report in reports if report.standing is not None]
    assert holding, "the optimisation ran without the goal-only plan in its reports"
    held = holding[-1].standing
    assert held is not None and held.status == Status.SOLVED
    assert held.dropped and held.dropped[-1].startswith("skeleton item 2 open(7)")
    assert "stopped at the deadline while looking for plans keeping more items" in held.notes
    killed = bounded.Killed(elapsed=10.0, last=holding[-1], since_last=0.5)
    stopped = pipeline._stopped(home.home_instance(), FULL, 10.0, killed, 10.2)
    assert stopped.status == Status.SOLVED and stopped.plan == held.plan
    assert stopped.t_wall == 10.2
    assert stopped.t_ground + stopped.t_solve >= holding[-1].t_ground + holding[-1].t_solve
