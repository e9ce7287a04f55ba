"""Compare two record files row by row on every field but times: ``results.jsonl`` of
``reduction-lab eval`` or the records of ``bench/planner_ablation.py``.

``python tools/compare_rows.py BEFORE.jsonl AFTER.jsonl`` prints the rows that differ and
exits 1 if any does. A refactoring must leave every row the same but for ``t_asp``,
``t_wall`` and the ablation's ``commit`` stamp. Rows that timed out in both files are
compared without their progress fields (``reason``, ``domain``, ``ground_rules``, ...):
those say how far the search had got at the deadline, which the machine's load moves.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

TIMING = frozenset({"t_asp", "t_wall", "commit"})
PROGRESS = frozenset(
    {"reason", "domain", "domain_size", "ground_rules", "widenings", "notes", "ended"}
)


def load(path: Path) -> dict[tuple[str, str], dict[str, Any]]:
    rows = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.strip():
            row = json.loads(line)
            rows[row["instance"], row["variant"]] = row
    return rows


def differences(before: dict[str, Any], after: dict[str, Any]) -> dict[str, tuple[Any, Any]]:
    both_timed_out = before.get("status") == after.get("status") == "timeout"
    skip = TIMING | (PROGRESS if both_timed_out else frozenset())
    keys = (before.keys() | after.keys()) - skip
    return {k: (before.get(k), after.get(k)) for k in keys if before.get(k) != after.get(k)}


def main(argv: list[str]) -> int:
    before, after = load(Path(argv[0])), load(Path(argv[1]))
    print(f"{len(before)} rows before, {len(after)} after")
    changed = 0
    for key in sorted(before.keys() | after.keys()):
        if key not in before or key not in after:
            print("only in " + ("after" if key in after else "before"), key)
            changed += 1
            continue
        found = differences(before[key], after[key])
        if found:
            changed += 1
            print("differs", key, found)
    print(f"{changed} rows differ (all fields but times)")
    return 1 if changed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
