"""Independent re-verification of witnesses.

The checks use oracles the SAT checker does not use: clingo (on the ground
program plus integrity constraints) for "no answer set contains (or is
contained in) this set", the Gelfond-Lifschitz definition
(:func:`~reduction_lab.semantics.is_answer_set`) for "this is an answer set",
plain networkx for loops, and the brute-force enumeration of
:mod:`reduction_lab.reductions.brute_force` for condition 1 (tiny programs).
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING

import clingo
from clingo import Symbol

from reduction_lab.ground_program import GroundProgram
from reduction_lab.reductions.brute_force import brute_uncompletable
from reduction_lab.reductions.instance import ReductionInstance
from reduction_lab.reductions.loop_admissible import ExtensionScope
from reduction_lab.reductions.verdicts import (
    LoopConflict,
    PropertyResult,
    UncompletableAnswerSet,
    UncoveredAnswerSet,
    UnextendableAnswerSet,
    Verdict,
)
from reduction_lab.semantics import is_answer_set

if TYPE_CHECKING:
    import networkx as nx


def clingo_satisfiable(program: GroundProgram, constraints: Iterable[str]) -> bool:
    """Whether clingo finds an answer set of the ground program plus the constraints."""
    control = clingo.Control(["--warn=none"])
    control.add("base", [], program.text() + "\n".join(constraints))
    control.ground([("base", [])])
    return bool(control.solve().satisfiable)


def strongly_connected_in(graph: nx.DiGraph, atoms: frozenset[Symbol]) -> bool:
    import networkx as nx

    return (
        bool(atoms)
        and atoms <= set(graph.nodes)
        and nx.is_strongly_connected(graph.subgraph(atoms))
    )


def external_supports_by_definition(loop: frozenset[Symbol], program: GroundProgram) -> list[str]:
    return [
        str(rule)
        for rule in program.rules
        if set(rule.head) & loop and not set(rule.positive) & loop
    ]


SCOPES = {
    "loop-admissible": ExtensionScope.ANY,
    "loop-admissible-guarded": ExtensionScope.GUARDED,
    "loop-admissible-fresh": ExtensionScope.FRESH,
}


def witness_problems(instance: ReductionInstance, result: PropertyResult) -> list[str]:
    """What is wrong with a failing result's witness (empty when it is confirmed)."""
    if result.verdict != Verdict.FAILS:
        return ["the result does not fail, so it has no witness to check"]
    problems: list[str] = []

    def expect(condition: bool, message: str) -> None:
        if not condition:
            problems.append(message)

    witness = result.witness
    full, reduced = instance.full, instance.reduced
    if isinstance(witness, UnextendableAnswerSet):
        expect(
            is_answer_set(reduced, witness.reduced_answer_set), "I_D is not an answer set of Π|_D"
        )
        contains = [f":- not {atom}." for atom in witness.reduced_answer_set]
        if all(atom in full.atoms for atom in witness.reduced_answer_set):
            expect(not clingo_satisfiable(full, contains), "an answer set of Π contains I_D")
    elif isinstance(witness, UncoveredAnswerSet):
        expect(is_answer_set(full, witness.answer_set), "I is not an answer set of Π")
        outside = [f":- {a}." for a in reduced.atoms if a not in witness.answer_set]
        expect(not clingo_satisfiable(reduced, outside), "I contains an answer set of Π|_D")
    elif isinstance(witness, UncompletableAnswerSet):
        expect(
            is_answer_set(reduced, witness.reduced_answer_set), "I_D is not an answer set of Π|_D"
        )
        scope = SCOPES[str(result.property)]
        expect(
            brute_uncompletable(instance, scope) is not None,
            "brute force finds an I′ for every I_D",
        )
    elif isinstance(witness, LoopConflict):
        import networkx as nx  # an independent check: networkx, not our own graph code

        full_graph = nx.DiGraph(
            [(h, b) for rule in full.rules for h in rule.head for b in rule.positive]
        )
        full_graph.add_nodes_from(full.atoms)
        reduced_graph = nx.DiGraph(
            [(h, b) for rule in reduced.rules for h in rule.head for b in rule.positive]
        )
        reduced_graph.add_nodes_from(reduced.atoms)
        expect(strongly_connected_in(full_graph, witness.loop), "L is not a loop of Π")
        expect(not strongly_connected_in(reduced_graph, witness.loop), "L is a loop of Π|_D")
        expect(witness.inner_loop <= witness.loop, "L′ is not inside L")
        expect(strongly_connected_in(reduced_graph, witness.inner_loop), "L′ is not a loop of Π|_D")
        supports = external_supports_by_definition(witness.inner_loop, reduced)
        expect(bool(supports), "R⁻(L′, Π|_D) is empty")
        expect(sorted(map(str, witness.supports)) == sorted(supports), "wrong R⁻(L′, Π|_D)")
    else:
        problems.append(f"unknown witness {witness!r}")
    return problems
