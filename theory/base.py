"""The shape of an executable claim: a sampler, a check and a counterexample.

A :class:`Claim` quotes the paper, draws its input from a seed
(:attr:`Claim.sample`) and decides it (:attr:`Claim.check`), returning a
:class:`Counterexample` or ``None``. A *universal* claim holds on a sample when
the check returns ``None``; an *existential* claim (the remark "a
loop-admissible reduction need not be safe") is witnessed by a sample on which
the check returns a :class:`Counterexample` — there it is the witness.

A claim records the verdict it is known to have (:attr:`Claim.expected`): the paper's
false claims (``docs/theory-findings.md``) expect a counterexample, so that a run which
misses it is a failure of the verifier, not a confirmation of the claim.

>>> claim = Claim("c", "t", "s", sample=lambda seed, k: seed, check=lambda n: None)
>>> claim.expectation
<ClaimVerdict.HOLDS: 'holds'>
>>> Claim("c", "t", "s", sample=lambda s, k: s, check=lambda n: None, kind=Kind.EXISTENTIAL,
...       expected=ClaimVerdict.HOLDS)
Traceback (most recent call last):
ValueError: claim c: an existential claim expects witnessed or not witnessed, not holds
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

from clingo import Symbol

from reduction_lab.theory.verdicts import ClaimVerdict


class Kind(StrEnum):
    """What a claim states about its inputs."""

    UNIVERSAL = "universal"  # for every input: a counterexample refutes it
    EXISTENTIAL = "existential"  # for some input: a witness proves it


DEFAULT_MAX_RULES = 4
"""The default bound on the number of (non-fact) rules of a generated program."""


def atoms_text(atoms: Iterable[Symbol]) -> str:
    """A set of atoms or constants as ``{a, b}`` (sorted)."""
    return "{" + ", ".join(str(a) for a in sorted(atoms)) + "}"


@dataclass(frozen=True)
class Counterexample:
    """An input on which a claim fails (or, for an existential claim, its witness).

    ``program`` is the program in clingo syntax; ``details`` holds the rest of
    the input and what went wrong (a domain, an answer set, a formula, ...), as
    text; ``size`` orders counterexamples (smaller is simpler).
    """

    program: str
    details: Mapping[str, str] = field(default_factory=dict)
    size: int = 0

    def to_json(self) -> dict[str, object]:
        return {"program": self.program, **dict(self.details), "size": self.size}

    def clingo_text(self) -> str:
        """The program with the details as ``%`` comments: loadable by clingo as it is."""
        lines = [f"% {key}: {value}" for key, value in self.details.items()]
        return "\n".join([*lines, self.program.rstrip()]) + "\n"


def program_size(text: str) -> int:
    """The number of rules of a program text (one rule per line as the generators write)."""
    return sum(1 for line in text.splitlines() if line.strip() and not line.startswith("%"))


@dataclass(frozen=True)
class Outcome:
    """How a run decided one sample: the counterexample the check found (``None`` if
    none), or that the sample holds by definition and was not checked."""

    counterexample: Counterexample | None = None
    by_definition: bool = False


_EXPECTABLE: dict[Kind, tuple[ClaimVerdict, ...]] = {
    Kind.UNIVERSAL: (ClaimVerdict.HOLDS, ClaimVerdict.COUNTEREXAMPLE),
    Kind.EXISTENTIAL: (ClaimVerdict.WITNESSED, ClaimVerdict.NOT_WITNESSED),
}


@dataclass(frozen=True)
class Claim:
    """One claim of the paper, made executable."""

    name: str
    title: str
    statement: str
    sample: Callable[[int, int], Any]
    """``sample(seed, max_rules)``: the input of a seed."""
    check: Callable[[Any], Counterexample | None]
    kind: Kind = Kind.UNIVERSAL
    fixed: bool = False
    """A claim about one fixed input (the example Π′): one sample is enough."""
    sizes: str = ""
    """How big the sampled inputs are (for the report)."""
    family: str = ""
    """Claims of one family draw the same samples (same sampler, same seeds), so that a
    run evaluates them together on each sample and shares the grounding work."""
    holds_by_definition: Callable[[Any], bool] | None = None
    """Recognises the samples on which a universal claim holds by definition (Property 2
    when D* = HU(Π*)): a run counts them apart and does not check them, so its report
    says how many samples were informative. ``check`` still decides them correctly."""
    expected: ClaimVerdict | None = None
    """The verdict the claim is known to have; ``None``: holds (universal) or witnessed
    (existential)."""
    smallest_rules: int | None = None
    """For a claim known to fail (an existential claim known to be witnessed): the rules,
    facts included, of its smallest counterexample (witness), as an exhaustive run proved.
    A scope with fewer rules in all contains none, so there it is expected to hold."""

    def __post_init__(self) -> None:
        try:  # a claim module may spell the kind as its text
            object.__setattr__(self, "kind", Kind(self.kind))
        except ValueError:
            kinds = " or ".join(kind.value for kind in Kind)
            raise ValueError(f"claim {self.name}: kind {self.kind!r} is not {kinds}") from None
        allowed = _EXPECTABLE[self.kind]
        if self.expected is not None and self.expected not in allowed:
            raise ValueError(
                f"claim {self.name}: an {self.kind} claim expects "
                f"{' or '.join(map(str, allowed))}, not {self.expected}"
            )

    @property
    def expectation(self) -> ClaimVerdict:
        """The verdict a correct verifier reports, given enough samples."""
        if self.expected is not None:
            return self.expected
        return ClaimVerdict.WITNESSED if self.kind is Kind.EXISTENTIAL else ClaimVerdict.HOLDS

    def expectation_within(self, max_rules: int) -> ClaimVerdict:
        """The verdict expected of an exhaustive run over programs of at most ``max_rules``
        rules in all: :attr:`expectation`, unless the smallest counterexample (witness) is
        larger, when the claim holds (is not witnessed) on every such program."""
        if self.smallest_rules is None or max_rules >= self.smallest_rules:
            return self.expectation
        if self.kind is Kind.EXISTENTIAL:
            return ClaimVerdict.NOT_WITNESSED
        return ClaimVerdict.HOLDS

    @property
    def stream(self) -> str:
        """The name the sample seeds are derived from."""
        return self.family or self.name

    def run(self, seed: int, max_rules: int = DEFAULT_MAX_RULES) -> Counterexample | None:
        """Check the sample of a seed (always by computation, by-definition or not)."""
        return self.check(self.sample(seed, max_rules))

    def evaluate(self, sample: Any) -> Outcome:
        """Decide a sample as a run does: a sample that :attr:`holds_by_definition` is
        counted as such without being checked; any other is checked."""
        if self.holds_by_definition is not None and self.holds_by_definition(sample):
            return Outcome(by_definition=True)
        return Outcome(self.check(sample))


def sample_seed(seed: int, claim: str, index: int) -> int:
    """The seed of sample ``index`` of a claim in a run with master ``seed``.

    Independent of how samples are split among workers, so that a run is
    reproducible whatever the number of workers.
    """
    digest = hashlib.blake2b(f"{seed}:{claim}:{index}".encode(), digest_size=8).digest()
    return int.from_bytes(digest, "big")


def rank(counterexample: Counterexample, index: int) -> tuple[int, int]:
    """The order in which a run keeps counterexamples: smallest first, then earliest."""
    return (counterexample.size, index)


def choose_shape(seed: int, names: tuple[str, ...]) -> str:
    """A shape name for a seed (round robin over the biases)."""
    return names[seed % len(names)]


Sampler = Callable[[int, int], Any]
Check = Callable[[Any], Counterexample | None]
__all__ = [
    "DEFAULT_MAX_RULES",
    "Check",
    "Claim",
    "ClaimVerdict",
    "Counterexample",
    "Kind",
    "Outcome",
    "Sampler",
    "atoms_text",
    "choose_shape",
    "program_size",
    "rank",
    "sample_seed",
]
