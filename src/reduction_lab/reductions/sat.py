"""The checker's incremental answer-set solver: ASSAT under a budget.

The core engine's :class:`~reduction_lab.semantics.AnswerSetSolver` (Clark's
completion plus the loop formula of every terminating loop of the unfounded atoms
of each SAT model, kept for later calls), with every SAT call made through
:func:`~reduction_lab.reductions.budget.solve_within` (deadline, call cap, Ctrl-C)
on a SAT solver that can be interrupted (glucose; CaDiCaL in python-sat cannot).
"""

from __future__ import annotations

from collections.abc import Iterable

from clingo import Symbol

from reduction_lab.dependency_graph import Digraph
from reduction_lab.ground_program import GroundProgram
from reduction_lab.reductions.budget import CHECK_SAT_BACKEND, Budget, solve_within
from reduction_lab.semantics.sat_oracle import AnswerSetSolver


class BudgetedAnswerSetSolver(AnswerSetSolver):
    """Answer sets of one ground program, one SAT call at a time under a budget."""

    def __init__(self, program: GroundProgram, graph: Digraph | None = None) -> None:
        super().__init__(program, CHECK_SAT_BACKEND, graph)
        self._budget: Budget | None = None

    def _call_sat(self, assumptions: list[int]) -> bool:
        if self._budget is None:
            return super()._call_sat(assumptions)
        self.sat_calls += 1
        return bool(solve_within(self.solver, assumptions, self._budget))

    def solve_under(
        self, budget: Budget, assumptions: Iterable[int] = ()
    ) -> frozenset[Symbol] | None:
        """An answer set consistent with the assumptions (``None`` if there is none).

        Raises :class:`~reduction_lab.reductions.budget.BudgetExhausted` when the
        budget runs out first.
        """
        self._budget = budget
        try:
            return self.solve(assumptions)
        finally:
            self._budget = None
