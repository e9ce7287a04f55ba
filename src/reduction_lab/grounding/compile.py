"""Each rule r_i of Π compiled into the meta rules whose instances are r_i|_D.

For a rule r and constants 𝒟, Section "Answer Set Programming with Variables" defines
``r|_𝒟 = { rσ | σ is a complete variable assignment for r over 𝒟 }``. clingo enumerates
the assignments: the constants of D are the facts ``__rl_dom(c).``, every variable of a
:class:`~reduction_lab.grounding.plan.RulePlan` gets a guard (it may only take a value
whose constants lie in D), and the rule becomes

* ``__rl_i(i, σ) :- guards, comparisons, bindings.``, whose instances are the kept
  assignments σ (in ``clingo`` mode the body literals of r are kept too, so clingo
  instantiates only where they may hold);
* ``__rl_r(i, σ, head, pos, neg, bounds) :- __rl_i(i, σ).``, the record of rσ, whose
  arguments clingo evaluates (arithmetic, intervals, ``#const``); a normal rule or a
  constraint has one flat record ``__rl_n(i, head, pos…, neg…)`` with ``__rl_i``'s body
  instead (one statement less per instance, and read with one call; two assignments
  giving the same rule give one record, as the ground program has the rule once);
* ``__rl_e(i, j, σ, local, atom, pos, neg) :- __rl_i(i, σ), ...`` for the j-th element
  of a choice rule, one instance per assignment of the element's local variables.

In ``clingo`` mode (and whenever a choice element has a condition to decide) the rule
itself, guarded by D (:func:`guarded_rule`), is part of the program, so that clingo's
grounding decides which body atoms may be derived.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

import clingo
from clingo import Symbol, SymbolType, ast

from reduction_lab.ground_program import GroundingMode
from reduction_lab.grounding.plan import RulePlan
from reduction_lab.herbrand import is_constant
from reduction_lab.syntax import Program, location_of
from reduction_lab.syntax_rendering import plain_fact_arguments
from reduction_lab.unsupported import Construct, refusal

__all__ = [
    "DomainContext",
    "Guard",
    "atom_record",
    "atom_term",
    "callback_guard",
    "const_names_clash",
    "domain_guard",
    "guarded_rule",
    "is_function_free",
    "meta_rules",
    "no_guard",
]

_T = ast.ASTType

NORMAL_RECORD = "__rl_n"
"""The record of an instance rσ of a normal rule or constraint: ``__rl_n(i, h, p…, n…)``,
its head (if any), positive and negative body atoms in the rule's order (their numbers
are the rule's), one arity per rule shape."""

Guard = Callable[[str], str]
"""The literal (clingo text) that restricts a variable to values over D."""


def domain_guard(variable: str) -> str:
    """``__rl_dom(X)``: X is a constant of D (enough when Π is function-free)."""
    return f"__rl_dom({variable})"


def no_guard(variable: str) -> str:
    """No literal: in ``clingo`` mode over the reached universe U(Π) the guard lets every
    value through that clingo's grounding produces (:mod:`reduction_lab.universe`)."""
    return ""


def callback_guard(variable: str) -> str:
    """``1 = @rl_in_domain(X)``: every constant of X lies in D (see :class:`DomainContext`)."""
    return f"1 = @rl_in_domain({variable})"


class DomainContext:
    """clingo context for ``@rl_in_domain(X)``: every constant of X lies in D."""

    def __init__(self, constants: frozenset[Symbol]) -> None:
        self._constants = constants
        self._compound: dict[Symbol, bool] = {}

    def _inside(self, value: Symbol) -> bool:
        """Every constant of ``value`` lies in D; a compound term's answer is kept, so a
        term built from one already asked about costs its own arguments only (clingo's
        recursion asks about ``f(X)`` after ``X``: linear, not quadratic, in the depth)."""
        if value.type != SymbolType.Function or is_constant(value):
            return self._leaf(value)
        known = self._compound.get(value)
        if known is None:
            stack, order = [value], []
            while stack:  # the unseen compound subterms, without recursion
                term = stack.pop()
                compound = term.type == SymbolType.Function and not is_constant(term)
                if compound and term not in self._compound:
                    order.append(term)
                    stack.extend(term.arguments)
            for term in reversed(order):
                self._compound[term] = all(
                    self._compound[a] if a in self._compound else self._leaf(a)
                    for a in term.arguments
                )
            known = self._compound[value]
        return known

    def _leaf(self, value: Symbol) -> bool:
        """A constant lies in D; ``#inf`` and ``#sup`` have no constants."""
        return value in self._constants if is_constant(value) else True

    def rl_in_domain(self, value: Symbol) -> Symbol:
        return clingo.Number(1 if self._inside(value) else 0)


def is_function_free(program: Program) -> bool:
    """No compound term inside an atom's arguments (then every value is a constant)."""
    compound = False

    class Finder(ast.Transformer):
        def visit_SymbolicAtom(self, atom: ast.AST) -> ast.AST:
            symbol = atom.symbol
            if symbol.ast_type == _T.UnaryOperation:
                symbol = symbol.argument
            if symbol.ast_type == _T.Function:
                for argument in symbol.arguments:
                    self.visit_term(argument)
            return atom

        def visit_term(self, term: ast.AST) -> None:
            nonlocal compound
            if term.ast_type == _T.Function and term.arguments:
                compound = True
            elif term.ast_type == _T.SymbolicTerm and term.symbol.type == SymbolType.Function:
                compound = compound or bool(term.symbol.arguments) or term.symbol.name == ""
            for key in ("argument", "left", "right"):
                if key in term.keys():  # noqa: SIM118 (a clingo AST node, not a dict)
                    self.visit_term(getattr(term, key))

    finder = Finder()
    for rule in program.rules:
        if plain_fact_arguments(rule) is None:  # a plain fact has constant arguments only
            finder(rule)
            if compound:
                return False
    # #const values may be compound too.
    for definition in program.definitions:
        if definition.value.ast_type == _T.Function and definition.value.arguments:
            compound = True
    return not compound


def const_names_clash(program: Program) -> bool:
    """Whether some 0-ary atom is named like a ``#const`` (then atoms are encoded by
    :func:`atom_record`)."""
    constants = {definition.name for definition in program.definitions}
    if not constants:
        return False
    names: set[str] = set()

    class Collector(ast.Transformer):
        def visit_SymbolicAtom(self, atom: ast.AST) -> ast.AST:
            symbol = atom.symbol
            if symbol.ast_type == _T.UnaryOperation:
                symbol = symbol.argument
            if symbol.ast_type == _T.Function and not symbol.arguments:
                names.add(symbol.name)
            return atom

    collector = Collector()
    for rule in program.rules:
        collector(rule)
    return bool(names & constants)


def _tuple(items: Iterable[str]) -> str:
    items = list(items)
    if len(items) == 1:
        return f"({items[0]},)"
    return "(" + ",".join(items) + ")"


def atom_term(atom: ast.AST) -> str:
    """An atom as a term whose value is the ground atom itself (``-p(X,T-1)`` evaluates to it)."""
    return str(atom.symbol)


def atom_record(atom: ast.AST) -> str:
    """An atom as the term ("name", (args), sign): clingo evaluates the arguments.

    Needed only when a 0-ary atom shares its name with a ``#const`` (which clingo would
    substitute in a term but not in an atom)."""
    symbol = atom.symbol
    sign = 1
    if symbol.ast_type == _T.UnaryOperation:
        symbol, sign = symbol.argument, 0
    if symbol.ast_type == _T.Function:
        name, arguments = symbol.name, [str(argument) for argument in symbol.arguments]
    elif symbol.ast_type == _T.SymbolicTerm and symbol.symbol.type == SymbolType.Function:
        name, arguments = symbol.symbol.name, [str(a) for a in symbol.symbol.arguments]
        sign = sign if symbol.symbol.positive else 1 - sign
    else:
        raise refusal(Construct.NON_ATOM, location_of(atom), f"'{symbol}' as an atom")
    return f'("{name}",{_tuple(arguments)},{sign})'


def _positive_literal(atom: ast.AST) -> str:
    return str(atom)


def _negative_literal(atom: ast.AST) -> str:
    return f"not {atom}"


def _join_body(parts: Iterable[str]) -> str:
    parts = [part for part in parts if part]
    return " :- " + ", ".join(parts) if parts else ""


def guarded_rule(plan: RulePlan, guard: Guard) -> str:
    """The rule with every variable guarded by D (clingo mode's program)."""
    guards = [guard(v) for v in plan.guarded_variables]
    body = [
        *map(_positive_literal, plan.positive),
        *map(_negative_literal, plan.negative),
        *plan.builtins,
        *plan.bindings,
        *guards,
    ]
    if plan.choice:
        elements = []
        for element in plan.elements:
            condition = [
                *map(_positive_literal, element.positive),
                *map(_negative_literal, element.negative),
                *element.builtins,
                *element.bindings,
                *(guard(v) for v in element.guarded_variables),
            ]
            condition = [literal for literal in condition if literal]
            elements.append(f"{element.atom}" + (": " + ", ".join(condition) if condition else ""))
        head = "{ " + "; ".join(elements) + " }"
    elif plan.head is not None:
        head = str(plan.head)
    else:
        head = ""
    text = head + _join_body(body)
    return (text if text else "#false") + "."


def meta_rules(
    plan: RulePlan, mode: GroundingMode, guard: Guard, encode: Callable[[ast.AST], str]
) -> list[str]:
    """The meta rules of ``plan``: ``__rl_i`` (the kept σ), ``__rl_r`` (rσ's record) and
    one ``__rl_e`` per choice element, with atoms written by ``encode``."""
    i = plan.index
    sigma = _tuple(plan.variables)
    variable_guard = domain_guard if mode is GroundingMode.EXACT else guard
    guards = [variable_guard(v) for v in plan.guarded_variables]
    if mode is GroundingMode.EXACT:
        body = [*guards, *plan.builtins, *plan.bindings]
    else:
        body = [
            *map(_positive_literal, plan.positive),
            *map(_negative_literal, plan.negative),
            *plan.builtins,
            *plan.bindings,
            *guards,
        ]
    # A constraint's head is the empty tuple; a normal head is wrapped in a 1-tuple.
    head = _tuple([encode(plan.head)]) if plan.head is not None else "()"
    positive = _tuple(map(encode, plan.positive))
    negative = _tuple(map(encode, plan.negative))
    bounds = _tuple([plan.lower or "#inf", plan.upper or "#sup"]) if plan.choice else "()"
    if not plan.choice:
        atoms = [plan.head] if plan.head is not None else []
        arguments = [str(i), *map(encode, [*atoms, *plan.positive, *plan.negative])]
        return [f"{NORMAL_RECORD}({','.join(arguments)}){_join_body(body)}."]
    record = f"__rl_r({i},{sigma},{head},{positive},{negative},{bounds})"
    lines = [f"__rl_i({i},{sigma}){_join_body(body)}.", f"{record} :- __rl_i({i},{sigma})."]
    for j, element in enumerate(plan.elements):
        local = _tuple(element.local_variables)
        local_guards = [variable_guard(v) for v in element.guarded_variables]
        body = [f"__rl_i({i},{sigma})", *local_guards, *element.builtins, *element.bindings]
        if mode is GroundingMode.CLINGO:
            body += [*map(_positive_literal, element.positive)]
            body += [*map(_negative_literal, element.negative)]
        record = ",".join(
            [
                str(i),
                str(j),
                sigma,
                local,
                encode(element.atom),
                _tuple(map(encode, element.positive)),
                _tuple(map(encode, element.negative)),
            ]
        )
        lines.append(f"__rl_e({record}){_join_body(body)}.")
    return lines
