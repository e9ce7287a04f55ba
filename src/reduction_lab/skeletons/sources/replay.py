"""Recorded LLM outputs: a JSONL file, one object a line, ``{"instance": ID, "output":
TEXT}`` (the model's raw answer) or ``{"instance": ID, "plan": [LINE, ...]}``; an
optional ``"model"`` is reported. The file is UTF-8 (gzipped when its name ends in
``.gz``); a line that is not is an error naming it.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from reduction_lab.errors import ReductionLabError, SourceLocation
from reduction_lab.skeletons.sources.rough import (
    InitialPlan,
    parse_initial_plan,
)
from reduction_lab.virtualhome import files
from reduction_lab.virtualhome.instances import Instance


class ReplaySource:
    """Recorded LLM outputs: a JSONL file, one ``{"instance", "output"|"plan"}`` a line."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        if not self.path.is_file():
            raise ReductionLabError(f"replay file {self.path} does not exist")
        self._records: dict[str, tuple[str, str | None]] = {}
        for number, line in files.iter_lines(self.path):
            if line.strip():
                self._read(line, number)

    def _read(self, line: str, number: int) -> None:
        where = SourceLocation(str(self.path), number, 1)
        try:
            record = json.loads(line)
        except json.JSONDecodeError as error:
            raise ReductionLabError(f"not JSON ({error.msg})", where) from error
        if not isinstance(record, dict) or not isinstance(record.get("instance"), str):
            raise ReductionLabError("a replay record needs a string 'instance'", where)
        if isinstance(record.get("output"), str):
            text = record["output"]
        elif isinstance(record.get("plan"), list) and all(
            isinstance(x, str) for x in record["plan"]
        ):
            text = "\n".join(record["plan"])
        else:
            raise ReductionLabError(
                "a replay record needs 'output' (text) or 'plan' (list of lines)", where
            )
        try:
            parse_initial_plan(text)
        except ValueError as error:
            raise ReductionLabError(f"instance {record['instance']}: {error}", where) from error
        if record["instance"] in self._records:
            raise ReductionLabError(f"instance {record['instance']} is recorded twice", where)
        model = record.get("model")
        self._records[record["instance"]] = (text, str(model) if model is not None else None)

    @property
    def name(self) -> str:
        return f"replay:{self.path.name}"

    def describe(self) -> dict[str, Any]:
        models = sorted({m for _, m in self._records.values() if m})
        return {
            "source": "replay",
            "file": str(self.path),
            "records": len(self._records),
            "models": models,
        }

    def __contains__(self, instance_id: object) -> bool:
        return instance_id in self._records

    def initial_plan(self, instance: Instance) -> InitialPlan:
        if instance.id not in self._records:
            raise ReductionLabError(f"replay file {self.path} has no plan for {instance.id}")
        text, model = self._records[instance.id]
        meta = (("model", model),) if model else ()
        return InitialPlan(instance.id, self.name, parse_initial_plan(text), text, meta=meta)
