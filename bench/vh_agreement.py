"""VirtualHome world model benchmark: instance preparation, replay and perturbation agreement.

    python bench/vh_agreement.py [--limit K] [--seed S] [--perturb P] [--workers J]
                                 [--instances FILE.jsonl.gz] [--out REPORT.json]

Without ``--limit`` every program (2,390) is mapped onto all six scenes, which takes
hours on two cores; ``--limit K`` draws K programs with ``--seed``. Existing
``--instances`` are reused instead of prepared again. Prints a markdown summary (the
rows of docs/benchmarks.md, "VirtualHome world model") and writes the full agreement
report, with every disagreement and every false accept, to ``--out``.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from common import markdown_table

from reduction_lab.virtualhome import agreement, data, instances, simulator


def _progress_printer(stage: str) -> Callable[[], None]:
    """Print a line to stderr every 100 items: a full-data run takes hours."""
    count = 0
    start = time.perf_counter()

    def tick() -> None:
        nonlocal count
        count += 1
        if count % 100 == 0:
            print(f"{stage}: {count} in {time.perf_counter() - start:.0f} s", file=sys.stderr)

    return tick


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=int, default=None)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--perturb", type=int, default=3)
    parser.add_argument(
        "--workers", "--jobs", dest="workers", type=int, default=2, help="Worker processes."
    )
    parser.add_argument("--data-dir", default=None)
    parser.add_argument("--instances", type=Path, default=None)
    parser.add_argument("--out", type=Path, default=Path("vh_agreement_report.json"))
    args = parser.parse_args()

    located = data.resolve_data_dir(args.data_dir)
    simulator.configure(located.resources_dir)
    prepare_seconds = None
    summary = None
    path = args.instances
    if path is None or not path.exists():
        path = path or Path(f"vh_instances_{args.limit or 'all'}_{args.seed}.jsonl.gz")
        start = time.perf_counter()
        # Streamed: the full data set prepares to ~6,500 instances of ~0.7 MB each, far too
        # many to hold in memory; only the reasons are kept for the summary.
        reasons: list[instances.Outcome] = []
        prepared = _progress_printer("preparation")

        def executable() -> Iterator[instances.Instance]:
            for outcome in instances.generate(
                located, located.scenes(), args.limit, args.seed, processes=args.workers
            ):
                reasons.append(dataclasses.replace(outcome, instance=None))
                prepared()
                if outcome.instance is not None:
                    yield outcome.instance

        partial = path.with_name(path.stem + ".partial" + path.suffix)
        instances.write_jsonl(executable(), partial)
        partial.replace(path)
        prepare_seconds = time.perf_counter() - start
        summary = instances.summarize(reasons)

    start = time.perf_counter()
    report = agreement.run(
        instances.iter_jsonl(path),
        args.perturb,
        args.seed,
        processes=args.workers,
        data_dir=located,
        progress=_progress_printer("agreement"),
    )
    agree_seconds = time.perf_counter() - start
    result = report.to_json()
    args.out.write_text(json.dumps(result, indent=2) + "\n")

    replay = result["replay"]
    print(f"instances: {path} ({replay['instances']})")
    if summary is not None and prepare_seconds is not None:
        rows = [
            (
                scene,
                entry["programs"],
                entry["executable"],
                entry["reasons"].get("unparsable", 0),
                entry["programs"] - entry["executable"] - entry["reasons"].get("unparsable", 0),
            )
            for scene, entry in sorted(summary.items())
        ]
        print(
            markdown_table(
                ["scene", "programs", "executable", "unparsable", "not executable / error"], rows
            )
        )
        print(f"\npreparation: {prepare_seconds:.0f} s with {args.workers} processes")
    rows = [
        (
            scene,
            c["instances"],
            c.get("agree", 0),
            f"{100 * c.get('agree', 0) / c['instances']:.1f}%",
        )
        for scene, c in result["replay_per_scene"].items()
    ]
    rows.append(
        (
            "all",
            replay["instances"],
            replay["agree"],
            f"{100 * replay['agree'] / max(replay['instances'], 1):.1f}%",
        )
    )
    print(markdown_table(["scene", "instances", "replay agrees", "rate"], rows))
    confusion = result["perturbation"]
    print("\n" + markdown_table(list(confusion), [list(confusion.values())]))
    print(
        f"\nagreement: {agree_seconds:.0f} s with {args.workers} processes "
        f"({args.perturb} perturbations per instance); report in {args.out}"
    )


if __name__ == "__main__":
    main()
