"""``reduction-lab check`` and ``reduce``: output shapes, exit codes, bad input, Ctrl-C."""

from __future__ import annotations

import _thread
import json
import threading

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from reduction_lab.reductions.budget import run_cancellable

PI_PRIME = "f(a). f(b). g(a,b).\n:- g(X,Y), f(X), f(Y).\n"
HOUSE = (
    "on(cup,table). on(plate,table). inside(table,kitchen). inside(bed,bedroom).\n"
    "obj(cup;plate;table;kitchen;bed;bedroom).\n"
    "{ hold(X) } :- obj(X). :- hold(X), hold(Y), X != Y.\n"
    "near(X,Y) :- on(X,Y). near(X,Z) :- near(X,Y), inside(Y,Z).\n"
)
PIGEONS = (
    "pigeon(1..11). hole(1..10). extra(z).\n"
    "{ in(P,H) } :- pigeon(P), hole(H).\n"
    "placed(P) :- in(P,H), pigeon(P), hole(H).\n"
    ":- pigeon(P), not placed(P).\n"
    ":- in(P,H), in(Q,H), P < Q, pigeon(P), pigeon(Q), hole(H).\n"
)


def assert_clean_error(result, *fragments: str) -> None:
    assert result.exit_code == 2, (result.stdout, result.stderr)
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("reduction-lab") and ": error: " in lines[0], result.stderr
    for fragment in fragments:
        assert fragment in result.stderr


def test_check_text_pi_prime_with_a(run_cli, write_program) -> None:
    result = run_cli("check", write_program(PI_PRIME), "--domain", "a")
    assert result.exit_code == 1
    lines = result.stdout.splitlines()
    assert lines[0] == "admissible: fails"
    assert "  f(a). f(b). g(a,b)." in lines
    assert any(line.startswith("safe: fails") for line in lines)
    assert any(line.startswith("loop-admissible: fails") for line in lines)
    assert "not an admissible reduction" in result.stdout


def test_check_json_pi_prime_with_a_and_b(run_cli, write_program) -> None:
    result = run_cli("check", write_program(PI_PRIME), "--domain", "a,b", "--format", "json")
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["domain"] == ["a", "b"]
    assert data["herbrand_universe"] == ["a", "b"]
    assert [(r["property"], r["verdict"], r["witness"]) for r in data["results"]] == [
        ("admissible", "holds", None),
        ("safe", "holds", None),
        ("loop-admissible", "holds", None),
    ]
    assert set(data["stats"]) == {
        "seconds",
        "ground_rules_full",
        "ground_rules_reduced",
        "sat_calls",
    }
    assert data["stats"]["ground_rules_full"] == data["stats"]["ground_rules_reduced"] == 7


def test_check_json_witness_and_property_selection(run_cli, write_program) -> None:
    result = run_cli(
        "check",
        write_program(PI_PRIME),
        "--domain",
        "a",
        "--property",
        "safe,loop-admissible-guarded",
        "--format",
        "json",
    )
    assert result.exit_code == 1
    data = json.loads(result.stdout)
    assert [r["property"] for r in data["results"]] == ["safe", "loop-admissible-guarded"]
    assert data["results"][0]["witness"] == {
        "kind": "unextendable-answer-set",
        "reduced_answer_set": ["f(a)", "f(b)", "g(a,b)"],
    }


def test_check_budget_gives_exit_code_3(run_cli, write_program) -> None:
    path = write_program("{c(X)} :- d(X). d(a). d(b).")
    result = run_cli("check", path, "--domain", "a", "--max-sat-calls", "1")
    assert result.exit_code == 3
    assert "admissible: unknown" in result.stdout


@pytest.mark.parametrize(
    ("arguments", "fragments"),
    [
        (["--domain", "z"], ["z not in HU(Π)"]),
        (["--domain", ""], ["empty"]),
        (["--domain", "a,"], []),
        (["--domain", "f(a)"], ["not a constant"]),
        (["--domain", "a", "--property", "admissable"], ["unknown property 'admissable'"]),
        (["--domain", "a", "--property", ","], ["no property"]),
        (["--domain", "a", "--timeout", "0"], []),
        (["--domain", "a", "--timeout", "soon"], []),
        (["--domain", "a", "--timeout", "nan"], ["finite"]),
        (["--domain", "a", "--timeout", "inf"], ["finite"]),
        (["--domain", "a", "--mode", "fast"], []),
        (["--domain", "a", "--max-ground-rules", "2"], ["--max-ground-rules"]),
        ([], ["--domain"]),
    ],
)
def test_check_bad_flags(run_cli, write_program, arguments, fragments) -> None:
    result = run_cli("check", write_program(PI_PRIME), *arguments)
    if arguments == ["--domain", "a,"]:  # a trailing comma is tolerated by clingo's term syntax
        assert result.exit_code in (1, 2)
        return
    assert_clean_error(result, *fragments)


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("p(a :- q.", "prog.lp:1:"),
        ("#minimize { 1,X : p(X) }. p(a).", "not supported"),
        ("p(X) :- q(X), #count { Y : r(Y) } > 1. q(a).", "body aggregate"),
    ],
)
def test_check_bad_programs(run_cli, write_program, text, fragment) -> None:
    assert_clean_error(run_cli("check", write_program(text), "--domain", "a"), fragment)


def test_check_missing_file(run_cli, tmp_path) -> None:
    assert_clean_error(run_cli("check", str(tmp_path / "nope.lp"), "--domain", "a"), "no such file")


@settings(max_examples=60)
@given(
    text=st.text(alphabet="pqab(),.:-XY_ not{}0123=!<#;", max_size=40),
    domain=st.text(alphabet='ab,() 1"', max_size=6),
    prop=st.sampled_from(
        ["admissible", "safe,loop-admissible", "bogus", "", "loop-admissible-fresh"]
    ),
)
@example(text="p(X) :- not q(X).", domain="a", prop="admissible")
@example(text="f(a). f(b). g(a,b). :- g(X,Y), f(X), f(Y).", domain="a", prop="safe")
def test_check_never_crashes_on_malformed_input(tmp_path_factory, text, domain, prop) -> None:
    from reduction_lab.cli import main

    path = tmp_path_factory.mktemp("fuzz") / "prog.lp"
    path.write_text(text, encoding="utf-8")
    import contextlib
    import io

    stderr = io.StringIO()
    stdout = io.StringIO()
    with contextlib.redirect_stderr(stderr), contextlib.redirect_stdout(stdout):
        try:
            main(["check", str(path), "--domain", domain, "--property", prop])
            code = 0
        except SystemExit as exit_:
            code = exit_.code if isinstance(exit_.code, int) else 1
    assert code in (0, 1, 2, 3)
    assert "Traceback" not in stderr.getvalue()
    if code == 2:
        assert stderr.getvalue().strip(), "an error must say what is wrong"


FLAG_WORDS = [
    "--domain",
    "--property",
    "--mode",
    "--timeout",
    "--timeout",
    "--max-sat-calls",
    "--max-ground-rules",
    "--format",
    "--seed",
    "--relation",
    "--check",
    "a",
    "b",
    "a,b",
    "0",
    "-1",
    "1e9",
    "nan",
    "inf",
    "1e300",
    "json",
    "text",
    "exact",
    "clingo",
    "safe",
    "g/2",
    "",
]


@settings(max_examples=80, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    command=st.sampled_from(["check", "reduce"]),
    words=st.lists(st.sampled_from(FLAG_WORDS), max_size=7),
)
@example(command="check", words=["--domain", "a", "--timeout", "nan"])
@example(command="reduce", words=["--seed", "a", "--check", "--max-sat-calls", "0"])
def test_random_flags_never_crash(run_cli, write_program, command, words) -> None:
    result = run_cli(command, write_program(PI_PRIME), *words)
    assert result.exit_code in (0, 1, 2, 3), result
    assert "Traceback" not in result.stderr
    if result.exit_code == 2:
        lines = result.stderr.strip().splitlines()
        assert len(lines) == 1 and ": error: " in lines[0], result.stderr


def test_run_cancellable_turns_ctrl_c_into_cancellation() -> None:
    threading.Timer(0.1, _thread.interrupt_main).start()

    def work(cancellation) -> str:
        while not cancellation.cancelled:
            threading.Event().wait(0.01)
        return "partial"

    assert run_cancellable(work) == "partial"


def test_check_ctrl_c_shows_partial_verdicts_as_unknown(run_cli, write_program) -> None:
    path = write_program(PIGEONS)
    domain = ",".join(str(i) for i in range(1, 12))
    timer = threading.Timer(2.5, _thread.interrupt_main)
    timer.start()
    try:
        result = run_cli("check", path, "--domain", domain)
    finally:
        timer.cancel()
    assert "Traceback" not in result.stderr
    assert "interrupted" in result.stderr
    if result.exit_code != 130:  # the interruption came after grounding
        assert result.exit_code == 3
        assert "admissible: unknown" in result.stdout


def test_reduce_default_relations(run_cli, write_program) -> None:
    result = run_cli("reduce", write_program(HOUSE), "--seed", "cup")
    assert result.exit_code == 0, result.stderr
    assert result.stdout.splitlines()[0] == "D* = {cup, kitchen, table}"
    assert "3 of 6 constants of HU(Π)" in result.stdout
    assert "relations inside/2, on/2" in result.stdout


def test_reduce_named_relation_json_and_check(run_cli, write_program) -> None:
    result = run_cli(
        "reduce",
        write_program(HOUSE),
        "--seed",
        "cup",
        "--relation",
        "on/2",
        "--check",
        "--format",
        "json",
    )
    data = json.loads(result.stdout)
    assert data["domain"] == ["cup", "table"]
    assert data["relations"] == ["on/2"]
    assert data["domain_size"] == 2 and data["herbrand_universe_size"] == 6
    verdicts = {r["property"]: r["verdict"] for r in data["check"]["results"]}
    assert set(verdicts) == {"admissible", "safe", "loop-admissible"}
    assert result.exit_code == (1 if "fails" in verdicts.values() else 0)


@pytest.mark.parametrize(
    ("arguments", "fragment"),
    [
        (["--seed", "spoon"], "--seed: spoon not in HU(Π)"),
        (["--seed", ""], "--seed"),
        (["--seed", "cup", "--relation", "on"], "name/2"),
        (["--seed", "cup", "--relation", "obj/1"], "binary"),
        (["--seed", "cup", "--relation", "under/2"], "under/2"),
        (["--seed", "cup", "--check", "--property", "nice"], "unknown property"),
        ([], "--seed"),
    ],
)
def test_reduce_bad_flags(run_cli, write_program, arguments, fragment) -> None:
    assert_clean_error(run_cli("reduce", write_program(HOUSE), *arguments), fragment)
