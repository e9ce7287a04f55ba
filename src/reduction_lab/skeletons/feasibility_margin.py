"""What feasibility-aware SGR does at a few margins, on synthetic skeletons.

For each margin (``none``: SGR by similarity alone) and noise level: the steps
re-grounded in another class, how many of those that came from the reference plan got
its class back (right) or another (wrong), the steps given another node of their class,
the steps dropped, and the skeletons with a step the static preconditions never admit
(which the planner's precheck rejects as unsolvable).

``python -m reduction_lab.skeletons.feasibility_margin --instances FILE [--level L ...]
[--margin M ...] [--backend B] [--limit N]`` prints the Markdown table of
``docs/sgr.md`` ("Feasibility").
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from reduction_lab.errors import ReductionLabError
from reduction_lab.skeletons import embeddings as em
from reduction_lab.skeletons import sgr
from reduction_lab.skeletons import sources as ss
from reduction_lab.skeletons.feasibility import Reason
from reduction_lab.virtualhome import environment, instances
from reduction_lab.virtualhome.affordances import SceneAffordances


def counts(
    backend: em.EmbeddingBackend,
    sample: Iterable[instances.Instance],
    source: ss.SyntheticSource,
    margin: float | None,
) -> dict[str, Any]:
    """The module docstring's counts for one margin and one source."""
    found = dict.fromkeys(
        ("skeletons", "steps", "class", "right", "wrong", "node", "dropped", "rejected"), 0
    )
    for instance in sample:
        plan = source.initial_plan(instance)
        truth = ss.ground_truth(instance)
        result = sgr.ground(plan, instance.initial, backend, margin)
        found["skeletons"] += 1
        found["steps"] += len(plan.steps)
        for record in result.regroundings:
            if record.reason is Reason.NODE:
                found["node"] += 1
            elif record.reason is Reason.NONE:
                found["dropped"] += 1
            else:
                found["class"] += 1
                line = plan.origin[record.step]
                if line is not None:
                    names = {o.name for o in truth[line].objects}
                    found["right" if record.chosen in names else "wrong"] += 1
        terms = {
            f"{x.action.lower()}({','.join(map(str, x.node_ids()))})"
            if x.objects
            else x.action.lower()
            for x in result.lines
        }
        admitted = SceneAffordances.of(instance.initial).admitted(terms)
        found["rejected"] += bool(terms - admitted)
    return found


def report_markdown(
    path: Path,
    levels: Sequence[str],
    margins: Sequence[float | None],
    backend_name: str = "lexical",
    limit: int | None = None,
    seed: int = 0,
    data_dir: str | None = None,
) -> str:
    """The table for the instances of ``path`` (the noise vocabulary of the data
    directory's resource files)."""
    sample = list(instances.iter_jsonl(path))[:limit]
    located = environment.detect(data_dir).require_data()
    vocabulary = ss.NoiseVocabulary.from_resources(located.resources_dir)
    backend = em.make_backend(backend_name)
    rows = [
        "| level | margin | skeletons | steps | other class (right / wrong) | other node "
        "| dropped | skeletons never satisfiable |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for level in levels:
        source = ss.SyntheticSource(level, seed=seed, vocabulary=vocabulary)
        for margin in margins:
            c = counts(backend, sample, source, margin)
            rows.append(
                f"| {level} | {'off' if margin is None else margin} | {c['skeletons']} | "
                f"{c['steps']} | {c['class']} ({c['right']} / {c['wrong']}) | {c['node']} | "
                f"{c['dropped']} | {c['rejected']} |"
            )
    return "\n".join(rows) + "\n"


def _margin(text: str) -> float | None:
    return None if text == "off" else float(text)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", type=Path, required=True)
    parser.add_argument("--backend", default="lexical", choices=em.CHOICES)
    parser.add_argument("--level", action="append", choices=sorted(ss.NOISE_LEVELS))
    parser.add_argument("--margin", action="append", type=_margin, help="a number, or off")
    parser.add_argument("--limit", type=int)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--data-dir", default=None)
    args = parser.parse_args(argv)
    try:
        text = report_markdown(
            args.instances,
            args.level or ["low", "high"],
            args.margin or [None, 0.0, 0.05, 0.1, 0.2],
            args.backend,
            args.limit,
            args.seed,
            args.data_dir,
        )
    except ReductionLabError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
