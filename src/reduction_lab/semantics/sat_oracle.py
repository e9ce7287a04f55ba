"""Answer sets by SAT: Clark's completion plus loop formulas, as in ASSAT.

Lin and Zhao (2004), the paper's Theorem 1: a model of the completion is an
answer set iff it satisfies the loop formulas of all loops. The solver starts
from the completion, and whenever the SAT model M is not an answer set it adds
the loop formula of every *terminating loop* of the unfounded atoms
M \\ LM(Π^M) (an SCC of G_Π restricted to those atoms with no arc to another
such SCC); M violates each of them, so the loop is excluded and the next model
differs. Loop formulas hold in every answer set, so they stay for later calls:
the solver is incremental, and callers (the reduction checker) may add their
own clauses and assumptions.

>>> from reduction_lab.syntax import parse_program
>>> from reduction_lab.grounding import ground
>>> solver = AnswerSetSolver(ground(parse_program("p :- q. q :- p. r :- not s. s :- not r.")))
>>> sorted(sorted(map(str, s)) for s in solver.answer_sets())
[['r'], ['s']]
>>> solver.loop_formulas_added <= 1  # at most the loop {p, q}, when SAT proposes it
True
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import Self

from clingo import Symbol
from pysat.solvers import Solver

from reduction_lab.dependency_graph import Digraph, dependency_graph, sink_components
from reduction_lab.formulas import Clause, Encoding
from reduction_lab.ground_program import GroundProgram
from reduction_lab.semantics.reduct import IndexedProgram

SAT_BACKEND = "cadical153"


def terminating_loops(graph: Digraph, atoms: Iterable[Symbol]) -> list[frozenset[Symbol]]:
    """The SCCs of G[atoms] with no arc to another SCC of G[atoms] (each one a loop)."""
    return sink_components(graph, frozenset(atoms))


class AnswerSetSolver:
    """An incremental SAT-based answer-set solver for one ground program.

    ``graph`` may pass in G_Π when the caller has it already. Subclasses change how
    one SAT call is made (the reduction checker adds deadlines) by overriding
    :meth:`_call_sat`.
    """

    def __init__(
        self, program: GroundProgram, backend: str = SAT_BACKEND, graph: Digraph | None = None
    ) -> None:
        self.program = program
        self.encoding = Encoding(program)
        self.graph: Digraph = dependency_graph(program) if graph is None else graph
        self.solver = Solver(name=backend, bootstrap_with=self.encoding.completion_clauses())
        self.loop_formulas_added = 0
        self.sat_calls = 0
        self.indexed = IndexedProgram(program)
        """Π numbered once, for the least model of the reduct of each SAT model."""

    def close(self) -> None:
        self.solver.delete()

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *_exc: object) -> None:
        self.close()

    def add_clause(self, clause: Clause) -> None:
        self.solver.add_clause(clause)

    def has_atom(self, atom: Symbol) -> bool:
        return atom in self.encoding.atom_ids

    def literal(self, atom: Symbol, value: bool = True) -> int:
        """The SAT literal saying ``atom`` is true (or false)."""
        variable = self.encoding.atom(atom)
        return variable if value else -variable

    def prefer(self, atoms: Iterable[Symbol], value: bool) -> None:
        """Make the SAT solver try ``value`` first for these atoms (a heuristic only)."""
        self.solver.set_phases([self.literal(a, value) for a in atoms if self.has_atom(a)])

    def _call_sat(self, assumptions: list[int]) -> bool:
        self.sat_calls += 1
        return bool(self.solver.solve(assumptions=assumptions))

    def solve(self, assumptions: Iterable[int] = ()) -> frozenset[Symbol] | None:
        """An answer set consistent with the assumptions, or ``None`` if there is none."""
        assumptions = list(assumptions)
        while True:
            if not self._call_sat(assumptions):
                return None
            candidate = self.encoding.interpretation(self.solver.get_model())
            founded = self.indexed.founded(candidate)
            if founded == candidate:
                return candidate
            for loop in terminating_loops(self.graph, candidate - founded):
                self.solver.add_clause(self.encoding.loop_formula_clause(loop))
                self.loop_formulas_added += 1

    def answer_sets(self, limit: int | None = None) -> Iterator[frozenset[Symbol]]:
        """Enumerate answer sets by blocking each one found (destructive: adds blocking clauses)."""
        found = 0
        while limit is None or found < limit:
            answer = self.solve()
            if answer is None:
                return
            found += 1
            yield answer
            block = [
                -self.encoding.atom(a) if a in answer else self.encoding.atom(a)
                for a in self.program.atoms
            ]
            if not block:
                return
            self.solver.add_clause(block)


def sat_answer_sets(
    program: GroundProgram, limit: int | None = None
) -> Iterator[frozenset[Symbol]]:
    """Every answer set (at most ``limit``) by completion and loop formulas."""
    with AnswerSetSolver(program) as solver:
        yield from solver.answer_sets(limit)
