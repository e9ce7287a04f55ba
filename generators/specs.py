"""The generated program as a small immutable value.

:class:`Atom`, :class:`Comparison` and :class:`Rule` mirror the paper's
normal rules with variables (``head :- body⁺, not body⁻, comparisons.``, a
missing head being an integrity constraint); :class:`ProgramSpec` is a tuple
of them, printable in clingo syntax and parsed by the engine on demand. The
construction (:mod:`reduction_lab.generators.construction`) builds these values;
nothing here draws a random choice.

>>> rule = Rule(Atom("p", ("X",)), (Atom("d", ("X",)),), (Atom("q", ("X",)),))
>>> str(rule)
'p(X) :- d(X), not q(X).'
>>> rule.is_safe(), Rule(Atom("p", ("X",))).is_safe()
(True, False)
>>> print(ProgramSpec((Rule(Atom("d", ("a",))), rule)), end="")
d(a).
p(X) :- d(X), not q(X).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from reduction_lab.syntax import Program, parse_program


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
