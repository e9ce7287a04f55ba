"""A rule r of Π rewritten for instantiation: what a complete assignment σ ranges over.

Section "Answer Set Programming with Variables" grounds a rule r into
``r|_𝒟 = { rσ | σ is a complete variable assignment for r over 𝒟 }``. This module reads
off r the variables σ assigns, and splits its body into the literal lists the meta
program of :mod:`reduction_lab.grounding.compile` is built from:

* an interval ``l..u`` becomes a fresh variable bound by ``V = l..u`` (intervals are
  syntactic sugar: their values need not be in D, so such a variable is not guarded);
* an anonymous variable ``_`` becomes a fresh ordinary variable (refused in a negative
  literal, where clingo's projection is not an instantiation over D);
* a choice rule's elements keep their own local variables, assigned per element, and
  its guards become the bounds of the ground choice rule.

:mod:`reduction_lab.grounding.estimate` counts, from a plan, the assignments grounding
would enumerate, before any is made.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable
from dataclasses import dataclass

from clingo import ast

from reduction_lab.syntax import location_of
from reduction_lab.syntax_rendering import plain_fact_arguments, variable_names
from reduction_lab.unsupported import Construct, refusal

__all__ = ["Element", "RulePlan", "plan_rule"]

_T = ast.ASTType
_CMP = ast.ComparisonOperator


@dataclass(frozen=True)
class Element:
    """A choice element ``atom : condition`` after rewriting."""

    local_variables: tuple[str, ...]
    guarded_variables: tuple[str, ...]
    bindings: tuple[str, ...]
    atom: ast.AST
    positive: tuple[ast.AST, ...]
    negative: tuple[ast.AST, ...]
    builtins: tuple[str, ...]
    intervals: tuple[ast.AST, ...] = ()


@dataclass(frozen=True)
class RulePlan:
    """A rule of Π prepared for instantiation."""

    index: int
    source: ast.AST
    variables: tuple[str, ...]
    guarded_variables: tuple[str, ...]
    bindings: tuple[str, ...]
    head: ast.AST | None
    choice: bool
    positive: tuple[ast.AST, ...]
    negative: tuple[ast.AST, ...]
    builtins: tuple[str, ...]
    elements: tuple[Element, ...]
    lower: str | None
    upper: str | None
    intervals: tuple[ast.AST, ...] = ()
    """The intervals ``l..u`` of the rule outside its choice elements (each bound by a
    fresh variable of ``bindings``)."""


class _Fresh:
    def __init__(self, prefix: str) -> None:
        self._prefix = prefix
        self._count = itertools.count()

    def __call__(self) -> str:
        return f"{self._prefix}{next(self._count)}"


def _replace_terms(
    node: ast.AST,
    fresh: _Fresh,
    bindings: list[str],
    anonymous: list[str],
    intervals: list[ast.AST] | None = None,
) -> ast.AST:
    """Replace intervals by fresh variables (recording ``V = l..u``, and the interval in
    ``intervals``) and ``_`` by fresh names."""

    class Replacer(ast.Transformer):
        def visit_Interval(self, term: ast.AST) -> ast.AST:
            name = fresh()
            bindings.append(f"{name} = {term}")
            if intervals is not None:
                intervals.append(term)
            return ast.Variable(term.location, name)

        def visit_Variable(self, term: ast.AST) -> ast.AST:
            if term.name == "_":
                name = fresh()
                anonymous.append(name)
                return ast.Variable(term.location, name)
            return term

    return Replacer()(node)


def _split_body(
    literals: Iterable[ast.AST],
) -> tuple[list[ast.AST], list[ast.AST], list[str]]:
    positive: list[ast.AST] = []
    negative: list[ast.AST] = []
    builtins: list[str] = []
    for literal in literals:
        atom = literal.atom
        if atom.ast_type == _T.SymbolicAtom:
            (positive if literal.sign == ast.Sign.NoSign else negative).append(atom)
        else:
            builtins.append(str(literal))
    return positive, negative, builtins


def _check_no_anonymous_in_negative(literals: Iterable[ast.AST]) -> None:
    for literal in literals:
        if literal.sign != ast.Sign.NoSign and "_" in variable_names(literal.atom):
            raise refusal(Construct.ANONYMOUS_IN_NEGATIVE, location_of(literal))


def plan_rule(index: int, rule: ast.AST) -> RulePlan:
    """The ``index``-th rule of Π prepared for instantiation."""
    if plain_fact_arguments(rule) is not None:  # a fact of constants: nothing to rewrite
        return RulePlan(index, rule, (), (), (), rule.head.atom, False, (), (), (), (), None, None)
    fresh = _Fresh(f"RL__{index}_")
    head = rule.head
    _check_no_anonymous_in_negative(rule.body)
    bindings: list[str] = []
    anonymous: list[str] = []
    intervals: list[ast.AST] = []
    body = [_replace_terms(literal, fresh, bindings, anonymous, intervals) for literal in rule.body]
    positive, negative, builtins = _split_body(body)
    lower = upper = None
    elements: list[Element] = []
    if head.ast_type == _T.Aggregate:
        left = head.left_guard and _replace_terms(
            head.left_guard.term, fresh, bindings, anonymous, intervals
        )
        right = head.right_guard and _replace_terms(
            head.right_guard.term, fresh, bindings, anonymous, intervals
        )
        lower, upper = _bounds(head, left, right)
        global_nodes = [*body, *(term for term in (left, right) if term is not None)]
        global_variables = variable_names(*global_nodes)
        for element in head.elements:
            _check_no_anonymous_in_negative(element.condition)
            local_bindings: list[str] = []
            local_anonymous: list[str] = []
            local_intervals: list[ast.AST] = []
            atom = _replace_terms(
                element.literal.atom, fresh, local_bindings, local_anonymous, local_intervals
            )
            condition = [
                _replace_terms(c, fresh, local_bindings, local_anonymous, local_intervals)
                for c in element.condition
            ]
            c_positive, c_negative, c_builtins = _split_body(condition)
            local = [v for v in variable_names(atom, *condition) if v not in global_variables]
            interval_locals = {b.split(" = ", 1)[0] for b in local_bindings}
            elements.append(
                Element(
                    local_variables=tuple(local),
                    guarded_variables=tuple(v for v in local if v not in interval_locals),
                    bindings=tuple(local_bindings),
                    atom=atom,
                    positive=tuple(c_positive),
                    negative=tuple(c_negative),
                    builtins=tuple(c_builtins),
                    intervals=tuple(local_intervals),
                )
            )
        head_atom = None
        choice = True
        variables = global_variables
    else:
        head_atom = (
            _replace_terms(head.atom, fresh, bindings, anonymous, intervals)
            if head.atom.ast_type == _T.SymbolicAtom
            else None
        )
        choice = False
        variables = variable_names(*(x for x in [head_atom] if x is not None), *body)
    interval_variables = {binding.split(" = ", 1)[0] for binding in bindings}
    return RulePlan(
        index=index,
        source=rule,
        variables=tuple(variables),
        guarded_variables=tuple(v for v in variables if v not in interval_variables),
        bindings=tuple(bindings),
        head=head_atom,
        choice=choice,
        positive=tuple(positive),
        negative=tuple(negative),
        builtins=tuple(builtins),
        elements=tuple(elements),
        lower=lower,
        upper=upper,
        intervals=tuple(intervals),
    )


# How a guard `term op {...}` (left) bounds the count; a right guard `{...} op term` is
# the mirror image (`{...} < t` is `t > {...}`). Each entry: (lower, upper) as formats.
_LEFT_GUARD_BOUNDS = {
    _CMP.LessThan: ("{}+1", None),
    _CMP.LessEqual: ("{}", None),
    _CMP.Equal: ("{}", "{}"),
    _CMP.GreaterThan: (None, "{}-1"),
    _CMP.GreaterEqual: (None, "{}"),
}
_MIRRORED = {
    _CMP.LessThan: _CMP.GreaterThan,
    _CMP.LessEqual: _CMP.GreaterEqual,
    _CMP.Equal: _CMP.Equal,
    _CMP.GreaterThan: _CMP.LessThan,
    _CMP.GreaterEqual: _CMP.LessEqual,
}


def _bounds(
    head: ast.AST, left: ast.AST | None, right: ast.AST | None
) -> tuple[str | None, str | None]:
    """Lower and upper bound terms (clingo text) from a choice's guards."""
    lower: str | None = None
    upper: str | None = None
    guards = [(head.left_guard, left, False), (head.right_guard, right, True)]
    for guard, term, mirrored in guards:
        if term is None:
            continue
        operator = _MIRRORED[guard.comparison] if mirrored else guard.comparison
        low, up = _LEFT_GUARD_BOUNDS[operator]
        lower = low.format(f"({term})") if low is not None else lower
        upper = up.format(f"({term})") if up is not None else upper
    return lower, upper
