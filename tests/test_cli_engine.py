"""The engine's commands: output shapes, exit codes and one-line errors."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from hypothesis import given
from hypothesis import strategies as st

LOOP_PROGRAM = "p :- q.\nq :- p.\np :- not r.\nr :- not p.\n"
PI_PRIME = "f(a). f(b). g(a,b).\n:- g(X,Y), f(X), f(Y).\n"


def test_ground_json(run_cli, write_program) -> None:
    result = run_cli("ground", write_program(PI_PRIME), "--domain", "a", "--format", "json")
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data == {
        "domain": ["a"],
        "mode": "exact",
        "atoms": ["f(a)", "f(b)", "g(a,a)", "g(a,b)"],
        "rules": [":- f(a), g(a,a).", "f(a).", "f(b).", "g(a,b)."],
    }


def test_ground_text_is_valid_clingo(run_cli, write_program) -> None:
    result = run_cli("ground", write_program(PI_PRIME), "--mode", "clingo")
    assert result.exit_code == 0
    assert ":- f(a), f(b), g(a,b)." in result.stdout
    reground = run_cli("models", write_program(result.stdout, "again.lp"))
    assert reground.exit_code == 20 and "0 answer sets" in reground.stdout  # no answer set


def test_graph_json_and_dot(run_cli, write_program) -> None:
    path = write_program(LOOP_PROGRAM)
    data = json.loads(run_cli("graph", path, "--format", "json").stdout)
    assert data["arcs"] == [["p", "q"], ["q", "p"]]
    assert data["sccs"] == [["p", "q"], ["r"]]
    assert sorted(data["atoms"]) == ["p", "q", "r"]
    dot = run_cli("graph", path, "--format", "dot").stdout
    assert dot.startswith("digraph") and '"p" -> "q";' in dot and "cluster_0" in dot


def test_loops_json_with_limit(run_cli, write_program) -> None:
    path = write_program(LOOP_PROGRAM)
    data = json.loads(run_cli("loops", path, "--format", "json").stdout)
    assert data["complete"] is True
    assert [loop["atoms"] for loop in data["loops"]] == [["p", "q"], ["p"], ["q"], ["r"]]
    assert data["loops"][0]["external_supports"] == ["p :- not r."]
    assert data["loops"][0]["formula"] == "Implies(p & q, ~r)"
    limited = json.loads(run_cli("loops", path, "--limit", "2", "--format", "json").stdout)
    assert limited["complete"] is False and len(limited["loops"]) == 2


def test_loops_text_with_formulas(run_cli, write_program) -> None:
    result = run_cli("loops", write_program(LOOP_PROGRAM), "--formulas")
    assert "LF: Implies(p & q, ~r)" in result.stdout
    assert "% 4 loops" in result.stdout
    assert result.stdout.strip().endswith("% SCC {p, q}: 3 loops")


@pytest.mark.parametrize("oracle", ["clingo", "sat", "reduct"])
def test_models_json(run_cli, write_program, oracle: str) -> None:
    result = run_cli("models", write_program(LOOP_PROGRAM), "--oracle", oracle, "--format", "json")
    assert json.loads(result.stdout) == {"oracle": oracle, "answer_sets": [["p", "q"], ["r"]]}


def test_models_limit(run_cli, write_program) -> None:
    result = run_cli("models", write_program("{a;b;c}."), "-n", "3", "--format", "json")
    assert len(json.loads(result.stdout)["answer_sets"]) == 3


def test_demo_runs_without_data(run_cli) -> None:
    result = run_cli("demo")
    assert result.exit_code == 0
    assert "answer sets (clingo): {f(a), f(b), g(a,b)}" in result.stdout
    assert "answer sets (reduct): none" in result.stdout


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["ground", "missing.lp"], "missing.lp: no such file"),
        (["ground", "{prog}", "--domain", "z"], "--domain: z not in HU(Π) = {a, b}"),
        (["ground", "{prog}", "--domain", ""], "--domain: the domain is empty"),
        (["ground", "{prog}", "--mode", "fast"], "reduction-lab: error: --mode: "),
        (["models", "{prog}", "-n", "x"], "reduction-lab: error: -n: "),
        (["ground", "{bad}"], "bad.lp:2:5: syntax error"),
        (["ground", "{unsupported}"], "unsupported.lp:1:6: theory atom"),
        (["ground", "{prog}", "--max-ground-rules", "2"], "--max-ground-rules"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(run_cli, write_program, args, message) -> None:
    files = {
        "{prog}": write_program(PI_PRIME),
        "{bad}": write_program("ok.\np(X :- q.\n", "bad.lp"),
        "{unsupported}": write_program("a :- &diff { x } <= 1.\n", "unsupported.lp"),
    }
    result = run_cli(*(files.get(arg, arg) for arg in args))
    assert result.exit_code == 2
    assert message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert "Traceback" not in result.stderr


@given(st.text(alphabet="pqab(),.:-_ Xnot{}=<!1;#", max_size=40))
def test_arbitrary_text_never_gives_a_traceback(tmp_path_factory, text: str) -> None:
    from reduction_lab.cli import main

    path = tmp_path_factory.mktemp("fuzz") / "fuzz.lp"
    path.write_text(text)
    for command in (["ground", str(path)], ["models", str(path), "--oracle", "sat"]):
        try:
            main(command)
        except SystemExit as exit_:
            assert exit_.code in (0, 2)


# --- inputs the engine refuses in one line ------------------------------------------


@pytest.mark.parametrize("command", [["ground"], ["models"], ["check", "--domain", "a"]])
@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("p(été).\n".encode(), "prog.lp:1:3: lexer error, unexpected 'é'"),
        (b"p(a).\nq(\xe9).\n", "prog.lp:2:3: byte 0xe9 is not UTF-8"),
        (("p(" + "f(" * 150 + "a" + ")" * 150 + ").").encode(), "a term nested more than 100"),
    ],
)
def test_bad_program_text_is_one_line_exit_2(
    run_cli, tmp_path, command: list[str], content: bytes, message: str
) -> None:
    path = tmp_path / "prog.lp"
    path.write_bytes(content)
    result = run_cli(command[0], str(path), *command[1:])
    assert result.exit_code == 2
    assert result.stderr.count("\n") == 1 and message in result.stderr
    assert "Traceback" not in result.stderr and "PANIC" not in result.stderr


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"p(a).\n q(\xff).\n", "<stdin>:2:4: byte 0xff is not UTF-8"),
        ("p(été).".encode(), "<stdin>:1:3: lexer error"),
    ],
)
def test_bad_bytes_on_stdin_name_stdin(content: bytes, message: str) -> None:
    completed = subprocess.run(
        [sys.executable, "-m", "reduction_lab", "ground", "-"],
        input=content,
        capture_output=True,
        check=False,
        timeout=60,
    )
    stderr = completed.stderr.decode()
    assert completed.returncode == 2 and stderr.count("\n") == 1 and message in stderr


def test_utf8_strings_are_grounded_and_solved(run_cli, write_program) -> None:
    path = write_program('p("été"). % café\nq(X) :- p(X).\n')
    result = run_cli("models", path, "--format", "json")
    assert result.exit_code == 0, result.stderr
    assert json.loads(result.stdout)["answer_sets"] == [['p("été")', 'q("été")']]


@pytest.mark.parametrize("command", [["check", "--domain", "a"], ["ground"], ["models"]])
def test_engine_commands_do_not_import_the_heavy_libraries(tmp_path, command: list[str]) -> None:
    path = tmp_path / "p.lp"
    path.write_text("p(a).\n")
    arguments = [command[0], str(path), *command[1:]]
    script = (
        "import atexit, sys\n"
        "heavy = ('sympy', 'hypothesis', 'rich', 'dask')\n"
        "atexit.register(lambda: print(*[m for m in heavy if m in sys.modules], file=sys.stderr))\n"
        "from reduction_lab.cli import main\n"
        f"main({arguments!r})\n"
    )
    completed = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, check=False, timeout=60
    )
    assert completed.returncode in (0, 1), completed.stderr
    assert completed.stderr.strip() == ""


def test_mode_auto_picks_clingo_for_an_extended_program(run_cli, write_program) -> None:
    extended = write_program("{ p(1..3) }. a :- #count { X : p(X) } >= 2.", "extended.lp")
    auto = run_cli("ground", extended, "--format", "json")
    assert auto.exit_code == 0, auto.stderr
    assert json.loads(auto.stdout)["mode"] == "clingo"
    assert run_cli("models", extended).stdout.count("Answer") == 8
    plain = run_cli("ground", write_program(PI_PRIME), "--format", "json")
    assert json.loads(plain.stdout)["mode"] == "exact"
    exact = run_cli("models", extended, "--mode", "exact")
    assert exact.exit_code == 2 and exact.stderr.count("\n") == 1
    assert exact.stderr.startswith("reduction-lab: error: --mode exact: body aggregate (")
