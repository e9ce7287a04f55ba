"""The ASP world model on a small hand-made household graph.

The model alone needs no data; where VirtualHome's simulator and its resource files
are installed, the same scripts are also executed by the simulator, and a plan the
model finds by incremental (base / step(t) / check(t)) solving is executed too.
"""

from __future__ import annotations

from typing import Any

import clingo
import pytest
from conftest import virtualhome_simulator_or_skip

from reduction_lab.planning import encodings as planning_encodings
from reduction_lab.virtualhome import simulator, world_model
from reduction_lab.virtualhome.scene import SceneGraph, graph_edges, graph_node
from reduction_lab.virtualhome.scripts import parse_script

GRAPH: dict[str, Any] = {
    "nodes": [
        graph_node(1, "character", "Characters", [], []),
        graph_node(2, "kitchen", "Rooms", [], []),
        graph_node(3, "kitchentable", "Furniture", ["SURFACES"], []),
        graph_node(4, "cup", "Props", ["GRABBABLE", "RECIPIENT"], ["CLEAN"]),
        graph_node(
            5,
            "fridge",
            "Appliances",
            ["CAN_OPEN", "CONTAINERS", "HAS_PLUG"],
            ["CLOSED", "PLUGGED_IN"],
        ),
        graph_node(6, "bedroom", "Rooms", [], []),
        graph_node(7, "lamp", "Lamps", ["HAS_SWITCH"], ["OFF"]),
        graph_node(8, "chair", "Furniture", ["SITTABLE", "MOVABLE"], []),
    ],
    "edges": graph_edges(
        (1, "INSIDE", 6),
        (3, "INSIDE", 2),
        (4, "INSIDE", 2),
        (4, "ON", 3),
        (5, "INSIDE", 2),
        (7, "INSIDE", 6),
        (8, "INSIDE", 2),
        (4, "CLOSE", 3),
        (3, "CLOSE", 4),
        (8, "CLOSE", 3),
        (3, "CLOSE", 8),
    ),
}

GOOD = """[WALK] <cup> (4)
[GRAB] <cup> (4)
[WALK] <fridge> (5)
[OPEN] <fridge> (5)
[PUTIN] <cup> (4) <fridge> (5)
[CLOSE] <fridge> (5)
"""

# (script, 0-based line of the first violation, its reasons)
BAD = [
    (
        "[WALK] <cup> (4)\n[GRAB] <cup> (4)\n[PUTIN] <cup> (4) <fridge> (5)\n",
        2,
        {"not_close", "not_open"},
    ),
    ("[GRAB] <cup> (4)\n", 0, {"not_close"}),
    ("[WALK] <fridge> (5)\n[PUTIN] <cup> (4) <fridge> (5)\n", 1, {"not_holding", "not_open"}),
    ("[WALK] <lamp> (7)\n[SWITCHOFF] <lamp> (7)\n", 1, {"state_missing"}),
    ("[WALK] <chair> (8)\n[SIT] <chair> (8)\n[SIT] <chair> (8)\n", 2, {"full"}),
    ("[WALK] <fridge> (5)\n[OPEN] <cup> (4)\n", 1, {"not_applicable"}),
    ("[PUTOFF] <cup> (4)\n", 0, {"not_applicable"}),
]


def test_graph_facts_in_the_papers_style() -> None:
    facts = world_model.graph_facts(GRAPH).text.splitlines()
    for fact in (
        "is(1,character).",
        "robot(1).",
        "object(4).",
        "room(2).",
        "prop(4,grabbable).",
        "prop(5,can_open).",
        "state(5,closed).",
        "relation(in,4,2).",
        "relation(on,4,3).",
        "relation(close,4,3).",
    ):
        assert fact in facts


def test_graph_facts_restricted_to_a_subset_keep_the_character() -> None:
    facts = world_model.graph_facts(GRAPH, objects={2, 4}).text.splitlines()
    assert "robot(1)." in facts and "object(4)." in facts
    assert "object(3)." not in facts and "relation(on,4,3)." not in facts
    assert "relation(in,4,2)." in facts


def test_replay_of_an_executable_script() -> None:
    replay = world_model.replay(GRAPH, parse_script(GOOD))
    assert replay.consistent
    assert (4, "INSIDE", 5) in replay.final.relations
    assert (4, "ON", 3) not in replay.final.relations
    assert (5, "CLOSED") in replay.final.states
    assert not any(r[1].startswith("HOLDS") for r in replay.final.relations)
    assert (1, "INSIDE", 2) in replay.final.relations
    assert (1, "INSIDE", 6) not in replay.final.relations


@pytest.mark.parametrize(("script", "line", "reasons"), BAD)
def test_replay_rejects_with_the_reason(script: str, line: int, reasons: set[str]) -> None:
    replay = world_model.replay(GRAPH, parse_script(script))
    assert replay.violations[0].line == line
    assert {v.reason for v in replay.violations if v.line == line} == reasons


def _solve_with_constraints(script: str) -> bool:
    lines = parse_script(script)
    facts = world_model.graph_facts(GRAPH)
    ctl = world_model.control(
        facts.text,
        world_model.occurs_facts(lines) + planning_encodings.load("enforce"),
        encodings=("domain", "step", "replay"),
    )
    ctl.ground([("base", []), *(("step", [clingo.Number(t)]) for t in range(1, len(lines) + 1))])
    return bool(ctl.solve().satisfiable)


@pytest.mark.parametrize("script", [GOOD, *(case[0] for case in BAD)])
def test_constraints_agree_with_violations(script: str) -> None:
    replay = world_model.replay(GRAPH, parse_script(script))
    assert _solve_with_constraints(script) == replay.consistent


def _plan(goal: str, horizon: int) -> list[str]:
    """Incremental planning with the world model: base, then step(t) and check(t)."""
    ctl = world_model.control(
        world_model.graph_facts(GRAPH).text,
        "".join(planning_encodings.load(name) for name in ("candidates", "generate", "enforce")),
        encodings=("domain", "step"),
    )
    ctl.add("check", ["t"], f"#external query(t). :- query(t), not {goal}.")
    ctl.ground([("base", [])])
    for t in range(1, horizon + 1):
        ctl.ground([("step", [clingo.Number(t)]), ("check", [clingo.Number(t)])])
        if t > 1:
            ctl.release_external(clingo.Function("query", [clingo.Number(t - 1)]))
        ctl.assign_external(clingo.Function("query", [clingo.Number(t)]), True)
        with ctl.solve(yield_=True) as handle:
            model = handle.model()
            if model is not None:
                occurs = sorted(
                    (s.arguments[1].number, s.arguments[0])
                    for s in model.symbols(atoms=True)
                    if s.name == "occurs"
                )
                return [_line(action) for _, action in occurs]
    return []


def _line(action: clingo.Symbol) -> str:
    classes = SceneGraph.from_json(GRAPH).classes()
    return " ".join(
        [
            f"[{action.name.upper()}]",
            *(f"<{classes[a.number]}> ({a.number})" for a in action.arguments),
        ]
    )


def test_incremental_planning_finds_the_shortest_plan() -> None:
    plan = _plan("h(in(4,5),t)", 6)
    assert len(plan) == 5
    assert plan[-1] == "[PUTIN] <cup> (4) <fridge> (5)"
    assert world_model.replay(GRAPH, parse_script("\n".join(plan))).consistent


@pytest.fixture(scope="module")
def vh_simulator() -> None:
    virtualhome_simulator_or_skip()


@pytest.mark.parametrize("script", [GOOD, *(case[0] for case in BAD)])
def test_the_simulator_agrees_on_the_small_graph(vh_simulator: None, script: str) -> None:
    lines = parse_script(script)
    replay = world_model.replay(GRAPH, lines)
    execution = simulator.execute([line.format() for line in lines], GRAPH)
    assert execution.executable == replay.consistent
    if execution.executable:
        expected = world_model.WorldState.from_graph(execution.final_graph)
        assert replay.final.states == expected.states
        assert replay.final.relations == expected.relations
    else:
        assert execution.failed_line == replay.violations[0].line


def test_a_plan_of_the_model_executes_in_the_simulator(vh_simulator: None) -> None:
    plan = _plan("h(in(4,5),t)", 6)
    execution = simulator.execute(plan, GRAPH)
    assert execution.executable, execution.message
    assert {"from_id": 4, "relation_type": "INSIDE", "to_id": 5} in execution.final_graph["edges"]
