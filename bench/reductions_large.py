"""Benchmark: all three checks on programs with ~10^4 ground rules and a handful of answer sets.

``reach(n)``: reachability along a chain of n objects under three modes (three
answer sets); Π|_HU(Π) has ≈ 2n² rules (exact grounding instantiates every pair).
D keeps the first half of the objects: admissible and safe hold, condition 2 of
loop-admissibility fails (the reach atoms form one SCC through the dropped ones).

``pairs(n)``: items, a three-way mode choice, and a pair relation over held items;
≈ n² rules. D keeps half the items: all three properties hold, so every check runs
its CEGAR loop to the end.

Run: ``python bench/reductions_large.py [--n-reach 70] [--n-pairs 140] [--records FILE]``.
Prints, per program, the ground sizes, the grounding time and each property's verdict,
seconds and SAT calls (``--from-records FILE``: from a run's records, measuring nothing).
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from clingo import Function, Number, Symbol

from reduction_lab.reductions import PAPER_PROPERTIES, check_instance, prepare_instance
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


def reach(n: int) -> tuple[str, list[Symbol]]:
    text = (
        f"obj(1..{n}). edge(X,X+1) :- obj(X), obj(X+1). 1 {{ mode(m1); mode(m2); mode(m3) }} 1.\n"
        "reach(1) :- mode(m1). reach(2) :- mode(m2).\n"
        "reach(Y) :- reach(X), link(X,Y). link(X,Y) :- edge(X,Y).\n"
        "blocked(X) :- obj(X), not reach(X), mode(m3).\n"
    )
    domain = [Function(m) for m in ("m1", "m2", "m3")] + [Number(i) for i in range(1, n // 2 + 1)]
    return text, domain


def pairs(n: int) -> tuple[str, list[Symbol]]:
    text = (
        f"item(1..{n}). 1 {{ mode(m1); mode(m2); mode(m3) }} 1.\n"
        "chosen(I) :- item(I), mode(m1), I < 10. chosen(I) :- item(I), mode(m2), I < 5.\n"
        "holds(I) :- item(I), chosen(I).\n"
        "pair(I,J) :- holds(I), holds(J), I < J.\n"
    )
    domain = [Function(m) for m in ("m1", "m2", "m3")] + [Number(i) for i in range(1, n // 2 + 1)]
    return text, domain


def measure(name: str, text: str, domain: list[Symbol]) -> Record:
    """One program's measurements: its ground sizes, grounding and checking seconds, and
    each property's verdict, seconds and SAT calls."""
    start = time.perf_counter()
    instance = prepare_instance(parse_program(text), domain)
    grounding = time.perf_counter() - start
    start = time.perf_counter()
    report = check_instance(instance, PAPER_PROPERTIES)
    total = time.perf_counter() - start
    return {
        "program": name,
        "full_rules": len(instance.full),
        "reduced_rules": len(instance.reduced),
        "universe": len(instance.universe),
        "domain": len(instance.domain),
        "grounding_s": grounding,
        "checks_s": total,
        "properties": [
            {
                "property": str(result.property),
                "verdict": str(result.verdict),
                "seconds": result.seconds,
                "sat_calls": result.sat_calls,
            }
            for result in report.results
        ],
    }


def section(r: Record) -> str:
    rows = [
        [p["property"], p["verdict"], f"{p['seconds']:.2f}", p["sat_calls"]]
        for p in r["properties"]
    ]
    return "\n".join(
        [
            f"#### {r['program']}: {r['full_rules']} ground rules (Π|_HU(Π)), "
            f"{r['reduced_rules']} (Π|_D), |HU| = {r['universe']}, |D| = {r['domain']}",
            f"grounding both: {r['grounding_s']:.2f} s; the three checks: {r['checks_s']:.2f} s",
            "",
            markdown_table(["property", "verdict", "seconds", "SAT calls"], rows),
        ]
    )


def table(records: Sequence[Record]) -> str:
    """The sections of ``docs/benchmarks.md`` from a run's records, one per program."""
    return "\n\n".join(section(r) for r in measurements(records))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n-reach", type=int, default=70)
    parser.add_argument("--n-pairs", type=int, default=140)
    add_record_options(parser)
    arguments = parser.parse_args()
    if arguments.from_records:
        print(table(read_jsonl_gz(arguments.from_records)))
        return
    records = [
        run_record("reductions_large.py"),
        measure(f"reach({arguments.n_reach})", *reach(arguments.n_reach)),
        measure(f"pairs({arguments.n_pairs})", *pairs(arguments.n_pairs)),
    ]
    if arguments.records:
        write_jsonl_gz(arguments.records, records)
    print(table(records))


if __name__ == "__main__":
    main()
