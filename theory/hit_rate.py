"""How often a claim's samples are counterexamples (or, for an existential claim, witnesses).

The *hit rate* of a claim on a sample stream is the fraction of its samples on which
:meth:`~reduction_lab.theory.base.Claim.evaluate` returns a counterexample; it says how
many samples a run needs: with rate p, a run of n samples misses every hit with
probability (1 − p)^n. :func:`hit_rate` estimates it on the first ``samples`` samples
of the stream ``verify --seed`` draws (the same sample seeds,
:func:`~reduction_lab.theory.base.sample_seed`), with the 95% Wilson score interval
(Wilson 1927; it stays inside [0, 1] and is not empty at 0 hits, unlike the normal
approximation). :func:`first_hit` stops at the first hit, which is how a test asserts
cheaply that a run of a given size finds one. ``sampler`` replaces the claim's own
(the bench compares the structural generator with the directed one this way).

>>> wilson_interval(0, 100)[0], round(wilson_interval(0, 100)[1], 4)
(0.0, 0.037)
>>> rate = hit_rate("loop-admissible-not-safe", 30, seed=0)
>>> rate.samples, 0 <= rate.low <= rate.rate <= rate.high <= 1
(30, True)
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from reduction_lab.theory.base import (
    DEFAULT_MAX_RULES,
    Claim,
    Counterexample,
    Sampler,
    sample_seed,
)
from reduction_lab.theory.claims import get_claim
from reduction_lab.theory.verdicts import wilson


def wilson_interval(hits: int, samples: int) -> tuple[float, float]:
    """The 95% Wilson interval of ``hits / samples`` (:func:`~reduction_lab.theory.verdicts.wilson`,
    the one implementation); (0, 1) when there are no samples."""
    interval = wilson(hits, samples)
    return interval.low, interval.high


@dataclass(frozen=True)
class SampledHits:
    """The hits of a claim on the first ``samples`` samples of a stream."""

    claim: str
    samples: int
    hits: int
    errors: int
    seconds: float
    seed: int

    @property
    def rate(self) -> float:
        return self.hits / self.samples if self.samples else 0.0

    @property
    def low(self) -> float:
        return wilson_interval(self.hits, self.samples)[0]

    @property
    def high(self) -> float:
        return wilson_interval(self.hits, self.samples)[1]

    def miss_probability(self, samples: int) -> float:
        """(1 − p)^n at the interval's low end p: an upper estimate of the chance that a
        run of ``samples`` samples finds no hit."""
        return (1 - self.low) ** samples

    def to_json(self) -> dict[str, object]:
        return {
            "claim": self.claim,
            "samples": self.samples,
            "hits": self.hits,
            "rate": self.rate,
            "wilson_95": [self.low, self.high],
            "errors": self.errors,
            "seconds": round(self.seconds, 3),
            "seed": self.seed,
        }


def _claim(claim: Claim | str) -> Claim:
    return get_claim(claim) if isinstance(claim, str) else claim


def hit_rates(
    claims: Sequence[Claim | str],
    samples: int,
    seed: int = 0,
    max_rules: int = DEFAULT_MAX_RULES,
    samplers: Mapping[str, Sampler] | None = None,
) -> list[SampledHits]:
    """The hit rates of ``claims`` on samples ``0 .. samples-1`` of master seed ``seed``,
    in order. Claims of one stream (family) share each sample, as in a run; ``samplers``
    replaces the sampler of a stream (by its name). A sample whose draw or check raises
    counts as an error of the claim, not a hit; a claim's seconds are its checks' plus
    its share of the draws."""
    resolved = [_claim(c) for c in claims]
    hits = dict.fromkeys((c.name for c in resolved), 0)
    errors = dict.fromkeys(hits, 0)
    seconds = dict.fromkeys(hits, 0.0)
    streams: dict[str, list[Claim]] = {}
    for claim in resolved:
        streams.setdefault(claim.stream, []).append(claim)
    for stream, group in streams.items():
        draw = (samplers or {}).get(stream, group[0].sample)
        for index in range(samples):
            began = time.perf_counter()
            try:
                sample = draw(sample_seed(seed, stream, index), max_rules)
            except Exception:
                for claim in group:
                    errors[claim.name] += 1
                continue
            share = (time.perf_counter() - began) / len(group)
            for claim in group:
                began = time.perf_counter()
                try:
                    hits[claim.name] += claim.evaluate(sample).counterexample is not None
                except Exception:
                    errors[claim.name] += 1
                seconds[claim.name] += time.perf_counter() - began + share
    return [
        SampledHits(c.name, samples, hits[c.name], errors[c.name], seconds[c.name], seed)
        for c in resolved
    ]


def hit_rate(
    claim: Claim | str,
    samples: int,
    seed: int = 0,
    max_rules: int = DEFAULT_MAX_RULES,
    sampler: Sampler | None = None,
) -> SampledHits:
    """The hit rate of one claim (:func:`hit_rates`; ``sampler`` replaces its own)."""
    resolved = _claim(claim)
    samplers = None if sampler is None else {resolved.stream: sampler}
    return hit_rates([resolved], samples, seed, max_rules, samplers)[0]


def first_hit(
    claim: Claim | str,
    samples: int,
    seed: int = 0,
    max_rules: int = DEFAULT_MAX_RULES,
    sampler: Sampler | None = None,
) -> tuple[int, Counterexample] | None:
    """The index and counterexample of the first hit among samples ``0 .. samples-1``
    (``None``: no hit among them), checking no sample after it."""
    resolved = _claim(claim)
    draw = sampler or resolved.sample
    for index in range(samples):
        sample = draw(sample_seed(seed, resolved.stream, index), max_rules)
        found = resolved.evaluate(sample).counterexample
        if found is not None:
            return index, found
    return None
