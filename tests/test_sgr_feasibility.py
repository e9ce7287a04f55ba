"""Feasibility-aware SGR: a step is grounded only in objects the world model's static
preconditions admit, within a similarity margin of the nearest class, else dropped;
every re-grounding is recorded; -SGR is unchanged; the precheck's test is the same."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import pytest

from reduction_lab.evaluation.rows import EvalRow
from reduction_lab.planning import precheck
from reduction_lab.planning.status import Status
from reduction_lab.planning.variants import variant
from reduction_lab.skeletons import feasibility, sgr
from reduction_lab.skeletons.embeddings import Vector
from reduction_lab.virtualhome.affordances import SceneAffordances, applicable


def _node(i: int, name: str, category: str, *props: str) -> dict[str, Any]:
    return {"id": i, "class_name": name, "category": category, "states": [], "properties": props}


SCENE = {
    "nodes": [
        _node(1, "character", "Characters"),
        _node(10, "kitchen", "Rooms"),
        _node(11, "computer", "Electronics", "HAS_SWITCH"),
        _node(12, "cabinet", "Furniture", "CAN_OPEN"),
        _node(13, "light", "Electronics"),
        _node(14, "light", "Electronics", "HAS_SWITCH"),
        _node(15, "cup", "Props", "GRABBABLE"),
    ],
    "edges": [{"from_id": i, "relation_type": "INSIDE", "to_id": 10} for i in (11, 12, 13, 14, 15)],
}


def _at(similarity: float, axis: int) -> Vector:
    """A unit vector with cosine ``similarity`` to (1, 0, 0, ...), apart on ``axis``."""
    vector = [0.0] * 6
    vector[0], vector[axis] = similarity, math.sqrt(1 - similarity * similarity)
    return tuple(vector)


class FixedBackend:
    """Embeddings chosen by the test: the query ``pc`` is (1, 0, ...); each class's
    cosine to it is given."""

    def __init__(self, similarity: dict[str, float]) -> None:
        self.vectors: dict[str, Vector] = {"pc": _at(1.0, 1), "lamp": _at(1.0, 1)}
        for axis, (name, value) in enumerate(similarity.items(), start=1):
            self.vectors[name] = _at(value, axis)

    @property
    def name(self) -> str:
        return "fixed"

    def embed(self, texts: Sequence[str]) -> list[Vector]:
        return [self.vectors.get(t, (0.0, 0.0, 0.0, 0.0, 0.0, 1.0)) for t in texts]


NEAR = FixedBackend({"computer": 0.9, "cabinet": 0.85, "cup": 0.88, "light": 0.2})


def test_the_nearest_class_not_admitted_gives_way_to_the_next_within_the_margin() -> None:
    result = sgr.ground("[CLOSE] <pc> (1)", SCENE, NEAR)
    assert result.script() == ("[CLOSE] <cabinet> (12)",)
    (record,) = result.regroundings
    assert record == feasibility.Regrounding(
        0, "CLOSE", "computer", "cabinet", pytest.approx(0.9), pytest.approx(0.85), "class"
    )
    assert record.reason is feasibility.Reason.CLASS
    assert "computer (0.900) -> cabinet (0.850): class" in str(record)
    # without the feasibility rule SGR takes the nearest, which the precheck rejects
    plain = sgr.ground("[CLOSE] <pc> (1)", SCENE, NEAR, margin=None)
    assert plain.script() == ("[CLOSE] <computer> (11)",) and plain.regroundings == ()


@pytest.mark.parametrize(
    ("margin", "expected"),
    [(0.05, ("[CLOSE] <cabinet> (12)",)), (0.06, ("[CLOSE] <cabinet> (12)",)), (0.04, ())],
)
def test_the_margin_is_inclusive_and_past_it_the_step_is_dropped(
    margin: float, expected: tuple[str, ...]
) -> None:
    result = sgr.ground(["[CLOSE] <pc> (1)", "[STANDUP]"], SCENE, NEAR, margin)
    assert result.script() == (*expected, "[STANDUP]")
    if not expected:
        (record,) = result.regroundings
        assert (record.reason, record.chosen, record.chosen_similarity) == ("none", "", None)
        assert [c.kind for c in result.corrections] == ["object", "drop"]
        assert result.steps == (1,)


def test_a_pair_is_checked_as_a_pair() -> None:
    # [PUTIN] needs a holdable first object: the computer is not, the cup is.
    result = sgr.ground("[PUTIN] <pc> (1) <cabinet> (1)", SCENE, NEAR)
    assert result.script() == ("[PUTIN] <cup> (15) <cabinet> (12)",)
    assert [(r.original, r.chosen) for r in result.regroundings] == [("computer", "cup")]


def test_an_admitted_node_of_the_same_class_comes_first() -> None:
    lamp = FixedBackend({"light": 0.95, "computer": 0.1})
    result = sgr.ground("[SWITCHON] <lamp> (1)", SCENE, lamp)
    assert result.script() == ("[SWITCHON] <light> (14)",)
    (record,) = result.regroundings
    assert (record.reason, record.original, record.chosen) == (
        "node",
        "<light> (13)",
        "<light> (14)",
    )
    # a valid term is never dropped or re-classed, but its node is chosen the same way
    valid = sgr.ground(["[CLOSE] <computer> (1)", "[SWITCHON] <light> (1)"], SCENE, NEAR)
    assert valid.script() == ("[CLOSE] <computer> (11)", "[SWITCHON] <light> (14)")


def test_without_sgr_nothing_is_re_grounded() -> None:
    result = sgr.ground_unrefined(["[CLOSE] <computer> (1)", "[SWITCHON] <light> (1)"], SCENE)
    assert result.script() == ("[CLOSE] <computer> (11)", "[SWITCHON] <light> (13)")
    assert result.regroundings == () and result.corrections == ()


@pytest.mark.parametrize("action", ["open", "close", "grab", "switchon", "walk", "sit"])
def test_the_table_agrees_with_the_precheck_test(action: str) -> None:
    table = SceneAffordances.of(SCENE).admitting_nodes(action)
    for node in (1, 10, 11, 12, 13, 14, 15):
        term = f"{action}({node})"
        assert (node in table) == (term in applicable({term}, SCENE, None))
        assert (node in table) == (term in applicable({term}, SCENE, {node}))
    assert precheck.applicable is applicable


def test_rows_keep_the_regroundings_and_read_old_rows() -> None:
    row = EvalRow(
        "i",
        variant("full"),
        Status.SOLVED,
        skeleton=("[CLOSE] <cabinet> (12)",),
        sgr_backend="fixed",
        corrections=1,
        regrounded=("step 0 [CLOSE] computer (0.900) -> cabinet (0.850): class",),
    )
    assert EvalRow.from_json(row.to_json()) == row
    old = row.to_json()
    del old["regrounded"]
    assert EvalRow.from_json(old).regrounded is None
