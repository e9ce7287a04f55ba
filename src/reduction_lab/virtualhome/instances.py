"""Task instances: each crowd-sourced program mapped onto a scene by VirtualHome itself.

VirtualHome's preparation (``check_script``) adds the objects a program needs, sets
the states and relations of its preconditions, places random distractors and runs
the evolving-graph executor; the instances are the programs it executes. Each is
seeded on its own (from ``--seed``, the scene and the program id), so the output
does not depend on order or parallelism; nor on the string-hash seed
(``PYTHONHASHSEED``): the simulator adapter fixes the order of the wheel's sets.
"""

from __future__ import annotations

import hashlib
import json
import random
import re
from collections import Counter
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

from reduction_lab.errors import ReductionLabError, SourceLocation
from reduction_lab.jobs import Executor, interrupts_deferred, run
from reduction_lab.virtualhome import data, files, simulator
from reduction_lab.virtualhome.data import DataDir, Program
from reduction_lab.virtualhome.scene import SceneGraph, graph_problem
from reduction_lab.virtualhome.simulator import Prepared

_VIEWS = ("initial", "final")


@dataclass(frozen=True)
class Instance:
    """A task instance: a program on a scene, with VirtualHome's initial and final graphs.

    ``id_mapping`` maps the program's ``(class, instance number)`` objects to node ids,
    so that scripts in class-instance form can be read against this instance.
    """

    id: str
    scene: int
    title: str
    description: str
    init_graph: dict[str, Any] = field(hash=False, compare=False)
    final_graph: dict[str, Any] = field(hash=False, compare=False)
    script: tuple[str, ...]
    id_mapping: tuple[tuple[str, int, int], ...] = ()

    @cached_property
    def initial(self) -> SceneGraph:
        """The view of the initial graph (``init_graph`` stays the JSON that is written)."""
        return SceneGraph.from_json(self.init_graph)

    @cached_property
    def final(self) -> SceneGraph:
        """The view of VirtualHome's final graph."""
        return SceneGraph.from_json(self.final_graph)

    def __getstate__(self) -> dict[str, Any]:
        # The views are rebuilt on demand: a pickled instance carries the JSON only.
        return {k: v for k, v in self.__dict__.items() if k not in _VIEWS}

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)

    def node_classes(self) -> dict[int, str]:
        """The class name of each node of the initial graph."""
        return self.initial.classes()

    def object_ids(self) -> dict[tuple[str, int], int]:
        """``id_mapping`` as a mapping from ``(class, instance number)`` to node id."""
        return {(c, i): n for c, i, n in self.id_mapping}

    def counts(self) -> dict[str, Any]:
        relation_types = Counter(e.relation for e in self.initial.edges)
        return {
            "objects": len(self.initial.nodes),
            "relations": len(self.initial.edges),
            "relation_types": dict(sorted(relation_types.items())),
            "script_lines": len(self.script),
        }

    def to_json(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "scene": self.scene,
            "title": self.title,
            "description": self.description,
            "init_graph": self.init_graph,
            "final_graph": self.final_graph,
            "script": list(self.script),
            "counts": self.counts(),
            "id_mapping": [list(entry) for entry in self.id_mapping],
        }

    @staticmethod
    def from_json(record: dict[str, Any]) -> Instance:
        return Instance(
            id=str(record["id"]),
            scene=int(record["scene"]),
            title=str(record["title"]),
            description=str(record.get("description", "")),
            init_graph=record["init_graph"],
            final_graph=record["final_graph"],
            script=tuple(str(line) for line in record["script"]),
            id_mapping=tuple((str(c), int(i), int(n)) for c, i, n in record.get("id_mapping", [])),
        )


@dataclass(frozen=True)
class Outcome:
    """What preparing one program on one scene gave: an instance or the reason it did not."""

    program_id: str
    scene: int
    instance: Instance | None
    reason: str


def instance_seed(seed: int, scene: int, program_id: str) -> int:
    """The seed of one preparation: stable across runs, processes and orderings."""
    digest = hashlib.sha256(f"{seed}:{scene}:{program_id}".encode()).digest()
    return int.from_bytes(digest[:8], "big")


def select_programs(programs: list[Program], limit: int | None, seed: int) -> list[Program]:
    """The programs to map: all of them, or ``limit`` of them drawn with ``seed``."""
    if limit is None or limit >= len(programs):
        return list(programs)
    chosen = random.Random(seed).sample(range(len(programs)), limit)
    return [programs[i] for i in sorted(chosen)]


def failure_kind(message: str) -> str:
    """A VirtualHome error message with the objects taken out, to group failures by."""
    text = message.split("since ", 1)[-1]
    text = text.split(" when executing", 1)[0]
    text = re.sub(r"<[^>]*> \(\d+\)", "<obj>", text)
    text = re.sub(r"\d+", "N", text)
    return " ".join(text.split())[:80]


_worker_scenes: dict[int, dict[str, Any]] = {}


def _init_worker(located: DataDir, scenes: tuple[int, ...]) -> None:
    simulator.configure(located.resources_dir)
    for scene in scenes:
        _worker_scenes[scene] = data.load_scene(located, scene)


def _prepare_one(job: tuple[Program, int, int]) -> Outcome:
    program, scene, seed = job
    return _prepare(program, scene, _worker_scenes[scene], seed)


def prepare(located: DataDir, program: Program, scene: int, seed: int) -> Outcome:
    """One program on one scene, exactly as :func:`generate` prepares it with ``seed``.

    Needs ``simulator.configure`` first (``agreement.configure_simulator``).
    """
    return _prepare(program, scene, data.load_scene(located, scene), seed)


def _prepare(program: Program, scene: int, scene_graph: dict[str, Any], seed: int) -> Outcome:
    preparation = simulator.prepare(
        list(program.script),
        program.precond,
        scene_graph,
        instance_seed(seed, scene, program.id),
    )
    if preparation.status is not Prepared.EXECUTABLE:
        reason = str(preparation.status)
        if preparation.status is Prepared.NOT_EXECUTABLE:
            reason = f"not executable: {failure_kind(preparation.message)}"
        elif preparation.status is Prepared.ERROR:
            reason = f"preparation error: {preparation.message.split(':')[0]}"
        return Outcome(program.id, scene, None, reason)
    assert preparation.init_graph is not None and preparation.final_graph is not None
    instance = Instance(
        id=f"{program.id}@scene{scene}",
        scene=scene,
        title=program.title,
        description=program.description,
        init_graph=preparation.init_graph,
        final_graph=preparation.final_graph,
        script=preparation.script_lines,
        id_mapping=preparation.id_mapping,
    )
    return Outcome(program.id, scene, instance, "executable")


def generate(
    located: DataDir,
    scenes: Iterable[int],
    limit: int | None,
    seed: int,
    processes: int = 1,
    skip: frozenset[tuple[str, int]] = frozenset(),
) -> Iterator[Outcome]:
    """Prepare the selected programs on each scene, in order (scene, then program id),
    but the (program id, scene) pairs of ``skip`` (prepared before: :func:`resume`)."""
    scenes = tuple(scenes)
    for scene in scenes:
        data.load_scene(located, scene)  # fail early on a missing or malformed scene file
    simulator.configure(located.resources_dir)  # and on a bad resource file
    programs = select_programs(data.load_programs(located), limit, seed)
    jobs = (
        (program, scene, seed)
        for scene in scenes
        for program in programs
        if (program.id, scene) not in skip
    )
    yield from run(
        _prepare_one,
        jobs,
        Executor(processes),
        initializer=_init_worker,
        initargs=(located, scenes),
    )


def write_jsonl(
    instances: Iterable[Instance],
    path: Path,
    settings: Settings | None = None,
    *,
    append: bool = False,
) -> int:
    """Write instances one JSON object a line (gzipped if ``path`` ends in .gz), after a
    first line recording ``settings`` when given; ``append``: after what ``path`` holds.

    Each line is written whole (Ctrl-C is held back meanwhile). A new file that cannot
    be written is an error naming it, and leaves no file behind.
    """
    count = 0
    with files.writing(path, append=append) as handle:
        if settings is not None:
            handle.write(_line(settings.to_json()))
        for instance in instances:
            line = _line(instance.to_json())
            with interrupts_deferred():
                handle.write(line)
                handle.flush()
            count += 1
    return count


def _line(record: dict[str, Any]) -> str:
    return json.dumps(record, separators=(",", ":")) + "\n"


HEADER = "vh_instances"
"""The key of the first line of a file ``vh instances`` writes: the settings it was made
with, so that the same command resumes it (other readers skip that line)."""


@dataclass(frozen=True)
class Settings:
    """What an instances file was made with: the scenes, ``--sample`` and ``--seed``
    (its records are a function of these and the data directory)."""

    scenes: tuple[int, ...]
    sample: int | None
    seed: int

    def to_json(self) -> dict[str, Any]:
        return {HEADER: {"scenes": sorted(self.scenes), "sample": self.sample, "seed": self.seed}}

    def differences(self, recorded: dict[str, Any]) -> list[str]:
        """The flags whose value differs from ``recorded`` (a header's settings), as
        ``--flag HERE here, THERE there``."""
        here = self.to_json()[HEADER]
        shown = {"scenes": "--scene", "sample": "--sample", "seed": "--seed"}
        return [
            f"{shown[key]} {_show(here[key])} here, {_show(recorded.get(key))} there"
            for key in here
            if recorded.get(key) != here[key]
        ]


def _show(value: Any) -> str:
    if isinstance(value, list):
        return ",".join(map(str, value))
    return "unset" if value is None else str(value)


def _is_header(line: str | bytes) -> bool:
    prefix = '{"' + HEADER + '"'
    if isinstance(line, bytes):
        return line.startswith(prefix.encode())
    return line.startswith(prefix)


@dataclass(frozen=True)
class Resumed:
    """An instances file made ready to be continued: the (program id, scene) pairs it
    holds, and a notice when a line cut short by a hard kill was dropped."""

    done: frozenset[tuple[str, int]]
    notice: str | None = None


def resume(path: Path, settings: Settings) -> Resumed:
    """For ``vh instances --out path``: a new (or empty) file gets its settings line; a
    file made with the same ``settings`` keeps its whole records (a last one cut short
    is dropped, with a notice) and says which pairs it holds. A file made with other
    settings, or not by ``vh instances`` (no settings line), is refused, naming the
    flag: its records are not those this run would add to."""
    found = files.read_whole_lines(path) if path.exists() else files.WholeLines(())
    lines = found.lines
    if not lines:  # new, or not even its settings line was written whole
        write_jsonl((), path, settings)
        return Resumed(frozenset())
    if not _is_header(lines[0]):
        raise ReductionLabError(
            f"{path} holds no record of the settings it was made with "
            "(not written by this version of vh instances); remove it or use another --out",
            parameter="out",
        )
    try:
        recorded = json.loads(lines[0])[HEADER]
    except (ValueError, TypeError, KeyError):
        raise ReductionLabError(
            "not a settings line of vh instances", SourceLocation(str(path), 1, 1)
        ) from None
    if changed := settings.differences(recorded if isinstance(recorded, dict) else {}):
        raise ReductionLabError(
            f"{path} holds instances made with other settings ({'; '.join(changed)}); "
            "rerun with its settings or use another --out",
            parameter="out",
        )
    done = set()
    for number, raw in enumerate(lines[1:], start=2):
        if not raw.strip():
            continue
        text = files.decode_text(raw, str(path), number)
        try:
            record = json.loads(text)
            identifier, scene = str(record["id"]), int(record["scene"])
        except (ValueError, TypeError, KeyError):
            raise ReductionLabError(
                "not an instance record; remove it or use another --out",
                SourceLocation(str(path), number, 1),
            ) from None
        done.add((identifier.rsplit("@scene", 1)[0], scene))
    notice = None
    if not found.clean:
        files.replace_lines(path, lines)
        what = (
            f"a truncated last line ({found.dropped} bytes"
            if found.dropped
            else "the end of a gzip stream ("
        )
        notice = (
            f"{path}:{len(lines) + 1}: dropped {what}, cut short by an interrupted write); "
            "its instance is prepared again"
        )
    return Resumed(frozenset(done), notice)


def _existing(path: Path) -> Path:
    if not path.is_file():
        raise ReductionLabError(f"{path} does not exist", parameter="instances")
    return path


def iter_jsonl(path: Path) -> Iterator[Instance]:
    """Read an instances file written by :func:`write_jsonl`, one instance at a time."""
    for number, line in files.iter_lines(_existing(path)):
        if line.strip() and not (number == 1 and _is_header(line)):
            yield _parse_record(line, path, number)


def _parse_record(line: str, path: Path, number: int) -> Instance:
    where = SourceLocation(str(path), number, 1)
    try:
        instance = Instance.from_json(json.loads(line))
    except (json.JSONDecodeError, KeyError, TypeError, ValueError) as error:
        raise ReductionLabError(
            f"not an instance record ({type(error).__name__}: {error})", where
        ) from error
    for name, graph in (("init_graph", instance.init_graph), ("final_graph", instance.final_graph)):
        problem = graph_problem(graph)
        if problem is not None:
            raise ReductionLabError(f"not an instance record ({name}: {problem})", where)
    return instance


def read_jsonl(path: Path) -> list[Instance]:
    """All instances of a file."""
    return list(iter_jsonl(path))


def count_jsonl(path: Path) -> int:
    """The number of instances in a file (without parsing them; the whole file is read,
    so a file that is not UTF-8 or a truncated gzip file is an error before any work)."""
    return sum(
        1
        for number, line in files.iter_lines(_existing(path))
        if line.strip() and not (number == 1 and _is_header(line))
    )


def find_instance(path: Path, instance_id: str) -> Instance | None:
    """The instance with ``instance_id``, parsing only that line."""
    needle = '"id":' + json.dumps(instance_id)
    for number, line in files.iter_lines(_existing(path)):
        if needle in line[:400] or needle.replace(":", ": ") in line[:400]:
            instance = _parse_record(line, path, number)
            if instance.id == instance_id:
                return instance
    return None


def summarize(outcomes: Iterable[Outcome]) -> dict[int, dict[str, Any]]:
    """Per scene: how many programs were tried, how many executed, why the others did not."""
    summary: dict[int, dict[str, Any]] = {}
    for outcome in outcomes:
        entry = summary.setdefault(
            outcome.scene, {"programs": 0, "executable": 0, "reasons": Counter()}
        )
        entry["programs"] += 1
        if outcome.reason == "executable":
            entry["executable"] += 1
        else:
            entry["reasons"][outcome.reason] += 1
    return summary
