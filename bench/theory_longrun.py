"""Summarise a long run of `reduction-lab verify` kept as one JSON file per batch.

A long run is many commands of the form (one batch per master seed; a batch is written
to ``.part`` first and renamed when its command finished, so a batch that was cut short
never counts):

    reduction-lab verify --claim NAME ... --samples 5000 --seed S --workers 2 \\
        --format json > DIR/PREFIX.S.json.part && mv DIR/PREFIX.S.json.part DIR/PREFIX.S.json

This script reads the finished batches (``PREFIX.S.json``; the seed is taken from the
file name, since verify's JSON does not repeat it) and prints the table of
``docs/theory-findings.md``, "The long run": per claim, the samples (and how many of them
hold by definition, not checked: ``holds_by_definition``), the master seeds,
the failing samples, the seconds summed over batches, the verdict over all batches and
the smallest counterexample found (by the claim's own size measure).

    python bench/theory_longrun.py /tmp/lr6/skel.*.json /tmp/lr6/p2.*.json
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

from reduction_lab.theory.battery import VERDICT_TEXT

_BATCH_NAME = re.compile(r"^(?P<prefix>.+)\.(?P<seed>\d+)\.json$")


@dataclass
class ClaimTotal:
    """One claim's batches added up."""

    name: str
    samples: int = 0
    by_definition: int = 0
    failing: int = 0
    errors: int = 0
    seconds: float = 0.0
    seeds: list[int] = field(default_factory=list)
    verdicts: set[str] = field(default_factory=set)
    smallest: dict[str, str] | None = None

    def add(self, seed: int, result: dict) -> None:
        self.samples += int(result["samples"])
        # absent from reports written before the field existed, which checked every sample
        self.by_definition += int(result.get("holds_by_definition") or 0)
        self.failing += int(result.get("failing_samples") or 0)
        self.errors += int(result.get("errors") or 0)
        self.seconds += float(result["seconds"])
        self.seeds.append(seed)
        self.verdicts.add(result["verdict"])
        found = result.get("counterexample")
        if found and (self.smallest is None or _size(found) < _size(self.smallest)):
            self.smallest = found

    @property
    def verdict(self) -> str:
        if self.errors:
            return "errors"
        # One batch with a counterexample (a witness) decides the run's verdict.
        for verdict in ("counterexample", "witnessed", "holds", "not witnessed"):
            if verdict in self.verdicts:
                return VERDICT_TEXT[verdict]
        raise ValueError(f"{self.name}: unknown verdicts {sorted(self.verdicts)}")


def _size(counterexample: dict[str, str]) -> int:
    return int(counterexample.get("size", sys.maxsize))


def seed_ranges(seeds: list[int]) -> str:
    """``[1, 2, 3, 7]`` as ``1–3, 7``."""
    parts: list[str] = []
    ordered = sorted(set(seeds))
    start = previous = ordered[0]
    for seed in [*ordered[1:], None]:
        if seed is not None and seed == previous + 1:
            previous = seed
            continue
        parts.append(str(start) if start == previous else f"{start}–{previous}")
        if seed is not None:
            start = previous = seed
    return ", ".join(parts)


def _batch(path: Path) -> tuple[str, int, Path]:
    """A batch file as (prefix, seed, path), the order the batches are added up in."""
    match = _BATCH_NAME.match(path.name)
    if match is None:
        raise SystemExit(f"{path}: not a batch file (expected PREFIX.SEED.json)")
    return match["prefix"], int(match["seed"]), path


def totals(paths: list[Path]) -> list[ClaimTotal]:
    """The claims of the batch files, in the order first met, each added up."""
    by_name: dict[str, ClaimTotal] = {}
    for _prefix, seed, path in sorted(map(_batch, paths)):
        try:
            report = json.loads(path.read_text())
        except (OSError, json.JSONDecodeError) as error:
            raise SystemExit(f"{path}: not a finished verify report ({error})") from None
        for result in report["claims"]:
            total = by_name.setdefault(result["name"], ClaimTotal(result["name"]))
            total.add(seed, result)
    return list(by_name.values())


def table(claims: list[ClaimTotal]) -> str:
    lines = [
        "| claim | samples | of which hold by definition | master seeds | failing samples "
        "| seconds (sum over batches) | verdict |",
        "| --- | ---: | ---: | --- | ---: | ---: | --- |",
    ]
    for claim in claims:
        lines.append(
            f"| `{claim.name}` | {claim.samples} | {claim.by_definition} | "
            f"{seed_ranges(claim.seeds)} | "
            f"{claim.failing} | {claim.seconds:.0f} | {claim.verdict} |"
        )
    return "\n".join(lines)


def smallest_counterexamples(claims: list[ClaimTotal]) -> str:
    blocks = []
    for claim in claims:
        if claim.smallest is None:
            continue
        details = "; ".join(
            f"{key}: {value}" for key, value in claim.smallest.items() if key != "program"
        )
        blocks.append(f"{claim.name} ({details}):\n{claim.smallest.get('program', '').strip()}")
    return "\n\n".join(blocks)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("batches", nargs="+", type=Path, help="PREFIX.SEED.json files")
    parser.add_argument(
        "--counterexamples", action="store_true", help="also print the smallest counterexamples"
    )
    args = parser.parse_args(argv)
    claims = totals(args.batches)
    print(table(claims))
    if args.counterexamples:
        print()
        print(smallest_counterexamples(claims))
    return 0


if __name__ == "__main__":
    sys.exit(main())
