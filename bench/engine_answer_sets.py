"""Answer-set benchmark: the SAT oracle (completion + lazy loop formulas) versus clingo.

    python bench/engine_answer_sets.py [--quick] [--records FILE] [--from-records FILE]

For each program: time to enumerate every answer set with clingo (the baseline) and with
the SAT oracle in the same process, their ratio, and the number of loop formulas the lazy
(ASSAT) method added against the number of loops G_Π has (counted up to a cap).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from functools import partial
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from clingo import Symbol
from common import (
    Record,
    add_record_options,
    markdown_table,
    measurements,
    read_jsonl_gz,
    run_record,
    timed_fresh,
    write_jsonl_gz,
)

from reduction_lab.dependency_graph import dependency_graph, strongly_connected_components
from reduction_lab.generators import random_program
from reduction_lab.ground_program import GroundProgram
from reduction_lab.grounding import ground
from reduction_lab.loops import count_loops
from reduction_lab.semantics import AnswerSetSolver, clingo_answer_sets
from reduction_lab.syntax import parse_program

LOOP_CAP = 20_000  # the enumeration is exact up to this many loops


def complete_loop(n: int) -> str:
    """p(i) :- p(j) for all i != j, and p(0) supported by a choice: 2^n loops in all.

    The completion has the model "every p true, r false", which only the loop formula of
    {p(0..n-1)} excludes; the answer sets are {} and {r, p(0), ..., p(n-1)}."""
    rules = [f"p({i}) :- p({j})." for i in range(n) for j in range(n) if i != j]
    return "\n".join([*rules, "{ r }.", "p(0) :- r."])


def ring_with_choices(n: int) -> str:
    """A ring of positive dependencies with chords, each atom also supported by a choice."""
    rules = [f"p({i}) :- p({(i + 1) % n})." for i in range(n)]
    rules += [f"p({i}) :- p({(i + 3) % n})." for i in range(0, n, 2)]
    rules += [
        f"{{ s({i}) }}. p({i}) :- s({i}), not b({i}). b({i}) :- not p({i})." for i in range(0, n, 4)
    ]
    rules += [":- s(I), s(J), I < J."]  # at most one choice: a handful of answer sets
    return "\n".join(rules)


def loops_of(program) -> tuple[int, bool]:
    graph = dependency_graph(program)
    total, complete = 0, True
    for component in strongly_connected_components(graph):
        count, done = count_loops(graph, component, limit=LOOP_CAP - total)
        total += count
        complete = complete and done
        if not complete:
            break
    return total, complete


def measure(name: str, make: Callable[[], GroundProgram]) -> Record:
    """One program's measurements: enumeration seconds of both, SAT calls, loops; each
    run on a ground program made for it by ``make`` (untimed), as a user's first call."""
    answers_clingo, clingo_seconds = timed_fresh(
        make, lambda program: list(clingo_answer_sets(program)), repeat=3
    )

    def by_sat(program: GroundProgram) -> tuple[list[frozenset[Symbol]], int, int]:
        with AnswerSetSolver(program) as solver:
            return list(solver.answer_sets()), solver.loop_formulas_added, solver.sat_calls

    (answers_sat, added, calls), sat_seconds = timed_fresh(make, by_sat, repeat=3)
    assert sorted(map(sorted, answers_sat)) == sorted(map(sorted, answers_clingo))
    program = make()
    loops, complete = loops_of(program)
    return {
        "program": name,
        "ground_rules": len(program),
        "answer_sets": len(answers_clingo),
        "clingo_s": clingo_seconds,
        "sat_s": sat_seconds,
        "sat_calls": calls,
        "loop_formulas": added,
        "loops": loops,
        "loops_complete": complete,
    }


HEADER = [
    "program",
    "ground rules",
    "answer sets",
    "clingo ms",
    "SAT ms",
    "SAT / clingo",
    "SAT calls",
    "loop formulas added",
    "loops in G_Π",
]


def cells(r: Record) -> list[object]:
    return [
        r["program"],
        r["ground_rules"],
        r["answer_sets"],
        f"{r['clingo_s'] * 1000:.1f}",
        f"{r['sat_s'] * 1000:.1f}",
        f"{r['sat_s'] / r['clingo_s']:.1f}×",
        r["sat_calls"],
        r["loop_formulas"],
        f"{r['loops']:,}" if r["loops_complete"] else f"> {r['loops']:,}",
    ]


def table(records: Sequence[Record]) -> str:
    """The table of ``docs/benchmarks.md`` from a run's records."""
    return markdown_table(HEADER, [cells(r) for r in measurements(records)])


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="the smallest programs only")
    add_record_options(parser)
    arguments = parser.parse_args()
    if arguments.from_records:
        print(table(read_jsonl_gz(arguments.from_records)))
        return
    quick = arguments.quick
    records = [run_record("engine_answer_sets.py")]
    for n in [4, 8, 12] if quick else [4, 8, 12, 16, 20]:
        records.append(
            measure(f"complete loop n={n}", partial(ground, parse_program(complete_loop(n))))
        )
    for n in [8, 16] if quick else [8, 16, 32, 64]:
        records.append(
            measure(
                f"ring with choices n={n}", partial(ground, parse_program(ring_with_choices(n)))
            )
        )
    for seed in range(2 if quick else 6):
        positive = random_program(seed, "positive", max_rules=8, max_constants=4)
        records.append(measure(f"random positive seed={seed}", partial(ground, positive)))
    for seed in range(2 if quick else 4):
        negative = random_program(seed, "negative", max_rules=8, max_constants=4)
        records.append(measure(f"random negative seed={seed}", partial(ground, negative)))
    if arguments.records:
        write_jsonl_gz(arguments.records, records)
    print(table(records))


if __name__ == "__main__":
    main()
