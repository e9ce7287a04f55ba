"""Shared test helpers."""

from __future__ import annotations

import signal
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

from reduction_lab.cli import main
from reduction_lab.virtualhome import data, simulator
from reduction_lab.virtualhome.instances import Instance

# Property tests are derandomised (a fixed seed) so CI is reproducible.
settings.register_profile(
    "ci",
    derandomize=True,
    deadline=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
settings.load_profile("ci")


@dataclass(frozen=True)
class CliResult:
    exit_code: int
    stdout: str
    stderr: str


@pytest.fixture(autouse=True, scope="session")
def sigint_reaches_python() -> Iterator[None]:
    """Give the test run Python's Ctrl-C handler when it was started with SIGINT ignored.

    A command started in the background of a non-interactive shell (``cmd &``, ``nohup``)
    inherits SIGINT ignored, and Python then installs no handler of its own: then
    ``_thread.interrupt_main`` does nothing (the Ctrl-C tests wait forever), a SIGINT to
    the test process is lost, and the CLI processes the tests start ignore Ctrl-C too (an
    ignored signal stays ignored across exec; a handled one is reset to the default).
    """
    if signal.getsignal(signal.SIGINT) is not signal.SIG_IGN:
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


@pytest.fixture
def run_cli(capsys: pytest.CaptureFixture[str]) -> Callable[..., CliResult]:
    """Run ``reduction-lab ARGS`` in-process; returns exit code, stdout and stderr."""

    def run(*args: str) -> CliResult:
        capsys.readouterr()
        try:
            main(list(args))
            code = 0
        except SystemExit as exit_:
            code = exit_.code if isinstance(exit_.code, int) else 1
        captured = capsys.readouterr()
        return CliResult(code, captured.out, captured.err)

    return run


@pytest.fixture
def write_program(tmp_path: Path) -> Callable[[str, str], str]:
    """Write program text to a file in a temporary directory; returns its path."""

    def write(text: str, name: str = "prog.lp") -> str:
        path = tmp_path / name
        path.write_text(text, encoding="utf-8")
        return str(path)

    return write


def virtualhome_data_or_skip() -> data.DataDir:
    """The VirtualHome data directory (../shared/virtualhome or $REDUCTION_LAB_DATA_DIR);
    the calling test is skipped when there is none."""
    located = data.data_dir_available()
    if located is None:
        pytest.skip("VirtualHome data directory not found (../shared/virtualhome)")
    return located


def virtualhome_simulator_or_skip() -> data.DataDir:
    """The data directory with VirtualHome's simulator configured on its resource files;
    the calling test is skipped without either."""
    located = virtualhome_data_or_skip()
    reason = simulator.available()
    if reason is not None:
        pytest.skip(reason)
    simulator.configure(located.resources_dir)
    return located


def session_processes(leader: int) -> list[int]:
    """The live processes of the session that ``leader`` started (zombies are left out:
    this container's init does not reap every one of them)."""
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[3]) == leader and fields[0] != "Z":
            found.append(int(entry.name))
    return found


def built_in_homes(count: int) -> list[Instance]:
    """``count`` copies of the built-in home instance under ids that ``eval`` evaluates
    (none of them reserved for prompting), for runs that need no VirtualHome data."""
    from dataclasses import replace

    from reduction_lab.planning import examples
    from reduction_lab.skeletons import llm

    base, found, k = examples.home_instance(), [], 0
    while len(found) < count:
        candidate = replace(base, id=f"builtin/home{k}@scene0")
        if not llm.reserved_for_prompting(candidate.id):
            found.append(candidate)
        k += 1
    return found
