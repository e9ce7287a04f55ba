"""Real programs (``tests/corpus/``) give clingo's answer sets through every oracle.

Each program is grounded over its default universe (the one clingo reaches,
:mod:`reduction_lab.universe`) in both modes, solved by the three oracles and compared
with clingo's own answer sets of the same files, over every atom
(``Model.symbols(atoms=True)``, auxiliary atoms of a translation projected away) and, for
an extended program (aggregates, conditions, directives: translated, in clingo mode
only), also as clingo prints them (``#show``). A combination the engine refuses is listed
with its one-line reason, which the test asserts. Over HU(Π) as the
paper defines it (``--universe text``) the upstream programs give other answer sets:
the reason the reached universe is the default.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import clingo
import pytest
from clingo import Symbol

from reduction_lab.errors import ReductionLabError
from reduction_lab.ground_program import GroundingMode
from reduction_lab.grounding import ground
from reduction_lab.semantics import ORACLES, Oracle, printed_answer_sets, sorted_answer_sets
from reduction_lab.syntax import load_program
from reduction_lab.universe import UniverseKind, program_universe

CORPUS = Path(__file__).parent / "corpus"
MODES: tuple[GroundingMode, ...] = ("exact", "clingo")

Key = tuple[GroundingMode, Oracle | None]
"""A refused combination: (mode, None) for grounding, (mode, oracle) for solving; its
value is the pattern the one-line reason must match."""


REDUCT_REFUSAL = (
    r"--oracle reduct enumerates 2\^\d+ candidates; it is meant for programs with at most "
    r"20 head atoms \(use --oracle clingo or sat\)"
)
"""The reduct oracle's refusal (a pattern: the number of candidates varies by mode)."""


GBIE_EXACT = (
    "grounding would enumerate more than 1000000 rule instances (the rule at "
    "{gbie}:12:1: 4100625 instances over 45 constants and 4 variables, 4100635 with the "
    "rules before it); use --mode clingo or raise --max-ground-rules"
)


EXACT_EXTENDED = (
    r"mode exact: .+ is not supported in exact mode, which reads the paper's r\|_D "
    r"literally, defined for normal and choice rules only: use --mode clingo, .+"
)
"""Exact mode's refusal of an extended program."""


@dataclass(frozen=True)
class Entry:
    name: str
    files: tuple[str, ...]
    refused: dict[Key, str] = field(default_factory=dict)
    upstream: bool = True
    """Copied from a public repository (and then wrong over the text universe)."""
    text_mode: GroundingMode = "exact"
    """The mode in which the text universe is shown to miss clingo's answer sets."""

    def paths(self) -> list[str]:
        return [str(CORPUS / name) for name in self.files]


ENTRIES = (
    Entry(
        "queens2",
        ("clingo/queens2.lp",),
        {(mode, "reduct"): REDUCT_REFUSAL for mode in MODES},
    ),
    Entry(
        "consequences",
        ("clingo/consequences_example.lp",),
        {(mode, "reduct"): REDUCT_REFUSAL for mode in MODES},
    ),
    Entry(
        "gbie1",
        ("clingo/gbie1.lp", "clingo/gbie_sat_01.lp"),
        {
            ("exact", None): re.escape(GBIE_EXACT.format(gbie=CORPUS / "clingo/gbie1.lp")),
            ("clingo", "reduct"): REDUCT_REFUSAL,
        },
        text_mode="clingo",
    ),
    Entry("define", ("guide/define.lp",)),
    Entry(
        "bw",
        ("guide/bw.lp", "guide/bw_ins.lp"),
        {(mode, "reduct"): REDUCT_REFUSAL for mode in MODES},
    ),
    Entry("count_up", ("ours/count_up.lp",), upstream=False),
    Entry("compound_choice", ("ours/compound_choice.lp",), upstream=False),
    Entry("assigned", ("ours/assigned.lp",), upstream=False),
    Entry(
        "aggregates",
        ("ours/aggregates.lp",),
        {("exact", None): EXACT_EXTENDED, ("clingo", "reduct"): REDUCT_REFUSAL},
        upstream=False,
    ),
    Entry("conditions", ("ours/conditions.lp",), {("exact", None): EXACT_EXTENDED}, False),
    Entry("directives", ("ours/directives.lp",), {("exact", None): EXACT_EXTENDED}, False),
)


def clingo_reference(paths: list[str], shown: bool = False) -> set[frozenset[Symbol]]:
    """clingo's answer sets of the files, every atom (or as it prints them); all of them,
    not only the optimal ones (``--opt-mode=ignore``)."""
    control = clingo.Control(["0", "--warn=none", "--opt-mode=ignore"])
    for path in paths:
        control.load(path)
    control.ground([("base", [])])
    found: set[frozenset[Symbol]] = set()
    control.solve(
        on_model=lambda model: found.add(
            frozenset(model.symbols(shown=True) if shown else model.symbols(atoms=True))
        )
    )
    return found


def assert_refused(error: ReductionLabError, pattern: str | None) -> None:
    """The refusal is one line and the expected one."""
    text = str(error)
    assert "\n" not in text
    assert pattern is not None, f"unexpected refusal: {text}"
    assert re.fullmatch(pattern, text), text


@pytest.mark.parametrize("entry", ENTRIES, ids=lambda entry: entry.name)
@pytest.mark.parametrize("mode", MODES)
def test_corpus_program_has_clingos_answer_sets(entry: Entry, mode: GroundingMode) -> None:
    expected = clingo_reference(entry.paths())
    program = load_program(entry.paths())
    try:
        ground_program = ground(program, mode=mode)
    except ReductionLabError as error:
        assert_refused(error, entry.refused.get((mode, None)))
        return
    assert (mode, None) not in entry.refused, "grounding was expected to be refused"
    printed = clingo_reference(entry.paths(), shown=True) if ground_program.translated else None
    for oracle in ORACLES:
        try:
            answers = printed_answer_sets(ground_program, oracle, show_all=True)  # type: ignore[arg-type]
        except ReductionLabError as error:
            assert_refused(error, entry.refused.get((mode, oracle)))  # type: ignore[arg-type]
            continue
        assert (mode, oracle) not in entry.refused, f"{oracle} was expected to refuse"
        assert {frozenset(answer) for answer in answers} == expected, oracle
        if printed is not None:
            shown = printed_answer_sets(ground_program, oracle)  # type: ignore[arg-type]
            assert {frozenset(answer) for answer in shown} == printed, oracle


@pytest.mark.parametrize("entry", [e for e in ENTRIES if e.upstream], ids=lambda e: e.name)
def test_the_text_universe_misses_clingos_answer_sets(entry: Entry) -> None:
    program = load_program(entry.paths())
    universe = program_universe(program, UniverseKind.TEXT)
    assert universe.extra, "clingo reaches terms the text lacks"
    over_text = ground(program, universe.terms, mode=entry.text_mode)
    answers = {frozenset(a) for a in sorted_answer_sets(over_text, "clingo")}
    assert answers != clingo_reference(entry.paths())
