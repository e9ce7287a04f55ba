"""The VirtualHome data directory: scene graphs, resource files and task programs.

Two layouts are read: the project's ``programs.jsonl`` (one program a line) and the
official release ``programs_processed_precond_nograb_morepreconds`` with
``withoutconds/<subset>/<file>.txt`` and ``initstate/<subset>/<file>.json``. The
directory is given by ``--data-dir``, else ``$REDUCTION_LAB_DATA_DIR``, else
``../shared/virtualhome`` when it exists. Data is read in place, never copied.
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from reduction_lab.errors import ReductionLabError, SourceLocation
from reduction_lab.virtualhome import files
from reduction_lab.virtualhome.scene import graph_problem

ENV_VAR = "REDUCTION_LAB_DATA_DIR"
DEFAULT_DIR = Path("..") / "shared" / "virtualhome"
SCENE_FILE = re.compile(r"TrimmedTestScene([1-9][0-9]*)_graph\.json")
"""A scene graph's file name: VirtualHome's ``example_graphs/`` names its trimmed test
scenes so (the release has seven, this project's shared data the first six)."""


@dataclass(frozen=True)
class Program:
    """One crowd-sourced task program: script lines in class-instance form, preconditions."""

    id: str
    title: str
    description: str
    script: tuple[str, ...]
    precond_json: str  # kept as JSON text so the dataclass stays immutable and hashable

    @property
    def precond(self) -> list[dict[str, Any]]:
        return json.loads(self.precond_json)


@dataclass(frozen=True)
class DataDir:
    """A located data directory: where its scenes, resources and programs are."""

    root: Path
    scenes_dir: Path
    resources_dir: Path

    def scene_path(self, scene: int) -> Path:
        return self.scenes_dir / f"TrimmedTestScene{scene}_graph.json"

    def scenes(self) -> tuple[int, ...]:
        """The numbers of the scenes whose graphs the directory holds, ascending."""
        try:
            names = [path.name for path in self.scenes_dir.iterdir() if path.is_file()]
        except OSError as error:
            raise ReductionLabError(
                f"{self.scenes_dir}: cannot read ({error.strerror or error})"
            ) from None
        found = (SCENE_FILE.fullmatch(name) for name in names)
        return tuple(sorted(int(match.group(1)) for match in found if match))

    def require_scene(self, scene: int) -> Path:
        """The graph file of ``scene``; a scene the directory lacks is an error naming
        the scenes it has."""
        present = self.scenes()
        if scene not in present:
            have = ", ".join(map(str, present)) or "none"
            raise ReductionLabError(
                f"{self.scene_path(scene)} does not exist (scenes in {self.scenes_dir}: {have})",
                parameter="scene",
                value=scene,
            )
        return self.scene_path(scene)


def resolve_data_dir(flag: str | None) -> DataDir:
    """Locate the data directory from the flag, the environment or the default."""
    if flag is not None:
        root, origin = Path(flag), None  # the errors name the parameter
    elif os.environ.get(ENV_VAR):
        root, origin = Path(os.environ[ENV_VAR]), f"${ENV_VAR}"
    else:
        root, origin = DEFAULT_DIR, "the default ../shared/virtualhome"
        if not root.is_dir():
            raise ReductionLabError(
                f"no VirtualHome data directory: pass --data-dir DIR or set ${ENV_VAR} "
                f"({root} does not exist)"
            )

    def refused(why: str) -> ReductionLabError:
        if origin is None:
            return ReductionLabError(f"{root} {why}", parameter="data_dir")
        return ReductionLabError(f"{origin}: {root} {why}")

    if not root.is_dir():
        raise refused("is not a directory")
    scenes_dir = _first_dir(root, ("scenes", "example_graphs"))
    resources_dir = _first_dir(root, ("resources",))
    if scenes_dir is None:
        raise refused("has no scenes/ directory of scene graphs")
    if resources_dir is None:
        raise refused("has no resources/ directory")
    return DataDir(root, scenes_dir, resources_dir)


def data_dir_available(flag: str | None = None) -> DataDir | None:
    """The data directory, or ``None`` when there is none (for tests that skip)."""
    try:
        return resolve_data_dir(flag)
    except ReductionLabError:
        return None


def _first_dir(root: Path, names: tuple[str, ...]) -> Path | None:
    for name in names:
        if (root / name).is_dir():
            return root / name
    return None


def load_scene(data: DataDir, scene: int) -> dict[str, Any]:
    """The scene graph ``TrimmedTestScene<scene>`` in VirtualHome's ``{nodes, edges}`` form.

    A scene the directory lacks is an error naming the scenes it has; a file that is not
    a scene graph (:func:`scene.graph_problem`) is an error naming it.
    """
    path = data.require_scene(scene)
    graph = files.read_json(path)
    problem = graph_problem(graph)
    if problem is not None:
        raise ReductionLabError(f"{path}: not a scene graph ({problem})")
    return {"nodes": graph["nodes"], "edges": graph["edges"]}


def load_programs(data: DataDir) -> list[Program]:
    """All programs, sorted by id, from ``programs.jsonl`` or the official layout."""
    jsonl = data.root / "programs.jsonl"
    if jsonl.is_file():
        programs = list(_programs_from_jsonl(jsonl))
    else:
        release = _release_root(data.root)
        if release is None:
            raise ReductionLabError(
                f"{data.root}: no programs.jsonl and no withoutconds/ + initstate/ directories"
            )
        programs = list(_programs_from_release(release))
    return sorted(programs, key=lambda program: program.id)


def _programs_from_jsonl(path: Path) -> Iterator[Program]:
    for number, line in files.iter_lines(path):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
            yield Program(
                id=str(record["id"]),
                title=str(record.get("title", "")),
                description=str(record.get("description", "")),
                script=tuple(str(s) for s in record["script"]),
                precond_json=json.dumps(record.get("precond", [])),
            )
        except (json.JSONDecodeError, KeyError, TypeError) as error:
            raise ReductionLabError(
                f"not a program record ({type(error).__name__}: {error})",
                SourceLocation(str(path), number, 1),
            ) from error


def _release_root(root: Path) -> Path | None:
    for candidate in (root, root / "programs_processed_precond_nograb_morepreconds"):
        if (candidate / "withoutconds").is_dir() and (candidate / "initstate").is_dir():
            return candidate
    return None


def _programs_from_release(root: Path) -> Iterator[Program]:
    for txt in sorted((root / "withoutconds").glob("*/*.txt")):
        subset, stem = txt.parent.name, txt.stem
        lines = txt.read_text(encoding="utf-8", errors="replace").split("\n")
        title = lines[0].strip() if lines else ""
        description = lines[1].strip() if len(lines) > 1 else ""
        script = tuple(line.strip() for line in lines[2:] if line.strip().startswith("["))
        precond_path = root / "initstate" / subset / f"{stem}.json"
        precond = files.read_json(precond_path) if precond_path.is_file() else []
        yield Program(f"{subset}/{stem}", title, description, script, json.dumps(precond))
