"""The planner side's input files: bytes that are not UTF-8, fake and truncated gzip,
output that cannot be written, damaged scene graphs and resource files. Each is one line
on stderr naming the file (and the line where there is one), exit 2, no output file."""

from __future__ import annotations

import gzip
import json
import shutil
from pathlib import Path

import pytest
from conftest import virtualhome_data_or_skip, virtualhome_simulator_or_skip

from reduction_lab.errors import ReductionLabError
from reduction_lab.planning import examples as home
from reduction_lab.virtualhome import data, files, instances, simulator


def assert_one_line_error(result, *fragments: str) -> None:  # type: ignore[no-untyped-def]
    assert result.exit_code == 2, (result.exit_code, result.stdout, result.stderr)
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert "Traceback" not in result.stderr and "interrupted" not in result.stderr
    for fragment in fragments:
        assert fragment in result.stderr, result.stderr


@pytest.fixture
def home_lines(tmp_path: Path) -> bytes:
    path = tmp_path / "home.jsonl"
    instances.write_jsonl([home.home_instance()], path)
    return path.read_bytes()


def _instances_file(tmp_path: Path, name: str, content: bytes) -> str:
    path = tmp_path / name
    path.write_bytes(content)
    return str(path)


def test_text_that_is_not_utf8_is_an_error_at_its_line_and_column() -> None:
    assert files.decode_text("é\n".encode(), "f") == "é\n"
    for data_, where in [
        (b"ab\xff", "f:1:3:"),
        (b"one\ntw\xc3\n", "f:2:3:"),
        ("é\nçà".encode() + b"\xff", "f:2:3:"),
        (b"ok\n\xe9t\xe9", "f:2:1:"),
    ]:
        with pytest.raises(ReductionLabError) as raised:
            files.decode_text(data_, "f")
        assert str(raised.value).startswith(f"{where} not UTF-8 text (byte 0x")
    with pytest.raises(ReductionLabError, match=r"^f:3:2: a binary file"):
        files.decode_text(b"a\nb\nc\x00d", "f")
    with pytest.raises(ReductionLabError, match=r"^f:7:1: not UTF-8"):
        files.decode_text(b"\xff", "f", first_line=7)


@pytest.mark.parametrize(
    ("name", "content", "message"),
    [
        ("bad.jsonl", b"\xff\xfe{}\n", "bad.jsonl:1:1: not UTF-8 text (byte 0xff)"),
        ("fake.jsonl.gz", b"plain text, not gzip\n", "fake.jsonl.gz: not a gzip file"),
        ("empty.jsonl.gz", b"", None),
    ],
)
def test_instance_files_that_are_not_text_or_not_gzip(
    run_cli, tmp_path: Path, name: str, content: bytes, message: str | None
) -> None:
    path = _instances_file(tmp_path, name, content)
    result = run_cli("plan", "--instances", path, "--instance", "builtin/home")
    if message is None:  # an empty gzip file is a file without instances
        assert_one_line_error(result, "no instance 'builtin/home'")
    else:
        assert_one_line_error(result, message)


def test_a_line_that_is_not_utf8_names_its_line(run_cli, tmp_path: Path, home_lines: bytes) -> None:
    path = _instances_file(tmp_path, "two.jsonl", home_lines + b'{"id": "\xe9"}\n')
    result = run_cli("plan", "--instances", path, "--instance", "nope")
    assert_one_line_error(result, "two.jsonl:2:9: not UTF-8 text (byte 0xe9)")


def test_a_truncated_gzip_file_is_an_error_not_an_interrupt(
    run_cli, tmp_path: Path, home_lines: bytes
) -> None:
    # EOFError, which click would report as an abort ("interrupted", exit 130)
    whole = gzip.compress(home_lines * 3)
    path = _instances_file(tmp_path, "cut.jsonl.gz", whole[: len(whole) // 2])
    result = run_cli("plan", "--instances", path, "--instance", "nope")
    assert_one_line_error(result, "cut.jsonl.gz: a truncated gzip file")
    with pytest.raises(ReductionLabError, match="truncated gzip"):
        instances.count_jsonl(Path(path))
    broken = bytearray(whole)
    broken[len(broken) // 2] ^= 0xFF
    damaged = _instances_file(tmp_path, "flip.jsonl.gz", bytes(broken))
    with pytest.raises(ReductionLabError, match=r"flip.jsonl.gz: a damaged gzip file"):
        instances.count_jsonl(Path(damaged))


def test_an_output_that_cannot_be_written_leaves_no_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    instance = home.home_instance()
    blocker = tmp_path / "a-file"
    blocker.write_text("", encoding="utf-8")
    with pytest.raises(ReductionLabError, match=r"a-file/out.jsonl: cannot write \("):
        instances.write_jsonl([instance], blocker / "out.jsonl")

    def failing():  # type: ignore[no-untyped-def]
        yield instance
        raise OSError(28, "No space left on device")

    out = tmp_path / "half.jsonl.gz"
    with pytest.raises(ReductionLabError, match=r"half.jsonl.gz: cannot write \(No space left"):
        instances.write_jsonl(failing(), out)
    assert not out.exists()

    def denied(path: Path):  # type: ignore[no-untyped-def]
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(files, "_open_for_writing", denied)
    with pytest.raises(ReductionLabError, match=r"x.jsonl: cannot write \(Permission denied\)"):
        instances.write_jsonl([instance], tmp_path / "x.jsonl")
    assert not (tmp_path / "x.jsonl").exists()


def test_vh_instances_on_an_unwritable_out_is_one_line(
    run_cli, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    virtualhome_simulator_or_skip()

    def denied(path: Path):  # type: ignore[no-untyped-def]
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(files, "_open_for_writing", denied)
    out = tmp_path / "inst.jsonl.gz"
    result = run_cli("vh", "instances", "--scene", "1", "--sample", "1", "--out", str(out))
    assert_one_line_error(result, f"{out}: cannot write (Permission denied)")
    assert not out.exists()


def _data_copy(tmp_path: Path) -> Path:
    """A data directory whose resources and scene 1 are copies (to damage), the rest links."""
    located = virtualhome_data_or_skip()
    root = tmp_path / "data"
    shutil.copytree(located.resources_dir, root / "resources")
    (root / "scenes").mkdir()
    shutil.copy(located.scene_path(1), root / "scenes" / located.scene_path(1).name)
    (root / "programs.jsonl").symlink_to((located.root / "programs.jsonl").resolve())
    return root


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b'{"cup": ["GRABBABLE",', "properties_data.json:1:22: invalid JSON"),
        (b'{"cup": "GRABBABLE"}', "properties_data.json: not a resource file"),
        (b'["GRABBABLE"]', "properties_data.json: not a resource file"),
        (b'{"cup": ["FLYING"]}', "properties_data.json: not a resource file of the simulator (Key"),
        (b'{"cup": ["\xff"]}', "properties_data.json:1:11: not UTF-8"),
    ],
)
def test_a_damaged_resource_file_is_an_error_not_n_preparation_errors(
    run_cli, tmp_path: Path, content: bytes, message: str
) -> None:
    virtualhome_simulator_or_skip()
    root = _data_copy(tmp_path)
    (root / "resources" / "properties_data.json").write_bytes(content)
    with pytest.raises(ReductionLabError, match=r"properties_data\.json"):
        simulator.configure(root / "resources")
    out = tmp_path / "inst.jsonl"
    result = run_cli(
        "vh", "instances", "--data-dir", str(root), "--scene", "1", "--sample", "2",
        "--out", str(out),
    )  # fmt: skip
    assert_one_line_error(result, message)
    assert not out.exists()


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b'{"nodes": [', ":1:12: invalid JSON"),
        (b"\xff\xfe{}", ":1:1: not UTF-8"),
        (b'{"nodes": {}, "edges": []}', "not a scene graph ('nodes' is not a list)"),
        (b'{"nodes": [{"id": 1}], "edges": []}', "(node 0: 'class_name' is not a string)"),
        (
            b'{"nodes": [{"id": 1, "class_name": "a"}], "edges": [{"from_id": 1}]}',
            "(edge 0: 'relation_type' is not a string)",
        ),
    ],
)
def test_a_damaged_scene_graph_names_its_file(
    run_cli, tmp_path: Path, content: bytes, message: str
) -> None:
    virtualhome_simulator_or_skip()
    root = _data_copy(tmp_path)
    scene = root / "scenes" / "TrimmedTestScene1_graph.json"
    scene.write_bytes(content)
    with pytest.raises(ReductionLabError, match=r"TrimmedTestScene1_graph\.json"):
        data.load_scene(data.resolve_data_dir(str(root)), 1)
    out = tmp_path / "inst.jsonl"
    result = run_cli(
        "vh", "instances", "--data-dir", str(root), "--scene", "1", "--sample", "1",
        "--out", str(out),
    )  # fmt: skip
    assert_one_line_error(result, "TrimmedTestScene1_graph.json", message)
    assert not out.exists()


def test_programs_jsonl_that_is_not_utf8_names_its_line(tmp_path: Path) -> None:
    root = tmp_path / "d"
    for name in ("scenes", "resources"):
        (root / name).mkdir(parents=True)
    record = json.dumps({"id": "a", "script": []}).encode()
    (root / "programs.jsonl").write_bytes(record + b'\n{"id": "caf\xe9"}\n')
    with pytest.raises(ReductionLabError, match=r"programs.jsonl:2:12: not UTF-8 text \(byte 0xe9"):
        data.load_programs(data.resolve_data_dir(str(root)))


@pytest.fixture
def home_file(tmp_path: Path) -> str:
    path = tmp_path / "home.jsonl"
    instances.write_jsonl([home.home_instance()], path)
    return str(path)


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"[WALK] <kitchen> (2)\n[FIND] <\xff\x00> (4)\n", ":2:9: not UTF-8 text (byte 0xff)"),
        (b"[WALK] <kitchen> (2)\n[FIND] <cup\x00> (4)\n", ":2:12: a binary file"),
        (b"[FIND] <cup\x1b[2J> (4)\n", ":1:8: malformed object"),
        (b"[WALK] <kitchen> (2)\n[FIND] <unicorn> (4)\n", ":2:8: object <unicorn> (4)"),
        (b"[SWITCHON] <mouse> (7)\n", ":1:12: object <mouse> (7) is neither node 7 (a <lamp>)"),
    ],
)
def test_vh_execute_refuses_binary_files_and_objects_of_another_class(
    run_cli, tmp_path: Path, home_file: str, content: bytes, message: str
) -> None:
    virtualhome_simulator_or_skip()
    script = tmp_path / "script.txt"
    script.write_bytes(content)
    result = run_cli(
        "vh", "execute", str(script), "--instances", home_file, "--instance", "builtin/home"
    )
    assert_one_line_error(result, f"{script}{message}")
    assert result.stdout == ""
    assert "\x1b" not in result.stderr and "\x00" not in result.stderr


def test_vh_execute_runs_a_script_whose_objects_are_their_nodes(
    run_cli, tmp_path: Path, home_file: str
) -> None:
    virtualhome_simulator_or_skip()
    script = tmp_path / "script.txt"
    script.write_text("# lamp on\n[WALK] <lamp> (7)\n[SWITCHON] <lamp> (7)\n", encoding="utf-8")
    result = run_cli(
        "vh", "execute", str(script), "--instances", home_file, "--instance", "builtin/home"
    )
    assert result.exit_code == 0, result.stderr
    assert "executable: all 2 lines ran" in result.stdout


def test_an_instance_record_whose_graph_is_not_a_scene_graph_names_its_line(
    run_cli, tmp_path: Path, home_lines: bytes
) -> None:
    record = json.loads(home_lines)
    record["id"] = "broken"
    record["final_graph"] = {"nodes": [{"id": "1", "class_name": "cup"}], "edges": []}
    content = home_lines + json.dumps(record).encode() + b"\n"
    path = _instances_file(tmp_path, "two.jsonl", content)
    result = run_cli("plan", "--instances", path, "--instance", "broken")
    assert_one_line_error(result, "two.jsonl:2:1: not an instance record (final_graph: node 0:")
