"""The size and bias parameters of a random program, and the named presets.

A :class:`ProgramShape` bounds every choice the construction makes (how many
constants, predicates, facts, rules and body literals; the arities; the
probabilities of negation, comparisons, variables and constraints) and names
its bias. :data:`SMALL`, :data:`POSITIVE_LOOPS` and :data:`NEGATIVE_CYCLES` are
the presets the tests and ``reduction-lab verify`` use, registered in
:data:`SHAPES` under the bias they carry.

>>> resolve_shape("positive", {}) is POSITIVE_LOOPS
True
>>> resolve_shape(None, {"max_rules": 6}).max_rules
6
>>> ProgramShape(bias="cyclic")
Traceback (most recent call last):
ValueError: bias must be one of uniform, positive, negative, not 'cyclic'
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Literal

Bias = Literal["uniform", "positive", "negative"]
BIASES: tuple[Bias, ...] = ("uniform", "positive", "negative")

CONSTANT_NAMES = ("a", "b", "c", "i", "j", "k", "m", "n")
EXTENSIONAL_NAMES = ("d", "e", "f")
INTENSIONAL_NAMES = ("p", "q", "r", "s", "t", "u")
VARIABLE_NAMES = ("X", "Y", "Z", "W")
COMPARISON_OPERATORS = ("!=", "<", "=", "<=", ">", ">=")


@dataclass(frozen=True)
class ProgramShape:
    """Size parameters of a random program (all bounds inclusive).

    Predicates come in two kinds: *extensional* ones (``d``, ``e``, ``f``), which
    only facts define (like the paper's domain predicates), and *intensional*
    ones (``p``, ``q``, ...), defined by rules. With probability
    ``mixing_probability`` a fact or a rule ignores that split. The defaults keep
    ``Π|_HU(Π)`` small enough for the definition oracle (at most 20 head atoms)
    and for enumerating every loop.
    """

    min_constants: int = 1
    max_constants: int = 3
    min_extensional: int = 1
    max_extensional: int = 2
    min_intensional: int = 1
    max_intensional: int = 3
    max_arity: int = 2
    min_intensional_arity: int = 0
    min_facts: int = 0
    max_facts: int = 4
    min_rules: int = 0
    max_rules: int = 4
    max_positive: int = 2
    max_negative: int = 2
    max_comparisons: int = 1
    max_variables: int = 2
    constraint_probability: float = 0.15
    negation_probability: float = 0.4
    comparison_probability: float = 0.2
    variable_probability: float = 0.7
    mixing_probability: float = 0.1
    bias: Bias = "uniform"
    bias_probability: float = 0.7

    def with_(self, **changes: object) -> ProgramShape:
        """A copy with some parameters changed."""
        return replace(self, **changes)  # type: ignore[arg-type]

    def __post_init__(self) -> None:
        if self.bias not in BIASES:
            raise ValueError(f"bias must be one of {', '.join(BIASES)}, not {self.bias!r}")
        checks = [
            (1 <= self.min_constants <= self.max_constants <= len(CONSTANT_NAMES), "constants"),
            (
                0 <= self.min_extensional <= self.max_extensional <= len(EXTENSIONAL_NAMES),
                "extensional predicates",
            ),
            (
                1 <= self.min_intensional <= self.max_intensional <= len(INTENSIONAL_NAMES),
                "intensional predicates",
            ),
            (0 <= self.min_rules <= self.max_rules, "rules"),
            (0 <= self.min_facts <= self.max_facts, "facts"),
            (0 <= self.max_variables <= len(VARIABLE_NAMES), "variables"),
            (0 <= self.max_arity <= 2, "arity"),
        ]
        for ok, what in checks:
            if not ok:
                raise ValueError(f"ProgramShape: bad bounds for {what}")


SMALL = ProgramShape()
"""The default shape: tiny programs every oracle handles."""

POSITIVE_LOOPS = ProgramShape(
    bias="positive",
    negation_probability=0.25,
    min_rules=1,
    max_rules=5,
    min_facts=1,
    max_positive=3,
    min_intensional_arity=1,
)
"""Biased towards positive recursion, so that non-trivial loops appear."""

NEGATIVE_CYCLES = ProgramShape(
    bias="negative",
    negation_probability=0.85,
    min_rules=1,
    max_rules=5,
    min_facts=1,
    min_intensional=2,
    max_positive=1,
    max_negative=1,
    constraint_probability=0.05,
)
"""Biased towards negative cycles (many answer sets)."""

SHAPES: dict[str, ProgramShape] = {
    "uniform": SMALL,
    "positive": POSITIVE_LOOPS,
    "negative": NEGATIVE_CYCLES,
}


def resolve_shape(shape: ProgramShape | str | None, overrides: dict[str, object]) -> ProgramShape:
    """``shape`` (a :class:`ProgramShape`, a name in :data:`SHAPES`, or ``None`` for
    :data:`SMALL`) with the fields in ``overrides`` changed."""
    if shape is None:
        base = SMALL
    elif isinstance(shape, str):
        if shape not in SHAPES:
            raise ValueError(f"unknown shape {shape!r} (one of {', '.join(SHAPES)})")
        base = SHAPES[shape]
    else:
        base = shape
    return base.with_(**overrides) if overrides else base
