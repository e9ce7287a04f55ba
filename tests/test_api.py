"""The public API as a user meets it: the example test files of docs/api.md, run with
pytest in a subprocess from a folder of their own, and ``verify --claim-module``."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "docs" / "examples"


def _copy(name: str, folder: Path) -> Path:
    target = folder / name
    shutil.copy(EXAMPLES / name, target)
    return target


def _run(*arguments: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, *arguments], cwd=cwd, capture_output=True, text=True, timeout=600
    )


def test_the_documented_example_file_is_the_committed_one() -> None:
    text = (ROOT / "docs" / "api.md").read_text()
    example = (EXAMPLES / "test_my_claims.py").read_text()
    assert f"```python\n{example}```" in text


def test_a_users_example_test_file_passes(tmp_path: Path) -> None:
    _copy("test_my_claims.py", tmp_path)
    run = _run("-m", "pytest", "-q", "-p", "no:cacheprovider", "test_my_claims.py", cwd=tmp_path)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "3 passed" in run.stdout


def test_a_false_claim_is_reported_false_with_a_shrunk_counterexample(tmp_path: Path) -> None:
    _copy("test_false_claim.py", tmp_path)
    run = _run("-m", "pytest", "-q", "-p", "no:cacheprovider", "test_false_claim.py", cwd=tmp_path)
    assert run.returncode == 1, run.stdout + run.stderr
    assert "2 failed" in run.stdout
    # hypothesis's shrunk example ("Falsifying example" before 6.15x, "Failing test case" after)
    assert "Falsifying example" in run.stdout or "Failing test case" in run.stdout
    assert "Π|_D has" in run.stdout  # the claim's own account of what failed


def test_verify_runs_a_claim_module_and_exits_by_the_recorded_verdict(tmp_path: Path) -> None:
    good = _copy("test_my_claims.py", tmp_path)
    bad = _copy("test_false_claim.py", tmp_path)
    common = ("-m", "reduction_lab", "verify", "--samples", "30", "--format", "json")
    run = _run(
        *common, "--claim-module", str(good), "--claim", "positive-programs-admissible", cwd=ROOT
    )
    assert run.returncode == 0, run.stderr
    [claim] = json.loads(run.stdout)["claims"]
    assert claim["verdict"] == "holds" and claim["as_expected"]
    assert claim["coverage"]["mode"] == "random" and claim["coverage"]["samples"] == 30
    run = _run(
        *common,
        "--workers",
        "2",
        "--claim-module",
        str(bad),
        "--claim",
        "reduction-keeps-answer-sets",
        cwd=ROOT,
    )
    assert run.returncode == 1, run.stderr
    [claim] = json.loads(run.stdout)["claims"]
    assert claim["verdict"] == "counterexample" and claim["counterexample"]["program"]
    assert "expected holds, but found a counterexample" in run.stderr


@pytest.mark.parametrize(
    ("module", "claim", "message"),
    [
        ("broken.py", None, "cannot import it: SyntaxError"),
        ("missing.py", None, "no such file"),
        ("empty.py", None, "defines no Claim"),
        ("test_my_claims.py", "nope", "unknown claim 'nope'"),
    ],
)
def test_bad_claim_input_is_one_line_and_exit_2(
    tmp_path: Path, module: str, claim: str | None, message: str
) -> None:
    (tmp_path / "broken.py").write_text("def f(:\n")
    (tmp_path / "empty.py").write_text("X = 1\n")
    _copy("test_my_claims.py", tmp_path)
    arguments = ["-m", "reduction_lab", "verify", "--claim-module", str(tmp_path / module)]
    run = _run(*arguments, *(["--claim", claim] if claim else []), cwd=ROOT)
    assert run.returncode == 2
    assert run.stdout == "" and len(run.stderr.strip().splitlines()) == 1, run.stderr
    assert message in run.stderr


def test_the_strategies_are_the_generators() -> None:
    import importlib

    from reduction_lab import strategies

    # The package re-exports the function `programs`, which hides the module of that name.
    generated = importlib.import_module("reduction_lab.generators.programs")
    assert strategies.programs is generated.programs
    assert strategies.program_texts is generated.program_texts
    for name in strategies.__all__:
        assert getattr(strategies, name).__doc__, name
