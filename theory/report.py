"""The result of a claim on a run, and whether the run found what the claim is known to have.

A :class:`ClaimResult` joins the claim's :class:`~reduction_lab.theory.verdicts.Coverage`
(what was computed), the smallest counterexample (or witness) found and the verdict the
claim records (:attr:`~reduction_lab.theory.base.Claim.expectation`). :func:`exit_status`
is ``verify``'s exit code: :data:`EXIT_AS_EXPECTED` when every verdict is the recorded
one, :data:`EXIT_UNEXPECTED` when one is not (a random run that misses the known
counterexample of a false claim included) or a sample raised an error, and
:data:`EXIT_UNKNOWN` when nothing contradicts the records but a budget left a claim
undecided.

>>> from reduction_lab.theory.base import Kind
>>> from reduction_lab.theory.verdicts import ClaimVerdict, Coverage, Mode
>>> missed = ClaimResult("c", "t", Kind.UNIVERSAL, Coverage(Mode.RANDOM, 200, 200, seed=3),
...                      None, 1.0, expected=ClaimVerdict.COUNTEREXAMPLE)
>>> missed.verdict, missed.as_expected, exit_status([missed])
(<ClaimVerdict.HOLDS: 'holds'>, False, 1)
>>> print(missed.problem())
c: expected a counterexample, but none was found in 200 random samples (seed 3): \
the sampler missed it (hit rate 0/200, 95% interval [0, 0.0188]); this is a failure \
of the verifier, not evidence for the claim
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from reduction_lab.theory.base import Counterexample, Kind
from reduction_lab.theory.verdicts import (
    ClaimVerdict,
    Coverage,
    Mode,
    decide,
    expectation_text,
    verdict_text,
)

EXIT_AS_EXPECTED = 0
EXIT_UNEXPECTED = 1
EXIT_UNKNOWN = 3
"""``verify``'s exit codes (2 is bad usage, as for every command)."""


@dataclass(frozen=True)
class ClaimResult:
    """The outcome of a claim on a run."""

    name: str
    title: str
    kind: Kind
    coverage: Coverage
    counterexample: Counterexample | None
    seconds: float
    expected: ClaimVerdict = ClaimVerdict.HOLDS
    first_error: str | None = None
    sizes: str = ""
    smallest: tuple[int, ...] | None = None
    """An exhaustive run's hit: its (rules, atoms, |D|), or (rules, atoms) for a claim
    about a program alone."""
    proof: str | None = None
    """An exhaustive run's hit: the command whose exhaustive run of the scope with one
    rule fewer shows that nothing smaller exists (``None``: no smaller program exists,
    or the scope cannot be named on the command line)."""

    @property
    def verdict(self) -> ClaimVerdict:
        return decide(self.coverage.hits, self.coverage, self.kind is Kind.EXISTENTIAL)

    @property
    def verdict_text(self) -> str:
        return verdict_text(self.verdict, self.coverage)

    @property
    def as_expected(self) -> bool:
        """The verdict is the recorded one (an unknown verdict is not)."""
        return self.verdict == self.expected

    @property
    def samples(self) -> int:
        """Inputs evaluated (decided or raising): the planned ones unless a budget cut."""
        return self.coverage.decided + self.coverage.errors

    @property
    def failures(self) -> int:
        """Inputs that are counterexamples (witnesses, for an existential claim)."""
        return self.coverage.hits

    @property
    def errors(self) -> int:
        return self.coverage.errors

    @property
    def by_definition(self) -> int:
        """Of the samples, those that hold by definition and were not checked."""
        return self.coverage.by_definition

    def problem(self) -> str | None:
        """Why this result makes ``verify`` fail or stay undecided, in one line (``None``:
        the verdict is the recorded one)."""
        if self.errors:
            return f"{self.name}: {self.errors} input(s) raised an error; first: {self.first_error}"
        if self.as_expected:
            return None
        verdict, expected = self.verdict, expectation_text(self.expected)
        if verdict is ClaimVerdict.UNKNOWN:
            return f"{self.name}: {self.verdict_text} (expected {expected})"
        if verdict in (ClaimVerdict.HOLDS, ClaimVerdict.NOT_WITNESSED):
            rate = self.coverage.hit_rate
            if self.coverage.mode is Mode.EXHAUSTIVE:
                return (
                    f"{self.name}: expected {expected}, but there is none in "
                    f"{self.coverage.text()}: the smallest one lies outside this scope "
                    "(what a proof of minimality shows, run on the scope just below it), "
                    "or the claim's record is wrong"
                )
            return (
                f"{self.name}: expected {expected}, but none was found in "
                f"{self.coverage.text()}: the sampler missed it (hit rate 0/{rate.trials}, "
                f"95% interval [0, {rate.high:.3g}]); this is a failure of the verifier, "
                "not evidence for the claim"
            )
        return (
            f"{self.name}: expected {expected}, but found {expectation_text(verdict)}: "
            "a new finding or a bug (see the counterexample)"
        )

    def to_json(self) -> dict[str, object]:
        # The first eleven fields are verify's original ones, kept with their meaning;
        # "verdict" may now also be "unknown" (a budget cut or errors).
        return {
            "name": self.name,
            "kind": self.kind,
            "samples": self.samples,
            "holds_by_definition": self.by_definition,
            "verdict": str(self.verdict),
            "failing_samples": self.failures,
            "counterexample": None
            if self.counterexample is None
            else self.counterexample.to_json(),
            "errors": self.errors,
            "first_error": self.first_error,
            "seconds": round(self.seconds, 3),
            "verdict_text": self.verdict_text,
            "expected": str(self.expected),
            "as_expected": self.as_expected and not self.errors,
            "coverage": self.coverage.to_json(),
        } | self._exhaustive_json()

    def _exhaustive_json(self) -> dict[str, object]:
        if self.coverage.mode is not Mode.EXHAUSTIVE:
            return {}
        keys = ("rules", "atoms", "domain")
        smallest = None if self.smallest is None else dict(zip(keys, self.smallest, strict=False))
        return {"smallest": smallest, "proof": self.proof}


def exit_status(results: Iterable[ClaimResult]) -> int:
    """``verify``'s exit code for a run (see the module docstring)."""
    results = list(results)
    if any(
        r.errors or (not r.as_expected and r.verdict is not ClaimVerdict.UNKNOWN) for r in results
    ):
        return EXIT_UNEXPECTED
    if any(r.verdict is ClaimVerdict.UNKNOWN for r in results):
        return EXIT_UNKNOWN
    return EXIT_AS_EXPECTED


__all__ = ["EXIT_AS_EXPECTED", "EXIT_UNEXPECTED", "EXIT_UNKNOWN", "ClaimResult", "exit_status"]
