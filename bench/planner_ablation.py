"""CLMASP planner ablation: Full, -S, -R and -S-R on the same instances, in one run.

    python bench/planner_ablation.py --instances FILE.jsonl [--per-scene K] [--limit N]
        [--timeout 60] [--workers 2] [--reduced-off-sample K] [--out results.jsonl]
        [--plot FIG.png] [--records FILE.jsonl.gz] [--from-records FILE.jsonl.gz]

The CLMASP paper's Table "Ablation study on the skeleton plan and loop-admissible
reduction": T_ASP (grounding + solving), solvability R_sol, plan length L (mean /
median / max), here with |D*|, the ground program size and the certified rate. The
skeleton is each instance's ground-truth skeleton (its script with the preparatory
steps removed). The pairs run on ``--workers`` processes (``reduction_lab.jobs``); the
planner runs each (instance, variant) in a process of its own, forked for it and killed
at the timeout (``plan_instance(timeout=...)``, ``reduction_lab.planning.bounded``: a
hard deadline, as clingo's grounding cannot be interrupted), which then counts as a
timeout. The variants without reduction (-R, -S-R) run on the first K instances
only (``--reduced-off-sample``; default all): each takes the full timeout.
Prints the markdown rows of docs/benchmarks.md ("CLMASP planner").

``--resume`` continues an interrupted run: the (instance, variant) pairs already in
``--out`` are skipped and new records are appended. Every record carries the commit and
the timeout it ran with, and a resume refuses to mix records of another commit or
timeout, so the file stays one run of one planner (a run of -R and -S-R on 200+
instances takes about 7 CPU-hours: 2 x 216 x 60 s, so it may span several sittings).

``--records FILE`` also writes the records the table is made of (those of ``--out``,
after a first record with the command, date, commit and load average of the run that
writes it; each pair's record has the load average when it ended) to a reproducible
gzip file, the one ``docs/`` cites; ``--from-records FILE`` prints the
table of such a file without running anything.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import random
import statistics
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).parent))
from common import Record, markdown_table, measurements, read_jsonl_gz, run_record, write_jsonl_gz

from reduction_lab import jobs
from reduction_lab.errors import ReductionLabError
from reduction_lab.evaluation import store
from reduction_lab.evaluation.metrics import bounded_statistic
from reduction_lab.evaluation.rows import EvalRow
from reduction_lab.planning import planner as pipeline
from reduction_lab.planning.status import Status
from reduction_lab.planning.variants import (
    FULL,
    NEITHER,
    NO_REDUCTION,
    NO_SKELETON,
    PLANNER_VARIANTS,
    Variant,
    parse_variants,
)
from reduction_lab.records import commit as checkout_commit
from reduction_lab.virtualhome import environment, instances, simulator
from reduction_lab.virtualhome.instances import Instance


@dataclasses.dataclass(frozen=True)
class _Pair:
    """One (instance, variant) planned, on a worker: the planner's record as JSON (the
    shape the file holds); a failure is reported as an error record, not hidden (it
    counts as a failure in the table)."""

    timeout: float
    located: environment.Environment

    def __call__(self, task: tuple[Instance, Variant]) -> dict[str, Any]:
        instance, variant = task
        try:
            result = pipeline.plan_instance(
                instance, None, variant=variant, environment=self.located, timeout=self.timeout
            )
            return result.to_json()
        except Exception as error:
            return {
                "instance": instance.id,
                "variant": variant.name,
                "status": Status.ERROR.value,
                "reason": f"{type(error).__name__}: {error}",
            }


def _configure(located: environment.Environment) -> None:
    """Start of a worker: the simulator configured on the data's resource files, as
    ``environment.detect`` configured it here."""
    if located.simulator:
        simulator.configure(located.require_data().resources_dir)


def read_results(path: Path) -> list[EvalRow]:
    """The complete records of ``path``, as ``reduction-lab eval`` reads its rows: a
    truncated last line (a killed run) is dropped with a notice; other damage is an error."""
    try:
        notice = store.drop_truncated_tail(path)
        if notice is not None:
            print(notice, file=sys.stderr)
        return store.read_results(path)
    except ReductionLabError as error:
        raise SystemExit(str(error)) from None


def run(
    tasks: Sequence[tuple[Instance, Variant]],
    timeout: float,
    workers: int,
    out: Path,
    stamp: dict[str, Any],
    located: environment.Environment,
    done: Sequence[EvalRow] = (),
) -> list[EvalRow]:
    """Run the tasks on ``workers`` processes; append each new result to ``out``,
    stamped with ``stamp``, after the records ``done`` (which :func:`read_results` read
    from ``out``, its truncated last line dropped); without ``done``, ``out`` starts empty."""
    results: list[EvalRow] = list(done)
    if not done:
        store.write_atomic(out, "")
    records = jobs.run(
        _Pair(timeout, located),
        tasks,
        jobs.Executor(workers),
        ordered=False,
        initializer=_configure,
        initargs=(located,),
    )
    with out.open("a", encoding="utf-8") as handle:
        for record in records:
            # the load when the pair ended: a pair's time is comparable only at like loads
            load = [round(x, 2) for x in os.getloadavg()]
            record = {**record, **stamp, "load_average": load}
            row = EvalRow.from_json(record)
            results.append(row)
            with jobs.interrupts_deferred():  # a record is written whole
                handle.write(json.dumps(record) + "\n")
                handle.flush()
            print(
                f"{len(results):4d}/{len(tasks) + len(done)} {row.variant.name:5s}"
                f" {row.status:10s}"
                f" {row.t_asp or 0:7.2f} s "
                f"{row.instance}",
                file=sys.stderr,
                flush=True,
            )
    return results


def _quantile(values: Sequence[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


def _t_asp(row: EvalRow) -> float:
    """The planner's T_ASP of a record (none: a record of a run that failed)."""
    return row.t_asp if row.t_asp is not None else 0.0


def _counted_time(row: EvalRow, timeout: float) -> float:
    """T_ASP as the table counts it: a timeout counts as the timeout (a lower bound, as
    the paper's "> 2 h"), and no time counts beyond it."""
    if row.status is Status.TIMEOUT:
        return timeout
    return min(_t_asp(row), timeout)


def summarize(results: Sequence[EvalRow], timeout: float) -> str:
    by_variant: dict[Variant, list[EvalRow]] = {}
    for record in results:
        by_variant.setdefault(record.variant, []).append(record)
    rows = []
    for variant in PLANNER_VARIANTS:
        records = by_variant.get(variant, [])
        if not records:
            continue
        solved = [r for r in records if r.status is Status.SOLVED]
        certified = [r for r in solved if r.certified_full_program and r.certified_simulator]
        # a statistic that a timeout can move is printed as "≥ x"
        times = [_counted_time(r, timeout) for r in records]
        cut = [r.status is Status.TIMEOUT for r in records]
        lengths = [r.length for r in solved]
        reduced = [r.domain for r in records if r.domain]
        rules = [r.ground_rules for r in solved if r.ground_rules]
        rows.append(
            [
                variant.name,
                len(records),
                f"{100 * len(solved) / len(records):.1f}%",
                f"{100 * len(certified) / len(solved):.1f}%" if solved else "-",
                sum(cut),
                bounded_statistic(times, cut, statistics.fmean).format(),
                bounded_statistic(times, cut, statistics.median).format(),
                bounded_statistic(times, cut, lambda values: _quantile(values, 0.9)).format(),
                (
                    f"({statistics.mean(lengths):.2f}/{statistics.median(lengths):g}/{max(lengths)})"
                    if lengths
                    else "-"
                ),
                f"{statistics.mean(reduced):.1f}" if reduced else "-",
                f"{statistics.mean(rules):.0f}" if rules else "-",
            ]
        )
    table = markdown_table(
        [
            "variant",
            "instances",
            "R_sol",
            "certified (of solved)",
            "timeouts",
            "T_ASP mean s",
            "median s",
            "p90 s",
            "L (mean/median/max)",
            "mean D*",
            "mean ground rules",
        ],
        rows,
    )
    ratios = []
    full = {r.instance: r for r in by_variant.get(FULL, [])}
    for variant in (NO_SKELETON, NO_REDUCTION, NEITHER):
        shared = [(full[r.instance], r) for r in by_variant.get(variant, []) if r.instance in full]
        if not shared:
            continue
        ratio = [_counted_time(o, timeout) / max(1e-3, _t_asp(f)) for f, o in shared]
        cut = [o.status is Status.TIMEOUT for _f, o in shared]
        ratios.append(
            [
                f"{variant.name} / Full",
                len(shared),
                bounded_statistic(ratio, cut, statistics.median).format(1),
                bounded_statistic(ratio, cut, statistics.fmean).format(1),
            ]
        )
    table += "\n\n" + markdown_table(
        ["T_ASP ratio (same instances)", "instances", "median ratio", "mean ratio"], ratios
    )
    return table


def table(records: Sequence[Record]) -> str:
    """The tables of ``docs/benchmarks.md`` from the records of one run (one timeout):
    the pairs' records, after the run's own record if the file has one."""
    results = [EvalRow.from_json(record) for record in measurements(records)]
    budgets = {r.budget for r in results}
    if len(budgets) != 1:
        raise SystemExit(f"records of {len(budgets)} timeouts ({sorted(budgets)}): not one run")
    return summarize(results, budgets.pop())


def plot(results: Sequence[EvalRow], timeout: float, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axis = plt.subplots(figsize=(7, 4))
    for variant in PLANNER_VARIANTS:
        times = sorted(
            min(_t_asp(r), timeout) if r.status is Status.SOLVED else float("inf")
            for r in results
            if r.variant == variant
        )
        if not times:
            continue
        solved = [t for t in times if t != float("inf")]
        fraction = [(i + 1) / len(times) for i in range(len(solved))]
        axis.step(solved, fraction, where="post", label=f"{variant} (n={len(times)})")
    axis.set_xscale("log")
    axis.set_xlabel("T_ASP per instance (s, log scale)")
    axis.set_ylabel("fraction of instances solved")
    axis.set_ylim(0, 1)
    axis.axvline(timeout, color="grey", linestyle=":", label=f"timeout {timeout:g} s")
    axis.legend(loc="lower right")
    axis.grid(True, which="both", alpha=0.3)
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=120)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", type=Path, help="Required unless --from-records.")
    parser.add_argument("--limit", type=int, default=None)
    parser.add_argument(
        "--per-scene",
        type=int,
        default=None,
        help="The first K instances of each scene (file order), shuffled with random.Random(0).",
    )
    parser.add_argument("--timeout", type=float, default=60.0)
    parser.add_argument(
        "--workers", "--jobs", dest="workers", type=int, default=2, help="Worker processes."
    )
    parser.add_argument("--variants", default=",".join(v.name for v in PLANNER_VARIANTS))
    parser.add_argument("--reduced-off-sample", type=int, default=None)
    parser.add_argument("--out", type=Path, default=Path("planner_ablation.jsonl"))
    parser.add_argument("--plot", type=Path, default=None)
    parser.add_argument(
        "--summarize-only", action="store_true", help="Only summarize an existing --out file."
    )
    parser.add_argument("--records", type=Path, help="Also write the records here (.jsonl.gz).")
    parser.add_argument(
        "--from-records", type=Path, help="Print the table of these records; run nothing."
    )
    parser.add_argument(
        "--resume",
        action="store_true",
        help="Keep the records in --out (same commit and timeout) and run only the rest.",
    )
    args = parser.parse_args()
    if args.from_records:
        print(table(read_jsonl_gz(args.from_records)))
        return
    if args.summarize_only:
        results = read_results(args.out)
    elif args.instances is None:
        parser.error("--instances is required (unless --from-records or --summarize-only)")
    else:
        stamp = {"commit": checkout_commit() or "unknown", "timeout": args.timeout}
        done: list[EvalRow] = []
        if args.resume and args.out.exists():
            done = read_results(args.out)
            for record in done:
                recorded = {"commit": record.commit, "timeout": record.budget}
                mismatch = [key for key in stamp if recorded[key] != stamp[key]]
                if mismatch:
                    raise SystemExit(
                        f"--resume: {args.out} has a record of {record.instance} "
                        f"{record.variant} with another {mismatch[0]} "
                        f"({recorded[mismatch[0]]!r}, now {stamp[mismatch[0]]!r})"
                    )
        finished = {(record.instance, record.variant) for record in done}
        located = environment.detect()  # configures the simulator here; _configure, on workers
        chosen = instances.read_jsonl(args.instances)
        if args.per_scene is not None:
            by_scene: dict[int, list[Instance]] = {}
            for instance in chosen:
                by_scene.setdefault(instance.scene, []).append(instance)
            chosen = [i for scene in sorted(by_scene) for i in by_scene[scene][: args.per_scene]]
            random.Random(0).shuffle(chosen)
        chosen = chosen[: args.limit]
        try:
            variants = parse_variants(args.variants, PLANNER_VARIANTS)
        except ReductionLabError as error:
            raise SystemExit(f"--variants: {error}") from None
        tasks = []
        for index, instance in enumerate(chosen):
            for variant in variants:
                off = not variant.reduction
                if off and args.reduced_off_sample is not None and index >= args.reduced_off_sample:
                    continue
                if (instance.id, variant) not in finished:
                    tasks.append((instance, variant))
        began = time.perf_counter()
        results = run(tasks, args.timeout, args.workers, args.out, stamp, located, done)
        print(
            f"{len(tasks)} runs in {time.perf_counter() - began:.0f} s ({args.workers} processes)",
            file=sys.stderr,
        )
    print(summarize(results, args.timeout))
    if args.records is not None:  # the records of --out as written, stamps and all
        lines = args.out.read_text(encoding="utf-8").splitlines()
        pairs = [json.loads(line) for line in lines if line.strip()]
        write_jsonl_gz(args.records, [run_record("planner_ablation.py"), *pairs])
    if args.plot is not None:
        plot(results, args.timeout, args.plot)


if __name__ == "__main__":
    try:
        main()
    except KeyboardInterrupt:  # the records written so far are whole; --resume continues
        print("interrupted; the same command with --resume continues", file=sys.stderr)
        raise SystemExit(130) from None
