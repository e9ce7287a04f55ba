"""Helpers shared by the benchmarks: timing, Markdown tables, and the records a run writes.

A benchmark run with ``--records FILE`` writes its measurements, one JSON object a
line, to a gzip file made reproducible (``mtime`` 0: the same records give the same
bytes); ``--from-records FILE`` prints the table from such a file instead of measuring.
The first record of a file (``"kind": "run"``) says when, where and under what load the
run was made; ``tools/tables.py`` regenerates the tables of ``docs/`` from the records
committed under ``docs/results/``.
"""

from __future__ import annotations

import argparse
import datetime
import gzip
import json
import os
import platform
import subprocess
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any, TypeVar

T = TypeVar("T")
Record = dict[str, Any]

RUN = "run"
"""The ``kind`` of a file's first record, the one that describes the run."""


def timed(function: Callable[[], T], repeat: int = 1) -> tuple[T, float]:
    """Run ``function`` ``repeat`` times; its last result and the best wall-clock seconds."""
    best = float("inf")
    result: T
    for _ in range(repeat):
        start = time.perf_counter()
        result = function()
        best = min(best, time.perf_counter() - start)
    return result, best


def markdown_table(
    header: Sequence[str], rows: Sequence[Sequence[object]], align: str | None = None
) -> str:
    """A Markdown table; ``align`` (one letter a column, ``l`` or ``r``) writes the
    separator as ``| --- | ---: |``, without it as ``|---|---|``."""
    if align is None:
        separator = "|" + "---|" * len(header)
    else:
        assert len(align) == len(header), (align, header)
        separator = "| " + " | ".join("---:" if a == "r" else "---" for a in align) + " |"
    lines = ["| " + " | ".join(header) + " |", separator]
    lines += ["| " + " | ".join(str(cell) for cell in row) + " |" for row in rows]
    return "\n".join(lines)


def write_jsonl_gz(path: Path, records: Iterable[Record]) -> None:
    """Write ``records`` as JSON lines to a gzip file whose bytes depend on them alone
    (no file name or time in the gzip header)."""
    text = "".join(json.dumps(r, ensure_ascii=False, separators=(",", ":")) + "\n" for r in records)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("wb") as raw, gzip.GzipFile(filename="", mode="wb", fileobj=raw, mtime=0) as out:
        out.write(text.encode("utf-8"))


def read_jsonl_gz(path: Path) -> list[Record]:
    """The records of a file :func:`write_jsonl_gz` wrote (or any gzip of JSON lines)."""
    with gzip.open(path, "rt", encoding="utf-8") as lines:
        return [json.loads(line) for line in lines if line.strip()]


def _commit() -> str | None:
    try:
        found = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            capture_output=True,
            text=True,
            check=True,
            cwd=Path(__file__).parent,
        )
    except (OSError, subprocess.CalledProcessError):
        return None
    return found.stdout.strip() or None


def run_record(script: str) -> Record:
    """The first record of a run: its command, date (UTC), commit, machine and the load
    average when it started (the machines are shared; a ratio is comparable across
    loads, an absolute time is not)."""
    return {
        "kind": RUN,
        "command": " ".join(["python", f"bench/{script}", *sys.argv[1:]]),
        "date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d"),
        "commit": _commit(),
        "python": platform.python_version(),
        "machine": platform.processor() or platform.machine(),
        "cpus": os.cpu_count(),
        "load_average": [round(x, 2) for x in os.getloadavg()],
    }


def add_record_options(parser: argparse.ArgumentParser) -> None:
    """``--records FILE`` (write the measurements) and ``--from-records FILE`` (print the
    table from a file of them, measuring nothing)."""
    parser.add_argument("--records", type=Path, help="write the measurements here (.jsonl.gz)")
    parser.add_argument(
        "--from-records", type=Path, help="print the table from these records; measure nothing"
    )


def measurements(records: Sequence[Record], kind: str | None = None) -> list[Record]:
    """The records of one ``kind`` (all but the run's own record when ``kind`` is None)."""
    if kind is None:
        return [r for r in records if r.get("kind") != RUN]
    return [r for r in records if r.get("kind") == kind]
