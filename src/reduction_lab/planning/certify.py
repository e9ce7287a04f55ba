"""Certificates of a plan: the full program accepts it, and VirtualHome executes it.

(a) *Full program.* D* is meant to be an admissible reduction (CLMASP paper,
Property 2): every answer set of Π*|_D* extends to an answer set of Π*. For the one
answer set the planner returns this is checked directly: the plan's ``occurs``
atoms are fixed and the world model with the skeleton (or goal) rules is solved on
the initial state of the *whole* environment. The action terms considered are the
plan's own (``replay.lp``): every ground rule of Π* with another ``occurs`` atom has
a false body once the plan is fixed, so this is Π* restricted to the trajectory.
Satisfiable means the trajectory is a solution of (Π, P) over all objects.

(b) *Simulator.* VirtualHome's evolving-graph executor runs the plan on the
initial graph.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import clingo

from reduction_lab.planning import encodings
from reduction_lab.skeletons.encoding import SkeletonEncoding
from reduction_lab.virtualhome import simulator, world_model
from reduction_lab.virtualhome.scene import SceneGraph
from reduction_lab.virtualhome.scripts import ScriptLine


@dataclass(frozen=True)
class Check:
    """One certificate: passed, or why not (``violations`` are world-model reasons)."""

    passed: bool
    reason: str = ""
    violations: tuple[world_model.Violation, ...] = ()


def full_program(
    graph: SceneGraph | Mapping[str, Any] | world_model.GraphFacts,
    lines: Sequence[ScriptLine],
    encoding: SkeletonEncoding,
) -> Check:
    """Certificate (a): the plan with the whole environment is a solution of (Π, P)."""
    facts = graph if isinstance(graph, world_model.GraphFacts) else world_model.graph_facts(graph)
    n = len(lines)
    ctl = world_model.control(
        facts.text,
        world_model.occurs_facts(lines) + encodings.load("enforce"),
        encodings=("domain", "step", "replay"),
    )
    ctl.add("base", [], encoding.base)
    ctl.add("step", ["t"], encoding.step)
    ctl.add("check", ["t"], encoding.check)
    ctl.ground(
        [
            ("base", []),
            *(("step", [clingo.Number(t)]) for t in range(1, n + 1)),
            ("check", [clingo.Number(n)]),
        ]
    )
    ctl.assign_external(clingo.Function("query", [clingo.Number(n)]), True)
    if ctl.solve().satisfiable:
        return Check(True)
    replay = world_model.replay(facts, tuple(lines))
    if replay.violations:
        first = replay.violations[0]
        reasons = sorted({v.reason for v in replay.violations if v.line == first.line})
        return Check(
            False,
            f"step {first.line + 1} {first.action} is not executable over "
            f"all objects ({', '.join(reasons)})",
            replay.violations,
        )
    return Check(False, "over all objects the plan does not satisfy the skeleton or goal")


def executes(graph: Mapping[str, Any], lines: Sequence[ScriptLine]) -> Check:
    """Certificate (b): VirtualHome's simulator executes the plan (needs ``configure``)."""
    execution = simulator.execute([line.format() for line in lines], dict(graph), with_graph=False)
    if execution.executable:
        return Check(True)
    return Check(False, f"the simulator rejects the plan: {execution.message.strip()}")
