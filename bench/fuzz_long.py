"""The fuzzing battery's long profile: thousands of cases, then its figures.

    python bench/fuzz_long.py [--factor 8] [--seed 1] [--log fuzz-long.jsonl]

Runs ``tests/test_fuzz_cli.py`` and ``tests/test_fuzz_cli_data.py`` with
``HYPOTHESIS_PROFILE=fuzz-long``: every test's CI budget times ``--factor``, random
(seeded by ``--seed``) instead of derandomised, and with ``REDUCTION_LAB_FUZZ_LOG`` set,
so that a failing case is logged and the battery goes on instead of stopping at the
first. Then it prints the figures ``docs/reliability.md`` quotes: cases tried, cases
that failed (each with its command and reason), the slowest cases, and per command.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from common import markdown_table

ROOT = Path(__file__).resolve().parent.parent
TESTS = ["tests/test_fuzz_cli.py", "tests/test_fuzz_cli_data.py"]
KEEP = "not dask and not pinned and not corrupt_resource and not demo_json and not bounded"
"""The random battery only: the fixed cases (pinned messages, flag ranges) run in CI."""


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--factor", type=int, default=8, help="times the CI budget")
    parser.add_argument("--seed", type=int, default=1, help="hypothesis seed")
    parser.add_argument("--log", type=Path, default=Path("fuzz-long.jsonl"))
    args = parser.parse_args()
    args.log.unlink(missing_ok=True)
    environment = os.environ | {
        "HYPOTHESIS_PROFILE": "fuzz-long",
        "REDUCTION_LAB_FUZZ_FACTOR": str(args.factor),
        "REDUCTION_LAB_FUZZ_LOG": str(args.log.resolve()),
    }
    command = [sys.executable, "-m", "pytest", *TESTS, "-q", "-p", "no:cacheprovider"]
    command += [f"--hypothesis-seed={args.seed}", "-k", KEEP]
    start = time.monotonic()
    done = subprocess.run(command, cwd=ROOT, env=environment, check=False)
    seconds = time.monotonic() - start
    records = [json.loads(line) for line in args.log.read_text().splitlines()]
    report(records, seconds, " ".join(["HYPOTHESIS_PROFILE=fuzz-long", *command[1:]]))
    return done.returncode


def report(records: list[dict[str, object]], seconds: float, command: str) -> None:
    failed = [r for r in records if r["failure"]]
    print(f"\n{command}\n{len(records)} cases in {seconds:.0f} s, {len(failed)} failed")
    per_command: dict[str, list[dict[str, object]]] = {}
    for record in records:
        per_command.setdefault(str(record["command"]), []).append(record)
    rows = [
        (
            name,
            len(cases),
            sum(1 for c in cases if c["failure"]),
            f"{max(float(str(c['seconds'])) for c in cases):.2f}",
        )
        for name, cases in sorted(per_command.items())
    ]
    print(markdown_table(["command", "cases", "failed", "slowest s"], rows))
    print("\nslowest cases:")
    for record in sorted(records, key=lambda r: -float(str(r["seconds"])))[:5]:
        print(f"  {record['seconds']} s  exit {record['code']}  {record['argv']}")
    reasons = Counter(str(r["failure"]).split(": ", 1)[-1][:120] for r in failed)
    if reasons:
        print("\nfailures:")
        for reason, count in reasons.most_common():
            print(f"  {count:4d}  {reason}")


if __name__ == "__main__":
    sys.exit(main())
