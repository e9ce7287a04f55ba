"""``reduction-lab plan``: output shapes, the four variants' flags, the demo, bad input."""

from __future__ import annotations

import dataclasses
import json
import os
import time
from pathlib import Path

import pytest
from conftest import virtualhome_data_or_skip

from reduction_lab.planning import examples as home
from reduction_lab.planning import planner as pipeline
from reduction_lab.virtualhome import data, instances
from reduction_lab.virtualhome.scene import SceneGraph


@pytest.fixture
def home_file(tmp_path: Path) -> str:
    path = tmp_path / "home.jsonl"
    instances.write_jsonl([home.home_instance()], path)
    return str(path)


def assert_clean_error(result, *fragments: str) -> None:  # type: ignore[no-untyped-def]
    assert result.exit_code == 2, (result.stdout, result.stderr)
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in result.stderr, result.stderr
    for fragment in fragments:
        assert fragment in result.stderr


@pytest.mark.parametrize(
    ("flags", "variant"),
    [
        ((), "full"),
        (("--no-skeleton",), "-S"),
        (("--no-reduction",), "-R"),
        (("--no-skeleton", "--no-reduction"), "-S-R"),
    ],
)
def test_json_output_has_the_issues_shape(
    run_cli, home_file: str, flags: tuple[str, ...], variant: str
) -> None:
    result = run_cli(
        "plan", "--instance", "builtin/home", "--instances", home_file, "--format", "json", *flags
    )
    assert result.exit_code == 0, result.stderr
    record = json.loads(result.stdout)
    assert record["variant"] == variant and record["status"] == "solved"
    assert record["length"] == len(record["plan"]) == 7
    assert set(record["t_asp"]) == {"ground", "solve", "total"}
    assert record["domain_size"]["full"] == 12
    assert record["certified"]["full_program"] is True
    assert record["ground_rules"] > 0


def test_text_output_and_a_skeleton_given_as_text(run_cli, home_file: str) -> None:
    result = run_cli(
        "plan", "--instance", "builtin/home", "--instances", home_file, "--skeleton", "switchon(7)"
    )
    assert result.exit_code == 0, result.stderr
    assert "[SWITCHON] <lamp> (7)" in result.stdout
    assert "|D*|" in result.stdout and "certified: full program yes" in result.stdout
    assert "plan (2 steps)" in result.stdout


def test_a_skeleton_file_of_script_lines(run_cli, home_file: str, tmp_path: Path) -> None:
    skeleton = tmp_path / "skeleton.txt"
    skeleton.write_text("[PUTIN] <cup> (4) <fridge> (5)\n", encoding="utf-8")
    result = run_cli(
        "plan",
        "--instance",
        "builtin/home",
        "--instances",
        home_file,
        "--skeleton",
        str(skeleton),
        "--format",
        "json",
    )
    assert result.exit_code == 0, result.stderr
    record = json.loads(result.stdout)
    assert record["plan"][-1] == "[PUTIN] <cup> (4) <fridge> (5)"


def test_tmax_too_small_is_unsolvable_exit_1(run_cli, home_file: str) -> None:
    result = run_cli(
        "plan",
        "--instance",
        "builtin/home",
        "--instances",
        home_file,
        "--tmax",
        "2",
        "--format",
        "json",
    )
    assert result.exit_code == 1
    assert json.loads(result.stdout)["status"] == "unsolvable"


def test_the_demo(run_cli) -> None:
    result = run_cli("plan", "--demo")
    assert result.exit_code == 0, result.stderr
    assert "occurs(find(2),1). occurs(wash(2),2)." in result.stdout
    for variant in ("full", "-S", "-R", "-S-R"):
        assert f"-- {variant}: solved, 7 steps" in result.stdout


def test_bad_input(run_cli, home_file: str, tmp_path: Path) -> None:
    assert_clean_error(
        run_cli("plan", "--instance", "x", "--instances", str(tmp_path / "none.jsonl")),
        "--instances",
        "does not exist",
    )
    assert_clean_error(
        run_cli("plan", "--instance", "nope", "--instances", home_file), "--instance", "nope"
    )
    assert_clean_error(run_cli("plan", "--instances", home_file), "--instance")
    assert_clean_error(
        run_cli(
            "plan",
            "--instance",
            "builtin/home",
            "--instances",
            home_file,
            "--skeleton",
            "find(4)",
            "--no-skeleton",
        ),
        "--no-skeleton",
    )
    bad = tmp_path / "bad.txt"
    bad.write_text("find(4)\nfind(4); jump(3)\n", encoding="utf-8")
    assert_clean_error(
        run_cli(
            "plan", "--instance", "builtin/home", "--instances", home_file, "--skeleton", str(bad)
        ),
        f"{bad}:2:10",
        "jump",
    )
    assert_clean_error(
        run_cli("plan", "--instance", "builtin/home", "--instances", home_file, "--timeout", "0"),
        "--timeout",
    )
    script = tmp_path / "script.txt"
    script.write_text("[GRAB] <cup> (77)\n", encoding="utf-8")
    assert_clean_error(
        run_cli(
            "plan",
            "--instance",
            "builtin/home",
            "--instances",
            home_file,
            "--skeleton",
            str(script),
        ),
        f"{script}:1",
    )


def test_a_bad_data_dir_is_an_error(run_cli, home_file: str, tmp_path: Path) -> None:
    assert_clean_error(
        run_cli(
            "plan",
            "--instance",
            "builtin/home",
            "--instances",
            home_file,
            "--data-dir",
            str(tmp_path / "missing"),
        ),
        "--data-dir",
    )


def test_the_data_dir_is_passed_down_not_put_into_the_environment(run_cli, home_file: str) -> None:
    located = virtualhome_data_or_skip()
    before = dict(os.environ)
    result = run_cli(
        "plan", "--instance", "builtin/home", "--instances", home_file,
        "--data-dir", str(located.root), "--format", "json",
    )  # fmt: skip
    assert result.exit_code == 0, result.stderr
    assert dict(os.environ) == before
    assert json.loads(result.stdout)["status"] == "solved"


@pytest.fixture
def numbered_home_file(tmp_path: Path) -> str:
    """The home with a program's instance numbers: <cup> (1) is node 4, and so on."""
    mapping = (("kitchen", 1, 2), ("cup", 1, 4), ("fridge", 1, 5), ("lamp", 1, 7))
    instance = dataclasses.replace(home.home_instance(), id_mapping=mapping)
    path = tmp_path / "numbered.jsonl"
    instances.write_jsonl([instance], path)
    return str(path)


@pytest.mark.parametrize(
    "skeleton",
    [
        "[PUTIN] <cup> (1) <fridge> (1); [SWITCHON] <lamp> (1)",
        "[PUTIN] <cup> (1) <fridge> (1)\\n[SWITCHON] <lamp> (1)",  # a literal \n
        "[PUTIN] <cup> (1) <fridge> (1)\n[SWITCHON] <lamp> (1)\n",
        "putin(4,5); [SWITCHON] <lamp> (1)",
        "[PUTIN] <cup> (4) <fridge> (5); switchon(7)",  # node ids work too
    ],
)
def test_skeleton_script_lines_joined_by_semicolons_or_newlines(
    run_cli, numbered_home_file: str, skeleton: str
) -> None:
    result = run_cli(
        "plan",
        "--instance",
        "builtin/home",
        "--instances",
        numbered_home_file,
        "--skeleton",
        skeleton,
        "--format",
        "json",
    )
    assert result.exit_code == 0, result.stderr
    record = json.loads(result.stdout)
    assert record["status"] == "solved" and record["ended"] == "plan"
    assert record["plan"][-1] == "[SWITCHON] <lamp> (7)"
    assert "[PUTIN] <cup> (4) <fridge> (5)" in record["plan"]


@pytest.mark.parametrize(
    ("skeleton", "fragments"),
    [
        ("[WALK] <kitchen> (1); [FIND] <cup>", ("--skeleton:1:30:", "malformed object")),
        ("[WALK] <kitchen> (1); [FIND]", ("--skeleton:1:23:", "[FIND] takes 1 object")),
        ("find(4); [GRAB] <cup> (77)", ("--skeleton:1:17:", "<cup> (77)")),
        ("find(4)\\n[GRAB] <cup> (77)", ("--skeleton:2:8:", "<cup> (77)")),
        ("find(4); [JUMP] <cup> (1)", ("--skeleton:1:11:", "unknown action [JUMP]")),
        ("   ", ("--skeleton: the skeleton has no items",)),
    ],
)
def test_malformed_skeleton_text_is_one_line_with_the_position(
    run_cli, numbered_home_file: str, skeleton: str, fragments: tuple[str, ...]
) -> None:
    result = run_cli(
        "plan", "--instance", "builtin/home", "--instances", numbered_home_file,
        "--skeleton", skeleton,
    )  # fmt: skip
    assert_clean_error(result, *fragments)


def test_an_impossible_skeleton_step_is_unsolvable_at_once(run_cli, home_file: str) -> None:
    began = time.perf_counter()
    result = run_cli(
        "plan", "--instance", "builtin/home", "--instances", home_file,
        "--skeleton", "[SWITCHON] <lamp> (7); [OPEN] <lamp> (7)", "--format", "json",
        "--strict-skeleton",
    )  # fmt: skip
    assert time.perf_counter() - began < 10
    assert result.exit_code == 1
    record = json.loads(result.stdout)
    assert record["status"] == "unsolvable" and record["ended"] == "precheck"
    assert "skeleton item 2 open(7): [OPEN] is never applicable" in record["reason"]
    assert record["t_asp"]["total"] == 0.0
    text = run_cli(
        "plan", "--instance", "builtin/home", "--instances", home_file, "--skeleton", "grab(99)",
        "--strict-skeleton",
    )  # fmt: skip
    assert text.exit_code == 1
    assert "ended: precheck" in text.stdout
    assert "skeleton item 1 grab(99): node id 99 is not in the scene" in text.stdout


@pytest.fixture(scope="module")
def scene_file(tmp_path_factory: pytest.TempPathFactory) -> tuple[str, SceneGraph]:
    """A task on VirtualHome's scene 1 (about 350 objects), no preparation needed."""
    located = virtualhome_data_or_skip()
    graph = data.load_scene(located, 1)
    instance = instances.Instance("scene1/task", 1, "a task", "", graph, graph, ())
    path = tmp_path_factory.mktemp("scene") / "scene1.jsonl"
    instances.write_jsonl([instance], path)
    return str(path), instance.initial


def test_timeout_is_honoured_while_grounding_over_every_object(run_cli, scene_file) -> None:  # type: ignore[no-untyped-def]
    path, scene = scene_file
    switch = next(n.id for n in scene.nodes if "HAS_SWITCH" in n.properties)
    began = time.perf_counter()
    result = run_cli(
        "plan", "--instance", "scene1/task", "--instances", path,
        "--skeleton", f"switchon({switch})", "--no-reduction", "--timeout", "3",
        "--format", "json", "--strict-skeleton",
    )  # fmt: skip
    # strict: the soft search's goal-only step could plan this goal-free task in time
    wall = time.perf_counter() - began
    assert result.exit_code == 1, result.stderr
    record = json.loads(result.stdout)
    assert record["status"] == "timeout" and record["ended"] == "deadline", record
    # Killed while grounding, or (on a machine fast enough to ground step 1 in 3 s) while
    # solving, or the child's own deadline interrupting the solver: a timeout either way,
    # never a verdict.
    assert record["reason"].startswith("stopped at the deadline (3 s) while ") or (
        "undecided after" in record["reason"]
    ), record["reason"]
    # the planner keeps its promise; the command around it also reads the instance file
    # and the data directory, which a loaded machine slows (never the 60-115 s of a
    # grounding step over every object that a missed deadline would wait for)
    assert record["t_asp"]["total"] <= record["t_wall"] < 3 + pipeline.TIMEOUT_SLACK
    assert wall < 10
    assert record["domain_size"]["reduced"] == record["domain_size"]["full"] == len(scene.nodes)


def test_an_impossible_step_on_a_real_scene_is_unsolvable_at_once(run_cli, scene_file) -> None:  # type: ignore[no-untyped-def]
    path, scene = scene_file
    room = next(n.id for n in scene.nodes if n.is_room)
    began = time.perf_counter()
    result = run_cli(
        "plan", "--instance", "scene1/task", "--instances", path,
        "--skeleton", f"pour({room},{room})", "--timeout", "30", "--format", "json",
        "--strict-skeleton",
    )  # fmt: skip
    assert time.perf_counter() - began < 10
    record = json.loads(result.stdout)
    assert record["status"] == "unsolvable" and record["ended"] == "precheck"
    assert f"skeleton item 1 pour({room},{room}): [POUR] is never applicable" in record["reason"]


@pytest.mark.parametrize(
    ("skeleton", "where", "found"),
    [
        ("[FIND] <unicorn> (1)", "--skeleton:1:8:", "node 1 (a <character>)"),
        ("[SWITCHON] <mouse> (7)", "--skeleton:1:12:", "node 7 (a <lamp>)"),
        ("find(4); [GRAB] <unicorn> (4)", "--skeleton:1:17:", "node 4 (a <cup>)"),
    ],
)
def test_a_script_object_is_never_taken_as_a_node_of_another_class(
    run_cli, home_file: str, skeleton: str, where: str, found: str
) -> None:
    result = run_cli(
        "plan", "--instance", "builtin/home", "--instances", home_file, "--skeleton", skeleton
    )  # fmt: skip
    assert_clean_error(result, where, found, "among the task's objects")
    assert result.stdout == ""


@pytest.mark.parametrize("skeleton", ["", ";;;", "[]", "% x", "  \n ; % y", '{"plan": []}'])
def test_a_skeleton_without_items_is_one_error_whatever_its_form(
    run_cli, home_file: str, skeleton: str
) -> None:
    result = run_cli(
        "plan", "--instance", "builtin/home", "--instances", home_file, "--skeleton", skeleton
    )  # fmt: skip
    assert_clean_error(result)
    assert result.stderr == "reduction-lab: error: --skeleton: the skeleton has no items\n"


def test_skeleton_files_that_are_empty_binary_or_missing(
    run_cli, home_file: str, tmp_path: Path
) -> None:
    def plan(skeleton: str):  # type: ignore[no-untyped-def]
        return run_cli(
            "plan", "--instance", "builtin/home", "--instances", home_file, "--skeleton", skeleton
        )  # fmt: skip

    empty = tmp_path / "empty.txt"
    empty.write_text("% nothing yet\n", encoding="utf-8")
    assert_clean_error(plan(str(empty)), f"{empty}: the skeleton has no items")
    binary = tmp_path / "plan.txt"
    binary.write_bytes(b"find(4)\nwash(\xff\xfe)\n")
    result = plan(str(binary))
    assert_clean_error(result, f"{binary}:2:6: not UTF-8 text (byte 0xff)")
    assert "codec" not in result.stderr
    assert_clean_error(plan("/nonexistent"), "/nonexistent: no such file")
    assert_clean_error(plan(str(tmp_path / "missing.txt")), "missing.txt: no such file")


def test_demo_prints_json_with_format_json(run_cli) -> None:
    result = run_cli("plan", "--demo", "--format", "json")
    assert result.exit_code == 0, result.stderr
    record = json.loads(result.stdout)
    assert record["wash_listing"]["as_printed"] == ["occurs(find(2),1)", "occurs(wash(2),2)"]
    assert record["wash_listing"]["encoded"] == record["wash_listing"]["as_printed"]
    results = record["home"]["results"]
    assert [r["variant"] for r in results] == ["full", "-S", "-R", "-S-R"]
    assert all(r["status"] == "solved" and r["length"] == len(r["plan"]) for r in results)
    assert record["home"]["domain_size"] == {"reduced": 8, "full": 12}
    text = run_cli("plan", "--demo")
    assert text.exit_code == 0 and "== A built-in home" in text.stdout
    assert "|D*| 8/12" in text.stdout


def test_an_instances_file_that_is_not_utf8_is_one_line(run_cli, tmp_path: Path) -> None:
    path = tmp_path / "bad.jsonl"
    path.write_bytes(b'{"id": "a\xff"}\n')
    result = run_cli("plan", "--instance", "a", "--instances", str(path))
    assert_clean_error(result, f"{path}:1:10: not UTF-8 text (byte 0xff)")
