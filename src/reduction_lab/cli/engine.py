"""Commands of the theory engine: ground, graph, loops, models and the demo."""

from __future__ import annotations

from typing import Any

import click
from clingo import Symbol

from reduction_lab import demo as demo_module
from reduction_lab.cli.group import main_group
from reduction_lab.cli.options import (
    CLINGO_COUNT,
    Format,
    data_dir_option,
    domain_option,
    emit_json,
    examples,
    format_option,
    ground_from_options,
    limit_option,
    max_rules_option,
    program_arguments,
    symbols,
    universe_option,
)
from reduction_lab.cli.program_options import (
    ModeChoice,
    assign_option,
    engine_mode_option,
    part_option,
)
from reduction_lab.dependency_graph import (
    DependencyGraph,
    dependency_graph,
    is_nontrivial,
    strongly_connected_components,
)
from reduction_lab.errors import ReductionLabError
from reduction_lab.formulas import loop_formula_sympy
from reduction_lab.ground_program import GroundProgram
from reduction_lab.grounding import Assignment, Part
from reduction_lab.grounding.translate import PROJECT_NOTE, projected_answer_sets
from reduction_lab.loops import count_loops, enumerate_loops, external_supports
from reduction_lab.semantics import ORACLES, Oracle, optimal_answer_sets, printed_answer_sets
from reduction_lab.universe import UniverseKind

LOOP_COUNT_LIMIT = 100_000  # per SCC, for the summary line of `loops`


@main_group.command(
    "ground",
    epilog=examples(
        "ground pi_prime.lp --domain a",
        "ground pi_prime.lp --mode clingo --format json",
        "ground - --format json < pi_prime.lp",
    ),
)
@program_arguments
@domain_option
@engine_mode_option
@universe_option
@max_rules_option
@part_option
@assign_option
@format_option(Format.TEXT, Format.JSON)
def ground_command(
    files: tuple[str, ...],
    domain_text: str | None,
    mode: ModeChoice,
    universe_kind: UniverseKind,
    max_rules: int,
    parts: tuple[Part, ...],
    assignments: tuple[Assignment, ...],
    output_format: Format,
) -> None:
    """Print Π|_D, the ground program of PROG.lp over D."""
    _program, ground_program = ground_from_options(
        files, domain_text, mode, max_rules, universe_kind, parts, assignments
    )
    if output_format is Format.JSON:
        record: dict[str, Any] = {
            "domain": symbols(ground_program.domain),
            "mode": ground_program.mode,
            "atoms": symbols(ground_program.atoms),
            "rules": [str(rule) for rule in ground_program.sorted_rules()],
        }
        if ground_program.translated:
            record["translated"] = True
            record["notes"] = list(ground_program.notes)
        emit_json(record)
        return
    if ground_program.translated:
        click.echo(TRANSLATED_HEADER)
    else:
        domain = ", ".join(symbols(ground_program.domain))
        click.echo(f"% Π|_D over D = {{{domain}}} ({ground_program.mode} mode)")
    click.echo(f"% {len(ground_program)} rules, {len(ground_program.atoms)} atoms")
    _echo_notes(ground_program)
    click.echo(ground_program.text(), nl=False)


TRANSLATED_HEADER = (
    "% clingo's grounding of Π, translated into normal and choice rules (auxiliary atoms "
    "__rl_aux(...); docs/definitions.md)"
)


def _echo_notes(program: GroundProgram) -> None:
    for note in program.notes:
        click.echo(f"% {note}")


@main_group.command(
    "graph",
    epilog=examples("graph loops.lp", "graph loops.lp --format dot | dot -Tpdf > g.pdf"),
)
@program_arguments
@domain_option
@engine_mode_option
@universe_option
@max_rules_option
@part_option
@assign_option
@format_option(Format.TEXT, Format.JSON, Format.DOT)
def graph_command(
    files: tuple[str, ...],
    domain_text: str | None,
    mode: ModeChoice,
    universe_kind: UniverseKind,
    max_rules: int,
    parts: tuple[Part, ...],
    assignments: tuple[Assignment, ...],
    output_format: Format,
) -> None:
    """Print the positive dependency graph G_Π of Π|_D: atoms, arcs and SCCs."""
    _program, ground_program = ground_from_options(
        files, domain_text, mode, max_rules, universe_kind, parts, assignments
    )
    graph = dependency_graph(ground_program)
    components = strongly_connected_components(graph)
    arcs = sorted(graph.edges)
    if output_format is Format.JSON:
        emit_json(
            {
                "atoms": symbols(graph.nodes),
                "arcs": [[str(head), str(body)] for head, body in arcs],
                "sccs": [symbols(component) for component in components],
            }
        )
    elif output_format is Format.DOT:
        click.echo(_dot(graph, components), nl=False)
    else:
        click.echo(f"% {graph.number_of_nodes()} atoms, {graph.number_of_edges()} arcs")
        for head, body in arcs:
            click.echo(f"{head} -> {body}")
        nontrivial = [c for c in components if is_nontrivial(graph, c)]
        click.echo(f"% {len(components)} SCCs, {len(nontrivial)} with a cycle:")
        for component in nontrivial:
            click.echo("{" + ", ".join(symbols(component)) + "}")


def _dot(graph: DependencyGraph, components: list[frozenset[Symbol]]) -> str:
    def quote(atom: object) -> str:
        return '"' + str(atom).replace("\\", "\\\\").replace('"', '\\"') + '"'

    lines = ["digraph G_Pi {", "  node [shape=box, fontname=monospace];"]
    for index, component in enumerate(c for c in components if is_nontrivial(graph, c)):
        lines.append(f"  subgraph cluster_{index} {{")
        lines.append('    style=filled; color="#fde7c2"; label="SCC";')
        lines += [
            f'    {quote(atom)} [style=filled, fillcolor="#f5a623"];' for atom in sorted(component)
        ]
        lines.append("  }")
    for atom in sorted(graph.nodes):
        lines.append(f"  {quote(atom)};")
    for head, body in sorted(graph.edges):
        lines.append(f"  {quote(head)} -> {quote(body)};")
    lines.append("}")
    return "\n".join(lines) + "\n"


@main_group.command(
    "loops",
    epilog=examples("loops loops.lp --formulas", "loops loops.lp --limit 10 --format json"),
)
@program_arguments
@domain_option
@engine_mode_option
@universe_option
@max_rules_option
@part_option
@assign_option
@limit_option("loops, in the order they are enumerated")
@click.option("--formulas", is_flag=True, help="Print each loop's external supports and LF(L, Π).")
@format_option(Format.TEXT, Format.JSON)
def loops_command(
    files: tuple[str, ...],
    domain_text: str | None,
    mode: ModeChoice,
    universe_kind: UniverseKind,
    max_rules: int,
    parts: tuple[Part, ...],
    assignments: tuple[Assignment, ...],
    limit: int | None,
    formulas: bool,
    output_format: Format,
) -> None:
    """Enumerate the loops of Π|_D (singletons included), SCC by SCC."""
    _program, ground_program = ground_from_options(
        files, domain_text, mode, max_rules, universe_kind, parts, assignments
    )
    graph = dependency_graph(ground_program)
    loops = list(enumerate_loops(graph, limit=None if limit is None else limit + 1))
    complete = limit is None or len(loops) <= limit
    loops = loops[:limit] if limit is not None else loops
    described = formulas or output_format is Format.JSON
    entries: list[dict[str, Any]] = []
    for loop in loops:
        entry: dict[str, Any] = {"atoms": symbols(loop)}
        if described:
            entry["external_supports"] = [str(r) for r in external_supports(loop, ground_program)]
            entry["formula"] = str(loop_formula_sympy(loop, ground_program))
        entries.append(entry)
    if output_format is Format.JSON:
        emit_json({"loops": entries, "complete": complete})
        return
    for entry in entries:
        click.echo("{" + ", ".join(entry["atoms"]) + "}")
        if formulas:
            for rule in entry["external_supports"]:
                click.echo(f"    support: {rule}")
            click.echo(f"    LF: {entry['formula']}")
    suffix = "" if complete else f" (stopped at --limit {limit}; there are more)"
    click.echo(f"% {len(entries)} loops{suffix}")
    for component in strongly_connected_components(graph):
        if is_nontrivial(graph, component):
            count, counted_all = count_loops(graph, component, limit=LOOP_COUNT_LIMIT)
            shown = f"{count}" if counted_all else f"at least {count}"
            click.echo(f"% SCC {{{', '.join(symbols(component))}}}: {shown} loops")


EXIT_NO_ANSWER_SET = 20
"""``models`` when Π|_D has no answer set: clingo's own code for UNSATISFIABLE (exit 0
when there is one, as for every command that did its job)."""


@main_group.command(
    "models",
    epilog=examples("models pi_prime.lp", "models pi_prime.lp --oracle sat -n 1 --format json"),
)
@program_arguments
@domain_option
@engine_mode_option
@universe_option
@max_rules_option
@part_option
@assign_option
@click.option(
    "--oracle",
    type=click.Choice([oracle.value for oracle in ORACLES]),
    default=Oracle.CLINGO.value,
    show_default=True,
    callback=lambda _ctx, _param, value: Oracle(value),
    help="clingo; sat (completion + loop formulas); reduct (the Gelfond-Lifschitz definition).",
)
@click.option(
    "-n",
    "number",
    type=CLINGO_COUNT,
    default=0,
    show_default=True,
    help="At most N answer sets (0: all).",
)
@click.option(
    "--show",
    "show_all",
    type=click.Choice(["shown", "all"]),
    default="shown",
    show_default=True,
    callback=lambda _ctx, _param, value: value == "all",
    help="shown: each answer set as clingo prints it (#show), for an extended program; "
    "all: every atom. Auxiliary atoms (__rl_aux) are never printed.",
)
@click.option(
    "--project",
    "project",
    is_flag=True,
    help="The distinct projections of the answer sets onto the #project atoms, as clingo "
    "--project enumerates them (without it: every answer set).",
)
@click.option(
    "--optimal",
    is_flag=True,
    help="Only the answer sets of least cost (#minimize, weak constraints), picked out of "
    "all of them (not with -n).",
)
@format_option(Format.TEXT, Format.JSON)
def models_command(
    files: tuple[str, ...],
    domain_text: str | None,
    mode: ModeChoice,
    universe_kind: UniverseKind,
    max_rules: int,
    parts: tuple[Part, ...],
    assignments: tuple[Assignment, ...],
    oracle: Oracle,
    number: int,
    show_all: bool,
    project: bool,
    optimal: bool,
    output_format: Format,
) -> None:
    """Compute the answer sets of Π|_D with one of the three oracles (exit 20: none)."""
    _program, ground_program = ground_from_options(
        files, domain_text, mode, max_rules, universe_kind, parts, assignments
    )
    if optimal and number:
        raise ReductionLabError(
            "--optimal picks the least cost out of all answer sets; leave out -n",
            parameter="-n",
            value=str(number),
        )
    if project and ground_program.projection is None:
        projected_answer_sets(ground_program, ())  # refuses the flag, with the reason
    notes = [
        n
        for n in ground_program.notes
        if not (optimal and n.startswith("#minimize")) and not (project and n == PROJECT_NOTE)
    ]
    best: tuple[int, ...] | None = None
    if optimal:
        best, full = optimal_answer_sets(ground_program, oracle)
        answers = sorted(sorted(ground_program.project(a, show_all)) for a in full)
        if project:
            answers = projected_answer_sets(ground_program, full)
    elif project:
        every = printed_answer_sets(ground_program, oracle, show_all=True)
        answers = projected_answer_sets(ground_program, every)[: number or None]
    else:
        answers = printed_answer_sets(
            ground_program,
            oracle,
            number or None,
            show_all=show_all,
        )
    if output_format is Format.JSON:
        found: dict[str, Any] = {
            "oracle": oracle,
            "answer_sets": [[str(a) for a in s] for s in answers],
        }
        if notes:
            found["notes"] = notes
        if optimal:
            found["optimal_cost"] = None if best is None else list(best)
        emit_json(found)
    else:
        for note in notes:
            click.echo(f"% {note}")
        if optimal:
            cost = "none" if best is None else " ".join(map(str, best)) or "0 (no cost terms)"
            click.echo(f"% optimal answer sets only, of cost {cost} (highest priority first)")
        for index, answer in enumerate(answers, start=1):
            click.echo(f"Answer {index}: {{{', '.join(str(a) for a in answer)}}}")
        click.echo(f"% {len(answers)} answer set{'s' if len(answers) != 1 else ''} ({oracle})")
    if not answers:
        raise click.exceptions.Exit(EXIT_NO_ANSWER_SET)


@main_group.command("demo", epilog=examples("demo", "demo --data-dir ../shared/virtualhome"))
@data_dir_option("optional: the simulator's resource files, to certify the planner's plans")
def demo_command(data_dir: str | None) -> None:
    """Run the main job on the built-in examples (no data needed)."""
    from reduction_lab.virtualhome import environment

    demo_module.run(click.echo, environment.detect(data_dir))
