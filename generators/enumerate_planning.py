"""Every planning problem of a small scope, up to renaming the objects.

The problems have the shape that :func:`~reduction_lab.generators.planning.build_problem`
draws, up to renaming the objects: objects ``o1..ok``; containers a proper subset of
them (the sampler never makes ``o1`` one); at most one relation per object, ``in(o,c)``
with c a container other than o, or ``on(o,o′)`` with o′ ≠ o; initial fluents ``found``,
``clean`` of any object and ``open`` of a container; at most one object held initially,
with the fact ``holds(r,o)``; a skeleton of actions (``open`` only of a container). A
:class:`PlanScope` bounds the objects, the facts (relations and initial fluents together),
the skeleton's length and the horizon. The horizon ranges over 0..H, every value, not
only a shortest solution's length plus 0 or 1 as the sampler picks it: a superset of
the sampled problems (horizon 0, no step, is the incremental program's first; no
answer set and no solution there).

**Order.** By horizon, then skeleton length, then objects, then facts, then the
canonical key: the first counterexample of an exhaustive run is a smallest one by
that order, and ``horizon`` is the first component (what
:attr:`~reduction_lab.theory.base.Claim.smallest_rules` records for these claims).

**Isomorphism.** Renaming the objects: the encoding (``PlanningProblem.program_text``)
treats every object alike, no rule compares objects (only times, ``T1 < T2``), and the
relevant set D and its closure D* are defined by the skeleton's objects and the
relations, which the renaming maps along; so the three planning claims' checks give the
same verdict on isomorphic problems. A problem is kept iff its key is the least of its
images under the k! permutations (k ≤ 3).

>>> tiny = PLAN_SCOPES["plan-tiny"]
>>> print(tiny.describe())
plan-tiny: ≤ 1 objects, ≤ 2 facts (relations and initial fluents), skeleton of 1-2 \
actions, horizon 0-2
>>> problems = list(enumerate_problems(tiny))
>>> len(problems), problems[0]
(300, PlanningProblem<objects=('o1',) P=find o1 horizon=0>)
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, fields, replace
from itertools import combinations, permutations, product

from reduction_lab.generators.planning import OBJECT_NAMES, ROBOT, Action, PlanningProblem

Relation = tuple[str, str, str]
Fluent = tuple[str, str]
World = tuple[tuple[str, ...], tuple[Relation, ...], tuple[Fluent, ...]]
"""Containers, relations and initial fluents."""
Key = tuple[tuple[str, ...], tuple[Relation, ...], tuple[Fluent, ...], tuple[Action, ...], int]
"""A problem's parts, compared to find the least of its renamings."""


@dataclass(frozen=True)
class PlanScope:
    """Inclusive bounds on a planning problem (see the module docstring)."""

    name: str
    objects: int
    facts: int
    skeleton: int
    horizon: int

    def __post_init__(self) -> None:
        if not 1 <= self.objects <= 3 or not 1 <= self.skeleton <= 3:
            raise ValueError("a planning scope has 1-3 objects and skeletons of 1-3 actions")
        if self.facts < 0 or not 0 <= self.horizon <= 6:
            raise ValueError("a planning scope has ≥ 0 facts and a horizon of 0-6")

    @property
    def max_total(self) -> int:
        """The bound on the first component of the order (the horizon)."""
        return self.horizon

    def with_(self, **changes: object) -> PlanScope:
        """A copy with some bounds changed (its name records the change)."""
        suffix = ",".join(f"{key}={value}" for key, value in changes.items())
        named = {"name": f"{self.name},{suffix}"} if "name" not in changes else {}
        return replace(self, **named, **changes)  # type: ignore[arg-type]

    def describe(self) -> str:
        return (
            f"{self.name}: ≤ {self.objects} objects, ≤ {self.facts} facts (relations and "
            f"initial fluents), skeleton of 1-{self.skeleton} actions, horizon 0-{self.horizon}"
        )


PLAN_SCOPES: dict[str, PlanScope] = {
    "plan-tiny": PlanScope("plan-tiny", 1, 2, 2, 2),
    "plan-small": PlanScope("plan-small", 2, 1, 2, 1),
    "plan-medium": PlanScope("plan-medium", 2, 1, 2, 2),
}
"""The named planning scopes, smallest first: 300, 2244 and 3366 problems (4368 and 6552
without the reduction by renaming the objects, for ``plan-small`` and ``plan-medium``).
Property 2's check takes about 0.3 s on each problem whose D* is not HU(Π*) (300 of
``plan-tiny``'s are, by definition; 1000 of ``plan-small``'s and 1500 of
``plan-medium``'s are not), so ``plan-small`` takes about 5 minutes on one core and
``plan-medium`` about 9 on the shared machine."""


def _worlds(objects: tuple[str, ...], facts: int) -> Iterator[World]:
    """(containers, relations, initial fluents) of the shape with ≤ ``facts`` facts."""
    for size in range(len(objects)):
        for containers in combinations(objects, size):
            per_object = [
                [None]
                + [("in", o, c) for c in containers if c != o]
                + [("on", o, other) for other in objects if other != o]
                for o in objects
            ]
            fluents = [
                (f, o)
                for o in objects
                for f in ("clean", "found", "open")
                if f != "open" or o in containers
            ]
            held: list[str | None] = [None, *objects]
            for chosen in product(*per_object):
                relations = [r for r in chosen if r is not None]
                for holder in held:
                    extra = [("holds", ROBOT, holder)] if holder else []
                    base = len(relations) + len(extra) * 2
                    for k in range(max(0, facts - base) + 1 if base <= facts else 0):
                        for initial in combinations(fluents, k):
                            fluent = [*initial, *([("held", holder)] if holder else [])]
                            yield (
                                tuple(containers),
                                tuple(sorted([*relations, *extra])),
                                tuple(sorted(fluent)),
                            )


def _actions(objects: tuple[str, ...], containers: tuple[str, ...]) -> list[Action]:
    names = ("find", "grab", "put", "wash")
    acts = [(a, o) for o in objects for a in names]
    return sorted(acts + [("open", c) for c in containers])


def _rename(key: Key, m: dict[str, str]) -> Key:
    """A key with every object name mapped (the robot and the fluent names are kept)."""
    containers, relations, initial, skeleton, horizon = key
    return (
        tuple(sorted(m[c] for c in containers)),
        tuple(sorted((r, m.get(a, a), m[b]) for r, a, b in relations)),
        tuple(sorted((f, m[o]) for f, o in initial)),
        tuple((a, m[o]) for a, o in skeleton),
        horizon,
    )


def is_canonical(objects: tuple[str, ...], key: Key) -> bool:
    """Whether ``key`` is the least of its images under renamings of ``objects``."""
    for perm in permutations(objects):
        if _rename(key, dict(zip(objects, perm, strict=True))) < key:
            return False
    return True


def problem_size(problem: PlanningProblem) -> tuple[int, int, int, int]:
    """The order's key: (horizon, skeleton length, objects, facts)."""
    facts = len(problem.relations) + len(problem.initial)
    return (problem.horizon, len(problem.skeleton), len(problem.objects), facts)


def problem_numbers(scope: PlanScope, reduce: bool = True) -> Iterator[PlanningProblem]:
    """The problems of a scope in the module's order (``reduce=False``: every problem,
    isomorphic ones included)."""
    found: list[tuple[tuple[int, int, int, int], Key, PlanningProblem]] = []
    for k in range(1, scope.objects + 1):
        objects = OBJECT_NAMES[:k]
        for containers, relations, initial in _worlds(objects, scope.facts):
            acts = _actions(objects, containers)
            for length in range(1, scope.skeleton + 1):
                for skeleton in product(acts, repeat=length):
                    for horizon in range(scope.horizon + 1):
                        key: Key = (containers, relations, initial, skeleton, horizon)
                        if reduce and not is_canonical(objects, key):
                            continue
                        problem = PlanningProblem(
                            objects,
                            containers,
                            relations,
                            initial,
                            skeleton,
                            horizon,
                        )
                        found.append((problem_size(problem), key, problem))
    found.sort(key=lambda item: (item[0], repr(item[1])))
    for _size, _key, problem in found:
        yield problem


enumerate_problems = problem_numbers


def count_problems(scope: PlanScope, reduce: bool = True) -> int:
    return sum(1 for _ in problem_numbers(scope, reduce))


def parse_plan_scope(head: str, overrides: list[str]) -> PlanScope:
    """A named planning scope with ``field=value`` overrides (``plan-small,horizon=1``)."""
    base = PLAN_SCOPES[head]
    names = {f.name for f in fields(PlanScope)} - {"name"}
    changes: dict[str, object] = {}
    for item in overrides:
        key, _, value = item.partition("=")
        if key not in names:
            raise ValueError(
                f"unknown planning scope bound {key!r} (one of {', '.join(sorted(names))})"
            )
        changes[key] = int(value)
    return base.with_(**changes) if changes else base


__all__ = [
    "PLAN_SCOPES",
    "PlanScope",
    "count_problems",
    "enumerate_problems",
    "is_canonical",
    "parse_plan_scope",
    "problem_numbers",
    "problem_size",
]
