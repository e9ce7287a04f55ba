"""Ground program size with and without D*: base + step(1) + check(1) of Π*.

    python bench/planner_ground_size.py --instances FILE.jsonl [--limit K] [--records FILE]
    python bench/planner_ground_size.py --from-records FILE

For each instance the planner's program (world model, action candidates, the
ground-truth skeleton's rules) is grounded for the first step over D* and over all
objects; clingo's statistics give the number of ground rules (after its
preprocessing) and the grounding time. Prints the markdown rows of docs/benchmarks.md
("CLMASP planner", "Ground program size"); ``--records`` writes the measurements,
``--from-records`` prints the table of a run's records without measuring.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import clingo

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

from reduction_lab.planning import reducer
from reduction_lab.planning.goal import ground_truth_skeleton
from reduction_lab.planning.program import build_control
from reduction_lab.skeletons.encoding import encode
from reduction_lab.virtualhome import instances, world_model


def first_step(instance: instances.Instance, objects: frozenset[int] | None) -> tuple[int, float]:
    skeleton = ground_truth_skeleton(instance)
    facts = world_model.graph_facts(instance.initial, objects)
    ctl = build_control(facts.text, encode(skeleton), skeleton)
    began = time.perf_counter()
    ctl.ground([("base", []), ("step", [clingo.Number(1)]), ("check", [clingo.Number(1)])])
    seconds = time.perf_counter() - began
    with ctl.solve(async_=True) as handle:  # statistics are filled in when solving starts
        handle.wait(0.01)
        handle.cancel()
    return int(ctl.statistics["problem"]["lp"]["rules"]), seconds


def measure(instance: instances.Instance) -> Record:
    """The first step's ground rules and grounding seconds over D* and over all objects."""
    skeleton = ground_truth_skeleton(instance)
    domain = reducer.reduce_domain(instance.initial, skeleton.objects())
    reduced, reduced_seconds = first_step(instance, domain.domain)
    full, full_seconds = first_step(instance, None)
    return {
        "instance": instance.id,
        "domain": domain.size,
        "objects": domain.full,
        "rules_reduced": reduced,
        "rules_full": full,
        "seconds_reduced": reduced_seconds,
        "seconds_full": full_seconds,
    }


def cells(r: Record) -> list[object]:
    return [
        r["instance"],
        f"{r['domain']} / {r['objects']}",
        f"{r['rules_reduced']:,}",
        f"{r['rules_full']:,}",
        f"{r['rules_full'] / r['rules_reduced']:,.0f}",
        f"{r['seconds_reduced']:.2f}",
        f"{r['seconds_full']:.1f}",
    ]


HEADER = [
    "instance",
    "D\\* / objects",
    "rules over D\\*",
    "rules over all",
    "ratio",
    "ground s (D\\*)",
    "ground s (all)",
]


def table(records: Sequence[Record]) -> str:
    """The table of ``docs/benchmarks.md`` from a run's records."""
    return markdown_table(HEADER, [cells(r) for r in measurements(records)])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", type=Path)
    parser.add_argument("--limit", type=int, default=4)
    add_record_options(parser)
    args = parser.parse_args()
    if args.from_records:
        print(table(read_jsonl_gz(args.from_records)))
        return
    if args.instances is None:
        parser.error("--instances is required (or --from-records)")
    records = [run_record("planner_ground_size.py")]
    for instance in instances.read_jsonl(args.instances)[: args.limit]:
        records.append(measure(instance))
        print(records[-1], file=sys.stderr, flush=True)
    if args.records:
        write_jsonl_gz(args.records, records)
    print(table(records))
    ratios = [r["rules_full"] / r["rules_reduced"] for r in measurements(records)]
    print(f"\nmedian ratio {statistics.median(ratios):.0f} over {len(ratios)} instances")


if __name__ == "__main__":
    main()
