"""Running claims on many seeded samples, serially, in processes or on a Dask cluster
(:mod:`reduction_lab.jobs`).

Sample ``i`` of claim ``c`` in a run with master seed ``s`` is drawn from
:func:`~reduction_lab.theory.base.sample_seed` ``(s, c, i)``, and the run keeps,
among all samples, the counterexample of smallest
:func:`~reduction_lab.theory.base.rank` (size, then index). Without a time limit every
sample is evaluated, so the verdict, the counterexample and the number of
counterexamples do not depend on how the samples are split among workers. A sample
that a claim's :attr:`~reduction_lab.theory.base.Claim.holds_by_definition`
recognises is counted apart instead of checked (``holds_by_definition`` in the report).

The claims are the registry's (by name) or the caller's own
:class:`~reduction_lab.theory.base.Claim` objects; they travel to the workers by
pickling, so their functions must be module-level functions of an importable module.
``time_limit`` is a deadline for the whole run, checked between samples: the samples
left when it passes are not evaluated, and a claim that found no counterexample (no
witness) by then is ``unknown``, never ``holds``.

>>> from reduction_lab.theory.claims import CLAIMS
>>> [result] = run_battery([CLAIMS["lin-zhao"]], samples=3, seed=0)
>>> result.verdict_text
'holds on 3 random samples (seed 0)'
>>> [cut] = run_battery(["lin-zhao"], samples=3, seed=0, time_limit=1e-9)
>>> cut.verdict_text
'unknown: time limit reached after 0 of 3 random samples (seed 0)'
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Literal

from reduction_lab.jobs import Executor, Pool
from reduction_lab.theory.base import DEFAULT_MAX_RULES, Claim, Counterexample, rank, sample_seed
from reduction_lab.theory.claims import CLAIMS, get_claim
from reduction_lab.theory.report import ClaimResult
from reduction_lab.theory.verdicts import Coverage, Mode

VerdictName = Literal["holds", "counterexample", "witnessed", "not witnessed", "unknown"]
VERDICT_TEXT: dict[VerdictName, str] = {
    "holds": "holds on all these random samples",
    "counterexample": "counterexample found",
    "witnessed": "witness found",
    "not witnessed": "no witness found",
    "unknown": "unknown",
}
"""How a verdict summed over many batches reads in the long run's table
(bench/theory_longrun.py, which gives the sample counts next to it); ``verify``'s own
table says what each run covered (:attr:`ClaimResult.verdict_text`)."""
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
    evaluated: int | None = None
    """Samples evaluated (decided or raising); fewer than ``stop - start`` when the
    deadline passed; ``None``: all of them."""

    @property
    def done(self) -> int:
        return self.stop - self.start if self.evaluated is None else self.evaluated


def run_chunk(
    claims: tuple[Claim, ...],
    seed: int,
    max_rules: int,
    start: int,
    stop: int,
    deadline: float | None = None,
) -> tuple[ChunkResult, ...]:
    """Evaluate samples ``start..stop-1`` of a group of claims of one family (the unit of
    parallel work): each sample is drawn once and every claim of the group checks it.
    ``deadline`` (a :func:`time.time` value) stops the task before the first sample
    begun after it."""
    names = tuple(claim.name for claim in claims)
    failures = dict.fromkeys(names, 0)
    errors = dict.fromkeys(names, 0)
    busy = dict.fromkeys(names, 0.0)
    by_definition = dict.fromkeys(names, 0)
    best: dict[str, tuple[int, int, Counterexample] | None] = dict.fromkeys(names)
    first_error: dict[str, str | None] = dict.fromkeys(names)
    evaluated = 0
    for index in range(start, stop):
        if deadline is not None and time.time() >= deadline:
            break
        evaluated += 1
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
            evaluated,
        )
        for name in names
    )


def plan(claim: Claim, samples: int) -> int:
    """How many samples a claim gets (a claim about one fixed input gets one)."""
    return 1 if claim.fixed else samples


def chunks(samples: int, size: int = CHUNK, workers: int = 1) -> list[tuple[int, int]]:
    """Split ``range(samples)`` into tasks: at most ``size`` samples each, and at least
    about four tasks per worker so that slow claims spread over the workers too."""
    size = max(1, min(size, -(-samples // (4 * max(1, workers)))))
    return [(start, min(start + size, samples)) for start in range(0, samples, size)]


def merge(
    claim: Claim, parts: Iterable[ChunkResult], samples: int, seconds: float, seed: int = 0
) -> ClaimResult:
    """A claim's result from its tasks' parts (``samples`` were planned, master ``seed``)."""
    parts = list(parts)
    bests = [p.best for p in parts if p.best is not None]
    best = min(bests, key=lambda b: b[:2]) if bests else None
    errors = [p for p in parts if p.errors]
    first_error = min(errors, key=lambda p: p.start).first_error if errors else None
    error_count = sum(p.errors for p in parts)
    coverage = Coverage(
        Mode.FIXED if claim.fixed else Mode.RANDOM,
        planned=samples,
        decided=sum(p.done for p in parts) - error_count,
        seed=None if claim.fixed else seed,
        by_definition=sum(p.by_definition for p in parts),
        hits=sum(p.failures for p in parts),
        errors=error_count,
    )
    return ClaimResult(
        claim.name,
        claim.title,
        claim.kind,
        coverage,
        None if best is None else best[2],
        seconds,
        claim.expectation,
        first_error,
        claim.sizes,
    )


Progress = Callable[[str, int], None]
"""``progress(claim_name, samples_done_now)``: called as tasks finish."""


def groups(claims: Sequence[Claim]) -> list[tuple[Claim, ...]]:
    """The claims grouped by sample stream (family), in order of first appearance."""
    by_stream: dict[str, list[Claim]] = {}
    for claim in claims:
        by_stream.setdefault(claim.stream, []).append(claim)
    return [tuple(group) for group in by_stream.values()]


Task = tuple[tuple[Claim, ...], int, int, int, int, float | None]
"""A unit of parallel work: ``run_chunk``'s arguments."""


def run_task(task: Task) -> tuple[ChunkResult, ...]:
    """:func:`run_chunk` on one task (the function the workers run)."""
    return run_chunk(*task)


def resolve(claims: Sequence[str | Claim] | None) -> list[Claim]:
    """The claims to run: registry names or :class:`Claim` objects (default: the registry)."""
    chosen = [get_claim(c) if isinstance(c, str) else c for c in (claims or list(CLAIMS))]
    names = [claim.name for claim in chosen]
    if len(set(names)) != len(names):
        twice = sorted({name for name in names if names.count(name) > 1})
        raise ValueError(f"claim names must be distinct: {', '.join(twice)} given twice")
    return chosen


def run_battery(
    names: Sequence[str | Claim] | None = None,
    samples: int = 200,
    seed: int = 0,
    max_rules: int = DEFAULT_MAX_RULES,
    workers: int = 1,
    executor: Executor | str | None = None,
    progress: Progress | None = None,
    time_limit: float | None = None,
) -> list[ClaimResult]:
    """Run the claims (registry names or :class:`Claim` objects; default: every
    registered claim) on ``executor``: an :class:`~reduction_lab.jobs.Executor`, or
    ``None`` (``workers`` local processes) or ``dask://HOST:PORT``. ``time_limit``
    seconds bound the whole run (see the module docstring).

    Claims of one family run together on the same samples; a claim's seconds are the
    group's wall-clock time, shared out in proportion to the time its checks took.
    """
    claims = resolve(names)
    deadline = None if time_limit is None else time.time() + time_limit
    where = executor if isinstance(executor, Executor) else Executor.parse(executor, workers)
    with Pool[Task, tuple[ChunkResult, ...]](where) as pool:
        results = _run_groups(claims, samples, seed, max_rules, pool, progress, deadline)
    order = {claim.name: k for k, claim in enumerate(claims)}
    return sorted(results, key=lambda r: order[r.name])


def _run_groups(
    claims: list[Claim],
    samples: int,
    seed: int,
    max_rules: int,
    pool: Pool[Task, tuple[ChunkResult, ...]],
    progress: Progress | None,
    deadline: float | None,
) -> list[ClaimResult]:
    results = []
    for group in groups(claims):
        names = tuple(claim.name for claim in group)
        count = max(plan(claim, samples) for claim in group)
        start = time.perf_counter()
        parts: dict[str, list[ChunkResult]] = {name: [] for name in names}
        tasks: list[Task] = [
            (group, seed, max_rules, low, high, deadline)
            for low, high in chunks(count, workers=pool.executor.parallelism)
        ]
        for task in pool.map(run_task, tasks, ordered=False):
            for part in task:
                parts[part.claim].append(part)
            if progress:
                progress(names[0], task[0].done * len(names))
        wall = time.perf_counter() - start
        total_busy = sum(p.busy for ps in parts.values() for p in ps) or 1.0
        for claim in group:
            share = sum(p.busy for p in parts[claim.name]) / total_busy
            results.append(merge(claim, parts[claim.name], count, wall * share, seed))
    return results


__all__ = [
    "CHUNK",
    "VERDICT_TEXT",
    "ChunkResult",
    "ClaimResult",
    "Progress",
    "chunks",
    "groups",
    "merge",
    "plan",
    "resolve",
    "run_battery",
    "run_chunk",
]
