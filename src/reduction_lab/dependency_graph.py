"""The positive dependency graph G_Π (Section "Loops and Loop Formulas").

Its vertices are the atoms of the ground program and there is an arc from A to
B when some rule has A in its head and B in its positive body. It is a
:class:`DependencyGraph`, an immutable adjacency record whose read interface is
the part of ``networkx.DiGraph``'s that the loop machinery uses (``nodes``,
``edges``, ``succ``, ``pred``, ``subgraph``, ``has_edge``), so a ``networkx.DiGraph``
may be passed wherever one is read; :meth:`DependencyGraph.to_networkx` gives one.

>>> from reduction_lab.syntax import parse_program
>>> from reduction_lab.grounding import ground
>>> graph = dependency_graph(ground(parse_program("p :- q. q :- p. q :- not r.")))
>>> sorted((str(a), str(b)) for a, b in graph.edges)
[('p', 'q'), ('q', 'p')]
>>> [sorted(map(str, c)) for c in strongly_connected_components(graph)]
[['p', 'q'], ['r']]
>>> [sorted(map(str, c)) for c in sink_components(graph, graph.nodes)]
[['p', 'q'], ['r']]
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Hashable, Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from clingo import Symbol

from reduction_lab.atom_table import NumberedProgram
from reduction_lab.ground_program import GroundProgram

if TYPE_CHECKING:
    import networkx as nx


class Digraph(Protocol):
    """What the loop algorithms read of a directed graph (``networkx.DiGraph`` has it too)."""

    @property
    def succ(self) -> Mapping[Any, Iterable[Any]]: ...

    @property
    def pred(self) -> Mapping[Any, Iterable[Any]]: ...

    def __contains__(self, node: object) -> bool: ...

    def __iter__(self) -> Iterator[Any]: ...

    def has_edge(self, head: Any, body: Any) -> bool: ...


@dataclass(frozen=True)
class NumberedGraph:
    """G_Π over atom numbers: ``nodes`` in the graph's order, ``succ[k]`` the successors of
    atom k, ``rank[k]`` its place in clingo's symbol order, ``symbols[k]`` the atom."""

    nodes: tuple[int, ...]
    succ: tuple[tuple[int, ...], ...]
    rank: tuple[int, ...]
    symbols: tuple[Symbol, ...]


@dataclass(frozen=True)
class DependencyGraph:
    """G_Π as two adjacency maps over its atoms, in the program's atom order."""

    succ: Mapping[Symbol, frozenset[Symbol]]
    pred: Mapping[Symbol, frozenset[Symbol]]
    numbered: NumberedGraph | None = field(default=None, compare=False, repr=False)
    """The same graph over the numbers of the program's atom table, when built from a
    program (then SCCs are computed over numbers)."""

    @staticmethod
    def from_arcs(
        atoms: Iterable[Symbol], arcs: Iterable[tuple[Symbol, Symbol]]
    ) -> DependencyGraph:
        """The graph on ``atoms`` (and the ends of ``arcs``) with those arcs."""
        succ: dict[Symbol, set[Symbol]] = {atom: set() for atom in atoms}
        pred: dict[Symbol, set[Symbol]] = {atom: set() for atom in succ}
        for head, body in arcs:
            succ.setdefault(head, set()).add(body)
            pred.setdefault(head, set())
            succ.setdefault(body, set())
            pred.setdefault(body, set()).add(head)
        return DependencyGraph(
            {a: frozenset(s) for a, s in succ.items()}, {a: frozenset(p) for a, p in pred.items()}
        )

    @property
    def nodes(self) -> tuple[Symbol, ...]:
        return tuple(self.succ)

    @property
    def edges(self) -> Iterator[tuple[Symbol, Symbol]]:
        return ((head, body) for head, bodies in self.succ.items() for body in bodies)

    def __contains__(self, atom: object) -> bool:
        return atom in self.succ

    def __iter__(self) -> Iterator[Symbol]:
        return iter(self.succ)

    def __len__(self) -> int:
        return len(self.succ)

    def has_edge(self, head: Symbol, body: Symbol) -> bool:
        return body in self.succ.get(head, ())

    def successors(self, atom: Symbol) -> frozenset[Symbol]:
        return self.succ[atom]

    def predecessors(self, atom: Symbol) -> frozenset[Symbol]:
        return self.pred[atom]

    def number_of_nodes(self) -> int:
        return len(self.succ)

    def number_of_edges(self) -> int:
        return sum(len(bodies) for bodies in self.succ.values())

    def subgraph(self, atoms: Iterable[Symbol]) -> DependencyGraph:
        """The subgraph induced by ``atoms`` (those of them in the graph)."""
        kept = frozenset(atoms) & self.succ.keys()
        order = [atom for atom in self.succ if atom in kept]
        return DependencyGraph(
            {a: self.succ[a] & kept for a in order}, {a: self.pred[a] & kept for a in order}
        )

    def to_networkx(self) -> nx.DiGraph:
        """The same graph as a ``networkx.DiGraph`` (imports networkx)."""
        import networkx as nx

        graph = nx.DiGraph()
        graph.add_nodes_from(self.succ)
        graph.add_edges_from(self.edges)
        return graph


def dependency_graph(program: GroundProgram) -> DependencyGraph:
    """G_Π: atoms as vertices, an arc head -> positive body atom for every rule (built
    over the program's atom numbers, :mod:`reduction_lab.atom_table`)."""
    return numbered_dependency_graph(program.numbered)


def numbered_dependency_graph(program: NumberedProgram) -> DependencyGraph:
    """G_Π of a numbered program, its vertices in clingo's symbol order."""
    symbols = program.atoms.symbols
    size = len(symbols)
    succ: list[set[int]] = [set() for _ in range(size)]
    pred: list[set[int]] = [set() for _ in range(size)]
    for head, body in program.positive_arcs:
        succ[head].add(body)
        pred[body].add(head)
    nodes = program.mentioned
    rank = [0] * size
    for place, number in enumerate(program.atoms.order):
        rank[number] = place
    numbered = NumberedGraph(nodes, tuple(map(tuple, succ)), tuple(rank), symbols)
    return DependencyGraph(
        {symbols[a]: frozenset([symbols[b] for b in succ[a]]) for a in nodes},
        {symbols[a]: frozenset([symbols[b] for b in pred[a]]) for a in nodes},
        numbered,
    )


def _components(graph: Digraph) -> list[list[Any]]:
    """Tarjan's strongly connected components of ``graph``, iteratively."""
    return _tarjan(graph, graph.succ.__getitem__)


def _tarjan(roots: Iterable[Any], successors_of: Callable[[Any], Iterable[Any]]) -> list[list[Any]]:
    """Tarjan's strongly connected components of the graph reached from ``roots``,
    iteratively (over atoms, or over atom numbers for :class:`NumberedGraph`).

    Written here rather than taken from networkx: it is the only graph algorithm
    on the path of every command, and importing networkx costs a third of a
    one-line ``check``'s start-up.
    """
    index: dict[Hashable, int] = {}
    low: dict[Hashable, int] = {}
    stack: list[Hashable] = []
    on_stack: set[Hashable] = set()
    found: list[list[Any]] = []
    for root in roots:
        if root in index:
            continue
        work: list[tuple[Hashable, Iterator[Any]]] = [(root, iter(successors_of(root)))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, successors = work[-1]
            for successor in successors:
                if successor not in index:
                    index[successor] = low[successor] = len(index)
                    stack.append(successor)
                    on_stack.add(successor)
                    work.append((successor, iter(successors_of(successor))))
                    break
                if successor in on_stack:
                    low[node] = min(low[node], index[successor])
            else:
                work.pop()
                if work:
                    parent = work[-1][0]
                    low[parent] = min(low[parent], low[node])
                if low[node] == index[node]:
                    component = []
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        component.append(member)
                        if member == node:
                            break
                    found.append(component)
    return found


def strongly_connected_components(graph: Digraph) -> list[frozenset[Symbol]]:
    """The SCCs of G_Π, largest first, ties broken by their smallest atom."""
    numbered = graph.numbered if isinstance(graph, DependencyGraph) else None
    if numbered is None:
        components = [frozenset(c) for c in _components(graph)]
        return sorted(components, key=lambda c: (-len(c), min(c)))
    rank, symbols = numbered.rank, numbered.symbols
    found = _tarjan(numbered.nodes, numbered.succ.__getitem__)
    keyed = sorted((-len(c), min(rank[a] for a in c), c) for c in found)
    return [frozenset([symbols[a] for a in c]) for _size, _first, c in keyed]


def is_strongly_connected(graph: Digraph) -> bool:
    """Whether the graph is non-empty and one SCC."""
    components = _components(graph)
    return len(components) == 1


def induced(graph: Digraph, atoms: Collection[Any]) -> DependencyGraph:
    """G[atoms], the subgraph induced by ``atoms`` (those of them in the graph)."""
    if isinstance(graph, DependencyGraph):
        return graph.subgraph(atoms)
    kept = frozenset(atoms)
    order = [atom for atom in graph if atom in kept]
    return DependencyGraph(
        {a: frozenset(s for s in graph.succ[a] if s in kept) for a in order},
        {a: frozenset(p for p in graph.pred[a] if p in kept) for a in order},
    )


def _condensed(
    graph: Digraph, atoms: Collection[Any]
) -> tuple[list[frozenset[Any]], set[int], set[int]]:
    """The SCCs of G[atoms], and which of them have an arc out to / in from another."""
    sub = induced(graph, atoms)
    components = [frozenset(c) for c in _components(sub)]
    which = {atom: number for number, component in enumerate(components) for atom in component}
    leaving: set[int] = set()
    entered: set[int] = set()
    for atom, number in which.items():
        for successor in sub.succ[atom]:
            if which[successor] != number:
                leaving.add(number)
                entered.add(which[successor])
    return components, leaving, entered


def sink_components(graph: Digraph, atoms: Collection[Any]) -> list[frozenset[Symbol]]:
    """The SCCs of G[atoms] with no arc to another SCC of G[atoms], smallest atom first."""
    components, leaving, _entered = _condensed(graph, atoms)
    sinks = [c for number, c in enumerate(components) if number not in leaving]
    return sorted(sinks, key=min)


def source_and_sink_components(
    graph: Digraph, atoms: Collection[Any]
) -> tuple[list[frozenset[Symbol]], list[frozenset[Symbol]]]:
    """The SCCs of G[atoms] that no arc of G[atoms] enters, and those no arc leaves."""
    components, leaving, entered = _condensed(graph, atoms)
    sources = [c for number, c in enumerate(components) if number not in entered]
    sinks = [c for number, c in enumerate(components) if number not in leaving]
    return sorted(sources, key=min), sorted(sinks, key=min)


def is_nontrivial(graph: Digraph, component: frozenset[Symbol]) -> bool:
    """An SCC with a cycle: more than one atom, or one atom with a self-loop."""
    if len(component) > 1:
        return True
    (atom,) = component
    return bool(graph.has_edge(atom, atom))
