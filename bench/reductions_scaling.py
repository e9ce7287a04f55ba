"""Benchmark: the SAT checks against the brute-force references, as the number of answer sets grows.

Family ``choices(n)``: n independent choices, 2^n answer sets of Π and 2^(n-1) of
Π|_D, where D = {1..n} drops the constant z that the support of a constraint
needs::

    d(1..n). e(z). {c(X)} :- d(X). good(X) :- e(X). :- c(1), not good(z).

Π|_D keeps the ground constraint but loses ``good(z) :- e(z)``, so its answer
sets are those without c(1); every one of them extends (admissible and
loop-admissible hold; safe holds too, the choice-free answer set of Π|_D is in
every answer set of Π).

Family ``chains(n)``: n independent choices, and a positive chain through the
constant z that Π|_D lacks (condition 2 fails; admissible holds).

Family ``late-failure(n)``: n independent choices; Π kills the one answer set with
every c(i) true (``kill :- k(n), e(X).`` needs X = z), Π|_D keeps it: admissible
fails, and its only witness is one answer set of Π|_D among 2^n.

Run: ``python bench/reductions_scaling.py [--max-n 40] [--brute-max-n 10] [--records FILE]``
(``--from-records FILE`` prints the table of a run's records instead).
Prints a Markdown table: per n, seconds of the brute-force reference and of the
SAT checks for admissible + safe (same process, same ground programs), their
ratio and SAT calls, then the seconds and SAT calls of the loop-admissibility
check (its brute force tries every I′, 2^|atoms|, and is only run in the tests).
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from clingo import Number

from reduction_lab.reductions import (
    PAPER_PROPERTIES,
    brute_force_admissible,
    brute_force_safe,
    check_instance,
    prepare_instance,
)
from reduction_lab.syntax import parse_program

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


def choices(n: int) -> str:
    return f"d(1..{n}). e(z). {{c(X)}} :- d(X). good(X) :- e(X). :- c(1), not good(z)."


def chains(n: int) -> str:
    return (
        f"d(1..{n}). e(z). {{c(X)}} :- d(X). "
        "p(X) :- c(X), d(X). p(X) :- q(X), d(X). q(X) :- p(X), d(X). q(z) :- p(1). p(1) :- q(z)."
    )


def late_failure(n: int) -> str:
    return (
        f"d(1..{n}). e(z). {{c(X)}} :- d(X). k(1) :- c(1). k(X+1) :- k(X), c(X+1), d(X+1). "
        f"kill :- k({n}), e(X). :- kill."
    )


FAMILIES = {"choices": choices, "chains": chains, "late-failure": late_failure}


def measure(family: str, n: int, brute: bool) -> Record:
    program = parse_program(FAMILIES[family](n))
    instance = prepare_instance(program, [Number(i) for i in range(1, n + 1)])
    start = time.perf_counter()
    report = check_instance(instance, PAPER_PROPERTIES[:2])
    fast = time.perf_counter() - start
    start = time.perf_counter()
    loop = check_instance(instance, PAPER_PROPERTIES[2:])
    loop_seconds = time.perf_counter() - start
    row: Record = {
        "family": family,
        "n": n,
        "fast_s": fast,
        "sat_calls": report.sat_calls,
        "verdicts": "/".join(str(r.verdict) for r in report.results + loop.results),
        "loop_s": loop_seconds,
        "loop_sat_calls": loop.sat_calls,
        "brute_s": None,
    }
    if brute:
        start = time.perf_counter()
        expected = [
            brute_force_admissible(instance).verdict,
            brute_force_safe(instance).verdict,
        ]
        row["brute_s"] = time.perf_counter() - start
        got = [r.verdict for r in report.results]
        assert got == expected, (family, n, got, expected)
    return row


HEADER = [
    "family",
    "n",
    "answer sets of Π",
    "brute force (s)",
    "SAT (s)",
    "ratio",
    "SAT calls",
    "loop-admissible (s)",
    "its SAT calls",
    "verdicts",
]


def cells(row: Record) -> list[object]:
    brute = row["brute_s"]
    return [
        row["family"],
        row["n"],
        f"2^{row['n']}",
        f"{brute:.3f}" if brute is not None else "–",
        f"{row['fast_s']:.3f}",
        f"{brute / row['fast_s']:.1f}×" if brute is not None else "–",
        row["sat_calls"],
        f"{row['loop_s']:.3f}",
        row["loop_sat_calls"],
        row["verdicts"],
    ]


def table(records: Sequence[Record]) -> str:
    """The table of ``docs/benchmarks.md`` from a run's records."""
    return markdown_table(HEADER, [cells(r) for r in measurements(records)])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-n", type=int, default=40)
    parser.add_argument("--brute-max-n", type=int, default=10)
    add_record_options(parser)
    arguments = parser.parse_args()
    if arguments.from_records:
        print(table(read_jsonl_gz(arguments.from_records)))
        return
    records = [run_record("reductions_scaling.py")]
    sizes = sorted({*range(2, 13, 2), *range(16, arguments.max_n + 1, 8)})
    for family in FAMILIES:
        for n in sizes:
            if n <= arguments.max_n:
                records.append(measure(family, n, brute=n <= arguments.brute_max_n))
    if arguments.records:
        write_jsonl_gz(arguments.records, records)
    print(table(records))


if __name__ == "__main__":
    main()
