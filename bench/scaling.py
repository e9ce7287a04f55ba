"""Throughput of ``reduction-lab eval`` on a Dask LocalCluster of 1, 2 and 4 worker
processes, as a ratio to one worker, in one command.

    python bench/scaling.py --instances FILE.jsonl.gz [--limit 6] [--variants full,-ASP]
        [--timeout 20] [--workers 1,2,4]

The same small evaluation (the first ``--limit`` instances of the file, each variant)
runs once per cluster size, each into a fresh output directory, through
``reduction_lab.evaluation.run.run`` with ``executor="dask://..."`` (the path of
``eval --executor``). Printed per size: the wall seconds of the evaluation (the cluster
already running: its start is not counted, the connection and the workers' check are),
the pairs per second, the ratio to one worker, and whether every size gave the same rows
(all fields but the timings). On a machine of C cores no size can exceed C times one
worker; the other processes of the machine count against it too.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from common import markdown_table

from reduction_lab.evaluation import run as evaluation
from reduction_lab.evaluation import store
from reduction_lab.evaluation.config import EvalConfig
from reduction_lab.planning.variants import parse_variants
from reduction_lab.virtualhome import environment


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", type=Path, required=True)
    parser.add_argument("--limit", type=int, default=6)
    parser.add_argument("--variants", default="full,-ASP")
    parser.add_argument("--skeletons", default="synthetic:low")
    parser.add_argument("--timeout", type=float, default=20.0)
    parser.add_argument("--workers", default="1,2,4")
    args = parser.parse_args(argv)
    import distributed

    sizes = [int(n) for n in args.workers.split(",")]
    variants = parse_variants(args.variants)
    config = EvalConfig(
        skeletons=args.skeletons, timeout=args.timeout, environment=environment.detect()
    )
    measured: list[tuple[int, float, int]] = []
    rows_of: list[list[dict[str, object]]] = []
    with tempfile.TemporaryDirectory() as scratch:
        for size in sizes:
            with distributed.LocalCluster(
                n_workers=size,
                threads_per_worker=1,
                processes=True,
                host="127.0.0.1",
                dashboard_address=None,
            ) as cluster:
                address = "dask://" + cluster.scheduler_address.removeprefix("tcp://")
                out = Path(scratch) / f"w{size}"
                started = time.perf_counter()
                report = evaluation.run(
                    args.instances, out, config, variants, limit=args.limit, executor=address
                )
                seconds = time.perf_counter() - started
            measured.append((size, seconds, report.new_rows))
            rows = store.read_results(out / store.RESULTS)
            rows_of.append(
                sorted(
                    (store.without_timing(r) for r in rows),
                    key=lambda r: (str(r["instance"]), str(r["variant"])),
                )
            )
    base = measured[0][2] / measured[0][1]
    table = [
        (size, f"{seconds:.1f}", pairs, f"{pairs / seconds:.3f}", f"{pairs / seconds / base:.2f}")
        for size, seconds, pairs in measured
    ]
    print(
        f"{os.cpu_count()} cores; {args.limit} instances x {args.variants}; "
        f"--skeletons {args.skeletons} --timeout {args.timeout:g}"
    )
    print(markdown_table(["workers", "seconds", "pairs", "pairs/s", "ratio to 1"], table))
    same = all(rows == rows_of[0] for rows in rows_of)
    print(f"same rows (all fields but timings) at every size: {'yes' if same else 'NO'}")
    print(f"seconds per pair with one worker: {measured[0][1] / measured[0][2]:.2f}")


if __name__ == "__main__":
    main()
