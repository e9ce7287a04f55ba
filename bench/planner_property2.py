"""Property 2 on the planner's D*: loop-admissible and admissible? (reduction-lab reduce)

    python bench/planner_property2.py [--problems N] [--seed S] [--out FILE.jsonl]
        [--records FILE.jsonl.gz] [--from-records FILE.jsonl.gz]

The CLMASP paper's Property 2 says the expanded set D* is a loop-admissible
reduction of Π* (Section "Application to Answer Set Planning"). The planner builds
D* from the skeleton's objects and closes it under the initial state's binary
relations (``planning/reducer.py``, level 0: INSIDE and ON forwards, HOLDS from the
robot). The theory suite's small planning programs (``generators/planning.py``,
the paper's encoding style) have the same relations as facts ``in``, ``on`` and
``holds``; for each, D* = the constants that are not objects (time steps, subtask
numbers, the robot, ``p``; action and fluent names are function symbols there) plus
the skeleton's objects, closed under those relations, is computed and checked by the
reduction checker's own command line:

    reduction-lab reduce PROG.lp --seed ... --relation in/2 ... --check
        --property admissible,loop-admissible --mode exact --format json

once with the skeleton encoded as in the paper's Listing (T1 <= T2, Tm <= t) and
once as the planner encodes it (T1 < T2, Tm = t). Prints a markdown table (docs/
benchmarks.md, "CLMASP planner") and writes every verdict (with witnesses) to ``--out``;
``--records`` writes them, after the run's command, date, commit and load average, to a
reproducible gzip file, and ``--from-records`` prints the table of such a file.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from collections import Counter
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

from reduction_lab.generators.planning import random_problem
from reduction_lab.ground_program import GroundingMode
from reduction_lab.herbrand import herbrand_universe


def check(problem, strict: bool, directory: Path) -> dict:  # type: ignore[no-untyped-def]
    path = directory / f"problem_{'strict' if strict else 'listing'}.lp"
    path.write_text(problem.program_text(strict=strict), encoding="utf-8")
    universe = herbrand_universe(problem.program(strict=strict))
    seed = sorted(str(c) for c in problem.relevant(universe))
    relations = sorted({rel for rel, _a, _b in problem.relations})
    command = [
        "reduction-lab",
        "reduce",
        str(path),
        "--seed",
        ",".join(seed),
        *(arg for rel in relations for arg in ("--relation", f"{rel}/2")),
        "--check",
        "--property",
        "admissible,loop-admissible",
        "--mode",
        GroundingMode.EXACT,
        "--format",
        "json",
        "--timeout",
        "60",
    ]
    completed = subprocess.run(command, capture_output=True, text=True, check=False)
    # exit 0: every property holds, 1: one fails, 3: one is unknown, 2: bad input
    if completed.returncode not in (0, 1, 3) or not completed.stdout.strip():
        return {"error": completed.stderr.strip(), "command": command}
    report = json.loads(completed.stdout)
    verdicts = {r["property"]: r["verdict"] for r in report["check"]["results"]}
    explanations = " ".join(r.get("explanation") or "" for r in report["check"]["results"])
    return {
        "domain_size": report["domain_size"],
        "universe_size": report["herbrand_universe_size"],
        "verdicts": verdicts,
        "vacuous": "vacuously" in explanations,
        "ground_rules": report["check"]["stats"],
        "results": report["check"]["results"],
    }


ENCODINGS = {"listing": "Listing (T1<=T2, Tm<=t)", "strict": "planner (T1<T2, Tm=t)"}
"""The two skeleton encodings, by the name their records carry, as the table names them."""


def table(records: Sequence[Record]) -> str:
    """The table of ``docs/benchmarks.md`` from a run's records: one row per skeleton
    encoding, the verdicts counted over its problems."""
    tally: dict[str, Counter[str]] = {name: Counter() for name in ENCODINGS}
    for record in measurements(records):
        counts = tally[record["encoding"]]
        counts["problems"] += 1
        if "error" in record:
            counts["errors"] += 1
            continue
        for prop, verdict in record["verdicts"].items():
            counts[f"{prop}:{verdict}"] += 1
        counts["vacuous"] += record["vacuous"]
        reduced = record["domain_size"] < record["universe_size"]
        counts["reduced"] += reduced
        counts["informative"] += reduced and not record["vacuous"]
    rows = [
        [
            ENCODINGS[name],
            counts["problems"],
            counts["reduced"],
            " / ".join(str(counts[f"loop-admissible:{v}"]) for v in ("holds", "fails", "unknown")),
            " / ".join(str(counts[f"admissible:{v}"]) for v in ("holds", "fails", "unknown")),
            counts["vacuous"],
            counts["informative"],
            counts["errors"],
        ]
        for name, counts in tally.items()
    ]
    header = [
        "skeleton encoding",
        "problems",
        "D* ≠ HU(Π*)",
        "loop-admissible holds / fails / unknown",
        "admissible holds / fails / unknown",
        "vacuous (Π*\\|_D* has no answer set)",
        "informative (D* ≠ HU(Π*), not vacuous)",
        "errors",
    ]
    return markdown_table(header, rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=int, default=30)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=Path("planner_property2.jsonl"))
    add_record_options(parser)
    args = parser.parse_args()
    if args.from_records:
        print(table(read_jsonl_gz(args.from_records)))
        return
    records: list[Record] = [run_record("planner_property2.py")]
    with tempfile.TemporaryDirectory() as temporary, args.out.open("w") as handle:
        for seed in range(args.seed, args.seed + args.problems):
            problem = random_problem(seed)
            for strict in (False, True):
                name = "strict" if strict else "listing"
                began = time.perf_counter()
                record = check(problem, strict, Path(temporary))
                record.update(
                    {
                        "seed": seed,
                        "encoding": name,
                        "problem": repr(problem),
                        "seconds": round(time.perf_counter() - began, 3),
                    }
                )
                handle.write(json.dumps(record) + "\n")
                records.append(record)
                if "error" in record:
                    print(f"seed {seed} {name}: {record['error']}", file=sys.stderr)
    if args.records:
        write_jsonl_gz(args.records, records)
    print(table(records))


if __name__ == "__main__":
    main()
