"""Samples per second of each claim of the theory battery, with 1 and 2 workers.

Usage: python bench/theory_battery.py [--samples N] [--planning-samples M] [--seed S]
                                     [--claim NAME ...] [--together]

Prints a Markdown table (claim, samples, samples/s with 1 worker, with 2 workers,
speed-up). Both runs of a claim use the same seed and samples, in the same
process, one right after the other, so the ratio is meaningful on the machine
at hand; the absolute figures are not. ``--claim`` restricts the table to some
claims; ``--together`` adds a row for the selected claims run as one battery (as
``reduction-lab verify`` runs them: a family's claims share each sample).
"""

from __future__ import annotations

import argparse
import os
import platform

from reduction_lab.theory.battery import run_battery
from reduction_lab.theory.claims import CLAIMS

PLANNING = {"skeleton-property", "skeleton-property-repaired", "planning-reduction-property"}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=400)
    parser.add_argument("--planning-samples", type=int, default=40)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--claim", action="append", choices=sorted(CLAIMS), default=None)
    parser.add_argument("--together", action="store_true")
    args = parser.parse_args()
    selected = args.claim or list(CLAIMS)
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs")
    print()
    print("| claim | samples | samples/s (1 worker) | samples/s (2 workers) | speed-up |")
    print("| --- | ---: | ---: | ---: | ---: |")
    for name in selected:
        claim = CLAIMS[name]
        samples = args.planning_samples if name in PLANNING else args.samples
        (one,) = run_battery([name], samples, args.seed, workers=1)
        (two,) = run_battery([name], samples, args.seed, workers=2)
        assert (one.verdict, one.failures) == (two.verdict, two.failures)
        if claim.fixed:
            print(f"| {name} | 1 | {1 / one.seconds:.1f} | {1 / two.seconds:.1f} | (one sample) |")
            continue
        rate1, rate2 = one.samples / one.seconds, two.samples / two.seconds
        print(f"| {name} | {one.samples} | {rate1:.2f} | {rate2:.2f} | {rate2 / rate1:.2f}× |")
    if args.together:
        samples = max(args.planning_samples if n in PLANNING else args.samples for n in selected)
        ones = run_battery(selected, samples, args.seed, workers=1)
        twos = run_battery(selected, samples, args.seed, workers=2)
        assert [(r.verdict, r.failures) for r in ones] == [(r.verdict, r.failures) for r in twos]
        seconds1, seconds2 = sum(r.seconds for r in ones), sum(r.seconds for r in twos)
        rate1, rate2 = samples / seconds1, samples / seconds2
        label = " + ".join(selected)
        print(
            f"| {label} (together) | {samples} | {rate1:.2f} | {rate2:.2f} | {rate2 / rate1:.2f}× |"
        )


if __name__ == "__main__":
    main()
