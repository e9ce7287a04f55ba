"""VirtualHome script lines: ``[WALK] <kitchen> (11)`` and ``[PUTIN] <cup> (27) <sink> (41)``.

A line names an action and zero to two objects, each as ``<class> (number)``. The
number is a graph node id (node-id form, what VirtualHome's executor runs with
instance selection) or an instance number of the class (class-instance form, as in
the crowd-sourced programs); ``(1.27)`` names both, as VirtualHome's own dumps do.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field

from reduction_lab.errors import ReductionLabError, SourceLocation

# The actions of VirtualHome's evolving-graph executor (``scripts.Action``) and the
# number of objects each takes. LOOKAT_MEDIUM is an alias of LOOKAT in VirtualHome.
ACTION_ARITY: Mapping[str, int] = {
    "CLOSE": 1,
    "DRINK": 1,
    "FIND": 1,
    "WALK": 1,
    "GRAB": 1,
    "LOOKAT": 1,
    "LOOKAT_SHORT": 1,
    "LOOKAT_MEDIUM": 1,
    "LOOKAT_LONG": 1,
    "OPEN": 1,
    "POINTAT": 1,
    "PUTBACK": 2,
    "PUTIN": 2,
    "PUTOBJBACK": 1,
    "RUN": 1,
    "SIT": 1,
    "STANDUP": 0,
    "SWITCHOFF": 1,
    "SWITCHON": 1,
    "TOUCH": 1,
    "TURNTO": 1,
    "WATCH": 1,
    "WIPE": 1,
    "PUTON": 1,
    "PUTOFF": 1,
    "GREET": 1,
    "DROP": 1,
    "READ": 1,
    "LIE": 1,
    "POUR": 2,
    "TYPE": 1,
    "PUSH": 1,
    "PULL": 1,
    "MOVE": 1,
    "WASH": 1,
    "RINSE": 1,
    "SCRUB": 1,
    "SQUEEZE": 1,
    "PLUGIN": 1,
    "PLUGOUT": 1,
    "CUT": 1,
    "EAT": 1,
    "SLEEP": 0,
    "WAKEUP": 0,
    "RELEASE": 1,
}

_LINE = re.compile(r"^\s*\[(?P<action>[A-Za-z_]+)\](?P<rest>.*)$")
_PARAM = re.compile(r"\s*<(?P<name>[^<>]+?)>\s*\((?P<number>[0-9]+(?:\.[0-9]+)?)\)")


@dataclass(frozen=True)
class ScriptObject:
    """``<name> (number)``; ``node`` is the node id when the line says it (``(1.27)``).

    ``column`` is where the object starts in its line (1-based), for errors; it takes no
    part in comparisons.
    """

    name: str
    number: int
    node: int | None = None
    column: int | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class ScriptLine:
    """One script line: an upper-case VirtualHome action and its objects."""

    action: str
    objects: tuple[ScriptObject, ...]
    lineno: int | None = field(default=None, compare=False, repr=False)  # in its file

    def node_ids(self) -> tuple[int, ...]:
        """The node ids of a node-id line."""
        return tuple(o.node if o.node is not None else o.number for o in self.objects)

    def format(self) -> str:
        """The line in VirtualHome's node-id form."""
        parts = [f"[{self.action}]"]
        parts += [
            f"<{o.name}> ({o.node if o.node is not None else o.number})" for o in self.objects
        ]
        return " ".join(parts)


def parse_line(text: str, filename: str = "<script>", line: int = 1) -> ScriptLine:
    """Parse one line; raise a :class:`ReductionLabError` naming file, line and column."""
    match = _LINE.match(text)
    if match is None:
        column = len(text) - len(text.lstrip()) + 1
        raise ReductionLabError(
            f"malformed script line {text.strip()!r}: expected '[ACTION] <object> (id)'",
            SourceLocation(filename, line, column),
        )
    action = match.group("action").upper()
    if action not in ACTION_ARITY:
        raise ReductionLabError(
            f"unknown action [{match.group('action')}] (VirtualHome's executor knows "
            f"{len(ACTION_ARITY)} actions, e.g. [WALK], [GRAB], [PUTIN])",
            SourceLocation(filename, line, match.start("action") + 1),
        )
    rest, offset = match.group("rest"), match.start("rest")
    objects: list[ScriptObject] = []
    position = 0
    while position < len(rest.rstrip()):
        param = _PARAM.match(rest, position)
        if param is None:
            remainder = rest[position:]
            column = offset + position + len(remainder) - len(remainder.lstrip()) + 1
            raise ReductionLabError(
                f"malformed object {remainder.strip()!r}: expected '<class> (id)'",
                SourceLocation(filename, line, column),
            )
        number, name = param.group("number"), param.group("name")
        column = offset + param.start("name")  # the '<' before the name, 1-based
        if not name.isprintable():
            raise ReductionLabError(
                f"malformed object <{name!r}>: a class name is printable text",
                SourceLocation(filename, line, column),
            )
        if "." in number:
            instance, node = number.split(".")
            objects.append(ScriptObject(_class(name), int(instance), int(node), column))
        else:
            objects.append(ScriptObject(_class(name), int(number), None, column))
        position = param.end()
    if len(objects) != ACTION_ARITY[action]:
        raise ReductionLabError(
            f"[{action}] takes {ACTION_ARITY[action]} object(s), got {len(objects)}",
            SourceLocation(filename, line, 1),
        )
    return ScriptLine(action, tuple(objects), line)


def _class(name: str) -> str:
    return name.strip().lower().replace(" ", "_")


def parse_script(text: str, filename: str = "<script>") -> tuple[ScriptLine, ...]:
    """Parse a script: one line each; blank lines and ``#`` comments are skipped.

    Lines without a ``[`` (a program file's title and description) are skipped too,
    as VirtualHome's ``read_script`` does.
    """
    lines = []
    for number, raw in enumerate(text.splitlines(), start=1):
        stripped = raw.strip()
        if not stripped or stripped.startswith("#") or "[" not in stripped:
            continue
        lines.append(parse_line(raw, filename, number))
    return tuple(lines)


def format_script(lines: Iterable[ScriptLine]) -> str:
    """The script in node-id form, one line each."""
    return "".join(line.format() + "\n" for line in lines)


def no_aliases(name: str) -> tuple[str, ...]:
    """No other names for a class: the default alias lookup of :func:`to_node_ids`."""
    return ()


def to_node_ids(
    lines: Iterable[ScriptLine],
    classes: Mapping[int, str],
    id_mapping: Mapping[tuple[str, int], int],
    filename: str = "<script>",
    aliases: Callable[[str], Iterable[str]] = no_aliases,
) -> tuple[ScriptLine, ...]:
    """Resolve every object to a node id of the graph whose classes are ``classes``.

    ``<cup> (1.27)`` is node 27. ``<cup> (27)`` is node 27 when node 27 is a cup (or of
    one of ``aliases("cup")``, the names VirtualHome's preparation may have renamed it
    to); otherwise it is instance 27 of class cup (or of an alias), looked up in
    ``id_mapping``, the instance's mapping from the program's objects to nodes. When
    neither is there the line is an error at the object's line and column: a number is
    never taken as a node of another class.

    >>> classes = {1: "bathroom", 417: "computer"}
    >>> line = parse_line("[SWITCHON] <computer> (417)")
    >>> to_node_ids([line], classes, {})[0].format()
    '[SWITCHON] <computer> (417)'
    >>> try:
    ...     to_node_ids([parse_line("[FIND] <unicorn> (1)")], classes, {})
    ... except ReductionLabError as error:
    ...     print(error)
    <script>:1:8: object <unicorn> (1) is neither node 1 (a <bathroom>) nor instance 1 of
    <unicorn> among the task's objects
    """
    resolved = []
    for index, line in enumerate(lines, start=1):
        objects = []
        for obj in line.objects:
            where = SourceLocation(filename, line.lineno or index, obj.column or 1)
            node = obj.node
            if node is None:
                node = _resolve(obj, classes, id_mapping, [obj.name, *aliases(obj.name)], where)
            if node not in classes:
                raise ReductionLabError(
                    f"object id {node} (<{obj.name}>) is not in the graph", where
                )
            objects.append(ScriptObject(classes[node], obj.number, node, obj.column))
        resolved.append(ScriptLine(line.action, tuple(objects), line.lineno))
    return tuple(resolved)


def _resolve(
    obj: ScriptObject,
    classes: Mapping[int, str],
    id_mapping: Mapping[tuple[str, int], int],
    names: list[str],
    where: SourceLocation,
) -> int:
    """The node of ``<name> (n)``: node n if it is of one of ``names``, else instance n."""
    if classes.get(obj.number) in names:
        return obj.number
    for name in names:
        if (name, obj.number) in id_mapping:
            return id_mapping[(name, obj.number)]
    found = classes.get(obj.number)
    node = f"node {obj.number} (a <{found}>)" if found is not None else f"node {obj.number}"
    raise ReductionLabError(
        f"object <{obj.name}> ({obj.number}) is neither {node} nor instance {obj.number} "
        f"of <{obj.name}> among the task's objects",
        where,
    )
