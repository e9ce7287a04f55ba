"""The run record's commit says when the checkout differs from it."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from reduction_lab import records


def _git(folder: Path, *arguments: str) -> str:
    return subprocess.run(
        ["git", "-c", "user.name=t", "-c", "user.email=t@t", *arguments],
        cwd=folder,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()


@pytest.mark.skipif(shutil.which("git") is None, reason="git is not installed")
def test_the_commit_is_marked_dirty_when_a_tracked_file_changed(tmp_path: Path) -> None:
    _git(tmp_path, "init", "-q")
    (tmp_path / "a.txt").write_text("one\n")
    _git(tmp_path, "add", "a.txt")
    _git(tmp_path, "commit", "-q", "-m", "first")
    head = _git(tmp_path, "rev-parse", "--short", "HEAD")
    (tmp_path / "untracked.txt").write_text("not tracked\n")
    assert records.commit(tmp_path) == head
    (tmp_path / "a.txt").write_text("two\n")
    assert records.commit(tmp_path) == head + "+dirty"
    assert records.run_record("cmd", tmp_path)["commit"] == head + "+dirty"


def test_outside_a_checkout_there_is_no_commit(tmp_path: Path) -> None:
    assert records.commit(tmp_path) is None
