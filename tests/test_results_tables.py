"""The tables of docs/ are their records' regeneration (tools/tables.py), byte for byte."""

from __future__ import annotations

import gzip
import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
FIXTURE = Path("tests/fixtures/eval-high")

spec = importlib.util.spec_from_file_location("tables_tool", ROOT / "tools/tables.py")
assert spec is not None and spec.loader is not None
tables = importlib.util.module_from_spec(spec)
sys.modules["tables_tool"] = tables
spec.loader.exec_module(tables)


def test_every_marked_table_in_docs_is_its_records_regeneration() -> None:
    assert tables.check() is None
    assert tables.main(["--check"]) == 0


def test_every_marked_table_has_committed_records() -> None:
    for document in tables.DOCUMENTS:
        lines = (ROOT / document).read_text(encoding="utf-8").splitlines()
        for block in tables.blocks(document, lines):
            entry = tables.REGISTRY[block.name]
            for path in entry.records:
                assert (ROOT / path).is_file(), (block.name, path)
                assert path.parts[:2] == ("docs", "results"), path


def _toy(tmp_path: Path, body: str) -> tuple[Path, dict[str, object]]:
    """A repository root with one document and a registry of one table, ``toy``."""
    (tmp_path / "docs/results").mkdir(parents=True)
    records = Path("docs/results/toy.jsonl.gz")
    with gzip.open(tmp_path / records, "wt", encoding="utf-8") as out:
        out.write('{"x": 1}\n{"x": 22}\n')
    entry = tables.Entry(
        "toy", (records,), lambda r: "| x |\n|---|\n" + "\n".join(f"| {x['x']} |" for x in r[0])
    )
    (tmp_path / "docs/doc.md").write_text(body, encoding="utf-8")
    return tmp_path, {"toy": entry}


MARK = "<!-- table: toy (python tools/tables.py toy) -->"


def test_check_names_the_first_difference_and_write_repairs_it(tmp_path: Path) -> None:
    body = f"# Doc\n\n{MARK}\n| x |\n|---|\n| 1 |\n| 2 |\n<!-- end table -->\n\nprose 2\n"
    root, registry = _toy(tmp_path, body)
    documents = [Path("docs/doc.md")]
    found = tables.check(documents, root, registry)
    assert found is not None
    assert found.startswith("docs/doc.md:7: table toy differs")
    assert "'| 2 |'" in found and "'| 22 |'" in found
    assert tables.write(documents, root, registry) == ["toy"]
    assert tables.check(documents, root, registry) is None
    text = (root / "docs/doc.md").read_text(encoding="utf-8")
    assert text == body.replace("| 2 |", "| 22 |")
    assert tables.write(documents, root, registry) == []  # already its regeneration


def test_check_counts_missing_or_extra_lines(tmp_path: Path) -> None:
    body = f"{MARK}\n| x |\n|---|\n| 1 |\n| 22 |\n| 3 |\n<!-- end table -->\n"
    root, registry = _toy(tmp_path, body)
    found = tables.check([Path("docs/doc.md")], root, registry)
    assert found == "docs/doc.md:1: table toy has 5 lines, its records give 4"


@pytest.mark.parametrize(
    ("body", "message"),
    [
        (f"a\n{MARK}\n| x |\n", "docs/doc.md:2: table toy without <!-- end table -->"),
        ("a\n<!-- end table -->\n", "docs/doc.md:2: <!-- end table --> without its table marker"),
        (
            "<!-- table: other (python tools/tables.py other) -->\n<!-- end table -->\n",
            "docs/doc.md:1: unknown table other",
        ),
        ("<!-- table: toy -->\n", "docs/doc.md:1: malformed marker"),
        (f"{MARK}\n{MARK}\n", "docs/doc.md:2: table marker inside table toy"),
    ],
)
def test_bad_documents_are_named(tmp_path: Path, body: str, message: str) -> None:
    root, registry = _toy(tmp_path, body)
    with pytest.raises(tables.TableError) as raised:
        tables.check([Path("docs/doc.md")], root, registry)
    assert str(raised.value).startswith(message)


def test_a_missing_record_is_named(tmp_path: Path) -> None:
    root, registry = _toy(tmp_path, f"{MARK}\n<!-- end table -->\n")
    (root / "docs/results/toy.jsonl.gz").unlink()
    with pytest.raises(tables.TableError, match=r"toy\.jsonl\.gz: record not committed"):
        tables.check([Path("docs/doc.md")], root, registry)


def test_cli_exit_statuses(capsys: pytest.CaptureFixture[str]) -> None:
    assert tables.main(["no-such-table"]) == 2
    assert (
        capsys.readouterr().err == "tables.py: error: no-such-table: unknown table (see --list)\n"
    )
    assert tables.main(["engine-answer-sets"]) == 0
    assert capsys.readouterr().out.startswith("| program | ground rules |")


def _sections(markdown: str) -> dict[str, str]:
    """The body of each ``## `` section of ``tables.md``, without its heading."""
    found = {}
    for part in markdown.split("\n## ")[1:]:
        title, _, body = part.partition("\n\n")
        found[title] = body.rstrip("\n")
    return found


def test_eval_entries_give_the_tables_eval_wrote() -> None:
    """On a small run of ``reduction-lab eval`` (the fixture: its rows, manifest and
    ``tables.md``), each entry is the section of ``tables.md`` eval wrote."""
    sections = _sections((ROOT / FIXTURE / "tables.md").read_text(encoding="utf-8"))
    entries = tables.eval_entries(FIXTURE, "fixture")
    assert [e.name for e in entries] == [
        "fixture-table1",
        "fixture-table2",
        "fixture-table3",
        "fixture-every",
    ]
    titles = [t for t in sections if t != "Legend"]
    assert len(titles) == len(entries)
    for title, entry in zip(titles, entries, strict=True):
        assert tables.regenerate(entry) == sections[title], title


def test_pack_eval_keeps_the_rows_byte_for_byte(tmp_path: Path) -> None:
    run = tmp_path / "run"
    run.mkdir()
    with gzip.open(ROOT / FIXTURE / "results.jsonl.gz", "rb") as packed:
        rows = packed.read()
    (run / "results.jsonl").write_bytes(rows)
    (run / "run.json").write_bytes((ROOT / FIXTURE / "run.json").read_bytes())
    tables.pack_eval(run, tmp_path / "a")
    tables.pack_eval(run, tmp_path / "b")
    first = (tmp_path / "a/results.jsonl.gz").read_bytes()
    assert first == (tmp_path / "b/results.jsonl.gz").read_bytes()  # no time in the header
    assert first == (ROOT / FIXTURE / "results.jsonl.gz").read_bytes()
    assert gzip.decompress(first) == rows
    with pytest.raises(tables.TableError, match="not found"):
        tables.pack_eval(tmp_path / "nothing", tmp_path / "c")


def test_bench_records_are_reproducible_and_reprinted(tmp_path: Path) -> None:
    sys.path.insert(0, str(ROOT / "bench"))
    import common

    records: list[dict[str, object]] = [{"kind": "run", "date": "2026-01-01"}, {"a": 1.5, "b": "é"}]
    common.write_jsonl_gz(tmp_path / "a.jsonl.gz", records)
    common.write_jsonl_gz(tmp_path / "b.jsonl.gz", records)
    assert (tmp_path / "a.jsonl.gz").read_bytes() == (tmp_path / "b.jsonl.gz").read_bytes()
    assert common.read_jsonl_gz(tmp_path / "a.jsonl.gz") == records
    assert common.measurements(records) == records[1:]
    # a script's --from-records prints what the registry gives for the committed record
    path = ROOT / "docs/results/benchmarks/engine_answer_sets.jsonl.gz"
    printed = subprocess.run(
        [sys.executable, "bench/engine_answer_sets.py", "--from-records", str(path)],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    ).stdout
    assert printed == tables.regenerate(tables.REGISTRY["engine-answer-sets"]) + "\n"
    assert json.loads(gzip.decompress(path.read_bytes()).splitlines()[0])["kind"] == "run"


def test_planner_ablation_records_keep_the_stamps_its_table_needs(tmp_path: Path) -> None:
    """``--records`` of a (tiny) ablation run keeps the records of ``--out`` as written,
    with their commit and timeout, after a first record of the run (its command, date and
    load), so ``--from-records`` prints what ``--summarize-only`` prints from ``--out``."""
    fixture = ROOT / "tests/fixtures/planner_ablation.jsonl.gz"
    out = tmp_path / "out.jsonl"
    out.write_bytes(gzip.decompress(fixture.read_bytes()))
    script = ["bench/planner_ablation.py", "--out", str(out), "--timeout", "10"]

    def printed(*arguments: str) -> str:
        command = [sys.executable, *script, *arguments]
        return subprocess.run(command, capture_output=True, text=True, check=True, cwd=ROOT).stdout

    again = tmp_path / "again.jsonl.gz"
    summarized = printed("--summarize-only", "--records", str(again))
    assert summarized.startswith("| variant | instances | R_sol |")
    run, *pairs = tables.read_records(again)
    assert pairs == tables.read_records(fixture)
    assert run["kind"] == "run" and "--summarize-only" in run["command"]
    assert {"date", "commit", "load_average"} <= run.keys()
    assert printed("--from-records", str(fixture)) == summarized
    assert printed("--from-records", str(again)) == summarized
    records = tables.read_records(fixture)
    assert {(r["timeout"], bool(r["commit"])) for r in records} == {(10.0, True)}


def test_vh_agreement_tables_from_its_records() -> None:
    """The record of a tiny run (2 programs on six scenes, one perturbation each)."""
    records = tables.read_records(ROOT / "tests/fixtures/vh_agreement.jsonl.gz")
    module = tables._bench_module("vh_agreement")
    replay = module.replay_table(records).splitlines()
    assert replay[0] == "| scene | instances | replay agrees | rate |"
    assert replay[-1] == "| all | 6 | 6 | 100.0% |"
    assert module.preparation_table(records).splitlines()[2] == "| 1 | 2 | 1 | 0 | 1 |"
    assert module.perturbation_table(records).splitlines()[2] == "| 2 | 4 | 0 | 0 |"


def test_vh_disagreements_groups_a_program_on_several_scenes() -> None:
    why = "model rejects line {} [FIND] <sink> ({}): uncertain"
    report = {
        "replay": {
            "disagreements": [
                {"id": "d/file1_2@scene1", "why": why.format(3, 41)},
                {"id": "d/file1_2@scene4", "why": why.format(3, 57)},
                {
                    "id": "d/file9_1@scene2",
                    "why": "model rejects line 2 [EAT] <plate> (7): not_close",
                },
            ]
        },
        "model_only": [],
    }
    records = [{"kind": "run"}, {"kind": "agreement", "report": report}]
    module = tables._bench_module("vh_disagreements")
    rows = module.groups_table(records).splitlines()[2:]
    assert rows == [
        "| `d/file1_2` | 1,4 | model rejects line L [FIND] <sink> (N): uncertain |",
        "| `d/file9_1` | 2 | model rejects line L [EAT] <plate> (N): not_close |",
    ]
    assert module.summary(records).splitlines()[:2] == [
        "3 disagreements, 2 groups",
        "by reason: not_close 1, uncertain 2",
    ]
    traced = [
        {"kind": "run"},
        {"kind": "trace", "id": "a@scene1", "why": "w", "cause": "grab origin: x"},
        {"kind": "trace", "id": "b@scene2", "why": "w", "cause": "instance not in the file"},
    ]
    assert module.traces_table(traced).endswith("traced 1 of 2: grab origin 1")
    nothing = [{"kind": "agreement", "report": {"replay": {"disagreements": []}}}]
    assert module.groups_table(nothing).startswith("No replay disagreement")
    assert module.traces_table([{"kind": "run"}]).startswith("No disagreement to trace")


def test_planner_property2_counts_verdicts_per_encoding() -> None:
    def record(encoding: str, loop: str, vacuous: bool, reduced: bool) -> dict[str, object]:
        verdicts = {"admissible": "holds", "loop-admissible": loop}
        sizes = {"domain_size": 5 if reduced else 9, "universe_size": 9}
        return {"encoding": encoding, "verdicts": verdicts, "vacuous": vacuous, **sizes}

    records = [
        {"kind": "run"},
        record("listing", "holds", False, True),
        record("listing", "unknown", True, True),
        record("strict", "fails", False, False),
        {"encoding": "strict", "error": "bad"},
    ]
    rows = tables._bench_module("planner_property2").table(records).splitlines()[2:]
    assert rows == [
        "| Listing (T1<=T2, Tm<=t) | 2 | 2 | 1 / 0 / 1 | 2 / 0 / 0 | 1 | 1 | 0 |",
        "| planner (T1<T2, Tm=t) | 2 | 0 | 0 / 1 / 0 | 1 / 0 / 0 | 0 | 0 | 1 |",
    ]


def test_eval_dir_prints_a_table_of_any_eval_output(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``--eval-dir`` reads eval's ``--out`` as it is (``results.jsonl``, not packed)."""
    with gzip.open(ROOT / FIXTURE / "results.jsonl.gz", "rb") as packed:
        (tmp_path / "results.jsonl").write_bytes(packed.read())
    (tmp_path / "run.json").write_bytes((ROOT / FIXTURE / "run.json").read_bytes())
    assert tables.main(["--eval-dir", str(tmp_path), "table3"]) == 0
    sections = _sections((ROOT / FIXTURE / "tables.md").read_text(encoding="utf-8"))
    assert capsys.readouterr().out == sections["Table 3: SGR and ASP solving"] + "\n"
    assert tables.main(["--eval-dir", str(tmp_path), "table9"]) == 2
    assert "name one of table1, table2, table3, every" in capsys.readouterr().err


def test_sgr_accuracy_records_give_the_table_it_printed(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``--records`` of the SGR accuracy measure (a module, not a bench script) holds
    the rows the registry's ``sgr-accuracy`` renders: the table the run printed."""
    from conftest import virtualhome_data_or_skip

    from reduction_lab.skeletons import sgr_accuracy
    from reduction_lab.virtualhome import instances

    located = virtualhome_data_or_skip()
    path = tmp_path / "i.jsonl"
    instances.write_jsonl(sgr_accuracy.scene_program_instances(located, [1], 3), path)
    records = tmp_path / "sgr.jsonl.gz"
    arguments = ["--instances", str(path), "--level", "none", "--level", "high"]
    data = ["--data-dir", str(located.root)]
    assert sgr_accuracy.main([*arguments, *data, "--records", str(records)]) == 0
    printed = capsys.readouterr().out
    written = tables.read_records(records)
    assert written[0]["kind"] == "run" and written[0]["command"].startswith(
        f"python -m reduction_lab.skeletons.sgr_accuracy --instances {path}"
    )
    assert [(r["level"], r["instances"]) for r in written[1:]] == [("none", 3), ("high", 3)]
    assert sgr_accuracy.table(written) + "\n" == printed
    assert "| lexical | none | 3 | – |" in printed
    missing = tmp_path / "no/such/sgr.jsonl.gz"
    assert sgr_accuracy.main([*arguments, *data, "--records", str(missing)]) == 2
    assert capsys.readouterr().err == f"error: --records {missing}: no such directory\n"


def test_the_theory_battery_table_takes_a_claim_remeasured_from_the_later_run() -> None:
    battery = tables._bench_module("theory_battery")
    run = {"kind": "run"}
    first = [run, {"claim": "a", "n": 1}, {"claim": "p", "n": 8}, {"claim": "b", "n": 1}]
    later = [run, {"claim": "p", "n": 30}, {"claim": "p + q (together)", "n": 30}]
    assert [(r["claim"], r["n"]) for r in battery.merged(first, later)] == [
        ("a", 1),
        ("p", 30),
        ("b", 1),
        ("p + q (together)", 30),
    ]


def test_startup_from_records_prints_the_registry_table() -> None:
    path = ROOT / "docs/results/benchmarks/startup.jsonl.gz"
    printed = subprocess.run(
        [sys.executable, "bench/startup.py", "--from-records", str(path)],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    ).stdout
    assert printed == tables.regenerate(tables.REGISTRY["startup"]) + "\n"
