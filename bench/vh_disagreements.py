"""Group the replay disagreements and false accepts of a ``vh_agreement`` report.

    python bench/vh_disagreements.py REPORT [--trace INSTANCES.jsonl.gz] [--records FILE]
    python bench/vh_disagreements.py --from-records FILE

REPORT is the ``--out`` of ``bench/vh_agreement.py`` (``.json``) or its ``--records``
(``.jsonl.gz``).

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
``--records`` writes each traced cause, after the run's command, date, commit and load
average, to a reproducible gzip file; ``--from-records`` prints the traced table of one.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections import defaultdict
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import clingo

sys.path.insert(0, str(Path(__file__).parent))
from common import (
    Record,
    markdown_table,
    measurements,
    read_jsonl_gz,
    run_record,
    write_jsonl_gz,
)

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


def traced(report: dict[str, Any], path: Path) -> list[Record]:
    """Every disagreement of the report with its traced cause, as records."""
    wanted = {entry["id"]: entry["why"] for entry in report["replay"]["disagreements"]}
    causes: dict[str, str] = {}
    for instance in instances.iter_jsonl(path):
        if instance.id in wanted:
            causes[instance.id] = trace(instance)
    return [
        {
            "kind": "trace",
            "id": instance_id,
            "why": why,
            "cause": causes.get(instance_id, "instance not in the file"),
        }
        for instance_id, why in wanted.items()
    ]


def traces_table(records: Sequence[Record]) -> str:
    """The traced disagreements of a run's records and the count of each kind of cause."""
    found = measurements(records, "trace")
    if not found:
        return "No disagreement to trace: the run's replay agrees on every instance."
    rows = [(f"`{r['id']}`", r["why"], r["cause"]) for r in found]
    table = markdown_table(["instance", "in the report", "traced cause (the model now)"], rows)
    tally: dict[str, int] = defaultdict(int)
    for r in found:
        if r["cause"] != "instance not in the file":
            tally[r["cause"].split(":")[0]] += 1
    return f"{table}\n\ntraced {sum(tally.values())} of {len(found)}: " + ", ".join(
        f"{kind} {count}" for kind, count in sorted(tally.items())
    )


def _report(records: Sequence[Record]) -> dict[str, Any]:
    (found,) = measurements(records, "agreement")
    report: dict[str, Any] = found["report"]
    return report


def groups_table(records: Sequence[Record]) -> str:
    """One row per (program, kind of disagreement) of the records of a ``vh_agreement``
    run, with the scenes it happens on; the most frequent first."""
    report = _report(records)
    if not report["replay"]["disagreements"]:
        return "No replay disagreement: the model agrees with the executor on every instance."
    groups: dict[tuple[str, str], list[str]] = defaultdict(list)
    for entry in report["replay"]["disagreements"]:
        program, _, scene = entry["id"].rpartition("@")
        groups[(program, kind(entry["why"]))].append(scene.removeprefix("scene"))
    rows = [
        (f"`{program}`", ",".join(sorted(scenes)), why)
        for (program, why), scenes in sorted(groups.items(), key=lambda g: (-len(g[1]), g[0]))
    ]
    return markdown_table(["program", "scenes", "reason (ids taken out)"], rows)


def summary(records: Sequence[Record]) -> str:
    """The number of disagreements and groups, the disagreements by reason, and every
    false accept (model accepts, simulator rejects)."""
    report = _report(records)
    disagreements = report["replay"]["disagreements"]
    groups = {(e["id"].rpartition("@")[0], kind(e["why"])) for e in disagreements}
    by_reason: dict[str, int] = defaultdict(int)
    for entry in disagreements:
        by_reason[kind(entry["why"]).rsplit(": ", 1)[-1]] += 1
    false_accepts = report.get("model_only", [])
    lines = [
        f"{len(disagreements)} disagreements, {len(groups)} groups",
        "by reason: " + (", ".join(f"{k} {v}" for k, v in sorted(by_reason.items())) or "none"),
        f"false accepts (model accepts, simulator rejects): {len(false_accepts)}",
        *(f"- {json.dumps(entry)[:300]}" for entry in false_accepts),
    ]
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("report", type=Path, nargs="?")
    parser.add_argument("--trace", type=Path, default=None, metavar="INSTANCES")
    parser.add_argument("--data-dir", default=None)
    parser.add_argument("--records", type=Path, help="write the traced causes here (.jsonl.gz)")
    parser.add_argument(
        "--from-records", type=Path, help="print the traced table of these records; run nothing"
    )
    args = parser.parse_args()
    if args.from_records:
        print(traces_table(read_jsonl_gz(args.from_records)))
        return
    if args.report is None:
        parser.error("give the REPORT of bench/vh_agreement.py (or --from-records)")
    if args.records is not None and args.trace is None:
        parser.error("--records writes the traced causes: give --trace too")
    if args.report.name.endswith(".jsonl.gz"):
        agreement_records = read_jsonl_gz(args.report)
    else:
        agreement_records = [{"kind": "agreement", "report": json.loads(args.report.read_text())}]
    print(summary(agreement_records) + "\n")
    print(groups_table(agreement_records))
    if args.trace is not None:
        records = [run_record("vh_disagreements.py")]
        agreement.configure_simulator(data.resolve_data_dir(args.data_dir))
        records += traced(_report(agreement_records), args.trace)
        if args.records is not None:
            write_jsonl_gz(args.records, records)
        print("\n" + traces_table(records))


if __name__ == "__main__":
    main()
