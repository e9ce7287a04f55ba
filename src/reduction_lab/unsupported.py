"""The constructs outside the fragment the theory engine handles, and why, in one table.

The fragment is the paper's (Section "Answer Set Programming with Variables": normal rules,
then choice rules, Section "ASP Encoding"). The constructs of
:data:`reduction_lab.syntax.TRANSLATED` (aggregates, conditional literals, ``not not``,
``#external``, ...) are accepted through clingo's grounding and a translation into normal
rules (:mod:`reduction_lab.grounding.translate`) and have no row here;
:mod:`reduction_lab.syntax`, :mod:`reduction_lab.grounding` and the translation refuse
everything else through :func:`refusal`, so every refusal reads the same,
``WHERE: CONSTRUCT is not supported: REASON``.

>>> print(refusal(Construct.SCRIPT, shown="#script (python)").message)
#script (python) is not supported: the engine runs no embedded code
"""

from __future__ import annotations

from collections.abc import Mapping
from enum import StrEnum

from reduction_lab.errors import SourceLocation, UnsupportedConstructError

__all__ = ["UNSUPPORTED", "Construct", "refusal"]


class Construct(StrEnum):
    """A construct of clingo's language, by the name its refusal gives it."""

    DISJUNCTION = "disjunctive head"
    HEAD_AGGREGATE = "head aggregate (other than a choice)"
    BODY_AGGREGATE = "body aggregate"
    CONDITIONAL_LITERAL = "conditional literal in a rule body"
    THEORY_ATOM = "theory atom"
    THEORY_DEFINITION = "#theory"
    EXTERNAL = "#external"
    SCRIPT = "#script"
    SCRIPT_CALL = "script function call"
    OPTIMISATION = "optimisation statement (#minimize or weak constraint)"
    HEURISTIC = "#heuristic"
    EDGE = "#edge"
    PROJECT = "#project"
    DEFINED = "#defined"
    PROGRAM_PART = "program part"
    NEGATED_HEAD = "default negation in a rule head"
    TRUE_HEAD = "#true in a rule head"
    NOT_EQUAL_BOUND = "choice bound with '!='"
    NON_ATOM_ELEMENT = "choice element other than an atom"
    DOUBLE_NEGATION = "double negation 'not not'"
    DEEP_TERM = "term nested deeper than the engine's limit"
    ANONYMOUS_IN_NEGATIVE = "anonymous variable '_' in a negative literal"
    UNDECIDED_CONDITION = "choice element condition not decided at grounding time"
    NON_ATOM = "term used as an atom"
    OTHER = "construct"


_DIRECTIVE = "a solver directive the engine's three semantics do not share"

UNSUPPORTED: Mapping[Construct, str] = {
    Construct.DISJUNCTION: (
        "a disjunctive program with a head cycle is Σ₂ᴾ-complete and has no polynomial "
        "translation into normal rules; only head-cycle-free disjunction is shifted"
    ),
    Construct.THEORY_ATOM: "theory atoms need a theory solver outside the engine",
    Construct.THEORY_DEFINITION: "theory atoms need a theory solver outside the engine",
    Construct.SCRIPT: "the engine runs no embedded code",
    Construct.SCRIPT_CALL: "the engine runs no embedded code",
    Construct.EDGE: _DIRECTIVE,
    Construct.DEEP_TERM: "the engine's term walkers recurse",
    Construct.ANONYMOUS_IN_NEGATIVE: (
        "clingo projects it away, which is not an instantiation over D; name the variable "
        "and bind it"
    ),
    Construct.UNDECIDED_CONDITION: "only domain predicates may occur in conditions",
    Construct.NON_ATOM: "an atom is a predicate applied to terms",
    Construct.OTHER: "it is outside the engine's fragment (docs/definitions.md)",
}
"""Each unsupported construct and why: the one place a refusal's reason is written."""


def refusal(
    construct: Construct, location: SourceLocation | None = None, shown: str | None = None
) -> UnsupportedConstructError:
    """The error refusing ``construct`` at ``location``; ``shown`` names it more precisely
    (``program part '#program step'``) than the table does."""
    reason = UNSUPPORTED.get(construct, UNSUPPORTED[Construct.OTHER])
    name = shown if shown is not None else str(construct)
    return UnsupportedConstructError(f"{name} is not supported: {reason}", location)
