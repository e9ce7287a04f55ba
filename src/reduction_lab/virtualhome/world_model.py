"""The ASP world model of VirtualHome: environment graph to facts, and replay of a script.

Following the CLMASP paper (Section "Couple LLMs with Answer Set Planning"), the
initial state is derived from the environment graph as facts such as
``is(1,character)``, ``state(7,dirty)`` and ``relation(in,5,2)``; the action model is
a set of reusable encodings (``encodings/*.lp``, Section "Encoding of Answer Set
Planning": ``h(F,t)`` fluents, ``occurs(A,t)``, preconditions as constraints,
effects and frame axioms) split into a ``base`` part and a ``step(t)`` part, so that
the planner can ground it incrementally.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import cache
from importlib import resources
from typing import Any

import clingo

from reduction_lab.errors import ReductionLabError
from reduction_lab.virtualhome.scene import Relation, SceneGraph, as_scene
from reduction_lab.virtualhome.scripts import ScriptLine

ENCODINGS = ("domain", "step", "replay")

MODELLED = frozenset(
    (
        Relation.INSIDE,
        Relation.ON,
        Relation.CLOSE,
        Relation.FACING,
        Relation.BETWEEN,
        Relation.HOLDS_RH,
        Relation.HOLDS_LH,
    )
)
"""The relations given to the world model as ``relation/3`` facts (SITTING is not read by
any action it models)."""
FLUENT_RELATIONS = frozenset((Relation.INSIDE, Relation.ON, Relation.CLOSE, Relation.FACING))
"""The relations the world model keeps as fluents ``in(X,Y)``, ``on``, ``close``,
``facing`` (HOLDS is the fluent ``holds(C,H,O)``; BETWEEN is static)."""
_FLUENT_NAMES = frozenset(relation.fluent for relation in FLUENT_RELATIONS)
_IDENTIFIER = re.compile(r"^[a-z][A-Za-z0-9_]*$")


@dataclass(frozen=True)
class WorldState:
    """A state as sets: ``states`` of (node, STATE) and ``relations`` of (from, TYPE, to)."""

    states: frozenset[tuple[int, str]]
    relations: frozenset[tuple[int, str, int]]

    @staticmethod
    def from_graph(graph: SceneGraph | Mapping[str, Any]) -> WorldState:
        """The states and relations of a VirtualHome graph (BETWEEN is static, left out)."""
        scene = as_scene(graph)
        states = frozenset((n.id, s.upper()) for n in scene.nodes for s in n.states)
        relations = frozenset(
            (e.from_id, e.relation.upper(), e.to_id)
            for e in scene.edges
            if e.kind is not Relation.BETWEEN
        )
        return WorldState(states, relations)

    def restricted(self, relation_types: Iterable[str]) -> frozenset[tuple[int, str, int]]:
        wanted = set(relation_types)
        return frozenset(r for r in self.relations if r[1] in wanted)


@dataclass(frozen=True)
class Violation:
    """A failed precondition: 0-based script line, the action term and the reason."""

    line: int
    action: str
    reason: str


@dataclass(frozen=True)
class Replay:
    """The world model's verdict on a script: its violations and the state it derives.

    ``uncertain_close`` are the pairs of nodes that may or may not be CLOSE at the end
    (both directions): VirtualHome's [Grab] makes the character close to the first of
    several equally ranked origins of the object in Python set order, which the model
    does not know, and what follows from that is uncertain too. ``uncertain_facing``
    likewise for FACING (edges of carried objects that a walk would have dropped).
    """

    violations: tuple[Violation, ...]
    final: WorldState
    uncertain_close: frozenset[tuple[int, int]] = frozenset()
    uncertain_facing: frozenset[tuple[int, int]] = frozenset()

    @property
    def consistent(self) -> bool:
        return not self.violations


@cache
def load_encoding(name: str) -> str:
    """The text of a packaged encoding, by name (``domain``, ``step``, ...)."""
    if name not in ENCODINGS:
        raise ReductionLabError(f"unknown encoding {name!r}; known: {', '.join(ENCODINGS)}")
    return (
        resources.files("reduction_lab.virtualhome")
        .joinpath(f"encodings/{name}.lp")
        .read_text(encoding="utf-8")
    )


def _constant(text: object) -> str:
    name = str(text).strip().lower().replace(" ", "_")
    if _IDENTIFIER.match(name):
        return name
    return str(clingo.String(name))


@dataclass(frozen=True)
class GraphFacts:
    """An environment graph as ASP facts, with what is needed to read a state back."""

    text: str
    states: frozenset[tuple[int, str]]
    relations: frozenset[tuple[int, str, int]]


def graph_facts(
    graph: SceneGraph | Mapping[str, Any], objects: Iterable[int] | None = None
) -> GraphFacts:
    """The environment graph as ASP facts, optionally restricted to the node ids ``objects``.

    The character is always kept; edges are kept when both ends are kept. Facts are
    ``is(I,Class)``, ``robot(C)``, ``object(I)``, ``room(I)``, ``prop(I,P)``,
    ``state(I,S)``, ``knifelike(I)`` and ``relation(R,X,Y)``.
    """
    keep = None if objects is None else {int(o) for o in objects}
    facts: list[str] = []
    kept: set[int] = set()
    states: set[tuple[int, str]] = set()
    scene = as_scene(graph)
    for node in scene.nodes:
        node_id, class_name = node.id, node.class_name
        is_robot = node.is_character
        if keep is not None and node_id not in keep and not is_robot:
            continue
        kept.add(node_id)
        facts.append(f"is({node_id},{_constant(class_name)}).")
        facts.append(f"robot({node_id})." if is_robot else f"object({node_id}).")
        if node.is_room:
            facts.append(f"room({node_id}).")
        if "knife" in class_name:
            facts.append(f"knifelike({node_id}).")
        facts.extend(f"prop({node_id},{_constant(p)})." for p in node.properties)
        for state in node.states:
            facts.append(f"state({node_id},{_constant(state)}).")
            states.add((node_id, state.upper()))
    relations: set[tuple[int, str, int]] = set()
    for edge in scene.edges:
        source, target = edge.from_id, edge.to_id
        if source not in kept or target not in kept:
            continue
        kind = edge.kind
        if kind not in MODELLED:
            continue
        facts.append(f"relation({kind.fluent},{source},{target}).")
        if kind is not Relation.BETWEEN:
            relations.add((source, kind, target))
    return GraphFacts("\n".join(facts) + "\n", frozenset(states), frozenset(relations))


def action_term(line: ScriptLine) -> clingo.Symbol:
    """``[PUTIN] <cup> (27) <sink> (41)`` as the term ``putin(27,41)``."""
    arguments = [clingo.Number(node) for node in line.node_ids()]
    return clingo.Function(line.action.lower(), arguments)


def occurs_facts(lines: Iterable[ScriptLine]) -> str:
    """The script as ``occurs(A,t)`` facts, t = 1, 2, ..."""
    return "".join(f"occurs({action_term(line)},{t}).\n" for t, line in enumerate(lines, 1))


def control(
    facts_text: str,
    extra: str = "",
    encodings: Iterable[str] = ("domain", "step"),
    arguments: Iterable[str] = (),
) -> clingo.Control:
    """A clingo control with the graph facts, ``extra`` text and the named encodings."""
    ctl = clingo.Control(["--warn=none", *arguments])
    ctl.add("base", [], facts_text)
    if extra:
        ctl.add("base", [], extra)
    for name in encodings:
        ctl.add("base", [], load_encoding(name))
    return ctl


_REPLAY_SHOW = """
#show violated/3.
#show changeable/3.
#show settable/2.
#show h(F,T) : h(F,T), horizon(T).
"""


def replay(
    graph: SceneGraph | Mapping[str, Any] | GraphFacts,
    lines: tuple[ScriptLine, ...],
    objects: Iterable[int] | None = None,
) -> Replay:
    """Fix ``lines`` as ``occurs`` facts and solve the world model.

    The program without ``enforce.lp`` is stratified, so it has one answer set; the
    script is executable in the model iff that answer set has no ``violated/3`` atom
    (equivalently, iff the program with ``enforce.lp`` is satisfiable). The final
    state is the fluents at the last step plus what no action of the script can change.
    """
    facts = graph if isinstance(graph, GraphFacts) else graph_facts(graph, objects)
    horizon = len(lines)
    ctl = control(
        facts.text,
        occurs_facts(lines) + f"horizon({horizon}).\n" + _REPLAY_SHOW,
        encodings=("domain", "step", "replay"),
    )
    ctl.ground([("base", []), *(("step", [clingo.Number(t)]) for t in range(1, horizon + 1))])
    violations: list[Violation] = []
    states: set[tuple[int, str]] = set()
    relations: set[tuple[int, str, int]] = set()
    changeable: set[tuple[int, str, int]] = set()
    settable: set[tuple[int, str]] = set()
    maybe_close: set[int] = set()
    maybe_pairs: set[tuple[int, int]] = set()
    maybe_facing: set[tuple[int, int]] = set()
    robots = {
        int(line.split("(")[1].split(")")[0])
        for line in facts.text.splitlines()
        if line.startswith("robot(")
    }
    with ctl.solve(yield_=True) as handle:
        model = handle.model()
        if model is None:
            raise ReductionLabError("internal: the world model has no answer set")
        for symbol in model.symbols(shown=True):
            name, arguments = symbol.name, symbol.arguments
            if name == "h":
                fluent = arguments[0]
                if fluent.name == "maybe_close":
                    maybe_close.add(fluent.arguments[0].number)
                elif fluent.name == "maybe_oclose":
                    maybe_pairs.add((fluent.arguments[0].number, fluent.arguments[1].number))
                elif fluent.name == "maybe_facing":
                    maybe_facing.add((fluent.arguments[0].number, fluent.arguments[1].number))
                _read_fluent(arguments[0], states, relations)
            elif name == "violated":
                action, step, reason = arguments
                violations.append(Violation(step.number - 1, str(action), str(reason)))
            elif name == "changeable":
                changeable.add(
                    (
                        arguments[1].number,
                        Relation.of_fluent(arguments[0].name),
                        arguments[2].number,
                    )
                )
            elif name == "settable":
                settable.add((arguments[0].number, arguments[1].name.upper()))
    violations.sort(key=lambda v: (v.line, v.reason))
    static_states = {s for s in facts.states if s not in settable}
    static_relations = {r for r in facts.relations if r not in changeable}
    final = WorldState(frozenset(states | static_states), frozenset(relations | static_relations))
    maybe_pairs |= {(r, x) for r in robots for x in maybe_close}
    maybe_pairs |= {(b, a) for a, b in maybe_pairs}
    return Replay(tuple(violations), final, frozenset(maybe_pairs), frozenset(maybe_facing))


def _read_fluent(
    fluent: clingo.Symbol, states: set[tuple[int, str]], relations: set[tuple[int, str, int]]
) -> None:
    arguments = fluent.arguments
    if fluent.name in ("maybe_close", "maybe_oclose", "maybe_facing"):
        return
    if fluent.name == "state":
        states.add((arguments[0].number, arguments[1].name.upper()))
    elif fluent.name in _FLUENT_NAMES:
        relation = Relation.of_fluent(fluent.name)
        relations.add((arguments[0].number, relation, arguments[1].number))
    elif fluent.name == "holds":
        hand = Relation.HOLDS_RH if arguments[1].name == "rh" else Relation.HOLDS_LH
        relations.add((arguments[0].number, hand, arguments[2].number))
