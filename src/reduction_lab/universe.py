"""The universe a program's variables range over: HU(Π), or the terms clingo reaches.

The paper's HU(Π) (:mod:`reduction_lab.herbrand`) is the set of constants of the
program text. For a function-free program whose arithmetic creates no values it is
the right set: every value a variable can take in a rule instance whose body may hold
is a constant of the text. Arithmetic and compound terms break that: in
``num(1). num(X+1) :- num(X), X < 4.`` the variable ``X`` must take ``2`` and ``3``,
which the text does not contain, and grounding over HU(Π) loses ``num(3)`` and
``num(4)``.

The **reached universe** U(Π) is HU(Π) together with every value a variable takes in an
instance of a rule of the *positive relaxation* Π⁺ whose positive body lies in the
least model M of Π⁺, closed under constants (every constant inside a compound value is
in U(Π) too). Π⁺ drops the negative literals of every rule, turns every choice element
``a : C`` of a choice rule ``{...} :- B`` into the rule ``a :- C⁺, B⁺`` and drops
constraints' heads; clingo grounds Π⁺ (a positive program: its grounding is M) together
with one rule ``__rl_u(V) :- B⁺, builtins`` per variable ``V`` of each rule, whose
instances are the values.

Why Π|_U(Π) has clingo's answer sets (``docs/definitions.md`` gives the full
argument): let G be the instantiation of Π over all terms and R ⊆ G the instances whose
positive body lies in M. Every answer set of a program S ⊆ G lies in M (it is the least
model of a reduct of S, which is below the least model of Π⁺), and an instance outside
R has a positive body atom outside M, so it is satisfied by and never fires in any
interpretation inside M: every S with R ⊆ S ⊆ G has the answer sets of G, which are
clingo's. Π|_U(Π) in ``exact`` mode is such an S (each variable of an instance of R
takes a value of U(Π)); in ``clingo`` mode it is clingo's own grounding of Π (the
guard on U(Π) lets every value through that clingo's grounding can produce). U(Π) may
be larger than what clingo's grounding of Π itself reaches (clingo also drops
instances whose negative body is a fact), which the same argument allows.

>>> from reduction_lab.syntax import parse_program
>>> universe = program_universe(parse_program("num(1). num(X+1) :- num(X), X < 3."))
>>> [str(term) for term in sorted(universe.terms)], [str(t) for t in sorted(universe.extra)]
(['1', '2', '3'], ['2'])
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

import clingo
from clingo import Symbol, SymbolType, ast

from reduction_lab.errors import GroundingLimitError, ReductionLabError, clingo_error_line
from reduction_lab.herbrand import constants_of, herbrand_universe
from reduction_lab.limits import (
    DEFAULT_MAX_GROUND_RULES,
    STATEMENTS_PER_RULE,
    StatementLimit,
    StatementLimitPassed,
)
from reduction_lab.syntax import Program
from reduction_lab.syntax_rendering import plain_fact_arguments, variable_names

__all__ = [
    "Universe",
    "UniverseKind",
    "creates_values",
    "program_universe",
    "reached_terms",
]

_T = ast.ASTType
_VALUE = "__rl_u"


class UniverseKind(StrEnum):
    """Which universe the variables of Π range over when no D is given."""

    REACHED = "reached"
    """HU(Π) and the terms clingo's grounding reaches (the default)."""
    TEXT = "text"
    """HU(Π) as the paper defines it: the constants of the program text."""


@dataclass(frozen=True)
class Universe:
    """The universe chosen for Π: its terms, and HU(Π) (``text``) to compare with."""

    kind: UniverseKind
    terms: frozenset[Symbol]
    text: frozenset[Symbol]
    reached: frozenset[Symbol]

    @property
    def extra(self) -> frozenset[Symbol]:
        """The terms clingo reaches that the program text does not contain."""
        return self.reached - self.text

    def note(self, examples: int = 3) -> str | None:
        """One line saying the two universes differ and which one is used, or ``None``."""
        extra = sorted(self.extra)
        if not extra:
            return None
        shown = ", ".join(str(term) for term in extra[:examples])
        more = ", ..." if len(extra) > examples else ""
        terms = "term" if len(extra) == 1 else "terms"
        if self.kind == UniverseKind.REACHED:
            using = "grounding over it (--universe text for HU(Π) as the paper defines it)"
        else:
            using = "grounding over HU(Π) anyway (--universe text); answer sets may differ"
        return (
            f"note: the universe clingo reaches has {len(extra)} {terms} not in the "
            f"program text (e.g. {shown}{more}); {using}"
        )


def creates_values(program: Program) -> bool:
    """Whether Π's terms can make values its text lacks: a compound term, or arithmetic
    or an interval with a variable in it (ground arithmetic is counted by HU(Π))."""
    found = False

    class Finder(ast.Transformer):
        def visit_Function(self, node: ast.AST) -> ast.AST:
            nonlocal found
            found = found or bool(node.arguments)  # a compound term or a tuple
            return node

        def visit_SymbolicTerm(self, node: ast.AST) -> ast.AST:
            nonlocal found
            symbol = node.symbol
            found = found or (symbol.type == SymbolType.Function and bool(symbol.arguments))
            return node

        def _operation(self, node: ast.AST) -> ast.AST:
            nonlocal found
            found = found or bool(_variables([node]))
            return node

        visit_BinaryOperation = _operation
        visit_UnaryOperation = _operation
        visit_Interval = _operation

        def visit_SymbolicAtom(self, node: ast.AST) -> ast.AST:
            symbol = node.symbol
            if symbol.ast_type == _T.UnaryOperation:  # -p(...): the sign is no arithmetic
                symbol = symbol.argument
            if symbol.ast_type == _T.Function:  # the predicate itself is no term
                for argument in symbol.arguments:
                    self(argument)
            return node

    finder = Finder()
    for rule in program.rules:
        if plain_fact_arguments(rule) is None:  # a plain fact's constants make no values
            finder(rule)
            if found:
                return True
    for definition in program.definitions:
        finder(definition.value)
    return found


def _variables(nodes: list[ast.AST]) -> list[str]:
    """The named variables of ``nodes`` (not ``_``), in order of first occurrence."""
    return [name for name in variable_names(*nodes) if name != "_"]


def _positive(literals: list[ast.AST]) -> list[str]:
    """The literals of a body that stay in Π⁺: positive atoms and built-ins."""
    kept = []
    for literal in literals:
        if literal.sign != ast.Sign.NoSign and literal.atom.ast_type == _T.SymbolicAtom:
            continue
        kept.append(str(literal))
    return kept


def _body(parts: list[str]) -> str:
    return " :- " + ", ".join(parts) if parts else ""


def _relaxed_rules(rule: ast.AST) -> list[str]:
    """Π⁺'s rules for ``rule``, and the ``__rl_u(V)`` rules of its variables."""
    body = _positive(list(rule.body))
    head = rule.head
    global_variables = _variables(
        [literal for literal in rule.body if literal.sign == ast.Sign.NoSign]
    )
    lines = [f"{_VALUE}({name}){_body(body)}." for name in global_variables]
    if head.ast_type == _T.Aggregate:
        for element in head.elements:
            condition = _positive(list(element.condition))
            lines.append(f"{element.literal}{_body([*condition, *body])}.")
            local = [
                name
                for name in _variables([element.literal, *element.condition])
                if name not in global_variables
            ]
            lines += [f"{_VALUE}({name}){_body([*condition, *body])}." for name in local]
    elif head.ast_type == _T.Literal and head.atom.ast_type == _T.SymbolicAtom:
        lines.append(f"{head}{_body(body)}.")
        local = [name for name in _variables([head]) if name not in global_variables]
        lines += [f"{_VALUE}({name}){_body(body)}." for name in local]
    return lines


def reached_terms(program: Program, max_rules: int = DEFAULT_MAX_GROUND_RULES) -> frozenset[Symbol]:
    """The values the variables of Π take in the instances of Π⁺ whose positive body
    lies in Π⁺'s least model, with the constants inside them (see the module text).

    A least model that is infinite, or larger than the ground program may be
    (``p(f(X)) :- p(X).``), stops clingo's grounding after :data:`STATEMENTS_PER_RULE`
    statements per allowed rule: a :class:`GroundingLimitError`.
    """
    lines = [str(definition) for definition in program.definitions]
    for rule in program.rules:
        # a plain fact is its own relaxation, and has no variables
        lines += [str(rule)] if plain_fact_arguments(rule) is not None else _relaxed_rules(rule)
    messages: list[str] = []
    control = clingo.Control(["--warn=none"], logger=lambda _code, text: messages.append(text))
    control.register_observer(StatementLimit(STATEMENTS_PER_RULE * max_rules))
    try:
        control.add("base", [], "\n".join(lines))
        control.ground([("base", [])])
    except StatementLimitPassed:
        raise GroundingLimitError(
            f"the universe clingo's grounding reaches passed the limit of {max_rules} rules "
            f"(more than {STATEMENTS_PER_RULE} ground statements per rule in the least "
            "fixpoint of the program's positive part): a recursion through function terms "
            "or arithmetic that does not end, or a larger program; raise --max-ground-rules"
        ) from None
    except RuntimeError as error:
        fallback = f"clingo could not ground the positive relaxation of the program: {error}"
        raise ReductionLabError(clingo_error_line(messages, fallback)) from None
    terms: set[Symbol] = set()
    for atom in control.symbolic_atoms.by_signature(_VALUE, 1):
        value = atom.symbol.arguments[0]
        terms.add(value)
        terms.update(constants_of(value))
    return frozenset(terms)


def program_universe(
    program: Program,
    kind: UniverseKind = UniverseKind.REACHED,
    max_rules: int = DEFAULT_MAX_GROUND_RULES,
) -> Universe:
    """The universe of Π of the given kind, with HU(Π) and the reached terms beside it.

    For a program whose terms create no values (:func:`creates_values` is false) the
    reached universe is HU(Π) itself and clingo is not asked.
    """
    text = herbrand_universe(program)
    reached = text | reached_terms(program, max_rules) if creates_values(program) else text
    terms = reached if kind == UniverseKind.REACHED else text
    return Universe(kind, terms, text, reached)
