"""Turning a search for a witness into a :class:`PropertyResult` (shared by the checks)."""

from __future__ import annotations

import time
from collections.abc import Callable

from reduction_lab.reductions.budget import Budget, BudgetExhausted
from reduction_lab.reductions.verdicts import Property, PropertyResult, Verdict, Witness


def decide(
    prop: Property,
    budget: Budget,
    search: Callable[[], Witness | None],
    holds: str,
    fails: Callable[[Witness], str],
) -> PropertyResult:
    """Run ``search`` (a witness or ``None`` when the property holds) under the budget."""
    start = time.perf_counter()
    calls = budget.sat_calls
    try:
        witness = search()
    except BudgetExhausted as exhausted:
        verdict, explanation = Verdict.UNKNOWN, f"Undecided: {exhausted.reason}."
        witness = None
    else:
        if witness is None:
            verdict, explanation = Verdict.HOLDS, holds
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
