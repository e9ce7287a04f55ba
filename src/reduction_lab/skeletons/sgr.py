"""Semantic Grounding and Refinement (CLMASP, Section "Couple LLMs with Answer Set
Planning", SGR).

"The SGR step refines the initial plan τ_s^0 by correcting invalid or ambiguous terms
(e.g., 'walk kitchencounter' to 'walk kitchen' because 'kitchencounter' is absent).
It computes cosine similarities between plan element embeddings and environmental
component embeddings. Invalid terms are then substituted with the closest valid
environmental actions or objects." Then the categories are resolved to object ids of
the scene, giving the skeleton plan τ_s that the planner takes.

:func:`refine` does the first part over categories, :func:`resolve` the second, and
:func:`ground` both. Valid terms are left alone: an action is valid when it is one of
VirtualHome's (case, spaces, ``-`` and ``_`` aside: ``SWITCH_ON`` is ``SWITCHON``), an
object when the scene has a node of that class. An invalid action is replaced by the
closest action of the same number of objects; a step whose action takes more objects
than it has is dropped, extra objects are cut.

Resolution (the paper does not spell it out; this is ours): the plan's ``<class> (k)``
names one node throughout; different ``k`` of a class name different nodes while the
scene has them; among the nodes of a class the one in the room the robot last went to
is preferred (the room of the last resolved object, a room itself after ``[WALK]
<room>``), then the lowest id.

Feasibility (ours): :func:`ground` grounds a step only in objects the world model's
static preconditions admit, within a similarity margin of the nearest class, else drops
it (:mod:`reduction_lab.skeletons.feasibility`); :func:`ground_unrefined` does not.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from enum import StrEnum
from typing import Any

from reduction_lab.errors import ReductionLabError
from reduction_lab.skeletons import feasibility
from reduction_lab.skeletons.embeddings import EmbeddingBackend, closest, term_text
from reduction_lab.skeletons.sources.rough import (
    InitialPlan,
    RoughObject,
    RoughStep,
    parse_initial_plan,
    scene_classes,
)
from reduction_lab.virtualhome.affordances import SceneAffordances
from reduction_lab.virtualhome.scene import Relation, SceneGraph, as_scene
from reduction_lab.virtualhome.scripts import ACTION_ARITY, ScriptLine, ScriptObject

# The text embedded for each VirtualHome action (its readable name).
ACTION_TEXT: Mapping[str, str] = {
    "CLOSE": "close",
    "DRINK": "drink",
    "FIND": "find",
    "WALK": "walk to",
    "GRAB": "grab",
    "LOOKAT": "look at",
    "LOOKAT_SHORT": "look at briefly",
    "LOOKAT_MEDIUM": "look at",
    "LOOKAT_LONG": "look at for a long time",
    "OPEN": "open",
    "POINTAT": "point at",
    "PUTBACK": "put back on",
    "PUTIN": "put in",
    "PUTOBJBACK": "put object back",
    "RUN": "run to",
    "SIT": "sit on",
    "STANDUP": "stand up",
    "SWITCHOFF": "switch off",
    "SWITCHON": "switch on",
    "TOUCH": "touch",
    "TURNTO": "turn to",
    "WATCH": "watch",
    "WIPE": "wipe",
    "PUTON": "put on clothes",
    "PUTOFF": "take off clothes",
    "GREET": "greet",
    "DROP": "drop",
    "READ": "read",
    "LIE": "lie on",
    "POUR": "pour into",
    "TYPE": "type on",
    "PUSH": "push",
    "PULL": "pull",
    "MOVE": "move",
    "WASH": "wash",
    "RINSE": "rinse",
    "SCRUB": "scrub",
    "SQUEEZE": "squeeze",
    "PLUGIN": "plug in",
    "PLUGOUT": "plug out",
    "CUT": "cut",
    "EAT": "eat",
    "SLEEP": "sleep",
    "WAKEUP": "wake up",
    "RELEASE": "release",
}
# LOOKAT_MEDIUM is an alias of LOOKAT: valid as written, never chosen as a replacement.
REPLACEMENT_ACTIONS = tuple(a for a in ACTION_ARITY if a != "LOOKAT_MEDIUM")
_BY_KEY = {re.sub(r"[^A-Z]", "", a): a for a in REPLACEMENT_ACTIONS} | {a: a for a in ACTION_ARITY}


class CorrectionKind(StrEnum):
    """What SGR changed in a step of the initial plan."""

    ACTION = "action"  # the action replaced by the closest valid one
    OBJECT = "object"  # an object class replaced by the closest one in the scene
    SPELLING = "spelling"  # an action written differently, e.g. SWITCH_ON
    EXTRA_OBJECTS = "extra_objects"  # objects beyond the action's arity cut
    DROP = "drop"  # a step with too few objects left out


@dataclass(frozen=True)
class Correction:
    """One change SGR made to step ``step`` of the initial plan (an ``action`` or
    ``object`` replacement has the cosine ``similarity`` of the replacement)."""

    step: int
    kind: CorrectionKind
    original: str
    replacement: str
    similarity: float | None = None


@dataclass(frozen=True)
class SGRResult:
    """τ_s: the skeleton in node-id form, the refined plan over categories, the
    corrections, the backend that ran, per line the initial plan's step, and the steps
    grounded other than by similarity alone (:mod:`reduction_lab.skeletons.feasibility`)."""

    lines: tuple[ScriptLine, ...]
    refined: tuple[RoughStep, ...]
    corrections: tuple[Correction, ...]
    backend: str
    steps: tuple[int, ...]
    regroundings: tuple[feasibility.Regrounding, ...] = ()

    def script(self) -> tuple[str, ...]:
        return tuple(line.format() for line in self.lines)

    def to_json(self) -> dict[str, Any]:
        return {
            "backend": self.backend,
            "skeleton": list(self.script()),
            "corrections": [c.__dict__ for c in self.corrections],
            "regroundings": [str(r) for r in self.regroundings],
        }


def as_steps(
    plan: InitialPlan | Sequence[RoughStep | ScriptLine | str] | str,
) -> tuple[RoughStep, ...]:
    """The steps of an initial plan given as a plan, steps, script lines or text."""
    if isinstance(plan, InitialPlan):
        return plan.steps
    if isinstance(plan, str):
        try:
            return parse_initial_plan(plan)
        except ValueError as error:
            raise ReductionLabError(f"initial plan: {error}") from error
    steps = []
    for item in plan:
        if isinstance(item, RoughStep):
            steps.append(item)
        elif isinstance(item, ScriptLine):
            steps.append(
                RoughStep(item.action, tuple(RoughObject(o.name, o.number) for o in item.objects))
            )
        elif isinstance(item, str):
            steps.extend(as_steps(item))
        else:
            raise ReductionLabError(f"initial plan: {type(item).__name__} is not a step")
    return tuple(steps)


def valid_action(action: str) -> str | None:
    """VirtualHome's name of ``action`` when it is one (spelling aside), else ``None``."""
    upper = action.strip().upper()
    if upper in ACTION_ARITY:
        return upper
    return _BY_KEY.get(re.sub(r"[^A-Z]", "", upper))


def refine(
    steps: Sequence[RoughStep],
    classes: frozenset[str],
    backend: EmbeddingBackend,
) -> tuple[tuple[RoughStep, ...], tuple[int, ...], tuple[Correction, ...]]:
    """Replace every invalid action and object term by the closest valid one.

    Returns the refined steps, the index in ``steps`` of each, and the corrections.
    """
    if not classes:
        raise ReductionLabError("the scene has no objects to ground the plan in")
    refined: list[RoughStep] = []
    origin: list[int] = []
    corrections: list[Correction] = []
    object_names = sorted(classes)
    # One batch for every invalid term of the plan (a neural backend is far faster so).
    invalid = [o.name for s in steps for o in s.objects if o.name not in classes]
    invalid += [s.action for s in steps if valid_action(s.action) is None]
    if invalid:
        backend.embed([term_text(t) for t in dict.fromkeys(invalid)])
    for index, step in enumerate(steps):
        objects = []
        for obj in step.objects:
            if obj.name in classes:
                objects.append(obj)
                continue
            match = closest(backend, obj.name, object_names)
            corrections.append(
                Correction(
                    index, CorrectionKind.OBJECT, obj.name, match.candidate, match.similarity
                )
            )
            objects.append(RoughObject(match.candidate, obj.number))
        action = valid_action(step.action)
        if action is None:
            same_arity = [a for a in REPLACEMENT_ACTIONS if ACTION_ARITY[a] == len(objects)]
            match = closest(backend, step.action, same_arity or REPLACEMENT_ACTIONS, ACTION_TEXT)
            action = match.candidate
            corrections.append(
                Correction(index, CorrectionKind.ACTION, step.action, action, match.similarity)
            )
        elif action != step.action:
            corrections.append(Correction(index, CorrectionKind.SPELLING, step.action, action))
        arity = ACTION_ARITY[action]
        if len(objects) < arity:
            corrections.append(
                Correction(
                    index, CorrectionKind.DROP, RoughStep(action, tuple(objects)).format(), ""
                )
            )
            continue
        if len(objects) > arity:
            cut = " ".join(o.format() for o in objects[arity:])
            corrections.append(Correction(index, CorrectionKind.EXTRA_OBJECTS, cut, ""))
            objects = objects[:arity]
        refined.append(RoughStep(action, tuple(objects)))
        origin.append(index)
    return tuple(refined), tuple(origin), tuple(corrections)


@dataclass(frozen=True)
class SceneIndex:
    """The nodes of a scene by class, and the room each node is in."""

    by_class: Mapping[str, tuple[int, ...]]
    room_of: Mapping[int, int]
    rooms: frozenset[int]

    @staticmethod
    def of(graph: SceneGraph | Mapping[str, Any]) -> SceneIndex:
        scene = as_scene(graph)
        by_class: dict[str, list[int]] = {}
        for node in scene.nodes:
            by_class.setdefault(node.class_name, []).append(node.id)
        rooms = set(scene.rooms())
        room_of: dict[int, int] = {}
        for edge in scene.edges:
            if edge.kind is Relation.INSIDE and edge.to_id in rooms:
                room_of.setdefault(edge.from_id, edge.to_id)
        for room in rooms:
            room_of[room] = room
        return SceneIndex(
            {c: tuple(sorted(ids)) for c, ids in by_class.items()}, room_of, frozenset(rooms)
        )


def resolve(
    steps: Sequence[RoughStep],
    graph: SceneGraph | Mapping[str, Any] | SceneIndex,
) -> tuple[ScriptLine, ...]:
    """Categories to node ids (the module's resolution rule); every class must be in
    the scene (run :func:`refine` first)."""
    return resolve_admitted(steps, graph)[0]


def resolve_admitted(
    steps: Sequence[RoughStep],
    graph: SceneGraph | Mapping[str, Any] | SceneIndex,
    fitted: feasibility.Fitted | None = None,
) -> tuple[tuple[ScriptLine, ...], tuple[feasibility.Regrounding, ...]]:
    """:func:`resolve`, and with ``fitted`` (the steps' admitted nodes) a node of
    ``<class> (k)`` admitted by every step naming it is preferred (else one admitted by
    the step that binds it); each node the plain rule would not pick is a regrounding of
    reason ``node``."""
    index = graph if isinstance(graph, SceneIndex) else SceneIndex.of(graph)
    wanted: dict[tuple[str, int | None], frozenset[int]] = {}
    if fitted is not None:
        for step, admits in zip(steps, fitted.allowed, strict=True):
            for obj, admitted in zip(step.objects, admits, strict=True):
                key = (obj.name, obj.number)
                wanted[key] = wanted.get(key, admitted) & admitted
    bound: dict[tuple[str, int | None], int] = {}
    used: dict[str, set[int]] = {}
    room: int | None = None
    lines = []
    records = []
    for position, step in enumerate(steps):
        objects = []
        for slot, obj in enumerate(step.objects):
            nodes = index.by_class.get(obj.name)
            if not nodes:
                raise ReductionLabError(f"<{obj.name}> is not a class of the scene")
            key = (obj.name, obj.number)
            if key not in bound:
                free = [n for n in nodes if n not in used.get(obj.name, set())] or list(nodes)
                plain = _by_room(free, room, index)
                if fitted is None:
                    bound[key] = plain
                else:
                    here = fitted.allowed[position][slot]
                    best = wanted.get(key, here) or here
                    pool = [n for n in free if n in best] or [n for n in nodes if n in best]
                    bound[key] = _by_room(pool, room, index) if pool else plain
                    if bound[key] != plain and plain not in here:
                        similarity = fitted.similarity[position][slot]
                        records.append(
                            feasibility.Regrounding(
                                fitted.origin[position],
                                step.action,
                                f"<{obj.name}> ({plain})",
                                f"<{obj.name}> ({bound[key]})",
                                similarity,
                                similarity,
                                feasibility.Reason.NODE,
                            )
                        )
                used.setdefault(obj.name, set()).add(bound[key])
            node = bound[key]
            room = index.room_of.get(node, room)
            objects.append(ScriptObject(obj.name, node))
        lines.append(ScriptLine(step.action, tuple(objects)))
    return tuple(lines), tuple(records)


def _by_room(nodes: Sequence[int], room: int | None, index: SceneIndex) -> int:
    in_room = [n for n in nodes if room is not None and index.room_of.get(n) == room]
    return (in_room or list(nodes))[0]


def ground(
    plan: InitialPlan | Sequence[RoughStep | ScriptLine | str] | str,
    graph: SceneGraph | Mapping[str, Any],
    backend: EmbeddingBackend,
    margin: float | None = feasibility.MARGIN,
) -> SGRResult:
    """SGR on an initial plan in the scene ``graph``: τ_s in node-id form.

    With a ``margin`` the grounding is feasibility-aware
    (:mod:`reduction_lab.skeletons.feasibility`); ``None``: by similarity alone."""
    steps = as_steps(plan)
    scene = as_scene(graph)
    refined, origin, corrections = refine(steps, scene_classes(scene), backend)
    if margin is None:
        return SGRResult(resolve(refined, scene), refined, corrections, backend.name, origin)
    index = SceneIndex.of(scene)
    replaced = {
        c.step for c in corrections if c.kind in (CorrectionKind.OBJECT, CorrectionKind.ACTION)
    }
    touched = [i in replaced for i in origin]
    affordances = SceneAffordances.of(scene)
    fitted = feasibility.fit(
        steps, refined, origin, touched, index.by_class, backend, affordances, margin
    )
    lines, by_node = resolve_admitted(fitted.steps, index, fitted)
    drops = tuple(
        Correction(i, CorrectionKind.DROP, RoughStep(r.action, r.objects).format(), "")
        for i, r in zip(origin, refined, strict=True)
        if i in fitted.dropped
    )
    order = sorted((*corrections, *drops), key=lambda c: c.step)
    return SGRResult(
        lines,
        fitted.steps,
        tuple(order),
        backend.name,
        fitted.origin,
        tuple(sorted((*fitted.regroundings, *by_node), key=lambda r: r.step)),
    )


def ground_unrefined(
    plan: InitialPlan | Sequence[RoughStep | ScriptLine | str] | str,
    graph: SceneGraph | Mapping[str, Any],
) -> SGRResult:
    """The paper's ablation -SGR: the initial plan with no term replaced.

    Only what needs no embedding is kept: steps whose action is VirtualHome's (spelling
    aside) and whose objects are classes of the scene, with the action's arity; every
    other step is dropped (it cannot be grounded without SGR). Resolution as in
    :func:`resolve`; ``backend`` is ``none``.
    """
    steps = as_steps(plan)
    scene = as_scene(graph)
    classes = scene_classes(scene)
    kept: list[RoughStep] = []
    origin: list[int] = []
    corrections: list[Correction] = []
    for index, step in enumerate(steps):
        action = valid_action(step.action)
        if (
            action is None
            or any(o.name not in classes for o in step.objects)
            or len(step.objects) != ACTION_ARITY[action]
        ):
            corrections.append(Correction(index, CorrectionKind.DROP, step.format(), ""))
            continue
        kept.append(RoughStep(action, step.objects))
        origin.append(index)
    return SGRResult(resolve(kept, scene), tuple(kept), tuple(corrections), "none", tuple(origin))
