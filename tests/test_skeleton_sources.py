"""Skeleton sources: the synthetic noise model (each error kind, seeds, levels), replay
files and the parsing of LLM answers."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from reduction_lab.errors import ReductionLabError
from reduction_lab.skeletons import sources as ss
from reduction_lab.skeletons.sgr import valid_action
from reduction_lab.virtualhome.instances import Instance
from reduction_lab.virtualhome.scripts import ACTION_ARITY, parse_script

GRAPH = {
    "nodes": [
        {"id": i, "class_name": c, "category": "Props"}
        for i, c in [
            (1, "character"),
            (10, "kitchen"),
            (11, "washing_machine"),
            (12, "cup"),
            (13, "cup"),
            (14, "kitchen_counter"),
            (15, "tv"),
        ]
    ],
    "edges": [],
}
TRUTH = (
    "[WALK] <kitchen> (10)",
    "[WALK] <washing_machine> (11)",
    "[PLUGIN] <washing_machine> (11)",
    "[SWITCHON] <washing_machine> (11)",
    "[FIND] <cup> (12)",
    "[GRAB] <cup> (12)",
    "[FIND] <cup> (13)",
    "[PUTBACK] <cup> (12) <kitchen_counter> (14)",
)
INSTANCE = Instance("prog@scene1", 1, "Do laundry", "wash clothes", GRAPH, GRAPH, TRUTH)
VALID = ss.scene_classes(GRAPH)
VOCABULARY = ss.NoiseVocabulary(
    ("blender", "cup", "dishwasher"), {"washing_machine": ("washer",), "tv": ("television",)}
)


def _plan(model: ss.NoiseModel, seed: int = 0) -> ss.InitialPlan:
    return ss.SyntheticSource(model, seed=seed, vocabulary=VOCABULARY).initial_plan(INSTANCE)


def test_no_noise_is_the_reference_over_categories() -> None:
    plan = _plan(ss.NOISE_LEVELS["none"])
    assert [s.format() for s in plan.steps] == [
        "[WALK] <kitchen> (1)",
        "[WALK] <washing_machine> (1)",
        "[PLUGIN] <washing_machine> (1)",
        "[SWITCHON] <washing_machine> (1)",
        "[FIND] <cup> (1)",
        "[GRAB] <cup> (1)",
        "[FIND] <cup> (2)",
        "[PUTBACK] <cup> (1) <kitchen_counter> (1)",
    ]
    assert plan.origin == tuple(range(8)) and plan.corruptions == ()
    assert "(11)" not in plan.text  # categories, never node ids


def test_dropping_preparatory_actions_keeps_the_others() -> None:
    plan = _plan(ss.NoiseModel(drop_preparatory=1.0))
    assert [s.action for s in plan.steps] == ["SWITCHON", "GRAB", "PUTBACK"]
    dropped = [c.original for c in plan.corruptions if c.kind == "drop_preparatory"]
    assert "[PLUGIN] <washing_machine> (1)" in dropped  # plugin before switchon
    assert plan.origin == (3, 5, 7)


def test_swaps_exchange_neighbours() -> None:
    plan = _plan(ss.NoiseModel(swap=1.0))
    assert plan.origin == (1, 0, 3, 2, 5, 4, 7, 6)
    assert sum(c.kind == "swap" for c in plan.corruptions) == 4


def test_hallucinated_objects_are_not_in_the_scene() -> None:
    plan = _plan(ss.NoiseModel(hallucinate=1.0))
    invented = [s for s, o in zip(plan.steps, plan.origin, strict=True) if o is None]
    assert len(invented) == len(TRUTH)
    assert all(s.objects[0].name in {"blender", "dishwasher"} for s in invented)


def test_misnaming_renames_a_category_everywhere_to_a_name_not_in_the_scene() -> None:
    plan = _plan(ss.NoiseModel(misname=1.0))
    names = {o.name for s in plan.steps for o in s.objects}
    assert not names & VALID
    renamed = {c.original: c.corrupted for c in plan.corruptions}
    assert renamed["kitchen_counter"] in {"kitchencounter", "kitchen_counters"}
    assert renamed["washing_machine"] in {"washingmachine", "washing_machines", "washer"}
    assert renamed["cup"] == "cups"
    assert len({c.corrupted for c in plan.corruptions if c.original == "cup"}) == 1


def test_action_synonyms_are_never_virtualhome_actions() -> None:
    for action, synonyms in ss.ACTION_SYNONYMS.items():
        assert action in ACTION_ARITY
        for synonym in synonyms:
            assert valid_action(synonym) is None, synonym
    plan = _plan(ss.NoiseModel(action_synonym=1.0))
    assert all(valid_action(s.action) is None for s in plan.steps)


def test_misnamings_by_kind() -> None:
    kinds = ss.misnamings("washing_machine", VOCABULARY, VALID)
    assert kinds == {
        "compound": ("washingmachine",),
        "plural": ("washing_machines",),
        "synonym": ("washer",),
    }
    assert ss.plural("glass") == "glasses" and ss.plural("candy") == "candies"
    assert ss.plural("toy") == "toys"
    assert "plural" not in ss.misnamings("cup", VOCABULARY, VALID | {"cups"})


@given(st.integers(0, 2**32), st.sampled_from(sorted(ss.NOISE_LEVELS)))
def test_the_noise_model_is_seeded_and_keeps_its_bookkeeping(seed: int, level: str) -> None:
    model = ss.NOISE_LEVELS[level]
    plan = _plan(model, seed)
    assert plan == _plan(model, seed)  # the same seed, the same plan
    assert len(plan.origin) == len(plan.steps) >= 1
    kept = [o for o in plan.origin if o is not None]
    assert len(kept) == len(set(kept))
    dropped = sum(c.kind == "drop_preparatory" for c in plan.corruptions)
    assert len(kept) + dropped == len(TRUTH)
    truth = parse_script("\n".join(TRUTH))
    for step, origin in zip(plan.steps, plan.origin, strict=True):
        if origin is not None:
            assert len(step.objects) == len(truth[origin].objects)


def test_levels_differ_and_seeds_matter() -> None:
    high = [len(_plan(ss.NOISE_LEVELS["high"], s).corruptions) for s in range(30)]
    low = [len(_plan(ss.NOISE_LEVELS["low"], s).corruptions) for s in range(30)]
    assert sum(high) > sum(low) > 0
    assert len({_plan(ss.NOISE_LEVELS["high"], s).text for s in range(10)}) > 1


def test_noise_specs() -> None:
    assert ss.noise_model("high,swap=0").swap == 0
    assert ss.noise_model("high,swap=0").misname == ss.NOISE_LEVELS["high"].misname
    assert ss.noise_model("misname=0.3") == ss.NoiseModel(misname=0.3)
    source = ss.SyntheticSource("low", seed=3)
    assert source.name == "synthetic:low"
    assert source.describe()["noise"]["drop_preparatory"] == 0.2
    for bad, message in [
        ("medium", "levels"),
        ("color=1", "parameters"),
        ("swap=x", "not a number"),
        ("swap=2", r"not in \[0, 1\]"),
    ]:
        with pytest.raises(ReductionLabError, match=message):
            ss.noise_model(bad)


def test_parsing_llm_answers() -> None:
    text = (
        "Sure! Here is a plan.\n```\n1. [Walk] <Kitchen Counter> (1)\n"
        "- [put back] <cup> (2) <table>\nStep 3: [STANDUP]\n```\nDone."
    )
    steps = ss.parse_initial_plan(text)
    assert [s.format() for s in steps] == [
        "[WALK] <kitchen_counter> (1)",
        "[PUT_BACK] <cup> (2) <table>",
        "[STANDUP]",
    ]
    with pytest.raises(ValueError, match="no"):
        ss.parse_initial_plan("I cannot do that")


def test_category_form_numbers_nodes_per_class() -> None:
    lines = parse_script("[GRAB] <cup> (13)\n[GRAB] <cup> (12)\n[PUTBACK] <cup> (13) <tv> (15)")
    assert [s.format() for s in ss.category_form(lines)] == [
        "[GRAB] <cup> (1)",
        "[GRAB] <cup> (2)",
        "[PUTBACK] <cup> (1) <tv> (1)",
    ]


def test_replay_files(tmp_path: Path) -> None:
    path = tmp_path / "replay.jsonl"
    path.write_text(
        json.dumps(
            {"instance": "prog@scene1", "output": "[WALK] <kitchencounter> (1)", "model": "gpt-4o"}
        )
        + "\n\n"
        + json.dumps({"instance": "other@scene2", "plan": ["[FIND] <cup> (1)"]})
        + "\n",
        encoding="utf-8",
    )
    source = ss.ReplaySource(path)
    plan = source.initial_plan(INSTANCE)
    assert plan.steps == (ss.RoughStep("WALK", (ss.RoughObject("kitchencounter", 1),)),)
    assert dict(plan.meta) == {"model": "gpt-4o"}
    assert source.describe()["records"] == 2 and source.describe()["models"] == ["gpt-4o"]
    assert "other@scene2" in source
    missing = Instance("nope@scene1", 1, "", "", GRAPH, GRAPH, ())
    with pytest.raises(ReductionLabError, match="no plan for nope@scene1"):
        source.initial_plan(missing)


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("{not json\n", "replay.jsonl:1:1: not JSON"),
        ('{"plan": ["[WALK] <a>"]}\n', "string 'instance'"),
        ('{"instance": "a"}\n', "'output' .* or 'plan'"),
        ('{"instance": "a", "output": "no steps"}\n', "holds no"),
        (
            '{"instance": "a", "plan": ["[WALK] <a>"]}\n{"instance": "a", "plan": ["[RUN] <a>"]}\n',
            "replay.jsonl:2:1: instance a is recorded twice",
        ),
    ],
)
def test_bad_replay_files_are_one_line_errors(tmp_path: Path, content: str, message: str) -> None:
    path = tmp_path / "replay.jsonl"
    path.write_text(content, encoding="utf-8")
    with pytest.raises(ReductionLabError, match=message) as error:
        ss.ReplaySource(path)
    assert "\n" not in str(error.value)
    with pytest.raises(ReductionLabError, match="does not exist"):
        ss.ReplaySource(tmp_path / "missing.jsonl")


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (
            b'{"instance": "a", "output": "[WALK] <a> (1)"}\n{"instance": "\xff"}\n',
            ":2:15: not UTF-8",
        ),
        (b'{"instance": "a", "output": "[WALK] <\x00> (1)"}\n', ":1:38: a binary file"),
    ],
)
def test_a_replay_file_that_is_not_text_is_an_error_at_its_line(
    tmp_path: Path, content: bytes, message: str
) -> None:
    path = tmp_path / "replay.jsonl"
    path.write_bytes(content)
    with pytest.raises(ReductionLabError) as error:
        ss.ReplaySource(path)
    assert str(error.value).startswith(str(path)) and message in str(error.value)
    assert "\n" not in str(error.value)


def test_the_noise_levels_keep_their_rates_and_paper_is_high_scaled() -> None:
    """`low` and `high` stay exactly as they were (before/after comparisons hold); `paper`
    is `high` times the calibrated factor 1.2 (docs/sgr.md)."""
    from dataclasses import asdict

    assert asdict(ss.NOISE_LEVELS["low"]) == {
        "drop_preparatory": 0.2, "swap": 0.05, "hallucinate": 0.05, "misname": 0.2,
        "action_synonym": 0.05,
    }  # fmt: skip
    high = asdict(ss.NOISE_LEVELS["high"])
    assert high == {
        "drop_preparatory": 0.5, "swap": 0.15, "hallucinate": 0.15, "misname": 0.4,
        "action_synonym": 0.15,
    }  # fmt: skip
    paper = asdict(ss.NOISE_LEVELS["paper"])
    assert paper == {name: round(1.2 * value, 4) for name, value in high.items()}
    assert ss.noise_model("paper") == ss.NOISE_LEVELS["paper"]
