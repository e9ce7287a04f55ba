"""Verdicts, witnesses and results of the reduction checks.

Every check answers ``holds``, ``fails`` or ``unknown``. A ``fails`` always
carries a :data:`Witness` that can be re-verified without this package's SAT
code: an answer set that has no extension, an answer set that covers nothing,
or two loops. ``unknown`` means a budget (time, SAT calls) ran out or the run
was interrupted; it never hides a computed answer.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from enum import StrEnum

from clingo import Symbol

from reduction_lab.ground_program import GroundRule


class Verdict(StrEnum):
    HOLDS = "holds"
    FAILS = "fails"
    UNKNOWN = "unknown"


class Property(StrEnum):
    """The properties of a reduction D that the checker decides.

    The first three are the paper's definitions read literally; the two
    ``loop-admissible-*`` variants strengthen condition 1 of loop-admissibility
    (see ``docs/definitions.md``, section "Reductions").
    """

    ADMISSIBLE = "admissible"
    SAFE = "safe"
    LOOP_ADMISSIBLE = "loop-admissible"
    LOOP_ADMISSIBLE_GUARDED = "loop-admissible-guarded"
    LOOP_ADMISSIBLE_FRESH = "loop-admissible-fresh"


PAPER_PROPERTIES: tuple[Property, ...] = (
    Property.ADMISSIBLE,
    Property.SAFE,
    Property.LOOP_ADMISSIBLE,
)


def atoms_text(atoms: Iterable[Symbol]) -> str:
    """Atoms as clingo facts on one line (``%`` comment when there are none)."""
    facts = [f"{atom}." for atom in sorted(atoms)]
    return " ".join(facts) if facts else "% (the empty set)"


def atom_list(atoms: Iterable[Symbol]) -> list[str]:
    return [str(atom) for atom in sorted(atoms)]


@dataclass(frozen=True)
class UnextendableAnswerSet:
    """An answer set I_D of Π|_D contained in no answer set of Π (admissibility fails)."""

    reduced_answer_set: frozenset[Symbol]
    kind: str = field(default="unextendable-answer-set", init=False)

    def to_json(self) -> dict[str, object]:
        return {"kind": self.kind, "reduced_answer_set": atom_list(self.reduced_answer_set)}

    def clingo_text(self) -> str:
        return f"% I_D, an answer set of Π|_D:\n{atoms_text(self.reduced_answer_set)}"


@dataclass(frozen=True)
class UncoveredAnswerSet:
    """An answer set I of Π that contains no answer set of Π|_D (safety's second condition)."""

    answer_set: frozenset[Symbol]
    kind: str = field(default="uncovered-answer-set", init=False)

    def to_json(self) -> dict[str, object]:
        return {"kind": self.kind, "answer_set": atom_list(self.answer_set)}

    def clingo_text(self) -> str:
        return f"% I, an answer set of Π|_HU(Π):\n{atoms_text(self.answer_set)}"


@dataclass(frozen=True)
class UncompletableAnswerSet:
    """An answer set I_D of Π|_D for which no interpretation I′ meets condition 1.

    ``forbidden`` is empty for the literal definition; for the stricter variants
    it is the set of atoms I′ must avoid (outside I_D).
    """

    reduced_answer_set: frozenset[Symbol]
    forbidden: frozenset[Symbol] = frozenset()
    kind: str = field(default="uncompletable-answer-set", init=False)

    def to_json(self) -> dict[str, object]:
        return {
            "kind": self.kind,
            "reduced_answer_set": atom_list(self.reduced_answer_set),
            "forbidden_in_extension": atom_list(self.forbidden),
        }

    def clingo_text(self) -> str:
        return f"% I_D, an answer set of Π|_D:\n{atoms_text(self.reduced_answer_set)}"


@dataclass(frozen=True)
class LoopConflict:
    """Loops breaking condition 2 of loop-admissibility.

    ``loop`` is a loop L of Π|_HU(Π) that is not a loop of Π|_D; ``inner_loop``
    is a loop L′ ⊆ L of Π|_D and ``supports`` is R⁻(L′, Π|_D), non-empty.
    ``reason`` says why L is not a loop of Π|_D.
    """

    loop: frozenset[Symbol]
    inner_loop: frozenset[Symbol]
    supports: tuple[GroundRule, ...]
    reason: str
    kind: str = field(default="loop-conflict", init=False)

    def to_json(self) -> dict[str, object]:
        return {
            "kind": self.kind,
            "loop": atom_list(self.loop),
            "inner_loop": atom_list(self.inner_loop),
            "inner_loop_external_supports": [str(rule) for rule in self.supports],
            "reason": self.reason,
        }

    def clingo_text(self, max_supports: int = 5) -> str:
        shown = [f"  {rule}" for rule in self.supports[:max_supports]]
        if len(self.supports) > max_supports:
            shown.append(f"  % ... and {len(self.supports) - max_supports} more")
        supports = "\n".join(shown)
        return (
            f"% L, a loop of Π|_HU(Π) that is not a loop of Π|_D ({self.reason}):\n"
            f"{atoms_text(self.loop)}\n"
            f"% L′ ⊆ L, a loop of Π|_D, and its external supports R⁻(L′, Π|_D):\n"
            f"{atoms_text(self.inner_loop)}\n{supports}"
        )


Witness = UnextendableAnswerSet | UncoveredAnswerSet | UncompletableAnswerSet | LoopConflict


@dataclass(frozen=True)
class PropertyResult:
    """The verdict on one property, its witness when it fails, and what it cost."""

    property: Property
    verdict: Verdict
    witness: Witness | None
    explanation: str
    sat_calls: int = 0
    seconds: float = 0.0

    def __post_init__(self) -> None:
        if (self.verdict == Verdict.FAILS) != (self.witness is not None):
            raise ValueError("a result has a witness exactly when it fails")

    def to_json(self) -> dict[str, object]:
        return {
            "property": str(self.property),
            "verdict": str(self.verdict),
            "witness": None if self.witness is None else self.witness.to_json(),
            "explanation": self.explanation,
        }


@dataclass(frozen=True)
class CheckReport:
    """The results of a ``check`` run on one program and domain."""

    domain: frozenset[Symbol]
    universe: frozenset[Symbol]
    results: tuple[PropertyResult, ...]
    seconds: float
    ground_rules_full: int
    ground_rules_reduced: int
    interrupted: bool = False

    @property
    def sat_calls(self) -> int:
        return sum(result.sat_calls for result in self.results)

    def result(self, prop: Property | str) -> PropertyResult:
        for result in self.results:
            if result.property == prop:
                return result
        raise KeyError(str(prop))

    @property
    def exit_code(self) -> int:
        """0 all hold, 1 some fails, 3 none fails but some is unknown."""
        verdicts = {result.verdict for result in self.results}
        if Verdict.FAILS in verdicts:
            return 1
        if Verdict.UNKNOWN in verdicts:
            return 3
        return 0

    def to_json(self) -> dict[str, object]:
        return {
            "domain": atom_list(self.domain),
            "herbrand_universe": atom_list(self.universe),
            "results": [result.to_json() for result in self.results],
            "stats": {
                "seconds": round(self.seconds, 6),
                "ground_rules_full": self.ground_rules_full,
                "ground_rules_reduced": self.ground_rules_reduced,
                "sat_calls": self.sat_calls,
            },
            "interrupted": self.interrupted,
        }
