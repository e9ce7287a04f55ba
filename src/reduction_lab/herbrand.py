"""The Herbrand universe HU(Π) and user-given sets of constants D ⊆ HU(Π).

The paper (Section "Answer Set Programming with Variables") takes HU(Π) to be
the set 𝒟 of constants of the vocabulary. For a program in clingo syntax we
count, as the constants of Π, the *values of the maximal variable-free
non-compound subterms* of its rules, after ``#const`` substitution:

* a symbolic constant ``a``, a number ``3``, a string ``"x"``;
* a ground arithmetic term counts by its value (``2*3`` contributes ``6``);
* a ground interval counts all its values (``0..tmax`` with ``tmax=3``
  contributes ``0, 1, 2, 3``);
* in a non-ground term the leaves count (``T-1`` contributes ``1``);
* compound terms count through their arguments (``wash(2)`` contributes ``2``;
  function names such as ``wash`` and predicate names are not constants);
* constants in comparisons count (``X != a`` contributes ``a``);
* the bounds of choice rules (``1 { ... } 1``) do not count: they are
  cardinalities, not terms of atoms.

Values produced only by arithmetic at grounding time (``T-1`` for ``T = 0``)
are not constants of Π.

>>> from reduction_lab.syntax import parse_program
>>> program = parse_program("#const n=2. num(0..n). p(X) :- num(X), X != a, q(f(b)).")
>>> [str(c) for c in sorted(herbrand_universe(program))]
['0', '1', '2', 'a', 'b']
"""

from __future__ import annotations

from collections.abc import Iterable

import clingo
from clingo import Symbol, SymbolType, ast

from reduction_lab.errors import DomainError, ProgramSyntaxError
from reduction_lab.syntax import Program, check_characters
from reduction_lab.syntax_rendering import plain_fact_arguments, variable_names

_T = ast.ASTType


def is_constant(symbol: Symbol) -> bool:
    """Whether a symbol is a constant: a number, a string or a 0-ary function."""
    if symbol.type in (SymbolType.Number, SymbolType.String):
        return True
    return symbol.type == SymbolType.Function and not symbol.arguments and symbol.name != ""


def constants_of(symbol: Symbol) -> Iterable[Symbol]:
    """The constants occurring in a ground term."""
    if is_constant(symbol):
        yield symbol
    elif symbol.type == SymbolType.Function:
        for argument in symbol.arguments:
            yield from constants_of(argument)


def has_variable(term: ast.AST) -> bool:
    """Whether an AST node contains a variable (``_`` too)."""
    return bool(variable_names(term))


def _constant_terms(term: ast.AST) -> Iterable[ast.AST]:
    """The maximal variable-free non-compound subterms of a term."""
    kind = term.ast_type
    if kind == _T.Variable:
        return
    if kind == _T.Function and (term.arguments or term.name == ""):
        for argument in term.arguments:
            yield from _constant_terms(argument)
        return
    if kind in (_T.UnaryOperation, _T.BinaryOperation, _T.Interval) and has_variable(term):
        for key in ("argument", "left", "right"):
            if key in term.keys():  # noqa: SIM118 (a clingo AST node, not a dict)
                yield from _constant_terms(getattr(term, key))
        return
    if (
        kind == _T.SymbolicTerm
        and term.symbol.type == SymbolType.Function
        and term.symbol.arguments
    ):
        yield from (
            ast.SymbolicTerm(term.location, constant) for constant in constants_of(term.symbol)
        )
        return
    yield term


def _atom_terms(atom: ast.AST) -> Iterable[ast.AST]:
    symbol = atom.symbol
    if symbol.ast_type == _T.UnaryOperation:  # classical negation -p(...)
        symbol = symbol.argument
    if symbol.ast_type == _T.Function:
        for argument in symbol.arguments:
            yield from _constant_terms(argument)
    else:
        yield from _constant_terms(symbol)


def _literal_terms(literal: ast.AST) -> Iterable[ast.AST]:
    atom = literal.atom
    if atom.ast_type == _T.SymbolicAtom:
        yield from _atom_terms(atom)
    elif atom.ast_type == _T.Comparison:
        yield from _constant_terms(atom.term)
        for guard in atom.guards:
            yield from _constant_terms(guard.term)


def _rule_terms(rule: ast.AST) -> Iterable[ast.AST]:
    head = rule.head
    if head.ast_type == _T.Literal:
        yield from _literal_terms(head)
    else:
        for element in head.elements:
            yield from _literal_terms(element.literal)
            for condition in element.condition:
                yield from _literal_terms(condition)
    for literal in rule.body:
        yield from _literal_terms(literal)


def evaluate_ground_terms(program: Program, terms: Iterable[str]) -> list[list[Symbol]]:
    """Evaluate ground terms (given as clingo text) with clingo, under Π's ``#const``.

    Returns, for each term, its values (an interval has several, an undefined
    arithmetic term none). This is how the engine evaluates terms without a
    term evaluator of its own.
    """
    terms = list(terms)
    lines = [str(definition) for definition in program.definitions]
    lines += [f"__rl_v({index},{term})." for index, term in enumerate(terms)]
    control = clingo.Control(["--warn=none"])
    control.add("base", [], "\n".join(lines))
    control.ground([("base", [])])
    values: list[list[Symbol]] = [[] for _ in terms]
    for atom in control.symbolic_atoms.by_signature("__rl_v", 2):
        index, value = atom.symbol.arguments
        values[index.number].append(value)
    return values


def herbrand_universe(program: Program) -> frozenset[Symbol]:
    """HU(Π): the constants of the program, as documented in this module."""
    texts: set[str] = set()
    for rule in program.rules:
        arguments = plain_fact_arguments(rule)
        texts.update(map(str, _rule_terms(rule)) if arguments is None else arguments)
    universe: set[Symbol] = set()
    for values in evaluate_ground_terms(program, sorted(texts)):
        for value in values:
            universe.update(constants_of(value))
    return frozenset(universe)


def _has_foreign_character(text: str) -> bool:
    try:
        check_characters(text, "<term>")
    except ProgramSyntaxError:
        return True
    return False


def parse_domain(
    text: str, universe: frozenset[Symbol], parameter: str = "domain"
) -> frozenset[Symbol]:
    """Parse a comma-separated list of constants in clingo term syntax, D ⊆ HU(Π).

    ``parameter`` is the parameter the errors name (the CLI shows its flag).

    >>> from clingo import Function, Number
    >>> sorted(str(c) for c in parse_domain('a, 3, "x y"', frozenset(
    ...     [Function("a"), Number(3), clingo.String("x y"), Function("b")])))
    ['"x y"', '3', 'a']
    """
    if not text.strip():
        raise DomainError("the domain is empty (give at least one constant)", parameter=parameter)
    if _has_foreign_character(text):  # clingo's logger would panic on its message
        raise DomainError(
            f"cannot parse {text!a} as comma-separated constants (constants are ASCII; "
            "other characters may occur only in strings)",
            parameter=parameter,
        )
    try:
        parsed = clingo.parse_term(f"({text},)", logger=lambda _code, _message: None)
    except RuntimeError:
        raise DomainError(
            f"cannot parse '{text}' as comma-separated constants", parameter=parameter
        ) from None
    constants = list(parsed.arguments)
    for constant in constants:
        if not is_constant(constant):
            raise DomainError(f"'{constant}' is not a constant", parameter=parameter)
    outside = [c for c in constants if c not in universe]
    if outside:
        raise DomainError(
            f"{', '.join(map(str, outside))} not in HU(Π) = {describe_universe(universe)}",
            parameter=parameter,
        )
    return frozenset(constants)


def describe_universe(universe: frozenset[Symbol], limit: int = 30) -> str:
    """HU(Π) for an error message: listed when small, its size when large."""
    if len(universe) <= limit:
        return "{" + ", ".join(str(c) for c in sorted(universe)) + "}"
    return f"a set of {len(universe)} constants"
