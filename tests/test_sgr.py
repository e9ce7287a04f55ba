"""Semantic Grounding and Refinement (CLMASP, "Couple LLMs with Answer Set Planning"):
the paper's example, term substitution, resolution to node ids, the synthetic errors,
and SGR's accuracy per backend on synthetic skeletons of real instances."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from conftest import virtualhome_data_or_skip

from reduction_lab.errors import ReductionLabError
from reduction_lab.skeletons import embeddings as em
from reduction_lab.skeletons import sgr, similarity
from reduction_lab.skeletons import sources as ss
from reduction_lab.virtualhome import instances
from reduction_lab.virtualhome.scripts import ACTION_ARITY, parse_script

# What each class of the toy scene affords (SGR checks the world model's static
# preconditions), as in VirtualHome's object properties.
PROPERTIES = {
    "fridge": ["CAN_OPEN", "HAS_SWITCH"],
    "cup": ["GRABBABLE", "RECIPIENT"],
    "tv": ["HAS_SWITCH", "HAS_PLUG", "LOOKABLE"],
    "sofa": ["SITTABLE", "LIEABLE"],
    "washing_machine": ["CAN_OPEN", "HAS_SWITCH", "HAS_PLUG"],
}


def _graph(*nodes: tuple[int, str, str], inside: dict[int, int] | None = None) -> dict[str, Any]:
    return {
        "nodes": [
            {
                "id": i,
                "class_name": c,
                "category": cat,
                "states": [],
                "properties": PROPERTIES.get(c, []),
            }
            for i, c, cat in nodes
        ],
        "edges": [
            {"from_id": a, "relation_type": "INSIDE", "to_id": b} for a, b in (inside or {}).items()
        ],
    }


HOME = _graph(
    (1, "character", "Characters"),
    (10, "kitchen", "Rooms"),
    (20, "bedroom", "Rooms"),
    (11, "fridge", "Appliances"),
    (12, "cup", "Props"),
    (13, "cup", "Props"),
    (21, "cup", "Props"),
    (22, "tv", "Electronics"),
    (23, "sofa", "Furniture"),
    (24, "washing_machine", "Appliances"),
    inside={11: 10, 12: 10, 13: 10, 21: 20, 22: 20, 23: 20, 24: 20},
)


@pytest.fixture(scope="module")
def lexical() -> em.LexicalBackend:
    return em.LexicalBackend()


def test_the_papers_example_walk_kitchencounter_becomes_walk_kitchen(lexical) -> None:
    # "walk kitchencounter" to "walk kitchen" because "kitchencounter" is absent.
    result = sgr.ground("[WALK] <kitchencounter> (1)", HOME, lexical)
    assert result.script() == ("[WALK] <kitchen> (10)",)
    assert result.backend == "lexical"
    (correction,) = result.corrections
    assert (correction.kind, correction.original, correction.replacement) == (
        "object",
        "kitchencounter",
        "kitchen",
    )
    assert 0 < correction.similarity < 1


def test_valid_terms_are_left_alone_and_spelling_is_normalised(lexical) -> None:
    result = sgr.ground(["[Walk] <kitchen> (1)", "[switch_on] <tv> (1)"], HOME, lexical)
    assert result.script() == ("[WALK] <kitchen> (10)", "[SWITCHON] <tv> (22)")
    assert [c.kind for c in result.corrections] == ["spelling"]


def test_invalid_objects_plurals_and_compounds_go_to_the_closest_class(lexical) -> None:
    result = sgr.ground(
        ["[FIND] <cups> (1)", "[WALK] <washingmachine> (1)", "[OPEN] <fridges> (1)"],
        HOME,
        lexical,
    )
    assert [line.objects[0].name for line in result.lines] == ["cup", "washing_machine", "fridge"]
    assert all(c.kind == "object" for c in result.corrections)


def test_an_invalid_action_becomes_the_closest_action_of_the_same_arity(lexical) -> None:
    result = sgr.ground(["[PUT_INTO] <cup> (1) <fridge> (1)", "[SWITCH] <tv> (1)"], HOME, lexical)
    assert result.lines[0].action == "PUTIN"
    assert ACTION_ARITY[result.lines[1].action] == 1
    assert result.lines[1].action in {"SWITCHON", "SWITCHOFF"}
    kinds = [c.kind for c in result.corrections]
    assert kinds == ["action", "action"]


def test_steps_with_too_few_objects_are_dropped_and_extra_objects_cut(lexical) -> None:
    result = sgr.ground(
        ["[PUTIN] <cup> (1)", "[GRAB] <cup> (1) <fridge> (1)", "[STANDUP]"], HOME, lexical
    )
    assert result.script() == ("[GRAB] <cup> (12)", "[STANDUP]")
    assert [c.kind for c in result.corrections] == ["drop", "extra_objects"]
    assert result.steps == (1, 2)


def test_resolution_keeps_instances_apart_and_prefers_the_current_room(lexical) -> None:
    plan = [
        "[WALK] <kitchen> (1)",
        "[GRAB] <cup> (1)",
        "[GRAB] <cup> (2)",
        "[WALK] <bedroom> (1)",
        "[FIND] <cup> (3)",
        "[PUTBACK] <cup> (1) <sofa> (1)",
    ]
    nodes = [line.node_ids() for line in sgr.ground(plan, HOME, lexical).lines]
    assert nodes == [(10,), (12,), (13,), (20,), (21,), (12, 23)]
    # Without a room to go by, the lowest id of the class.
    assert sgr.ground(["[FIND] <cup> (1)"], HOME, lexical).lines[0].node_ids() == (12,)
    # More instances than the scene has: nodes are reused rather than invented.
    four = sgr.ground([f"[FIND] <cup> ({k})" for k in range(1, 5)], HOME, lexical)
    assert {line.node_ids()[0] for line in four.lines} == {12, 13, 21}


def test_output_is_node_id_script_lines_that_parse_back(lexical) -> None:
    result = sgr.ground("[WALK] <kitchen>\n[GRAB] <cup> (1)\n", HOME, lexical)
    assert parse_script("\n".join(result.script())) == result.lines


def test_bad_plans_are_one_line_errors(lexical) -> None:
    with pytest.raises(ReductionLabError, match="no"):
        sgr.ground("I cannot help with that.", HOME, lexical)
    with pytest.raises(ReductionLabError, match="no objects"):
        sgr.ground("[WALK] <kitchen>", {"nodes": [], "edges": []}, lexical)
    with pytest.raises(ReductionLabError, match="backends"):
        em.make_backend("word2vec")


def test_lexical_vectors_and_cosine() -> None:
    a, b = em.lexical_vector("kitchen counter"), em.lexical_vector("kitchencounter")
    assert similarity.cosine(a, b) > 0.6
    cups, cup = em.lexical_vector("cups"), em.lexical_vector("cup")
    assert similarity.cosine(cups, cup) == pytest.approx(1.0)
    assert similarity.cosine((1.0, 0.0), (0.0, 2.0)) == 0.0
    assert similarity.cosine((1.0, 2.0), (2.0, 4.0)) == pytest.approx(1.0)
    assert similarity.cosine({}, {"a": 1.0}) == 0.0
    with pytest.raises(ReductionLabError):
        similarity.cosine((1.0,), (1.0, 2.0))


def test_synthetic_name_errors_are_fixed_on_the_built_in_home(lexical) -> None:
    truth = parse_script(
        "[WALK] <bedroom> (20)\n[PLUGIN] <washing_machine> (24)\n"
        "[SWITCHON] <washing_machine> (24)\n[GRAB] <cup> (21)\n"
    )
    model = ss.NoiseModel(misname=1.0)
    steps, origin, corruptions = ss.corrupt(
        truth, ss.scene_classes(HOME), model, ss.NoiseVocabulary.builtin(), seed=5
    )
    assert {c.kind for c in corruptions} <= {
        "misname:compound",
        "misname:plural",
        "misname:synonym",
    }
    assert all(o.name not in ss.scene_classes(HOME) for s in steps for o in s.objects)
    assert sgr.ground(steps, HOME, lexical).lines == truth
    assert origin == (0, 1, 2, 3)


# --------------------------------------------------------------------------- real data

PER_SCENE = 20


@pytest.fixture(scope="module")
def sample() -> list[instances.Instance]:
    """Programs of the data set on scenes 1-6 that name only classes of the scene."""
    located = virtualhome_data_or_skip()
    from reduction_lab.skeletons.sgr_accuracy import scene_program_instances

    found = scene_program_instances(located, located.scenes(), PER_SCENE)
    assert len(found) == 6 * PER_SCENE
    return found


@pytest.fixture(scope="module")
def vocabulary() -> ss.NoiseVocabulary:
    located = virtualhome_data_or_skip()
    return ss.NoiseVocabulary.from_resources(located.resources_dir)


def measure(backend: em.EmbeddingBackend, sample, vocabulary, level: str) -> dict[str, Any]:
    from reduction_lab.skeletons.sgr_accuracy import accuracy

    source = ss.SyntheticSource(level, seed=0, vocabulary=vocabulary)
    return accuracy(backend, sample, source)


def test_without_noise_sgr_returns_the_ground_truth(sample, vocabulary, lexical) -> None:
    source = ss.SyntheticSource("none", vocabulary=vocabulary)
    exact = 0
    for instance in sample:
        result = sgr.ground(source.initial_plan(instance), instance.init_graph, lexical)
        assert result.corrections == ()
        truth = ss.ground_truth(instance)
        assert [line.action for line in result.lines] == [line.action for line in truth]
        exact += result.lines == truth
    # These references take the k-th node of a class by id, which the resolution
    # rule does not always pick (it prefers the current room).
    assert exact >= len(sample) // 2


def test_lexical_fixes_compounds_and_plurals(sample, vocabulary, lexical) -> None:
    report = measure(lexical, sample, vocabulary, "high")
    print("lexical", report)
    assert report["terms"]["misname:compound"]["n"] > 0
    assert report["terms"]["misname:compound"]["accuracy"] >= 0.9
    assert report["terms"]["misname:plural"]["accuracy"] >= 0.9


@pytest.mark.skipif(
    not em.minilm_available(),
    reason=f"the MiniLM backend is not installed ({em.MINILM_INSTALL})",
)
def test_minilm_fixes_more_than_lexical(sample, vocabulary, lexical) -> None:
    minilm = em.MiniLMBackend()
    report = measure(minilm, sample, vocabulary, "high")
    baseline = measure(lexical, sample, vocabulary, "high")
    print("minilm", report)
    assert report["backend"] == "minilm"
    assert report["terms"]["all"]["accuracy"] >= baseline["terms"]["all"]["accuracy"]
    assert (
        report["terms"]["action_synonym"]["accuracy"]
        > (baseline["terms"]["action_synonym"]["accuracy"])
    )


def test_accuracy_script_writes_a_report(tmp_path: Path, sample) -> None:
    from reduction_lab.skeletons import sgr_accuracy

    path = tmp_path / "i.jsonl"
    instances.write_jsonl(sample[:3], path)
    located = virtualhome_data_or_skip()
    text = sgr_accuracy.report_markdown(path, ["lexical"], ["low"], None, located=located)
    assert "| lexical | low |" in text


def test_the_clmasp_demo_runs_end_to_end_without_data() -> None:
    from reduction_lab.planning import demo as clmasp_demo

    lines: list[str] = []
    clmasp_demo.run(lambda text: lines.append(str(text)))
    text = "\n".join(lines)
    assert "object 'refrigerator' -> 'fridge'" in text
    assert "planner with D*: solved" in text
    assert "certified against the full program: yes" in text
    plan = text.split("final plan τ_f (VirtualHome script):\n", 1)[1].split("\n")
    assert "  [PUTIN] <cup> (4) <fridge> (5)" in plan
    assert "  [SWITCHON] <lamp> (7)" in plan
