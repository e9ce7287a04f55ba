"""How often SGR undoes the synthetic noise model's errors, per embedding backend.

For every term the noise model renamed (``misname:compound``, ``misname:plural``,
``misname:synonym``, ``action_synonym``), SGR is right when it replaced that term, in
that step, by the original. For every step that came from the reference plan, SGR's
line is compared with the reference line over categories (action and classes) and
over node ids (which also tests the resolution rule). Hallucinated steps are counted
only: SGR grounds them in some object, as it must.

``python -m reduction_lab.skeletons.sgr_accuracy --instances FILE [--backend B ...]
[--level L ...] [--limit N] [--records FILE]`` prints the Markdown table of ``docs/sgr.md``;
``--records FILE`` also writes its rows, one JSON object a line after a first one saying
when, where and under what load the run was made, to a gzip file whose bytes depend on
them alone (as the scripts of ``bench/`` write theirs; ``tools/tables.py`` regenerates
the table of ``docs/benchmarks.md`` from the committed file with :func:`table`).
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from reduction_lab import records
from reduction_lab.errors import ReductionLabError
from reduction_lab.skeletons import embeddings as em
from reduction_lab.skeletons import sgr
from reduction_lab.skeletons import sources as ss
from reduction_lab.skeletons.sources.rough import CorruptionKind
from reduction_lab.virtualhome import data, environment, instances
from reduction_lab.virtualhome.data import DataDir
from reduction_lab.virtualhome.scene import SceneGraph
from reduction_lab.virtualhome.scripts import parse_script

TERM_KINDS = (
    CorruptionKind.MISNAME_COMPOUND,
    CorruptionKind.MISNAME_PLURAL,
    CorruptionKind.MISNAME_SYNONYM,
    CorruptionKind.ACTION_SYNONYM,
)


def scene_program_instances(
    located: data.DataDir, scenes: Iterable[int], per_scene: int | None = None
) -> list[instances.Instance]:
    """Instances made without the simulator: each program whose objects are all classes
    of the scene, ``<class> (k)`` taken as the k-th node of the class by id.

    The scene graph is both initial and final graph (nothing was executed), so these
    serve SGR's term accuracy, not the planner; fast enough for CI.
    """
    programs = data.load_programs(located)
    found: list[instances.Instance] = []
    for scene in scenes:
        graph = data.load_scene(located, scene)
        nodes: dict[str, list[int]] = {}
        for node in SceneGraph.from_json(graph).nodes:
            nodes.setdefault(node.class_name, []).append(node.id)
        taken = 0
        for program in programs:
            if per_scene is not None and taken >= per_scene:
                break
            try:
                lines = parse_script("\n".join(program.script), program.id)
            except ReductionLabError:
                continue
            objects = {(o.name, o.number) for line in lines for o in line.objects}
            if not lines or any(
                name not in nodes or number > len(nodes[name]) for name, number in objects
            ):
                continue
            script = []
            for line in lines:
                parts = [f"[{line.action}]"]
                parts += [
                    f"<{o.name}> ({sorted(nodes[o.name])[o.number - 1]})" for o in line.objects
                ]
                script.append(" ".join(parts))
            found.append(
                instances.Instance(
                    id=f"{program.id}@scene{scene}",
                    scene=scene,
                    title=program.title,
                    description=program.description,
                    init_graph=graph,
                    final_graph=graph,
                    script=tuple(script),
                )
            )
            taken += 1
    return found


def _rate(correct: int, n: int) -> dict[str, Any]:
    return {"n": n, "correct": correct, "accuracy": correct / n if n else None}


def accuracy(
    backend: em.EmbeddingBackend,
    sample: Iterable[instances.Instance],
    source: ss.SyntheticSource,
) -> dict[str, Any]:
    """SGR's accuracy on the synthetic plans of ``sample`` (see the module docstring)."""
    terms = {kind: [0, 0] for kind in TERM_KINDS}
    lines = {"n": 0, "classes": 0, "nodes": 0}
    hallucinated = count = 0
    started = time.perf_counter()
    for instance in sample:
        count += 1
        plan = source.initial_plan(instance)
        truth = ss.ground_truth(instance)
        result = sgr.ground(plan, instance.initial, backend)
        replaced = {(c.step, c.original): c.replacement for c in result.corrections}
        for corruption in plan.corruptions:
            if corruption.kind in terms:
                terms[corruption.kind][1] += 1
                got = replaced.get((corruption.step, corruption.corrupted))
                terms[corruption.kind][0] += got == corruption.original
            elif corruption.kind is CorruptionKind.HALLUCINATE:
                hallucinated += 1
        for line, step in zip(result.lines, result.steps, strict=True):
            source_line = plan.origin[step]
            if source_line is None:
                continue
            reference = truth[source_line]
            lines["n"] += 1
            same_classes = line.action == reference.action and [o.name for o in line.objects] == [
                o.name for o in reference.objects
            ]
            lines["classes"] += same_classes
            lines["nodes"] += same_classes and line.node_ids() == reference.node_ids()
    total = [sum(v[0] for v in terms.values()), sum(v[1] for v in terms.values())]
    return {
        "backend": backend.name,
        "level": source.level,
        "instances": count,
        "terms": {k: _rate(*v) for k, v in terms.items()} | {"all": _rate(*total)},
        "lines": {
            "n": lines["n"],
            "classes": lines["classes"] / lines["n"] if lines["n"] else None,
            "nodes": lines["nodes"] / lines["n"] if lines["n"] else None,
        },
        "hallucinated": hallucinated,
        "seconds": time.perf_counter() - started,
    }


def _cell(rate: dict[str, Any]) -> str:
    if not rate["n"]:
        return "–"
    return f"{100 * rate['accuracy']:.1f}% ({rate['correct']}/{rate['n']})"


def _share(value: float | None) -> str:
    return "–" if value is None else f"{100 * value:.1f}%"


HEADER = (
    "| backend | level | instances | compound | plural | synonym | action synonym | "
    "all terms | lines (classes) | lines (node ids) |"
)


def table(records: Sequence[dict[str, Any]]) -> str:
    """The Markdown table of the rows :func:`accuracy` gave (records of another kind,
    such as a records file's first, are skipped)."""
    rows = [HEADER, "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in records:
        if r.get("kind", ACCURACY) != ACCURACY:
            continue
        t = r["terms"]
        rows.append(
            f"| {r['backend']} | {r['level']} | {r['instances']} | "
            f"{_cell(t['misname:compound'])} | {_cell(t['misname:plural'])} | "
            f"{_cell(t['misname:synonym'])} | {_cell(t['action_synonym'])} | "
            f"{_cell(t['all'])} | {_share(r['lines']['classes'])} | "
            f"{_share(r['lines']['nodes'])} |"
        )
    return "\n".join(rows)


ACCURACY = "accuracy"
"""The ``kind`` of a row's record."""

MODULE = "reduction_lab.skeletons.sgr_accuracy"
"""This module's name as ``python -m`` runs it (where ``__name__`` is ``__main__``)."""


def measure(
    path: Path,
    backends: Sequence[str],
    levels: Sequence[str],
    limit: int | None,
    seed: int = 0,
    located: DataDir | None = None,
) -> list[dict[str, Any]]:
    """One row per backend and level, for the instances of ``path``; the noise vocabulary
    is the one of ``located``'s resource files, else the built-in one."""
    sample = list(instances.iter_jsonl(path))[:limit]
    vocabulary = (
        ss.NoiseVocabulary.from_resources(located.resources_dir)
        if located is not None
        else ss.NoiseVocabulary.builtin()
    )
    found = []
    for name in backends:
        backend = em.make_backend(name)
        for level in levels:
            source = ss.SyntheticSource(level, seed=seed, vocabulary=vocabulary)
            found.append({"kind": ACCURACY, **accuracy(backend, sample, source)})
    return found


def report_markdown(
    path: Path,
    backends: Sequence[str],
    levels: Sequence[str],
    limit: int | None,
    seed: int = 0,
    located: DataDir | None = None,
) -> str:
    """The accuracy table for the instances of ``path`` (see :func:`measure`)."""
    return table(measure(path, backends, levels, limit, seed, located)) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", type=Path, required=True)
    parser.add_argument("--backend", action="append", choices=em.CHOICES)
    parser.add_argument("--level", action="append", choices=sorted(ss.NOISE_LEVELS))
    parser.add_argument("--limit", type=int)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--data-dir", default=None)
    parser.add_argument("--records", type=Path, help="also write the rows here (.jsonl.gz)")
    args = parser.parse_args(argv)
    started = records.run_record(
        " ".join(["python", "-m", MODULE, *(sys.argv[1:] if argv is None else argv)])
    )
    if args.records is not None and not args.records.parent.is_dir():
        print(f"error: --records {args.records}: no such directory", file=sys.stderr)
        return 2
    try:
        rows = measure(
            args.instances,
            args.backend or ["lexical"],
            args.level or ["low", "high"],
            args.limit,
            args.seed,
            environment.detect(args.data_dir).data_dir,
        )
    except ReductionLabError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    if args.records is not None:
        try:
            records.write_jsonl_gz(args.records, [started, *rows])
        except OSError as error:
            print(f"error: --records {args.records}: {error.strerror}", file=sys.stderr)
            return 2
    print(table(rows))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
