"""Condition 2's graph search against enumeration of all loops, on random graph pairs.

:func:`_missing_reduced_loop` decides, inside one SCC C of G_Π, whether some loop
L ⊆ C of G_Π that meets the anchors is not strongly connected in G_D; here G_D's
arcs are a random subset of G_Π's (as in exact mode, Π|_D ⊆ Π|_HU(Π)).
"""

from __future__ import annotations

import networkx as nx
from hypothesis import example, given, settings
from hypothesis import strategies as st

from reduction_lab.loops import enumerate_loops, is_loop
from reduction_lab.reductions.budget import Budget
from reduction_lab.reductions.loop_admissible import _missing_reduced_loop

VERTICES = range(6)


@st.composite
def graph_pairs(draw: st.DrawFn) -> tuple[nx.DiGraph, nx.DiGraph, frozenset[int]]:
    arcs = draw(st.sets(st.tuples(st.sampled_from(VERTICES), st.sampled_from(VERTICES))))
    kept = draw(st.sets(st.sampled_from(sorted(arcs)))) if arcs else set()
    full = nx.DiGraph()
    full.add_nodes_from(VERTICES)
    full.add_edges_from(arcs)
    reduced = nx.DiGraph()
    reduced.add_nodes_from(VERTICES)
    reduced.add_edges_from(kept)
    anchors = draw(st.frozensets(st.sampled_from(VERTICES), min_size=1))
    return full, reduced, anchors


def brute_force(full: nx.DiGraph, reduced: nx.DiGraph, component, anchors) -> bool:
    sub = full.subgraph(component)
    return any(loop & anchors and not is_loop(reduced, loop) for loop in enumerate_loops(sub))


@settings(max_examples=300)
@given(graph_pairs())
@example(
    (
        nx.DiGraph([(0, 2), (2, 1), (1, 0), (0, 1)]),
        nx.DiGraph([(0, 2), (2, 1), (1, 0)]),
        frozenset([0]),
    )
)
def test_sat_search_agrees_with_loop_enumeration(case) -> None:
    full, reduced, anchors = case
    for component in nx.strongly_connected_components(full):
        component = frozenset(component)
        inside = sorted(component & anchors)
        if not inside:
            continue
        found = _missing_reduced_loop(full, reduced, component, inside, Budget())
        assert (found is not None) == brute_force(full, reduced, component, anchors)
        if found is not None:
            assert found <= component and found & anchors
            assert is_loop(full, found) and not is_loop(reduced, found)
