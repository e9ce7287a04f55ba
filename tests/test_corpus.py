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
from reduction_lab.unsupported import UNSUPPORTED, Construct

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

EXACT: dict[Key, str] = {("exact", None): EXACT_EXTENDED}
REDUCT_BOTH: dict[Key, str] = {(mode, "reduct"): REDUCT_REFUSAL for mode in MODES}
REDUCT_CLINGO: dict[Key, str] = {("clingo", "reduct"): REDUCT_REFUSAL}


def reason(text: str) -> str:
    """The pattern of a refusal with this reason, after the file:line:col it names."""
    return ".*" + re.escape(text)


def head_cycle(atoms: str) -> str:
    """The refusal of a disjunctive head whose ``atoms`` share a loop."""
    shown = f"disjunctive head with a head cycle ({atoms} of one head share a loop)"
    return f"{shown} is not supported: {UNSUPPORTED[Construct.DISJUNCTION]}"


def both(text: str) -> dict[Key, str]:
    """Grounding refused in both modes, for this reason."""
    return {(mode, None): reason(text) for mode in MODES}


@dataclass(frozen=True)
class Entry:
    name: str
    files: tuple[str, ...]
    refused: dict[Key, str] = field(default_factory=dict)
    text_differs: bool = False
    """Over the text universe it has other answer sets than clingo's (asserted)."""
    text_mode: GroundingMode = "exact"
    """The mode in which the text universe is shown to miss clingo's answer sets."""
    slow: tuple[Key, ...] = ()
    """Oracles left out here for time only (the reduct oracle's 2^n candidates near n = 20):
    most agree with clingo when run, in 3 to 9 s; three did not finish in 20 s (see
    docs/definitions.md)."""

    def paths(self) -> list[str]:
        return [str(CORPUS / name) for name in self.files]


ENTRIES = (
    Entry(
        "queens2",
        ("clingo/queens2.lp",),
        REDUCT_BOTH,
        text_differs=True,
    ),
    Entry(
        "consequences",
        ("clingo/consequences_example.lp",),
        REDUCT_BOTH,
        text_differs=True,
    ),
    Entry(
        "gbie1",
        ("clingo/gbie1.lp", "clingo/gbie_sat_01.lp"),
        {
            ("exact", None): re.escape(GBIE_EXACT.format(gbie=CORPUS / "clingo/gbie1.lp")),
            ("clingo", "reduct"): REDUCT_REFUSAL,
        },
        text_differs=True,
        text_mode="clingo",
    ),
    Entry("define", ("guide/define.lp",), text_differs=True),
    Entry(
        "bw",
        ("guide/bw.lp", "guide/bw_ins.lp"),
        REDUCT_BOTH,
        text_differs=True,
    ),
    Entry("count_up", ("ours/count_up.lp",)),
    Entry("compound_choice", ("ours/compound_choice.lp",)),
    Entry("assigned", ("ours/assigned.lp",)),
    Entry(
        "aggregates",
        ("ours/aggregates.lp",),
        {("exact", None): EXACT_EXTENDED, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry("conditions", ("ours/conditions.lp",), EXACT),
    Entry("directives", ("ours/directives.lp",), EXACT),
    Entry("guide:aggr", ("guide/aggr.lp",), {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL}),
    Entry("guide:arithc", ("guide/arithc.lp",), slow=(("exact", "reduct"), ("clingo", "reduct"))),
    Entry("guide:arithf", ("guide/arithf.lp",), {("exact", "reduct"): REDUCT_REFUSAL}),
    Entry("guide:base", ("guide/base.lp",)),
    Entry("guide:basic", ("guide/basic.lp",), EXACT),
    Entry("guide:bird", ("guide/bird.lp",)),
    Entry("guide:blocks", ("guide/blocks.lp", "guide/world0.lp"), EXACT),
    Entry("guide:bool", ("guide/bool.lp",), EXACT),
    Entry("guide:c1", ("guide/c1.lp",)),
    Entry("guide:color", ("guide/color.lp", "guide/graph.lp"), REDUCT_BOTH),
    Entry("guide:cond", ("guide/cond.lp",), EXACT, slow=(("clingo", "reduct"),)),
    Entry("guide:const", ("guide/const.lp",)),
    Entry("guide:costs", ("guide/costs.lp",), slow=(("exact", "reduct"), ("clingo", "reduct"))),
    Entry(
        "guide:dl1",
        ("guide/dl1.lp",),
        both("theory atom is not supported: theory atoms need a theory solver outside the engine"),
    ),
    Entry(
        "guide:dl2",
        ("guide/dl2.lp",),
        both("theory atom is not supported: theory atoms need a theory solver outside the engine"),
    ),
    Entry(
        "guide:dl3",
        ("guide/dl3.lp",),
        both("theory atom is not supported: theory atoms need a theory solver outside the engine"),
    ),
    Entry("guide:dynamic", ("guide/dynamic.lp",), EXACT),
    Entry("guide:ext", ("guide/ext.lp",), EXACT),
    Entry(
        "guide:flow",
        ("guide/flow.lp", "guide/shop.lp"),
        both("theory atom is not supported: theory atoms need a theory solver outside the engine"),
    ),
    Entry("guide:fly", ("guide/fly.lp", "guide/bird.lp")),
    Entry("guide:flycn", ("guide/flycn.lp", "guide/bird.lp")),
    Entry("guide:flynn", ("guide/flynn.lp", "guide/bird.lp"), EXACT),
    Entry(
        "guide:gcd",
        ("guide/gcd.lp",),
        both("script function call '@gcd' is not supported: the engine runs no embedded code"),
    ),
    Entry(
        "guide:gcdpy",
        ("guide/gcd-py.lp", "guide/gcd.lp"),
        both("#script is not supported: the engine runs no embedded code"),
    ),
    Entry("guide:gfly", ("guide/gfly.lp", "guide/bird.lp")),
    Entry("guide:graph", ("guide/graph.lp",), REDUCT_BOTH),
    Entry("guide:ham", ("guide/ham.lp", "guide/graph.lp"), REDUCT_BOTH),
    Entry(
        "guide:hammin",
        ("guide/ham.lp", "guide/min.lp", "guide/costs.lp", "guide/graph.lp"),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry("guide:include", ("guide/include.lp",)),
    Entry("guide:int", ("guide/int.lp",)),
    Entry(
        "guide:lesscard",
        ("guide/less-cardinality.lp",),
        both("syntax error, unexpected (, expecting )"),
    ),
    Entry("guide:level", ("guide/level.lp",), EXACT),
    Entry(
        "guide:lp1",
        ("guide/lp1.lp",),
        both("theory atom is not supported: theory atoms need a theory solver outside the engine"),
    ),
    Entry(
        "guide:lp2",
        ("guide/lp2.lp",),
        both("theory atom is not supported: theory atoms need a theory solver outside the engine"),
    ),
    Entry("guide:nsign", ("guide/nsign.lp",), EXACT),
    Entry("guide:opt", ("guide/opt.lp",), {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL}),
    Entry("guide:optp8", ("guide/optimize_p8.lp",), both("lexer error, unexpected #optimize")),
    Entry(
        "guide:pareto",
        ("guide/pareto.lp",),
        both("script function call '@cat' is not supported: the engine runs no embedded code"),
    ),
    Entry("guide:part", ("guide/part.lp",), EXACT),
    Entry(
        "guide:partpy",
        ("guide/part-py.lp",),
        both("#script is not supported: the engine runs no embedded code"),
    ),
    Entry("guide:pool", ("guide/pool.lp",)),
    Entry("guide:pref1", ("guide/preference1.lp",), both("lexer error, unexpected #preference")),
    Entry("guide:priority", ("guide/priority.lp",), EXACT),
    Entry("guide:psign", ("guide/psign.lp",), EXACT),
    Entry("guide:queensC", ("guide/queensC.lp",), both("lexer error, unexpected $")),
    Entry(
        "guide:rng",
        ("guide/rng.lp",),
        both("script function call '@rng' is not supported: the engine runs no embedded code"),
    ),
    Entry("guide:sfly", ("guide/sfly.lp",)),
    Entry("guide:shop", ("guide/shop.lp",)),
    Entry("guide:showa", ("guide/showa.lp",)),
    Entry("guide:showt", ("guide/showt.lp",)),
    Entry("guide:sort", ("guide/sort.lp",), EXACT),
    Entry("guide:subset", ("guide/subset.lp",), EXACT),
    Entry("guide:symbc", ("guide/symbc.lp",), REDUCT_BOTH),
    Entry(
        "guide:term",
        ("guide/term.lp",),
        both("script function call '@g' is not supported: the engine runs no embedded code"),
    ),
    Entry(
        "guide:toh",
        ("guide/toh_enc.lp", "guide/toh_ins.lp"),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry("guide:unify", ("guide/unify.lp",)),
    Entry(
        "clingo-app:aggregates",
        ("clingo/app/clingo/tests/lp/aggregates.lp",),
        {
            **EXACT,
            ("clingo", None): reason(head_cycle("asstwo(s3,0) and asstwo(s3,1)")),
        },
    ),
    Entry(
        "clingo-app:elevator",
        ("clingo/app/clingo/tests/lp/elevator.lp",),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry("clingo-app:external", ("clingo/app/clingo/tests/lp/external.lp",), EXACT),
    Entry("clingo-app:istop", ("clingo/app/clingo/tests/lp/istop.lp",)),
    Entry("clingo-app:numbers", ("clingo/app/clingo/tests/lp/numbers.lp",)),
    Entry(
        "clingo-app:project",
        ("clingo/app/clingo/tests/lp/project.lp",),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry(
        "clingo-app:show",
        ("clingo/app/clingo/tests/lp/show.lp",),
        EXACT,
        slow=(("clingo", "reduct"),),
    ),
    Entry(
        "clingo-app:subset",
        ("clingo/app/clingo/tests/lp/subset.lp",),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry(
        "clingo:15p1",
        (
            "clingo/examples/clingo/15puzzle/encoding.lp",
            "clingo/examples/clingo/15puzzle/instance1.lp",
        ),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry(
        "clingo:bw",
        (
            "clingo/examples/clingo/blocksworld/world.lp",
            "clingo/examples/clingo/blocksworld/blocks_01.lp",
        ),
        EXACT,
    ),
    Entry(
        "clingo:cannot",
        ("clingo/examples/clingo/cannot/example.lp",),
        both("theory atom is not supported: theory atoms need a theory solver outside the engine"),
    ),
    Entry("clingo:chem", ("clingo/examples/clingo/chemistry/chemistry.lp",), EXACT),
    Entry(
        "clingo:chemext",
        (
            "clingo/examples/clingo/chemistry/chemistry.lp",
            "clingo/examples/clingo/chemistry/external.lp",
        ),
        EXACT,
    ),
    Entry(
        "clingo:context",
        ("clingo/examples/clingo/context/encoding.lp",),
        both("script function call '@test' is not supported: the engine runs no embedded code"),
    ),
    Entry(
        "clingo:cover",
        ("clingo/examples/clingo/cover/cover.lp", "clingo/examples/clingo/cover/instance.lp"),
        both("script function call '@vertex' is not supported: the engine runs no embedded code"),
    ),
    Entry(
        "clingo:coverpre",
        ("clingo/examples/clingo/cover/preprocess.lp", "clingo/examples/clingo/cover/instance.lp"),
        both("script function call '@fix' is not supported: the engine runs no embedded code"),
    ),
    Entry(
        "clingo:dl",
        ("clingo/examples/clingo/dl/fsE.lp", "clingo/examples/clingo/dl/fsI.lp"),
        both("theory atom is not supported: theory atoms need a theory solver outside the engine"),
    ),
    Entry("clingo:domains", ("clingo/examples/clingo/domains/instance.lp",), EXACT),
    Entry(
        "clingo:dot",
        ("clingo/examples/clingo/dot-propagator/test.lp",),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry("clingo:excel", ("clingo/examples/clingo/excel/example.lp",)),
    Entry(
        "clingo:extending",
        ("clingo/examples/clingo/extending/example.lp",),
        both("script function call '@divisors' is not supported: the engine runs no embedded code"),
    ),
    Entry("clingo:external", ("clingo/examples/clingo/external/external.lp",), EXACT),
    Entry("clingo:gac", ("clingo/examples/clingo/gac/example.lp",), EXACT),
    Entry("clingo:heur", ("clingo/examples/clingo/heuristic/instance.lp",)),
    Entry(
        "clingo:hit",
        ("clingo/examples/clingo/hit/example.lp",),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry("clingo:iclingo", ("clingo/examples/clingo/iclingo/example.lp",), EXACT),
    Entry("clingo:incqueens", ("clingo/examples/clingo/incqueens/incqueens.lp",), EXACT),
    Entry("clingo:itersolve", ("clingo/examples/clingo/itersolve/program.lp",)),
    Entry("clingo:load", ("clingo/examples/clingo/load/program.lp",)),
    Entry(
        "clingo:tohE",
        ("clingo/examples/clingo/multishot/tohE.lp", "clingo/examples/clingo/multishot/tohI.lp"),
        EXACT,
        slow=(("clingo", "reduct"),),
    ),
    Entry(
        "clingo:opt1",
        ("clingo/examples/clingo/opt-enum/example1.lp",),
        EXACT,
        slow=(("clingo", "reduct"),),
    ),
    Entry(
        "clingo:opt2",
        ("clingo/examples/clingo/opt-enum/example2.lp",),
        EXACT,
        slow=(("clingo", "reduct"),),
    ),
    Entry(
        "clingo:robots",
        ("clingo/examples/clingo/robots/robots.lp", "clingo/examples/clingo/robots/board.lp"),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry(
        "clingo:solitaire",
        (
            "clingo/examples/clingo/solitaire/solitaire.lp",
            "clingo/examples/clingo/solitaire/instance.lp",
        ),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry(
        "clingo:stats",
        ("clingo/examples/clingo/stats/example.lp",),
        {
            **EXACT,
            ("clingo", None): reason(head_cycle("a and b")),
        },
    ),
    Entry("clingo:tmode", ("clingo/examples/clingo/tmode/example.lp",), EXACT),
    Entry("clingo:tmode2", ("clingo/examples/clingo/tmode/example2.lp",), EXACT),
    Entry(
        "clingo:unblock1",
        ("clingo/examples/clingo/unblock/unblock.lp", "clingo/examples/clingo/unblock/inst1.lp"),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry(
        "clingo:unblock3",
        ("clingo/examples/clingo/unblock/unblock.lp", "clingo/examples/clingo/unblock/inst3.lp"),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry("clingo:wf", ("clingo/examples/clingo/well-founded/example.lp",), EXACT),
    Entry(
        "gringo:acyc",
        ("clingo/examples/gringo/acyc/encoding.lp", "clingo/examples/gringo/acyc/instance.lp"),
        both(
            "#edge is not supported: a solver directive the engine's three semantics do not share"
        ),
    ),
    Entry("gringo:ast", ("clingo/examples/gringo/ast/example.lp",), EXACT),
    Entry(
        "gringo:gbie2",
        ("clingo/examples/gringo/gbie/gbie2.lp", "clingo/gbie_sat_01.lp"),
        both(
            "anonymous variable '_' in a negative literal is not supported: "
            + UNSUPPORTED[Construct.ANONYMOUS_IN_NEGATIVE]
        ),
    ),
    Entry(
        "gringo:prime",
        (
            "clingo/examples/gringo/prime-implicants/encoding.lp",
            "clingo/examples/gringo/prime-implicants/instance.lp",
        ),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry(
        "gringo:project",
        ("clingo/examples/gringo/project/example.lp",),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry(
        "gringo:reccond",
        (
            "clingo/examples/gringo/rec-cond/encoding.lp",
            "clingo/examples/gringo/rec-cond/instance.lp",
        ),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry(
        "gringo:sort",
        ("clingo/examples/gringo/sort/encoding.lp",),
        both("script function call '@gather' is not supported: the engine runs no embedded code"),
    ),
    Entry(
        "gringo:subset",
        ("clingo/examples/gringo/subset/example.lp",),
        {**EXACT, ("clingo", "reduct"): REDUCT_REFUSAL},
    ),
    Entry(
        "gringo:toh",
        ("clingo/examples/gringo/toh/tohE.lp", "clingo/examples/gringo/toh/tohI.lp"),
        EXACT,
        slow=(("clingo", "reduct"),),
    ),
    Entry(
        "clingo-dl:taskdl",
        ("clingo-dl/encoding-dl.lp", "clingo-dl/tai4_4_1.lp"),
        both("theory atom is not supported: theory atoms need a theory solver outside the engine"),
    ),
    Entry(
        "course:planning",
        ("course/encodings/planning-encoding.lp", "course/encodings/planning-instance.lp"),
        EXACT,
    ),
    Entry(
        "course:tsp-compact",
        ("course/encodings/tsp-compact.lp", "course/encodings/cities.lp"),
        {**EXACT, **REDUCT_CLINGO},
    ),
    Entry(
        "course:tsp-core",
        ("course/encodings/tsp-core.lp", "course/encodings/cities.lp"),
        {**EXACT, **REDUCT_CLINGO},
    ),
    Entry(
        "course:tsp-minimize",
        ("course/encodings/tsp-minimize.lp", "course/encodings/cities.lp"),
        {**EXACT, **REDUCT_CLINGO},
    ),
    Entry(
        "course:tsp-weak",
        ("course/encodings/tsp-weak-constraint.lp", "course/encodings/cities.lp"),
        {**EXACT, **REDUCT_CLINGO},
    ),
    Entry("course:queens", ("course/encodings/queens.lp",), EXACT),
    Entry("course:queens-opt", ("course/encodings/queens-opt.lp",), EXACT),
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
    try:
        ground_program = ground(load_program(entry.paths()), mode=mode)
    except ReductionLabError as error:
        assert_refused(error, entry.refused.get((mode, None)))
        return
    assert (mode, None) not in entry.refused, "grounding was expected to be refused"
    expected = clingo_reference(entry.paths())
    printed = clingo_reference(entry.paths(), shown=True) if ground_program.translated else None
    for oracle in ORACLES:
        if (mode, oracle) in entry.slow:
            continue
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


@pytest.mark.parametrize("entry", [e for e in ENTRIES if e.text_differs], ids=lambda e: e.name)
def test_the_text_universe_misses_clingos_answer_sets(entry: Entry) -> None:
    program = load_program(entry.paths())
    universe = program_universe(program, UniverseKind.TEXT)
    assert universe.extra, "clingo reaches terms the text lacks"
    over_text = ground(program, universe.terms, mode=entry.text_mode)
    answers = {frozenset(a) for a in sorted_answer_sets(over_text, "clingo")}
    assert answers != clingo_reference(entry.paths())
