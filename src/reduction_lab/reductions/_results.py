"""Turning a search for a witness into a :class:`PropertyResult` (shared by the checks)."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from reduction_lab.reductions.budget import Budget, BudgetExhausted
from reduction_lab.reductions.verdicts import Property, PropertyResult, Verdict, Witness

VACUOUS = "Π|_D has no answer set, so this holds vacuously."


@dataclass
class SearchProgress:
    """What a CEGAR loop has seen so far (the candidates it proposed)."""

    candidates: int = 0

    def holds_explanation(self, holds: str) -> Callable[[], str]:
        return lambda: VACUOUS if self.candidates == 0 else holds


def decide(
    prop: Property,
    budget: Budget,
    search: Callable[[], Witness | None],
    holds: str | Callable[[], str],
    fails: Callable[[Witness], str],
) -> PropertyResult:
    """Run ``search`` (a witness or ``None`` when the property holds) under the budget.

    ``holds`` is the explanation when it holds (a callable is asked after the search).
    """
    start = time.perf_counter()
    calls = budget.sat_calls
    try:
        witness = search()
    except BudgetExhausted as exhausted:
        verdict, explanation = Verdict.UNKNOWN, f"Undecided: {exhausted.reason}."
        witness = None
    else:
        if witness is None:
            verdict = Verdict.HOLDS
            explanation = holds if isinstance(holds, str) else holds()
        else:
            verdict, explanation = Verdict.FAILS, fails(witness)
    return PropertyResult(
        prop,
        verdict,
        witness,
        explanation,
        sat_calls=budget.sat_calls - calls,
        seconds=time.perf_counter() - start,
    )
