"""Start-up benchmark: the wall time of a one-line ``check``, ``ground`` and ``--help``.

    python bench/startup.py [--runs N] [--python PYTHON] [--records FILE]
                            [--from-records FILE]

Each command is a fresh process (``PYTHON -m reduction_lab ...``) on a one-line program
``p(a).``; the baselines ``python -c pass`` and ``python -c "import clingo"`` run in the
same command, interleaved with the others, so that a busy machine slows all rows alike.
The table gives the median and the minimum of N runs and the ratio of the median to
``import clingo``. ``--python`` picks the interpreter (and so the installed tree) to
measure, e.g. a venv holding an older checkout. What is imported, and for how long, is
shown by ``python -X importtime -m reduction_lab check p.lp --domain a``.
``--records FILE`` writes every run's seconds, one record per command; ``--from-records
FILE`` prints the table of such a file without measuring.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from common import (
    Record,
    add_record_options,
    markdown_table,
    measurements,
    read_jsonl_gz,
    run_record,
    write_jsonl_gz,
)

BASELINE = 'python -c "import clingo"'


def commands(python: str, program: Path) -> dict[str, list[str]]:
    """The measured command lines, by the name shown in the table."""
    engine = [python, "-m", "reduction_lab"]
    return {
        "python -c pass": [python, "-c", "pass"],
        'python -c "import clingo"': [python, "-c", "import clingo"],
        "check p.lp --domain a": [*engine, "check", str(program), "--domain", "a"],
        "ground p.lp": [*engine, "ground", str(program)],
        "--help": [*engine, "--help"],
    }


def wall_time(command: list[str]) -> float:
    """Seconds from start to exit of one run (its output discarded, its exit code checked)."""
    start = time.perf_counter()
    completed = subprocess.run(command, capture_output=True, check=False)
    elapsed = time.perf_counter() - start
    if completed.returncode != 0:
        raise SystemExit(f"{' '.join(command)}: exit {completed.returncode}")
    return elapsed


def table(records: Sequence[Record]) -> str:
    """The table of a run's records: per command the median and minimum seconds and the
    median's ratio to the median of ``import clingo``."""
    found = measurements(records, "command")
    baseline = statistics.median(next(r["seconds"] for r in found if r["name"] == BASELINE))
    rows = [
        [
            f"`{r['name']}`",
            f"{statistics.median(r['seconds']):.3f}",
            f"{min(r['seconds']):.3f}",
            f"{statistics.median(r['seconds']) / baseline:.1f}",
        ]
        for r in found
    ]
    return markdown_table(["command", "median s", "min s", "× import clingo"], rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7, help="runs per command (median of N)")
    parser.add_argument("--python", default=sys.executable, help="interpreter to measure")
    add_record_options(parser)
    arguments = parser.parse_args()
    if arguments.from_records:
        print(table(read_jsonl_gz(arguments.from_records)))
        return
    records = [run_record("startup.py")]
    with tempfile.TemporaryDirectory() as directory:
        program = Path(directory) / "p.lp"
        program.write_text("p(a).\n")
        lines = commands(arguments.python, program)
        times: dict[str, list[float]] = {name: [] for name in lines}
        for _ in range(arguments.runs):
            for name, command in lines.items():
                times[name].append(wall_time(command))
    records += [{"kind": "command", "name": n, "seconds": values} for n, values in times.items()]
    if arguments.records:
        write_jsonl_gz(arguments.records, records)
    print(f"{arguments.runs} runs each, {arguments.python}\n")
    print(table(records))


if __name__ == "__main__":
    main()
