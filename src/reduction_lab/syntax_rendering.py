"""What the analyses of a program read from clingo's rendering of a syntax-tree node.

Walking a ``clingo.ast`` tree costs a cffi call per attribute, and the analyses that
decide a program's universe and guard (HU(Π), function-freeness, whether its terms create
values, the positive relaxation Π⁺) walk every statement. Two things they need are read
from the node's text instead, one call: whether a rule is a fact ``p(c1,...,ck).`` of
constants (most statements are, an instance's data) and which variables a node has.
``tests/test_analyses_from_text.py`` holds both to walks of the tree.

>>> from reduction_lab.syntax import parse_program
>>> [plain_fact_arguments(r) for r in parse_program("e(1,2). p. q(X) :- e(X,1).").rules]
[('1', '2'), (), None]
"""

from __future__ import annotations

import re

from clingo import ast

__all__ = ["plain_fact_arguments", "variable_names"]

_PLAIN_FACT = re.compile(
    r"[a-z][A-Za-z0-9_']*"
    r"(?:\((?P<arguments>(?:[a-z][A-Za-z0-9_']*|[0-9]+)(?:,(?:[a-z][A-Za-z0-9_']*|[0-9]+))*)\))?\."
)

_STRING_CONSTANT = re.compile(r'"(?:[^"\\]|\\.)*"')
_VARIABLE = re.compile(r"(?<![A-Za-z0-9_'])(?:_*[A-Z][A-Za-z0-9_']*|_(?![A-Za-z0-9_']))")


def variable_names(*nodes: ast.AST) -> list[str]:
    """The variables of syntax-tree nodes, ``_`` included, in order of first occurrence.

    Read from clingo's rendering of each node (one call, where a walk of the tree costs a
    cffi call per attribute): a variable is a token ``_*[A-Z]['A-Za-z0-9_]*`` or ``_``, as
    clingo's lexer reads one, outside string constants.

    >>> from reduction_lab.syntax import parse_program
    >>> rule = parse_program('p(X,"Y") :- q(X,_,Z_1), not r(a_B).').rules[0]
    >>> variable_names(rule)
    ['X', '_', 'Z_1']
    """
    texts = (_STRING_CONSTANT.sub('""', str(node)) for node in nodes)
    return list(dict.fromkeys(name for text in texts for name in _VARIABLE.findall(text)))


def plain_fact_arguments(rule: ast.AST) -> tuple[str, ...] | None:
    """The arguments, as clingo text, of a fact ``p(c1,...,ck).`` whose arguments are
    constants or non-negative integers; ``None`` for any other rule.

    Most of a program's statements are such facts (an instance's data). The analyses of a
    program (HU(Π), function-freeness, whether terms create values, the positive
    relaxation) read them from clingo's rendering of the rule, one call, instead of walking
    its syntax tree through ``clingo.ast``, a cffi call per attribute.
    """
    match = _PLAIN_FACT.fullmatch(str(rule))
    if match is None:
        return None
    arguments = match.group("arguments")
    return tuple(arguments.split(",")) if arguments else ()
