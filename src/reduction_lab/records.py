"""The per-row records behind a table: gzipped JSON lines whose bytes depend on the rows
alone, opened by a record of the run that made them.

The benchmarks (``bench/``) and the measures that live in the package (SGR's accuracy)
write their rows with ``--records FILE``; the first record (``"kind": "run"``) says when,
where and under what load the run was made, since these machines are shared and an
absolute time is only comparable at equal load. ``tools/tables.py`` regenerates the tables
of ``docs/`` from the files committed under ``docs/results/``.
"""

from __future__ import annotations

import datetime
import gzip
import json
import os
import platform
import subprocess
from collections.abc import Iterable
from pathlib import Path
from typing import Any

__all__ = ["RUN", "Record", "commit", "read_jsonl_gz", "run_record", "write_jsonl_gz"]

Record = dict[str, Any]

RUN = "run"
"""The ``kind`` of a file's first record, the one that describes the run."""


def commit(where: Path | None = None) -> str | None:
    """The short hash of the checkout's HEAD (``where``: a path inside it; by default this
    package's own), with ``+dirty`` when tracked files differ from it, or ``None`` outside
    a git checkout (an installed package)."""
    folder = where or Path(__file__).parent
    try:
        found = _git(folder, "rev-parse", "--short", "HEAD")
        changed = _git(folder, "status", "--porcelain", "--untracked-files=no")
    except (OSError, subprocess.CalledProcessError):
        return None
    return (found + "+dirty" if changed else found) or None


def _git(folder: Path, *arguments: str) -> str:
    return subprocess.run(
        ["git", *arguments], capture_output=True, text=True, check=True, cwd=folder
    ).stdout.strip()


def run_record(command: str, where: Path | None = None) -> Record:
    """The first record of a run: its ``command``, the date (UTC), the commit, the machine
    and the load average when it started."""
    return {
        "kind": RUN,
        "command": command,
        "date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d"),
        "commit": commit(where),
        "python": platform.python_version(),
        "machine": platform.processor() or platform.machine(),
        "cpus": os.cpu_count(),
        "load_average": [round(x, 2) for x in os.getloadavg()],
    }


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
