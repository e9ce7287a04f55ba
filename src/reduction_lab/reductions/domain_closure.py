"""The closed domain D* of Section "Application to Answer Set Planning", for any program.

The paper defines, for an initial set 𝒟 of relevant constants and a binary
relation ℛ ⊆ HU(Π) × HU(Π),

    𝒟* = ⋃ { 𝒮 ⊆ HU(Π) | 𝒟 ⊆ 𝒮 and ∀(o₁, o₂) ∈ ℛ, o₁ ∈ 𝒮 ⟹ o₂ ∈ 𝒮 }

and calls it "the minimal subset of HU(Π)" with these two properties. Read
literally the union is HU(Π) itself (HU(Π) is one of the sets 𝒮), so we compute
what the text says in words: the *least* 𝒮 ⊇ 𝒟 closed under ℛ (the
intersection of those sets), i.e. everything reachable from 𝒟 along ℛ.

ℛ is read off the program's facts: the pairs (o₁, o₂) of constants with
``rel(o₁, o₂)`` a fact, for each named binary predicate ``rel``. By default the
relations are the binary predicates *defined only by facts*: every rule with
such an atom in its head is a variable-free fact (they may occur in bodies).

>>> from clingo import Function
>>> from reduction_lab.syntax import parse_program
>>> program = parse_program("on(cup,table). in(table,kitchen). obj(cup;plate;table;kitchen).")
>>> closure = compute_closure(program, [Function("cup")])
>>> [str(c) for c in sorted(closure.domain)], closure.relations
(['cup', 'kitchen', 'table'], (('in', 2), ('on', 2)))
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import clingo
from clingo import Symbol, SymbolType, ast

from reduction_lab.errors import ReductionLabError
from reduction_lab.herbrand import has_variable, herbrand_universe, is_constant
from reduction_lab.reductions.instance import validate_domain
from reduction_lab.syntax import Program

_T = ast.ASTType

Signature = tuple[str, int]


def parse_relation(text: str) -> Signature:
    """``name/2`` as a signature (only binary relations make sense for D*)."""
    name, slash, arity = text.strip().rpartition("/")
    if not slash or not name or not arity.isdigit():
        raise ReductionLabError(f"'{text}' is not of the form name/2", parameter="relations")
    if int(arity) != 2:
        raise ReductionLabError(
            f"'{text}' is not a binary relation (arity 2)", parameter="relations"
        )
    return (name, 2)


def _head_signatures(rule: ast.AST) -> list[Signature]:
    head = rule.head
    atoms = []
    if head.ast_type == _T.Literal:
        atoms.append(head.atom)
    elif head.ast_type == _T.Aggregate:
        atoms.extend(element.literal.atom for element in head.elements)
    signatures = []
    for atom in atoms:
        if atom.ast_type != _T.SymbolicAtom:
            continue
        symbol = atom.symbol
        if symbol.ast_type == _T.UnaryOperation:
            continue  # a classically negated atom is never a relation of facts
        if symbol.ast_type == _T.Function:
            signatures.append((symbol.name, len(symbol.arguments)))
        elif symbol.ast_type == _T.SymbolicTerm and symbol.symbol.type == SymbolType.Function:
            signatures.append((symbol.symbol.name, len(symbol.symbol.arguments)))
    return signatures


def _is_fact(rule: ast.AST) -> bool:
    return (
        rule.head.ast_type == _T.Literal
        and len(rule.body) == 0
        and rule.head.atom.ast_type == _T.SymbolicAtom
        and not has_variable(rule)
    )


def fact_relations(program: Program) -> tuple[Signature, ...]:
    """Binary predicates whose every defining rule is a variable-free fact."""
    in_facts: set[Signature] = set()
    elsewhere: set[Signature] = set()
    for rule in program.rules:
        target = in_facts if _is_fact(rule) else elsewhere
        target.update(_head_signatures(rule))
    return tuple(sorted(s for s in in_facts - elsewhere if s[1] == 2))


def relation_pairs(
    program: Program, relations: Iterable[Signature]
) -> frozenset[tuple[Symbol, Symbol]]:
    """The pairs (o₁, o₂) of constants with ``rel(o₁, o₂)`` a fact, for the given relations."""
    facts = [rule for rule in program.rules if _is_fact(rule)]
    control = clingo.Control(["--warn=none"])
    text = "\n".join([*(str(d) for d in program.definitions), *(str(f) for f in facts)])
    try:
        control.add("base", [], text)
        control.ground([("base", [])])
    except RuntimeError as error:
        raise ReductionLabError(f"clingo could not evaluate the facts: {error}") from None
    pairs = set()
    for name, arity in relations:
        for atom in control.symbolic_atoms.by_signature(name, arity):
            first, second = atom.symbol.arguments
            if atom.symbol.positive and is_constant(first) and is_constant(second):
                pairs.add((first, second))
    return frozenset(pairs)


def closed_under(
    seed: Iterable[Symbol], pairs: Iterable[tuple[Symbol, Symbol]]
) -> frozenset[Symbol]:
    """The least superset of ``seed`` closed under the pairs (o₁ ∈ S ⟹ o₂ ∈ S)."""
    successors: dict[Symbol, list[Symbol]] = {}
    for first, second in pairs:
        successors.setdefault(first, []).append(second)
    closed = set(seed)
    frontier = list(closed)
    while frontier:
        for successor in successors.get(frontier.pop(), ()):
            if successor not in closed:
                closed.add(successor)
                frontier.append(successor)
    return frozenset(closed)


@dataclass(frozen=True)
class DomainClosure:
    """D* for a seed: the relations used, the closed domain and HU(Π) for comparison."""

    seed: frozenset[Symbol]
    relations: tuple[Signature, ...]
    domain: frozenset[Symbol]
    universe: frozenset[Symbol]

    @property
    def added(self) -> frozenset[Symbol]:
        return self.domain - self.seed


def compute_closure(
    program: Program,
    seed: Iterable[Symbol],
    relations: Sequence[Signature] | None = None,
    *,
    universe: frozenset[Symbol] | None = None,
) -> DomainClosure:
    """D*: the least D* ⊇ seed closed under the relations (default :func:`fact_relations`).

    ``universe`` is HU(Π) when the caller has computed it already.
    """
    if universe is None:
        universe = herbrand_universe(program)
    seed_set = validate_domain(seed, universe, parameter="seed")
    chosen = fact_relations(program) if relations is None else tuple(relations)
    if relations is not None:
        known = {s for rule in program.rules for s in _head_signatures(rule)}
        unknown = [f"{name}/{arity}" for name, arity in chosen if (name, arity) not in known]
        if unknown:
            raise ReductionLabError(
                f"no rule of the program defines {', '.join(unknown)}", parameter="relations"
            )
    pairs = relation_pairs(program, chosen)
    closed = closed_under(seed_set, pairs)
    return DomainClosure(seed_set, chosen, closed, universe)
