"""The size and bias parameters of a random program, and the named presets.

A :class:`ProgramShape` bounds every choice the construction makes (how many
constants, predicates, facts, rules and body literals; the arities; the
probabilities of negation, comparisons, variables and constraints) and names
its bias. :data:`SMALL`, :data:`POSITIVE_LOOPS` and :data:`NEGATIVE_CYCLES` are
the *structural* presets (sizes and preferences of predicates);
:data:`SUPPORT_GAP`, :data:`LOOP_GAP` and :data:`CYCLE_GAP` are the *directed* ones,
built from motifs (:mod:`reduction_lab.generators.motifs`) and drawn with a D that
leaves out a constant of a fact (``domain_bias="outside-facts"``). All six are
registered in :data:`SHAPES` under the bias they carry.

>>> resolve_shape("positive", {}) is POSITIVE_LOOPS
True
>>> resolve_shape(None, {"max_rules": 6}).max_rules
6
>>> ProgramShape(bias="cyclic")  # doctest: +ELLIPSIS
Traceback (most recent call last):
ValueError: bias must be one of uniform, positive, negative, ..., not 'cyclic'
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Literal

Bias = Literal["uniform", "positive", "negative", "support-gap", "loop-gap", "cycle-gap"]
BIASES: tuple[Bias, ...] = (
    "uniform",
    "positive",
    "negative",
    "support-gap",
    "loop-gap",
    "cycle-gap",
)
DIRECTED_BIASES: tuple[Bias, ...] = ("support-gap", "loop-gap", "cycle-gap")
"""The biases built from motifs (:mod:`reduction_lab.generators.motifs`)."""
DomainBias = Literal["uniform", "outside-facts"]
DOMAIN_BIASES: tuple[DomainBias, ...] = ("uniform", "outside-facts")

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
    domain_bias: DomainBias = "uniform"
    """How D is drawn: ``uniform`` (every constant kept with probability 1/2) or
    ``outside-facts`` (a strict subset leaving out a constant of a fact)."""

    def with_(self, **changes: object) -> ProgramShape:
        """A copy with some parameters changed."""
        return replace(self, **changes)  # type: ignore[arg-type]

    def __post_init__(self) -> None:
        if self.bias not in BIASES:
            raise ValueError(f"bias must be one of {', '.join(BIASES)}, not {self.bias!r}")
        if self.domain_bias not in DOMAIN_BIASES:
            raise ValueError(f"domain_bias must be one of {', '.join(DOMAIN_BIASES)}")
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

_DIRECTED = ProgramShape(
    min_constants=2,
    min_intensional=2,
    min_rules=1,
    min_facts=1,
    max_negative=2,
    comparison_probability=0.3,
    domain_bias="outside-facts",
)

SUPPORT_GAP = _DIRECTED.with_(bias="support-gap")
"""A rule of Π|_D whose body says ``not q`` while q is derived in Π only by an instance
with a constant outside D (the mechanism of the counterexamples to the theorem
"loop-admissible implies admissible")."""

LOOP_GAP = _DIRECTED.with_(bias="loop-gap", min_intensional=3)
"""A positive loop whose external support says ``not q``, q derived only outside D
(negation through a loop: case 4 of that theorem's proof)."""

CYCLE_GAP = _DIRECTED.with_(bias="cycle-gap", min_intensional=3)
"""An odd or an even negative cycle whose answer sets depend on a q derived only outside D
(Π|_D has other answer sets than Π: the remark "loop-admissible need not be safe")."""

SHAPES: dict[str, ProgramShape] = {
    "uniform": SMALL,
    "positive": POSITIVE_LOOPS,
    "negative": NEGATIVE_CYCLES,
    "support-gap": SUPPORT_GAP,
    "loop-gap": LOOP_GAP,
    "cycle-gap": CYCLE_GAP,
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
