"""What a run of a claim decided, and what it covered.

A verdict never says more than was computed. :class:`Coverage` records how the inputs
were chosen (:class:`Mode`: seeded random samples, every input of an exhaustive scope,
or one fixed input), how many were decided, how many hold by definition, how many a
budget left undecided, and the hit rate (counterexamples, or witnesses of an existential
claim, per decided input) with its 95% Wilson interval. :class:`ClaimVerdict` is the
verdict itself; :func:`verdict_text` renders both together, so a random run reads
``holds on 200 random samples (seed 0)``, never a bare ``holds``.

>>> coverage = Coverage(Mode.RANDOM, planned=200, decided=200, seed=3)
>>> verdict_text(ClaimVerdict.HOLDS, coverage)
'holds on 200 random samples (seed 3)'
>>> exhaustive = Coverage(Mode.EXHAUSTIVE, planned=40, decided=40, scope="tiny", programs=12)
>>> verdict_text(ClaimVerdict.HOLDS, exhaustive)
'holds (exhaustive, scope tiny: 12 programs / 40 pairs)'
>>> first = Coverage(Mode.EXHAUSTIVE, planned=40, decided=9, scope="tiny", programs=12, hits=1)
>>> verdict_text(ClaimVerdict.COUNTEREXAMPLE, first)
'counterexample, smallest in scope tiny (pair 9 of 40; every pair before it holds)'
>>> cut = Coverage(Mode.RANDOM, planned=200, decided=57, seed=0)
>>> verdict_text(ClaimVerdict.UNKNOWN, cut)
'unknown: time limit reached after 57 of 200 random samples (seed 0)'
>>> rate = Coverage(Mode.RANDOM, planned=1000, decided=1000, seed=0, hits=14).hit_rate
>>> (rate.hits, rate.trials, round(rate.low, 4), round(rate.high, 4))
(14, 1000, 0.0084, 0.0234)
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from typing import Literal

from reduction_lab.statistics import Z_95, HitRate, wilson


class ClaimVerdict(StrEnum):
    """The verdict of a claim on a run (the values are ``verify``'s JSON ``verdict``)."""

    HOLDS = "holds"
    """A universal claim: no decided input is a counterexample (see the coverage)."""
    COUNTEREXAMPLE = "counterexample"
    """A universal claim: some input is a counterexample (the smallest one is kept)."""
    WITNESSED = "witnessed"
    """An existential claim: some input is a witness."""
    NOT_WITNESSED = "not witnessed"
    """An existential claim: no decided input is a witness (see the coverage)."""
    UNKNOWN = "unknown"
    """Not decided: a budget cut the run, or samples raised errors, before any
    counterexample (witness) was found and before every input was decided."""

    @property
    def decisive(self) -> bool:
        """Found something: one input settles it, whatever was left undecided."""
        return self in (ClaimVerdict.COUNTEREXAMPLE, ClaimVerdict.WITNESSED)


class Mode(StrEnum):
    """How a run chose the inputs of a claim."""

    RANDOM = "random"
    """Seeded random samples (``--samples N --seed S``)."""
    EXHAUSTIVE = "exhaustive"
    """Every input of a named scope (up to isomorphism)."""
    FIXED = "fixed"
    """The one input the claim is about (the example Π′)."""


Unit = Literal["pairs", "programs", "formulas", "problems"]
"""What an exhaustive run enumerates: the (Π, D) pairs of a scope, its programs, its CNF
formulas or its planning problems."""


@dataclass(frozen=True)
class Coverage:
    """What a run computed for one claim.

    ``planned`` inputs were to be decided and ``decided`` were (fewer when a budget cut
    the run: ``left`` says how many); ``by_definition`` of the decided ones hold by
    definition (counted, not checked); ``errors`` raised an exception (not decided).
    A random run names its ``seed``; an exhaustive run its ``scope`` and the number of
    ``programs``, and ``planned`` counts its inputs, the (Π, D) pairs or (``unit =
    "programs"``, for a claim about a program alone) the programs. An exhaustive run
    stops at its first hit, so there ``decided`` (plus ``errors``) is the hit's place in
    the scope's order.
    """

    mode: Mode
    planned: int
    decided: int
    seed: int | None = None
    scope: str | None = None
    programs: int | None = None
    by_definition: int = 0
    hits: int = 0
    errors: int = 0
    unit: Unit = "pairs"

    def __post_init__(self) -> None:
        if not 0 <= self.decided + self.errors <= self.planned:
            raise ValueError(
                f"decided ({self.decided}) and errors ({self.errors}) exceed planned "
                f"({self.planned})"
            )

    @property
    def left(self) -> int:
        """Inputs a budget left undecided (neither decided nor raising)."""
        return self.planned - self.decided - self.errors

    @property
    def complete(self) -> bool:
        """Every planned input was decided."""
        return self.decided == self.planned

    @property
    def hit_rate(self) -> HitRate:
        return wilson(self.hits, self.decided)

    def text(self) -> str:
        """What was covered, as a phrase: ``200 random samples (seed 0)``."""
        if self.mode is Mode.FIXED:
            return "one fixed input"
        if self.mode is Mode.EXHAUSTIVE:
            if self.unit != "pairs":
                return f"exhaustive, scope {self.scope}: {self.planned} {self.unit}"
            programs = "" if self.programs is None else f"{self.programs} programs / "
            return f"exhaustive, scope {self.scope}: {programs}{self.planned} pairs"
        return f"{self.planned} random samples (seed {self.seed})"

    def to_json(self) -> dict[str, object]:
        data: dict[str, object] = {"mode": str(self.mode)}
        if self.mode is Mode.EXHAUSTIVE:
            pairs = self.planned if self.unit == "pairs" else None
            data |= {"scope": self.scope, "programs": self.programs, "pairs": pairs}
        elif self.mode is Mode.RANDOM:
            data |= {"samples": self.planned, "seed": self.seed}
        data |= {
            "decided": self.decided,
            "left": self.left,
            "errors": self.errors,
            "holds_by_definition": self.by_definition,
            "hit_rate": self.hit_rate.to_json(),
        }
        return data


def decide(hits: int, coverage: Coverage, existential: bool) -> ClaimVerdict:
    """The verdict a run supports: a hit decides it; no hit decides it only when every
    planned input was decided (a budget cut or an error leaves it unknown)."""
    if hits:
        return ClaimVerdict.WITNESSED if existential else ClaimVerdict.COUNTEREXAMPLE
    if not coverage.complete:
        return ClaimVerdict.UNKNOWN
    return ClaimVerdict.NOT_WITNESSED if existential else ClaimVerdict.HOLDS


def verdict_text(verdict: ClaimVerdict, coverage: Coverage) -> str:
    """The verdict with what it covers (``verify``'s table)."""
    if verdict is ClaimVerdict.UNKNOWN:
        why = "time limit reached" if coverage.left else "samples raised errors"
        done = coverage.decided
        if coverage.mode is Mode.RANDOM:
            return f"unknown: {why} after {done} of {coverage.text()}"
        return f"unknown: {why} after {done} of {coverage.planned} ({coverage.text()})"
    if verdict.decisive and coverage.mode is Mode.EXHAUSTIVE:
        return _first_hit(verdict, coverage)
    if verdict is ClaimVerdict.COUNTEREXAMPLE:
        return f"counterexample ({coverage.hits} of {coverage.decided} failing)"
    if verdict is ClaimVerdict.WITNESSED:
        return f"witnessed ({coverage.hits} of {coverage.decided})"
    word = "holds" if verdict is ClaimVerdict.HOLDS else "no witness"
    if coverage.mode is Mode.RANDOM:
        return f"{word} on {coverage.text()}"
    return f"{word} ({coverage.text()})"


def _first_hit(verdict: ClaimVerdict, coverage: Coverage) -> str:
    """An exhaustive run's hit: the first in the scope's order (fewest rules, then atoms,
    then |D|), hence a smallest one, unless an earlier input raised an error."""
    unit = coverage.unit[:-1]
    place = f"{unit} {coverage.decided + coverage.errors} of {coverage.planned}"
    word = "counterexample" if verdict is ClaimVerdict.COUNTEREXAMPLE else "witness"
    if coverage.errors:
        return (
            f"{word} at {place} of scope {coverage.scope}; {coverage.errors} earlier "
            f"{coverage.unit} raised errors, so it is not proven smallest"
        )
    if verdict is ClaimVerdict.WITNESSED:
        return f"witnessed, smallest in scope {coverage.scope} ({place}; none before it is one)"
    return (
        f"counterexample, smallest in scope {coverage.scope} ({place}; every {unit} before "
        "it holds)"
    )


def expectation_text(verdict: ClaimVerdict) -> str:
    """What a recorded expectation says (for ``verify``'s messages)."""
    return {
        ClaimVerdict.HOLDS: "holds",
        ClaimVerdict.COUNTEREXAMPLE: "a counterexample",
        ClaimVerdict.WITNESSED: "a witness",
        ClaimVerdict.NOT_WITNESSED: "no witness",
        ClaimVerdict.UNKNOWN: "unknown",
    }[verdict]


__all__ = [
    "Z_95",
    "ClaimVerdict",
    "Coverage",
    "HitRate",
    "Mode",
    "Unit",
    "decide",
    "expectation_text",
    "verdict_text",
    "wilson",
]
