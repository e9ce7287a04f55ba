"""Soft skeletons: items no plan satisfies are dropped and listed, the rest keep their
order, the goal condition stays required, and --strict-skeleton is the paper's planner."""

from __future__ import annotations

import json

import clingo

from reduction_lab.evaluation.rows import EvalRow
from reduction_lab.planning import certify, goal, incremental
from reduction_lab.planning import examples as home
from reduction_lab.planning import planner as pipeline
from reduction_lab.planning.result import PlanResult
from reduction_lab.planning.status import Ended, Status
from reduction_lab.planning.variants import FULL
from reduction_lab.skeletons.encoding import encode
from reduction_lab.skeletons.language import Skeleton, Spec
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
        timeout=30,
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
