"""A cheap precheck of a skeleton: items that no trajectory can ever satisfy.

The planner's search cannot tell "no plan up to T_max" from a skeleton that asks the
impossible except by trying every horizon at every widening level of D*, which for an
impossible item runs until T_max or the timeout. Some impossibilities follow from
facts that never change, and are found at once:

* an item names a node id that is not in the scene;
* an action item whose *static* preconditions fail: ``action_of(A)`` of
  ``encodings/domain.lp`` (an [Open] needs ``CAN_OPEN`` or the class desk/window,
  a [Grab] something holdable, ...) reads only object properties, classes and the
  initial HOLDS edges, which no action changes, and ``step.lp`` makes ``occurs(A,t)``
  without ``action_of(A)`` a violation (``not_applicable``). An action item is
  satisfied only by a step that executes it, so no trajectory of the world model
  satisfies the skeleton, over D* or over all objects;
* more action items than T_max allows: each needs a step of its own.

Nothing else is judged here (states and relations that change are left to the
search), so ``unsolvable`` from this check is exact, not a guess.

``action_of`` is decided by clingo on the facts of the action's own objects and the
character (every ``action_of`` rule reads only those). When that says *not applicable*,
the verdict is confirmed on the facts of the whole scene before it is reported, so a
rule of ``domain.lp`` that one day reads other objects cannot make the precheck wrong,
only slower.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from reduction_lab.skeletons.language import Act, Skeleton, part_objects
from reduction_lab.virtualhome.affordances import applicable
from reduction_lab.virtualhome.scene import SceneGraph, as_scene


@dataclass(frozen=True)
class Impossible:
    """Why item ``item`` (1-based, of the flattened skeleton) can never be satisfied."""

    item: int
    text: str  # the item, ``open(7)``
    why: str

    def __str__(self) -> str:
        return f"skeleton item {self.item} {self.text}: {self.why}"


def missing_objects(
    skeleton: Skeleton, graph: SceneGraph | Mapping[str, Any]
) -> tuple[Impossible, ...]:
    """The items that name node ids not in the scene (pure)."""
    ids = as_scene(graph).ids()
    found = []
    for index, part in enumerate(skeleton.flat(), start=1):
        missing = sorted(part_objects(part) - ids)
        if missing:
            which = ", ".join(map(str, missing))
            found.append(Impossible(index, str(part), f"node id {which} is not in the scene"))
    return tuple(found)


def too_long(skeleton: Skeleton, tmax: int) -> str:
    """Why T_max is too small for the skeleton's action items, or ``""``."""
    actions = len(skeleton.actions())
    if actions <= tmax:
        return ""
    return (
        f"the skeleton has {actions} action items, each needs a step of its own: "
        f"no plan of length <= T_max = {tmax}"
    )


def inapplicable_actions(
    skeleton: Skeleton, graph: SceneGraph | Mapping[str, Any]
) -> tuple[Impossible, ...]:
    """The action items whose static preconditions fail in the scene (uses clingo)."""
    scene = as_scene(graph)
    acts = [(i, p) for i, p in enumerate(skeleton.flat(), start=1) if isinstance(p, Act)]
    if not acts:
        return ()
    terms = {act.term() for _, act in acts}
    objects = {a for _, act in acts for a in act.args}
    suspect = terms - applicable(terms, scene, objects)
    if suspect:
        suspect -= applicable(suspect, scene, None)  # confirmed on the whole scene
    found = []
    for index, act in acts:
        if act.term() in suspect:
            found.append(Impossible(index, act.term(), _why(act, scene)))
    return tuple(found)


def impossible_items(
    skeleton: Skeleton, graph: SceneGraph | Mapping[str, Any]
) -> tuple[Impossible, ...]:
    """Every item that static facts rule out (a missing node id, an action never
    applicable), by item number: what a soft skeleton drops before any search."""
    scene = as_scene(graph)
    missing = missing_objects(skeleton, scene)
    gone = {found.item for found in missing}
    rest = [(i, p) for i, p in enumerate(skeleton.flat(), start=1) if i not in gone]
    inner = inapplicable_actions(Skeleton(tuple(p for _, p in rest)), scene)
    renumbered = [Impossible(rest[found.item - 1][0], found.text, found.why) for found in inner]
    return tuple(sorted([*missing, *renumbered], key=lambda found: found.item))


def _why(act: Act, scene: SceneGraph) -> str:
    described = []
    for node_id in dict.fromkeys(act.args):
        node = scene.node(node_id)
        props = ", ".join(sorted(p.upper() for p in node.properties))
        having = f"has properties {props}" if props else "has no properties"
        described.append(f"<{node.class_name or '?'}> ({node_id}) {having}")
    subject = "; ".join(described) if described else "the character"
    return (
        f"[{act.action}] is never applicable: {subject}, and the world model's static "
        f"preconditions of [{act.action}] (action_of in domain.lp) do not hold for them; "
        "properties and classes never change"
    )


def impossible(skeleton: Skeleton, graph: SceneGraph | Mapping[str, Any], tmax: int) -> str:
    """Why the skeleton can never be satisfied within T_max by static facts, or ``""``."""
    graph = as_scene(graph)
    missing = missing_objects(skeleton, graph)
    if missing:
        return "; ".join(map(str, missing))
    length = too_long(skeleton, tmax)
    if length:
        return length
    return "; ".join(map(str, inapplicable_actions(skeleton, graph)))
