"""Limits on the size of grounding: the default bound on a ground program, and an
observer that stops clingo's own grounding (``Control.ground``) once it has made more
ground statements than allowed.

clingo's grounding of a recursion through function terms or arithmetic
(``p(f(X)) :- p(X).``) never ends; no estimate made before grounding bounds it. Both
grounding in ``clingo`` mode (:mod:`reduction_lab.grounding`) and the least fixpoint
behind the reached universe (:mod:`reduction_lab.universe`) register this observer.
"""

from __future__ import annotations

from collections.abc import Sequence

import clingo

DEFAULT_MAX_GROUND_RULES = 1_000_000
"""Default limit on the size of a ground program (raise with ``--max-ground-rules``)."""

STATEMENTS_PER_RULE = 4
"""How many ground statements clingo makes, at most, for one rule instance of Π|_D or one
choice element (the rule itself and the engine's records of it, ``__rl_i``, ``__rl_r``,
``__rl_e``): the hard limit of clingo mode is this many per ``max_rules``, plus D."""


class StatementLimitPassed(Exception):
    """Raised out of ``Control.ground`` by :class:`StatementLimit` (clingo re-raises an
    observer's exception by its type, with the exception as the only argument)."""


class StatementLimit(clingo.Observer):
    """A clingo observer that stops grounding once it has made more than ``limit``
    statements (raised out of ``Control.ground``, so memory stays bounded)."""

    def __init__(self, limit: int) -> None:
        self.limit, self.statements = limit, 0

    def _count(self) -> None:
        self.statements += 1
        if self.statements > self.limit:
            raise StatementLimitPassed(self.limit)

    def rule(self, choice: bool, head: Sequence[int], body: Sequence[int]) -> None:
        self._count()

    def weight_rule(
        self,
        choice: bool,
        head: Sequence[int],
        lower_bound: int,
        body: Sequence[tuple[int, int]],
    ) -> None:
        self._count()
