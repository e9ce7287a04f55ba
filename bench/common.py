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
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TypeVar

from reduction_lab import records

T = TypeVar("T")
S = TypeVar("S")
Record = records.Record

RUN = records.RUN
read_jsonl_gz = records.read_jsonl_gz
write_jsonl_gz = records.write_jsonl_gz


def timed(function: Callable[[], T], repeat: int = 1) -> tuple[T, float]:
    """Run ``function`` ``repeat`` times; its last result and the best wall-clock seconds."""
    best = float("inf")
    result: T
    for _ in range(repeat):
        start = time.perf_counter()
        result = function()
        best = min(best, time.perf_counter() - start)
    return result, best


def timed_fresh(
    make: Callable[[], S], function: Callable[[S], T], repeat: int = 1
) -> tuple[T, float]:
    """:func:`timed` of ``function(make())``, a new ``make()`` for each run, untimed: no
    run finds what an earlier one cached on its input (the engine keeps a program's rule
    plans), so each is timed as a user's first call is."""
    best = float("inf")
    result: T
    for _ in range(repeat):
        value = make()
        start = time.perf_counter()
        result = function(value)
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


def run_record(script: str) -> Record:
    """The first record of a run of ``bench/SCRIPT`` with this process's arguments."""
    return records.run_record(
        " ".join(["python", f"bench/{script}", *sys.argv[1:]]), Path(__file__).parent
    )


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
