"""Hit rates of the theory claims, the structural generator against the directed mixture.

Usage: python bench/theory_hit_rates.py [--samples N] [--planning-samples M] [--seed S]
                                        [--claim NAME ...] [--old-tree DIR]
                                        [--seeds K] [--run-samples R]
                                        [--records FILE] [--from-records FILE]

For each claim, the fraction of samples that are counterexamples (a witness, for an
existential claim) on the first N samples of ``verify --seed S``'s stream, with the 95%
Wilson interval (``reduction_lab.theory.hit_rate``), for two generators:

* *old*: the round robin of the three structural shapes (uniform, positive loops,
  negative cycles), which is the generator of commit eaeaaac: its samples are those
  that commit draws, program for program and D for D (``--old-tree DIR`` recomputes the
  old column with the code of a tree instead, e.g. ``git -C MAIN archive eaeaaac src
  theory generators``, unpacked and arranged as the installed package);
* *new*: the default mixture, the structural shapes and the directed ones
  (``generators/motifs.py``).

The planning claims draw the same problems under both (their generator is unchanged).
The table also gives, from the interval's low end p, the chance (1 − p)^R that a run of
R samples (``verify``'s default, 200) finds nothing. With ``--seeds K`` a second table
checks, for each master seed 0 .. K−1, that the first R samples of each claim with hits
contain one, and how many samples and seconds it took to reach the first.
``--records FILE`` writes the counts behind both tables; ``--from-records FILE`` prints
the tables of such a file without sampling.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from reduction_lab.generators.choices import RandomChooser
from reduction_lab.generators.programs import ProgramSpec, build_program
from reduction_lab.theory.base import Sampler
from reduction_lab.theory.claims import CLAIMS, get_claim
from reduction_lab.theory.common import (
    PROGRAM_DOMAIN_FAMILY,
    STRUCTURAL_SHAPE_NAMES,
    sample_program_with_domain,
    shape_for,
)
from reduction_lab.theory.hit_rate import first_hit, hit_rates, wilson_interval

sys.path.insert(0, str(Path(__file__).parent))
from common import (
    Record,
    add_record_options,
    markdown_table,
    measurements,
    read_jsonl_gz,
    run_record,
    write_jsonl_gz,
)

TARGETS = ("loop-admissible-implies-admissible", "loop-admissible-not-safe", "skeleton-property")
PLANNING = {"skeleton-property", "skeleton-property-repaired", "planning-reduction-property"}


def _old_family(seed: int, max_rules: int) -> object:
    return sample_program_with_domain(seed, max_rules, STRUCTURAL_SHAPE_NAMES)


def _old_lin_zhao(seed: int, max_rules: int) -> ProgramSpec:
    return build_program(
        RandomChooser.from_seed(seed), shape_for(seed, max_rules, STRUCTURAL_SHAPE_NAMES)
    )


OLD_SAMPLERS: dict[str, Sampler] = {PROGRAM_DOMAIN_FAMILY: _old_family, "lin-zhao": _old_lin_zhao}

# Runs in a tree of an older commit: only the API every commit since the battery has.
_OLD_TREE_SCRIPT = """
import json, sys
from reduction_lab.theory.base import sample_seed
from reduction_lab.theory.claims import get_claim
names, samples, seed = json.loads(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
claims = [get_claim(n) for n in names]
hits = dict.fromkeys(names, 0)
for stream in dict.fromkeys(c.stream for c in claims):
    group = [c for c in claims if c.stream == stream]
    for index in range(samples):
        sample = group[0].sample(sample_seed(seed, stream, index), 4)
        for claim in group:
            hits[claim.name] += claim.evaluate(sample).counterexample is not None
print(json.dumps(hits))
"""


def old_tree_hits(tree: str, names: list[str], samples: int, seed: int) -> dict[str, int]:
    environment = {**os.environ, "PYTHONPATH": tree}
    command = [sys.executable, "-c", _OLD_TREE_SCRIPT, json.dumps(names), str(samples), str(seed)]
    output = subprocess.run(command, env=environment, capture_output=True, text=True, check=True)
    return {str(k): int(v) for k, v in json.loads(output.stdout).items()}


def _cell(hits: int, samples: int) -> str:
    low, high = wilson_interval(hits, samples)
    return f"{hits}/{samples} = {100 * hits / samples:.2f}% [{100 * low:.2f}, {100 * high:.2f}]"


def _miss(hits: int, samples: int, run: int) -> str:
    low = wilson_interval(hits, samples)[0]
    return f"{(1 - low) ** run:.2g}"


def rate_records(args: argparse.Namespace, names: list[str]) -> list[Record]:
    """Per claim: the hits of the old and the new generator on the same samples."""
    records: list[Record] = []
    for group in (
        [n for n in names if n not in PLANNING],
        [n for n in names if n in PLANNING],
    ):
        if not group:
            continue
        samples = args.planning_samples if group[0] in PLANNING else args.samples
        new = hit_rates(group, samples, args.seed)
        if args.old_tree:
            old_hits = old_tree_hits(args.old_tree, group, samples, args.seed)
        else:
            old = hit_rates(group, samples, args.seed, samplers=OLD_SAMPLERS)
            old_hits = {r.claim: r.hits for r in old}
        for rate in new:
            records.append(
                {
                    "kind": "rate",
                    "claim": rate.claim,
                    "samples": samples,
                    "old_hits": old_hits[rate.claim],
                    "new_hits": rate.hits,
                    "new_seconds": rate.seconds,
                    "run_samples": args.run_samples,
                }
            )
    return records


def rates_table(records: Sequence[Record]) -> str:
    """The table of hit rates of a run's records."""
    rates = measurements(records, "rate")
    run = rates[0]["run_samples"] if rates else 200
    header = ["claim", "samples", "old: hits, rate [95% Wilson]", "new: hits, rate [95% Wilson]"]
    header += [f"old P(miss in {run})", f"new P(miss in {run})", "new s/sample"]
    rows = [
        [
            r["claim"],
            r["samples"],
            _cell(r["old_hits"], r["samples"]),
            _cell(r["new_hits"], r["samples"]),
            _miss(r["old_hits"], r["samples"], run),
            _miss(r["new_hits"], r["samples"], run),
            f"{r['new_seconds'] / r['samples']:.4f}",
        ]
        for r in rates
    ]
    return markdown_table(header, rows, align="lrllrrr")


def seed_records(args: argparse.Namespace, names: list[str]) -> list[Record]:
    """Per claim and master seed: the sample of the first hit (None: none) and the
    seconds to it."""
    records: list[Record] = []
    for name in names:
        claim = get_claim(name)
        if claim.fixed:
            continue
        for seed in range(args.seeds):
            began = time.perf_counter()
            hit = first_hit(claim, args.run_samples, seed)
            records.append(
                {
                    "kind": "seed",
                    "claim": name,
                    "seed": seed,
                    "first_hit": None if hit is None else hit[0],
                    "seconds": time.perf_counter() - began,
                    "run_samples": args.run_samples,
                }
            )
    return records


def seeds_table(records: Sequence[Record]) -> str:
    """The table of first hits per master seed of a run's records."""
    by_claim: dict[str, list[Record]] = {}
    for r in measurements(records, "seed"):
        by_claim.setdefault(r["claim"], []).append(r)
    rows = []
    for name, found in by_claim.items():
        hits = sum(r["first_hit"] is not None for r in found)
        indices = " ".join("-" if r["first_hit"] is None else str(r["first_hit"]) for r in found)
        slowest = max(r["seconds"] for r in found)
        rows.append([name, f"{hits}/{len(found)}", indices, f"{slowest:.2f}"])
    header = ["claim", "seeds found", "first hit at sample (per seed)", "seconds to it (max)"]
    return markdown_table(header, rows, align="lrlr")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=2000)
    parser.add_argument("--planning-samples", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--claim", action="append", choices=sorted(CLAIMS), default=None)
    parser.add_argument("--old-tree", default=None, help="compute 'old' with this source tree")
    parser.add_argument("--seeds", type=int, default=0, help="also check master seeds 0..K-1")
    parser.add_argument("--run-samples", type=int, default=200)
    add_record_options(parser)
    args = parser.parse_args()
    if args.from_records:
        records = read_jsonl_gz(args.from_records)
    else:
        names = args.claim or [n for n in CLAIMS if not CLAIMS[n].fixed]
        began = time.perf_counter()
        records = [run_record("theory_hit_rates.py"), *rate_records(args, names)]
        if args.seeds:
            records += seed_records(args, [n for n in names if n in TARGETS])
        print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs")
        print(f"({time.perf_counter() - began:.0f} s in all, one process)")
        if args.records:
            write_jsonl_gz(args.records, records)
    print()
    print(rates_table(records))
    seeds = measurements(records, "seed")
    if seeds:
        last = max(r["seed"] for r in seeds)
        print()
        run = seeds[0]["run_samples"]
        print(f"First hit among the first {run} samples, master seeds 0-{last}:")
        print()
        print(seeds_table(records))


if __name__ == "__main__":
    main()
