"""A typed, immutable view of a VirtualHome environment graph.

VirtualHome writes a scene as JSON, ``{"nodes": [...], "edges": [...]}``: a node has an
``id``, a ``class_name`` (its object category), a ``category`` (``Rooms``,
``Characters``, ``Props``, ...), ``properties`` (``GRABBABLE``, ``CAN_OPEN``, ...) and
``states`` (``CLOSED``, ``ON``, ...); an edge is ``(from_id, relation_type, to_id)``
(``INSIDE``, ``ON``, ``CLOSE``, ``FACING``, ``BETWEEN``, ...). :class:`SceneGraph` reads
that JSON once, :meth:`SceneGraph.to_json` gives it back, and the lookups below replace
``graph["nodes"]`` walks. The simulator adapter still hands the JSON to VirtualHome.

>>> graph = SceneGraph.from_json({
...     "nodes": [graph_node(1, "character", "Characters", [], []),
...               graph_node(2, "kitchen", "Rooms", [], []),
...               graph_node(3, "cup", "Props", ["GRABBABLE"], ["CLEAN"])],
...     "edges": graph_edges((1, "INSIDE", 2), (3, "INSIDE", 2)),
... })
>>> graph.character(), sorted(graph.rooms()), graph.node(3).class_name
(1, [2], 'cup')
>>> [edge.from_id for edge in graph.edges_to(2)]
[1, 3]
>>> graph.to_json() == SceneGraph.from_json(graph.to_json()).to_json()
True
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from enum import StrEnum
from functools import cached_property
from typing import Any

CHARACTER_CLASS = "character"
ROOM_CATEGORY = "Rooms"


class Relation(StrEnum):
    """The relation types of VirtualHome's executor (``simulation/evolving_graph/
    environment.py``'s ``Relation``), as scene graphs spell them.

    >>> Relation.INSIDE.fluent, Relation.HOLDS_RH.fluent, Relation.of_fluent("on")
    ('in', 'holds_rh', <Relation.ON: 'ON'>)
    """

    ON = "ON"
    INSIDE = "INSIDE"
    BETWEEN = "BETWEEN"
    CLOSE = "CLOSE"
    FACING = "FACING"
    HOLDS_RH = "HOLDS_RH"
    HOLDS_LH = "HOLDS_LH"
    SITTING = "SITTING"

    @property
    def fluent(self) -> str:
        """The world model's name of the relation (``relation(in,5,2)``, the fluent
        ``in(5,2)``): the type in lower case, INSIDE as ``in`` as the paper writes it."""
        return "in" if self is Relation.INSIDE else self.value.lower()

    @staticmethod
    def of_fluent(name: str) -> Relation:
        """The relation a world-model name stands for (``in`` is INSIDE)."""
        return Relation.INSIDE if name == "in" else Relation(name.upper())


@dataclass(frozen=True)
class Node:
    """An object of the scene: its id, class, category, properties and states.

    ``raw`` is the node as VirtualHome wrote it, as ``(key, value)`` pairs in its order, so
    that :meth:`to_json` gives back every field, also those (``prefab_name``,
    ``bounding_box``) not typed here.
    """

    id: int
    class_name: str
    category: str
    properties: tuple[str, ...]
    states: tuple[str, ...]
    raw: tuple[tuple[str, Any], ...] = field(default=(), compare=False, repr=False)

    @property
    def is_character(self) -> bool:
        return self.class_name == CHARACTER_CLASS

    @property
    def is_room(self) -> bool:
        return self.category == ROOM_CATEGORY

    @staticmethod
    def from_json(record: Mapping[str, Any]) -> Node:
        return Node(
            id=int(record["id"]),
            class_name=str(record.get("class_name", "")),
            category=str(record.get("category", "")),
            properties=tuple(str(p) for p in record.get("properties", [])),
            states=tuple(str(s) for s in record.get("states", [])),
            raw=tuple(record.items()),
        )

    def to_json(self) -> dict[str, Any]:
        if self.raw:
            return dict(self.raw)
        return graph_node(
            self.id, self.class_name, self.category, list(self.properties), list(self.states)
        )


@dataclass(frozen=True)
class Edge:
    """A relation ``from_id --relation--> to_id`` (the relation as VirtualHome spells it)."""

    from_id: int
    relation: str
    to_id: int

    @property
    def kind(self) -> Relation | None:
        """The relation's type, ``None`` for one VirtualHome's executor does not know."""
        try:
            return Relation(self.relation.upper())
        except ValueError:
            return None

    @staticmethod
    def from_json(record: Mapping[str, Any]) -> Edge:
        return Edge(int(record["from_id"]), str(record["relation_type"]), int(record["to_id"]))

    def to_json(self) -> dict[str, Any]:
        return {"from_id": self.from_id, "relation_type": self.relation, "to_id": self.to_id}


@dataclass(frozen=True)
class SceneGraph:
    """A scene: its nodes (in VirtualHome's order) and edges, with lookups by id and class."""

    nodes: tuple[Node, ...]
    edges: tuple[Edge, ...]

    @staticmethod
    def from_json(graph: Mapping[str, Any]) -> SceneGraph:
        """The view of VirtualHome's ``{"nodes": [...], "edges": [...]}``."""
        return SceneGraph(
            tuple(Node.from_json(n) for n in graph["nodes"]),
            tuple(Edge.from_json(e) for e in graph["edges"]),
        )

    def to_json(self) -> dict[str, Any]:
        """VirtualHome's form again (equal to the JSON it was read from)."""
        return {
            "nodes": [n.to_json() for n in self.nodes],
            "edges": [e.to_json() for e in self.edges],
        }

    # The indexes are built on first use; they are plain dicts so that a view pickles.
    @cached_property
    def _by_id(self) -> dict[int, Node]:
        return {n.id: n for n in self.nodes}

    def node(self, node_id: int) -> Node:
        """The node with this id (``KeyError`` when there is none)."""
        return self._by_id[node_id]

    def __contains__(self, node_id: object) -> bool:
        return node_id in self._by_id

    def ids(self) -> frozenset[int]:
        return frozenset(self._by_id)

    def classes(self) -> dict[int, str]:
        """The class name of each node."""
        return {n.id: n.class_name for n in self.nodes}

    def class_names(self) -> frozenset[str]:
        """The object categories present (the nodes' class names)."""
        return frozenset(n.class_name for n in self.nodes)

    def nodes_of_class(self, class_name: str) -> tuple[Node, ...]:
        return tuple(n for n in self.nodes if n.class_name == class_name)

    def character(self) -> int | None:
        """The id of the first character node, or ``None`` when the scene has none."""
        return next((n.id for n in self.nodes if n.is_character), None)

    def rooms(self) -> frozenset[int]:
        return frozenset(n.id for n in self.nodes if n.is_room)

    @cached_property
    def _edges_from(self) -> dict[int, tuple[Edge, ...]]:
        return _group(self.edges, lambda e: e.from_id)

    @cached_property
    def _edges_to(self) -> dict[int, tuple[Edge, ...]]:
        return _group(self.edges, lambda e: e.to_id)

    def edges_from(self, node_id: int) -> tuple[Edge, ...]:
        return self._edges_from.get(node_id, ())

    def edges_to(self, node_id: int) -> tuple[Edge, ...]:
        return self._edges_to.get(node_id, ())


def _group(edges: tuple[Edge, ...], key: Callable[[Edge], int]) -> dict[int, tuple[Edge, ...]]:
    grouped: dict[int, list[Edge]] = {}
    for edge in edges:
        grouped.setdefault(key(edge), []).append(edge)
    return {k: tuple(v) for k, v in grouped.items()}


_NODE_FIELDS = (("id", int), ("class_name", str))
_NODE_OPTIONAL = (("category", str), ("properties", list), ("states", list))
_EDGE_FIELDS = (("from_id", int), ("relation_type", str), ("to_id", int))


def graph_problem(graph: Any) -> str | None:
    """What makes ``graph`` not a VirtualHome scene graph, or ``None`` when it is one.

    A scene graph is ``{"nodes": [...], "edges": [...]}``; a node has an integer ``id``
    (no two the same) and a string ``class_name`` (a ``category`` string, ``properties``
    and ``states`` lists of strings where given); an edge has integer ``from_id`` and
    ``to_id`` naming nodes of the graph and a string ``relation_type``.

    >>> graph_problem({"nodes": [{"id": 1, "class_name": "kitchen"}], "edges": []})
    >>> graph_problem({"nodes": [{"id": "1", "class_name": "kitchen"}], "edges": []})
    "node 0: 'id' is not an integer"
    >>> graph_problem({"nodes": [{"id": 1, "class_name": "kitchen"}],
    ...                "edges": graph_edges((1, "INSIDE", 9))})
    "edge 0: 'to_id' 9 is not a node of the graph"
    """
    if not isinstance(graph, Mapping) or "nodes" not in graph or "edges" not in graph:
        return "needs 'nodes' and 'edges'"
    for key in ("nodes", "edges"):
        if not isinstance(graph[key], list):
            return f"'{key}' is not a list"
    ids: set[int] = set()
    for index, record in enumerate(graph["nodes"]):
        problem = _record_problem(record, f"node {index}", _NODE_FIELDS, _NODE_OPTIONAL)
        if problem is not None:
            return problem
        if record["id"] in ids:
            return f"node {index}: 'id' {record['id']} is the id of an earlier node"
        ids.add(record["id"])
    for index, record in enumerate(graph["edges"]):
        problem = _record_problem(record, f"edge {index}", _EDGE_FIELDS, ())
        if problem is not None:
            return problem
        for end in ("from_id", "to_id"):
            if record[end] not in ids:
                return f"edge {index}: {end!r} {record[end]} is not a node of the graph"
    return None


_ARTICLES = {int: "an integer", str: "a string", list: "a list of strings"}


def _record_problem(
    record: Any,
    what: str,
    required: tuple[tuple[str, type], ...],
    optional: tuple[tuple[str, type], ...],
) -> str | None:
    if not isinstance(record, Mapping):
        return f"{what} is not an object"
    for name, kind in required + optional:
        value = record.get(name)
        if value is None and name in dict(optional):
            continue
        if isinstance(value, list):
            wrong = kind is not list or not all(isinstance(item, str) for item in value)
        else:
            wrong = kind is list or not isinstance(value, kind) or isinstance(value, bool)
        if wrong:
            return f"{what}: {name!r} is not {_ARTICLES[kind]}"
    return None


def as_scene(graph: SceneGraph | Mapping[str, Any]) -> SceneGraph:
    """The view of a graph given either as a view or as VirtualHome's JSON."""
    return graph if isinstance(graph, SceneGraph) else SceneGraph.from_json(graph)


def graph_node(
    node_id: int, class_name: str, category: str, properties: list[str], states: list[str]
) -> dict[str, Any]:
    """A node of a VirtualHome environment graph, in VirtualHome's own form."""
    return {
        "id": node_id,
        "class_name": class_name,
        "category": category,
        "properties": properties,
        "states": states,
        "prefab_name": None,
        "bounding_box": None,
    }


def graph_edges(*triples: tuple[int, str, int]) -> list[dict[str, Any]]:
    """Edges of a VirtualHome environment graph from ``(from_id, relation, to_id)``."""
    return [{"from_id": a, "relation_type": r, "to_id": b} for a, r, b in triples]
