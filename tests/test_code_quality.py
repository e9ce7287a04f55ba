"""The repository stays ruff clean (lint and format)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("command", [["check", "."], ["format", "--check", "."]])
def test_ruff_is_clean(command: list[str]) -> None:
    ruff = shutil.which("ruff")
    if ruff is None:
        pytest.skip("ruff is not installed (it is in the test extra)")
    result = subprocess.run([ruff, *command], cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


def _quick_start() -> list[str]:
    """The commands of the README's quick-start block."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    block = text.split("## Quick start", 1)[1].split("```bash\n", 1)[1].split("```", 1)[0]
    return [line for line in block.splitlines() if line.strip()]


def test_ci_runs_the_readmes_second_quick_start_command_and_nothing_else() -> None:
    commands = _quick_start()
    assert len(commands) == 2
    script = (ROOT / ".ci/run").read_text(encoding="utf-8").splitlines()
    steps = [line for line in script if line.strip() and not line.startswith(("#", "set ", "cd "))]
    assert steps == [commands[1]]


def test_the_test_extra_has_what_the_second_command_asks_of_pytest() -> None:
    # `-n auto --dist loadfile` are pytest-xdist's options: without it pytest stops at them
    import tomllib

    extras = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    test_extra = extras["project"]["optional-dependencies"]["test"]
    assert " -n auto --dist loadfile" in _quick_start()[1]
    assert any(requirement.startswith("pytest-xdist") for requirement in test_extra)
