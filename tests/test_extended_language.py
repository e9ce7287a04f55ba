"""The translation of extended programs is faithful: through each of the three oracles,
the translated ground program has clingo's answer sets, as clingo prints them.

Generated programs mix choice rules with bounds, ``#count`` and ``#sum`` body aggregates
(negative weights, recursion through an aggregate), conditional literals, ``not not``,
head-cycle-free disjunction, externals and ``#show``. Each answer set is compared as a
multiset of printed answer sets (clingo prints one line per model, two models may print
alike when ``#show`` hides what tells them apart), and over all atoms (``--show all``)
against ``Model.symbols(atoms=True)``.
"""

from __future__ import annotations

import json
from collections import Counter

import clingo
import pytest
from clingo import Symbol
from hypothesis import example, given, settings
from hypothesis import strategies as st

from reduction_lab.dependency_graph import dependency_graph, strongly_connected_components
from reduction_lab.errors import GroundingLimitError, ReductionLabError
from reduction_lab.ground_program import GroundProgram, is_auxiliary
from reduction_lab.grounding import Part, ground
from reduction_lab.grounding.translate import projected_answer_sets
from reduction_lab.semantics import optimal_answer_sets, printed_answer_sets
from reduction_lab.semantics.reduct import DEFAULT_MAX_CANDIDATE_ATOMS
from reduction_lab.syntax import parse_program

Printed = Counter[frozenset[Symbol]]


def clingo_printed(text: str, shown: bool, parts: list[tuple[str, list[Symbol]]]) -> Printed:
    """clingo's answer sets of the text, as it prints them (or every atom)."""
    control = clingo.Control(["0", "--warn=none", "--opt-mode=ignore"])
    control.add("base", [], text)
    control.ground(parts)
    found: Printed = Counter()

    def on_model(model: clingo.Model) -> None:
        atoms = model.symbols(shown=True) if shown else model.symbols(atoms=True)
        found[frozenset(atoms)] += 1

    control.solve(on_model=on_model)
    return found


def engine_printed(program: GroundProgram, oracle: str, show_all: bool) -> Printed:
    answers = printed_answer_sets(program, oracle, show_all=show_all)  # type: ignore[arg-type]
    return Counter(frozenset(answer) for answer in answers)


def assert_faithful(text: str, parts: tuple[Part, ...] = (Part("base"),)) -> GroundProgram:
    program = ground(parse_program(text), mode="clingo", parts=parts)
    assert program.translated
    clingo_parts = [(part.name, list(part.arguments)) for part in parts]
    oracles = ["clingo", "sat"]
    if len(program.head_atoms) <= DEFAULT_MAX_CANDIDATE_ATOMS:
        oracles.append("reduct")
    for show_all in (False, True):
        expected = clingo_printed(text, not show_all, clingo_parts)
        for oracle in oracles:
            assert engine_printed(program, oracle, show_all) == expected, (oracle, show_all)
    return program


ELEMENTS = st.lists(st.sampled_from(["1", "2", "3"]), min_size=1, max_size=3, unique=True)
COMPARISONS = st.sampled_from([">=", "<=", "=", "!=", ">", "<"])


@st.composite
def extended_programs(draw: st.DrawFn) -> str:
    """A small program with aggregates, conditions, bounds, ``not not`` and ``#show``."""
    lines = ["d(1..3)."]
    low, high = draw(st.integers(0, 2)), draw(st.integers(1, 3))
    lines.append(f"{low} {{ p(X) : d(X) }} {high}.")
    lines.append("{ q(X) } :- p(X).")
    bound = draw(st.integers(0, 3))
    lines.append(
        f"c :- #count {{ X : p(X) }} {draw(COMPARISONS)} {bound}."
        if draw(st.booleans())
        else f"c :- {bound} {draw(COMPARISONS)} #count {{ X : q(X) }}."
    )
    weights = [draw(st.integers(-2, 3)) for _ in range(3)]
    elements = "; ".join(f"{w},{x} : q({x})" for w, x in zip(weights, "123", strict=True))
    lines.append(f"s :- #sum {{ {elements} }} {draw(COMPARISONS)} {draw(st.integers(-1, 4))}.")
    if draw(st.booleans()):
        lines.append("r :- #count { 1 : r ; 2 : c } >= 1.")  # a loop through an aggregate
    if draw(st.booleans()):
        lines.append(f"all :- q(X) : p(X), X > {draw(st.integers(0, 2))}.")
    if draw(st.booleans()):
        lines.append(f"n :- not not q({draw(st.sampled_from('123'))}).")
    if draw(st.booleans()):
        lines.append("u ; v :- c.")
    if draw(st.booleans()):
        lines.append(":- s, not c.")
    if draw(st.booleans()):
        lines.append("#external e. [free]\nc :- e.")
    if draw(st.booleans()):
        shown = draw(st.lists(st.sampled_from(["c/0", "s/0", "p/1", "r/0"]), max_size=2))
        lines += [f"#show {signature}." for signature in shown]
        if draw(st.booleans()):
            lines.append("#show t(X) : p(X), not q(X).")
    return "\n".join(lines)


@settings(max_examples=60)
@given(extended_programs())
@example("{ p(1..3) }. c :- #count { X : p(X) } >= 2. #show c/0.")
@example("r :- #count { 1 : r } >= 1.")  # unfounded through the aggregate
@example("{ q(1..3) }. s :- #sum { -2,1 : q(1); 3,2 : q(2); 1,3 : q(3) } >= 1.")
@example("{ p; q }. a :- p : q. b :- not not p.")
@example("a ; b. c :- a. #show c/0.")
@example("#external e. #external f. [true] #external g. [free] a :- e. b :- f. c :- g.")
@example("#external e. e :- a. { a }. b :- e.")
@example('{ p(1..2) }. z :- not not p(1). #show 5. #show "s" : p(1). #show -q/1. -q(1) :- p(2).')
@example("1 { p(1..3) } 2. #minimize { 1,X : p(X) }. #heuristic p(1). [1,level]")
def test_translation_has_clingos_answer_sets(text: str) -> None:
    assert_faithful(text)


def test_auxiliary_atoms_are_never_printed() -> None:
    text = "{ p(1..3) }. c :- #count { X : p(X) } >= 2."
    program = assert_faithful(text)
    assert any(is_auxiliary(atom) for atom in program.atoms)
    for oracle in ("clingo", "sat", "reduct"):
        for show_all in (False, True):
            answers = printed_answer_sets(program, oracle, show_all=show_all)  # type: ignore[arg-type]
            assert not any(is_auxiliary(atom) for answer in answers for atom in answer)


def test_program_parts_are_grounded_as_clingo_grounds_them() -> None:
    text = "p(0).\n#program step(t).\nq(t) :- p(0).\n{ r(t) }."
    step = Part("step", (clingo.Number(1),))
    program = assert_faithful(text, (Part("base"), step))
    assert clingo.Function("q", [clingo.Number(1)]) in program.atoms


def test_head_cycle_free_disjunction_is_shifted_and_head_cycles_refused() -> None:
    program = assert_faithful("a ; b :- c. c. a :- d. d :- a.")
    components = strongly_connected_components(dependency_graph(program))
    assert all(not {"a", "b"} <= {str(a) for a in component} for component in components)


def test_the_auxiliary_predicate_is_reserved() -> None:
    with pytest.raises(ReductionLabError, match=r"the predicate __rl_aux is reserved"):
        ground(parse_program("__rl_aux(1). a :- not not b."), mode="clingo")


@pytest.mark.parametrize(
    ("text", "limit", "message"),
    [
        ("{ p(1..50) }. a :- #count { X : p(X) } >= 2.", 10, "clingo's grounding passed"),
        ("{ p(1..50) }. a :- #count { X : p(X) } >= 40.", 1000, "the weight counter"),
    ],
)
def test_the_translation_is_bounded(text: str, limit: int, message: str) -> None:
    with pytest.raises(GroundingLimitError, match=message):
        ground(parse_program(text), mode="clingo", max_rules=limit)


def test_models_prints_as_clingo_and_notes_ignored_directives(run_cli, write_program) -> None:
    path = write_program(
        "{ p(1..2) }. c :- #count { X : p(X) } = 2. #show c/0.\n#minimize { 1 : c }."
    )
    shown = run_cli("models", path, "--mode", "clingo")
    assert shown.exit_code == 0, shown
    assert "% #minimize and weak constraints: ignored" in shown.stdout
    assert shown.stdout.count("Answer") == 4 and shown.stdout.count("{c}") == 1
    every = run_cli("models", path, "--mode", "clingo", "--show", "all", "--format", "json")
    assert "__rl_aux" not in every.stdout and "p(1)" in every.stdout


@st.composite
def optimisation_programs(draw: st.DrawFn) -> str:
    """A choice with constraints and #minimize / weak constraints at two priorities."""
    lines = ["{ p(1..3) }.", ":- not p(1), not p(2)."]
    for x in "123":
        weight, priority = draw(st.integers(-2, 3)), draw(st.integers(0, 1))
        if draw(st.booleans()):
            lines.append(f"#minimize {{ {weight}@{priority},{x} : p({x}) }}.")
        else:
            lines.append(f":~ not p({x}). [{weight}@{priority},{x}]")
    return "\n".join(lines)


def clingo_optimal(text: str) -> tuple[list[int], Printed]:
    control = clingo.Control(["0", "--warn=none", "--opt-mode=optN"])
    control.add("base", [], text)
    control.ground([("base", [])])
    found: Printed = Counter()
    cost: list[int] = []

    def on_model(model: clingo.Model) -> None:
        if model.optimality_proven:
            cost[:] = model.cost
            found[frozenset(model.symbols(shown=True))] += 1

    control.solve(on_model=on_model)
    return cost, found


@settings(max_examples=30)
@given(optimisation_programs())
@example("{ p(1..3) }. #minimize { 1,X : p(X) }. :~ not p(3). [2@1]")
def test_optimal_answer_sets_are_clingos(text: str) -> None:
    program = ground(parse_program(text), mode="clingo")
    expected_cost, expected = clingo_optimal(text)
    for oracle in ("clingo", "sat", "reduct"):
        best, answers = optimal_answer_sets(program, oracle)  # type: ignore[arg-type]
        assert Counter(program.project(answer) for answer in answers) == expected, oracle
        assert best is not None and list(best) == expected_cost, oracle


def test_assign_overrides_an_externals_declaration(run_cli, write_program) -> None:
    path = write_program("#external rain. [free]\n#external sun.\nwet :- rain.\n:- wet, sun.\n")
    declared = run_cli("models", path, "--mode", "clingo")
    assert declared.stdout.count("Answer") == 2
    assigned = run_cli("models", path, "--mode", "clingo", "--assign", "sun=true")
    assert assigned.stdout.splitlines()[0] == "Answer 1: {sun}"
    assert assigned.stdout.count("Answer") == 1
    wrong = run_cli("models", path, "--mode", "clingo", "--assign", "wet=true")
    assert wrong.exit_code == 2
    assert wrong.stderr.startswith("reduction-lab: error: --assign wet=true: not an external")


def clingo_projected(text: str) -> list[frozenset[Symbol]]:
    """The models ``clingo --project`` enumerates (one per projection), every atom."""
    control = clingo.Control(["0", "--warn=none", "--project"])
    control.add("base", [], text)
    control.ground([("base", [])])
    found: list[frozenset[Symbol]] = []
    control.solve(on_model=lambda model: found.append(frozenset(model.symbols(atoms=True))))
    return found


@pytest.mark.parametrize(
    "text",
    [
        "#project p(X). 1 { p(1..2) } 1. 1 { q(1..2) } 1.",
        "#project p/1. { p(1..3) }. { q(1..2) }. :- p(1), q(1). :- not q(2), p(2).",
        "#project p/1. #project q(1). 1 { p(1..2) } 1. { q(1..2) }. r :- p(1), q(2).",
    ],
)
def test_project_lists_the_distinct_projections_as_clingo(text: str) -> None:
    program = ground(parse_program(text), mode="clingo")
    every = printed_answer_sets(program, show_all=True)
    projections = projected_answer_sets(program, every)
    assert len(projections) == len(set(map(tuple, projections))) < len(every)
    assert program.projection is not None
    clingos = clingo_projected(text)
    assert {frozenset(p) for p in projections} == {
        frozenset(a for a in c if a in program.projection) for c in clingos
    }
    assert len(projections) == len(clingos)


def test_without_project_every_answer_set_is_listed(run_cli, write_program) -> None:
    path = write_program("#project p(X). #show p/1. 1 { p(1..2) } 1. 1 { q(1..2) } 1.")
    every = run_cli("models", path)
    assert every.exit_code == 0, every
    assert every.stdout.count("Answer") == 4 and "% #project: every answer set" in every.stdout
    projected = run_cli("models", path, "--project", "--format", "json")
    assert json.loads(projected.stdout) == {
        "oracle": "clingo",
        "answer_sets": [["p(1)"], ["p(2)"]],
    }
    first = run_cli("models", path, "--project", "-n", "1", "--oracle", "sat")
    assert first.stdout.count("Answer") == 1


def test_project_needs_a_project_statement(run_cli, write_program) -> None:
    result = run_cli("models", write_program("{ a }."), "--project")
    assert result.exit_code == 2
    assert result.stderr.strip() == (
        "reduction-lab: error: --project: the program has no #project statement to project onto"
    )


def test_a_body_set_aggregate_is_translated() -> None:
    text = "{ a(1..3) }. :- 2 { a(X) }. b :- 1 { a(1); a(2) }."
    assert_faithful(text)
