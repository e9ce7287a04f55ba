"""Group the replay disagreements and false accepts of a ``vh_agreement`` report.

    python bench/vh_disagreements.py vh_agreement_report.json

A full-data run has dozens of disagreements, most of them one program on several
scenes; this prints one markdown row per (program, kind of disagreement) with the scenes
it happens on, which is how docs/world-model.md lists them with their causes.
"""

from __future__ import annotations

import argparse
import json
import re
from collections import defaultdict
from pathlib import Path


def kind(why: str) -> str:
    """A disagreement's reason without node ids and line numbers."""
    text = re.sub(r"\(\d+\)", "(N)", why)
    text = re.sub(r"line \d+", "line L", text)
    return re.sub(r"\b\d+\b", "N", text)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("report", type=Path)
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


if __name__ == "__main__":
    main()
