"""Which action terms the world model's static preconditions admit in a scene.

``action_of(A)`` of ``encodings/domain.lp`` reads only object properties, classes and
the initial HOLDS edges, which no action changes: an action term without it can never
occur in a trajectory (``step.lp`` makes that a violation). This module decides it:

* :func:`applicable` on the facts of some objects (or the whole scene), the planner's
  precheck's test (``reduction_lab.planning.precheck``);
* :class:`SceneAffordances` on the whole scene, for SGR's candidates: ``admitted(terms)``
  cached per (scene, terms), and ``admitting_nodes(action)``, per scene and one-object
  action the nodes it admits, in one clingo call over every node of the scene (a table
  SGR reads per step).

Verdicts of :class:`SceneAffordances` are over the facts of the whole scene, so they
agree with the precheck's confirmed verdict by construction.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

from reduction_lab.virtualhome import world_model
from reduction_lab.virtualhome.scene import SceneGraph, as_scene

# How many (scene, question) answers each cache keeps: a run visits a few scenes, each
# with a few dozen actions.
_CACHE_SIZE = 4096


def applicable(
    terms: Iterable[str], graph: SceneGraph | Mapping[str, Any], objects: Iterable[int] | None
) -> set[str]:
    """The action terms with ``action_of`` in the world model over the given objects
    (``None``: every object of the scene)."""
    terms = sorted(set(terms))
    if not terms:
        return set()
    facts = world_model.graph_facts(graph, objects)
    return set(_applicable_on(facts.text, tuple(terms)))


def _applicable_on(facts: str, terms: tuple[str, ...]) -> frozenset[str]:
    candidates = "".join(f"candidate({term}).\n" for term in terms) + "#show action_of/1.\n"
    ctl = world_model.control(facts, candidates, encodings=("domain",))
    ctl.ground([("base", [])])
    found: frozenset[str] = frozenset()
    with ctl.solve(yield_=True) as handle:
        model = handle.model()
        if model is not None:
            found = frozenset(str(s.arguments[0]) for s in model.symbols(shown=True))
    return found


@lru_cache(maxsize=_CACHE_SIZE)
def _admitted_cached(facts: str, terms: frozenset[str]) -> frozenset[str]:
    return _applicable_on(facts, tuple(sorted(terms)))


@dataclass(frozen=True)
class SceneAffordances:
    """The static admissibility of action terms over the whole of one scene.

    Made once per scene (:meth:`of`); its answers are cached per (scene facts, question),
    so asking again, or for another scene with the same facts, runs no clingo.
    """

    facts: str  # the whole scene as world-model facts
    nodes: tuple[int, ...]  # every node id, sorted

    @staticmethod
    def of(graph: SceneGraph | Mapping[str, Any]) -> SceneAffordances:
        scene = as_scene(graph)
        facts = world_model.graph_facts(scene).text
        return SceneAffordances(facts, tuple(sorted(node.id for node in scene.nodes)))

    def admitted(self, terms: Iterable[str]) -> frozenset[str]:
        """The terms among ``terms`` (``open(7)``, ``putin(3,9)``, ``standup``) that the
        static preconditions admit."""
        wanted = frozenset(terms)
        return _admitted_cached(self.facts, wanted) if wanted else frozenset()

    def admitting_nodes(self, action: str) -> frozenset[int]:
        """The node ids ``N`` with ``action_of(action(N))`` for a one-object action
        (``open``, ``GRAB``: case aside): one clingo call per scene and action."""
        return _table(self.facts, action.lower(), self.nodes)


@lru_cache(maxsize=_CACHE_SIZE)
def _table(facts: str, action: str, nodes: tuple[int, ...]) -> frozenset[int]:
    terms = tuple(f"{action}({node})" for node in nodes)
    found = _applicable_on(facts, terms)
    return frozenset(node for node, term in zip(nodes, terms, strict=True) if term in found)
