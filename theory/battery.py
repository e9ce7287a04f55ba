"""Running claims on many seeded samples, serially, in processes or on a Dask cluster.

Sample ``i`` of claim ``c`` in a run with master seed ``s`` is drawn from
:func:`~reduction_lab.theory.base.sample_seed` ``(s, c, i)``, and the run keeps,
among all samples, the counterexample of smallest
:func:`~reduction_lab.theory.base.rank` (size, then index). Every sample is
always evaluated, so the verdict, the counterexample and the number of
counterexamples do not depend on how the samples are split among workers.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import Executor, ProcessPoolExecutor
from dataclasses import dataclass
from typing import Literal

from reduction_lab.theory.base import DEFAULT_MAX_RULES, Claim, Counterexample, rank, sample_seed
from reduction_lab.theory.claims import CLAIMS, get_claim

VerdictName = Literal["holds", "counterexample", "witnessed", "not witnessed"]
CHUNK = 50
"""Samples per task sent to a worker."""


@dataclass(frozen=True)
class ChunkResult:
    """What one task found: how many samples failed and the best counterexample."""

    claim: str
    start: int
    stop: int
    failures: int
    best: tuple[int, int, Counterexample] | None  # (size, index, counterexample)
    errors: int = 0
    first_error: str | None = None


def run_chunk(claim_name: str, seed: int, max_rules: int, start: int, stop: int) -> ChunkResult:
    """Evaluate samples ``start..stop-1`` of a claim (the unit of parallel work)."""
    claim = get_claim(claim_name)
    failures = errors = 0
    best: tuple[int, int, Counterexample] | None = None
    first_error = None
    for index in range(start, stop):
        try:
            found = claim.run(sample_seed(seed, claim.name, index), max_rules)
        except Exception as error:  # a crash is a finding too: counted, reported
            errors += 1
            first_error = first_error or f"sample {index}: {type(error).__name__}: {error}"
            continue
        if found is not None:
            failures += 1
            key = (*rank(found, index), found)
            if best is None or key[:2] < best[:2]:
                best = key
    return ChunkResult(claim.name, start, stop, failures, best, errors, first_error)


@dataclass(frozen=True)
class ClaimResult:
    """The outcome of a claim on a run."""

    name: str
    title: str
    kind: str
    samples: int
    failures: int
    counterexample: Counterexample | None
    seconds: float
    errors: int = 0
    first_error: str | None = None
    sizes: str = ""

    @property
    def verdict(self) -> VerdictName:
        if self.kind == "existential":
            return "witnessed" if self.counterexample is not None else "not witnessed"
        return "counterexample" if self.counterexample is not None else "holds"

    @property
    def verdict_text(self) -> str:
        return {
            "holds": "holds on all samples",
            "counterexample": "counterexample found",
            "witnessed": "witness found",
            "not witnessed": "no witness found",
        }[self.verdict]

    def to_json(self) -> dict[str, object]:
        return {
            "name": self.name,
            "kind": self.kind,
            "samples": self.samples,
            "verdict": self.verdict,
            "failing_samples": self.failures,
            "counterexample": None
            if self.counterexample is None
            else self.counterexample.to_json(),
            "errors": self.errors,
            "first_error": self.first_error,
            "seconds": round(self.seconds, 3),
        }


def plan(claim: Claim, samples: int) -> int:
    """How many samples a claim gets (a claim about one fixed input gets one)."""
    return 1 if claim.fixed else samples


def chunks(samples: int, size: int = CHUNK, workers: int = 1) -> list[tuple[int, int]]:
    """Split ``range(samples)`` into tasks: at most ``size`` samples each, and at least
    about four tasks per worker so that slow claims spread over the workers too."""
    size = max(1, min(size, -(-samples // (4 * max(1, workers)))))
    return [(start, min(start + size, samples)) for start in range(0, samples, size)]


def merge(claim: Claim, parts: Iterable[ChunkResult], samples: int, seconds: float) -> ClaimResult:
    parts = list(parts)
    bests = [p.best for p in parts if p.best is not None]
    best = min(bests, key=lambda b: b[:2]) if bests else None
    errors = [p for p in parts if p.errors]
    first_error = min(errors, key=lambda p: p.start).first_error if errors else None
    return ClaimResult(
        claim.name,
        claim.title,
        claim.kind,
        samples,
        sum(p.failures for p in parts),
        None if best is None else best[2],
        seconds,
        sum(p.errors for p in parts),
        first_error,
        claim.sizes,
    )


Progress = Callable[[str, int], None]
"""``progress(claim_name, samples_done_now)``: called as chunks finish."""


def run_battery(
    names: Sequence[str] | None = None,
    samples: int = 200,
    seed: int = 0,
    max_rules: int = DEFAULT_MAX_RULES,
    workers: int = 1,
    executor: str | None = None,
    progress: Progress | None = None,
) -> list[ClaimResult]:
    """Run the claims; ``executor`` is ``None`` (local) or ``dask://HOST:PORT``."""
    claims = [get_claim(n) for n in (names or list(CLAIMS))]
    if executor is not None:
        return _run_dask(claims, samples, seed, max_rules, executor, progress)
    if workers <= 1:
        results = []
        for claim in claims:
            start = time.perf_counter()
            parts = []
            for low, high in chunks(plan(claim, samples)):
                parts.append(run_chunk(claim.name, seed, max_rules, low, high))
                if progress:
                    progress(claim.name, high - low)
            results.append(merge(claim, parts, plan(claim, samples), time.perf_counter() - start))
        return results
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return _run_pool(pool, claims, samples, seed, max_rules, workers, progress)


def _run_pool(
    pool: Executor,
    claims: list[Claim],
    samples: int,
    seed: int,
    max_rules: int,
    workers: int,
    progress: Progress | None,
) -> list[ClaimResult]:
    results = []
    for claim in claims:
        # Claims run one after the other so that each one's seconds are its own.
        start = time.perf_counter()
        futures = [
            pool.submit(run_chunk, claim.name, seed, max_rules, low, high)
            for low, high in chunks(plan(claim, samples), workers=workers)
        ]
        parts = []
        for future in futures:
            part = future.result()
            parts.append(part)
            if progress:
                progress(claim.name, part.stop - part.start)
        results.append(merge(claim, parts, plan(claim, samples), time.perf_counter() - start))
    return results


def _run_dask(
    claims: list[Claim],
    samples: int,
    seed: int,
    max_rules: int,
    executor: str,
    progress: Progress | None,
) -> list[ClaimResult]:
    from distributed import Client, as_completed

    address = executor.removeprefix("dask://")
    results = []
    with Client(f"tcp://{address}", timeout=30) as client:
        for claim in claims:
            start = time.perf_counter()
            futures = [
                client.submit(run_chunk, claim.name, seed, max_rules, low, high, pure=False)
                for low, high in chunks(plan(claim, samples), workers=16)
            ]
            parts = []
            for future in as_completed(futures):
                part = future.result()
                parts.append(part)
                if progress:
                    progress(claim.name, part.stop - part.start)
            results.append(merge(claim, parts, plan(claim, samples), time.perf_counter() - start))
    return results
