"""The integer view of ground programs: atoms numbered once, clingo's order by a key."""

from __future__ import annotations

import clingo
from clingo import Function, Infimum, Number, String, Supremum, Symbol
from hypothesis import example, given, settings
from hypothesis import strategies as st

from reduction_lab.atom_table import Atom, AtomTable, arguments, symbol_key
from reduction_lab.dependency_graph import (
    DependencyGraph,
    dependency_graph,
    strongly_connected_components,
)
from reduction_lab.ground_program import GroundProgram, GroundRule
from reduction_lab.grounding import ground
from reduction_lab.syntax import parse_program

NAMES = st.sampled_from(["", "a", "b", "B", "aa", "ä"])
LEAVES = st.one_of(
    st.integers(-3, 3).map(Number),
    st.sampled_from(["", "a", "b"]).map(String),
    st.sampled_from([Infimum, Supremum]),
    st.tuples(NAMES.filter(bool), st.booleans()).map(lambda t: Function(t[0], [], t[1])),
)
SYMBOLS = st.recursive(
    LEAVES,
    lambda inner: st.tuples(NAMES, st.lists(inner, min_size=1, max_size=3), st.booleans()).map(
        lambda t: Function(t[0], t[1], t[2] or not t[0])
    ),
    max_leaves=6,
)


@settings(max_examples=300, derandomize=True)
@given(SYMBOLS, SYMBOLS)
@example(Function("a", [], False), String("a"))
@example(Function("", []), Function("B"))
@example(Function("a", [Number(1)], False), Function("a", [Number(1), Number(0)]))
@example(Function("b", [Number(1)]), Function("", [Number(1), Number(2)]))
def test_symbol_key_sorts_as_clingo(left: Symbol, right: Symbol) -> None:
    assert (symbol_key(left) < symbol_key(right)) == (left < right)
    assert (symbol_key(left) == symbol_key(right)) == (left == right)


@settings(max_examples=100, derandomize=True)
@given(SYMBOLS)
def test_atoms_are_their_symbols(symbol: Symbol) -> None:
    atom = Atom.of(symbol)
    assert atom == symbol and symbol == atom
    assert (atom != symbol) is False
    assert hash(atom) == hash(symbol) and str(atom) == str(symbol)
    assert {atom} == {symbol} and atom in {symbol: 1}
    if symbol.type == clingo.SymbolType.Function:
        assert arguments(symbol._rep) == [a._rep for a in symbol.arguments]


def test_table_numbers_atoms_once_in_first_seen_order() -> None:
    a, b = Function("a"), Function("b", [Number(1)])
    table = AtomTable.of([b, a, b])
    assert table.symbols == (b, a) and table.index == {b: 0, a: 1}
    assert table.order == (1, 0)


def test_numbered_view_of_a_program_built_by_hand() -> None:
    p, q, r = Function("p"), Function("q"), Function("r")
    program = GroundProgram.from_rules(
        [GroundRule.normal(p, [q], [r]), GroundRule.normal(q, [p]), GroundRule.constraint([r])]
    )
    numbered = program.numbered
    symbols = numbered.atoms.symbols
    assert [tuple(symbols[a] for a in rule.positive) for rule in numbered.rules] == [
        (q,),
        (p,),
        (r,),
    ]
    arcs = {(symbols[h], symbols[b]) for h, b in numbered.positive_arcs}
    assert arcs == {(p, q), (q, p)}
    assert program.atoms == (p, q, r)


def test_grounding_keeps_the_numbered_view_and_canonical_bodies() -> None:
    program = ground(parse_program("e(2,1). e(1,2). t(X,Z) :- e(Y,Z), e(X,Y)."), mode="clingo")
    assert program.numbered.atoms.symbols[0] in program.atoms
    for rule in program.rules:
        assert list(rule.positive) == sorted(set(rule.positive))
    rebuilt = GroundProgram.from_rules(program.rules, program.domain, program.mode)
    assert rebuilt.rules == program.rules and rebuilt.atoms == program.atoms


def test_components_over_numbers_equal_those_over_symbols() -> None:
    text = "p :- q. q :- p. q :- r. r :- s. s :- r. t :- not p. u :- u."
    program = ground(parse_program(text))
    graph = dependency_graph(program)
    plain = DependencyGraph(graph.succ, graph.pred)
    assert graph.numbered is not None and plain.numbered is None
    assert strongly_connected_components(graph) == strongly_connected_components(plain)
