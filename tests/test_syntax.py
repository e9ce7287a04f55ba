"""Parsing the supported fragment and refusing the rest, with file:line:column."""

from __future__ import annotations

import pytest

from reduction_lab.errors import ProgramSyntaxError, ReductionLabError, UnsupportedConstructError
from reduction_lab.syntax import MAX_TERM_DEPTH, load_program, parse_program


def test_accepts_the_fragment() -> None:
    text = """
    #const tmax = 2.
    num(0..tmax). f(a;b).
    p(X) :- f(X), not q(X), X != b.
    q(Y) :- num(X), Y = X+1, Y < 3.
    :- p(a), q(1).
    {a}. 1 {occ(X,T) : f(X)} 1 :- num(T).
    -s(a) :- p(a).
    #show p/1.
    """
    program = parse_program(text)
    # The pool f(a;b) is expanded into two rules; #show is ignored; #const is kept apart.
    assert len(program.rules) == 9
    assert len(program.definitions) == 1


@pytest.mark.parametrize(
    ("text", "construct", "column"),
    [
        ("p :- @f(1) = 1.", "script function call", 6),
        ("a :- &diff { x } <= 1.", "theory atom", 6),
        ("p :- #count { X : q(X) } > @f(1).", "script function call", 28),
    ],
)
def test_refuses_constructs_outside_the_fragment(text: str, construct: str, column: int) -> None:
    with pytest.raises(UnsupportedConstructError) as caught:
        parse_program(text, "prog.lp")
    message = str(caught.value)
    assert construct in message
    assert message.startswith(f"prog.lp:1:{column}:")


@pytest.mark.parametrize(
    ("text", "construct", "column"),
    [
        ("p.\na ; b.", "disjunctive head", 1),
        ("p :- #count { X : q(X) } > 1.", "body aggregate", 6),
        ("#external e.", "#external", 1),
        ("p :- q : r.", "conditional literal", 6),
        ("p :- not not q.", "double negation", 6),
        ("#program step(t).", "program part", 1),
        ("#minimize { 1,X : p(X) }.", "optimisation", 13),
        ("{ a } != 1.", "!=", 1),
    ],
)
def test_extended_constructs_are_named_where_they_first_occur(
    text: str, construct: str, column: int
) -> None:
    program = parse_program(text, "prog.lp")
    assert program.extended
    line = 2 if text.startswith("p.\n") else 1
    assert construct in program.describe_extensions()
    assert f"(prog.lp:{line}:{column})" in program.describe_extensions()


def test_script_is_refused(tmp_path) -> None:
    path = tmp_path / "s.lp"
    path.write_text("#script (python)\ndef f(): pass\n#end.\n")
    with pytest.raises(ReductionLabError) as caught:
        load_program([path])
    assert str(path) in str(caught.value)
    assert "#script" in str(caught.value)


def test_parse_error_names_file_line_and_column(tmp_path) -> None:
    path = tmp_path / "bad.lp"
    path.write_text("ok.\n\np(X :- q.\n")
    with pytest.raises(ProgramSyntaxError) as caught:
        load_program([path])
    assert str(caught.value).startswith(f"{path}:3:5: syntax error")
    assert "\n" not in str(caught.value)


def test_several_files_are_one_program(tmp_path) -> None:
    first, second = tmp_path / "a.lp", tmp_path / "b.lp"
    first.write_text("p(1).\n")
    second.write_text("q(X) :- p(X).\n")
    program = load_program([first, second])
    assert [str(rule) for rule in program.rules] == ["p(1).", "q(X) :- p(X)."]


def test_error_in_second_file_names_that_file(tmp_path) -> None:
    first, second = tmp_path / "a.lp", tmp_path / "b.lp"
    first.write_text("p(1).\n")
    second.write_text("q.\na :- @f(1) = 1.\n")
    with pytest.raises(UnsupportedConstructError, match=r"b\.lp:2:6: script function call"):
        load_program([first, second])


def test_missing_file() -> None:
    with pytest.raises(ReductionLabError, match=r"nope\.lp: no such file"):
        load_program(["nope.lp"])


# --- characters, encodings and nesting ------------------------------------------------


@pytest.mark.parametrize(
    ("text", "column"),
    [("p(été).", 3), ("p(a). q(ü).", 9), ('p("é"). q(x, ü).', 15), ("p(a) :- é.", 9)],
)
def test_non_ascii_outside_strings_is_refused_as_clingo_does(text: str, column: int) -> None:
    with pytest.raises(ProgramSyntaxError) as raised:
        parse_program(text, "x.lp")
    assert str(raised.value).startswith(f"x.lp:1:{column}: lexer error, unexpected '")
    assert "\n" not in str(raised.value)


def test_non_ascii_in_strings_and_comments_is_kept() -> None:
    program = parse_program('p("été"). % café\n%* ünï %* nested *% *% q("ü\\"x").')
    assert [str(rule) for rule in program.rules] == ['p("été").', 'q("ü\\"x").']


def test_non_utf8_file_names_the_byte_position(tmp_path) -> None:
    path = tmp_path / "bad.lp"
    path.write_bytes(b"p(a).\n q(\xff).\n")
    with pytest.raises(ProgramSyntaxError, match=r"bad\.lp:2:4: byte 0xff is not UTF-8"):
        load_program([path])


def test_non_ascii_file_is_refused_with_its_location(tmp_path) -> None:
    path = tmp_path / "u.lp"
    path.write_text("p(a).\np(été).\n", encoding="utf-8")
    with pytest.raises(ProgramSyntaxError, match=r"u\.lp:2:3: lexer error, unexpected 'é'"):
        load_program([path])


def nested(depth: int) -> str:
    return "p(" + "f(" * depth + "a" + ")" * depth + ")."


def test_terms_up_to_the_depth_limit_are_accepted() -> None:
    program = parse_program(nested(MAX_TERM_DEPTH), "deep.lp")
    assert str(program.rules[0]) == nested(MAX_TERM_DEPTH)


@pytest.mark.parametrize("depth", [MAX_TERM_DEPTH + 1, 150, 1000])
def test_deeper_terms_are_refused_with_a_location(depth: int, tmp_path) -> None:
    expected = rf"deep\.lp:1:\d+: a term nested more than {MAX_TERM_DEPTH} deep"
    with pytest.raises(UnsupportedConstructError, match=expected):
        parse_program(nested(depth), "deep.lp")
    path = tmp_path / "deep.lp"
    path.write_text(nested(depth))
    with pytest.raises(UnsupportedConstructError, match=expected):
        load_program([path])
