"""Loops and external supports (Section "Loops and Loop Formulas").

A set L of ground atoms is a *loop* of Π if the L-induced subgraph of G_Π is
strongly connected; every singleton is a loop. A rule r is an *external
support* of L if head(r) ∩ L ≠ ∅ and L ∩ body⁺(r) = ∅; R⁻(L, Π) is the set of
them.

Loops are enumerated lazily, complete and without duplicates, by a
branch-and-bound over the atoms of each SCC: a node fixes atoms that must be in
the loop (I) and atoms that must not (X), and it is explored only when I lies in
one SCC of G_Π − X, which is exactly when some loop contains I and avoids X. So
every leaf is a loop and the delay between two loops is polynomial.

>>> from reduction_lab.syntax import parse_program
>>> from reduction_lab.grounding import ground
>>> from reduction_lab.dependency_graph import dependency_graph
>>> program = ground(parse_program("a :- b. b :- a. b :- c. c :- b."))
>>> graph = dependency_graph(program)
>>> sorted(sorted(map(str, loop)) for loop in enumerate_loops(graph))
[['a'], ['a', 'b'], ['a', 'b', 'c'], ['b'], ['b', 'c'], ['c']]
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Iterator, Mapping

from clingo import Symbol

from reduction_lab.dependency_graph import Digraph, strongly_connected_components
from reduction_lab.ground_program import GroundProgram, GroundRule


def is_loop(graph: Digraph, atoms: Collection[Symbol]) -> bool:
    """Whether ``atoms`` is a loop: non-empty and inducing a strongly connected subgraph."""
    atoms = frozenset(atoms)
    if not atoms or not all(atom in graph for atom in atoms):
        return False
    start = next(iter(atoms))
    return _reach(graph.succ, atoms, start) == atoms and _reach(graph.pred, atoms, start) == atoms


def _reach(
    adjacency: Mapping[Symbol, Iterable[Symbol]],
    allowed: frozenset[Symbol],
    start: Symbol,
) -> set[Symbol]:
    seen = {start}
    stack = [start]
    while stack:
        node = stack.pop()
        for neighbour in adjacency[node]:
            if neighbour in allowed and neighbour not in seen:
                seen.add(neighbour)
                stack.append(neighbour)
    return seen


def _scc_of(graph: Digraph, allowed: frozenset[Symbol], start: Symbol) -> frozenset[Symbol]:
    return frozenset(_reach(graph.succ, allowed, start) & _reach(graph.pred, allowed, start))


def loops_in_component(graph: Digraph, component: Iterable[Symbol]) -> Iterator[frozenset[Symbol]]:
    """Every loop inside one SCC of G_Π, each once."""
    order = sorted(component)
    for position, first in enumerate(order):
        # Loops whose smallest atom (in this order) is `first`.
        allowed = frozenset(order[position:])
        yield from _extend(graph, frozenset([first]), allowed)


def _extend(
    graph: Digraph, included: frozenset[Symbol], allowed: frozenset[Symbol]
) -> Iterator[frozenset[Symbol]]:
    scc = _scc_of(graph, allowed, next(iter(included)))
    if not included <= scc:
        return
    undecided = sorted(scc - included)
    if not undecided:
        yield included
        return
    atom = undecided[0]
    yield from _extend(graph, included | {atom}, scc)
    yield from _extend(graph, included, scc - {atom})


def enumerate_loops(graph: Digraph, limit: int | None = None) -> Iterator[frozenset[Symbol]]:
    """Every loop of G_Π (singletons included), lazily, SCC by SCC; at most ``limit``."""
    count = 0
    for component in strongly_connected_components(graph):
        for loop in loops_in_component(graph, component):
            if limit is not None and count >= limit:
                return
            count += 1
            yield loop


def count_loops(
    graph: Digraph, component: Iterable[Symbol], limit: int | None = None
) -> tuple[int, bool]:
    """The number of loops inside an SCC, and whether the count is complete (under ``limit``)."""
    count = 0
    for _loop in loops_in_component(graph, component):
        count += 1
        if limit is not None and count >= limit:
            return count, False
    return count, True


def external_supports(loop: Collection[Symbol], program: GroundProgram) -> list[GroundRule]:
    """R⁻(L, Π): the rules with a head atom in L and no positive body atom in L."""
    loop = frozenset(loop)
    supports: dict[GroundRule, None] = {}
    for atom in loop:
        for rule in program.rules_with_head(atom):
            if loop.isdisjoint(rule.positive):
                supports[rule] = None
    return sorted(supports)
