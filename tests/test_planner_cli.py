"""``reduction-lab plan``: output shapes, the four variants' flags, the demo, bad input."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from reduction_lab.planner import home, instances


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
