"""Rules clingo rejects as unsafe: found by clingo's own check, and said in one line by
every command that grounds, which then grounds them as the paper's r|_D."""

from __future__ import annotations

import pytest

from reduction_lab.safety import UnsafeVariable, unsafe_note, unsafe_variables
from reduction_lab.syntax import parse_program

UNSAFE = "r(a).\np(X) :- not q(X).\n"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("r(a). p(X) :- not q(X).", [("X", 1, 9)]),
        ("r(a).\ns(Z) :- Z > 1.", [("Z", 2, 3)]),
        ("p(X,Y) :- not q(X), r(Y). r(a).", [("X", 1, 3)]),
        (":- not r(X). r(a).", [("X", 1, 10)]),
        # safe: bound by a positive literal, by an equation, or local to a choice element
        ("r(a). p(X) :- r(X), not q(X).", []),
        ("#const n=3. num(1). num(X+1) :- num(X), X < n.", []),
        ("d(1..2). { a(X) : d(X) }. b(Y) :- Y = 2*3.", []),
    ],
)
def test_clingo_safety_check_finds_unsafe_variables_where_clingo_does(
    text: str, expected: list[tuple[str, int, int]]
) -> None:
    found = unsafe_variables(parse_program(text))
    assert [(u.variable, u.line, u.column) for u in found] == expected


def test_the_note_names_the_first_place_and_counts_the_rest() -> None:
    note = unsafe_note(parse_program("p(X,Y) :- not q(X), not q(Y). r(a)."))
    assert note is not None
    assert note.startswith("warning: <string>:1:3: 'X' is unsafe (and 1 more): clingo rejects")
    assert "\n" not in note
    assert unsafe_note(parse_program(UNSAFE.replace("not q(X)", "r(X), not q(X)"))) is None


def test_an_extended_program_is_left_to_clingo() -> None:
    # clingo grounds an extended program itself and stops at the unsafe rule
    program = parse_program("r(a). p(X) :- not q(X). a :- #count{ Y : r(Y) } > 0.")
    assert unsafe_note(program) is None


@pytest.mark.parametrize("mode", ["exact", "clingo"])
def test_models_warns_in_one_line_and_grounds_over_the_universe(
    run_cli, write_program, mode: str
) -> None:
    path = write_program(UNSAFE)
    result = run_cli("models", path, "--mode", mode)
    assert result.exit_code == 0, result.stderr
    assert result.stderr.strip().splitlines() == [
        f"reduction-lab: warning: {path}:2:3: 'X' is unsafe: clingo rejects such a rule; here "
        "it is grounded as the paper's r|_D, every variable ranging over the universe or D "
        "(docs/definitions.md)"
    ]
    assert "{p(a), r(a)}" in result.stdout


def test_check_warns_too(run_cli, write_program) -> None:
    result = run_cli("check", write_program(UNSAFE), "--domain", "a")
    assert result.exit_code == 0, result.stderr
    assert "'X' is unsafe" in result.stderr


def test_a_safe_program_gets_no_warning(run_cli, write_program) -> None:
    result = run_cli("models", write_program("r(a). p(X) :- r(X), not q(X)."))
    assert result.exit_code == 0
    assert result.stderr == ""


def test_unsafe_variable_prints_as_a_place() -> None:
    assert str(UnsafeVariable("f.lp", 2, 3, "X")) == "f.lp:2:3: 'X' is unsafe"


def test_an_unsafe_extended_program_is_clingo_s_error_in_one_line(run_cli, write_program) -> None:
    path = write_program("r(a).\np(X) :- not q(X).\na :- #count{ Y : r(Y) } > 0.\n")
    result = run_cli("models", path)
    assert result.exit_code == 2
    assert result.stderr.strip().splitlines() == [
        f"reduction-lab: error: {path}:2:1: unsafe variables in: p(X):-not q(X). "
        f"({path}:2:3: 'X' is unsafe)"
    ]
