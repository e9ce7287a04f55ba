"""The planning program Π* and how its answer reads as a VirtualHome script.

Π* is the world model's facts and rules, the action candidates, the generate and
enforce parts of answer set planning, and the skeleton plan's rules (CLMASP paper,
Section "Improve Efficiency of Answer Set Planning with Rough Solutions"), laid out
as ``base``, ``step(t)`` and ``check(t)`` for :func:`reduction_lab.planning.incremental.solve`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import clingo

from reduction_lab.planning import encodings
from reduction_lab.skeletons.encoding import SkeletonEncoding
from reduction_lab.skeletons.language import Skeleton
from reduction_lab.virtualhome import world_model
from reduction_lab.virtualhome.scene import SceneGraph, as_scene
from reduction_lab.virtualhome.scripts import ScriptLine, ScriptObject


def build_control(
    facts: str, encoding: SkeletonEncoding, skeleton: Skeleton, all_actions: bool = False
) -> clingo.Control:
    """The planning program Π* (world model + skeleton rules) for ``incremental.solve``.

    The actions considered are those of ``skeleton_candidates.lp`` plus the skeleton's
    own action terms, or (``all_actions``) every action of ``candidates.lp``.
    """
    own = "".join(f"candidate({a.term()}).\n" for a in skeleton.actions())
    candidates = (
        encodings.load("candidates") if all_actions else own + encodings.load("skeleton_candidates")
    )
    planning = encodings.load("generate") + encodings.load("enforce")
    ctl = world_model.control(facts, "#show occurs/2.\n" + candidates + planning)
    ctl.add("base", [], encoding.base)
    ctl.add("step", ["t"], encoding.step)
    ctl.add("check", ["t"], encoding.check)
    return ctl


def plan_lines(
    actions: Sequence[clingo.Symbol], graph: SceneGraph | Mapping[str, Any]
) -> tuple[ScriptLine, ...]:
    """Action terms ``putin(27,41)`` as script lines ``[PUTIN] <cup> (27) <sink> (41)``."""
    classes = as_scene(graph).classes()
    lines = []
    for action in actions:
        objects = tuple(
            ScriptObject(classes[a.number], a.number, a.number) for a in action.arguments
        )
        lines.append(ScriptLine(action.name.upper(), objects))
    return tuple(lines)
