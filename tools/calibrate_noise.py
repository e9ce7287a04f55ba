"""Calibrate the noise level ``paper``: the ``high`` level scaled by one factor α, chosen
so that -ASP's whole-plan R_exec (the share of instances whose SGR-grounded initial plan
executes completely in VirtualHome's simulator) matches the paper's GPT-4o figure.

    python tools/calibrate_noise.py --instances instances.jsonl.gz [--factor 1.5 ...]

For each factor, ``reduction-lab eval --variants -ASP`` runs on the instances (those
reserved for prompting left out, as ``eval`` does) with ``--skeletons
synthetic:<high scaled by α>`` and the default SGR backend; the table gives the rate
with its 95% Wilson interval. The factor chosen is written into
``reduction_lab.skeletons.sources.synthetic.NOISE_LEVELS["paper"]``.
"""

from __future__ import annotations

import argparse
import tempfile
from dataclasses import asdict
from pathlib import Path

from reduction_lab.evaluation import run as evaluation
from reduction_lab.evaluation import store
from reduction_lab.evaluation.config import EvalConfig
from reduction_lab.planning.variants import NO_ASP
from reduction_lab.skeletons import embeddings
from reduction_lab.skeletons.sources.synthetic import NOISE_LEVELS
from reduction_lab.statistics import wilson
from reduction_lab.virtualhome import environment

PAPER_GPT4O_NO_ASP = 0.1524
"""The paper's Table 1, GPT-4o without ASP (R_exec)."""


def scaled(factor: float) -> str:
    """``high`` with every probability times ``factor`` (at most 1), as a --skeletons value."""
    rates = {
        name: min(1.0, round(value * factor, 4))
        for name, value in asdict(NOISE_LEVELS["high"]).items()
    }
    return "synthetic:" + ",".join(f"{name}={value:g}" for name, value in rates.items())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", type=Path, required=True)
    parser.add_argument("--factor", type=float, action="append", help="α (repeatable)")
    parser.add_argument("--seed", type=int, default=0)
    arguments = parser.parse_args()
    located = environment.detect(None, required=True)
    backend = embeddings.resolve_backend(embeddings.AUTO)
    print(f"backend {backend}; target {100 * PAPER_GPT4O_NO_ASP:.2f}%\n")
    print("| α | --skeletons | n | whole-plan R_exec (95% interval) |")
    print("| --- | --- | --- | --- |")
    for factor in arguments.factor or [1.0, 1.5, 2.0]:
        skeletons = scaled(factor)
        config = EvalConfig(
            skeletons=skeletons, embeddings=backend, seed=arguments.seed, environment=located
        )
        with tempfile.TemporaryDirectory() as directory:
            out = Path(directory) / "out"
            evaluation.run(arguments.instances, out, config, (NO_ASP,), progress=False)
            rows = store.read_results(out / "results.jsonl")
        executed = sum(1 for row in rows if row.executable)
        rate = wilson(executed, len(rows))
        print(
            f"| {factor:g} | `{skeletons}` | {len(rows)} | {100 * rate.estimate:.2f}% "
            f"[{100 * rate.low:.1f}, {100 * rate.high:.1f}] |",
            flush=True,
        )


if __name__ == "__main__":
    main()
