"""Shell completion through click's mechanism (``_REDUCTION_LAB_COMPLETE``), for bash, zsh
and fish: the script each shell sources, commands and flags completed."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from reduction_lab.cli import COMPLETE_VAR


def complete(instruction: str, words: str, cword: str) -> str:
    """What ``reduction-lab`` answers the shell, as a real process (its lazy registration
    of commands included)."""
    environment = os.environ | {COMPLETE_VAR: instruction, "COMP_WORDS": words}
    environment["COMP_CWORD"] = cword
    done = subprocess.run(
        [sys.executable, "-m", "reduction_lab"],
        env=environment,
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert done.returncode == 0 and not done.stderr, done.stderr
    return done.stdout


@pytest.mark.parametrize(
    ("shell", "start"),
    [("bash", "_reduction_lab_completion()"), ("zsh", "#compdef reduction-lab"), ("fish", "")],
)
def test_the_completion_script_of_each_shell(shell: str, start: str) -> None:
    script = complete(f"{shell}_source", "", "")
    assert script.startswith(start) and "_REDUCTION_LAB_COMPLETE" in script, script[:200]


def test_bash_completes_a_command() -> None:
    assert complete("bash_complete", "reduction-lab ver", "1").split() == ["plain,verify"]


def test_bash_completes_a_subcommand_and_a_flag() -> None:
    assert complete("bash_complete", "reduction-lab vh ag", "2").split() == ["plain,agree"]
    assert "plain,--workers" in complete("bash_complete", "reduction-lab verify --wor", "2")


def test_bash_completes_a_flag_value() -> None:
    answer = complete("bash_complete", "reduction-lab ground --mode ", "3").split()
    assert answer == ["plain,auto", "plain,exact", "plain,clingo"]


def test_zsh_completes_a_flag() -> None:
    lines = complete("zsh_complete", "reduction-lab verify --wor", "2").splitlines()
    assert lines[:2] == ["plain", "--workers"]


def test_fish_completes_a_command() -> None:
    # fish passes the current token itself as COMP_CWORD (commandline -t)
    answer = complete("fish_complete", "reduction-lab ver", "ver")
    # click 8.5 prints "plain,verify" on one line, click 8.4 "plain" and "verify" on two
    words = answer.replace(",", "\n").split()
    assert words[:2] == ["plain", "verify"], answer
