"""Interval estimates shared by the theory battery and the evaluation: a binomial
proportion with its 95% Wilson score interval (Wilson 1927).

>>> rate = wilson(14, 1000)
>>> (rate.hits, rate.trials, round(rate.low, 4), round(rate.high, 4))
(14, 1000, 0.0084, 0.0234)
>>> wilson(0, 0)
HitRate(hits=0, trials=0, low=0.0, high=1.0)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

Z_95 = 1.959963984540054
"""The two-sided 95% quantile of the standard normal distribution."""


@dataclass(frozen=True)
class HitRate:
    """Hits (counterexamples or witnesses) per decided input, with a 95% Wilson interval."""

    hits: int
    trials: int
    low: float
    high: float

    @property
    def estimate(self) -> float:
        return self.hits / self.trials if self.trials else 0.0

    def to_json(self) -> dict[str, object]:
        return {
            "hits": self.hits,
            "trials": self.trials,
            "estimate": round(self.estimate, 6),
            "wilson_95": [round(self.low, 6), round(self.high, 6)],
        }


def wilson_bounds(hits: float, trials: int, z: float = Z_95) -> tuple[float, float]:
    """The Wilson score interval of ``hits / trials``; ``hits`` may be a sum of values in
    [0, 1] (their variance is at most that of 0/1 outcomes with the same mean, so the
    interval is then a conservative approximation). (0, 1) when there are no trials."""
    if not 0 <= hits <= trials:
        raise ValueError(f"hits must be between 0 and trials, got {hits} of {trials}")
    if trials == 0:
        return 0.0, 1.0
    p = hits / trials
    denominator = 1 + z * z / trials
    centre = (p + z * z / (2 * trials)) / denominator
    half = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / denominator
    low = 0.0 if hits == 0 else max(0.0, centre - half)  # exact at the ends, not 1e-18
    high = 1.0 if hits == trials else min(1.0, centre + half)
    return low, high


def wilson(hits: int, trials: int, z: float = Z_95) -> HitRate:
    """The Wilson score interval of a binomial proportion (Wilson 1927): unlike the normal
    approximation it stays inside [0, 1] and is informative at 0 hits (the upper bound
    says how rare a counterexample the sampler could have missed)."""
    low, high = wilson_bounds(hits, trials, z)
    return HitRate(hits, trials, low, high)


__all__ = ["Z_95", "HitRate", "wilson", "wilson_bounds"]
