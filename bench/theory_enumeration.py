"""Exhaustive scopes: their sizes, the enumeration's speed, and pairs/s against the sampler.

Usage: python bench/theory_enumeration.py [--scope NAME ...] [--seconds T] [--samples N]
                                          [--claim NAME ...]

Prints two Markdown tables. The first gives, per scope, the number of programs up
to isomorphism (and without the reduction), of (Π, D) pairs, the lower-bound
estimate that ``verify --scope`` budgets with, and the seconds to enumerate the
pairs (no claim run). The second gives, per scope and (Π, D) claim, the pairs per
second of the exhaustive run (each claim alone, one core, cut after ``--seconds``:
the rate of the smallest pairs when the cut comes first), its verdict, and the
random sampler's samples per second on the same claim (``run_battery``, one worker,
``--samples`` samples, seed 0) with the ratio exhaustive / random.
"""

from __future__ import annotations

import argparse
import os
import platform
import time

from reduction_lab.generators.enumeration import (
    count_programs,
    estimate_programs,
    pair_numbers,
)
from reduction_lab.generators.scopes import SCOPES, parse_scope
from reduction_lab.theory.battery import run_battery
from reduction_lab.theory.claims import CLAIMS
from reduction_lab.theory.exhaustive import enumerable, run_exhaustive


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scope", action="append", default=None)
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--samples", type=int, default=200)
    parser.add_argument("--claim", action="append", default=None)
    args = parser.parse_args()
    scopes = [parse_scope(s) for s in (args.scope or ["tiny", "small"])]
    claims = args.claim or [name for name, claim in CLAIMS.items() if enumerable(claim)]
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs")
    print()
    print("| scope | programs | programs (no reduction) | pairs | estimate | enumeration s |")
    print("| --- | ---: | ---: | ---: | ---: | ---: |")
    for scope in dict.fromkeys([*SCOPES.values(), *scopes]):
        estimate = estimate_programs(scope)
        if estimate > 2_000_000:
            print(f"| {scope.name} | ≥ {estimate} | | | {estimate} | (not enumerated) |")
            continue
        start = time.perf_counter()
        pairs = sum(1 for _ in pair_numbers(scope))
        seconds = time.perf_counter() - start
        programs, plain = count_programs(scope), count_programs(scope, reduce=False)
        print(f"| {scope.name} | {programs} | {plain} | {pairs} | {estimate} | {seconds:.2f} |")
    print()
    print("| scope | claim | verdict | pairs | pairs/s | random samples/s | ratio |")
    print("| --- | --- | --- | ---: | ---: | ---: | ---: |")
    baseline = {}
    for name in claims:
        (result,) = run_battery([name], args.samples, 0, workers=1)
        baseline[name] = result.samples / result.seconds
    for scope in scopes:
        for name in claims:
            start = time.perf_counter()
            (result,) = run_exhaustive([name], scope, None, args.seconds)
            rate = result.pairs / (time.perf_counter() - start)
            print(
                f"| {scope.name} | {name} | {result.verdict} | {result.pairs} | {rate:.1f} "
                f"| {baseline[name]:.1f} | {rate / baseline[name]:.2f} |"
            )


if __name__ == "__main__":
    main()
