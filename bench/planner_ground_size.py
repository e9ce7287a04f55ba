"""Ground program size with and without D*: base + step(1) + check(1) of Π*.

    python bench/planner_ground_size.py --instances FILE.jsonl [--limit K]

For each instance the planner's program (world model, action candidates, the
ground-truth skeleton's rules) is grounded for the first step over D* and over all
objects; clingo's statistics give the number of ground rules (after its
preprocessing) and the grounding time. Prints the markdown rows of docs/benchmarks.md
("CLMASP planner", "Ground program size").
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import clingo

sys.path.insert(0, str(Path(__file__).parent))
from common import markdown_table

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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", type=Path, required=True)
    parser.add_argument("--limit", type=int, default=4)
    args = parser.parse_args()
    rows = []
    for instance in instances.read_jsonl(args.instances)[: args.limit]:
        skeleton = ground_truth_skeleton(instance)
        domain = reducer.reduce_domain(instance.initial, skeleton.objects())
        reduced, reduced_seconds = first_step(instance, domain.domain)
        full, full_seconds = first_step(instance, None)
        rows.append(
            [
                instance.id,
                f"{domain.size} / {domain.full}",
                reduced,
                full,
                f"{full / reduced:.0f}",
                f"{reduced_seconds:.2f}",
                f"{full_seconds:.1f}",
            ]
        )
        print(rows[-1], file=sys.stderr, flush=True)
    print(
        markdown_table(
            [
                "instance",
                "D* / objects",
                "rules over D*",
                "rules over all",
                "ratio",
                "ground s (D*)",
                "ground s (all)",
            ],
            rows,
        )
    )
    ratios = [float(r[4]) for r in rows]
    print(f"\nmedian ratio {statistics.median(ratios):.0f} over {len(rows)} instances")


if __name__ == "__main__":
    main()
