"""The positive dependency graph G_Π (Section "Loops and Loop Formulas").

Its vertices are the atoms of the ground program and there is an arc from A to
B when some rule has A in its head and B in its positive body. It is a
``networkx.DiGraph`` whose nodes are ``clingo.Symbol`` atoms.

>>> from reduction_lab.syntax import parse_program
>>> from reduction_lab.grounding import ground
>>> graph = dependency_graph(ground(parse_program("p :- q. q :- p. q :- not r.")))
>>> sorted((str(a), str(b)) for a, b in graph.edges)
[('p', 'q'), ('q', 'p')]
>>> [sorted(map(str, c)) for c in strongly_connected_components(graph)]
[['p', 'q'], ['r']]
"""

from __future__ import annotations

import networkx as nx
from clingo import Symbol

from reduction_lab.ground_program import GroundProgram


def dependency_graph(program: GroundProgram) -> nx.DiGraph:
    """G_Π: atoms as vertices, an arc head -> positive body atom for every rule."""
    graph = nx.DiGraph()
    graph.add_nodes_from(program.atoms)
    graph.add_edges_from(
        (head, body) for rule in program.rules for head in rule.head for body in rule.positive
    )
    return graph


def strongly_connected_components(graph: nx.DiGraph) -> list[frozenset[Symbol]]:
    """The SCCs of G_Π, largest first, ties broken by their smallest atom."""
    components = [frozenset(c) for c in nx.strongly_connected_components(graph)]
    return sorted(components, key=lambda c: (-len(c), min(c)))


def is_nontrivial(graph: nx.DiGraph, component: frozenset[Symbol]) -> bool:
    """An SCC with a cycle: more than one atom, or one atom with a self-loop."""
    if len(component) > 1:
        return True
    (atom,) = component
    return bool(graph.has_edge(atom, atom))
