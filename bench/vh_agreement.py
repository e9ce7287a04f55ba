"""VirtualHome world model benchmark: instance preparation, replay and perturbation agreement.

    python bench/vh_agreement.py [--limit K] [--seed S] [--perturb P] [--workers J]
                                 [--instances FILE.jsonl.gz] [--out REPORT.json]
                                 [--records FILE.jsonl.gz] [--from-records FILE.jsonl.gz]

Without ``--limit`` every program (2,390) is mapped onto all six scenes, which takes
hours on two cores; ``--limit K`` draws K programs with ``--seed``. Existing
``--instances`` are reused instead of prepared again. Prints a markdown summary (the
rows of docs/benchmarks.md, "VirtualHome world model") and writes the full agreement
report, with every disagreement and every false accept, to ``--out``. ``--records``
also writes the report, the preparation summary and the seconds to a reproducible gzip
file; ``--from-records`` prints the tables of such a file without running anything.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from common import (
    Record,
    markdown_table,
    measurements,
    read_jsonl_gz,
    run_record,
    write_jsonl_gz,
)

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
    parser.add_argument("--records", type=Path, help="Also write the records (.jsonl.gz).")
    parser.add_argument(
        "--from-records", type=Path, help="Print the tables of these records; run nothing."
    )
    args = parser.parse_args()
    if args.from_records:
        print(tables(read_jsonl_gz(args.from_records)))
        return

    run = run_record("vh_agreement.py")  # the commit and load the run starts with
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

    records: list[Record] = [run]
    if summary is not None and prepare_seconds is not None:
        records.append(
            {
                "kind": "preparation",
                "scenes": {str(k): v for k, v in sorted(summary.items())},
                "seconds": prepare_seconds,
                "workers": args.workers,
            }
        )
    records.append(
        {
            "kind": "agreement",
            "report": result,
            "seconds": agree_seconds,
            "workers": args.workers,
            "perturb": args.perturb,
        }
    )
    if args.records:
        write_jsonl_gz(args.records, records)
    print(f"instances: {path} ({result['replay']['instances']})")
    print(tables(records))
    print(f"report in {args.out}")


def preparation_table(records: Sequence[Record]) -> str:
    """Per scene: programs, executable, unparsable, the rest (empty without preparation)."""
    found = measurements(records, "preparation")
    if not found:
        return ""
    rows = [
        (
            scene,
            entry["programs"],
            entry["executable"],
            entry["reasons"].get("unparsable", 0),
            entry["programs"] - entry["executable"] - entry["reasons"].get("unparsable", 0),
        )
        for scene, entry in found[0]["scenes"].items()
    ]
    header = ["scene", "programs", "executable", "unparsable", "not executable / error"]
    return markdown_table(header, rows)


def replay_table(records: Sequence[Record]) -> str:
    """Per scene and in all: instances and those whose replay agrees."""
    (found,) = measurements(records, "agreement")
    result = found["report"]
    replay = result["replay"]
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
    return markdown_table(["scene", "instances", "replay agrees", "rate"], rows)


def perturbation_table(records: Sequence[Record]) -> str:
    """The perturbed scripts by (model, simulator) verdict."""
    (found,) = measurements(records, "agreement")
    confusion = found["report"]["perturbation"]
    return markdown_table(list(confusion), [list(confusion.values())])


def kinds_table(records: Sequence[Record]) -> str:
    """The perturbed scripts of each kind of perturbation by (model, simulator) verdict."""
    (found,) = measurements(records, "agreement")
    per_kind = found["report"]["perturbation_per_kind"]
    cells = ("both_accept", "both_reject", "model_only", "simulator_only")
    rows = [(kind, *(counts.get(cell, 0) for cell in cells)) for kind, counts in per_kind.items()]
    return markdown_table(["kind", *cells], rows)


def actions_table(records: Sequence[Record]) -> str:
    """Per action: the instances whose script contains it, and those whose replay agrees."""
    (found,) = measurements(records, "agreement")
    rows = [
        (
            action,
            c["instances"],
            c.get("agree", 0),
            f"{100 * c.get('agree', 0) / c['instances']:.1f}%",
        )
        for action, c in found["report"]["replay_per_action"].items()
    ]
    return markdown_table(["action", "instances containing it", "replay agrees", "rate"], rows)


def tables(records: Sequence[Record]) -> str:
    """Everything the script prints from a run's records."""
    out = []
    preparation = measurements(records, "preparation")
    if preparation:
        seconds, workers = preparation[0]["seconds"], preparation[0]["workers"]
        out += [
            preparation_table(records),
            f"\npreparation: {seconds:.0f} s with {workers} processes",
        ]
    (found,) = measurements(records, "agreement")
    out += [replay_table(records), "", perturbation_table(records), "", kinds_table(records)]
    out += ["", actions_table(records)]
    out.append(
        f"\nagreement: {found['seconds']:.0f} s with {found['workers']} processes "
        f"({found['perturb']} perturbations per instance)"
    )
    return "\n".join(out)


if __name__ == "__main__":
    main()
