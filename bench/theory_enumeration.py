"""Exhaustive scopes: their sizes, the enumeration's speed, and inputs/s against the sampler.

Usage: python bench/theory_enumeration.py [--budget SECONDS] [--scope NAME ...]
                                          [--count-scope NAME ...] [--claim NAME ...]
                                          [--samples N] [--records FILE]
                                          [--from-records FILE]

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
to run). ``--records FILE`` writes the measurements, ``--from-records FILE`` prints the
tables of a run's records without measuring.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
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


def scope_records(scopes: list[Scope]) -> list[Record]:
    records: list[Record] = []
    for scope in scopes:
        estimate = estimate_programs(scope)
        record: Record = {"kind": "scope", "scope": scope.name, "estimate": estimate}
        if estimate <= MAX_COUNTED:
            programs, pairs, seconds = counts(scope, reduce=True)
            plain_programs, plain_pairs, _ = counts(scope, reduce=False)
            record |= {
                "programs": programs,
                "plain_programs": plain_programs,
                "pairs": pairs,
                "plain_pairs": plain_pairs,
                "seconds": seconds,
            }
        records.append(record)
    return records


def scope_cells(r: Record) -> list[object]:
    if "programs" not in r:  # too many to count
        return [r["scope"], f"≥ {r['estimate']:,}", "", "", "", f"{r['estimate']:,}", ""]
    return [
        f"`{r['scope']}`",
        f"{r['programs']:,}",
        f"{r['plain_programs']:,}",
        f"{r['pairs']:,}",
        f"{r['plain_pairs']:,}",
        f"{r['estimate']:,}",
        f"{r['pairs'] / r['seconds']:,.0f}",
    ]


def claim_records(
    scopes: list[Scope], claims: list[str], samples: int, deadline: float
) -> list[Record]:
    cells = len(claims) * (len(scopes) + 1)

    def share() -> float:
        nonlocal cells
        left = max(0.5, (deadline - time.perf_counter()) / max(1, cells))
        cells -= 1
        return left

    random_run = {}
    for name in claims:
        (sampled,) = run_battery([name], samples, 0, workers=1, time_limit=share())
        random_run[name] = (sampled.samples, sampled.seconds)
    records: list[Record] = []
    for scope in scopes:
        for name in claims:
            (result,) = run_exhaustive([name], scope, None, share())
            records.append(
                {
                    "kind": "claim",
                    "scope": scope.name,
                    "claim": name,
                    "planned": result.coverage.planned,
                    "unit": str(result.coverage.unit),
                    "decided": result.samples,
                    "verdict": str(result.verdict),
                    "seconds": result.seconds,
                    "random_samples": random_run[name][0],
                    "random_seconds": random_run[name][1],
                }
            )
    return records


def claim_cells(r: Record) -> list[object]:
    rate = r["decided"] / r["seconds"] if r["seconds"] else 0.0
    random_rate = r["random_samples"] / r["random_seconds"] if r["random_seconds"] else 0.0
    unknown = r["verdict"] == str(ClaimVerdict.UNKNOWN)
    return [
        f"`{r['scope']}`",
        f"`{r['claim']}`",
        f"{r['planned']:,} {r['unit']}",
        f"{r['decided']:,}",
        "cut (unknown)" if unknown else r["verdict"],
        f"{rate:,.1f}",
        f"{random_rate:,.1f}",
        f"{rate / random_rate:.2f}" if random_rate else "nan",
    ]


SCOPE_HEADER = ["scope", "programs", "programs (no reduction)", "pairs", "pairs (no reduction)"]
SCOPE_HEADER += ["estimate", "enumeration pairs/s"]
CLAIM_HEADER = ["scope", "claim", "inputs", "decided", "verdict", "exhaustive inputs/s"]
CLAIM_HEADER += ["random samples/s", "ratio"]


def scopes_table(records: Sequence[Record]) -> str:
    """The table of scopes of ``docs/benchmarks.md`` from a run's records."""
    rows = [scope_cells(r) for r in measurements(records, "scope")]
    return markdown_table(SCOPE_HEADER, rows, align="lrrrrrr")


def claims_table(records: Sequence[Record]) -> str:
    """The table of claims of ``docs/benchmarks.md`` from a run's records."""
    rows = [claim_cells(r) for r in measurements(records, "claim")]
    return markdown_table(CLAIM_HEADER, rows, align="llrrlrrr")


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--budget", type=float, default=150.0, help="seconds for everything")
    parser.add_argument("--scope", action="append", default=None)
    parser.add_argument("--count-scope", action="append", default=None)
    parser.add_argument("--samples", type=int, default=200)
    parser.add_argument("--claim", action="append", default=None)
    add_record_options(parser)
    args = parser.parse_args()
    if args.from_records:
        records = read_jsonl_gz(args.from_records)
        print(scopes_table(records) + "\n\n" + claims_table(records))
        return
    deadline = time.perf_counter() + args.budget
    scopes = [parse_scope(s) for s in (args.scope or ["tiny", "small"])]
    counted = [parse_scope(s) for s in (args.count_scope or list(SCOPES))]
    runnable, _skipped = split(args.claim or list(CLAIMS))
    claims = [claim.name for claim, _kind in runnable]
    records = [run_record("theory_enumeration.py"), *scope_records(counted)]
    records += claim_records(scopes, claims, args.samples, deadline)
    if args.records:
        write_jsonl_gz(args.records, records)
    print(f"`python {' '.join(['bench/theory_enumeration.py', *sys.argv[1:]])}`")
    machine = platform.processor() or platform.machine()
    print(f"({machine}, {os.cpu_count()} CPUs, Python {platform.python_version()}; one core)")
    print()
    print(scopes_table(records))
    print()
    print(claims_table(records))
    print()
    print(
        "A cut row decided the scope's first (smallest) inputs only, in its share of the "
        "budget: its rate is theirs. The random samples are the claims' own (up to 4 rules, "
        "three biases), larger than a scope's on average."
    )


if __name__ == "__main__":
    main()
