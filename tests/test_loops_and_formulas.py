"""Dependency graph, loop enumeration against brute force, loop formulas in sympy and CNF."""

from __future__ import annotations

from itertools import combinations, product

import networkx as nx
import sympy
from clingo import Function, Number
from hypothesis import example, given
from hypothesis import strategies as st
from pysat.solvers import Solver

from reduction_lab.dependency_graph import (
    dependency_graph,
    is_nontrivial,
    strongly_connected_components,
)
from reduction_lab.formulas import Encoding, atom_symbol, completion_sympy, loop_formula_sympy
from reduction_lab.grounding import ground
from reduction_lab.loops import count_loops, enumerate_loops, external_supports, is_loop
from reduction_lab.syntax import parse_program

p, q, r, s = (Function(name) for name in "pqrs")


def test_graph_has_an_arc_from_head_to_each_positive_body_atom() -> None:
    program = ground(parse_program("p :- q, not r. {q; s} :- p. r :- r."))
    graph = dependency_graph(program)
    assert set(graph.edges) == {(p, q), (q, p), (s, p), (r, r)}
    components = strongly_connected_components(graph)
    assert frozenset([p, q]) in components
    assert is_nontrivial(graph, frozenset([r]))
    assert not is_nontrivial(graph, frozenset([s]))


def test_every_singleton_is_a_loop() -> None:
    graph = nx.DiGraph()
    graph.add_nodes_from([p, q])
    assert is_loop(graph, [p])
    assert not is_loop(graph, [p, q])
    assert not is_loop(graph, [])


@st.composite
def small_graphs(draw: st.DrawFn) -> nx.DiGraph:
    size = draw(st.integers(min_value=1, max_value=7))
    nodes = [Number(i) for i in range(size)]
    pairs = [(u, v) for u in nodes for v in nodes]
    edges = draw(st.lists(st.sampled_from(pairs), max_size=3 * size, unique=True))
    graph = nx.DiGraph()
    graph.add_nodes_from(nodes)
    graph.add_edges_from(edges)
    return graph


def brute_force_loops(graph: nx.DiGraph) -> set[frozenset]:
    nodes = list(graph.nodes)
    return {
        frozenset(subset)
        for size in range(1, len(nodes) + 1)
        for subset in combinations(nodes, size)
        if len(subset) == 1 or nx.is_strongly_connected(graph.subgraph(subset))
    }


@given(small_graphs())
def test_loop_enumeration_is_complete_and_without_duplicates(graph: nx.DiGraph) -> None:
    loops = list(enumerate_loops(graph))
    assert len(loops) == len(set(loops))
    assert set(loops) == brute_force_loops(graph)
    assert all(is_loop(graph, loop) for loop in loops)


def test_complete_graph_loop_count_and_limit() -> None:
    graph = nx.complete_graph([Number(i) for i in range(5)], create_using=nx.DiGraph)
    assert count_loops(graph, graph.nodes) == (31, True)
    assert count_loops(graph, graph.nodes, limit=10) == (10, False)
    assert len(list(enumerate_loops(graph, limit=7))) == 7


def test_external_supports_and_loop_formula() -> None:
    program = ground(parse_program("p :- q. q :- p. p :- not r. q :- s, not p. {s}."))
    supports = external_supports([p, q], program)
    assert sorted(map(str, supports)) == ["p :- not r.", "q :- s, not p."]
    formula = loop_formula_sympy([p, q], program)
    expected = sympy.Implies(
        atom_symbol(p) & atom_symbol(q),
        ~atom_symbol(r) | (atom_symbol(s) & ~atom_symbol(p)),
    )
    assert sympy.simplify_logic(sympy.Equivalent(formula, expected)) == sympy.true


def _project_equivalent(formula: sympy.Basic, clauses: list[list[int]], encoding: Encoding) -> bool:
    """The CNF (with its Tseitin variables) has a model extending exactly the atom
    assignments that satisfy the sympy formula."""
    atoms = list(encoding.atom_ids)
    with Solver(name="cadical153", bootstrap_with=clauses) as solver:
        for values in product([False, True], repeat=len(atoms)):
            assignment = {atom_symbol(a): v for a, v in zip(atoms, values, strict=True)}
            expected = bool(formula.subs(assignment))
            assumptions = [
                encoding.atom(a) if v else -encoding.atom(a)
                for a, v in zip(atoms, values, strict=True)
            ]
            if solver.solve(assumptions=assumptions) != expected:
                return False
    return True


PROGRAMS = [
    "p :- q. q :- p. p :- not r. q :- s, not p. {s}.",
    "p :- q. q :- p.",
    "a :- not b. b :- not a. c :- a, c. c :- b.",
    "1 { x; y } 1 :- z. z :- not w. w :- x, y.",
    "p :- p. :- not p, q. {q}.",
]


@given(st.sampled_from(PROGRAMS))
@example(PROGRAMS[0])
def test_loop_formulas_sympy_and_cnf_have_the_same_models(text: str) -> None:
    program = ground(parse_program(text))
    encoding = Encoding(program)
    for loop in enumerate_loops(dependency_graph(program)):
        cnf = encoding.loop_formula_cnf(loop)
        assert _project_equivalent(loop_formula_sympy(loop, program), cnf.clauses, encoding)


@given(st.sampled_from(PROGRAMS))
def test_completion_sympy_and_cnf_have_the_same_models(text: str) -> None:
    program = ground(parse_program(text))
    encoding = Encoding(program)
    assert _project_equivalent(completion_sympy(program), encoding.completion().clauses, encoding)
