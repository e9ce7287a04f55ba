"""Random normal programs with variables, safe by construction.

A generated program has a few predicates of arity 0 to ``max_arity``, a few
constants (``a``, ``b``, ...), facts, normal rules and integrity constraints
with default negation and built-in comparisons. Every variable of a rule occurs
in a positive body atom, so every program is *safe* in the paper's sense
(Section "Answer Set Programming with Variables") and clingo accepts it.

Three biases are available (``ProgramShape.bias``):

``uniform``
    every predicate is equally likely everywhere;
``positive``
    heads re-use predicates of positive bodies (``p(X) :- p(Y), e(X,Y).``),
    so that G_Π has non-trivial strongly connected components (loops);
``negative``
    negative literals name the heads of other rules and heads the negated
    predicates of earlier rules (``p(X) :- d(X), not q(X). q(X) :- d(X), not p(X).``),
    which yields even negative cycles and so many answer sets.

The same construction serves two callers: :func:`random_program` (a plain
function of a seed, for the CLI and benchmarks) and the hypothesis strategies
:func:`programs`, :func:`program_texts` and :func:`program_specs` (for tests).
Every choice shrinks to its simplest value (fewer rules, fewer literals, arity
0, the first constant, no negation), so hypothesis reduces a failing program to
a few short rules.

This module is the entry point; the parts live in
:mod:`~reduction_lab.generators.specs` (the program as a value),
:mod:`~reduction_lab.generators.shapes` (the size parameters and presets) and
:mod:`~reduction_lab.generators.construction` (the construction against a
:class:`~reduction_lab.generators.choices.Chooser`); their public names are
re-exported here.

>>> spec = random_spec(3)
>>> spec == random_spec(3)
True
>>> from reduction_lab.syntax import parse_program
>>> parse_program(spec.text()).rules == spec.program().rules
True
"""

from __future__ import annotations

from hypothesis import strategies as st

from reduction_lab.generators.choices import DrawChooser, RandomChooser
from reduction_lab.generators.construction import build_program
from reduction_lab.generators.shapes import (
    BIASES,
    COMPARISON_OPERATORS,
    CONSTANT_NAMES,
    EXTENSIONAL_NAMES,
    INTENSIONAL_NAMES,
    NEGATIVE_CYCLES,
    POSITIVE_LOOPS,
    SHAPES,
    SMALL,
    VARIABLE_NAMES,
    Bias,
    ProgramShape,
    resolve_shape,
)
from reduction_lab.generators.specs import Atom, Comparison, ProgramSpec, Rule
from reduction_lab.syntax import Program

__all__ = [
    "BIASES",
    "COMPARISON_OPERATORS",
    "CONSTANT_NAMES",
    "EXTENSIONAL_NAMES",
    "INTENSIONAL_NAMES",
    "NEGATIVE_CYCLES",
    "POSITIVE_LOOPS",
    "SHAPES",
    "SMALL",
    "VARIABLE_NAMES",
    "Atom",
    "Bias",
    "Comparison",
    "ProgramShape",
    "ProgramSpec",
    "Rule",
    "build_program",
    "program_specs",
    "program_texts",
    "programs",
    "random_program",
    "random_program_text",
    "random_spec",
]


# --- the two front ends: a function of a seed, and hypothesis strategies ------------------


def random_spec(
    seed: int, shape: ProgramShape | str | None = None, **overrides: object
) -> ProgramSpec:
    """The random program of a seed (same seed and shape, same program)."""
    return build_program(RandomChooser.from_seed(seed), resolve_shape(shape, overrides))


def random_program(
    seed: int, shape: ProgramShape | str | None = None, **overrides: object
) -> Program:
    """The random program of a seed, parsed (``overrides`` change :class:`ProgramShape` fields)."""
    return random_spec(seed, shape, **overrides).program(f"<seed {seed}>")


def random_program_text(
    seed: int, shape: ProgramShape | str | None = None, **overrides: object
) -> str:
    """The random program of a seed, in clingo syntax."""
    return random_spec(seed, shape, **overrides).text()


@st.composite
def _specs(draw: st.DrawFn, shape: ProgramShape) -> ProgramSpec:
    return build_program(DrawChooser(draw), shape)


def program_specs(
    shape: ProgramShape | str | None = None, **overrides: object
) -> st.SearchStrategy[ProgramSpec]:
    """Hypothesis strategy for :class:`ProgramSpec` (readable in failure reports)."""
    return _specs(resolve_shape(shape, overrides))


def program_texts(
    shape: ProgramShape | str | None = None, **overrides: object
) -> st.SearchStrategy[str]:
    """Hypothesis strategy for program texts in clingo syntax."""
    return program_specs(shape, **overrides).map(ProgramSpec.text)


def programs(
    shape: ProgramShape | str | None = None, **overrides: object
) -> st.SearchStrategy[Program]:
    """Hypothesis strategy for parsed programs (:class:`reduction_lab.syntax.Program`).

    ``shape`` is a :class:`ProgramShape`, or one of ``"uniform"``, ``"positive"``,
    ``"negative"``; keyword arguments override its fields, e.g.
    ``programs("positive", max_rules=6)``.
    """
    return program_specs(shape, **overrides).map(ProgramSpec.program)
