"""The fuzzing battery: every command, every file or flag it takes, odd input of every class.

Each case runs the command line in a forked child (:mod:`fuzz_support`) and asserts its
contract: it ends within the bound, with exit 2 or a documented code, one
``reduction-lab: error: WHERE: WHAT`` line on stderr for exit 2, no traceback, no
partial output file. The CI profile is derandomised and small; ``HYPOTHESIS_PROFILE=
fuzz-long`` (``bench/fuzz_long.py``) multiplies every budget. Inputs that fail today
and are being fixed elsewhere are pinned below as strict xfails (``KNOWN``).
"""

from __future__ import annotations

import gzip
import tempfile
from pathlib import Path

import pytest
from fuzz_inputs import (
    damaged_deflate,
    deep_term,
    gzip_bytes,
    huge_interval,
    is_utf8,
    nesting,
    numbers,
    program_bytes,
    small_work,
    text_bytes,
    widest_interval,
    words,
)
from fuzz_support import (
    HOME,
    budget,
    fuzz,
    pending,
    pin,
)
from hypothesis import example, given
from hypothesis import strategies as st

PI_PRIME = "f(a). f(b). g(a,b).\n:- g(X,Y), f(X), f(Y).\n"
HOME_ID = "builtin/home"


@pytest.fixture(scope="module")
def home_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("home") / "home.jsonl"
    path.write_bytes(HOME)
    return path


def _new_dir() -> tempfile.TemporaryDirectory[str]:
    return tempfile.TemporaryDirectory(prefix="fuzz-")


def _write(directory: Path, name: str, content: bytes) -> Path:
    path = directory / name
    path.write_bytes(content)
    return path


# --- theory engine and reduction checker: programs ------------------------------------

ENGINE = {
    "ground": ["ground"],
    "graph": ["graph", "--format", "dot"],
    "loops": ["loops", "--formulas", "--limit", "20"],
    "models": ["models", "-n", "3"],
    "check": ["check", "--domain", "a", "--timeout", "5"],
    "reduce": ["reduce", "--seed", "a", "--check", "--timeout", "5"],
}
ETE = pin("p(été).\n".encode())


@budget(45)
@given(command=st.sampled_from(sorted(ENGINE)), program=program_bytes(), stdin=st.booleans())
@example("ground", deep_term(100).encode(), False)
@example("ground", ETE, False)
@example("models", ETE, False)
@example("check", ETE, True)
@example("ground", pin(deep_term(150).encode()), False)
@example("ground", pin(huge_interval(10**8).encode()), False)
@example("check", pin(huge_interval(2 * 10**6).encode()), False)
def test_programs(command: str, program: bytes, stdin: bool) -> None:
    pending("non-ascii-to-clingo", not program.isascii(), program)
    pending("deep-terms", nesting(program) > 100, program)
    pending("huge-intervals", widest_interval(program) >= 10**6, program)
    with _new_dir() as name:
        if stdin:
            fuzz([*ENGINE[command], "-"], command, stdin=program)
        else:
            fuzz([*ENGINE[command], str(_write(Path(name), "p.lp", program))], command)


ENGINE_FLAGS = (
    ("ground", "--max-ground-rules"),
    ("loops", "--limit"),
    ("models", "-n"),
    ("models", "--max-ground-rules"),
    ("check", "--timeout"),
    ("check", "--max-sat-calls"),
    ("reduce", "--timeout"),
    ("reduce", "--max-ground-rules"),
)


@budget(50)
@given(case=st.sampled_from(ENGINE_FLAGS), value=numbers())
@example(("models", "-n"), "2147483648")
@example(("check", "--timeout"), "nan")
def test_engine_numeric_flags(case: tuple[str, str], value: str) -> None:
    command, flag = case
    with _new_dir() as name:
        program = str(_write(Path(name), "p.lp", PI_PRIME.encode()))
        fuzz([*ENGINE[command], program, flag, value], command)


ENGINE_TEXT = (
    ("ground", "--domain"),
    ("ground", "--mode"),
    ("loops", "--format"),
    ("check", "--domain"),
    ("check", "--property"),
    ("reduce", "--seed"),
    ("reduce", "--relation"),
)


@budget(40)
@given(case=st.sampled_from(ENGINE_TEXT), value=words())
def test_engine_text_flags(case: tuple[str, str], value: str) -> None:
    command, flag = case
    clingo_terms = flag in {"--domain", "--seed", "--relation"}
    pending("non-ascii-to-clingo", clingo_terms and not value.isascii(), value)
    with _new_dir() as name:
        program = str(_write(Path(name), "p.lp", PI_PRIME.encode()))
        fuzz([*ENGINE[command], program, flag, value], command)


# --- verify ---------------------------------------------------------------------------

VERIFY = ["verify", "--claim", "example-pi-prime", "--samples", "1"]
VERIFY_NUMERIC = ("--samples", "--seed", "--max-rules", "--time-limit", "--workers")


@budget(25)
@given(flag=st.sampled_from(VERIFY_NUMERIC), value=numbers())
def test_verify_numeric_flags(flag: str, value: str) -> None:
    if flag == "--workers" and not small_work(value):
        value = "-1"  # accepted large counts: test_every_count_flag_is_bounded
    fuzz([*VERIFY, flag, value], "verify")


@budget(15)
@given(flag=st.sampled_from(["--claim", "--scope", "--executor", "--format"]), value=words())
def test_verify_text_flags(flag: str, value: str) -> None:
    if flag == "--executor" and value.startswith("dask://"):
        value = "dask:/" + value[len("dask://") :]  # test_unreachable_dask_scheduler
    argv = [*VERIFY, flag, value]
    if flag == "--scope":
        argv += ["--max-pairs", "50", "--max-seconds", "5"]
    fuzz(argv, "verify")


@budget(15)
@given(source=text_bytes())
def test_verify_claim_module_files(source: bytes) -> None:
    with _new_dir() as name:
        module = _write(Path(name), "claims_fuzz.py", source)
        fuzz(["verify", "--claim-module", str(module), "--samples", "1"], "verify")


# --- files of the planner side: instances, skeletons, scripts, replays ----------------

PLANNER = {
    "plan": ["plan", "--instance", HOME_ID, "--timeout", "10"],
    "vh execute": ["vh", "execute", "{script}", "--instance", HOME_ID],
    "vh agree": ["vh", "agree", "--perturb", "1"],
    "eval": ["eval", "--variants", "full", "--timeout", "5", "--out", "{out}"],
}
LATIN_HOME = HOME.replace(b'"title":"', b'"title":"\xe9', 1)
pin(("i.jsonl", LATIN_HOME))
GZ = gzip.compress(HOME)


def _planner_argv(command: str, directory: Path, instances_path: Path) -> list[str]:
    script = _write(directory, "s.txt", b"[WALK] <kitchen> (2)\n")
    argv = [
        arg.replace("{script}", str(script)).replace("{out}", str(directory / "out"))
        for arg in PLANNER[command]
    ]
    return [*argv, "--instances", str(instances_path)]


def _outputs(command: str, directory: Path) -> tuple[Path, ...]:
    return (directory / "out" / "results.jsonl",) if command == "eval" else ()


def instance_files() -> st.SearchStrategy[tuple[str, bytes]]:
    plain = st.one_of(
        text_bytes(),
        st.integers(0, len(HOME)).map(lambda cut: HOME[:cut]),
    )
    return st.one_of(
        st.tuples(st.just("i.jsonl"), plain), st.tuples(st.just("i.jsonl.gz"), gzip_bytes(HOME))
    )


@budget(40)
@given(command=st.sampled_from(sorted(PLANNER)), file=instance_files())
@example("plan", ("i.jsonl.gz", b"not gzip\n"))
@example("plan", ("i.jsonl.gz", GZ[: len(GZ) // 2]))
@example("plan", pin(("i.jsonl.gz", GZ[:10] + bytes(20))))
@example("plan", ("i.jsonl", LATIN_HOME))
@example("vh agree", ("i.jsonl", LATIN_HOME))
@example("vh execute", ("i.jsonl", LATIN_HOME))
@example("eval", ("i.jsonl", LATIN_HOME))
def test_instances_files(command: str, file: tuple[str, bytes]) -> None:
    pending("non-utf8-files", not is_utf8(file[1]) and not file[0].endswith(".gz"), file)
    pending("damaged-gzip", file[0].endswith(".gz") and damaged_deflate(file[1]), file)
    with _new_dir() as directory:
        path = _write(Path(directory), *file)
        fuzz(_planner_argv(command, Path(directory), path), command, _outputs(command, path.parent))


@budget(30)
@given(skeleton=st.one_of(words(), text_bytes()), as_file=st.booleans())
@example("/nonexistent/skeleton.txt", False)
@example(b"\xff\xfe[FIND] <cup> (4)", True)
def test_plan_skeletons(home_file: Path, skeleton: str | bytes, as_file: bool) -> None:
    with _new_dir() as directory:
        if as_file or isinstance(skeleton, bytes):
            raw = skeleton if isinstance(skeleton, bytes) else skeleton.encode()
            value = str(_write(Path(directory), "sk.txt", raw))
        else:
            value = skeleton
        fuzz([*PLANNER["plan"], "--instances", str(home_file), "--skeleton", value], "plan")


@budget(15)
@given(script=st.one_of(text_bytes(), program_bytes()))
@example(b"\x00\x1b[31m\xff\xfe binary")
def test_vh_execute_scripts(home_file: Path, script: bytes) -> None:
    with _new_dir() as directory:
        path = _write(Path(directory), "s.txt", script)
        argv = ["vh", "execute", str(path), "--instance", HOME_ID, "--instances", str(home_file)]
        fuzz(argv, "vh execute")


PLANNER_NUMERIC = (
    ("plan", "--tmax"),
    ("plan", "--timeout"),
    ("eval", "--limit"),
    ("eval", "--timeout"),
    ("eval", "--tmax"),
    ("eval", "--seed"),
    ("eval", "--workers"),
    ("vh agree", "--perturb"),
    ("vh agree", "--seed"),
    ("vh agree", "--workers"),
)
WORK_COUNTS = frozenset({"--workers", "--perturb", "--limit"})


@budget(40)
@given(case=st.sampled_from(PLANNER_NUMERIC), value=numbers())
@example(("plan", "--timeout"), "inf")
@example(("plan", "--timeout"), "1e300")
@example(("plan", "--timeout"), "nan")
def test_planner_numeric_flags(home_file: Path, case: tuple[str, str], value: str) -> None:
    command, flag = case
    if flag in WORK_COUNTS and not small_work(value):
        value = "-1"  # accepted large counts: test_every_count_flag_is_bounded
    with _new_dir() as directory:
        argv = _planner_argv(command, Path(directory), home_file)
        fuzz([*argv, flag, value], command, outputs=_outputs(command, Path(directory)))


@budget(20)
@given(
    flag=st.sampled_from(["--skeletons", "--variants", "--embeddings", "--executor"]),
    value=st.one_of(words(), st.just("replay:{file}")),
    replay=text_bytes(),
)
@example("--skeletons", "replay:{file}", pin(b"\xff\xfe{}"))
def test_eval_text_flags(home_file: Path, flag: str, value: str, replay: bytes) -> None:
    if flag == "--executor" and value.startswith("dask://"):
        value = "dask:/" + value[len("dask://") :]  # test_unreachable_dask_scheduler
    pending("non-utf8-files", "{file}" in value and not is_utf8(replay), replay)
    with _new_dir() as directory:
        value = value.replace("{file}", str(_write(Path(directory), "r.jsonl", replay)))
        argv = [*_planner_argv("eval", Path(directory), home_file), flag, value]
        fuzz(argv, "eval", outputs=_outputs("eval", Path(directory)))
