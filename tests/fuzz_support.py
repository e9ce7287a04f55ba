"""The fuzzing battery's runner, its contract and its input strategies.

A case runs ``reduction-lab ARGV`` in a forked child of the test process: the modules
are imported once, so a case costs milliseconds, yet a crash of clingo's C code
(``PANIC``), a runaway grounding or a hang ends only the child. The child has an
address-space limit (:data:`MEMORY_BYTES`); the parent kills its process group at
the time bound. :func:`assert_clean` is the contract every case must meet: it ended
within the bound, with exit 2 or a code the command documents (``docs/commands.md``,
"Exit codes"), exactly one ``reduction-lab: error: ...`` line on stderr for exit 2, no
traceback, and no output file left behind by a failed run.

>>> outcome = run(["ground", "--mode", "fast", "x.lp"])
>>> outcome.code, outcome.stderr.split("'")[0]
(2, 'reduction-lab: error: --mode: ')
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import resource
import signal
import sys
import tempfile
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import TypeVar

from hypothesis import HealthCheck, Phase, reject, settings

from reduction_lab.planning import examples as home
from reduction_lab.virtualhome import instances

T = TypeVar("T")

BOUND_SECONDS = 10.0
"""The longest a case may run (a bug found by the battery is a case over it)."""

MEMORY_BYTES = 3 * 2**30
"""The child's address-space limit: a runaway grounding fails instead of swapping."""

ERROR_PREFIX = "reduction-lab: error: "

PYTHON_RECURSION_LIMIT = 1000
"""The interpreter's default, which the console script runs with."""

DOCUMENTED_CODES: dict[str, frozenset[int]] = {
    "ground": frozenset({0, 2}),
    "graph": frozenset({0, 2}),
    "loops": frozenset({0, 2}),
    "models": frozenset({0, 2, 20}),
    "demo": frozenset({0, 2}),
    "check": frozenset({0, 1, 2, 3}),
    "reduce": frozenset({0, 1, 2, 3}),
    "verify": frozenset({0, 1, 2, 3}),
    "vh instances": frozenset({0, 2}),
    "vh agree": frozenset({0, 2}),
    "vh execute": frozenset({0, 1, 2}),
    "plan": frozenset({0, 1, 2}),
    "eval": frozenset({0, 1, 2}),
}
"""The exit codes each command documents for a run that was not interrupted."""


@dataclass(frozen=True)
class Outcome:
    """How one run ended: its exit code (``128 + n`` for signal n), its output, its time,
    and whether the bound killed it."""

    argv: tuple[str, ...]
    code: int
    stdout: str
    stderr: str
    seconds: float
    overran: bool


def _raw(fd: int, mode: str) -> io.BufferedIOBase:
    raw = io.FileIO(fd, mode, closefd=False)
    return io.BufferedReader(raw) if mode == "r" else io.BufferedWriter(raw)


def _child(argv: list[str], stdin: bytes, files: tuple[int, int, int]) -> None:
    """The forked child: fds 0-2 on the temporary files, then the command line."""
    code = 1
    try:
        os.setpgid(0, 0)
        sys.setrecursionlimit(PYTHON_RECURSION_LIMIT)  # hypothesis raises it in the parent
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY_BYTES, MEMORY_BYTES))
        signal.signal(signal.SIGINT, signal.default_int_handler)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        for target, fd in enumerate(files):
            os.dup2(fd, target)
        os.lseek(0, 0, os.SEEK_SET)
        sys.stdin = io.TextIOWrapper(_raw(0, "r"), encoding="utf-8")
        sys.stdout = io.TextIOWrapper(_raw(1, "w"), encoding="utf-8")
        sys.stderr = io.TextIOWrapper(_raw(2, "w"), encoding="utf-8", line_buffering=True)
        from reduction_lab.cli import main

        try:
            main(argv)
            code = 0
        except SystemExit as done:
            code = done.code if isinstance(done.code, int) else (0 if done.code is None else 1)
        except BaseException:  # what the interpreter would print, and its exit code
            traceback.print_exc()
            code = 1
    finally:
        try:
            sys.stdout.flush()
            sys.stderr.flush()
        finally:
            os._exit(code)


def run(argv: list[str], stdin: bytes = b"", bound: float = BOUND_SECONDS) -> Outcome:
    """Run ``reduction-lab ARGV`` in a forked child, at most ``bound`` seconds."""
    with (
        tempfile.TemporaryFile() as inp,
        tempfile.TemporaryFile() as out,
        tempfile.TemporaryFile() as err,
    ):
        inp.write(stdin)
        inp.flush()
        sys.stdout.flush()
        sys.stderr.flush()
        start = time.monotonic()
        pid = os.fork()
        if pid == 0:
            _child(argv, stdin, (inp.fileno(), out.fileno(), err.fileno()))
        overran = False
        while True:
            done, status = os.waitpid(pid, os.WNOHANG)
            if done:
                break
            if time.monotonic() - start > bound:
                overran = True
                _kill_group(pid)
                _, status = os.waitpid(pid, 0)
                break
            time.sleep(0.002)
        seconds = time.monotonic() - start
        _kill_group(pid)  # workers it left behind
        code = os.waitstatus_to_exitcode(status)
        code = 128 - code if code < 0 else code
        out.seek(0)
        err.seek(0)
        return Outcome(
            tuple(argv),
            code,
            out.read().decode("utf-8", "replace"),
            err.read().decode("utf-8", "replace"),
            seconds,
            overran,
        )


def _kill_group(pid: int) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(pid, signal.SIGKILL)


def assert_clean(outcome: Outcome, command: str, outputs: tuple[Path, ...] = ()) -> None:
    """The battery's contract for one run of ``command`` (a key of DOCUMENTED_CODES)."""
    shown = f"reduction-lab {' '.join(outcome.argv)!r}"
    assert not outcome.overran, f"{shown}: still running after {outcome.seconds:.1f} s"
    last = (outcome.stderr.strip().splitlines() or [""])[-1][:200]
    assert "Traceback" not in outcome.stderr, (
        f"{shown}: traceback ({last}), exit {outcome.code}\n{outcome.stderr[-2000:]}"
    )
    assert "PANIC" not in outcome.stderr, f"{shown}: clingo panic\n{outcome.stderr[-2000:]}"
    assert outcome.code in DOCUMENTED_CODES[command], (
        f"{shown}: exit {outcome.code}, not one of {sorted(DOCUMENTED_CODES[command])}\n"
        f"{outcome.stderr[-2000:]}"
    )
    if outcome.code == 2:
        lines = outcome.stderr.splitlines()
        assert len(lines) == 1, f"{shown}: {len(lines)} lines on stderr\n{outcome.stderr[-2000:]}"
        assert lines[0].startswith(ERROR_PREFIX), f"{shown}: {lines[0]!r}"
    if outcome.code not in (0, 1, 3):
        for path in outputs:
            assert not path.exists(), f"{shown}: exit {outcome.code} left {path}"


# --- the battery's settings, log and pinned failures --------------------------------

LONG = os.environ.get("HYPOTHESIS_PROFILE") == "fuzz-long"
LONG_FACTOR = int(os.environ.get("REDUCTION_LAB_FUZZ_FACTOR", "8"))
LOG = os.environ.get("REDUCTION_LAB_FUZZ_LOG")


def budget(examples: int, long: int | None = None) -> settings:
    """CI: ``examples`` derandomised cases; long profile: ``long``, by default LONG_FACTOR
    times as many, random (``--hypothesis-seed``)."""
    return settings(
        max_examples=(examples * LONG_FACTOR if long is None else long) if LONG else examples,
        derandomize=not LONG,
        deadline=None,
        database=None,
        print_blob=True,
        phases=[Phase.generate] if LOG else [Phase.explicit, Phase.generate],
        suppress_health_check=list(HealthCheck),
    )


def fuzz(argv: list[str], command: str, outputs: tuple[Path, ...] = (), stdin: bytes = b"") -> None:
    """Run one case and assert the contract. With REDUCTION_LAB_FUZZ_LOG set (the long
    run), every case is logged there instead, a failed one with its reason, and the
    battery goes on (a count of failures, not a stop at the first)."""
    outcome = run(argv, stdin)
    try:
        assert_clean(outcome, command, outputs)
    except AssertionError as failure:
        if LOG is None:
            raise
        _log(outcome, command, str(failure).splitlines()[0])
        return
    _log(outcome, command, None)


def _log(outcome: Outcome, command: str, failure: str | None) -> None:
    if LOG is None:
        return
    record = {"command": command, "argv": list(outcome.argv), "code": outcome.code}
    record |= {"seconds": round(outcome.seconds, 4), "failure": failure}
    with open(LOG, "a", encoding="utf-8") as log:
        log.write(json.dumps(record) + "\n")


THEORY = "the theory engine's inputs (syntax, grounding), not yet fixed"
PLANNER_SIDE = "the planner-side inputs (virtualhome, skeletons, planning), not yet fixed"
JOBS = "the jobs module (verify, the Dask connection), not yet fixed"


def known(reason: str, owner: str) -> dict[str, object]:
    """A pinned input of the issue that fails today: ``reason``, fixed by ``owner``."""
    return {"reason": f"{reason} [{owner}]", "raises": AssertionError}


def _home_bytes() -> bytes:
    with tempfile.TemporaryDirectory() as name:
        path = Path(name) / "home.jsonl"
        instances.write_jsonl([home.home_instance()], path)
        return path.read_bytes()


HOME = _home_bytes()
"""The built-in home as an instances file (no VirtualHome data needed)."""


PENDING: dict[str, str] = {}
"""Input classes of the issue that fail today and are fixed elsewhere: drawn cases of
these classes are rejected (their pinned examples are strict xfails); delete an entry
once its fix is merged, and the battery draws that class again."""


_PINNED: list[object] = []


def pin(value: T) -> T:
    """``value`` as a pinned example's input: :func:`pending` never rejects this object
    (by identity: a drawn case equal to it is still rejected)."""
    _PINNED.append(value)
    return value


def pending(kind: str, applies: bool, value: object) -> None:
    """Reject a drawn case that falls under :data:`PENDING` ``kind`` (not a pinned one)."""
    if applies and kind in PENDING and not any(value is pinned for pinned in _PINNED):
        reject()
