"""Benchmark: all three checks on programs with ~10^4 ground rules and a handful of answer sets.

``reach(n)``: reachability along a chain of n objects under three modes (three
answer sets); Π|_HU(Π) has ≈ 2n² rules (exact grounding instantiates every pair).
D keeps the first half of the objects: admissible and safe hold, condition 2 of
loop-admissibility fails (the reach atoms form one SCC through the dropped ones).

``pairs(n)``: items, a three-way mode choice, and a pair relation over held items;
≈ n² rules. D keeps half the items: all three properties hold, so every check runs
its CEGAR loop to the end.

Run: ``python bench/reductions_large.py [--n-reach 70] [--n-pairs 140]``. Prints,
per program, the ground sizes, the grounding time and each property's verdict,
seconds and SAT calls.
"""

from __future__ import annotations

import argparse
import time

from clingo import Function, Number, Symbol

from reduction_lab.reductions import PAPER_PROPERTIES, check_instance, prepare_instance
from reduction_lab.syntax import parse_program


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


def run(name: str, text: str, domain: list[Symbol]) -> None:
    start = time.perf_counter()
    instance = prepare_instance(parse_program(text), domain)
    grounding = time.perf_counter() - start
    start = time.perf_counter()
    report = check_instance(instance, PAPER_PROPERTIES)
    total = time.perf_counter() - start
    print(
        f"### {name}: {len(instance.full)} ground rules (Π|_HU(Π)), {len(instance.reduced)} "
        f"(Π|_D), |HU| = {len(instance.universe)}, |D| = {len(instance.domain)}"
    )
    print(f"grounding both: {grounding:.2f} s; the three checks: {total:.2f} s\n")
    print("| property | verdict | seconds | SAT calls |")
    print("|---|---|---|---|")
    for result in report.results:
        print(
            f"| {result.property} | {result.verdict} | {result.seconds:.2f} | {result.sat_calls} |"
        )
    print()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n-reach", type=int, default=70)
    parser.add_argument("--n-pairs", type=int, default=140)
    arguments = parser.parse_args()
    run(f"reach({arguments.n_reach})", *reach(arguments.n_reach))
    run(f"pairs({arguments.n_pairs})", *pairs(arguments.n_pairs))


if __name__ == "__main__":
    main()
