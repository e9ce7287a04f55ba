"""Grounding benchmark: `exact` versus `clingo` mode, against clingo's own grounding.

    python bench/engine_grounding.py [--quick] [--records FILE] [--from-records FILE]

Families: a transitive closure over n nodes, a planning-like program (objects moved
between places over time, several variables per rule, compound fluents), and three real
encodings over bigger instances: clingo's `queens2.lp` (n queens), the Potassco guide's
blocks world `bw.lp` (n blocks, horizon 2n; both from tests/corpus/) and a Towers of
Hanoi in the guide's shape (n disks, 2^n - 1 moves). Each row grounds
the same program three ways in the same process: clingo's own `Control.ground` of the
text (the baseline), our `clingo` mode and our `exact` mode (skipped once it would take
too long), and reports ground rules, seconds, rules per second and the ratio to the
baseline. Beside it, clingo's command-line grounding `clingo --text` of the same text (a
second baseline: the ground program printed, to /dev/null), run in this process through
`clingo_main` and timed around its `ground` call. The dependency graph of the
`clingo`-mode program is built and timed too.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from collections.abc import Sequence
from functools import partial
from pathlib import Path

import clingo
from clingo.application import Application, clingo_main

sys.path.insert(0, str(Path(__file__).parent))
from common import (
    Record,
    add_record_options,
    markdown_table,
    measurements,
    read_jsonl_gz,
    run_record,
    timed,
    timed_fresh,
    write_jsonl_gz,
)

from reduction_lab.dependency_graph import dependency_graph, strongly_connected_components
from reduction_lab.errors import GroundingLimitError
from reduction_lab.ground_program import GroundingMode
from reduction_lab.grounding import ground
from reduction_lab.syntax import parse_program

CORPUS = Path(__file__).parent.parent / "tests" / "corpus"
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


def queens(n: int) -> str:
    """clingo's examples/gringo/queens/queens2.lp with ``#const n`` set to ``n``."""
    text = (CORPUS / "clingo" / "queens2.lp").read_text()
    return text.replace("#const n = 10.", f"#const n = {n}.")


def blocks_world(blocks: int) -> str:
    """The guide's bw.lp over ``blocks`` blocks on the table, horizon 2·blocks, goal: one tower."""
    lines = [(CORPUS / "guide" / "bw.lp").read_text(), f"#const lasttime={2 * blocks}."]
    lines += [f"block(b{i}). on(b{i},table,0)." for i in range(blocks)]
    lines += [f":- not on(b{i},b{i - 1},lasttime)." for i in range(1, blocks)]
    return "\n".join(lines) + "\n"


def hanoi(disks: int) -> str:
    """Towers of Hanoi in the guide's shape (toh.lp), its ``#count`` written as two rules."""
    moves = 2**disks - 1
    return f"""peg(a;b;c). disk(1..{disks}). init_on(1..{disks},a). goal_on(1..{disks},c).
moves({moves}). time(1..{moves}).
1 {{ move(D,P,T) : disk(D), peg(P) }} 1 :- time(T).
move(D,T) :- move(D,P,T).
on(D,P,0) :- init_on(D,P).
on(D,P,T) :- move(D,P,T).
on(D,P,T+1) :- on(D,P,T), not move(D,T+1), time(T+1).
blocked(D-1,P,T+1) :- on(D,P,T), time(T+1).
blocked(D-1,P,T) :- blocked(D,P,T), disk(D).
:- move(D,P,T), blocked(D-1,P,T).
:- move(D,T), on(D,P,T-1), blocked(D,P,T).
:- goal_on(D,P), not on(D,P,M), moves(M).
:- on(D,P,T), on(D,Q,T), P < Q.
placed(D,T) :- on(D,P,T).
:- disk(D), time(T), not placed(D,T).
"""


def clingo_baseline(text: str) -> int:
    control = clingo.Control(["--warn=none"])
    control.add("base", [], text)
    control.ground([("base", [])])
    return sum(1 for _ in control.symbolic_atoms)


class _TextGrounding(Application):
    """clingo's command line run in this process (``clingo_main``), so that ``--text``, a
    command-line option the ``Control`` API does not take, applies: ``main`` times the
    grounding, which prints the ground program as it goes."""

    program_name = "clingo"

    def __init__(self) -> None:
        self.seconds = 0.0

    def main(self, control: clingo.Control, files: Sequence[str]) -> None:
        for name in files:
            control.load(name)
        began = time.perf_counter()
        control.ground([("base", [])])
        self.seconds = time.perf_counter() - began


def clingo_text(text: str, repeat: int = 3) -> float:
    """Seconds of clingo's own ``clingo --text`` grounding of ``text`` (its output to
    /dev/null), the best of ``repeat``."""
    best = float("inf")
    with tempfile.NamedTemporaryFile("w", suffix=".lp") as program:
        program.write(text)
        program.flush()
        sys.stdout.flush()
        saved, null = os.dup(1), os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)  # clingo writes the ground program to file descriptor 1
        try:
            for _ in range(repeat):
                run = _TextGrounding()
                clingo_main(run, ["--text", "--warn=none", program.name])
                best = min(best, run.seconds)
        finally:
            os.dup2(saved, 1)
            os.close(null)
            os.close(saved)
    return best


def measure(family: str, size: int, text: str) -> Record:
    """One row's measurements: seconds and ground rules of each way of grounding."""
    _atoms, base_seconds = timed(lambda: clingo_baseline(text), repeat=3)
    text_seconds = clingo_text(text)
    parsed = partial(parse_program, text)  # each run grounds a program of its own
    guarded, clingo_seconds = timed_fresh(
        parsed, partial(ground, mode=GroundingMode.CLINGO), repeat=3
    )
    _components, graph_seconds = timed(
        lambda: strongly_connected_components(dependency_graph(guarded))
    )
    record: Record = {
        "family": family,
        "n": size,
        "baseline_s": base_seconds,
        "text_s": text_seconds,
        "clingo_rules": len(guarded),
        "clingo_s": clingo_seconds,
        "graph_s": graph_seconds,
        "exact_rules": None,
        "exact_s": None,
    }
    try:
        exact, exact_seconds = timed_fresh(
            parsed, partial(ground, mode=GroundingMode.EXACT, max_rules=EXACT_LIMIT)
        )
        record |= {"exact_rules": len(exact), "exact_s": exact_seconds}
    except GroundingLimitError:
        pass  # over the limit: the exact cells stay empty
    return record


HEADER = [
    "family",
    "n",
    "clingo ground (baseline)",
    "clingo-mode rules",
    "s",
    "rules/s",
    "vs baseline",
    "clingo --text",
    "vs --text",
    "G_Π + SCCs s",
    "exact rules",
    "s",
    "rules/s",
    "vs baseline",
    "per rule vs baseline",
]


def cells(r: Record) -> list[object]:
    base = r["baseline_s"]
    exact: list[object] = ["over limit", "–", "–", "–", "–"]
    if r["exact_rules"] is not None:
        per_rule = (r["exact_s"] / r["exact_rules"]) / (base / r["clingo_rules"])
        exact = [
            r["exact_rules"],
            f"{r['exact_s']:.2f}",
            f"{r['exact_rules'] / r['exact_s']:,.0f}",
            f"{r['exact_s'] / base:,.0f}×",
            f"{per_rule:,.1f}×",
        ]
    return [
        r["family"],
        r["n"],
        f"{base * 1000:.1f} ms",
        r["clingo_rules"],
        f"{r['clingo_s']:.2f}",
        f"{r['clingo_rules'] / r['clingo_s']:,.0f}",
        f"{r['clingo_s'] / base:,.0f}×",
        *_versus_text(r),
        f"{r['graph_s']:.2f}",
        *exact,
    ]


def _versus_text(r: Record) -> list[str]:
    """The ``--text`` baseline and clingo mode's ratio to it (none in older records)."""
    text = r.get("text_s")
    if text is None:
        return ["–", "–"]
    return [f"{text * 1000:.1f} ms", f"{r['clingo_s'] / text:,.1f}×"]


def table(records: Sequence[Record]) -> str:
    """The table of ``docs/benchmarks.md`` from a run's records."""
    return markdown_table(HEADER, [cells(r) for r in measurements(records)])


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="the two smallest sizes only")
    add_record_options(parser)
    arguments = parser.parse_args()
    if arguments.from_records:
        print(table(read_jsonl_gz(arguments.from_records)))
        return
    closure_sizes = [20, 40] if arguments.quick else [20, 40, 60, 100, 150, 220]
    planning_sizes = [5, 10] if arguments.quick else [5, 10, 20, 40, 80, 160]
    records = [run_record("engine_grounding.py")]
    records += [measure("transitive closure", n, transitive_closure(n)) for n in closure_sizes]
    records += [measure("planning (objects)", n, planning(n)) for n in planning_sizes]
    real = [
        ("queens2.lp", queens, [20, 28]),
        ("bw.lp (guide)", blocks_world, [8, 12]),
        ("Towers of Hanoi", hanoi, [6, 7]),
    ]
    for name, family, sizes in real:
        chosen = sizes[:1] if arguments.quick else sizes
        records += [measure(name, n, family(n)) for n in chosen]
    if arguments.records:
        write_jsonl_gz(arguments.records, records)
    print(table(records))


if __name__ == "__main__":
    main()
