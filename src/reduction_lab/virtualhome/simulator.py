"""Adapter to VirtualHome's evolving-graph executor (PyPI wheel ``virtualhome==2.3.0``).

The CLMASP paper (Section "Evaluation") judges plans by executing them in VirtualHome
v2.3.0. This module is the only place that touches the wheel. It works around four
defects of the wheel (each marked ``WORKAROUND``) and otherwise uses the simulator as
it is: :func:`prepare` is VirtualHome's own ``check_script`` and :func:`execute` its
``ScriptExecutor.execute``.
"""

from __future__ import annotations

import copy
import importlib
import importlib.metadata
import importlib.util
import random
import sys
import types
from collections.abc import Iterator
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path
from typing import Any

from reduction_lab import extras
from reduction_lab.errors import ReductionLabError

_RESOURCE_FILES = {
    "load_name_equivalence": "class_name_equivalence.json",
    "load_object_states": "object_states.json",
    "load_object_placing": "object_script_placing.json",
    "load_properties_data": "properties_data.json",
}
_PLACING = "object_script_placing.json"  # lists of {destination, relation, room}


@dataclass(frozen=True)
class Execution:
    """The outcome of executing a script (node-id form) on a graph.

    ``failed_line`` is the 0-based index of the first line the executor rejected,
    ``None`` when the whole script executed; ``final_graph`` is the state after the
    last successful line (VirtualHome's own ``to_dict`` form).
    """

    executable: bool
    failed_line: int | None
    message: str
    final_graph: dict[str, Any]


class Prepared(StrEnum):
    """What VirtualHome's ``check_script`` made of one program on one scene."""

    EXECUTABLE = "executable"
    UNPARSABLE = "unparsable"  # the script's lines are not VirtualHome's syntax
    NOT_EXECUTABLE = "not_executable"  # the executor rejected a line
    ERROR = "error"  # the preparation itself failed (its asserts, a missing key)


@dataclass(frozen=True)
class Preparation:
    """The outcome of VirtualHome's ``check_script`` for one program on one scene."""

    status: Prepared
    message: str
    init_graph: dict[str, Any] | None
    final_graph: dict[str, Any] | None
    script_lines: tuple[str, ...]
    id_mapping: tuple[tuple[str, int, int], ...]


_modules: dict[str, types.ModuleType] = {}
_configured_resources: Path | None = None
# Read from the resource files once per configure(): every execution and every alias
# lookup needs them, and the executor only reads them.
_name_equivalence: dict[str, list[str]] | None = None
_unity2script: dict[str, str] | None = None


def _import_evolving_graph() -> dict[str, types.ModuleType]:
    if _modules:
        return _modules
    spec = importlib.util.find_spec("virtualhome") if extras.importable("virtualhome") else None
    if spec is None or not spec.submodule_search_locations:
        raise ReductionLabError(
            "the reference simulator (VirtualHome) is not installed: "
            f"{extras.SIMULATOR_INSTALL} and {extras.install_hint(extras.Extra.VH)}"
        )
    _check_version()
    absent = extras.missing(extras.Extra.VH)
    if absent:
        raise extras.missing_error(extras.Extra.VH, "the reference simulator", absent)
    root = Path(next(iter(spec.submodule_search_locations)))
    # WORKAROUND 1: virtualhome/__init__.py reads sys.path[5] and imports the Unity
    # client, so `import virtualhome` fails. Register the two parent packages as empty
    # packages with the real __path__, so that the subpackage evolving_graph (which
    # needs only numpy, termcolor and tqdm) imports without running those __init__s.
    for name, path in (("virtualhome", root), ("virtualhome.simulation", root / "simulation")):
        if name not in sys.modules:
            package = types.ModuleType(name)
            package.__path__ = [str(path)]
            sys.modules[name] = package
    try:
        for short in ("utils", "scripts", "environment", "execution", "check_programs"):
            _modules[short] = importlib.import_module(
                f"virtualhome.simulation.evolving_graph.{short}"
            )
    except ModuleNotFoundError as error:
        _modules.clear()
        raise extras.missing_error(
            extras.Extra.VH, "the reference simulator", (error.name or str(error),)
        ) from None
    _fix_joined_executor(_modules["execution"])
    _fix_set_orders(_modules["scripts"], _modules["environment"])
    return _modules


def _check_version() -> None:
    """The installed wheel is the one the workarounds below are written for."""
    try:
        version = importlib.metadata.version("virtualhome")
    except importlib.metadata.PackageNotFoundError:
        version = None  # a source checkout on the path: taken as it is
    if version is not None and version != extras.SIMULATOR_VERSION:
        raise ReductionLabError(
            f"the reference simulator is virtualhome {version}; the adapter is written for "
            f"{extras.SIMULATOR_VERSION} (its defects worked around here): "
            f"run `{extras.SIMULATOR_INSTALL}`"
        )


def _fix_joined_executor(execution: types.ModuleType) -> None:
    # WORKAROUND 2: JoinedExecutor.execute(script, state, info, char_index) lacks the
    # `modify` and `in_place` parameters that FindExecutor passes to it, so every
    # [Find] of an object the character is not close to raises TypeError. Same body,
    # with the two parameters passed on to the joined executors.
    def execute(
        self: Any,
        script: Any,
        state: Any,
        info: Any,
        char_index: int,
        modify: bool = True,
        in_place: bool = False,
    ) -> Iterator[Any]:
        for executor in self.executors:
            yield from executor.execute(script, state, info, char_index, modify, in_place)

    execution.JoinedExecutor.execute = execute


def _fix_set_orders(scripts: types.ModuleType, environment: types.ModuleType) -> None:
    # WORKAROUND 4: three places iterate a set whose elements hash by a string (the
    # script's (class, instance) pairs; the Property, State and Relation enums, which
    # hash by name), so their order, and with it the preparation, changes with
    # PYTHONHASHSEED from one run to the next:
    # - Script.obtain_objects returns list(set(...)); add_missing_object_from_script
    #   numbers the objects it adds (1000, 1001, ...) and matches same-class objects to
    #   scene nodes in that order. Same objects, in order of first appearance.
    # - GraphNode.to_dict lists its `properties` and `states` sets. Same lists, in the
    #   enums' order (the order the scene files list properties in).
    # - EnvironmentState.to_dict iterates `new pairs | graph pairs`, a set of
    #   (node id, Relation). Same edges, the graph's pairs first, in insertion order.
    def obtain_objects(self: Any) -> list[tuple[str, int]]:
        return list(
            dict.fromkeys(
                (parameter.name, parameter.instance)
                for script_line in self._script_lines
                for parameter in script_line.parameters
            )
        )

    def node_to_dict(self: Any) -> dict[str, Any]:
        return {
            "id": self.id,
            "class_name": self.class_name,
            "category": self.category,
            "properties": [p.name for p in sorted(self.properties, key=_enum_value)],
            "states": [s.name for s in sorted(self.states, key=_enum_value)],
            "prefab_name": self.prefab_name,
            "bounding_box": None if self.bounding_box is None else self.bounding_box.to_dict(),
        }

    def state_to_dict(self: Any) -> dict[str, Any]:
        edges: list[dict[str, Any]] = []
        from_pairs = dict.fromkeys([*self._graph.get_from_pairs(), *self._new_edges_from])
        for from_n, r in from_pairs:
            for to_n in self.get_node_ids_from(from_n, r):
                edges.append({"from_id": from_n, "relation_type": r.name, "to_id": to_n})
        return {"nodes": [n.to_dict() for n in self.get_nodes()], "edges": edges}

    scripts.Script.obtain_objects = obtain_objects
    environment.GraphNode.to_dict = node_to_dict
    environment.EnvironmentState.to_dict = state_to_dict


def _enum_value(member: Any) -> Any:
    return member.value


def configure(resources_dir: Path) -> dict[str, types.ModuleType]:
    """Import the executor and point its resource loaders at ``resources_dir``.

    Each resource file is read first with the wheel's own loader; one that is missing,
    not JSON or not of the shape the executor reads is an error naming it (else every
    preparation would fail on it alike).
    """
    global _configured_resources, _name_equivalence, _unity2script
    modules = _import_evolving_graph()
    resources_dir = resources_dir.resolve()
    if _configured_resources == resources_dir:
        return modules
    paths = {loader: resources_dir / name for loader, name in _RESOURCE_FILES.items()}
    for loader, path in paths.items():
        check_resource(path, getattr(modules["utils"], loader))
    for loader, path in paths.items():
        # WORKAROUND 3: the wheel does not ship virtualhome/resources/, and the
        # loaders join their default `file_name` to the package directory. An
        # absolute default makes os.path.join return it unchanged.
        getattr(modules["utils"], loader).__defaults__ = (str(path),)
    _configured_resources = resources_dir
    _name_equivalence = _unity2script = None
    return modules


def check_resource(path: Path, loader: Any = None) -> None:
    """Refuse a resource file of the simulator that is missing, not UTF-8 JSON, not an
    object of lists, or (given the wheel's ``loader``) one that the loader rejects."""
    from reduction_lab.virtualhome import files

    if not path.is_file():
        raise ReductionLabError(f"{path}: resource file of the simulator not found")
    value = files.read_json(path)
    element = dict if path.name == _PLACING else str
    if not isinstance(value, dict) or not all(
        isinstance(v, list) and all(isinstance(x, element) for x in v) for v in value.values()
    ):
        kind = "objects" if element is dict else "strings"
        raise ReductionLabError(
            f"{path}: not a resource file of the simulator (expected an object of lists of {kind})"
        )
    if loader is None:
        return
    try:
        loader(str(path))
    except Exception as error:  # the wheel's own KeyError on an unknown property, ...
        raise ReductionLabError(
            f"{path}: not a resource file of the simulator ({type(error).__name__}: {error})"
        ) from None


def available() -> str | None:
    """``None`` when the simulator can be imported, otherwise the reason it cannot."""
    try:
        _import_evolving_graph()
    except ReductionLabError as error:
        return str(error)
    return None


def name_equivalence() -> dict[str, list[str]]:
    """VirtualHome's class-name equivalence table (needs :func:`configure` first).

    Read once per configuration and shared: callers must not change it.
    """
    global _name_equivalence
    if _name_equivalence is None:
        _name_equivalence = _modules["utils"].load_name_equivalence()
    return _name_equivalence


# VirtualHome's preparation maps a room the scene lacks to this one
# (utils.graph_dict_helper.equivalent_rooms).
_EQUIVALENT_ROOMS = {
    "kitchen": "dining_room",
    "dining_room": "kitchen",
    "entrance_hall": "living_room",
    "home_office": "living_room",
    "living_room": "home_office",
    "kids_bedroom": "bedroom",
}


def script_aliases(name: str) -> list[str]:
    """The names VirtualHome's preparation may have renamed a script class to.

    It renames objects to their script names (``build_unity2object_script`` over the
    class-name equivalence table) and rooms the scene lacks to an equivalent room.
    """
    global _unity2script
    if _unity2script is None:
        _unity2script = _modules["utils"].build_unity2object_script(name_equivalence())
    unity2script = _unity2script
    names = []
    renamed = unity2script.get(name.replace("_", ""), unity2script.get(name))
    if renamed is not None:
        names.append(str(renamed).lower().replace(" ", "_"))
    room = name
    while room in _EQUIVALENT_ROOMS and _EQUIVALENT_ROOMS[room] not in names:
        room = _EQUIVALENT_ROOMS[room]
        names.append(room)
    return [n for n in names if n != name]


def prepare(
    program_lines: list[str], precond: list[dict[str, Any]], scene: dict[str, Any], seed: int
) -> Preparation:
    """Map a crowd-sourced program onto a scene with VirtualHome's ``check_script``.

    ``random`` is seeded with ``seed`` first: the preparation places random objects.
    """
    modules = _modules
    if not modules or _configured_resources is None:
        raise ReductionLabError("internal: simulator.configure() was not called")
    check_programs = modules["check_programs"]
    random.seed(seed)
    try:
        message, final_state, graph_states, _graph, id_mapping, _info, _helper, script = (
            check_programs.check_script(
                list(program_lines),
                copy.deepcopy(precond),
                None,
                inp_graph_dict=copy.deepcopy(scene),
                id_mapping={},
                info={},
            )
        )
    except Exception as error:  # the preparation's own asserts and KeyErrors
        return Preparation(Prepared.ERROR, f"{type(error).__name__}: {error}", None, None, (), ())
    if message is None:
        return Preparation(
            Prepared.UNPARSABLE, "script cannot be parsed by VirtualHome", None, None, (), ()
        )
    lines = tuple(_format_line(line) for line in script)
    mapping = tuple(
        sorted((name, int(inst), int(node)) for (name, inst), node in id_mapping.items())
    )
    if final_state is None or not graph_states or "is not executable" in message:
        return Preparation(
            Prepared.NOT_EXECUTABLE,
            message,
            graph_states[0] if graph_states else None,
            None,
            lines,
            mapping,
        )
    return Preparation(
        Prepared.EXECUTABLE, message, graph_states[0], graph_states[-1], lines, mapping
    )


def _format_line(script_line: Any) -> str:
    text = f"[{script_line.action.name}]"
    for parameter in script_line.parameters:
        text += f" <{parameter.name}> ({parameter.instance})"
    return text


def execute(lines: list[str], graph: dict[str, Any], with_graph: bool = True) -> Execution:
    """Execute a node-id script with VirtualHome's ``ScriptExecutor.execute``.

    An exception raised by an executor (VirtualHome's [PutOff] and [LookAt_short]
    crash) counts as a rejection of that line, with the exception as the reason.
    Without ``with_graph`` only the verdict and the message are computed (faster):
    ``failed_line`` is then ``None`` and ``final_graph`` empty.
    """
    modules = _modules
    if not modules or _configured_resources is None:
        raise ReductionLabError("internal: simulator.configure() was not called")
    scripts = modules["scripts"]
    try:
        script = scripts.read_script_from_list_string(list(lines))
    except scripts.ScriptParseException as error:
        raise ReductionLabError(f"VirtualHome cannot parse the script: {error}") from error
    # EnvironmentGraph only reads the dictionary (it builds its own node objects).
    environment_graph = modules["environment"].EnvironmentGraph(graph)
    executor = modules["execution"].ScriptExecutor(environment_graph, name_equivalence())
    try:
        executable, state, states = executor.execute(script, w_graph_list=with_graph)
    except Exception as error:  # an executor's own crash on this line
        if not with_graph:
            return Execution(False, None, f"simulator raised {type(error).__name__}: {error}", {})
        failed = _crashed_line(modules, environment_graph, script)
        return Execution(False, failed, f"simulator raised {type(error).__name__}: {error}", {})
    if not with_graph:
        return Execution(
            bool(executable),
            None,
            "executable" if executable else executor.info.get_error_string(),
            {},
        )
    if executable:
        return Execution(True, None, "executable", state.to_dict())
    return Execution(False, len(states) - 1, executor.info.get_error_string(), state.to_dict())


def _crashed_line(modules: dict[str, types.ModuleType], graph: Any, script: Any) -> int:
    # The executor does not say which line crashed; the shortest crashing prefix does.
    for end in range(1, len(script) + 1):
        executor = modules["execution"].ScriptExecutor(graph, name_equivalence())
        try:
            executor.execute(modules["scripts"].Script(script[:end]), w_graph_list=False)
        except Exception:
            return end - 1
    return len(script) - 1
