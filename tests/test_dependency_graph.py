"""G_Π's own graph record and SCC algorithm, against networkx's as the reference."""

from __future__ import annotations

import subprocess
import sys

import networkx as nx
from hypothesis import example, given, settings
from hypothesis import strategies as st

from reduction_lab.dependency_graph import (
    DependencyGraph,
    induced,
    is_strongly_connected,
    sink_components,
    source_and_sink_components,
    strongly_connected_components,
)

ARCS = st.lists(st.tuples(st.integers(0, 7), st.integers(0, 7)), max_size=20)
NODES = st.sets(st.integers(0, 9), max_size=10)


def both(nodes: set[int], arcs: list[tuple[int, int]]) -> tuple[DependencyGraph, nx.DiGraph]:
    reference = nx.DiGraph(arcs)
    reference.add_nodes_from(nodes)
    return DependencyGraph.from_arcs(sorted(nodes), arcs), reference  # type: ignore[arg-type]


@settings(max_examples=300, derandomize=True, deadline=None)
@given(NODES, ARCS, NODES)
@example(set(), [], set())
@example(set(), [(0, 0)], {0})
@example({0, 1, 2}, [(0, 1), (1, 2), (2, 0)], {0, 1})
def test_components_equal_networkx(
    nodes: set[int], arcs: list[tuple[int, int]], part: set[int]
) -> None:
    ours, reference = both(nodes, arcs)
    assert set(strongly_connected_components(ours)) == {
        frozenset(c) for c in nx.strongly_connected_components(reference)
    }
    assert sorted(ours.edges) == sorted(reference.edges)
    assert set(ours.nodes) == set(reference.nodes)
    sub = reference.subgraph(part)
    assert sorted(induced(ours, part).edges) == sorted(sub.edges)
    assert sorted(induced(reference, part).edges) == sorted(sub.edges)
    assert is_strongly_connected(induced(ours, part)) == (
        len(sub) > 0 and nx.is_strongly_connected(sub)
    )
    condensation = nx.condensation(sub)
    groups: dict[int, set[int]] = {}
    for atom, number in condensation.graph["mapping"].items():
        groups.setdefault(number, set()).add(atom)
    sinks = {frozenset(groups[c]) for c in condensation if condensation.out_degree(c) == 0}
    sources = {frozenset(groups[c]) for c in condensation if condensation.in_degree(c) == 0}
    assert set(sink_components(ours, part)) == sinks
    found_sources, found_sinks = source_and_sink_components(ours, part)
    assert (set(found_sources), set(found_sinks)) == (sources, sinks)


def test_a_check_does_not_import_networkx() -> None:
    """networkx is a third of start-up: the path of a one-line check must not import it."""
    script = (
        "import sys, tempfile, pathlib\n"
        "from reduction_lab.cli import main\n"
        "p = pathlib.Path(tempfile.mkdtemp()) / 'p.lp'; p.write_text('p(a). q :- q.')\n"
        "try:\n"
        "    main(['check', str(p), '--domain', 'a'])\n"
        "except SystemExit as stop:\n"
        "    assert stop.code == 0, stop.code\n"
        "print('networkx' in sys.modules)\n"
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().splitlines()[-1] == "False"
