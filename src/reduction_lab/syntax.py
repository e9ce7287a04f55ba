"""Programs with variables: parsing clingo syntax and checking the supported fragment.

A :class:`Program` is the paper's Π (Section "Answer Set Programming with
Variables"): a set of rules with variables, read from one or more files in
clingo syntax. The fragment is

* facts, normal rules and integrity constraints, with default negation ``not``;
* built-in comparisons (``X != Y``, ``X < Y``, ``Y = X+1``) and arithmetic terms;
* intervals (``0..tmax``) and pools (``p(a;b)``), ``#const`` definitions;
* choice rules ``l { a(X) : d(X); b } u :- body.`` with optional bounds;
* classical negation ``-p(X)`` (an atom of its own, with the implicit
  constraint ``:- p(X), -p(X).``);
* ``#show`` (read for programs outside the fragment, below; ignored inside it: the engine
  then works on all atoms).

Programs are UTF-8 text. clingo's identifiers are ASCII, so a non-ASCII character
outside a string or a comment (``p(été).``) is refused, as clingo refuses it, with a
:class:`~reduction_lab.errors.ProgramSyntaxError` at its ``file:line:column`` (columns
count bytes, as clingo's do); so are bytes that are not UTF-8. Terms may be nested at
most :data:`MAX_TERM_DEPTH` deep (``f(f(...))``): the engine's term walkers recurse.

The constructs of :data:`TRANSLATED` (aggregates, conditional literals, disjunction,
``not not``, ``#true``/``not`` in heads, ``#external``, ``#minimize``, ``#heuristic``,
``#project``, ``#program`` parts) make the program *extended*: it is accepted, its
:attr:`Program.extensions` name them, and it is grounded by clingo and translated into
normal and choice rules (:mod:`reduction_lab.grounding.translate`). The rest (theory
atoms, ``#theory``, ``#script``, ``@``-functions, ``#edge``) is refused with an
:class:`~reduction_lab.errors.UnsupportedConstructError`,
``file:line:column: CONSTRUCT is not supported: REASON``, the construct and its reason
taken from the one table :data:`reduction_lab.unsupported.UNSUPPORTED`. ``#defined``
only silences clingo's warnings and is skipped.

>>> program = parse_program("f(a). f(b). g(a,b). :- g(X,Y), f(X), f(Y).")
>>> [str(rule) for rule in program.rules]
['f(a).', 'f(b).', 'g(a,b).', '#false :- g(X,Y); f(X); f(Y).']
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from clingo import ast
from clingo.core import MessageCode

from reduction_lab.errors import (
    ProgramSyntaxError,
    ReductionLabError,
    SourceLocation,
)
from reduction_lab.source_text import check_characters, decode_program
from reduction_lab.unsupported import Construct, refusal

__all__ = [
    "MAX_TERM_DEPTH",
    "TRANSLATED",
    "Program",
    "check_characters",
    "check_depth",
    "decode_program",
    "load_program",
    "location_of",
    "parse_program",
]

_T = ast.ASTType

MAX_TERM_DEPTH = 100
"""How deeply terms may be nested (``f(f(a))`` is 2 deep); deeper terms are refused."""

# Term nodes: nesting these is what MAX_TERM_DEPTH counts.
_TERM_TYPES = frozenset({_T.Function, _T.UnaryOperation, _T.BinaryOperation, _T.Interval, _T.Pool})

# clingo's messages look like "<file>:3:5-7: error: syntax error, unexpected ..."
_CLINGO_MESSAGE = re.compile(
    r"^(?P<file>.*?):(?P<line>\d+):(?P<column>\d+)(?:-\d+(?::\d+)?)?:\s*"
    r"(?P<kind>error|warning|info):\s*(?P<text>.*)$",
    re.DOTALL,
)


TRANSLATED = frozenset(
    {
        Construct.DISJUNCTION,
        Construct.HEAD_AGGREGATE,
        Construct.BODY_AGGREGATE,
        Construct.CONDITIONAL_LITERAL,
        Construct.EXTERNAL,
        Construct.OPTIMISATION,
        Construct.HEURISTIC,
        Construct.PROJECT,
        Construct.PROGRAM_PART,
        Construct.NEGATED_HEAD,
        Construct.TRUE_HEAD,
        Construct.NOT_EQUAL_BOUND,
        Construct.NON_ATOM_ELEMENT,
        Construct.DOUBLE_NEGATION,
    }
)
"""The constructs outside the fragment that the engine accepts through clingo's grounding
and the translation of :mod:`reduction_lab.grounding.translate`."""


@dataclass(frozen=True)
class Program:
    """A program with variables: its rules and ``#const`` definitions.

    ``rules`` holds clingo AST ``Rule`` nodes with pools already expanded
    (``p(a;b).`` becomes two rules), in source order. ``definitions`` holds the
    ``#const`` statements; clingo applies them when it grounds. ``statements`` is every
    statement as parsed (what clingo grounds for an extended program), ``extensions`` the
    first place each construct of :data:`TRANSLATED` occurs (empty inside the fragment)
    and ``parts`` the ``#program`` parts other than ``base`` (name, arity).
    """

    rules: tuple[ast.AST, ...]
    definitions: tuple[ast.AST, ...]
    sources: tuple[str, ...]
    statements: tuple[ast.AST, ...] = ()
    extensions: tuple[tuple[Construct, SourceLocation], ...] = ()
    parts: frozenset[tuple[str, int]] = frozenset()
    has_show: bool = False
    """Whether the program has ``#show`` statements (applied only to extended programs)."""

    @property
    def extended(self) -> bool:
        """Whether the program uses a construct outside the fragment (:data:`TRANSLATED`)."""
        return bool(self.extensions)

    def describe_extensions(self) -> str:
        """The constructs that make the program extended, each at its first place."""
        return ", ".join(f"{construct} ({where})" for construct, where in self.extensions)

    def text(self) -> str:
        """The program in clingo syntax (definitions first)."""
        return "\n".join(str(statement) for statement in (*self.definitions, *self.rules))

    def __str__(self) -> str:
        return self.text()


def location_of(node: ast.AST) -> SourceLocation:
    """The begin position of an AST node."""
    begin = node.location.begin
    return SourceLocation(begin.filename, begin.line, begin.column)


def parse_program(text: str, name: str = "<string>") -> Program:
    """Parse a program given as text; ``name`` is used in error locations."""
    check_characters(text, name)
    return _parse([(name, text)])


def check_depth(statement: ast.AST, name: str | None = None) -> None:
    """Refuse terms nested deeper than :data:`MAX_TERM_DEPTH` (walked without recursion).

    ``name`` replaces clingo's ``<string>`` in the error's location.
    """
    stack: list[tuple[ast.AST, int]] = [(statement, 0)]
    while stack:
        node, depth = stack.pop()
        if node.ast_type in _TERM_TYPES:
            depth += 1
            if depth > MAX_TERM_DEPTH:
                location = location_of(node)
                if name is not None and location.filename == "<string>":
                    location = SourceLocation(name, location.line, location.column)
                raise refusal(
                    Construct.DEEP_TERM, location, f"a term nested more than {MAX_TERM_DEPTH} deep"
                )
        if node.ast_type == _T.SymbolicAtom:  # the predicate is not a term
            depth -= 1
        for key in node.keys():  # noqa: SIM118 (a clingo AST node, not a dict)
            value = getattr(node, key)
            if isinstance(value, ast.AST):
                stack.append((value, depth))
            elif isinstance(value, ast.ASTSequence):
                stack.extend((item, depth) for item in value)


def load_program(paths: Sequence[str | Path]) -> Program:
    """Read one or more files as one program (clingo's ``#include`` is honoured)."""
    if not paths:
        raise ReductionLabError("no program file given")
    for path in paths:
        if not Path(path).is_file():
            raise ReductionLabError(f"{path}: no such file")
    statements: list[ast.AST] = []
    for path in paths:  # one at a time: clingo would not keep the files' order
        check_characters(decode_program(_read_bytes(path), str(path)), str(path))
        messages: list[str] = []
        try:
            ast.parse_files(
                [str(path)],
                statements.append,
                logger=_collect_into(messages),
                message_limit=1,
            )
        except RuntimeError:
            raise _syntax_error(messages, str(path)) from None
    return _build(statements, tuple(str(path) for path in paths))


def _read_bytes(path: str | Path) -> bytes:
    try:
        return Path(path).read_bytes()
    except OSError as error:
        raise ReductionLabError(f"{path}: cannot read ({error.strerror})") from None


def _collect_into(messages: list[str]) -> Callable[[MessageCode, str], None]:
    """A clingo logger that appends each message to ``messages``."""

    def log(_code: MessageCode, message: str) -> None:
        messages.append(message)

    return log


def _parse(sources: Iterable[tuple[str, str]]) -> Program:
    statements: list[ast.AST] = []
    names = []
    for name, text in sources:
        names.append(name)
        messages: list[str] = []
        collected: list[ast.AST] = []
        try:
            ast.parse_string(
                text,
                collected.append,
                logger=_collect_into(messages),
                message_limit=1,
            )
        except RuntimeError:
            raise _syntax_error(messages, name) from None
        for statement in collected:
            check_depth(statement, name)
        statements.extend(_rename_locations(statement, name) for statement in collected)
    return _build(statements, tuple(names))


def _rename_locations(node: ast.AST, name: str) -> ast.AST:
    """clingo reports text input as "<string>"; put the caller's name in every location."""
    if name == "<string>":
        return node
    changes: dict[str, ast.ASTUpdate] = {}
    for key in node.keys():  # noqa: SIM118 (a clingo AST node, not a dict)
        value = getattr(node, key)
        if key == "location":
            changes[key] = ast.Location(
                ast.Position(name, value.begin.line, value.begin.column),
                ast.Position(name, value.end.line, value.end.column),
            )
        elif isinstance(value, ast.AST):
            changes[key] = _rename_locations(value, name)
        elif isinstance(value, ast.ASTSequence):
            changes[key] = [_rename_locations(item, name) for item in value]
    return node.update(**changes)


class _Extended(Exception):
    """Raised by the checks at a construct of :data:`TRANSLATED` (the statement is kept)."""

    def __init__(self, construct: Construct, location: SourceLocation) -> None:
        super().__init__(str(construct))
        self.construct = construct
        self.location = location


def _outside(construct: Construct, location: SourceLocation, shown: str | None = None) -> Exception:
    """The exception for a construct outside the fragment: translated, or refused."""
    if construct in TRANSLATED:
        return _Extended(construct, location)
    return refusal(construct, location, shown)


_STATEMENT_CONSTRUCTS = {
    _T.External: Construct.EXTERNAL,
    _T.Minimize: Construct.OPTIMISATION,
    _T.Heuristic: Construct.HEURISTIC,
    _T.ProjectAtom: Construct.PROJECT,
    _T.ProjectSignature: Construct.PROJECT,
}


def _build(statements: list[ast.AST], names: tuple[str, ...]) -> Program:
    rules: list[ast.AST] = []
    definitions: list[ast.AST] = []
    extensions: dict[Construct, SourceLocation] = {}
    parts: set[tuple[str, int]] = set()
    has_show = False
    for statement in statements:
        check_depth(statement)
        kind = statement.ast_type
        try:
            if kind == _T.Rule:
                _check_rule(statement)
                rules.extend(statement.unpool())
            elif kind == _T.Definition:
                definitions.append(statement)
            elif kind == _T.Program:
                if statement.name != "base" or len(statement.parameters) > 0:
                    parts.add((statement.name, len(statement.parameters)))
                    raise _Extended(Construct.PROGRAM_PART, location_of(statement))
            elif kind in _STATEMENT_CONSTRUCTS:
                _check_untranslatable(statement)
                raise _Extended(_STATEMENT_CONSTRUCTS[kind], location_of(statement))
            elif kind in (_T.ShowSignature, _T.ShowTerm):
                _check_untranslatable(statement)
                has_show = True
            elif kind == _T.Defined or kind == getattr(_T, "Comment", None):
                _check_untranslatable(statement)
            else:
                raise _refuse(statement, statement)
        except _Extended as found:
            extensions.setdefault(found.construct, found.location)
            _check_untranslatable(statement)
            if kind == _T.Rule:
                rules.extend(statement.unpool())
    return Program(
        tuple(rules),
        tuple(definitions),
        names,
        tuple(statements),
        tuple(extensions.items()),
        frozenset(parts),
        has_show,
    )


def _check_untranslatable(statement: ast.AST) -> None:
    """Refuse what no translation covers anywhere in a statement: theory atoms and
    ``@``-function calls."""
    stack = [statement]
    while stack:
        node = stack.pop()
        if node.ast_type == _T.TheoryAtom:
            raise refusal(Construct.THEORY_ATOM, location_of(node))
        if node.ast_type == _T.Function and node.external:
            raise refusal(
                Construct.SCRIPT_CALL, location_of(node), f"script function call '@{node.name}'"
            )
        for key in node.keys():  # noqa: SIM118 (a clingo AST node, not a dict)
            value = getattr(node, key)
            if isinstance(value, ast.AST):
                stack.append(value)
            elif isinstance(value, ast.ASTSequence):
                stack.extend(value)


def _syntax_error(messages: list[str], name: str) -> ProgramSyntaxError:
    for message in messages:
        match = _CLINGO_MESSAGE.match(message.strip())
        if match:
            filename = name if match["file"] == "<string>" else match["file"]
            location = SourceLocation(filename, int(match["line"]), int(match["column"]))
            return ProgramSyntaxError(match["text"].strip(), location)
    detail = messages[0].strip() if messages else "syntax error"
    return ProgramSyntaxError(f"{name}: {detail}")


_CONSTRUCTS = {
    "External": Construct.EXTERNAL,
    "Script": Construct.SCRIPT,
    "Minimize": Construct.OPTIMISATION,
    "Heuristic": Construct.HEURISTIC,
    "Edge": Construct.EDGE,
    "ProjectAtom": Construct.PROJECT,
    "ProjectSignature": Construct.PROJECT,
    "Defined": Construct.DEFINED,
    "TheoryDefinition": Construct.THEORY_DEFINITION,
    "Disjunction": Construct.DISJUNCTION,
    "HeadAggregate": Construct.HEAD_AGGREGATE,
    "BodyAggregate": Construct.BODY_AGGREGATE,
    "Aggregate": Construct.BODY_AGGREGATE,
    "ConditionalLiteral": Construct.CONDITIONAL_LITERAL,
    "TheoryAtom": Construct.THEORY_ATOM,
}
"""The construct of each clingo AST node type outside the fragment."""


def _refuse(node: ast.AST, at: ast.AST, where: str = "") -> Exception:
    """The refusal of ``node``'s construct at ``at``'s location (``where``: "in a rule
    head" for a node that is refused there only), or its translation."""
    name = str(node.ast_type).split(".")[-1]
    construct = _CONSTRUCTS.get(name, Construct.OTHER)
    shown = f"{name if construct is Construct.OTHER else construct}{where}"
    return _outside(construct, location_of(at), shown)


def _check_rule(rule: ast.AST) -> None:
    head = rule.head
    if head.ast_type == _T.Literal:
        if head.sign != ast.Sign.NoSign:
            raise _outside(Construct.NEGATED_HEAD, location_of(head))
        if head.atom.ast_type not in (_T.SymbolicAtom, _T.BooleanConstant):
            raise _refuse(head.atom, head, " in a rule head")
        if head.atom.ast_type == _T.BooleanConstant and head.atom.value:
            raise _outside(Construct.TRUE_HEAD, location_of(head))
        if head.atom.ast_type == _T.SymbolicAtom:
            _check_terms(head.atom)
    elif head.ast_type == _T.Aggregate:
        for guard in (head.left_guard, head.right_guard):
            if guard is not None:
                if guard.comparison == ast.ComparisonOperator.NotEqual:
                    raise _outside(Construct.NOT_EQUAL_BOUND, location_of(head))
                _check_terms(guard.term)
        for element in head.elements:
            literal = element.literal
            if literal.sign != ast.Sign.NoSign or literal.atom.ast_type != _T.SymbolicAtom:
                raise _outside(Construct.NON_ATOM_ELEMENT, location_of(literal))
            _check_terms(literal.atom)
            for condition in element.condition:
                _check_body_literal(condition)
    else:
        raise _refuse(head, head)
    for literal in rule.body:
        _check_body_literal(literal)


def _check_body_literal(literal: ast.AST) -> None:
    if literal.ast_type != _T.Literal:
        raise _refuse(literal, literal)
    atom = literal.atom
    if literal.sign == ast.Sign.DoubleNegation:
        raise _outside(Construct.DOUBLE_NEGATION, location_of(literal))
    if atom.ast_type == _T.SymbolicAtom or atom.ast_type == _T.Comparison:
        _check_terms(atom)
    elif atom.ast_type == _T.BooleanConstant:
        return
    else:
        raise _refuse(atom, literal)


def _check_terms(node: ast.AST) -> None:
    class Checker(ast.Transformer):
        def visit_Function(self, term: ast.AST) -> ast.AST:
            if term.external:
                raise refusal(
                    Construct.SCRIPT_CALL, location_of(term), f"script function call '@{term.name}'"
                )
            return term.update(**self.visit_children(term))

    Checker()(node)
