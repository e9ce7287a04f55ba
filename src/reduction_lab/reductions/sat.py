"""The checker's incremental answer-set solver: ASSAT under a budget.

The same method as the core engine's
:class:`~reduction_lab.semantics.AnswerSetSolver` (Clark's completion from
:class:`~reduction_lab.formulas.Encoding`, plus the loop formula of every
terminating loop of the unfounded atoms of each SAT model, kept for later
calls), with three differences the checker needs: every SAT call goes through
:func:`~reduction_lab.reductions.budget.solve_within` (deadline, call cap,
Ctrl-C), the dependency graph is passed in (an instance computes it once), and
the completion's clauses go to the SAT solver directly (the engine's
``Encoding.completion()`` wraps them in a ``CNF``, whose construction copies
every clause; on 2·10⁴ rules that was 40% of a check).
"""

from __future__ import annotations

from collections.abc import Iterable

import networkx as nx
from clingo import Symbol
from pysat.solvers import Solver

from reduction_lab.dependency_graph import dependency_graph
from reduction_lab.formulas import Clause, Encoding
from reduction_lab.ground_program import GroundProgram
from reduction_lab.reductions.budget import CHECK_SAT_BACKEND, Budget, solve_within
from reduction_lab.semantics.reduct import least_model, reduct


def terminating_loops(graph: nx.DiGraph, atoms: Iterable[Symbol]) -> list[frozenset[Symbol]]:
    """The SCCs of G[atoms] with no arc to another SCC of G[atoms] (each one a loop)."""
    condensation = nx.condensation(graph.subgraph(atoms))
    groups: dict[int, set[Symbol]] = {}
    for atom, component in condensation.graph["mapping"].items():
        groups.setdefault(component, set()).add(atom)
    return [frozenset(groups[c]) for c in condensation.nodes if condensation.out_degree(c) == 0]


def completion_clauses(encoding: Encoding) -> list[Clause]:
    """Clark's completion as a list of clauses (the same clauses as ``Encoding.completion()``)."""
    clauses = list(encoding.body_definitions)
    for rule in encoding.program.rules:
        clauses += encoding.rule_clauses(rule)
    clauses += encoding.support_clauses()
    return clauses


class BudgetedAnswerSetSolver:
    """Answer sets of one ground program, one SAT call at a time under a budget."""

    def __init__(self, program: GroundProgram, graph: nx.DiGraph | None = None) -> None:
        self.program = program
        self.graph = dependency_graph(program) if graph is None else graph
        self.encoding = Encoding(program)
        self.solver = Solver(
            name=CHECK_SAT_BACKEND, bootstrap_with=completion_clauses(self.encoding)
        )
        self.loop_formulas_added = 0

    def close(self) -> None:
        self.solver.delete()

    def __enter__(self) -> BudgetedAnswerSetSolver:
        return self

    def __exit__(self, *_exc: object) -> None:
        self.close()

    def has_atom(self, atom: Symbol) -> bool:
        return atom in self.encoding.atom_ids

    def literal(self, atom: Symbol, value: bool = True) -> int:
        """The SAT literal saying ``atom`` is true (or false)."""
        variable = self.encoding.atom(atom)
        return variable if value else -variable

    def prefer(self, atoms: Iterable[Symbol], value: bool) -> None:
        """Make the SAT solver try ``value`` first for these atoms (a heuristic only)."""
        self.solver.set_phases([self.literal(a, value) for a in atoms if self.has_atom(a)])

    def add_clause(self, clause: Clause) -> None:
        self.solver.add_clause(clause)

    def solve_under(
        self, budget: Budget, assumptions: Iterable[int] = ()
    ) -> frozenset[Symbol] | None:
        """An answer set consistent with the assumptions (``None`` if there is none).

        Raises :class:`~reduction_lab.reductions.budget.BudgetExhausted` when the
        budget runs out first.
        """
        assumptions = list(assumptions)
        while True:
            if not solve_within(self.solver, assumptions, budget):
                return None
            candidate = self.encoding.interpretation(self.solver.get_model())
            founded = least_model(reduct(self.program, candidate))
            if founded == candidate:
                return candidate
            for loop in terminating_loops(self.graph, candidate - founded):
                self.solver.add_clause(self.encoding.loop_formula_clause(loop))
                self.loop_formulas_added += 1
