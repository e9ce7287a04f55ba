"""The task's goal condition, read off the ground-truth initial and final graphs.

The CLMASP paper's GCR (Section "Evaluation") counts "the proportion of goal states
and relations achieved", 𝒟_goal − 𝒟_initial. Without a skeleton plan (the -S
variants of Table "Ablation study on the skeleton plan and loop-admissible
reduction") the planner's goal is that same set, as a fluent specification that
must hold in the last state: every node state the final graph adds (and not any it
removes), every INSIDE/ON relation it adds or removes between objects, every object
the character ends up holding (either hand), and the room the character ends in.
CLOSE and FACING are left out: a walk changes dozens of them as a side effect, and
they are no part of any task.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from reduction_lab.skeletons.language import (
    ENABLING_ACTIONS,
    MOVEMENT_ACTIONS,
    And,
    Fluent,
    Formula,
    Not,
    Or,
    Skeleton,
    Spec,
    holds,
    skeleton_from_script,
)
from reduction_lab.virtualhome.instances import Instance
from reduction_lab.virtualhome.scene import Relation, SceneGraph, as_scene
from reduction_lab.virtualhome.scripts import ScriptLine, parse_script
from reduction_lab.virtualhome.world_model import FLUENT_RELATIONS, WorldState


@dataclass(frozen=True)
class GoalCondition:
    """Fluent terms that must hold (``positive``) and must not (``negative``) at the end.

    ``held`` are the objects the character must hold (in either hand).
    """

    character: int
    positive: frozenset[str]
    negative: frozenset[str]
    held: frozenset[int]

    def formula(self) -> Formula:
        parts: list[Formula] = [Fluent(f) for f in sorted(self.positive)]
        parts += [
            Or(
                (
                    Fluent(f"holds({self.character},rh,{o})"),
                    Fluent(f"holds({self.character},lh,{o})"),
                )
            )
            for o in sorted(self.held)
        ]
        parts += [Not(Fluent(f)) for f in sorted(self.negative)]
        return And(tuple(parts))

    def skeleton(self) -> Skeleton:
        """The goal as the one-item skeleton φ (satisfied iff the last state satisfies φ)."""
        return Skeleton((Spec(self.formula()),))

    def objects(self) -> frozenset[int]:
        found = set(self.held)
        for term in self.positive | self.negative:
            inner = term[term.index("(") + 1 : -1]
            found.update(int(p) for p in inner.split(",") if p.strip().isdigit())
        return frozenset(found)

    def size(self) -> int:
        return len(self.positive) + len(self.negative) + len(self.held)

    def achieved(self, graph: SceneGraph | Mapping[str, Any]) -> bool:
        return holds(self.formula(), state_terms(graph))


def character_id(graph: SceneGraph | Mapping[str, Any]) -> int:
    character = as_scene(graph).character()
    if character is None:
        raise ValueError("the graph has no character node")
    return character


def state_terms(graph: SceneGraph | Mapping[str, Any] | WorldState) -> frozenset[str]:
    """A graph's states and relations as world-model fluent terms (``in(27,41)``)."""
    state = graph if isinstance(graph, WorldState) else WorldState.from_graph(graph)
    terms = {f"state({n},{s.lower()})" for n, s in state.states}
    for source, kind, target in state.relations:
        if kind in FLUENT_RELATIONS:
            terms.add(f"{Relation(kind).fluent}({source},{target})")
        elif kind == Relation.HOLDS_RH:
            terms.add(f"holds({source},rh,{target})")
        elif kind == Relation.HOLDS_LH:
            terms.add(f"holds({source},lh,{target})")
    return frozenset(terms)


def goal_condition(instance: Instance) -> GoalCondition:
    """What the ground-truth final graph adds to or removes from the initial one."""
    init, final = instance.initial, instance.final
    character = character_id(init)
    rooms = init.rooms()
    before, after = WorldState.from_graph(init), WorldState.from_graph(final)
    positive = {f"state({n},{s.lower()})" for n, s in after.states - before.states}
    negative = {
        f"state({n},{s.lower()})"
        for n, s in before.states - after.states
        if n != character or s in ("SITTING", "LYING")
    }
    # a state both added and removed cannot be; VirtualHome's states are exclusive pairs
    held: set[int] = set()
    placed = (Relation.INSIDE, Relation.ON)
    for source, kind, target in after.relations - before.relations:
        if kind in (Relation.HOLDS_RH, Relation.HOLDS_LH) and source == character:
            held.add(target)
        elif kind in placed and target not in rooms and character not in (source, target):
            positive.add(f"{Relation(kind).fluent}({source},{target})")
        elif kind == Relation.INSIDE and source == character and target in rooms:
            positive.add(f"in({source},{target})")
        elif kind == Relation.ON and source == character:
            positive.add(f"on({source},{target})")
    for source, kind, target in before.relations - after.relations:
        if kind in placed and target not in rooms and character not in (source, target):
            negative.add(f"{Relation(kind).fluent}({source},{target})")
    return GoalCondition(character, frozenset(positive), frozenset(negative), frozenset(held))


_EFFECTS: Mapping[str, tuple[str, str]] = {
    # action -> (state it sets, state it clears)
    "OPEN": ("open", "closed"),
    "CLOSE": ("closed", "open"),
    "SWITCHON": ("on", "off"),
    "SWITCHOFF": ("off", "on"),
    "PLUGIN": ("plugged_in", "plugged_out"),
    "PLUGOUT": ("plugged_out", "plugged_in"),
}


def contributes(line: ScriptLine, condition: GoalCondition) -> bool:
    """Whether a line's direct effect is part of the goal condition."""
    ids = line.node_ids()
    c = condition.character
    if line.action in _EFFECTS:
        sets, clears = _EFFECTS[line.action]
        return (
            f"state({ids[0]},{sets})" in condition.positive
            or f"state({ids[0]},{clears})" in condition.negative
        )
    if line.action == "GRAB":
        return ids[0] in condition.held
    if line.action == "SIT":
        return (
            f"state({c},sitting)" in condition.positive or f"on({c},{ids[0]})" in condition.positive
        )
    if line.action == "LIE":
        return f"state({c},lying)" in condition.positive
    if line.action == "STANDUP":
        return bool({f"state({c},sitting)", f"state({c},lying)"} & condition.negative)
    return True


def fluent_terms(formula: Formula) -> Iterable[str]:
    """Every fluent term of a formula."""
    if isinstance(formula, Fluent):
        yield formula.term
    elif isinstance(formula, Not):
        yield from fluent_terms(formula.operand)
    else:
        for operand in formula.operands:
            yield from fluent_terms(operand)


def ground_truth_skeleton(
    instance: Instance, goal_test: Callable[[ScriptLine], bool] | None = None
) -> Skeleton:
    """The instance's ground-truth script with its preparatory steps removed.

    Dropped: every [Walk], [Run], [Find] and [TurnTo]; and [Open], [Close],
    [SwitchOn], [SwitchOff], [PlugIn], [PlugOut], [Grab], [StandUp], [Sit], [Lie]
    whose direct effect is not part of the task's goal condition (the states and
    relations the ground-truth final graph adds, see :func:`goal_condition`).
    The planner has to put them back. When every step is preparatory, the last one stays.
    """
    lines = parse_script("\n".join(instance.script), f"{instance.id}:script")
    condition = goal_condition(instance)
    test = goal_test or (lambda line: contributes(line, condition))
    kept = [
        line
        for line in lines
        if line.action not in MOVEMENT_ACTIONS
        and (line.action not in ENABLING_ACTIONS or test(line))
    ]
    if not kept and lines:
        # Every step is preparatory (a task such as "go to the bathroom"): the task is
        # the movement itself, so its last step stays.
        kept = [lines[-1]]
    return skeleton_from_script(kept)
