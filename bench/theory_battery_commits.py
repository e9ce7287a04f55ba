"""One claim of the theory battery, samples per second, at several commits side by side.

    python bench/theory_battery_commits.py --install COMMIT=PYTHON [--install ...]
        [--claim NAME] [--samples N] [--seed S] [--records FILE]
    python bench/theory_battery_commits.py --from-records FILE

Each ``--install`` names a commit and the interpreter of a frozen install of it (a venv
with ``pip install`` of that commit's tree, so that no edit can change what it runs).
For each, in the order given, a child process of that interpreter runs the claim with 1
worker and then with 2 (the battery's own ``run_battery``, an interface every commit
since the battery has), and prints its seconds; this process writes the records, so an
old commit needs nothing of today's tree. Same claim, seed and samples everywhere, one
commit after the other: the ratios between rows are the measurement, not the figures.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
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

# What the child runs, with the commit's own package (its arguments: claim, samples, seed).
CHILD = """
import json, sys
from reduction_lab.theory.battery import run_battery
claim, samples, seed = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
ones = run_battery([claim], samples, seed, workers=1)
twos = run_battery([claim], samples, seed, workers=2)
assert [(r.verdict, r.failures) for r in ones] == [(r.verdict, r.failures) for r in twos]
print(json.dumps({"samples": ones[0].samples, "verdict": str(ones[0].verdict),
                  "seconds_1": sum(r.seconds for r in ones),
                  "seconds_2": sum(r.seconds for r in twos)}))
"""


def measure(commit: str, python: str, claim: str, samples: int, seed: int) -> Record:
    """One row: the claim at ``commit``, run by its install's ``python``."""
    ran = subprocess.run(
        [python, "-c", CHILD, claim, str(samples), str(seed)],
        capture_output=True,
        text=True,
        check=False,
    )
    if ran.returncode != 0:
        last = (ran.stderr.strip().splitlines() or ["no output"])[-1]
        raise SystemExit(f"bench/theory_battery_commits.py: {commit} ({python}): {last}")
    return {"commit": commit, "claim": claim, **json.loads(ran.stdout.strip().splitlines()[-1])}


def table(records: Sequence[Record]) -> str:
    """The table of docs/benchmarks.md from a run's records."""
    header = ["commit", "samples/s (1 worker)", "samples/s (2 workers)"]
    rows = [
        [r["commit"], *(f"{r['samples'] / r[f'seconds_{n}']:.2f}" for n in (1, 2))]
        for r in measurements(records)
    ]
    return markdown_table(header, rows, align="lrr")


def _install(text: str) -> tuple[str, str]:
    commit, separator, python = text.partition("=")
    if not separator or not commit or not python:
        raise argparse.ArgumentTypeError(f"{text!r}: expected COMMIT=PYTHON")
    if not Path(python).is_file():
        raise argparse.ArgumentTypeError(f"{python}: no such interpreter")
    return commit, python


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--install", type=_install, action="append", default=[])
    parser.add_argument("--claim", default="planning-reduction-property")
    parser.add_argument("--samples", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    add_record_options(parser)
    args = parser.parse_args()
    if args.from_records:
        print(table(read_jsonl_gz(args.from_records)))
        return
    if not args.install:
        parser.error("--install COMMIT=PYTHON is required (unless --from-records)")
    records = [run_record("theory_battery_commits.py")]
    for commit, python in args.install:
        records.append(measure(commit, python, args.claim, args.samples, args.seed))
    if args.records:
        write_jsonl_gz(args.records, records)
    print(table(records))


if __name__ == "__main__":
    main()
