"""Random normal programs with variables, safe by construction.

A generated program has a few predicates of arity 0 to ``max_arity``, a few
constants (``a``, ``b``, ...), facts, normal rules and integrity constraints
with default negation and built-in comparisons. Every variable of a rule occurs
in a positive body atom, so every program is *safe* in the paper's sense
(Section "Answer Set Programming with Variables") and clingo accepts it.

Three biases are available (``ProgramShape.bias``):

``uniform``
    every predicate is equally likely everywhere;
``positive``
    heads re-use predicates of positive bodies (``p(X) :- p(Y), e(X,Y).``),
    so that G_Π has non-trivial strongly connected components (loops);
``negative``
    negative literals name the heads of other rules and heads the negated
    predicates of earlier rules (``p(X) :- d(X), not q(X). q(X) :- d(X), not p(X).``),
    which yields even negative cycles and so many answer sets.

The same construction serves two callers: :func:`random_program` (a plain
function of a seed, for the CLI and benchmarks) and the hypothesis strategies
:func:`programs`, :func:`program_texts` and :func:`program_specs` (for tests).
Every choice shrinks to its simplest value (fewer rules, fewer literals, arity
0, the first constant, no negation), so hypothesis reduces a failing program to
a few short rules.

>>> spec = random_spec(3)
>>> spec == random_spec(3)
True
>>> from reduction_lab.syntax import parse_program
>>> parse_program(spec.text()).rules == spec.program().rules
True
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Literal

from hypothesis import strategies as st

from reduction_lab.generators.choices import Chooser, DrawChooser, RandomChooser
from reduction_lab.syntax import Program, parse_program

Bias = Literal["uniform", "positive", "negative"]
BIASES: tuple[Bias, ...] = ("uniform", "positive", "negative")

CONSTANT_NAMES = ("a", "b", "c", "i", "j", "k", "m", "n")
EXTENSIONAL_NAMES = ("d", "e", "f")
INTENSIONAL_NAMES = ("p", "q", "r", "s", "t", "u")
VARIABLE_NAMES = ("X", "Y", "Z", "W")
COMPARISON_OPERATORS = ("!=", "<", "=", "<=", ">", ">=")


# --- the generated program as a small immutable value ------------------------------------


@dataclass(frozen=True)
class Atom:
    """``predicate(arguments)``; arguments are constants (lower case) or variables."""

    predicate: str
    arguments: tuple[str, ...] = ()

    def __str__(self) -> str:
        if not self.arguments:
            return self.predicate
        return f"{self.predicate}({','.join(self.arguments)})"

    @property
    def variables(self) -> tuple[str, ...]:
        return tuple(a for a in self.arguments if a[:1].isupper())


@dataclass(frozen=True)
class Comparison:
    """A built-in comparison ``left op right``."""

    left: str
    operator: str
    right: str

    def __str__(self) -> str:
        return f"{self.left} {self.operator} {self.right}"


@dataclass(frozen=True)
class Rule:
    """``head :- positive, not negative, comparisons.`` (``head`` None: a constraint)."""

    head: Atom | None
    positive: tuple[Atom, ...] = ()
    negative: tuple[Atom, ...] = ()
    comparisons: tuple[Comparison, ...] = ()

    def __str__(self) -> str:
        body = [str(a) for a in self.positive]
        body += [f"not {a}" for a in self.negative]
        body += [str(c) for c in self.comparisons]
        head = "" if self.head is None else str(self.head)
        if not body:
            return f"{head}." if head else ":- #true."
        return f"{head} :- {', '.join(body)}." if head else f":- {', '.join(body)}."

    def __repr__(self) -> str:
        return f"Rule<{self}>"

    @property
    def is_fact(self) -> bool:
        return self.head is not None and not (self.positive or self.negative or self.comparisons)

    @property
    def variables(self) -> frozenset[str]:
        atoms = [*self.positive, *self.negative, *([self.head] if self.head else [])]
        names = {v for atom in atoms for v in atom.variables}
        names |= {t for c in self.comparisons for t in (c.left, c.right) if t[:1].isupper()}
        return frozenset(names)

    def is_safe(self) -> bool:
        """Every variable occurs in ``body⁺`` (the paper's safety)."""
        bound = {v for atom in self.positive for v in atom.variables}
        return self.variables <= bound


@dataclass(frozen=True)
class ProgramSpec:
    """A generated program: its rules, printable in clingo syntax."""

    rules: tuple[Rule, ...]

    def text(self) -> str:
        return "\n".join(str(rule) for rule in self.rules) + ("\n" if self.rules else "")

    def __str__(self) -> str:
        return self.text()

    def __repr__(self) -> str:
        return f"ProgramSpec<{' '.join(str(rule) for rule in self.rules)}>"

    def program(self, name: str = "<generated>") -> Program:
        """The program, parsed by the engine."""
        return parse_program(self.text(), name)

    @cached_property
    def predicates(self) -> frozenset[tuple[str, int]]:
        atoms = [
            a for r in self.rules for a in (*r.positive, *r.negative, *[r.head] * bool(r.head))
        ]
        return frozenset((a.predicate, len(a.arguments)) for a in atoms if a is not None)


# --- the shape parameters -----------------------------------------------------------------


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


# --- the construction, written once against a Chooser --------------------------------------


@dataclass
class _Context:
    chooser: Chooser
    shape: ProgramShape
    constants: tuple[str, ...]
    extensional: tuple[str, ...]
    intensional: tuple[str, ...]
    arities: dict[str, int]
    heads: list[str] = field(default_factory=list)
    negated: list[str] = field(default_factory=list)

    @property
    def all_predicates(self) -> tuple[str, ...]:
        return (*self.extensional, *self.intensional)

    def pick(self, kind: tuple[str, ...], preferred: list[str]) -> str:
        """A predicate of ``kind`` (or of any kind, rarely); ``preferred`` ones under a bias."""
        chooser = self.chooser
        preferred = [p for p in dict.fromkeys(preferred) if p in self.arities]
        if self.shape.bias != "uniform" and preferred and chooser.flag(self.shape.bias_probability):
            return chooser.choice(preferred)
        if not kind or chooser.flag(self.shape.mixing_probability):
            return chooser.choice(self.all_predicates)
        return chooser.choice(kind)

    def term(self, variables: tuple[str, ...]) -> str:
        if variables and self.chooser.flag(self.shape.variable_probability):
            return self.chooser.choice(variables)
        return self.chooser.choice(self.constants)

    def atom(self, predicate: str, variables: tuple[str, ...]) -> Atom:
        arguments = tuple(self.term(variables) for _ in range(self.arities[predicate]))
        return Atom(predicate, arguments)


def _fact(context: _Context) -> Rule:
    return Rule(context.atom(context.pick(context.extensional, []), ()))


def _rule(context: _Context) -> Rule:
    chooser, shape = context.chooser, context.shape
    variable_pool = VARIABLE_NAMES[: chooser.integer(0, shape.max_variables)]
    positive: list[Atom] = []
    for index in range(chooser.integer(1 if variable_pool else 0, shape.max_positive)):
        # The first positive atom binds variables, like the paper's domain predicates.
        if index == 0:
            predicate = context.pick(context.extensional, [])
        else:
            if shape.bias == "positive":
                predicate = context.pick(context.intensional, context.heads)
            else:
                predicate = context.pick(context.all_predicates, [])
        positive.append(context.atom(predicate, variable_pool))
    bound = tuple(dict.fromkeys(v for atom in positive for v in atom.variables))
    head: Atom | None = None
    if not chooser.flag(shape.constraint_probability):
        if shape.bias == "positive":
            preferred = [a.predicate for a in positive[1:] if a.predicate in context.intensional]
        elif shape.bias == "negative":
            preferred = [p for p in context.negated if p not in context.heads]
        else:
            preferred = []
        head = context.atom(context.pick(context.intensional, preferred), bound)
    negative: list[Atom] = []
    if shape.max_negative and chooser.flag(shape.negation_probability):
        for _ in range(chooser.integer(1, shape.max_negative)):
            preferred = []
            if shape.bias == "negative":
                own = head.predicate if head is not None else None
                preferred = [p for p in context.heads if p != own]
            negative.append(context.atom(context.pick(context.intensional, preferred), bound))
    comparisons: list[Comparison] = []
    if shape.max_comparisons and chooser.flag(shape.comparison_probability):
        for _ in range(chooser.integer(1, shape.max_comparisons)):
            left = chooser.choice(bound) if bound else chooser.choice(context.constants)
            operator = chooser.choice(COMPARISON_OPERATORS)
            comparisons.append(Comparison(left, operator, context.term(bound)))
    if head is not None:
        context.heads.append(head.predicate)
    context.negated.extend(a.predicate for a in negative)
    return Rule(
        head,
        tuple(dict.fromkeys(positive)),
        tuple(dict.fromkeys(negative)),
        tuple(dict.fromkeys(comparisons)),
    )


def _mirror(rule: Rule, bias: Bias, intensional: tuple[str, ...]) -> Rule | None:
    """The rule with its head swapped with a body atom, closing a 2-cycle in G_Π or a
    negative cycle: ``p(X) :- d(X), q(X).`` gives ``q(X) :- d(X), p(X).`` (bias
    ``positive``) and ``p(X) :- d(X), not q(X).`` gives ``q(X) :- d(X), not p(X).``
    (bias ``negative``). ``None`` when there is no such atom or the result is unsafe.
    """
    if rule.head is None:
        return None
    if bias == "positive":
        candidates = [a for a in rule.positive[1:] if a.predicate in intensional]
        if not candidates:
            return None
        swapped = candidates[0]
        positive = tuple(rule.head if a == swapped else a for a in rule.positive)
        mirror = Rule(swapped, positive, rule.negative, rule.comparisons)
    else:
        candidates = [a for a in rule.negative if a.predicate in intensional and a != rule.head]
        if not candidates:
            return None
        swapped = candidates[0]
        negative = tuple(rule.head if a == swapped else a for a in rule.negative)
        mirror = Rule(swapped, rule.positive, negative, rule.comparisons)
    return mirror if mirror.is_safe() else None


def build_program(chooser: Chooser, shape: ProgramShape = SMALL) -> ProgramSpec:
    """A random safe program, every choice made by ``chooser``."""
    constants = CONSTANT_NAMES[: chooser.integer(shape.min_constants, shape.max_constants)]
    extensional = EXTENSIONAL_NAMES[: chooser.integer(shape.min_extensional, shape.max_extensional)]
    intensional = INTENSIONAL_NAMES[: chooser.integer(shape.min_intensional, shape.max_intensional)]
    # Extensional predicates default to arity 1 (domain predicates); others to 0.
    arities = {
        name: (1 + chooser.integer(0, shape.max_arity)) % (shape.max_arity + 1)
        if shape.max_arity
        else 0
        for name in extensional
    }
    low = min(shape.min_intensional_arity, shape.max_arity)
    arities |= {name: chooser.integer(low, shape.max_arity) for name in intensional}
    context = _Context(chooser, shape, constants, extensional, intensional, arities)
    facts = chooser.items(
        shape.min_facts, shape.max_facts, lambda c: _fact(replace(context, chooser=c))
    )

    def rule_group(c: Chooser) -> list[Rule]:
        # A rule and, under a bias, sometimes its mirror (closing a cycle).
        local = replace(context, chooser=c)
        rule = _rule(local)
        if shape.bias != "uniform":
            mirror = _mirror(rule, shape.bias, context.intensional)
            if mirror is not None and c.flag(shape.bias_probability):
                return [rule, mirror]
        return [rule]

    grouped = chooser.items(shape.min_rules, shape.max_rules, rule_group)
    rules = [rule for group in grouped for rule in group][: shape.max_rules]
    return ProgramSpec(tuple(dict.fromkeys((*facts, *rules))))


# --- the two front ends -------------------------------------------------------------------


def _shape(shape: ProgramShape | str | None, overrides: dict[str, object]) -> ProgramShape:
    if shape is None:
        base = SMALL
    elif isinstance(shape, str):
        if shape not in SHAPES:
            raise ValueError(f"unknown shape {shape!r} (one of {', '.join(SHAPES)})")
        base = SHAPES[shape]
    else:
        base = shape
    return base.with_(**overrides) if overrides else base


def random_spec(
    seed: int, shape: ProgramShape | str | None = None, **overrides: object
) -> ProgramSpec:
    """The random program of a seed (same seed and shape, same program)."""
    return build_program(RandomChooser.from_seed(seed), _shape(shape, overrides))


def random_program(
    seed: int, shape: ProgramShape | str | None = None, **overrides: object
) -> Program:
    """The random program of a seed, parsed (``overrides`` change :class:`ProgramShape` fields)."""
    return random_spec(seed, shape, **overrides).program(f"<seed {seed}>")


def random_program_text(
    seed: int, shape: ProgramShape | str | None = None, **overrides: object
) -> str:
    """The random program of a seed, in clingo syntax."""
    return random_spec(seed, shape, **overrides).text()


@st.composite
def _specs(draw: st.DrawFn, shape: ProgramShape) -> ProgramSpec:
    return build_program(DrawChooser(draw), shape)


def program_specs(
    shape: ProgramShape | str | None = None, **overrides: object
) -> st.SearchStrategy[ProgramSpec]:
    """Hypothesis strategy for :class:`ProgramSpec` (readable in failure reports)."""
    return _specs(_shape(shape, overrides))


def program_texts(
    shape: ProgramShape | str | None = None, **overrides: object
) -> st.SearchStrategy[str]:
    """Hypothesis strategy for program texts in clingo syntax."""
    return program_specs(shape, **overrides).map(ProgramSpec.text)


def programs(
    shape: ProgramShape | str | None = None, **overrides: object
) -> st.SearchStrategy[Program]:
    """Hypothesis strategy for parsed programs (:class:`reduction_lab.syntax.Program`).

    ``shape`` is a :class:`ProgramShape`, or one of ``"uniform"``, ``"positive"``,
    ``"negative"``; keyword arguments override its fields, e.g.
    ``programs("positive", max_rules=6)``.
    """
    return program_specs(shape, **overrides).map(ProgramSpec.program)
