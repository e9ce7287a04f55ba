"""Answer-set benchmark: the SAT oracle (completion + lazy loop formulas) versus clingo.

    python bench/engine_answer_sets.py [--quick]

For each program: time to enumerate every answer set with clingo (the baseline) and with
the SAT oracle in the same process, their ratio, and the number of loop formulas the lazy
(ASSAT) method added against the number of loops G_Π has (counted up to a cap).
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from common import markdown_table, timed

from reduction_lab.dependency_graph import dependency_graph, strongly_connected_components
from reduction_lab.generators import random_program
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


def row(name: str, program) -> list[object]:
    answers_clingo, clingo_seconds = timed(lambda: list(clingo_answer_sets(program)), repeat=3)

    def by_sat():
        with AnswerSetSolver(program) as solver:
            return list(solver.answer_sets()), solver.loop_formulas_added, solver.sat_calls

    (answers_sat, added, calls), sat_seconds = timed(by_sat, repeat=3)
    assert sorted(map(sorted, answers_sat)) == sorted(map(sorted, answers_clingo))
    loops, complete = loops_of(program)
    return [
        name,
        len(program),
        len(answers_clingo),
        f"{clingo_seconds * 1000:.1f}",
        f"{sat_seconds * 1000:.1f}",
        f"{sat_seconds / clingo_seconds:.1f}×",
        calls,
        added,
        f"{loops:,}" if complete else f"> {loops:,}",
    ]


def main() -> None:
    quick = "--quick" in sys.argv
    rows = []
    for n in [4, 8, 12] if quick else [4, 8, 12, 16, 20]:
        rows.append(row(f"complete loop n={n}", ground(parse_program(complete_loop(n)))))
    for n in [8, 16] if quick else [8, 16, 32, 64]:
        rows.append(row(f"ring with choices n={n}", ground(parse_program(ring_with_choices(n)))))
    for seed in range(2 if quick else 6):
        program = ground(random_program(seed, "positive", max_rules=8, max_constants=4))
        rows.append(row(f"random positive seed={seed}", program))
    for seed in range(2 if quick else 4):
        program = ground(random_program(seed, "negative", max_rules=8, max_constants=4))
        rows.append(row(f"random negative seed={seed}", program))
    header = [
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
    print(markdown_table(header, rows))


if __name__ == "__main__":
    main()
