"""Exhaustive scopes: their sizes, the enumeration's speed, and inputs/s against the sampler.

Usage: python bench/theory_enumeration.py [--budget SECONDS] [--scope NAME ...]
                                          [--count-scope NAME ...] [--claim NAME ...]
                                          [--samples N]

Prints Markdown ready for ``docs/benchmarks.md``: the command and the machine, then two
tables. **Scopes**: per scope (``--count-scope``, default the named ones), the programs
and (Π, D) pairs up to isomorphism and without the reduction, the lower-bound estimate
that ``verify --scope`` refuses a scope by, and the enumeration rate (pairs per second,
no claim run). **Claims**: per scope (``--scope``, default tiny and small) and
enumerable claim, each claim alone on one core, the inputs of the scope (pairs, or
programs for a claim about a program alone), how many the exhaustive run decided before
its time share ran out (then the rate is that of the smallest inputs, which come first)
or its first counterexample stopped it, the verdict, the exhaustive inputs per second,
the random sampler's samples per second on the same claim (``run_battery``, one worker,
up to ``--samples`` samples, seed 0), and their ratio. ``--budget`` bounds the whole run
(the counts first, then the time left shared out equally among the measurements still
to run).
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from common import markdown_table

from reduction_lab.generators.enumeration import estimate_programs, pair_numbers
from reduction_lab.generators.scopes import SCOPES, Scope, parse_scope
from reduction_lab.theory.battery import run_battery
from reduction_lab.theory.claims import CLAIMS
from reduction_lab.theory.exhaustive import run_exhaustive, split
from reduction_lab.theory.verdicts import ClaimVerdict

MAX_COUNTED = 2_000_000
"""Scopes estimated above this many programs are not counted (the estimate is shown)."""


def counts(scope: Scope, reduce: bool) -> tuple[int, int, float]:
    """(programs, pairs, seconds) of one pass over the scope's pairs."""
    start = time.perf_counter()
    programs: set[tuple[int, ...]] = set()
    pairs = 0
    for pair in pair_numbers(scope, reduce):
        pairs += 1
        programs.add(pair.program)
    return len(programs), pairs, time.perf_counter() - start


def scope_rows(scopes: list[Scope]) -> list[list[object]]:
    rows: list[list[object]] = []
    for scope in scopes:
        estimate = estimate_programs(scope)
        if estimate > MAX_COUNTED:
            rows.append([scope.name, f"≥ {estimate:,}", "", "", "", f"{estimate:,}", ""])
            continue
        programs, pairs, seconds = counts(scope, reduce=True)
        plain_programs, plain_pairs, _ = counts(scope, reduce=False)
        rows.append(
            [
                f"`{scope.name}`",
                f"{programs:,}",
                f"{plain_programs:,}",
                f"{pairs:,}",
                f"{plain_pairs:,}",
                f"{estimate:,}",
                f"{pairs / seconds:,.0f}",
            ]
        )
    return rows


def claim_rows(
    scopes: list[Scope], claims: list[str], samples: int, deadline: float
) -> list[list[object]]:
    cells = len(claims) * (len(scopes) + 1)

    def share() -> float:
        nonlocal cells
        left = max(0.5, (deadline - time.perf_counter()) / max(1, cells))
        cells -= 1
        return left

    random_rate = {}
    for name in claims:
        (sampled,) = run_battery([name], samples, 0, workers=1, time_limit=share())
        random_rate[name] = sampled.samples / sampled.seconds if sampled.seconds else 0.0
    rows: list[list[object]] = []
    for scope in scopes:
        for name in claims:
            (result,) = run_exhaustive([name], scope, None, share())
            rate = result.samples / result.seconds if result.seconds else 0.0
            verdict = result.verdict
            shown = "cut (unknown)" if verdict is ClaimVerdict.UNKNOWN else str(verdict)
            ratio = rate / random_rate[name] if random_rate[name] else float("nan")
            rows.append(
                [
                    f"`{scope.name}`",
                    f"`{name}`",
                    f"{result.coverage.planned:,} {result.coverage.unit}",
                    f"{result.samples:,}",
                    shown,
                    f"{rate:,.1f}",
                    f"{random_rate[name]:,.1f}",
                    f"{ratio:.2f}",
                ]
            )
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--budget", type=float, default=150.0, help="seconds for everything")
    parser.add_argument("--scope", action="append", default=None)
    parser.add_argument("--count-scope", action="append", default=None)
    parser.add_argument("--samples", type=int, default=200)
    parser.add_argument("--claim", action="append", default=None)
    args = parser.parse_args()
    deadline = time.perf_counter() + args.budget
    scopes = [parse_scope(s) for s in (args.scope or ["tiny", "small"])]
    counted = [parse_scope(s) for s in (args.count_scope or list(SCOPES))]
    runnable, _skipped = split(args.claim or list(CLAIMS))
    claims = [claim.name for claim, _kind in runnable]
    print(f"`python {' '.join(['bench/theory_enumeration.py', *sys.argv[1:]])}`")
    machine = platform.processor() or platform.machine()
    print(f"({machine}, {os.cpu_count()} CPUs, Python {platform.python_version()}; one core)")
    print()
    header = ["scope", "programs", "programs (no reduction)", "pairs", "pairs (no reduction)"]
    header += ["estimate", "enumeration pairs/s"]
    print(markdown_table(header, scope_rows(counted)))
    print()
    header = ["scope", "claim", "inputs", "decided", "verdict", "exhaustive inputs/s"]
    header += ["random samples/s", "ratio"]
    print(markdown_table(header, claim_rows(scopes, claims, args.samples, deadline)))
    print()
    print(
        "A cut row decided the scope's first (smallest) inputs only, in its share of the "
        "budget: its rate is theirs. The random samples are the claims' own (up to 4 rules, "
        "three biases), larger than a scope's on average."
    )


if __name__ == "__main__":
    main()
