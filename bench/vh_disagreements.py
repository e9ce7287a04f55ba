"""Group the replay disagreements and false accepts of a ``vh_agreement`` report.

    python bench/vh_disagreements.py vh_agreement_report.json [--trace INSTANCES.jsonl.gz]

A full-data run has dozens of disagreements, most of them one program on several
scenes; this prints one markdown row per (program, kind of disagreement) with the scenes
it happens on, which is how docs/world-model.md lists them with their causes.

With ``--trace`` (the instances file of the run), every disagreement is traced to its
cause instead of being grouped by its signature: for a rejected line, the model's state
just before it (is the closeness, or the [PutObjBack] / [Find] behaviour, one the
model marked uncertain, and which [Grab] with several origins made it so?) against the
simulator's state after the lines before it (does the executor's precondition hold?);
for a final-state difference, whether each differing edge is one the model marks
uncertain. A disagreement whose cause is not the grab origin is printed as such.
"""

from __future__ import annotations

import argparse
import json
import re
from collections import defaultdict
from pathlib import Path
from typing import Any

import clingo

from reduction_lab.virtualhome import agreement, data, instances, simulator, world_model
from reduction_lab.virtualhome.scene import SceneGraph

_TRACE_SHOW = """
#show maybe_near/2.
#show needs_close/2.
#show origin_ambiguous/2.
#show rec_ambiguous/2.
#show ufinds/2.
#show violated/3.
"""


def kind(why: str) -> str:
    """A disagreement's reason without node ids and line numbers."""
    text = re.sub(r"\(\d+\)", "(N)", why)
    text = re.sub(r"line \d+", "line L", text)
    return re.sub(r"\b\d+\b", "N", text)


def simulator_close_to(graph: dict[str, Any], node: int) -> bool:
    """VirtualHome's ``_is_character_close_to`` on a graph: close to the node, or close to
    something that is close to it or that it is on."""
    scene = SceneGraph.from_json(graph)
    character = scene.character()
    edges = {(e.from_id, e.relation.upper(), e.to_id) for e in scene.edges}
    near = {y for (x, kind, y) in edges if x == character and kind == "CLOSE"}
    return node in near or any(
        (y, "CLOSE", node) in edges or (node, "ON", y) in edges for y in near
    )


def trace(instance: instances.Instance) -> str:
    """The cause of the model's disagreement on one instance (with the model as it is
    now, which may differ from the report's), found by replaying the script step by step."""
    lines = agreement.instance_lines(instance)
    names = instance.initial.classes()
    facts = world_model.graph_facts(instance.initial)
    result = agreement.replay_instance(instance, facts)
    if result.agree:
        return "agrees now"
    match = re.match(r"model rejects line (\d+) ", result.why)
    if match is None:
        return f"NOT the grab origin: the final state differs ({result.why})"
    line = int(match.group(1))
    rejection = f"rejects line {line} {instance.script[line - 1]}"
    ctl = world_model.control(
        facts.text,
        world_model.occurs_facts(lines[:line]) + _TRACE_SHOW,
        encodings=("domain", "step", "replay"),
    )
    ctl.ground([("base", []), *(("step", [clingo.Number(t)]) for t in range(1, line + 1))])
    atoms: list[clingo.Symbol] = []
    ctl.solve(on_model=lambda m: atoms.extend(m.symbols(shown=True)))
    ambiguous_grabs = sorted(
        {a.arguments[1].number + 1 for a in atoms if a.name == "origin_ambiguous"}
    )
    grabs = ", ".join(f"line {g} {instance.script[g - 1]}" for g in ambiguous_grabs)
    origin = f"after the [Grab] with several origins at {grabs or 'no line'}"
    reasons = {
        str(a.arguments[2]) for a in atoms if a.name == "violated" and a.arguments[1].number == line
    }
    if "not_close" in reasons:
        before = simulator.execute(list(instance.script[: line - 1]), instance.init_graph)
        action = world_model.action_term(lines[line - 1])
        targets = [
            a.arguments[1].number
            for a in atoms
            if a.name == "needs_close" and a.arguments[0] == action
        ]
        verdicts = []
        for target in targets:
            maybe = any(
                a.name == "maybe_near"
                and a.arguments[0].number == target
                and a.arguments[1].number == line - 1
                for a in atoms
            )
            close = simulator_close_to(before.final_graph, target)
            verdicts.append((target, maybe, close))
        if all(maybe and close for _, maybe, close in verdicts):
            objects = ", ".join(f"{names[t]} ({t})" for t, _, _ in verdicts)
            return (
                f"grab origin: {rejection}, the model knows the character only maybe close to "
                f"{objects} {origin}; the executor has it close"
            )
        return f"NOT the grab origin: not_close, (target, model maybe, executor close) {verdicts}"
    if "uncertain" in reasons:
        kinds = {
            a.name
            for a in atoms
            if (a.name == "rec_ambiguous" and a.arguments[1].number == line - 1)
            or (a.name == "ufinds" and a.arguments[1].number == line)
        }
        if kinds and ambiguous_grabs:
            return f"grab origin: {rejection}, the model's {'/'.join(sorted(kinds))} {origin}"
        return f"NOT the grab origin: uncertain without an ambiguous grab ({sorted(kinds)})"
    return f"NOT the grab origin: rejected for {sorted(reasons)}"


def traced(report: dict[str, Any], path: Path) -> None:
    """Print every disagreement of the report with its traced cause."""
    wanted = {entry["id"]: entry["why"] for entry in report["replay"]["disagreements"]}
    causes: dict[str, str] = {}
    for instance in instances.iter_jsonl(path):
        if instance.id in wanted:
            causes[instance.id] = trace(instance)
    print("\n| instance | in the report | traced cause (the model now) |\n|---|---|---|")
    for instance_id, why in wanted.items():
        print(
            f"| `{instance_id}` | {why} | {causes.get(instance_id, 'instance not in the file')} |"
        )
    tally: dict[str, int] = defaultdict(int)
    for cause in causes.values():
        tally[cause.split(":")[0]] += 1
    print(
        f"\ntraced {len(causes)} of {len(wanted)}: "
        + ", ".join(f"{kind} {count}" for kind, count in sorted(tally.items()))
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("report", type=Path)
    parser.add_argument("--trace", type=Path, default=None, metavar="INSTANCES")
    parser.add_argument("--data-dir", default=None)
    args = parser.parse_args()
    report = json.loads(args.report.read_text())
    groups: dict[tuple[str, str], list[str]] = defaultdict(list)
    for entry in report["replay"]["disagreements"]:
        program, _, scene = entry["id"].rpartition("@")
        groups[(program, kind(entry["why"]))].append(scene.removeprefix("scene"))
    print(f"{len(report['replay']['disagreements'])} disagreements, {len(groups)} groups\n")
    print("| program | scenes | reason (ids taken out) |")
    print("|---|---|---|")
    for (program, why), scenes in sorted(groups.items(), key=lambda g: (-len(g[1]), g[0])):
        print(f"| `{program}` | {','.join(sorted(scenes))} | {why} |")
    by_reason: dict[str, int] = defaultdict(int)
    for entry in report["replay"]["disagreements"]:
        by_reason[kind(entry["why"]).rsplit(": ", 1)[-1]] += 1
    print("\nby reason: " + ", ".join(f"{k} {v}" for k, v in sorted(by_reason.items())))
    false_accepts = report.get("model_only", [])
    print(f"\nfalse accepts (model accepts, simulator rejects): {len(false_accepts)}")
    for entry in false_accepts:
        print(f"- {json.dumps(entry)[:300]}")
    if args.trace is not None:
        agreement.configure_simulator(data.resolve_data_dir(args.data_dir))
        traced(report, args.trace)


if __name__ == "__main__":
    main()
