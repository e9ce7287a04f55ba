"""Directed programs: an atom that only an instance outside D derives, and rules that
look at it under ``not``.

**Why.** The false claims about (Π, D) fail for one reason (``docs/theory-findings.md``):
an atom q that Π|_HU(Π) derives and Π|_D does not, because every instance of its rule
with a true body uses a constant outside D, occurs as ``not q`` in a rule of Π|_D whose
body I_D satisfies. Then I_D ∪ {q} is still a model (condition 1 of loop-admissibility
holds with I′ = {q}), but no answer set of Π contains I_D (the case 2 gap of the proof
of "loop-admissible implies admissible"); or Π has an answer set, through q, that
contains none of Π|_D's (the remark "loop-admissible need not be safe"). The uniform
shapes meet this in about 2 samples in 1 000, because it takes four coincidences: D a
strict subset of HU(Π) (half of their samples have D = HU(Π), on which every property
holds by definition), a fact with a constant outside D, a rule whose only true
instances bind a variable to that constant (or whose comparison drops the instance over
D), and a ``not`` on its head in a rule whose body holds in Π|_D.

**How.** A directed program is built from two *motifs*, the rest random:

* the *source*: ``q(t̄) :- e(X, …)`` with a fact ``e(c̄)`` and, sometimes, a comparison
  of X with a constant (``X != a``: the instance the comparison drops is the one over
  D when D = {a}); the domain of a directed shape (``domain_bias="outside-facts"``,
  :func:`reduction_lab.generators.domains.build_strict_domain`) leaves out a constant
  of a fact, so that often only an instance outside D derives q;
* a *consumer* of q under ``not``, one per bias:
  ``support-gap``: ``p(t̄) :- [d(X̄)], not q(ū).`` (the theorem's case 2);
  ``loop-gap``: a positive loop ``p(t̄) :- [d], s(v̄). s(v̄) :- [d], p(t̄).`` whose
  external support is ``p(t̄) :- [d], not q(ū).`` (negation through a loop, case 4);
  ``cycle-gap``: an odd cycle ``p :- [d], not p, not q.`` (Π|_D has no answer set, Π
  may have one) or an even one with a constraint ``p :- not r. r :- not p.
  :- r, not q.`` (Π|_D loses the answer sets through r);

and *noise*: up to the remaining rule budget, rules of the uniform construction over
the same predicates (:func:`reduction_lab.generators.construction.build_program`), so
that the motifs meet the other structures too (and a claim's failure need not be the
motif's). Each predicate, arity, argument (a bound variable or a constant),
comparison and the consumer's variant is a choice of the
:class:`~reduction_lab.generators.choices.Chooser`: a seed gives one program, and
hypothesis shrinks a directed program to its source, its fact and one consumer.

The directed shapes are *added* to the structural ones, not substituted
(:data:`reduction_lab.theory.common.SHAPE_NAMES`): a claim that holds is still tested
on the old distribution, and the directed samples add the structures it was rarely
tested on.

>>> from reduction_lab.generators.choices import RandomChooser
>>> from reduction_lab.generators.shapes import SUPPORT_GAP
>>> spec = build_directed(RandomChooser.from_seed(1), SUPPORT_GAP, lambda c, v: [])
>>> any(rule.negative for rule in spec.rules) and any(rule.is_fact for rule in spec.rules)
True
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

from reduction_lab.generators.choices import Chooser
from reduction_lab.generators.shapes import (
    CONSTANT_NAMES,
    EXTENSIONAL_NAMES,
    INTENSIONAL_NAMES,
    VARIABLE_NAMES,
    ProgramShape,
)
from reduction_lab.generators.specs import Atom, Comparison, ProgramSpec, Rule

DROPPING_OPERATORS = ("!=", "<", ">")
"""Comparisons of a variable with a constant that drop the instance equal to it."""


@dataclass(frozen=True)
class Vocabulary:
    """The constants and predicates (with their arities) of a directed program."""

    constants: tuple[str, ...]
    extensional: tuple[str, ...]
    intensional: tuple[str, ...]
    arities: Mapping[str, int]


Noise = Callable[[Chooser, Vocabulary], list[Rule]]
"""Random rules over a vocabulary (the uniform construction's)."""


def _vocabulary(chooser: Chooser, shape: ProgramShape) -> Vocabulary:
    constants = CONSTANT_NAMES[: chooser.integer(shape.min_constants, shape.max_constants)]
    extensional = EXTENSIONAL_NAMES[
        : chooser.integer(max(1, shape.min_extensional), max(1, shape.max_extensional))
    ]
    intensional = INTENSIONAL_NAMES[: chooser.integer(shape.min_intensional, shape.max_intensional)]
    arities = {
        name: chooser.integer(min(1, shape.max_arity), shape.max_arity) for name in extensional
    }
    top = min(1, shape.max_arity)
    low = min(shape.min_intensional_arity, top)
    arities |= {name: chooser.integer(low, top) for name in intensional}
    return Vocabulary(constants, extensional, intensional, arities)


def _atom(chooser: Chooser, vocabulary: Vocabulary, predicate: str, bound: tuple[str, ...]) -> Atom:
    """``predicate`` with each argument a bound variable (mostly) or a constant."""
    arguments = tuple(
        chooser.choice(bound)
        if bound and chooser.flag(0.7)
        else chooser.choice(vocabulary.constants)
        for _ in range(vocabulary.arities[predicate])
    )
    return Atom(predicate, arguments)


def _binding(chooser: Chooser, vocabulary: Vocabulary, shape: ProgramShape, predicate: str) -> Atom:
    """An extensional atom whose first argument is a variable (the others a fresh
    variable or a constant): it binds the variables of a rule, as a domain predicate."""
    pool = VARIABLE_NAMES[: shape.max_variables]
    arguments: list[str] = []
    for index in range(vocabulary.arities[predicate]):
        if pool and (index == 0 or chooser.flag(0.6)):
            arguments.append(pool[min(index, len(pool) - 1)])
        else:
            arguments.append(chooser.choice(vocabulary.constants))
    return Atom(predicate, tuple(arguments))


def _other(chooser: Chooser, names: tuple[str, ...], *taken: str) -> str:
    free = [name for name in names if name not in taken]
    return chooser.choice(free or list(names))


def source(chooser: Chooser, vocabulary: Vocabulary, shape: ProgramShape) -> tuple[Rule, Rule]:
    """``q(t̄) :- e(X, …)[, X op k].`` and a fact of ``e``: q's derivation, through an
    instance whose constants the domain may leave out."""
    predicate = chooser.choice(vocabulary.extensional)
    body = _binding(chooser, vocabulary, shape, predicate)
    bound = tuple(dict.fromkeys(body.variables))
    head = _atom(chooser, vocabulary, chooser.choice(vocabulary.intensional), bound)
    comparisons: tuple[Comparison, ...] = ()
    if bound and shape.max_comparisons and chooser.flag(shape.comparison_probability):
        operator = chooser.choice(DROPPING_OPERATORS)
        comparisons = (
            Comparison(chooser.choice(bound), operator, chooser.choice(vocabulary.constants)),
        )
    arguments = tuple(chooser.choice(vocabulary.constants) for _ in body.arguments)
    return Rule(head, (body,), (), comparisons), Rule(Atom(predicate, arguments))


def _guard(chooser: Chooser, vocabulary: Vocabulary, shape: ProgramShape) -> tuple[Atom, ...]:
    """An optional binding atom of a consumer (none: a rule without variables)."""
    if shape.max_positive and chooser.flag(0.5):
        return (_binding(chooser, vocabulary, shape, chooser.choice(vocabulary.extensional)),)
    return ()


def consumer(
    chooser: Chooser, vocabulary: Vocabulary, shape: ProgramShape, target: str
) -> list[Rule]:
    """The rules that look at ``target`` (the source's head predicate) under ``not``."""
    guard = _guard(chooser, vocabulary, shape)
    bound = tuple(dict.fromkeys(v for atom in guard for v in atom.variables))
    negated = _atom(chooser, vocabulary, target, bound)
    p = _other(chooser, vocabulary.intensional, target)
    head = _atom(chooser, vocabulary, p, bound)
    if shape.bias == "support-gap":
        return [Rule(head, guard, (negated,))]
    if shape.bias == "loop-gap":
        other = _atom(
            chooser, vocabulary, _other(chooser, vocabulary.intensional, target, p), bound
        )
        return [
            Rule(head, guard, (negated,)),
            Rule(head, (*guard, other)),
            Rule(other, (*guard, head)),
        ]
    if not chooser.flag(0.5):  # an odd cycle through p, broken by q
        return [Rule(head, guard, tuple(dict.fromkeys((head, negated))))]
    rival = _atom(chooser, vocabulary, _other(chooser, vocabulary.intensional, target, p), bound)
    return [
        Rule(head, guard, (rival,)),
        Rule(rival, guard, (head,)),
        Rule(None, (*guard, rival), (negated,)),
    ]


def build_directed(chooser: Chooser, shape: ProgramShape, noise: Noise) -> ProgramSpec:
    """A directed program of ``shape`` (a bias of
    :data:`~reduction_lab.generators.shapes.DIRECTED_BIASES`): its source with its fact,
    a consumer, further random facts and ``noise`` rules up to ``shape.max_rules``."""
    vocabulary = _vocabulary(chooser, shape)
    rule, fact = source(chooser, vocabulary, shape)
    motif = [rule, *consumer(chooser, vocabulary, shape, rule.head.predicate if rule.head else "")]

    def more_fact(c: Chooser) -> Rule:
        predicate = c.choice(vocabulary.extensional)
        arguments = tuple(
            c.choice(vocabulary.constants) for _ in range(vocabulary.arities[predicate])
        )
        return Rule(Atom(predicate, arguments))

    facts = [
        fact,
        *chooser.items(max(0, shape.min_facts - 1), max(0, shape.max_facts - 1), more_fact),
    ]
    budget = max(0, shape.max_rules - len(motif))
    extra = [r for group in chooser.items(0, budget, lambda c: noise(c, vocabulary)) for r in group]
    rules = [*motif, *extra][: shape.max_rules]
    return ProgramSpec(tuple(dict.fromkeys((*facts, *rules))))
