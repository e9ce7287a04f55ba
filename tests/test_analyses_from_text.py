"""The analyses of a program read plain facts and variables from clingo's rendering of
the syntax tree: the same results as walking the tree.

``syntax_rendering.plain_fact_arguments`` lets HU(Π), function-freeness, value creation, the
positive relaxation and the rule plans skip the ``clingo.ast`` walk of a fact
``p(c1,...,ck).``: the tests run each analysis with that shortcut and with it disabled
(every rule walked) and compare. ``syntax_rendering.variable_names`` is held to a walk that
visits every ``Variable``."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import replace

import pytest
from clingo import ast
from hypothesis import example, given, seed, settings
from hypothesis import strategies as st

from reduction_lab import herbrand, universe
from reduction_lab.generators import program_texts
from reduction_lab.grounding import compile as compiled
from reduction_lab.grounding import plan as planned
from reduction_lab.syntax import parse_program
from reduction_lab.syntax_rendering import plain_fact_arguments, variable_names

TRICKY = (
    # constants, numbers, 0-ary facts, primes in names
    "e(1,2). obj(o1). p. a'(b). q(X) :- e(X,Y), obj(Y).",
    # a #const standing for a constant, a number and a compound term
    "#const n=3. #const m=f(1). w(n). v(m). u(k). r(X) :- w(X).",
    # not plain: negative numbers, strings, intervals, pools, compound arguments, -p
    's(-1). t(1..3). u("x,y"). x(a;b). v(f(a)). -n(a). h(at(o,l),0). p(X+1) :- s(X).',
    # tuples, the empty one too, and a #const inside a compound term
    "#const n=2. t((a,b)). e(()). g(f(n),(1,())). r(X) :- t(X).",
    "e(()). p(a).",
    # arithmetic only in rules
    "num(1). num(X+1) :- num(X), X < 4. big(X) :- num(X), X > 2.",
    # facts only
    "e(a,b). e(b,c). e(c,a).",
)


@contextmanager
def walked() -> Iterator[None]:
    """Every rule walked: the shortcut reports no rule as a plain fact."""
    patch = pytest.MonkeyPatch()
    for module in (herbrand, universe, compiled, planned):
        patch.setattr(module, "plain_fact_arguments", lambda _rule: None)
    try:
        yield
    finally:
        patch.undo()


def analyses(text: str) -> tuple[object, ...]:
    program = parse_program(text)
    values = universe.creates_values(program)
    plans = [planned.plan_rule(index, rule) for index, rule in enumerate(program.rules)]
    return (
        herbrand.herbrand_universe(program),
        compiled.is_function_free(program),
        values,
        universe.reached_terms(program) if values else None,
        [repr(replace(plan, source=str(plan.source), head=str(plan.head))) for plan in plans],
    )


def test_the_shortcut_sees_only_plain_facts() -> None:
    rules = parse_program(TRICKY[0] + " " + TRICKY[2]).rules
    kinds = {str(rule): plain_fact_arguments(rule) for rule in rules}
    assert kinds["e(1,2)."] == ("1", "2")
    assert kinds["obj(o1)."] == ("o1",)
    assert kinds["p."] == ()
    assert kinds["a'(b)."] == ("b",)
    assert kinds["x(a)."] == ("a",) and kinds["x(b)."] == ("b",)  # a pool, expanded
    for text in ("s(-1).", "t((1..3)).", 'u("x,y").', "v(f(a)).", "-n(a).", "h(at(o,l),0)."):
        assert kinds[text] is None, text
    assert kinds["q(X) :- e(X,Y); obj(Y)."] is None  # clingo prints bodies with ";"


@pytest.mark.parametrize("text", TRICKY)
def test_tricky_programs_give_the_same_analyses(text: str) -> None:
    fast = analyses(text)
    with walked():
        assert analyses(text) == fast


@seed(4711)
@settings(max_examples=60, deadline=None)
@given(program_texts(max_rules=6), st.sampled_from(["", "n(1). n(2). m(f(1)). k(-2)."]))
@example("p(a). q(X) :- p(X).", "")
@example("p(1). p(X+1) :- p(X), X < 3.", "")
def test_generated_programs_give_the_same_analyses(text: str, facts: str) -> None:
    program_text = f"{facts} {text}"
    fast = analyses(program_text)
    with walked():
        assert analyses(program_text) == fast


def walked_variables(node: ast.AST) -> list[str]:
    """The variables of ``node`` by a walk of its tree, in the order visited."""
    names: list[str] = []

    class Collector(ast.Transformer):
        def visit_Variable(self, variable: ast.AST) -> ast.AST:
            if variable.name not in names:
                names.append(variable.name)
            return variable

    Collector()(node)
    return names


VARIABLE_CASES = (
    'p(X,"Y") :- q(X,_,Z_1), not r(a_B).',
    'p(X) :- q(X, "a\\"B\\" C"), r(Y).',
    "a :- #count { X,Y : p(X,Y) } > N, n(N), _X = 1.",
    "{ q(X) : p(X,Y), not r(Y) } 2 :- s(Z), Z' = Z + 1, t(Z').",
    "p(X+1) :- p(X), X < 3, not q(f(X,Y)), r(Y).",
    "-p(X) :- q(X), X != a.",
    "p(1..N) :- n(N).",
    "p(a).",
)


@pytest.mark.parametrize("text", VARIABLE_CASES)
def test_variable_names_are_the_walks(text: str) -> None:
    for rule in parse_program(text).rules:
        assert sorted(variable_names(rule)) == sorted(walked_variables(rule)), str(rule)


@seed(1213)
@settings(max_examples=60, deadline=None)
@given(program_texts(max_rules=6))
def test_variable_names_of_generated_rules_are_the_walks(text: str) -> None:
    for rule in parse_program(text).rules:
        assert sorted(variable_names(rule)) == sorted(walked_variables(rule)), str(rule)
