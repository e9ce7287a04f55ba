"""Grounding benchmark: `exact` versus `clingo` mode, against clingo's own grounding.

    python bench/engine_grounding.py [--quick]

Families: a transitive closure over n nodes, and a planning-like program (objects moved
between places over time, several variables per rule, compound fluents). Each row grounds
the same program three ways in the same process: clingo's own `Control.ground` of the
text (the baseline), our `clingo` mode and our `exact` mode (skipped once it would take
too long), and reports ground rules, seconds, rules per second and the ratio to the
baseline. The dependency graph of the `clingo`-mode program is built and timed too.
"""

from __future__ import annotations

import sys
from pathlib import Path

import clingo

sys.path.insert(0, str(Path(__file__).parent))
from common import markdown_table, timed

from reduction_lab.dependency_graph import dependency_graph, strongly_connected_components
from reduction_lab.errors import GroundingLimitError
from reduction_lab.grounding import ground
from reduction_lab.syntax import parse_program

EXACT_LIMIT = 400_000  # assignments; beyond this exact mode is skipped (it would take minutes)


def transitive_closure(n: int) -> str:
    edges = " ".join(f"e({i},{(i + 1) % n}). e({i},{(i * 7 + 3) % n})." for i in range(n))
    return edges + "\ntc(X,Y) :- e(X,Y).\ntc(X,Z) :- tc(X,Y), e(Y,Z).\n"


def planning(objects: int, horizon: int = 4, places: int = 3) -> str:
    lines = [f"obj(o{i})." for i in range(objects)]
    lines += [f"place(l{j})." for j in range(places)]
    lines += [f"time(1..{horizon}). step(0..{horizon})."]
    lines += [f"h(at(o{i},l{i % places}),0)." for i in range(objects)]
    lines += [
        "1 { occurs(move(O,L),T) : obj(O), place(L) } 1 :- time(T).",
        "h(at(O,L),T) :- occurs(move(O,L),T), obj(O), place(L), time(T).",
        "moved(O,T) :- occurs(move(O,L),T), obj(O), place(L), time(T).",
        "h(at(O,L),T) :- h(at(O,L),T-1), not moved(O,T), obj(O), place(L), time(T).",
        ":- occurs(move(O,L),T), h(at(O,L),T-1), obj(O), place(L), time(T).",
        f"goal :- h(at(o0,l{places - 1}),{horizon}).",
        ":- not goal.",
    ]
    return "\n".join(lines) + "\n"


def clingo_baseline(text: str) -> int:
    control = clingo.Control(["--warn=none"])
    control.add("base", [], text)
    control.ground([("base", [])])
    return sum(1 for _ in control.symbolic_atoms)


def row(family: str, size: int, text: str) -> list[object]:
    program = parse_program(text)
    _atoms, base_seconds = timed(lambda: clingo_baseline(text), repeat=3)
    guarded, clingo_seconds = timed(lambda: ground(program, mode="clingo"))
    _components, graph_seconds = timed(
        lambda: strongly_connected_components(dependency_graph(guarded))
    )
    try:
        exact, exact_seconds = timed(lambda: ground(program, mode="exact", max_rules=EXACT_LIMIT))
        exact_cells = [
            len(exact),
            f"{exact_seconds:.2f}",
            f"{len(exact) / exact_seconds:,.0f}",
            f"{exact_seconds / base_seconds:,.0f}×",
        ]
    except GroundingLimitError:
        exact_cells = ["over limit", "–", "–", "–"]
    return [
        family,
        size,
        f"{base_seconds * 1000:.1f} ms",
        len(guarded),
        f"{clingo_seconds:.2f}",
        f"{len(guarded) / clingo_seconds:,.0f}",
        f"{clingo_seconds / base_seconds:,.0f}×",
        f"{graph_seconds:.2f}",
        *exact_cells,
    ]


def main() -> None:
    quick = "--quick" in sys.argv
    closure_sizes = [20, 40] if quick else [20, 40, 60, 100, 150, 220]
    planning_sizes = [5, 10] if quick else [5, 10, 20, 40, 80, 160]
    rows = [row("transitive closure", n, transitive_closure(n)) for n in closure_sizes]
    rows += [row("planning (objects)", n, planning(n)) for n in planning_sizes]
    header = [
        "family",
        "n",
        "clingo ground (baseline)",
        "clingo-mode rules",
        "s",
        "rules/s",
        "vs baseline",
        "G_Π + SCCs s",
        "exact rules",
        "s",
        "rules/s",
        "vs baseline",
    ]
    print(markdown_table(header, rows))


if __name__ == "__main__":
    main()
