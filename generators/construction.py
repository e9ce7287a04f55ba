"""The construction of a random safe program, written once against a :class:`Chooser`.

:func:`build_program` picks the constants, the extensional and intensional
predicates and their arities, then the facts, then the rules: a rule's first
positive atom is extensional and binds its variables (as the paper's domain
predicates do), so every rule is safe; its head, negative literals and
comparisons use only bound variables. Under a bias, predicates are preferred
so as to close positive loops or negative cycles, and a rule is sometimes
followed by its *mirror* (:func:`_mirror`). Because every choice goes through
the :class:`~reduction_lab.generators.choices.Chooser`, the same code serves a
seeded :class:`~random.Random` and a hypothesis draw, and the order of the
choices below *is* the generator: reordering them changes every seeded program.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace

from reduction_lab.generators.choices import Chooser
from reduction_lab.generators.motifs import Vocabulary, build_directed
from reduction_lab.generators.shapes import (
    COMPARISON_OPERATORS,
    CONSTANT_NAMES,
    DIRECTED_BIASES,
    EXTENSIONAL_NAMES,
    INTENSIONAL_NAMES,
    SMALL,
    VARIABLE_NAMES,
    Bias,
    ProgramShape,
)
from reduction_lab.generators.specs import Atom, Comparison, ProgramSpec, Rule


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


def _noise(shape: ProgramShape) -> Callable[[Chooser, Vocabulary], list[Rule]]:
    """One rule of the uniform construction over a directed program's vocabulary."""
    uniform = shape.with_(bias="uniform")

    def rule(chooser: Chooser, vocabulary: Vocabulary) -> list[Rule]:
        context = _Context(
            chooser,
            uniform,
            vocabulary.constants,
            vocabulary.extensional,
            vocabulary.intensional,
            dict(vocabulary.arities),
        )
        return [_rule(context)]

    return rule


def build_program(chooser: Chooser, shape: ProgramShape = SMALL) -> ProgramSpec:
    """A random safe program, every choice made by ``chooser`` (a directed bias:
    :func:`~reduction_lab.generators.motifs.build_directed`, with uniform noise)."""
    if shape.bias in DIRECTED_BIASES:
        return build_directed(chooser, shape, _noise(shape))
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
