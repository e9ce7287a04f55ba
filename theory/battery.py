"""Running claims on many seeded samples, serially, in processes or on a Dask cluster
(:mod:`reduction_lab.jobs`).

Sample ``i`` of claim ``c`` in a run with master seed ``s`` is drawn from
:func:`~reduction_lab.theory.base.sample_seed` ``(s, c, i)``, and the run keeps,
among all samples, the counterexample of smallest
:func:`~reduction_lab.theory.base.rank` (size, then index). Every sample is
always evaluated, so the verdict, the counterexample and the number of
counterexamples do not depend on how the samples are split among workers. A sample
that a claim's :attr:`~reduction_lab.theory.base.Claim.holds_by_definition`
recognises is counted apart instead of checked (``holds_by_definition`` in the report).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Literal

from reduction_lab.jobs import Executor, Pool
from reduction_lab.theory.base import DEFAULT_MAX_RULES, Claim, Counterexample, rank, sample_seed
from reduction_lab.theory.claims import CLAIMS, get_claim

VerdictName = Literal["holds", "counterexample", "witnessed", "not witnessed"]
VERDICT_TEXT: dict[VerdictName, str] = {
    "holds": "holds on all samples",
    "counterexample": "counterexample found",
    "witnessed": "witness found",
    "not witnessed": "no witness found",
}
"""How a verdict reads in ``verify``'s table (and in the long run's, bench/theory_longrun.py)."""
CHUNK = 50
"""Samples per task sent to a worker."""


@dataclass(frozen=True)
class ChunkResult:
    """What one task found for one claim: how many samples failed and the best counterexample."""

    claim: str
    start: int
    stop: int
    failures: int
    best: tuple[int, int, Counterexample] | None  # (size, index, counterexample)
    errors: int = 0
    first_error: str | None = None
    busy: float = 0.0
    """Seconds spent on this claim's samples in the task."""
    by_definition: int = 0
    """Samples that hold by definition (counted, not checked)."""


def run_chunk(
    claim_names: tuple[str, ...], seed: int, max_rules: int, start: int, stop: int
) -> tuple[ChunkResult, ...]:
    """Evaluate samples ``start..stop-1`` of a group of claims of one family (the unit of
    parallel work): each sample is drawn once and every claim of the group checks it."""
    claims = [get_claim(name) for name in claim_names]
    failures = dict.fromkeys(claim_names, 0)
    errors = dict.fromkeys(claim_names, 0)
    busy = dict.fromkeys(claim_names, 0.0)
    by_definition = dict.fromkeys(claim_names, 0)
    best: dict[str, tuple[int, int, Counterexample] | None] = dict.fromkeys(claim_names)
    first_error: dict[str, str | None] = dict.fromkeys(claim_names)
    for index in range(start, stop):
        for claim in claims:
            began = time.perf_counter()
            try:
                sample = claim.sample(sample_seed(seed, claim.stream, index), max_rules)
                outcome = claim.evaluate(sample)
                by_definition[claim.name] += outcome.by_definition
                found = outcome.counterexample
            except Exception as error:  # a crash is a finding too: counted, reported
                errors[claim.name] += 1
                message = f"sample {index}: {type(error).__name__}: {error}"
                first_error[claim.name] = first_error[claim.name] or message
                found = None
            busy[claim.name] += time.perf_counter() - began
            if found is not None:
                failures[claim.name] += 1
                key = (*rank(found, index), found)
                current = best[claim.name]
                if current is None or key[:2] < current[:2]:
                    best[claim.name] = key
    return tuple(
        ChunkResult(
            name,
            start,
            stop,
            failures[name],
            best[name],
            errors[name],
            first_error[name],
            busy[name],
            by_definition[name],
        )
        for name in claim_names
    )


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
    by_definition: int = 0
    """Of the samples, those that hold by definition and were not checked."""

    @property
    def verdict(self) -> VerdictName:
        if self.kind == "existential":
            return "witnessed" if self.counterexample is not None else "not witnessed"
        return "counterexample" if self.counterexample is not None else "holds"

    @property
    def verdict_text(self) -> str:
        return VERDICT_TEXT[self.verdict]

    def to_json(self) -> dict[str, object]:
        return {
            "name": self.name,
            "kind": self.kind,
            "samples": self.samples,
            "holds_by_definition": self.by_definition,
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
        sum(p.by_definition for p in parts),
    )


Progress = Callable[[str, int], None]
"""``progress(claim_name, samples_done_now)``: called as tasks finish."""


def groups(claims: Sequence[Claim]) -> list[tuple[Claim, ...]]:
    """The claims grouped by sample stream (family), in order of first appearance."""
    by_stream: dict[str, list[Claim]] = {}
    for claim in claims:
        by_stream.setdefault(claim.stream, []).append(claim)
    return [tuple(group) for group in by_stream.values()]


Task = tuple[tuple[str, ...], int, int, int, int]
"""A unit of parallel work: ``run_chunk``'s arguments."""


def run_task(task: Task) -> tuple[ChunkResult, ...]:
    """:func:`run_chunk` on one task (the function the workers run)."""
    return run_chunk(*task)


def run_battery(
    names: Sequence[str] | None = None,
    samples: int = 200,
    seed: int = 0,
    max_rules: int = DEFAULT_MAX_RULES,
    workers: int = 1,
    executor: Executor | str | None = None,
    progress: Progress | None = None,
) -> list[ClaimResult]:
    """Run the claims on ``executor``: an :class:`~reduction_lab.jobs.Executor`, or
    ``None`` (``workers`` local processes) or ``dask://HOST:PORT``.

    Claims of one family run together on the same samples; a claim's seconds are the
    group's wall-clock time, shared out in proportion to the time its checks took.
    """
    claims = [get_claim(n) for n in (names or list(CLAIMS))]
    where = executor if isinstance(executor, Executor) else Executor.parse(executor, workers)
    with Pool[Task, tuple[ChunkResult, ...]](where) as pool:
        results = _run_groups(claims, samples, seed, max_rules, pool, progress)
    order = {claim.name: k for k, claim in enumerate(claims)}
    return sorted(results, key=lambda r: order[r.name])


def _run_groups(
    claims: list[Claim],
    samples: int,
    seed: int,
    max_rules: int,
    pool: Pool[Task, tuple[ChunkResult, ...]],
    progress: Progress | None,
) -> list[ClaimResult]:
    results = []
    for group in groups(claims):
        names = tuple(claim.name for claim in group)
        count = max(plan(claim, samples) for claim in group)
        start = time.perf_counter()
        parts: dict[str, list[ChunkResult]] = {name: [] for name in names}
        tasks = [
            (names, seed, max_rules, low, high)
            for low, high in chunks(count, workers=pool.executor.parallelism)
        ]
        for task in pool.map(run_task, tasks, ordered=False):
            for part in task:
                parts[part.claim].append(part)
            if progress:
                progress(names[0], (task[0].stop - task[0].start) * len(names))
        wall = time.perf_counter() - start
        total_busy = sum(p.busy for ps in parts.values() for p in ps) or 1.0
        for claim in group:
            share = sum(p.busy for p in parts[claim.name]) / total_busy
            results.append(merge(claim, parts[claim.name], count, wall * share))
    return results
