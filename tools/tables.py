"""Regenerate the tables of ``docs/`` from the records committed under ``docs/results/``.

In ``docs/results.md`` and ``docs/benchmarks.md`` a generated table sits between two
marker lines::

    <!-- table: NAME (python tools/tables.py NAME) -->
    ... the table, exactly as ``python tools/tables.py NAME`` prints it ...
    <!-- end table -->

and :data:`REGISTRY` maps NAME to its records (files under ``docs/results/``, written by
the command that made them: a bench script's ``--records``, or ``reduction-lab eval``'s
``results.jsonl`` and ``run.json`` packed with ``--pack-eval``) and to a pure function
from those records to the Markdown. Usage::

    python tools/tables.py NAME             # print the table
    python tools/tables.py --list           # every name, its records, whether committed
    python tools/tables.py --check          # exit 1 naming the first block that differs
    python tools/tables.py --write          # rewrite every block from its records
    python tools/tables.py --pack-eval RUN_DIR DEST_DIR   # eval's records, gzipped
    python tools/tables.py --eval-dir RUN_DIR table2      # a table of any eval --out

Bad input (an unknown name, a marker without its end, a missing record) is one line on
stderr, ``tables.py: error: WHERE: WHAT``, and exit status 2.
"""

from __future__ import annotations

import argparse
import gzip
import importlib.util
import json
import re
import shutil
import sys
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
BENCH = ROOT / "bench"
RESULTS = Path("docs/results")
DOCUMENTS = (Path("docs/results.md"), Path("docs/benchmarks.md"))
MARKER = re.compile(r"<!-- table: (?P<name>[\w.:-]+) \(python tools/tables\.py (?P=name)\) -->")
END = "<!-- end table -->"

Record = dict[str, Any]
Records = tuple[list[Record], ...]


class TableError(Exception):
    """Bad input: a document, a name or a record that cannot give a table."""


@dataclass(frozen=True)
class Entry:
    """A generated table: its records (paths relative to the repository's root) and the
    function that renders them, one list of records per file, as Markdown."""

    name: str
    records: tuple[Path, ...]
    render: Callable[[Records], str]


# --- records ---------------------------------------------------------------------------


def _bench_module(stem: str) -> ModuleType:
    """A bench script as a module (``bench/`` is not a package; its scripts import
    ``common`` from beside them)."""
    if str(BENCH) not in sys.path:
        sys.path.insert(0, str(BENCH))
    name = f"bench_{stem}"
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, BENCH / f"{stem}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def read_records(path: Path) -> list[Record]:
    """A ``.jsonl.gz`` file's records, or a ``.json`` file as one record."""
    if not path.is_file():
        raise TableError(f"{path}: record not committed")
    try:
        if path.name.endswith(".jsonl.gz"):
            with gzip.open(path, "rt", encoding="utf-8") as unpacked:
                return [json.loads(line) for line in unpacked if line.strip()]
        if path.name.endswith(".jsonl"):
            lines = path.read_text(encoding="utf-8").splitlines()
            return [json.loads(line) for line in lines if line.strip()]
        return [json.loads(path.read_text(encoding="utf-8"))]
    except (OSError, ValueError, EOFError) as error:
        raise TableError(f"{path}: not a record file ({type(error).__name__}: {error})") from None


def pack_eval(run: Path, destination: Path) -> None:
    """Copy ``reduction-lab eval``'s records of ``run`` to ``destination``: its
    ``results.jsonl`` gzipped, byte for byte, without a time in the gzip header (so the
    same rows give the same file), and its ``run.json`` (the budget is there)."""
    results, manifest = run / "results.jsonl", run / "run.json"
    for path in (results, manifest):
        if not path.is_file():
            raise TableError(f"{path}: not found (is {run} the --out of reduction-lab eval?)")
    destination.mkdir(parents=True, exist_ok=True)
    with (
        (destination / "results.jsonl.gz").open("wb") as raw,
        gzip.GzipFile(filename="", mode="wb", fileobj=raw, mtime=0) as out,
    ):
        out.write(results.read_bytes())
    shutil.copyfile(manifest, destination / "run.json")


# --- the tables of an eval run ---------------------------------------------------------

EVAL_TABLES = ("table1", "table2", "table3", "every")
"""The tables of ``tables.md``, in its order (:func:`evaluation.tables.tables`)."""


def eval_table(records: Records, which: int) -> str:
    """One table of ``tables.md`` as ``reduction-lab eval`` writes it (its rows and
    legend, not its heading), from the run's ``results.jsonl`` rows and ``run.json``:
    the same rows, the same budget and the same table code as the run itself."""
    from reduction_lab.evaluation.rows import EvalRow
    from reduction_lab.evaluation.tables import summarize, tables

    results, (manifest,) = records
    latest = {}
    for record in results:  # one row per pair, the last, as the run keeps them
        row = EvalRow.from_json(record)
        latest[(row.instance, row.variant)] = row
    table = tables(summarize(latest.values(), manifest["timeout"]))[which]
    lines = ["| " + " | ".join(table.header) + " |"]
    lines.append("| " + " | ".join("---" for _ in table.header) + " |")
    lines += ["| " + " | ".join(row) + " |" for row in table.rows]
    lines += ["", *(f"- {line}" for line in table.legend)]
    return "\n".join(lines)


def eval_entries(directory: Path, prefix: str, packed: bool = True) -> list[Entry]:
    """The tables of the eval run whose records are in ``directory``, named
    ``PREFIX-table1``, ``-table2``, ``-table3``, ``-every``: packed by :func:`pack_eval`
    (``results.jsonl.gz``), or, not ``packed``, eval's ``--out`` itself (``results.jsonl``)."""
    results = directory / ("results.jsonl.gz" if packed else "results.jsonl")
    files = (results, directory / "run.json")

    def render(which: int) -> Callable[[Records], str]:
        return lambda records: eval_table(records, which)

    return [Entry(f"{prefix}-{s}", files, render(k)) for k, s in enumerate(EVAL_TABLES)]


# --- the registry ----------------------------------------------------------------------


def _bench(name: str, stem: str, function: str = "table", record: str | None = None) -> Entry:
    """The table a bench script (``bench/STEM.py``) prints, from its ``--records`` file
    ``docs/results/benchmarks/RECORD.jsonl.gz`` (RECORD: STEM unless given)."""
    path = RESULTS / "benchmarks" / f"{record or stem}.jsonl.gz"
    return Entry(name, (path,), lambda r: getattr(_bench_module(stem), function)(r[0]))


def _planner_entries() -> list[Entry]:
    """The tables of docs/benchmarks.md, "CLMASP planner"."""
    return [
        _bench("planner-ablation", "planner_ablation"),
        _bench("planner-file1007", "planner_ablation", record="planner_file1007"),
        _bench("planner-ground-size", "planner_ground_size"),
        _bench("planner-property2", "planner_property2"),
        _bench("planner-tasp", "planner_tasp"),
    ]


def _virtualhome_entries() -> list[Entry]:
    """The tables of docs/benchmarks.md, "VirtualHome world model": one run of
    ``bench/vh_agreement.py`` and the traced causes of its disagreements."""
    parts = ("preparation", "replay", "perturbation", "kinds", "actions")
    return [
        *(_bench(f"vh-agreement-{part}", "vh_agreement", f"{part}_table") for part in parts),
        _bench("vh-disagreements", "vh_disagreements", "groups_table", "vh_agreement"),
        _bench("vh-disagreements-traced", "vh_disagreements", "traces_table"),
    ]


def _registry() -> dict[str, Entry]:
    entries = [
        _bench("engine-grounding", "engine_grounding"),
        _bench("engine-answer-sets", "engine_answer_sets"),
        _bench("reductions-scaling", "reductions_scaling"),
        _bench("reductions-large", "reductions_large"),
        _bench("theory-enumeration-scopes", "theory_enumeration", "scopes_table"),
        _bench("theory-enumeration-claims", "theory_enumeration", "claims_table"),
        Entry(
            "theory-battery",
            (
                RESULTS / "benchmarks/theory_battery.jsonl.gz",
                RESULTS / "benchmarks/theory_battery_planning.jsonl.gz",
            ),
            lambda r: _bench_module("theory_battery").table(
                _bench_module("theory_battery").merged(r[0], r[1])
            ),
        ),
        _bench("theory-battery-commits", "theory_battery_commits"),
        _bench("theory-hit-rates", "theory_hit_rates", "rates_table"),
        _bench("theory-hit-seeds", "theory_hit_rates", "seeds_table"),
        *_planner_entries(),
        *_virtualhome_entries(),
    ]
    for level in ("low", "high", "paper"):
        entries += eval_entries(RESULTS / level, f"results-{level}")
    entries.append(summary_entry())
    entries += theory_sgr_entries()
    return {entry.name: entry for entry in entries}


def theory_sgr_entries() -> list[Entry]:
    """Tables whose records another command than a bench script writes:
    ``sgr-accuracy`` (``python -m reduction_lab.skeletons.sgr_accuracy --records``)
    and ``startup`` (``bench/startup.py --records``, a run of the current tree)."""

    def sgr(records: Records) -> str:
        from reduction_lab.skeletons.sgr_accuracy import table

        return table(records[0])

    return [
        Entry("sgr-accuracy", (RESULTS / "benchmarks/sgr_accuracy.jsonl.gz",), sgr),
        _bench("startup", "startup"),
    ]


LEVELS = ("low", "high", "paper")
SETTINGS = (
    ("", "defaults"),
    ("lexical-", "SGR lexical"),
    ("strict-", "--strict-skeleton"),
)
"""The runs of docs/results.md: at each noise level, the defaults (directory LEVEL), the
dependency-free SGR backend (lexical-LEVEL), the paper's strict planner (strict-LEVEL)."""


def summary_entry() -> Entry:
    """``results-summary``: the headline figures of every run of docs/results.md, one row
    per (level, setting, variant), from the same rows and table code as each run."""
    runs = [(level, prefix, name) for level in LEVELS for prefix, name in SETTINGS]
    files = tuple(
        path
        for level, prefix, _ in runs
        for path in (
            RESULTS / f"{prefix}{level}/results.jsonl.gz",
            RESULTS / f"{prefix}{level}/run.json",
        )
    )

    def render(records: Records) -> str:
        from reduction_lab.evaluation.rows import EvalRow
        from reduction_lab.evaluation.tables import summarize

        header = (
            "level", "setting", "variant", "n", "R_sol", "R_exec whole plan", "mean GCR",
            "T_ASP median", "timeouts", "ruled out",
        )  # fmt: skip
        lines = ["| " + " | ".join(header) + " |", "| " + " | ".join("---" for _ in header) + " |"]
        for index, (level, _prefix, setting) in enumerate(runs):
            results, (manifest,) = records[2 * index], records[2 * index + 1]
            latest = {}
            for record in results:
                row = EvalRow.from_json(record)
                latest[(row.instance, row.variant)] = row
            for variant, summary in summarize(latest.values(), manifest["timeout"]).items():
                planned = summary.t_asp.n > 0
                cells = (
                    level,
                    setting,
                    variant.name,
                    str(summary.n),
                    summary.solved.format(summary.r_sol_estimate.bound) if variant.asp else "n/a",
                    summary.whole_plan.format(),
                    f"{100 * summary.gcr.mean:.2f}%",
                    summary.t_median.format(unit="s") if planned else "n/a",
                    str(summary.t_asp.timeouts) if variant.asp else "n/a",
                    str(summary.ruled_out) if variant.asp else "n/a",
                )
                lines.append("| " + " | ".join(cells) + " |")
        return "\n".join(lines)

    return Entry("results-summary", files, render)


REGISTRY: Mapping[str, Entry] = _registry()


def regenerate(entry: Entry, root: Path = ROOT) -> str:
    """The table of ``entry`` from its records under ``root``."""
    return entry.render(tuple(read_records(root / path) for path in entry.records))


# --- the marked blocks of the documents ------------------------------------------------


@dataclass(frozen=True)
class Block:
    """A marked block: its name, the line numbers (1-based) of its two markers, and the
    lines between them."""

    name: str
    start: int
    end: int
    lines: tuple[str, ...]


def blocks(document: Path, lines: Sequence[str]) -> list[Block]:
    """The marked blocks of a document's lines; a marker without its end, or an end
    without its marker, is an error naming the line."""
    found: list[Block] = []
    opened: tuple[str, int] | None = None
    for number, line in enumerate(lines, start=1):
        match = MARKER.fullmatch(line.strip())
        if match is not None:
            if opened is not None:
                raise TableError(f"{document}:{number}: table marker inside table {opened[0]}")
            opened = (match["name"], number)
        elif line.strip() == END:
            if opened is None:
                raise TableError(f"{document}:{number}: {END} without its table marker")
            name, start = opened
            found.append(Block(name, start, number, tuple(lines[start : number - 1])))
            opened = None
        elif line.lstrip().startswith("<!-- table:"):
            raise TableError(
                f"{document}:{number}: malformed marker; write "
                "<!-- table: NAME (python tools/tables.py NAME) -->"
            )
    if opened is not None:
        raise TableError(f"{document}:{opened[1]}: table {opened[0]} without {END}")
    return found


def _entry(document: Path, block: Block, registry: Mapping[str, Entry]) -> Entry:
    if block.name not in registry:
        raise TableError(f"{document}:{block.start}: unknown table {block.name}")
    return registry[block.name]


def check(
    documents: Sequence[Path] = DOCUMENTS,
    root: Path = ROOT,
    registry: Mapping[str, Entry] = REGISTRY,
) -> str | None:
    """The first difference between a marked block and its regeneration, as a message
    naming the document, line and table; None if every block is its regeneration."""
    for document in documents:
        lines = (root / document).read_text(encoding="utf-8").splitlines()
        for block in blocks(document, lines):
            expected = regenerate(_entry(document, block, registry), root).splitlines()
            for offset, (have, want) in enumerate(zip(block.lines, expected, strict=False)):
                if have != want:
                    return (
                        f"{document}:{block.start + 1 + offset}: table {block.name} differs "
                        f"from its records: {have!r} where they give {want!r}"
                    )
            if len(block.lines) != len(expected):
                return (
                    f"{document}:{block.start}: table {block.name} has {len(block.lines)} "
                    f"lines, its records give {len(expected)}"
                )
    return None


def write(
    documents: Sequence[Path] = DOCUMENTS,
    root: Path = ROOT,
    registry: Mapping[str, Entry] = REGISTRY,
) -> list[str]:
    """Rewrite every marked block from its records; the names of the blocks changed."""
    changed = []
    for document in documents:
        path = root / document
        text = path.read_text(encoding="utf-8")
        lines = text.splitlines()
        out: list[str] = []
        last = 0
        for block in blocks(document, lines):
            table = regenerate(_entry(document, block, registry), root).splitlines()
            out += lines[last : block.start]
            out += table
            last = block.end - 1
            if tuple(table) != block.lines:
                changed.append(block.name)
        out += lines[last:]
        new = "\n".join(out) + ("\n" if text.endswith("\n") else "")
        if new != text:
            path.write_text(new, encoding="utf-8")
    return changed


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("name", nargs="?", help="print this table")
    parser.add_argument("--list", action="store_true", help="every table and its records")
    parser.add_argument("--check", action="store_true", help="exit 1 if a block differs")
    parser.add_argument("--write", action="store_true", help="rewrite every block")
    parser.add_argument("--pack-eval", nargs=2, type=Path, metavar=("RUN_DIR", "DEST_DIR"))
    parser.add_argument(
        "--eval-dir",
        type=Path,
        metavar="RUN_DIR",
        help=f"print table NAME ({', '.join(EVAL_TABLES)}) of this --out of reduction-lab eval",
    )
    arguments = parser.parse_args(argv)
    try:
        if arguments.pack_eval:
            pack_eval(*arguments.pack_eval)
        elif arguments.eval_dir:
            found = {e.name: e for e in eval_entries(arguments.eval_dir, "run", packed=False)}
            if f"run-{arguments.name}" not in found:
                raise TableError(f"--eval-dir: name one of {', '.join(EVAL_TABLES)}")
            print(regenerate(found[f"run-{arguments.name}"], Path.cwd()))
        elif arguments.list:
            for entry in REGISTRY.values():
                state = [
                    f"{p}{'' if (ROOT / p).is_file() else ' (not committed)'}"
                    for p in entry.records
                ]
                print(f"{entry.name}: {', '.join(state)}")
        elif arguments.check:
            difference = check()
            if difference is not None:
                print(
                    f"tables.py: {difference}; run python tools/tables.py --write", file=sys.stderr
                )
                return 1
        elif arguments.write:
            for name in write():
                print(f"rewrote {name}")
        elif arguments.name:
            if arguments.name not in REGISTRY:
                raise TableError(f"{arguments.name}: unknown table (see --list)")
            print(regenerate(REGISTRY[arguments.name]))
        else:
            parser.error("give a table NAME, --list, --check, --write or --pack-eval")
    except TableError as error:
        print(f"tables.py: error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
