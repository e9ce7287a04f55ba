"""Every construct outside the engine's reach is refused in one form,
``file:line:col: CONSTRUCT is not supported: REASON``, its reason from the one table; every
construct the translation covers is accepted in clingo mode and refused, with its reason,
where the paper's definitions do not reach it (exact mode, a domain D, check and reduce)."""

from __future__ import annotations

import re

import pytest

from reduction_lab.errors import UnsupportedConstructError
from reduction_lab.grounding import ground
from reduction_lab.reductions.instance import prepare_instance
from reduction_lab.syntax import TRANSLATED, parse_program
from reduction_lab.unsupported import UNSUPPORTED, Construct

PROGRAMS = {
    Construct.DISJUNCTION: "a ; b.\na :- b.\nb :- a.",
    Construct.THEORY_ATOM: "a :- &diff { x } <= 1.",
    Construct.THEORY_DEFINITION: "#theory t { }.",
    Construct.SCRIPT: "#script (python)\n#end.",
    Construct.SCRIPT_CALL: "p :- @f(1) = 1.",
    Construct.EDGE: "#edge (a,b).",
    Construct.DEEP_TERM: "p(" + "f(" * 101 + "a" + ")" * 101 + ").",
    Construct.ANONYMOUS_IN_NEGATIVE: "p(X) :- not q(_), r(X).",
    Construct.UNDECIDED_CONDITION: "{ p(X) : q(X) } :- r(X). q(a) :- s. { s }. r(a).",
}
UNREACHED = {Construct.OTHER, Construct.NON_ATOM}
"""Rows no program of the fragment's checks reaches today (kept as a safety net)."""

EXTENDED = {
    Construct.HEAD_AGGREGATE: "#sum { 1 : a } >= 1.",
    Construct.BODY_AGGREGATE: "{ q(1..2) }. a :- #count { X : q(X) } > 1.",
    Construct.CONDITIONAL_LITERAL: "{ q; r }. p :- q : r.",
    Construct.EXTERNAL: "#external e.",
    Construct.OPTIMISATION: "{ p(1..2) }. #minimize { 1,X : p(X) }.",
    Construct.HEURISTIC: "{ a }. #heuristic a. [1,level]",
    Construct.PROJECT: "{ a }. #project a/0.",
    Construct.PROGRAM_PART: "#program step(t). p(t).",
    Construct.NEGATED_HEAD: "{ a }. not a.",
    Construct.TRUE_HEAD: "#true.",
    Construct.NOT_EQUAL_BOUND: "{ a } != 1.",
    Construct.NON_ATOM_ELEMENT: "{ not a }.",
    Construct.DOUBLE_NEGATION: "{ q }. p :- not not q.",
    Construct.DISJUNCTION: "a ; b.",
}
"""A program for each construct the translation covers (the last one head-cycle-free)."""

FORM = re.compile(r"^prog\.lp:\d+:\d+: .+ is not supported: [^\n]+$")


def test_every_row_of_the_table_has_a_program() -> None:
    assert set(UNSUPPORTED) == set(PROGRAMS) | UNREACHED


def test_every_translated_construct_has_a_program() -> None:
    assert set(EXTENDED) == TRANSLATED
    assert set(UNSUPPORTED) & TRANSLATED == {Construct.DISJUNCTION}  # with a head cycle


@pytest.mark.parametrize("construct", sorted(PROGRAMS), ids=str)
def test_refusal_names_the_construct_and_its_reason(construct: Construct) -> None:
    with pytest.raises(UnsupportedConstructError) as caught:
        ground(parse_program(PROGRAMS[construct], "prog.lp"), mode="clingo")
    message = str(caught.value)
    assert FORM.match(message), message
    assert message.endswith(f"is not supported: {UNSUPPORTED[construct]}"), message
    assert str(construct).split()[0] in message, message


@pytest.mark.parametrize("construct", sorted(EXTENDED), ids=str)
def test_translated_construct_is_accepted_in_clingo_mode_only(construct: Construct) -> None:
    program = parse_program(EXTENDED[construct], "prog.lp")
    assert construct in dict(program.extensions)
    assert ground(program, mode="clingo").translated
    in_exact_mode = r"^mode exact: .* is not supported in exact mode"
    with pytest.raises(UnsupportedConstructError, match=in_exact_mode):
        ground(program, mode="exact")
    with_domain = r"^domain: .* is not supported with a domain D"
    with pytest.raises(UnsupportedConstructError, match=with_domain):
        ground(program, [], mode="clingo")
    with pytest.raises(UnsupportedConstructError) as caught:
        prepare_instance(program, [], mode="clingo")
    assert re.fullmatch(
        r"prog\.lp:\d+:\d+: .+ is not supported by check and reduce: Definitions 1-3 .+",
        str(caught.value),
    ), str(caught.value)


@pytest.mark.parametrize(
    ("args", "where"),
    [
        (["models", "PROG", "--mode", "clingo"], "PROG:1:1: disjunctive head with a head cycle"),
        (
            ["models", "PROG", "--mode", "exact"],
            "--mode exact: disjunctive head (PROG:1:1) is not supported in",
        ),
        (["models", "PROG", "--mode", "clingo", "--domain", "a"], "--domain: disjunctive head"),
        (["check", "PROG", "--domain", "a"], "PROG:1:1: disjunctive head is not supported by"),
        (["models", "PROG", "--mode", "clingo", "--part", "step(1)"], "--part step(1): the"),
    ],
)
def test_refusals_are_one_line_with_exit_2(tmp_path, run_cli, args: list[str], where: str) -> None:
    path = tmp_path / "prog.lp"
    path.write_text(PROGRAMS[Construct.DISJUNCTION] + "\n")
    result = run_cli(*(str(path) if arg == "PROG" else arg for arg in args))
    assert result.exit_code == 2, result
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("reduction-lab: error: " + where.replace("PROG", str(path)))
