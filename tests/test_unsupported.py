"""Every construct outside the fragment is refused in one form,
``file:line:col: CONSTRUCT is not supported: REASON``, its reason from the one table."""

from __future__ import annotations

import re

import pytest

from reduction_lab.errors import UnsupportedConstructError
from reduction_lab.grounding import ground
from reduction_lab.syntax import parse_program
from reduction_lab.unsupported import UNSUPPORTED, Construct

PROGRAMS = {
    Construct.DISJUNCTION: "a ; b.",
    Construct.HEAD_AGGREGATE: "#sum { 1 : a } >= 1.",
    Construct.BODY_AGGREGATE: "a :- #count { X : p(X) } > 1.",
    Construct.CONDITIONAL_LITERAL: "p :- q : r.",
    Construct.THEORY_ATOM: "a :- &diff { x } <= 1.",
    Construct.THEORY_DEFINITION: "#theory t { }.",
    Construct.EXTERNAL: "#external e.",
    Construct.SCRIPT: "#script (python)\n#end.",
    Construct.SCRIPT_CALL: "p :- @f(1) = 1.",
    Construct.OPTIMISATION: "#minimize { 1,X : p(X) }.",
    Construct.HEURISTIC: "#heuristic a. [1,level]",
    Construct.EDGE: "#edge (a,b).",
    Construct.PROJECT: "#project a/0.",
    Construct.DEFINED: "#defined p/1.",
    Construct.PROGRAM_PART: "#program step(t).",
    Construct.NEGATED_HEAD: "not a.",
    Construct.TRUE_HEAD: "#true.",
    Construct.NOT_EQUAL_BOUND: "{ a } != 1.",
    Construct.NON_ATOM_ELEMENT: "{ not a }.",
    Construct.DOUBLE_NEGATION: "p :- not not q.",
    Construct.DEEP_TERM: "p(" + "f(" * 101 + "a" + ")" * 101 + ").",
    Construct.ANONYMOUS_IN_NEGATIVE: "p(X) :- not q(_), r(X).",
    Construct.UNDECIDED_CONDITION: "{ p(X) : q(X) } :- r(X). q(a) :- s. { s }. r(a).",
}
UNREACHED = {Construct.OTHER, Construct.NON_ATOM}
"""Rows no program of the fragment's checks reaches today (kept as a safety net)."""

FORM = re.compile(r"^prog\.lp:\d+:\d+: .+ is not supported: [^\n]+$")


def test_every_row_of_the_table_has_a_program() -> None:
    assert set(UNSUPPORTED) == set(PROGRAMS) | UNREACHED


@pytest.mark.parametrize("construct", sorted(PROGRAMS), ids=str)
def test_refusal_names_the_construct_and_its_reason(construct: Construct) -> None:
    with pytest.raises(UnsupportedConstructError) as caught:
        ground(parse_program(PROGRAMS[construct], "prog.lp"))
    message = str(caught.value)
    assert FORM.match(message), message
    assert message.endswith(f"is not supported: {UNSUPPORTED[construct]}"), message
    assert str(construct).split()[0] in message, message
