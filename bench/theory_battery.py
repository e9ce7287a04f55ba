"""Samples per second of each claim of the theory battery, with 1 and 2 workers.

Usage: python bench/theory_battery.py [--samples N] [--planning-samples M] [--seed S]
                                     [--claim NAME ...] [--together] [--records FILE]
                                     [--from-records FILE]

Prints a Markdown table (claim, samples, samples/s with 1 worker, with 2 workers,
speed-up). Both runs of a claim use the same seed and samples, in the same
process, one right after the other, so the ratio is meaningful on the machine
at hand; the absolute figures are not. ``--claim`` restricts the table to some
claims; ``--together`` adds a row for the selected claims run as one battery (as
``reduction-lab verify`` runs them: a family's claims share each sample).
``--records FILE`` writes the measurements (samples and seconds of each run);
``--from-records FILE`` prints the table of such a file without measuring.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
from collections.abc import Sequence
from pathlib import Path

from reduction_lab.theory.battery import run_battery
from reduction_lab.theory.claims import CLAIMS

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

PLANNING = {"skeleton-property", "skeleton-property-repaired", "planning-reduction-property"}


def measure(names: list[str], samples: int, seed: int, label: str, fixed: bool) -> Record:
    """One row: the same claims, seed and samples with 1 worker and then with 2."""
    ones = run_battery(names, samples, seed, workers=1)
    twos = run_battery(names, samples, seed, workers=2)
    assert [(r.verdict, r.failures) for r in ones] == [(r.verdict, r.failures) for r in twos]
    return {
        "claim": label,
        "fixed": fixed,
        "samples": 1 if fixed else (ones[0].samples if len(names) == 1 else samples),
        "seconds_1": sum(r.seconds for r in ones),
        "seconds_2": sum(r.seconds for r in twos),
    }


def cells(r: Record) -> list[object]:
    rate1, rate2 = r["samples"] / r["seconds_1"], r["samples"] / r["seconds_2"]
    if r["fixed"]:
        return [r["claim"], 1, f"{rate1:.1f}", f"{rate2:.1f}", "(one sample)"]
    return [r["claim"], r["samples"], f"{rate1:.2f}", f"{rate2:.2f}", f"{rate2 / rate1:.2f}×"]


def table(records: Sequence[Record]) -> str:
    """The table of a run's records."""
    header = ["claim", "samples", "samples/s (1 worker)", "samples/s (2 workers)", "speed-up"]
    return markdown_table(header, [cells(r) for r in measurements(records)], align="lrrrr")


def merged(*runs: Sequence[Record]) -> list[Record]:
    """The rows of several runs' records as one table's: a claim measured again by a
    later run takes the later row, in the place of the first (so a run of every claim
    with few planning samples and one of the planning claims with more give one table)."""
    rows: dict[str, Record] = {}
    for run in runs:
        for row in measurements(run):
            rows[row["claim"]] = row
    return list(rows.values())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=400)
    parser.add_argument("--planning-samples", type=int, default=40)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--claim", action="append", choices=sorted(CLAIMS), default=None)
    parser.add_argument("--together", action="store_true")
    add_record_options(parser)
    args = parser.parse_args()
    if args.from_records:
        print(table(read_jsonl_gz(args.from_records)))
        return
    selected = args.claim or list(CLAIMS)
    records = [run_record("theory_battery.py")]
    for name in selected:
        samples = args.planning_samples if name in PLANNING else args.samples
        records.append(measure([name], samples, args.seed, name, CLAIMS[name].fixed))
    if args.together:
        samples = max(args.planning_samples if n in PLANNING else args.samples for n in selected)
        label = " + ".join(selected) + " (together)"
        records.append(measure(selected, samples, args.seed, label, False))
    if args.records:
        write_jsonl_gz(args.records, records)
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs")
    print()
    print(table(records))


if __name__ == "__main__":
    main()
