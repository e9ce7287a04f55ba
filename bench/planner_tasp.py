"""T_ASP of the Full variant: Algorithm 1 as the planner runs it against a baseline that
grounds each horizon below t_min in a call of its own.

    python bench/planner_tasp.py --instances FILE.jsonl.gz [--skeletons RESULTS]
        [--limit K] [--every N] [--timeout S] [--records FILE]
    python bench/planner_tasp.py --from-records FILE

For each instance evaluated by ``reduction-lab eval`` (those not reserved for LLM
prompting; every N-th with ``--every``) the planner's program Π* for a skeleton over
the first level of D* (what ``full`` searches first) is solved twice: the skeleton
``full`` planned for in an eval run's records (``--skeletons``, e.g.
``docs/results/high/results.jsonl.gz``), else the ground-truth one. It is solved
in alternating order: by :func:`reduction_lab.planning.incremental.solve` (``base`` and
the horizons 1..t_min in one grounding call) and by the baseline (one call per
horizon, the loop of the CLMASP paper's Algorithm 1 as written). T_ASP is grounding
plus solving, as ``PlanResult.t_asp``. Both must end with the same status and plan
length (a different plan of the same length is counted, not an error). Prints the
table of docs/benchmarks.md ("CLMASP planner", "T_ASP of Full"); ``--records`` writes
the measurements, ``--from-records`` prints the table of a run's records.
"""

from __future__ import annotations

import argparse
import json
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

from reduction_lab.planning import incremental, reducer
from reduction_lab.planning.goal import ground_truth_skeleton
from reduction_lab.planning.program import build_control
from reduction_lab.planning.status import Status
from reduction_lab.skeletons.encoding import encode
from reduction_lab.skeletons.llm import reserved_for_prompting
from reduction_lab.skeletons.resolution import as_skeleton, resolve_for_instance
from reduction_lab.virtualhome import instances, world_model
from reduction_lab.virtualhome.scripts import parse_script

TMAX = 40  # the planner's DEFAULT_TMAX


def per_horizon(
    ctl: clingo.Control, t_min: int, t_max: int, timeout: float
) -> tuple[Status, tuple[clingo.Symbol, ...], float, float]:
    """The baseline: Algorithm 1 grounding ``step(t)`` and ``check(t)`` one horizon a
    call from t = 0 on; status, plan, grounding and solving seconds."""
    deadline = time.perf_counter() + timeout
    t_ground = t_solve = 0.0
    began = time.perf_counter()
    ctl.ground([("base", [])])
    t_ground += time.perf_counter() - began
    previous: clingo.Symbol | None = None
    for t in range(t_max + 1):
        if time.perf_counter() >= deadline:
            return Status.TIMEOUT, (), t_ground, t_solve
        parts = [("step", [clingo.Number(t)])] if t > 0 else []
        began = time.perf_counter()
        ctl.ground([*parts, ("check", [clingo.Number(t)])])
        t_ground += time.perf_counter() - began
        if t < t_min:
            continue
        query = clingo.Function("query", [clingo.Number(t)])
        if previous is not None:
            ctl.release_external(previous)
        ctl.assign_external(query, True)
        previous = query
        found: list[tuple[clingo.Symbol, ...]] = []

        def on_model(model: clingo.Model, found: list[tuple[clingo.Symbol, ...]] = found) -> bool:
            found.append(incremental.occurs_by_step(model))
            return False

        began = time.perf_counter()
        with ctl.solve(async_=True, on_model=on_model) as handle:
            finished = handle.wait(max(0.0, deadline - time.perf_counter()))
            if not finished:
                handle.cancel()
                handle.wait()
        t_solve += time.perf_counter() - began
        if found:
            return Status.SOLVED, found[0], t_ground, t_solve
        if not finished:
            return Status.TIMEOUT, (), t_ground, t_solve
    return Status.UNSOLVABLE, (), t_ground, t_solve


def eval_skeletons(path: Path) -> dict[str, tuple[str, ...]]:
    """The script lines of the skeleton ``full`` planned for, by instance, in the
    records of an eval run (``results.jsonl`` or its packed ``.jsonl.gz``)."""
    rows = read_jsonl_gz(path) if path.suffix == ".gz" else _read_jsonl(path)
    return {
        str(r["instance"]): tuple(r["skeleton"])
        for r in rows
        if r.get("variant") == "full" and r.get("skeleton")
    }


def _read_jsonl(path: Path) -> list[Record]:
    with path.open(encoding="utf-8") as lines:
        return [json.loads(line) for line in lines if line.strip()]


def measure(
    instance: instances.Instance,
    lines: tuple[str, ...] | None,
    timeout: float,
    baseline_first: bool,
) -> Record:
    """Both runs on one instance (the baseline first when ``baseline_first``) for the
    skeleton of script ``lines`` (the ground-truth one for ``None``)."""
    skeleton = (
        ground_truth_skeleton(instance)
        if lines is None
        else resolve_for_instance(
            as_skeleton(parse_script("\n".join(lines))), instance, lambda _: []
        )
    )
    encoding = encode(skeleton)
    domain = reducer.reduce_domain(instance.initial, skeleton.objects(), 0)
    facts = world_model.graph_facts(instance.initial, domain.domain)

    def control() -> clingo.Control:
        return build_control(facts.text, encoding, skeleton)

    def planner() -> tuple[Status, tuple[clingo.Symbol, ...], float, float]:
        out = incremental.solve(control(), t_min=encoding.actions, t_max=TMAX, timeout=timeout)
        return out.status, out.actions, out.t_ground, out.t_solve

    def baseline() -> tuple[Status, tuple[clingo.Symbol, ...], float, float]:
        return per_horizon(control(), encoding.actions, TMAX, timeout)

    runs = {}
    for name in ("baseline", "planner") if baseline_first else ("planner", "baseline"):
        runs[name] = (baseline if name == "baseline" else planner)()
    record: Record = {
        "instance": instance.id,
        "skeleton": "ground truth" if lines is None else "eval",
        "domain": domain.size,
        "t_min": encoding.actions,
        "same_plan": runs["baseline"][1] == runs["planner"][1],
    }
    for name, (status, plan, t_ground, t_solve) in runs.items():
        record |= {
            f"{name}_status": status.value,
            f"{name}_length": len(plan),
            f"{name}_ground": round(t_ground, 5),
            f"{name}_solve": round(t_solve, 5),
        }
    return record


def _t_asp(r: Record, name: str) -> float:
    return float(r[f"{name}_ground"] + r[f"{name}_solve"])


def table(records: Sequence[Record]) -> str:
    """The table of ``docs/benchmarks.md`` from a run's records: medians over the
    instances where both runs solved, and how many agree."""
    rows = measurements(records)
    both = [r for r in rows if r["baseline_status"] == r["planner_status"] == "solved"]
    agree = sum(
        r["baseline_status"] == r["planner_status"] and r["baseline_length"] == r["planner_length"]
        for r in rows
    )

    def median(values: Sequence[float]) -> str:
        return f"{statistics.median(values):.3f}" if values else "n/a"

    cells = []
    for label, key in (("grounding", "ground"), ("solving", "solve"), ("T_ASP", None)):
        base = [_t_asp(r, "baseline") if key is None else r[f"baseline_{key}"] for r in both]
        new = [_t_asp(r, "planner") if key is None else r[f"planner_{key}"] for r in both]
        ratios = [b / n for b, n in zip(base, new, strict=True) if n > 0]
        cells.append([label, median(base), median(new), median(ratios)])
    header = ["median (s) over the solved", "one call a horizon", "planner", "ratio (median)"]
    summary = (
        f"\n\n{len(rows)} instances, {len(both)} solved by both; status and plan length "
        f"agree on {agree}, the same plan on {sum(r['same_plan'] for r in rows)}."
    )
    return markdown_table(header, cells, "lrrr") + summary


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", type=Path)
    parser.add_argument("--limit", type=int, default=None)
    parser.add_argument("--skeletons", type=Path, help="an eval run's results.jsonl(.gz)")
    parser.add_argument("--every", type=int, default=1, help="take every N-th instance")
    parser.add_argument("--timeout", type=float, default=10.0, help="seconds per run")
    add_record_options(parser)
    args = parser.parse_args()
    if args.from_records:
        print(table(read_jsonl_gz(args.from_records)))
        return
    if args.instances is None:
        parser.error("--instances is required (or --from-records)")
    chosen = [i for i in instances.read_jsonl(args.instances) if not reserved_for_prompting(i.id)]
    chosen = chosen[:: args.every][: args.limit]
    skeletons = eval_skeletons(args.skeletons) if args.skeletons else {}
    if args.skeletons:
        chosen = [i for i in chosen if i.id in skeletons]
    records = [run_record("planner_tasp.py")]
    for index, instance in enumerate(chosen):
        lines = skeletons.get(instance.id) if args.skeletons else None
        records.append(measure(instance, lines, args.timeout, baseline_first=index % 2 == 0))
        print(records[-1], file=sys.stderr, flush=True)
    if args.records:
        write_jsonl_gz(args.records, records)
    print(table(records))


if __name__ == "__main__":
    main()
