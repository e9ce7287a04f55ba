"""Ground programs: the paper's Π|_D as an immutable value.

Modelled on clingox's ground-program representation: a rule has a head, a
positive body and a negative body over ground atoms (``clingo.Symbol``). The
head is one atom (a normal rule), nothing (an integrity constraint) or, for a
choice rule, a set of atoms with optional lower and upper bounds.

>>> from clingo import Function
>>> a, b, c = Function("a"), Function("b"), Function("c")
>>> str(GroundRule.normal(a, positive=[b], negative=[c]))
'a :- b, not c.'
>>> str(GroundRule.choice_rule([a, b], lower=1, upper=1))
'1 { a; b } 1.'
>>> str(GroundRule.constraint(positive=[a, b]))
':- a, b.'
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from enum import StrEnum
from functools import cached_property

from clingo import Symbol, SymbolType

from reduction_lab.atom_table import AtomTable, NumberedProgram, NumberedRule


class GroundingMode(StrEnum):
    """How Π|_D is computed (``docs/definitions.md``): ``exact`` instantiates every rule
    for every assignment of its variables over D, the paper's definition read literally;
    ``clingo`` is clingo's own grounding with every variable guarded by D, which leaves
    out instances whose positive body can never hold (the same answer sets)."""

    EXACT = "exact"
    CLINGO = "clingo"


AUXILIARY = "__rl_aux"
"""The predicate of the atoms a translation adds (clingo's own auxiliary atoms, the
counters of weight rules): reserved, and projected away from every answer set printed."""


def is_auxiliary(atom: Symbol) -> bool:
    """Whether ``atom`` is an auxiliary atom of a translation (``__rl_aux(...)``)."""
    return atom.type is SymbolType.Function and atom.name == AUXILIARY


@dataclass(frozen=True, order=True)
class CostTerm:
    """One weighted literal of ``#minimize`` or a weak constraint, after clingo's grounding:
    an answer set pays ``weight`` at ``priority`` when the literal holds in it."""

    priority: int
    atom: Symbol
    positive: bool
    weight: int

    def paid(self, answer: frozenset[Symbol]) -> int:
        return self.weight if (self.atom in answer) == self.positive else 0


@dataclass(frozen=True, order=True)
class ShownSymbol:
    """One line of clingo's output table: ``symbol`` is printed in an answer set I iff
    ``positive`` ⊆ I and ``negative`` ∩ I = ∅ (``#show p/1``, ``#show t : body``)."""

    symbol: Symbol
    positive: tuple[Symbol, ...] = ()
    negative: tuple[Symbol, ...] = ()

    def holds(self, answer: frozenset[Symbol]) -> bool:
        return all(a in answer for a in self.positive) and not any(
            a in answer for a in self.negative
        )


def _sorted_unique(atoms: Iterable[Symbol]) -> tuple[Symbol, ...]:
    atoms = tuple(atoms)
    if len(atoms) <= 1:
        return atoms
    return tuple(sorted(set(atoms)))


@dataclass(frozen=True, order=True)
class GroundRule:
    """A ground rule ``head :- positive, not negative``.

    ``head`` holds the head atoms: exactly one for a normal rule, none for a
    constraint, any number for a choice rule (``choice=True``), whose bounds
    ``lower``/``upper`` are ``None`` when absent. Bodies are sorted and free of
    duplicates, so equal rules compare equal.
    """

    head: tuple[Symbol, ...]
    positive: tuple[Symbol, ...] = ()
    negative: tuple[Symbol, ...] = ()
    choice: bool = False
    lower: int | None = None
    upper: int | None = None

    @staticmethod
    def _canonical(
        head: tuple[Symbol, ...],
        positive: tuple[Symbol, ...],
        negative: tuple[Symbol, ...],
        choice: bool,
        lower: int | None,
        upper: int | None,
    ) -> GroundRule:
        """The rule of parts already in canonical form (bodies sorted and free of
        duplicates, choice normalised), made without the dataclass's per-field checks:
        grounding makes one per rule instance."""
        rule = object.__new__(GroundRule)
        fields = rule.__dict__
        fields["head"], fields["positive"], fields["negative"] = head, positive, negative
        fields["choice"], fields["lower"], fields["upper"] = choice, lower, upper
        return rule

    @staticmethod
    def normal(
        head: Symbol, positive: Iterable[Symbol] = (), negative: Iterable[Symbol] = ()
    ) -> GroundRule:
        """A normal rule (a fact when both bodies are empty)."""
        return GroundRule((head,), _sorted_unique(positive), _sorted_unique(negative))

    @staticmethod
    def constraint(positive: Iterable[Symbol] = (), negative: Iterable[Symbol] = ()) -> GroundRule:
        """An integrity constraint ``:- body.``."""
        return GroundRule((), _sorted_unique(positive), _sorted_unique(negative))

    @staticmethod
    def choice_rule(
        head: Iterable[Symbol],
        positive: Iterable[Symbol] = (),
        negative: Iterable[Symbol] = (),
        lower: int | None = None,
        upper: int | None = None,
    ) -> GroundRule:
        """A choice rule ``lower { head } upper :- body.``, normalised.

        Bounds that cannot bind are dropped (``lower <= 0``, ``upper >= |head|``);
        a choice that can never be met becomes the constraint ``:- body.``; a
        choice without atoms and bounds is kept as a (trivially satisfied) choice.
        """
        atoms = _sorted_unique(head)
        pos, neg = _sorted_unique(positive), _sorted_unique(negative)
        low = lower if lower is not None and lower > 0 else None
        up = upper if upper is not None and upper < len(atoms) else None
        if (low is not None and low > len(atoms)) or (up is not None and up < (low or 0)):
            return GroundRule((), pos, neg)
        return GroundRule(atoms, pos, neg, True, low, up)

    @property
    def is_constraint(self) -> bool:
        return not self.head and not self.choice

    @property
    def is_fact(self) -> bool:
        return not self.choice and len(self.head) == 1 and not self.positive and not self.negative

    @property
    def atoms(self) -> frozenset[Symbol]:
        """Every atom the rule mentions."""
        return frozenset((*self.head, *self.positive, *self.negative))

    @property
    def atoms_in_order(self) -> tuple[Symbol, ...]:
        """Every atom the rule mentions: head, positive body, negative body."""
        return (*self.head, *self.positive, *self.negative)

    def body_text(self) -> str:
        parts = [str(atom) for atom in self.positive]
        parts += [f"not {atom}" for atom in self.negative]
        return ", ".join(parts)

    def __str__(self) -> str:
        body = self.body_text()
        if self.choice:
            elements = "; ".join(str(atom) for atom in self.head)
            head = "{ " + elements + " }" if elements else "{ }"
            if self.lower is not None:
                head = f"{self.lower} {head}"
            if self.upper is not None:
                head = f"{head} {self.upper}"
        elif self.head:
            head = str(self.head[0])
        else:
            return f":- {body}." if body else "#false."
        return f"{head} :- {body}." if body else f"{head}."


@dataclass(frozen=True)
class GroundProgram:
    """A ground program Π|_D: rules in a fixed order, without duplicates.

    ``domain`` is the set D of constants it was grounded over and ``mode`` the
    grounding mode (``exact`` or ``clingo``, see :mod:`reduction_lab.grounding`).

    A program translated from clingo's grounding of an extended program
    (:mod:`reduction_lab.grounding.translate`) has ``translated`` set, its ``domain``
    empty, its output table in ``shown`` (what clingo prints of an answer set) and in
    ``notes`` the directives that do not change its answer sets (``#minimize``, ...), and
    in ``costs`` its ``#minimize`` and weak constraint terms.
    """

    rules: tuple[GroundRule, ...]
    domain: frozenset[Symbol] = field(default_factory=frozenset)
    mode: GroundingMode = GroundingMode.EXACT
    translated: bool = False
    shown: tuple[ShownSymbol, ...] | None = None
    notes: tuple[str, ...] = ()
    costs: tuple[CostTerm, ...] = ()
    projection: frozenset[Symbol] | None = None  # the #project atoms, if any

    @staticmethod
    def from_rules(
        rules: Iterable[GroundRule],
        domain: Iterable[Symbol] = (),
        mode: GroundingMode = GroundingMode.EXACT,
    ) -> GroundProgram:
        """Build a program, dropping duplicate rules but keeping first-seen order."""
        return GroundProgram(tuple(dict.fromkeys(rules)), frozenset(domain), mode)

    @staticmethod
    def from_numbered(
        numbered: NumberedProgram,
        domain: Iterable[Symbol] = (),
        mode: GroundingMode = GroundingMode.EXACT,
    ) -> GroundProgram:
        """The program of ``numbered`` (rules free of duplicates, bodies in clingo's symbol
        order), which it keeps as its :attr:`numbered` view."""
        at = numbered.atoms.symbols.__getitem__
        rules = tuple(
            GroundRule._canonical(
                tuple(map(at, head)), tuple(map(at, pos)), tuple(map(at, neg)), choice, low, up
            )
            for head, pos, neg, choice, low, up in numbered.rules
        )
        program = GroundProgram(rules, frozenset(domain), mode)
        program.__dict__["numbered"] = numbered  # the cached_property's value, computed
        return program

    @cached_property
    def numbered(self) -> NumberedProgram:
        """The program over atoms numbered once (:mod:`reduction_lab.atom_table`)."""
        table = AtomTable.of(a for rule in self.rules for a in rule.atoms_in_order)
        index = table.index
        return NumberedProgram(
            table,
            tuple(
                NumberedRule(
                    tuple(index[a] for a in rule.head),
                    tuple(index[a] for a in rule.positive),
                    tuple(index[a] for a in rule.negative),
                    rule.choice,
                    rule.lower,
                    rule.upper,
                )
                for rule in self.rules
            ),
        )

    def project(self, answer: frozenset[Symbol], show_all: bool = False) -> frozenset[Symbol]:
        """An answer set as printed: the atoms of clingo's output table that hold in it
        (with ``show_all``, or without a table, every atom but the auxiliary ones)."""
        if show_all or self.shown is None:
            return frozenset(atom for atom in answer if not is_auxiliary(atom))
        return frozenset(entry.symbol for entry in self.shown if entry.holds(answer))

    @cached_property
    def priorities(self) -> tuple[int, ...]:
        """The priorities of the cost terms, the most important (highest) first."""
        return tuple(sorted({term.priority for term in self.costs}, reverse=True))

    def cost(self, answer: frozenset[Symbol]) -> tuple[int, ...]:
        """The cost of an answer set, one sum per priority (highest first), as clingo's
        ``Optimization:`` line prints it; answer sets compare by it lexicographically."""
        return tuple(
            sum(term.paid(answer) for term in self.costs if term.priority == priority)
            for priority in self.priorities
        )

    def __iter__(self) -> Iterator[GroundRule]:
        return iter(self.rules)

    def __len__(self) -> int:
        return len(self.rules)

    @cached_property
    def atoms(self) -> tuple[Symbol, ...]:
        """Every atom of the program (in heads or bodies), sorted."""
        numbered = self.numbered
        symbols = numbered.atoms.symbols
        return tuple(symbols[a] for a in numbered.mentioned)

    @cached_property
    def head_atoms(self) -> frozenset[Symbol]:
        """Atoms that occur in some head: the only ones that can be true."""
        return frozenset(atom for rule in self.rules for atom in rule.head)

    @cached_property
    def _rules_by_head(self) -> dict[Symbol, tuple[GroundRule, ...]]:
        index: dict[Symbol, list[GroundRule]] = {}
        for rule in self.rules:
            for atom in rule.head:
                index.setdefault(atom, []).append(rule)
        return {atom: tuple(rules) for atom, rules in index.items()}

    def rules_with_head(self, atom: Symbol) -> tuple[GroundRule, ...]:
        """The rules with ``atom`` in their head."""
        return self._rules_by_head.get(atom, ())

    @cached_property
    def rule_set(self) -> frozenset[GroundRule]:
        return frozenset(self.rules)

    def is_subprogram_of(self, other: GroundProgram) -> bool:
        """Whether every rule of this program is a rule of ``other``."""
        return self.rule_set <= other.rule_set

    def sorted_rules(self) -> list[GroundRule]:
        """Rules sorted by their clingo text (a stable order for output)."""
        return sorted(self.rules, key=str)

    def text(self) -> str:
        """The program in clingo syntax; clingo grounds it to the same answer sets."""
        return "\n".join(str(rule) for rule in self.rules) + ("\n" if self.rules else "")

    def __str__(self) -> str:
        return self.text()
