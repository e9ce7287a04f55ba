"""The planner on built-in examples: the paper's wash Listing, the built-in home under
the four variants, D*, widening, certificates and timeouts. No data is needed, but for
the simulator's certificate (skipped without ../shared/virtualhome)."""

from __future__ import annotations

import itertools
import time

import clingo
import pytest
from conftest import virtualhome_simulator_or_skip

from reduction_lab.errors import ReductionLabError
from reduction_lab.planning import certify, goal, incremental, precheck, reducer
from reduction_lab.planning import examples as home
from reduction_lab.planning import planner as pipeline
from reduction_lab.planning.goal import ground_truth_skeleton
from reduction_lab.planning.result import PlanResult
from reduction_lab.planning.status import Ended, Status
from reduction_lab.planning.variants import NO_SGR, PLANNER_VARIANTS, Variant
from reduction_lab.skeletons.encoding import encode
from reduction_lab.skeletons.language import Act, holds
from reduction_lab.skeletons.parsing import parse_skeleton
from reduction_lab.virtualhome import environment, world_model
from reduction_lab.virtualhome.instances import Instance
from reduction_lab.virtualhome.scene import graph_edges, graph_node
from reduction_lab.virtualhome.scripts import parse_script

OFFLINE = environment.offline()


def test_the_papers_listing_and_our_encoding_give_the_papers_answer() -> None:
    for outcome in (home.solve_wash_listing(), home.solve_wash_encoded()):
        assert outcome.status == "solved"
        assert [str(a) for a in outcome.actions] == ["find(2)", "wash(2)"]


def test_the_skeleton_is_refined_with_the_missing_steps() -> None:
    # washing needs finding first: the planner puts a find before the skeleton's wash
    outcome = home.solve_wash_encoded(parse_skeleton("wash(2); find(2)"))
    assert [str(a) for a in outcome.actions] == ["find(2)", "wash(2)", "find(2)"]


def test_goal_condition_and_ground_truth_skeleton_of_the_home() -> None:
    instance = home.home_instance()
    condition = goal.goal_condition(instance)
    assert {"in(4,5)", "state(7,on)", "state(5,open)"} <= condition.positive
    assert {"on(4,3)", "state(7,off)", "state(5,closed)"} <= condition.negative
    assert condition.achieved(instance.final)
    assert not condition.achieved(instance.initial)
    # walks and the grab are preparatory; the open stays (the fridge ends open)
    skeleton = ground_truth_skeleton(instance)
    assert [a.term() for a in skeleton.actions()] == ["open(5)", "putin(4,5)", "switchon(7)"]


@pytest.mark.parametrize("variant", PLANNER_VARIANTS, ids=str)
def test_every_variant_solves_the_home_with_a_certified_shortest_plan(variant: Variant) -> None:
    instance = home.home_instance()
    result = pipeline.plan_instance(
        instance,
        parse_skeleton(home.HOME_SKELETON),
        variant=variant,
        environment=OFFLINE,
        timeout=60,
    )
    assert result.status == Status.SOLVED, result.reason
    assert result.variant == variant
    assert result.length == 7  # the ground-truth script's length is the shortest
    assert result.certified_full_program is True and result.certified_simulator is None
    lines = parse_script("\n".join(result.plan))
    # every variant reaches the task's goal; the skeleton's last item is the plan's last
    replay = world_model.replay(instance.initial, lines)
    assert replay.consistent
    assert holds(goal.goal_condition(instance).formula(), goal.state_terms(replay.final))
    actions = [line.action for line in lines]
    assert "PUTIN" in actions and "SWITCHON" in actions
    assert (actions[-1] == "SWITCHON") or not variant.skeleton
    assert (result.domain_reduced < result.domain_full) == variant.reduction
    record = result.to_json()
    assert set(record) >= {
        "instance",
        "variant",
        "status",
        "plan",
        "length",
        "t_asp",
        "domain_size",
        "ground_rules",
        "certified",
    }
    assert record["t_asp"]["total"] == pytest.approx(
        record["t_asp"]["ground"] + record["t_asp"]["solve"], abs=1e-3
    )
    assert record["variant"] == variant.name and record["status"] == "solved"
    # from_json reads what to_json wrote; T_ASP's total is rounded on its own, so it
    # may differ from the sum of the rounded parts in the last digit
    again = PlanResult.from_json(record)
    assert again.variant is variant and again.status is Status.SOLVED
    assert again.ended is Ended.PLAN and again.plan == result.plan
    written = again.to_json()
    assert written["t_asp"]["total"] == pytest.approx(record["t_asp"]["total"], abs=2e-4)
    assert {**written, "t_asp": None} == {**record, "t_asp": None}
    assert written["t_asp"]["ground"] == record["t_asp"]["ground"]
    assert written["t_asp"]["solve"] == record["t_asp"]["solve"]


def test_a_plan_result_round_trips_through_json() -> None:
    result = PlanResult(
        "x/1", NO_SGR.planner_variant, Status.UNSOLVABLE, (), 0, 0.125, 0.5, 8, 12, 900,
        False, None, "no certified plan", 2, ("a", "b"), Ended.CERTIFICATE, 1.25,
    )  # fmt: skip
    assert PlanResult.from_json(result.to_json()) == result
    assert result.to_json()["ended"] == "certificate" and result.to_json()["variant"] == "full"


def test_a_variant_that_does_not_plan_is_refused_by_name() -> None:
    from reduction_lab.planning.variants import NO_ASP

    with pytest.raises(ReductionLabError, match="'-ASP'"):
        pipeline.plan_instance(home.home_instance(), None, variant=NO_ASP, environment=OFFLINE)


def test_the_reduced_domain_is_the_closure() -> None:
    graph = home.home_graph()
    domain = reducer.reduce_domain(graph, {4, 5, 7})
    # cup -> kitchentable (ON), lamp -> nightstand (ON), rooms and the character
    assert domain.domain == {1, 2, 3, 4, 5, 6, 7, 12}
    assert reducer.reduce_domain(graph, {4}, reducer.FULL).domain == set(range(1, 13))
    wider = [reducer.reduce_domain(graph, {4, 5, 7}, level).domain for level in reducer.LEVELS]
    assert all(a <= b for a, b in itertools.pairwise(wider))


def _home_with_a_towel_on_the_chair() -> Instance:
    house = home.home_graph()
    graph = {
        "nodes": [
            *house["nodes"],
            graph_node(13, "chair", "Furniture", ["SITTABLE", "MOVABLE"], []),
            graph_node(14, "towel", "Props", ["GRABBABLE"], []),
        ],
        "edges": [
            *house["edges"],
            *graph_edges(
                (13, "INSIDE", 2),
                (14, "INSIDE", 2),
                (14, "ON", 13),
                (14, "CLOSE", 13),
                (13, "CLOSE", 14),
            ),
        ],
    }
    return Instance("test/chair", 0, "Sit on the chair", "", graph, graph, ())


def test_the_occupancy_of_a_seat_is_in_d_star_from_the_start() -> None:
    # The towel ON the one-seat chair is in D* at level 0 (ON backwards into something
    # sittable): the chair is seen full at once and the towel is moved first.
    instance = _home_with_a_towel_on_the_chair()
    assert 14 in reducer.reduce_domain(instance.initial, {13}, level=0).domain
    result = pipeline.plan_instance(
        instance, parse_skeleton("sit(13)"), environment=OFFLINE, isolate=False
    )
    assert result.status == Status.SOLVED and result.widenings == 0
    assert result.plan[-1] == "[SIT] <chair> (13)" and "[GRAB] <towel> (14)" in result.plan
    assert result.certified_full_program is True


def _without_occupancy(graph, level=0):  # type: ignore[no-untyped-def]
    """ℛ as if level 0 left out what is ON a seat: a D* that misses a precondition."""
    pairs = _RELATION_PAIRS(graph, level)
    if level >= 1:
        return pairs
    return frozenset(p for p in pairs if not (p[0] == 13 and p[1] == 14))


_RELATION_PAIRS = reducer.relation_pairs


def test_a_rejected_plan_widens_the_domain_and_is_never_returned(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    # A D* that misses the towel ON the chair (the reduction made blind to it here) lets
    # the chair look free; over all objects it is full (one seat). The certificate
    # rejects the plan, D* widens.
    monkeypatch.setattr(reducer, "relation_pairs", _without_occupancy)
    instance = _home_with_a_towel_on_the_chair()
    result = pipeline.plan_instance(
        instance, parse_skeleton("sit(13)"), environment=OFFLINE, isolate=False
    )
    assert result.status == Status.SOLVED and result.ended == Ended.PLAN
    assert result.widenings >= 1
    assert "not executable over all objects (full)" in result.notes[0]
    assert result.plan[-1] == "[SIT] <chair> (13)"
    assert "[GRAB] <towel> (14)" in result.plan
    assert result.certified_full_program is True and result.certified_simulator is None
    assert result.reason == f"simulator not checked: {OFFLINE.simulator_problem}"


def test_the_simulator_certifies_the_plan_that_frees_the_seat() -> None:
    located = virtualhome_simulator_or_skip()
    with_simulator = environment.Environment(located, None)
    instance = _home_with_a_towel_on_the_chair()
    result = pipeline.plan_instance(instance, parse_skeleton("sit(13)"), environment=with_simulator)
    assert result.status == Status.SOLVED and "[GRAB] <towel> (14)" in result.plan
    assert result.certified_full_program is True and result.certified_simulator is True
    assert result.reason == ""


def test_the_full_program_certificate_rejects_a_bad_plan() -> None:
    instance = home.home_instance()
    encoding = encode(parse_skeleton("grab(4)"))
    bad = certify.full_program(instance.initial, parse_script("[GRAB] <cup> (4)"), encoding)
    assert not bad.passed and "not_close" in bad.reason
    good = certify.full_program(
        instance.initial, parse_script("[WALK] <cup> (4)\n[GRAB] <cup> (4)"), encoding
    )
    assert good.passed
    unmet = certify.full_program(instance.initial, parse_script("[WALK] <cup> (4)"), encoding)
    assert not unmet.passed and "does not satisfy" in unmet.reason


def test_unknown_objects_in_a_skeleton_are_unsolvable_with_the_reason() -> None:
    result = pipeline.plan_instance(
        home.home_instance(), [Act("GRAB", (999,))], environment=OFFLINE, strict_skeleton=True
    )
    assert result.status == Status.UNSOLVABLE and "999" in result.reason
    assert result.ended == Ended.PRECHECK
    assert "skeleton item 1 grab(999): node id 999 is not in the scene" in result.reason


def test_a_statically_impossible_step_is_unsolvable_at_once() -> None:
    # a lamp (node 7) has no CAN_OPEN: [OPEN] can never apply, at no level of D*
    began = time.perf_counter()
    result = pipeline.plan_instance(
        home.home_instance(),
        parse_skeleton("switchon(7); open(7)"),
        environment=OFFLINE,
        tmax=40,
        strict_skeleton=True,
    )
    assert time.perf_counter() - began < 5
    assert result.status == Status.UNSOLVABLE and result.ended == Ended.PRECHECK
    assert result.widenings == 0 and result.t_asp == 0.0
    assert result.reason.startswith("skeleton item 2 open(7): [OPEN] is never applicable")
    assert "<lamp> (7) has properties" in result.reason and "HAS_SWITCH" in result.reason
    # two objects: a room cannot be poured (node 1 is a room)
    result = pipeline.plan_instance(
        home.home_instance(), parse_skeleton("pour(1,1)"), environment=OFFLINE, strict_skeleton=True
    )
    assert result.ended == Ended.PRECHECK and "skeleton item 1 pour(1,1)" in result.reason


def test_the_precheck_only_judges_static_facts() -> None:
    # the fridge can be opened (it is closed now); the cup cannot be opened at all
    assert precheck.inapplicable_actions(parse_skeleton("open(5)"), home.home_graph()) == ()
    found = precheck.inapplicable_actions(parse_skeleton("open(5); open(4)"), home.home_graph())
    assert [(i.item, i.text) for i in found] == [(2, "open(4)")]
    # more action items than T_max: each needs a step of its own
    assert "3 action items" in precheck.impossible(
        parse_skeleton("open(5); putin(4,5); switchon(7)"), home.home_graph(), tmax=2
    )
    # a state that no action makes true right now is left to the search
    assert precheck.impossible(parse_skeleton("{state(7,open)}"), home.home_graph(), 5) == ""


def test_no_plan_up_to_tmax_tries_every_level() -> None:
    # switching on the lamp needs a walk first: not within one step, at no level
    result = pipeline.plan_instance(
        home.home_instance(),
        parse_skeleton("switchon(7)"),
        environment=OFFLINE,
        tmax=1,
        strict_skeleton=True,
    )
    assert result.status == Status.UNSOLVABLE and result.ended == Ended.TMAX
    assert result.widenings >= 1  # every level was tried


PIGEONS = (
    "pigeon(1..13). hole(1..12).\n"
    "1 { in(P,H) : hole(H) } 1 :- pigeon(P).\n"
    ":- in(P,H), in(Q,H), P < Q.\n"
)


def test_a_timeout_is_a_timeout_never_unsolvable() -> None:
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], PIGEONS)
    ctl.add("step", ["t"], "")
    ctl.add("check", ["t"], "#external query(t).")
    began = time.perf_counter()
    outcome = incremental.solve(ctl, t_min=0, t_max=5, timeout=0.5)
    assert outcome.status == "timeout"
    assert time.perf_counter() - began < 5


def test_shortest_plan_first() -> None:
    outcome = incremental.solve(_walk_to_three(), t_max=10)
    assert outcome.status == "solved" and outcome.horizon == 3
    assert [str(a) for a in outcome.actions] == ["go", "go", "go"]
    ctl2 = clingo.Control(["--warn=none"])
    ctl2.add("base", [], "")
    ctl2.add("step", ["t"], "")
    ctl2.add("check", ["t"], "#external query(t).\n:- query(t).")
    assert incremental.solve(ctl2, t_max=2).status == "unsolvable"


def _walk_to_three() -> clingo.Control:
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], "at(0,0).")
    ctl.add(
        "step",
        ["t"],
        "1 { occurs(go,t); occurs(stay,t) } 1.\n"
        "at(X+1,t) :- at(X,t-1), occurs(go,t).\nat(X,t) :- at(X,t-1), occurs(stay,t).\n"
        "#show occurs/2.",
    )
    ctl.add("check", ["t"], "#external query(t).\n:- query(t), not at(3,t).")
    return ctl


@pytest.mark.parametrize("t_min", [0, 1, 2, 3])
def test_the_horizons_below_t_min_are_grounded_at_once_and_never_solved(t_min: int) -> None:
    phases: list[incremental.Phase] = []
    outcome = incremental.solve(_walk_to_three(), t_min=t_min, t_max=10, on_phase=phases.append)
    assert outcome.status == "solved" and outcome.horizon == 3
    assert [str(a) for a in outcome.actions] == ["go", "go", "go"]
    grounded = [p.part for p in phases if p.kind == "ground"]
    first = "base" if t_min == 0 else f"base and step(1..{t_min})"
    assert grounded == [first, *(f"step({t})" for t in range(t_min + 1, 4))]
    assert [p.horizon for p in phases if p.kind == "solve"] == list(range(t_min, 4))


def test_a_t_min_beyond_t_max_is_unsolvable_without_grounding() -> None:
    phases: list[incremental.Phase] = []
    outcome = incremental.solve(_walk_to_three(), t_min=5, t_max=4, on_phase=phases.append)
    assert outcome.status == "unsolvable" and outcome.reason == "no plan of length 5..4"
    assert phases == []


def test_a_script_of_movements_only_keeps_its_last_step() -> None:
    instance = home.home_instance()
    walking = Instance(
        "test/walk",
        0,
        "Go to the kitchen",
        "",
        instance.init_graph,
        instance.final_graph,
        ("[WALK] <kitchen> (2)", "[FIND] <fridge> (5)"),
    )
    skeleton = ground_truth_skeleton(walking, goal_test=lambda line: False)
    assert [a.term() for a in skeleton.actions()] == ["find(5)"]
