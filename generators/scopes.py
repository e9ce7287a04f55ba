"""Bounded scopes of the paper's program fragment, for exhaustive enumeration.

A :class:`Scope` bounds every dimension of a program of the fragment that
:mod:`reduction_lab.generators.specs` describes (normal rules ``head :- body⁺,
not body⁻, comparisons.``, integrity constraints and facts; Section "Answer Set
Programming with Variables" of the paper): how many constants, predicates of each
arity, facts, non-fact rules, body literals per rule and variables per rule, and
whether default negation and which comparisons may occur. As in the random
generator, predicates are *extensional* (defined by facts only, like the paper's
domain predicates) or *intensional* (defined by rules only) unless
``split=False``, where any predicate may head a fact or a rule.

What the enumeration leaves out by design (the fragment, not a bound): rules
must be safe (every variable in a positive body atom), non-fact rules have a
non-empty body, a comparison has a variable on its left and a constant or another
variable on its right (a ground comparison is constantly true or false; ``X op X``
likewise).

Named scopes (:data:`SCOPES`), and an integer ``k`` as the shorthand for
``small`` with at most ``k`` rules in all (facts included):

>>> print(SCOPES["tiny"].describe())
tiny: 2 constants; extensional arity 1: 1; intensional arity 0: 2; facts ≤ 1, rules ≤ 1, \
rules in all ≤ 2; body ≤ 2 literals, ≤ 1 variables; negation; comparisons !=
>>> parse_scope("3").total, parse_scope("small,facts=0").facts
(3, 0)
>>> parse_scope("huge")
Traceback (most recent call last):
ValueError: unknown scope 'huge' (one of tiny, small, medium, or an integer k)

:func:`parse_any_scope` also reads the scopes of the claims about other inputs: 3-CNF
formulas (:mod:`~reduction_lab.generators.enumerate_cnf`, ``cnf-tiny``, ...) and planning
problems (:mod:`~reduction_lab.generators.enumerate_planning`, ``plan-tiny``, ...):

>>> parse_any_scope("cnf-small,clauses=3").describe()
'cnf-small,clauses=3: formulas over ≤ 3 variables, ≤ 3 clauses of min(3, v) literals'
>>> parse_any_scope("plan-small").name
'plan-small'
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

from reduction_lab.generators.enumerate_cnf import CNF_SCOPES, CnfScope, parse_cnf_scope
from reduction_lab.generators.enumerate_planning import (
    PLAN_SCOPES,
    PlanScope,
    parse_plan_scope,
)

COMPARISONS = ("!=", "=", "<", "<=", ">", ">=")
ORDER_COMPARISONS = frozenset({"<", "<=", ">", ">="})
"""Comparisons that depend on the order of the constants (clingo orders symbolic
constants by name), so that renaming constants is no isomorphism when they occur."""


@dataclass(frozen=True)
class Scope:
    """Inclusive bounds on a program of the fragment (see the module docstring).

    ``extensional`` and ``intensional`` give the number of predicates of each arity
    (index = arity); ``total`` bounds facts and rules together (``None``: facts +
    rules).
    """

    name: str
    constants: int
    extensional: tuple[int, ...]
    intensional: tuple[int, ...]
    facts: int
    rules: int
    body: int
    variables: int
    negation: bool = True
    comparisons: tuple[str, ...] = ()
    constraints: bool = True
    split: bool = True
    total: int | None = None

    def __post_init__(self) -> None:
        bad = [op for op in self.comparisons if op not in COMPARISONS]
        if bad:
            raise ValueError(f"unknown comparison {bad[0]!r} (one of {' '.join(COMPARISONS)})")
        if min(self.constants, self.facts, self.rules, self.body, self.variables) < 0:
            raise ValueError("scope bounds must be non-negative")
        if self.constants > 4 or self.variables > 3 or max(self.arity_counts(), default=0) > 4:
            raise ValueError("scope too wide: at most 4 constants, 3 variables, 4 predicates")

    @property
    def max_total(self) -> int:
        """The bound on facts and rules together."""
        cap = self.facts + self.rules
        return cap if self.total is None else min(cap, self.total)

    @property
    def renames_constants(self) -> bool:
        """Whether renaming constants is an isomorphism (no order comparison can occur)."""
        return not ORDER_COMPARISONS.intersection(self.comparisons)

    def arity_counts(self) -> tuple[int, ...]:
        width = max(len(self.extensional), len(self.intensional))
        pad = (0,) * width
        ext = (*self.extensional, *pad)[:width]
        intl = (*self.intensional, *pad)[:width]
        return tuple(e + i for e, i in zip(ext, intl, strict=True))

    def with_(self, **changes: object) -> Scope:
        """A copy with some bounds changed (its name records the change)."""
        suffix = ",".join(f"{key}={_show(value)}" for key, value in changes.items())
        named = {"name": f"{self.name},{suffix}"} if "name" not in changes else {}
        return replace(self, **named, **changes)  # type: ignore[arg-type]

    def describe(self) -> str:
        """The bounds in one line."""

        def preds(kind: str, counts: tuple[int, ...]) -> list[str]:
            return [f"{kind} arity {a}: {n}" for a, n in enumerate(counts) if n]

        kinds = (
            [*preds("extensional", self.extensional), *preds("intensional", self.intensional)]
            if self.split
            else preds("predicates", self.arity_counts())
        )
        parts = [
            f"{self.constants} constants",
            *kinds,
            f"facts ≤ {self.facts}, rules ≤ {self.rules}, rules in all ≤ {self.max_total}",
            f"body ≤ {self.body} literals, ≤ {self.variables} variables",
            *(["negation"] if self.negation else []),
            *([f"comparisons {' '.join(self.comparisons)}"] if self.comparisons else []),
            *([] if self.constraints else ["no constraints"]),
        ]
        return f"{self.name}: " + "; ".join(parts)


def _show(value: object) -> str:
    """A bound as ``--scope`` writes it (``0/1``, ``false``)."""
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, tuple):
        return "/".join(str(v) for v in value)
    return str(value)


SCOPES: dict[str, Scope] = {
    "tiny": Scope("tiny", 2, (0, 1), (2,), 1, 1, 2, 1, comparisons=("!=",), total=2),
    "small": Scope("small", 2, (0, 1), (2,), 2, 2, 2, 1, comparisons=("!=",), total=3),
    "medium": Scope("medium", 2, (0, 1), (2,), 2, 3, 2, 1, comparisons=("!=",), total=4),
}
"""The named scopes, smallest first (their counts: ``bench/theory_enumeration.py``)."""


def _parse_value(field_type: str, text: str) -> object:
    if "tuple" in field_type:
        return (
            tuple(int(v) for v in text.split("/") if v)
            if "int" in field_type
            else tuple(v for v in text.split("/") if v)
        )
    if "bool" in field_type:
        if text.lower() not in {"true", "false", "1", "0", "yes", "no"}:
            raise ValueError(f"not a truth value: {text!r}")
        return text.lower() in {"true", "1", "yes"}
    return int(text)


def parse_scope(text: str) -> Scope:
    """``NAME`` (:data:`SCOPES`), an integer ``k`` (``small`` with ≤ k rules in all), each
    optionally followed by ``,field=value`` overrides (tuples as ``0/1``)."""
    head, *overrides = [part.strip() for part in text.split(",")]
    if head.isdigit():
        base = SCOPES["small"].with_(name=head, total=int(head), facts=int(head), rules=int(head))
    elif head in SCOPES:
        base = SCOPES[head]
    else:
        raise ValueError(f"unknown scope {head!r} (one of {', '.join(SCOPES)}, or an integer k)")
    if not overrides:
        return base
    types = {f.name: str(f.type) for f in fields(Scope) if f.name != "name"}
    changes: dict[str, object] = {}
    for item in overrides:
        key, _, value = item.partition("=")
        if key not in types:
            raise ValueError(f"unknown scope bound {key!r} (one of {', '.join(types)})")
        changes[key] = _parse_value(types[key], value)
    return base.with_(**changes)


AnyScope = Scope | CnfScope | PlanScope
"""A scope of programs, of 3-CNF formulas or of planning problems."""


def parse_any_scope(text: str) -> AnyScope:
    """A scope of any input: ``cnf-*`` (:data:`~reduction_lab.generators.enumerate_cnf.
    CNF_SCOPES`) and ``plan-*`` (:data:`~reduction_lab.generators.enumerate_planning.
    PLAN_SCOPES`) with their ``,field=value`` overrides, else :func:`parse_scope`."""
    head, *overrides = [part.strip() for part in text.split(",")]
    if head in CNF_SCOPES:
        return parse_cnf_scope(head, overrides)
    if head in PLAN_SCOPES:
        return parse_plan_scope(head, overrides)
    try:
        return parse_scope(text)
    except ValueError as error:
        if not str(error).startswith("unknown scope '"):
            raise
        names = ", ".join([*SCOPES, *CNF_SCOPES, *PLAN_SCOPES])
        raise ValueError(f"unknown scope {head!r} (one of {names}, or an integer k)") from None
