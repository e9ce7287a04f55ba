"""The reduced object domain D* of a planning instance (CLMASP paper, Section
"Application to Answer Set Planning").

D* is the least set of nodes that contains the relevant ones 𝒟 (the objects the
skeleton and the task mention, the character and the rooms) and is closed under a
binary relation ℛ of the initial state: (o₁, o₂) ∈ ℛ and o₁ ∈ D* imply o₂ ∈ D*.
The closure itself is the reduction checker's
:func:`reduction_lab.reductions.domain_closure.closed_under`.

ℛ holds pairs of the initial graph that the action model reads about an object in
D* (``docs/planner.md`` explains each against ``encodings/step.lp``). Level 0:

* INSIDE and ON, forwards: an object's containers and support decide its room
  (walk), whether it is inside something closed (grab) and where a grab records
  it came from; HOLDS from the character (a held object takes a hand);
* ON backwards into something one can sit or lie on: its occupancy (``sit_limit``,
  ``lie_limit`` in ``step.lp`` count what is on it), which a D* without those objects
  undercounts, so that a plan would sit on a full couch that the simulator refuses.

Widening, when a plan over D* fails the full-program certificate, adds at level 1

* CLOSE from the character and from objects it can hold (``close_to`` through a
  neighbour; a grab's origin may be a CLOSE neighbour);
* INSIDE backwards into something that opens (a walk to it comes close to its
  contents);

at level 2 one hop of CLOSE and FACING from every member, and at level 3 it gives
up reducing (every object).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from clingo import Number, Symbol

from reduction_lab.reductions.domain_closure import closed_under
from reduction_lab.virtualhome.scene import Relation, SceneGraph, as_scene

LEVELS = (0, 1, 2, 3)
FULL = 3  # the level that does not reduce
_HOLDABLE = {"GRABBABLE"}
_HOLDABLE_CLASSES = {"water", "child"}


@dataclass(frozen=True)
class ReducedDomain:
    """D* of an instance: the seed 𝒟, the closed set, the size of the whole domain."""

    seed: frozenset[int]
    domain: frozenset[int]
    full: int
    level: int

    @property
    def size(self) -> int:
        return len(self.domain)


def relation_pairs(
    graph: SceneGraph | Mapping[str, Any], level: int = 0
) -> frozenset[tuple[int, int]]:
    """ℛ at a widening level: the directed pairs (o₁, o₂) of the initial graph."""
    scene = as_scene(graph)
    character = {n.id for n in scene.nodes if n.is_character}

    def props(node_id: int) -> set[str]:
        return {p.upper() for p in scene.node(node_id).properties}

    def holdable(node_id: int) -> bool:
        return (
            bool(props(node_id) & _HOLDABLE) or scene.node(node_id).class_name in _HOLDABLE_CLASSES
        )

    pairs: set[tuple[int, int]] = set()
    holds = (Relation.HOLDS_RH, Relation.HOLDS_LH)
    for edge in scene.edges:
        a, b, kind = edge.from_id, edge.to_id, edge.kind
        if a not in scene or b not in scene:
            continue
        if kind in (Relation.INSIDE, Relation.ON) or (kind in holds and a in character):
            pairs.add((a, b))
        if kind is Relation.ON and props(b) & {"SITTABLE", "LIEABLE"}:
            pairs.add((b, a))
        if level < 1:
            continue
        if kind is Relation.CLOSE and (a in character or holdable(a)):
            pairs.add((a, b))
        if kind is Relation.INSIDE and "CAN_OPEN" in props(b) and not scene.node(b).is_room:
            pairs.add((b, a))
    return frozenset(pairs)


def neighbours(graph: SceneGraph | Mapping[str, Any], of: Iterable[int]) -> frozenset[int]:
    """The CLOSE and FACING neighbours (either direction) of the nodes ``of``."""
    members = set(of)
    found: set[int] = set()
    for edge in as_scene(graph).edges:
        if edge.kind in (Relation.CLOSE, Relation.FACING):
            a, b = edge.from_id, edge.to_id
            if a in members:
                found.add(b)
            if b in members:
                found.add(a)
    return frozenset(found)


def relevant(graph: SceneGraph | Mapping[str, Any], mentioned: Iterable[int]) -> frozenset[int]:
    """𝒟: the mentioned objects that exist, the character and the rooms."""
    scene = as_scene(graph)
    seed = {i for i in mentioned if i in scene}
    seed |= {n.id for n in scene.nodes if n.is_character or n.is_room}
    return frozenset(seed)


def reduce_domain(
    graph: SceneGraph | Mapping[str, Any], mentioned: Iterable[int], level: int = 0
) -> ReducedDomain:
    """D* at a widening level: 0 and 1 close under :func:`relation_pairs`; 2 adds one hop
    of CLOSE/FACING to level 1 and closes again; 3 is every object (no reduction)."""
    scene = as_scene(graph)
    seed = relevant(scene, mentioned)
    everything = frozenset(n.id for n in scene.nodes)
    if level >= FULL:
        return ReducedDomain(seed, everything, len(everything), level)
    pairs: list[tuple[Symbol, Symbol]] = [
        (Number(a), Number(b)) for a, b in relation_pairs(scene, level)
    ]
    closed = frozenset(s.number for s in closed_under((Number(i) for i in seed), pairs))
    if level == 2:
        # one hop of CLOSE/FACING from every member, then closed again
        wider = closed | neighbours(scene, closed)
        closed = frozenset(s.number for s in closed_under((Number(i) for i in wider), pairs))
    return ReducedDomain(seed, closed, len(everything), level)
