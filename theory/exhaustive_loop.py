"""The loop of an exhaustive run: every input decided in order, each claim stopping at
its first hit (the smallest of the scope's order), all of them at the deadline; and
what such a hit's minimality rests on (:func:`smallest_text`).

>>> from reduction_lab.theory.base import Claim
>>> claim = Claim("even", "t", "s", sample=lambda s, k: s,
...               check=lambda n: None if n % 2 == 0 else Counterexample(str(n)))
>>> tally = Tally(claim)
>>> decide_all([tally], [0, 2, 3, 5], lambda n: n, lambda n: (n,), "number", None)
>>> tally.decided, tally.smallest
(3, (3,))
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from reduction_lab.theory.base import Claim, Counterexample, Kind
from reduction_lab.theory.report import ClaimResult
from reduction_lab.theory.verdicts import Mode


@dataclass
class Tally:
    claim: Claim
    decided: int = 0
    errors: int = 0
    by_definition: int = 0
    busy: float = 0.0
    found: Counterexample | None = None
    smallest: tuple[int, ...] | None = None
    first_error: str | None = None


def decide_all(
    tallies: list[Tally],
    inputs: list[Any],
    make: Callable[[Any], object],
    size: Callable[[Any], tuple[int, ...]],
    unit: str,
    deadline: float | None,
) -> None:
    """Decide every input in order for the claims not yet settled, each claim stopping at
    its first hit (counterexample or witness), all of them at the deadline."""
    for index, item in enumerate(inputs):
        live = [t for t in tallies if t.found is None]
        if not live or (deadline is not None and time.perf_counter() >= deadline):
            return
        sample = make(item)
        for tally in live:
            began = time.perf_counter()
            try:
                outcome = tally.claim.evaluate(sample)
            except Exception as error:  # a crash is a finding: counted, the run goes on
                tally.errors += 1
                message = f"{unit} {index + 1}: {type(error).__name__}: {error}"
                tally.first_error = tally.first_error or message
                continue
            finally:
                tally.busy += time.perf_counter() - began
            tally.decided += 1
            tally.by_definition += outcome.by_definition
            if outcome.counterexample is not None:
                tally.found, tally.smallest = outcome.counterexample, size(item)


def _size_text(unit: str, smallest: tuple[int, ...]) -> str:
    if unit == "formulas":
        return f"{smallest[0]} clauses, {smallest[1]} variables"
    if unit == "problems":
        horizon, subtasks, objects, facts = smallest
        return f"horizon {horizon}, {subtasks} subtasks, {objects} objects, {facts} facts"
    rules, atoms, *domain = smallest
    return f"{rules} rules, {atoms} atoms" + (f", |D| = {domain[0]}" if domain else "")


FIRST_NAME = {"formulas": "clauses", "problems": "horizon"}


def smallest_text(result: ClaimResult) -> str | None:
    """What an exhaustive hit's minimality rests on, in one line (``None``: no hit)."""
    if result.smallest is None or result.coverage.mode is not Mode.EXHAUSTIVE:
        return None
    label = "witness" if result.kind is Kind.EXISTENTIAL else "counterexample"
    unit = result.coverage.unit
    size = _size_text(unit, result.smallest)
    if result.coverage.errors:
        return f"{result.name}: {label} with {size}; not proven smallest (earlier errors)"
    first = result.smallest[0]
    bound = FIRST_NAME.get(unit, "rules in all")
    if first == 0:
        below = f"no smaller {unit[:-1]} exists"
    elif result.proof is None:
        below = f"the scope with {bound} at most {first - 1} holds"
    else:
        below = f"nothing smaller exists: {result.proof}"
    before = (
        f"no {unit[:-1]} before it is one"
        if label == "witness"
        else f"every {unit[:-1]} before it holds"
    )
    where = f"scope {result.coverage.scope}"
    return f"{result.name}: smallest {label} in {where} ({before}): {size}; {below}"


__all__ = ["Tally", "decide_all", "smallest_text"]
