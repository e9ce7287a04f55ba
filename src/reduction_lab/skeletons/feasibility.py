"""Feasibility-aware grounding: SGR's choice of class and node, checked against the
world model's static preconditions.

SGR substitutes an invalid term by "the closest valid environmental ... object" (CLMASP,
SGR). The closest class can be one whose nodes the step's action can never take (a
[CLOSE] of a computer: not openable), and the planner's precheck then rules the whole
skeleton unsolvable (``reduction_lab.planning.precheck``). The rule here (ours; the
paper does not consider it):

* For every step, the classes within :data:`MARGIN` of the best similarity of each of its
  object terms are the candidates (the best is the class SGR chose: 1 for a term that is
  a class of the scene, else its cosine). The nearest candidate (for two objects, the
  pair of least summed loss of similarity) with a node that the action's static
  preconditions admit (``action_of`` of ``domain.lp``, over the whole scene, two-object
  actions as a pair) is taken; a changed class is a :class:`Regrounding` of reason
  ``class``.
* When no candidate within the margin admits the action, the step is dropped (as a step
  SGR cannot ground is: a ``drop`` correction), a regrounding of reason ``none``.
* Resolution then prefers, for ``<class> (k)``, a node admitted by every step naming it
  (:func:`reduction_lab.skeletons.sgr.resolve`); a node other than the one the plain
  rule picks is a regrounding of reason ``node``.

A step whose action has no object is kept when its term is admitted, else dropped.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from enum import StrEnum

from reduction_lab.skeletons.embeddings import EmbeddingBackend, term_text
from reduction_lab.skeletons.similarity import cosine
from reduction_lab.skeletons.sources.rough import RoughObject, RoughStep
from reduction_lab.virtualhome.affordances import SceneAffordances

MARGIN = 0.05
"""How much similarity a class may lose against the best to be taken instead of it.

Measured on 60 instances at the ``low`` and ``high`` noise levels with the lexical
backend (docs/sgr.md, "Feasibility"): no re-grounding in another class gave back the
reference plan's class at any margin from 0 to 0.3, and the wrong ones grow with the
margin (high: 1 at 0.05, 2 at 0.1, 5 at 0.2), while every skeleton is satisfiable from
margin 0 on (the inadmissible steps are dropped). So the margin is kept small: 0.05
takes only near-ties, the spelling variants of one class."""


class Reason(StrEnum):
    """Why a step's grounding differs from the nearest one."""

    CLASS = "class"  # the nearest class has no node the action admits; this one has
    NODE = "node"  # the class stays; the node the plain rule picks is not admitted
    NONE = "none"  # no class within the margin admits the action: the step is dropped


@dataclass(frozen=True)
class Regrounding:
    """Step ``step`` (of the initial plan) grounded other than by similarity alone:
    ``original`` the nearest term (a class, or ``<class> (node)`` for reason ``node``),
    ``chosen`` the one taken (``""`` when dropped), with their similarities."""

    step: int
    action: str
    original: str
    chosen: str
    original_similarity: float
    chosen_similarity: float | None
    reason: Reason

    def __str__(self) -> str:
        chosen = f"{self.chosen} ({self.chosen_similarity:.3f})" if self.chosen else "dropped"
        return (
            f"step {self.step} [{self.action}] {self.original} "
            f"({self.original_similarity:.3f}) -> {chosen}: {self.reason.value}"
        )


@dataclass(frozen=True)
class Fitted:
    """The steps kept, the initial plan's index of each, per step and object the nodes
    admitted (``None``: no constraint), the similarity of each object's class, the
    regroundings and the indices of the steps dropped."""

    steps: tuple[RoughStep, ...]
    origin: tuple[int, ...]
    allowed: tuple[tuple[frozenset[int], ...], ...]
    similarity: tuple[tuple[float, ...], ...]
    regroundings: tuple[Regrounding, ...]
    dropped: tuple[int, ...]


def ranked(
    backend: EmbeddingBackend,
    term: str,
    best: str,
    classes: Sequence[str],
    margin: float,
) -> tuple[tuple[str, float], ...]:
    """``best`` (SGR's class for ``term``) first, then the other classes within
    ``margin`` of its similarity, nearest first (ties by name)."""
    vectors = backend.embed([term_text(term), *(term_text(c) for c in classes)])
    query, rest = vectors[0], dict(zip(classes, vectors[1:], strict=True))
    top = 1.0 if term == best else cosine(query, rest[best])
    others = sorted((-cosine(query, rest[c]), c) for c in classes if c != best)
    near = [(c, -s) for s, c in others if -s >= top - margin - 1e-12]
    return ((best, top), *near)


def fit(
    initial: Sequence[RoughStep],
    refined: Sequence[RoughStep],
    origin: Sequence[int],
    touched: Sequence[bool],
    by_class: Mapping[str, tuple[int, ...]],
    backend: EmbeddingBackend,
    affordances: SceneAffordances,
    margin: float = MARGIN,
) -> Fitted:
    """The module's rule over SGR's refined steps (``origin``: each one's step of
    ``initial``, whose object terms are ranked; ``touched``: whether SGR replaced a term
    of it). A step SGR did not touch keeps its classes and is never dropped; only its
    nodes are chosen among the admitted, where there are any."""
    classes = sorted(by_class)
    steps: list[RoughStep] = []
    kept: list[int] = []
    allowed: list[tuple[frozenset[int], ...]] = []
    sims: list[tuple[float, ...]] = []
    records: list[Regrounding] = []
    dropped: list[int] = []
    for step, index, replaced in zip(refined, origin, touched, strict=True):
        terms = [o.name for o in initial[index].objects][: len(step.objects)]
        options = [
            ranked(backend, t, o.name, classes, margin) if t != o.name else ((t, 1.0),)
            for t, o in zip(terms, step.objects, strict=True)
        ]
        found = _first_admitted(step.action.lower(), options, by_class, affordances)
        if found is None and not replaced:
            nodes = tuple(frozenset(by_class[o.name]) for o in step.objects)
            found = tuple(opts[0] for opts in options), nodes
        if found is None:
            nearest = " ".join(o.name for o in step.objects) or step.action
            best = min((opts[0][1] for opts in options), default=1.0)
            records.append(Regrounding(index, step.action, nearest, "", best, None, Reason.NONE))
            dropped.append(index)
            continue
        choice, nodes = found
        for obj, opts, (name, similarity) in zip(step.objects, options, choice, strict=True):
            if name != obj.name:
                records.append(
                    Regrounding(
                        index, step.action, obj.name, name, opts[0][1], similarity, Reason.CLASS
                    )
                )
        objects = tuple(
            RoughObject(name, o.number) for (name, _), o in zip(choice, step.objects, strict=True)
        )
        steps.append(RoughStep(step.action, objects))
        kept.append(index)
        allowed.append(nodes)
        sims.append(tuple(s for _, s in choice))
    return Fitted(
        tuple(steps), tuple(kept), tuple(allowed), tuple(sims), tuple(records), tuple(dropped)
    )


def _first_admitted(
    action: str,
    options: Sequence[tuple[tuple[str, float], ...]],
    by_class: Mapping[str, tuple[int, ...]],
    affordances: SceneAffordances,
) -> tuple[tuple[tuple[str, float], ...], tuple[frozenset[int], ...]] | None:
    """The nearest admitted choice of a class per object, with the nodes admitted."""
    if not options:
        return ((), ()) if affordances.admitted([action]) else None
    if len(options) == 1:
        table = affordances.admitting_nodes(action)
        for option in options[0]:
            nodes = frozenset(by_class[option[0]]) & table
            if nodes:
                return (option,), (nodes,)
        return None
    combos = sorted(
        itertools.product(*options),
        key=lambda combo: sum(o[0][1] - c[1] for o, c in zip(options, combo, strict=True)),
    )
    pairs = {
        combo: [tuple(p) for p in itertools.product(*(by_class[c[0]] for c in combo))]
        for combo in combos
    }
    terms = {p: f"{action}({','.join(map(str, p))})" for ps in pairs.values() for p in ps}
    admitted = affordances.admitted(terms.values())
    for combo in combos:
        good = [p for p in pairs[combo] if terms[p] in admitted]
        if good:
            return combo, tuple(frozenset(p[k] for p in good) for k in range(len(combo)))
    return None
