"""The shared flag vocabulary: parameter types, ``-`` for standard input, HU(Π) once,
library errors rendered with the flag, and the package's import structure."""

from __future__ import annotations

import ast
import io
import json
from pathlib import Path

import click
import pytest
from click.testing import CliRunner

from reduction_lab import herbrand
from reduction_lab.cli.options import (
    CLINGO_COUNT,
    CLINGO_INT_MAX,
    DASK_ADDRESS,
    MAX_SECONDS,
    PROPERTIES,
    SECONDS,
    SKELETON,
    VARIANTS,
    Seconds,
    SkeletonSource,
    error_text,
    timeout_option,
    workers_option,
)
from reduction_lab.errors import ReductionLabError
from reduction_lab.planning.variants import FULL, NO_SKELETON
from reduction_lab.reductions.verdicts import Property

PI_PRIME = "f(a). f(b). g(a,b).\n:- g(X,Y), f(X), f(Y).\n"
CLI = Path(__file__).resolve().parent.parent / "src" / "reduction_lab" / "cli"


def convert(param_type: click.ParamType, value: str) -> object:
    return param_type.convert(value, None, None)


@pytest.mark.parametrize("value", ["inf", "-inf", "nan", "1e300", "0", "-1", "soon", ""])
def test_seconds_refuses(value: str) -> None:
    with pytest.raises(click.BadParameter):
        convert(SECONDS, value)


@pytest.mark.parametrize(("value", "seconds"), [("0.5", 0.5), ("60", 60.0), ("86400", 86400.0)])
def test_seconds_accepts(value: str, seconds: float) -> None:
    assert convert(SECONDS, value) == seconds
    assert seconds <= MAX_SECONDS


@pytest.mark.parametrize("value", ["inf", "nan", "1e300", "0", "-2"])
def test_timeout_error_is_one_line_naming_the_flag(value: str) -> None:
    @click.command()
    @timeout_option("Seconds for the test")
    def command(timeout: float | None) -> None:
        raise AssertionError("not reached")

    result = CliRunner().invoke(command, ["--timeout", value])
    assert result.exit_code == 2
    assert "'--timeout'" in result.output


def test_clingo_count_is_32_bit() -> None:
    assert convert(CLINGO_COUNT, str(CLINGO_INT_MAX)) == CLINGO_INT_MAX
    with pytest.raises(click.BadParameter):
        convert(CLINGO_COUNT, str(CLINGO_INT_MAX + 1))
    with pytest.raises(click.BadParameter):
        convert(CLINGO_COUNT, "-1")


def test_models_count_above_clingo_int_is_a_usage_error(run_cli, write_program) -> None:
    result = run_cli("models", write_program(PI_PRIME), "-n", str(CLINGO_INT_MAX + 1))
    assert (
        result.exit_code == 2
        and "reduction-lab: error: -n: " in result.stderr
        and "Traceback" not in result.stderr
    )


def test_property_list() -> None:
    assert convert(PROPERTIES, "safe, admissible,safe") == (Property.SAFE, Property.ADMISSIBLE)
    for bad in ("", ",", "nice"):
        with pytest.raises(click.BadParameter):
            convert(PROPERTIES, bad)


def test_variant_list() -> None:
    assert convert(VARIANTS, "full,-S,full") == (FULL, NO_SKELETON)
    with pytest.raises(click.BadParameter):
        convert(VARIANTS, "-X")


def test_skeleton_spec_text_file_and_missing_file(tmp_path: Path) -> None:
    assert convert(SKELETON, "find(2); wash(2)") == SkeletonSource("find(2); wash(2)", "--skeleton")
    plan = tmp_path / "plan.txt"
    plan.write_text("find(2)\n", encoding="utf-8")
    assert convert(SKELETON, str(plan)) == SkeletonSource("find(2)\n", str(plan))
    for missing in (str(tmp_path / "nope.txt"), "plans/wash", "wash.json"):
        with pytest.raises(click.BadParameter, match="no such file"):
            convert(SKELETON, missing)
    # Blank text passes on: "the skeleton has no items" is decided once, after parsing,
    # for "", ";;;", "[]" and "% x" alike (tests/test_planner_cli.py).
    assert convert(SKELETON, "  ") == SkeletonSource("  ", "--skeleton")


@pytest.mark.parametrize("value", ["dask://sched:8786", "dask://10.0.0.1:1"])
def test_dask_address_accepts(value: str) -> None:
    assert convert(DASK_ADDRESS, value) == value


@pytest.mark.parametrize("value", ["sched:8786", "dask://sched", "dask://:8786", "dask://h:x"])
def test_dask_address_refuses(value: str) -> None:
    with pytest.raises(click.BadParameter, match="dask://HOST:PORT"):
        convert(DASK_ADDRESS, value)


def test_workers_with_hidden_jobs_alias() -> None:
    @click.command()
    @workers_option(jobs_alias=True)
    def command(workers: int) -> None:
        click.echo(f"workers={workers}")

    runner = CliRunner()
    assert runner.invoke(command, ["--jobs", "3"]).output == "workers=3\n"
    assert runner.invoke(command, ["--workers", "2"]).output == "workers=2\n"
    assert runner.invoke(command, []).output == "workers=1\n"
    assert runner.invoke(command, ["--workers", "0"]).exit_code == 2
    shown = runner.invoke(command, ["--help"]).output
    assert "--workers" in shown and "--jobs" not in shown


def test_library_error_names_the_parameter_and_the_cli_the_flag() -> None:
    error = ReductionLabError("'on' is not of the form name/2", parameter="relations")
    assert str(error) == "relations: 'on' is not of the form name/2"
    assert error_text(error) == "--relation: 'on' is not of the form name/2"
    assert error_text(ReductionLabError("plain")) == "plain"


def test_reduce_unknown_relation_names_the_flag(run_cli, write_program) -> None:
    result = run_cli("reduce", write_program(PI_PRIME), "--seed", "a", "--relation", "h/2")
    assert result.exit_code == 2
    assert result.stderr.strip() == (
        "reduction-lab: error: --relation: no rule of the program defines h/2"
    )


@pytest.mark.parametrize(
    "command",
    [
        ["ground"],
        ["graph"],
        ["loops"],
        ["models"],
        ["check", "--domain", "a"],
        ["reduce", "--seed", "a", "--check"],
    ],
)
def test_dash_reads_the_program_from_stdin(run_cli, write_program, monkeypatch, command) -> None:
    from_file = run_cli(command[0], write_program(PI_PRIME), *command[1:], "--format", "json")
    monkeypatch.setattr("sys.stdin", io.StringIO(PI_PRIME))
    from_stdin = run_cli(command[0], "-", *command[1:], "--format", "json")
    assert from_stdin.exit_code == from_file.exit_code, from_stdin.stderr
    strip = _without_seconds
    assert strip(json.loads(from_stdin.stdout)) == strip(json.loads(from_file.stdout))


def _without_seconds(data: object) -> object:
    if isinstance(data, dict):
        return {k: _without_seconds(v) for k, v in data.items() if k != "seconds"}
    if isinstance(data, list):
        return [_without_seconds(v) for v in data]
    return data


def test_stdin_errors_name_stdin(run_cli, monkeypatch) -> None:
    monkeypatch.setattr("sys.stdin", io.StringIO("ok.\np(X :- q.\n"))
    result = run_cli("ground", "-")
    assert result.exit_code == 2
    assert "<stdin>:2:" in result.stderr


def test_stdin_with_files_keeps_their_order(run_cli, write_program, monkeypatch) -> None:
    monkeypatch.setattr("sys.stdin", io.StringIO("f(c).\n"))
    result = run_cli("ground", write_program("f(a).\n"), "-", "--format", "json")
    assert json.loads(result.stdout)["atoms"] == ["f(a)", "f(c)"]


@pytest.mark.parametrize(
    ("command", "calls"),
    [
        (["check", "{prog}", "--domain", "a"], 1),
        (["reduce", "{prog}", "--seed", "a", "--check"], 1),
        (["reduce", "{prog}", "--seed", "a"], 1),
        (["ground", "{prog}"], 1),
        (["ground", "{prog}", "--domain", "a"], 1),
        (["models", "{prog}"], 1),
    ],
)
def test_herbrand_universe_is_computed_once(
    run_cli, write_program, monkeypatch, command, calls
) -> None:
    counted = []
    original = herbrand.evaluate_ground_terms

    def counting(program, terms):  # type: ignore[no-untyped-def]
        counted.append(1)
        return original(program, terms)

    monkeypatch.setattr(herbrand, "evaluate_ground_terms", counting)
    path = write_program(PI_PRIME)
    result = run_cli(*(path if word == "{prog}" else word for word in command))
    assert result.exit_code in (0, 1, 20), result.stderr  # models: 20 without answer sets
    assert len(counted) == calls


def _imports(path: Path) -> set[str]:
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.module:
            found.add(node.module)
            found.update(f"{node.module}.{alias.name}" for alias in node.names)
        elif isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
    return found


@pytest.mark.parametrize(
    "module",
    [
        "engine",
        "reductions",
        "planning",
        "evaluation",
        "theory",
        "vh",
        "options",
        "params",
        "group",
    ],
)
def test_command_modules_do_not_import_the_cli_package(module: str) -> None:
    imports = _imports(CLI / f"{module}.py")
    assert "reduction_lab.cli" not in imports
    assert not any(name.startswith("reduction_lab.cli.main_group") for name in imports)


def _commands() -> list[tuple[str, click.Command]]:
    """Every command of the root group, subgroups and their commands included."""
    from reduction_lab.cli import _register_commands, main_group

    _register_commands()
    found: list[tuple[str, click.Command]] = []

    def walk(path: str, command: click.Command) -> None:
        found.append((path, command))
        if isinstance(command, click.Group):
            for name, sub in sorted(command.commands.items()):
                walk(f"{path} {name}", sub)

    walk("reduction-lab", main_group)
    return found


COMMANDS = _commands()


def test_the_walk_finds_every_command() -> None:
    paths = {path for path, _ in COMMANDS}
    assert {"reduction-lab verify", "reduction-lab vh instances", "reduction-lab eval"} <= paths
    assert len(paths) >= 15


@pytest.mark.parametrize(("path", "command"), COMMANDS, ids=[path for path, _ in COMMANDS])
def test_every_command_has_help_and_an_example(path: str, command: click.Command) -> None:
    for param in command.params:
        if isinstance(param, click.Option):
            assert param.help, f"{path} {param.opts}: no help text"
    assert command.epilog and "Examples:" in command.epilog, f"{path}: no example epilog"
    examples = [line.strip() for line in command.epilog.splitlines()[2:] if line.strip()]
    assert examples and all(line.startswith(path.split(" ")[0] + " ") for line in examples)
    name = path.removeprefix("reduction-lab").strip()
    if name:
        assert any(line.startswith(f"{path} ") for line in examples), path


@pytest.mark.parametrize(("path", "command"), COMMANDS, ids=[path for path, _ in COMMANDS])
def test_no_jobs_in_help_and_every_timeout_in_seconds(path: str, command: click.Command) -> None:
    with click.Context(command, info_name=path) as ctx:
        shown = command.get_help(ctx)
    assert "--jobs" not in shown, path
    for param in command.params:
        if isinstance(param, click.Option) and "--timeout" in param.opts:
            assert isinstance(param.type, Seconds), path
            assert param.help and param.help.startswith("Seconds "), path


def test_limit_means_the_first_n_and_sample_a_random_draw() -> None:
    seen = {"first": 0, "sample": 0}
    for path, command in COMMANDS:
        for param in command.params:
            if isinstance(param, click.Option) and "--limit" in param.opts:
                if "--sample" in param.opts:
                    assert "at random" in (param.help or ""), path
                    seen["sample"] += 1
                else:
                    assert (param.help or "").startswith("Only the first N "), path
                    seen["first"] += 1
    assert seen["first"] >= 2 and seen["sample"] >= 1, seen  # loops, eval; vh instances


def test_format_offers_text_first_and_by_default() -> None:
    checked = []
    for path, command in COMMANDS:
        for param in command.params:
            if isinstance(param, click.Option) and "--format" in param.opts:
                assert isinstance(param.type, click.Choice), path
                assert list(param.type.choices)[:2] == ["text", "json"], path
                assert param.default == "text", path
                checked.append(path)
    expected = {"reduction-lab vh agree", "reduction-lab plan", "reduction-lab check"}
    assert expected <= set(checked), checked


def test_vh_instances_accepts_limit_and_jobs_as_hidden_aliases() -> None:
    from reduction_lab.cli import main_group

    instances = main_group.commands["vh"].commands["instances"]  # type: ignore[attr-defined]
    old = instances.make_context("instances", ["--limit", "4", "--jobs", "2", "--out", "x"])
    new = instances.make_context("instances", ["--sample", "4", "--workers", "2", "--out", "x"])
    assert old.params == new.params
    assert old.params["sample"] == 4 and old.params["workers"] == 2


def test_python_dash_m_runs_the_command_line() -> None:
    import subprocess
    import sys

    done = subprocess.run(
        [sys.executable, "-m", "reduction_lab", "--help"],
        capture_output=True,
        text=True,
        check=False,
        timeout=60,
    )
    assert done.returncode == 0, done.stderr
    assert "Usage: " in done.stdout and "verify" in done.stdout and "Examples:" in done.stdout
