"""The fuzzing battery, second part: damaged VirtualHome data directories, unwritable
outputs, an unreachable Dask scheduler, the range of every count flag, the issue's pinned
messages, and a sample run as real processes (``python -m reduction_lab``)."""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from pathlib import Path

import click
import pytest
from conftest import virtualhome_data_or_skip
from fuzz_inputs import (
    is_utf8,
    text_bytes,
)
from fuzz_support import (
    BOUND_SECONDS,
    ERROR_PREFIX,
    HOME,
    assert_clean,
    budget,
    fuzz,
    pending,
    pin,
    run,
)
from hypothesis import example, given
from hypothesis import strategies as st

from reduction_lab.cli import main_group

DATA_FILES = ("programs.jsonl", "scenes/TrimmedTestScene1_graph.json")
RESOURCES = "resources/properties_data.json"


def _damaged_copy(source: Path, target: Path, damaged: str, content: bytes) -> Path:
    """``source`` as links under ``target``, except the file ``damaged``, given ``content``."""
    source = source.resolve()
    for path in source.rglob("*"):
        if path.is_file():
            copy = target / path.relative_to(source)
            copy.parent.mkdir(parents=True, exist_ok=True)
            copy.symlink_to(path)
    (target / damaged).unlink()
    (target / damaged).write_bytes(content)
    return target


@budget(4, long=10)
@given(damaged=st.sampled_from(DATA_FILES), content=text_bytes())
@example("programs.jsonl", pin(b'{"id": "\xff"}\n'))
@example(DATA_FILES[1], pin(b"{ p(X) }."))
@example(DATA_FILES[1], pin(b"{\xff}"))
def test_vh_instances_on_damaged_data(damaged: str, content: bytes) -> None:
    pending("non-utf8-files", not is_utf8(content), content)
    pending("scene-file-leaves-out", damaged == DATA_FILES[1], content)
    source = virtualhome_data_or_skip().root
    with tempfile.TemporaryDirectory(prefix="fuzz-") as name:
        data_dir = _damaged_copy(source, Path(name) / "data", damaged, content)
        out = Path(name) / "i.jsonl"
        argv = ["vh", "instances", "--data-dir", str(data_dir), "--scene", "1", "--sample", "1"]
        fuzz([*argv, "--out", str(out)], "vh instances", outputs=(out,))


def test_a_corrupt_resource_file_is_an_error() -> None:
    source = virtualhome_data_or_skip().root
    with tempfile.TemporaryDirectory(prefix="fuzz-") as name:
        data_dir = _damaged_copy(source, Path(name) / "data", RESOURCES, b"{not json")
        out = Path(name) / "i.jsonl"
        argv = ["vh", "instances", "--data-dir", str(data_dir), "--scene", "1", "--sample", "1"]
        outcome = run([*argv, "--out", str(out)])
        assert_clean(outcome, "vh instances", (out,))
        assert outcome.code == 2, outcome.stderr


@pytest.mark.parametrize("out", ["/proc/fuzz.jsonl", "/sys/fuzz.jsonl.gz", "/"])
def test_vh_instances_unwritable_out(out: str) -> None:
    data_dir = virtualhome_data_or_skip().root
    argv = ["vh", "instances", "--data-dir", str(data_dir), "--scene", "1", "--sample", "1"]
    outcome = run([*argv, "--out", out])
    assert_clean(outcome, "vh instances")
    assert outcome.code == 2


@budget(6)
@given(data_dir=st.sampled_from(["/nonexistent", "/etc/hostname", "/", "", "\x00"]))
def test_data_dir_flag(data_dir: str) -> None:
    fuzz(["demo", "--data-dir", data_dir], "demo")


@pytest.mark.parametrize(
    "argv",
    [
        ["verify", "--claim", "example-pi-prime", "--executor", "dask://127.0.0.1:1"],
        pytest.param(["eval", "--executor", "dask://127.0.0.1:1"], id="eval"),
    ],
)
def test_unreachable_dask_scheduler(argv: list[str], tmp_path: Path) -> None:
    if argv[0] == "eval":
        (tmp_path / "i.jsonl").write_bytes(HOME)
        argv = [*argv, "--instances", str(tmp_path / "i.jsonl"), "--out", str(tmp_path / "out")]
    outcome = run(argv, bound=5.0)
    assert_clean(outcome, argv[0], (tmp_path / "out" / "results.jsonl",))


def _count_flags() -> list[tuple[str, str, click.Parameter]]:
    found: list[tuple[str, str, click.Parameter]] = []

    def walk(path: str, command: click.Command) -> None:
        if isinstance(command, click.Group):
            for name, sub in command.commands.items():
                walk(f"{path} {name}".strip(), sub)
            return
        for param in command.params:
            if isinstance(param.type, click.types.IntParamType) and param.opts:
                found.append((path, max(param.opts, key=len), param))

    from reduction_lab.cli import _register_commands

    _register_commands()
    walk("", main_group)
    return found


SEEDS = frozenset({"--seed"})


def _flag_cases() -> list[object]:
    return [
        pytest.param(param, id=f"{command} {flag}")
        for command, flag, param in _count_flags()
        if flag not in SEEDS
    ]


@pytest.mark.parametrize("param", _flag_cases())
def test_every_count_flag_is_bounded(param: click.Parameter) -> None:
    """Every count flag refuses 2**63 (a work count or limit beyond any machine), and its
    ``--help`` line shows its range."""
    with pytest.raises(click.BadParameter):
        param.type.convert(str(2**63), param, None)
    assert isinstance(param.type, click.IntRange) and param.type.max is not None
    assert isinstance(param, click.Option)
    record = param.get_help_record(click.Context(click.Command("fuzz")))
    assert record is not None and f"<={param.type.max}" in record[1], record


PINNED_MESSAGES = [
    pytest.param(
        ["ground", "--mode", "exact", "{a ; b.}"],  # auto grounds it in clingo mode
        "is not supported",
        id="disjunctive head",
    ),
    pytest.param(
        ["ground", "--mode", "exact", "{a :- #count { X : p(X) } > 1.}"],
        "is not supported",
        id="body aggregate",
    ),
    pytest.param(
        [
            "ground",
            "--mode",
            "clingo",
            "--max-ground-rules",
            "1000",
            "{p(a). p(f(X)) :- p(X). p(g(X)) :- p(X).}",
        ],
        "--max-ground-rules",
        id="runaway clingo grounding",
    ),
    pytest.param(
        ["eval", "--instances", "{home}", "--out", "{file}"],
        "not a directory",
        id="eval out file",
    ),
    pytest.param(
        [
            "plan",
            "--instances",
            "{home}",
            "--instance",
            "builtin/home",
            "--skeleton",
            "[FIND] <unicorn> (1)",
        ],
        "--skeleton",
        id="skeleton class mismatch",
    ),
] + [
    pytest.param(
        ["plan", "--instances", "{home}", "--instance", "builtin/home", "--skeleton", empty],
        "--skeleton",
        id=f"empty skeleton {empty!r}",
    )
    for empty in (";;;", "[]", "% x")
]


@pytest.mark.parametrize(("argv", "fragment"), PINNED_MESSAGES)
def test_pinned_messages(argv: list[str], fragment: str, tmp_path: Path) -> None:
    """Inputs of the issue that must be one-line errors saying what is wrong."""
    (tmp_path / "home.jsonl").write_bytes(HOME)
    (tmp_path / "file").write_text("x")
    argv = [
        a.replace("{home}", str(tmp_path / "home.jsonl")).replace("{file}", str(tmp_path / "file"))
        for a in argv
    ]
    for index, arg in enumerate(argv):
        if arg.startswith("{") and arg.endswith("}"):
            (tmp_path / f"p{index}.lp").write_text(arg[1:-1])
            argv[index] = str(tmp_path / f"p{index}.lp")
    outcome = run(argv)
    assert_clean(outcome, argv[0])
    assert outcome.code == 2 and fragment in outcome.stderr, outcome.stderr


def test_plan_demo_json_is_json() -> None:
    outcome = run(["plan", "--demo", "--format", "json"])
    json.loads(outcome.stdout)


@pytest.mark.parametrize(
    ("argv", "stdin"),
    [
        (["models", "-", "-n", "2147483648"], b"p."),
        (["check", "-", "--domain", "a", "--timeout", "nan"], b"p(a)."),
        (["ground", "-", "--domain", "a,,"], b"p(a)."),
        (["ground", "-"], b"p(X :- q.\n"),
        (["plan", "--demo", "--timeout", "inf"], b""),
    ],
)
def test_as_real_processes(argv: list[str], stdin: bytes) -> None:
    """A sample of the battery as the console script runs it: one line, exit 2."""
    done = subprocess.run(
        [sys.executable, "-m", "reduction_lab", *argv],
        input=stdin,
        capture_output=True,
        timeout=BOUND_SECONDS * 3,
        check=False,
    )
    stderr = done.stderr.decode()
    assert done.returncode == 2, stderr
    assert stderr.count("\n") == 1 and stderr.startswith(ERROR_PREFIX), stderr
