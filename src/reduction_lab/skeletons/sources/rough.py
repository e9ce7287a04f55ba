"""Initial plans τ_s^0 as a source writes them, and what a source of them is.

An initial plan is a tuple of :class:`RoughStep`: an action and object terms as the
LLM wrote them, which may not be VirtualHome's (``[TURN_ON] <tv>``,
``<kitchencounter>``) and name categories, with an optional instance number, never
node ids.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import asdict, dataclass
from enum import StrEnum
from typing import Any, Protocol

from reduction_lab.virtualhome.instances import Instance
from reduction_lab.virtualhome.scene import SceneGraph, as_scene
from reduction_lab.virtualhome.scripts import ScriptLine, parse_script


@dataclass(frozen=True)
class RoughObject:
    """An object term of an initial plan: a category name and its instance number."""

    name: str
    number: int | None = None

    def format(self) -> str:
        return f"<{self.name}>" + (f" ({self.number})" if self.number is not None else "")


@dataclass(frozen=True)
class RoughStep:
    """One step of an initial plan, as written: ``[ACTION] <name> (n) ...``."""

    action: str
    objects: tuple[RoughObject, ...]

    def format(self) -> str:
        return " ".join([f"[{self.action}]", *(o.format() for o in self.objects)])


_STEP = re.compile(r"\[(?P<action>[A-Za-z][A-Za-z_ \-]*)\](?P<rest>.*)$")
_OBJECT = re.compile(r"<(?P<name>[^<>]+)>\s*(?:\(\s*(?P<number>\d+)(?:\.\d+)?\s*\))?")


def parse_step(text: str) -> RoughStep | None:
    """A step from one line of an answer, or ``None`` when the line holds no step.

    Numbering (``1.``, ``- ``, ``Step 2:``) before the ``[ACTION]`` is ignored.
    """
    match = _STEP.search(text)
    if match is None:
        return None
    action = match.group("action").strip().upper().replace(" ", "_").replace("-", "_")
    objects = tuple(
        RoughObject(
            " ".join(m.group("name").strip().lower().split()).replace(" ", "_"),
            int(m.group("number")) if m.group("number") else None,
        )
        for m in _OBJECT.finditer(match.group("rest"))
    )
    return RoughStep(action, objects)


def parse_initial_plan(text: str) -> tuple[RoughStep, ...]:
    """The steps of an LLM's answer (code fences and prose lines are skipped).

    Raises ``ValueError`` when no line holds a step, so that
    :meth:`reduction_lab.skeletons.llm.ChatClient.complete` asks again.
    """
    steps = tuple(s for s in map(parse_step, text.splitlines()) if s is not None)
    if not steps:
        raise ValueError("the answer holds no '[ACTION] <object> (n)' line")
    return steps


def category_form(lines: Iterable[ScriptLine]) -> tuple[RoughStep, ...]:
    """A node-id script over categories: each node becomes ``<class> (k)``, ``k``
    numbering the nodes of a class in their order of first appearance."""
    numbers: dict[int, int] = {}
    per_class: dict[str, int] = {}
    steps = []
    for line in lines:
        objects = []
        for obj, node in zip(line.objects, line.node_ids(), strict=True):
            if node not in numbers:
                per_class[obj.name] = per_class.get(obj.name, 0) + 1
                numbers[node] = per_class[obj.name]
            objects.append(RoughObject(obj.name, numbers[node]))
        steps.append(RoughStep(line.action, tuple(objects)))
    return tuple(steps)


def ground_truth(instance: Instance) -> tuple[ScriptLine, ...]:
    """The instance's reference plan in node-id form."""
    return parse_script("\n".join(instance.script), f"<{instance.id}>")


def scene_classes(graph: SceneGraph | Mapping[str, Any]) -> frozenset[str]:
    """The object categories of an environment graph (its nodes' class names)."""
    return as_scene(graph).class_names()


class CorruptionKind(StrEnum):
    """The errors the synthetic noise model makes (``docs/sgr.md``)."""

    SWAP = "swap"  # two neighbouring steps exchanged
    HALLUCINATE = "hallucinate"  # a step made up
    MISNAME_COMPOUND = "misname:compound"  # an object class without its underscores
    MISNAME_PLURAL = "misname:plural"
    MISNAME_SYNONYM = "misname:synonym"
    ACTION_SYNONYM = "action_synonym"  # an action named by a synonym (SHUT for CLOSE)
    DROP_PREPARATORY = "drop_preparatory"  # a preparatory step (a walk, a find) left out


@dataclass(frozen=True)
class Corruption:
    """One error the noise model made: its kind, the output step, what it changed."""

    kind: CorruptionKind
    step: int
    original: str
    corrupted: str


@dataclass(frozen=True)
class InitialPlan:
    """τ_s^0 for one instance, with where it came from.

    ``origin[i]`` is the ground-truth line that step ``i`` was made from (synthetic
    plans only; ``None`` for a hallucinated step), ``corruptions`` what was changed.
    """

    instance: str
    source: str
    steps: tuple[RoughStep, ...]
    text: str
    origin: tuple[int | None, ...] = ()
    corruptions: tuple[Corruption, ...] = ()
    meta: tuple[tuple[str, str], ...] = ()

    def to_json(self) -> dict[str, Any]:
        return {
            "instance": self.instance,
            "source": self.source,
            "plan": [s.format() for s in self.steps],
            "corruptions": [asdict(c) for c in self.corruptions],
            "meta": dict(self.meta),
        }


class SkeletonSource(Protocol):
    """What the evaluation needs of a source: a name, its parameters, and plans."""

    @property
    def name(self) -> str: ...

    def describe(self) -> dict[str, Any]: ...

    def initial_plan(self, instance: Instance) -> InitialPlan: ...
