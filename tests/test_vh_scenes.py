"""Any scene of the data directory: the scenes are the ``TrimmedTestScene<N>_graph.json``
files present (the official release has seven, the shared data six), ``--scene`` is
checked against them, and a malformed scene graph is one line naming its file."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from conftest import virtualhome_data_or_skip, virtualhome_simulator_or_skip

from reduction_lab.errors import ReductionLabError
from reduction_lab.virtualhome import data, instances
from reduction_lab.virtualhome.scene import graph_edges, graph_node, graph_problem

SEED = 1
"""A seed whose two sampled programs give scene 7 (scene 1 renumbered) an instance."""


def assert_one_line_error(result, *fragments: str) -> None:  # type: ignore[no-untyped-def]
    assert result.exit_code == 2, (result.exit_code, result.stdout, result.stderr)
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert "Traceback" not in result.stderr
    for fragment in fragments:
        assert fragment in result.stderr, result.stderr


def _data_with_scene_7(tmp_path: Path) -> Path:
    """A data directory like the shared one (big files linked, the scenes folder a copy)
    with a scene 7: the shared scene 1 renumbered."""
    located = virtualhome_data_or_skip()
    root = tmp_path / "data"
    root.mkdir()
    for name in ("resources", "programs.jsonl"):
        (root / name).symlink_to((located.root / name).resolve())
    shutil.copytree(located.scenes_dir, root / "scenes")
    shutil.copy(located.scene_path(1), root / "scenes" / "TrimmedTestScene7_graph.json")
    return root


def test_the_scenes_are_the_graph_files_present(tmp_path: Path) -> None:
    shared = virtualhome_data_or_skip()
    assert shared.scenes() == tuple(range(1, 7))
    root = _data_with_scene_7(tmp_path)
    (root / "scenes" / "TestScene3_graph.json").write_text("{}")  # untrimmed: not a scene
    (root / "scenes" / "TrimmedTestScene12_graph.json.bak").write_text("{}")
    located = data.resolve_data_dir(str(root))
    assert located.scenes() == (1, 2, 3, 4, 5, 6, 7)
    (root / "scenes" / "TrimmedTestScene2_graph.json").unlink()
    assert located.scenes() == (1, 3, 4, 5, 6, 7)
    with pytest.raises(ReductionLabError, match=r"\(scenes in .*: 1, 3, 4, 5, 6, 7\)") as raised:
        data.load_scene(located, 2)
    assert (raised.value.parameter, raised.value.value) == ("scene", "2")


def test_the_release_layout_example_graphs_is_read(tmp_path: Path) -> None:
    root = _data_with_scene_7(tmp_path)
    (root / "scenes").rename(root / "example_graphs")
    located = data.resolve_data_dir(str(root))
    assert located.scenes_dir.name == "example_graphs"
    assert located.scenes() == (1, 2, 3, 4, 5, 6, 7)
    assert data.load_scene(located, 7) == data.load_scene(located, 1)


def test_scene_7_makes_instances_that_plan(run_cli, tmp_path: Path) -> None:
    virtualhome_simulator_or_skip()
    root = _data_with_scene_7(tmp_path)
    out = tmp_path / "s7.jsonl"
    result = run_cli(
        "vh", "instances", "--data-dir", str(root), "--scene", "7", "--sample", "2",
        "--seed", str(SEED), "--out", str(out),
    )  # fmt: skip
    assert result.exit_code == 0, result.stderr
    assert "scene 7: " in result.stderr
    made = instances.read_jsonl(out)
    assert made and {i.scene for i in made} == {7}
    assert all(i.id.endswith("@scene7") for i in made)
    planned = run_cli(
        "plan", "--instances", str(out), "--instance", made[0].id, "--data-dir", str(root),
        "--format", "json", "--timeout", "60",
    )  # fmt: skip
    assert planned.exit_code == 0, planned.stderr
    record = json.loads(planned.stdout)
    assert record["instance"] == made[0].id and record["status"] == "solved"


@pytest.mark.parametrize("scene", ["8", "0"])
def test_a_scene_the_data_lacks_is_one_line_naming_those_it_has(
    run_cli, tmp_path: Path, scene: str
) -> None:
    root = _data_with_scene_7(tmp_path)
    out = tmp_path / "none.jsonl"
    result = run_cli(
        "vh", "instances", "--data-dir", str(root), "--scene", scene, "--sample", "1",
        "--out", str(out),
    )  # fmt: skip
    assert_one_line_error(result, "--scene")
    if scene == "8":
        assert "TrimmedTestScene8_graph.json does not exist" in result.stderr
        assert ": 1, 2, 3, 4, 5, 6, 7)" in result.stderr
    assert not out.exists()


_NODES = [graph_node(1, "kitchen", "Rooms", [], []), graph_node(2, "cup", "Props", [], [])]


@pytest.mark.parametrize(
    ("graph", "message"),
    [
        ("[1, 2", "TrimmedTestScene7_graph.json:1:6: invalid JSON"),
        ({"nodes": _NODES}, "not a scene graph (needs 'nodes' and 'edges')"),
        ({"nodes": _NODES, "edges": {}}, "('edges' is not a list)"),
        ({"nodes": [{"class_name": "cup"}], "edges": []}, "(node 0: 'id' is not an integer)"),
        ({"nodes": [{"id": 1}], "edges": []}, "(node 0: 'class_name' is not a string)"),
        ({"nodes": [{"id": True, "class_name": "a"}], "edges": []}, "'id' is not an integer"),
        (
            {"nodes": [{"id": 1, "class_name": "a", "properties": "GRABBABLE"}], "edges": []},
            "(node 0: 'properties' is not a list of strings)",
        ),
        (
            {"nodes": [*_NODES, graph_node(2, "plate", "Props", [], [])], "edges": []},
            "(node 2: 'id' 2 is the id of an earlier node)",
        ),
        (
            {"nodes": _NODES, "edges": graph_edges((2, "INSIDE", 1), (2, "ON", 99))},
            "(edge 1: 'to_id' 99 is not a node of the graph)",
        ),
        (
            {"nodes": _NODES, "edges": [{"from_id": 2, "relation_type": 5, "to_id": 1}]},
            "(edge 0: 'relation_type' is not a string)",
        ),
    ],
)
def test_a_malformed_scene_graph_is_one_line_naming_its_file(
    run_cli, tmp_path: Path, graph: object, message: str
) -> None:
    root = _data_with_scene_7(tmp_path)
    text = graph if isinstance(graph, str) else json.dumps(graph)
    (root / "scenes" / "TrimmedTestScene7_graph.json").write_text(text)
    out = tmp_path / "bad.jsonl"
    result = run_cli(
        "vh", "instances", "--data-dir", str(root), "--scene", "7", "--sample", "1",
        "--out", str(out),
    )  # fmt: skip
    assert_one_line_error(result, "TrimmedTestScene7_graph.json", message)
    assert not out.exists()
    # every scene by default: the malformed one is found before any work
    result = run_cli("vh", "instances", "--data-dir", str(root), "--sample", "1", "--out", str(out))
    assert_one_line_error(result, "TrimmedTestScene7_graph.json", message)
    assert "preparing" not in result.stderr


def test_the_shared_scenes_and_instance_graphs_are_scene_graphs() -> None:
    located = virtualhome_data_or_skip()
    for scene in located.scenes():
        graph = json.loads(located.scene_path(scene).read_text())
        assert graph_problem(graph) is None, scene
