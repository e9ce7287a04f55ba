"""The plots of a run, each a pure function computing its series and a thin draw
function (matplotlib, imported when drawing):

- ``t_asp.png``: T_ASP as the fraction of instances solved by each time (one curve per
  variant, log time axis), with n, the budget, and the instances ruled out before
  solving and the timeouts counted apart in the legend (never drawn as times);
- ``r_exec.png``: R_sol, R_exec and whole-plan R_exec per variant, bars with their 95%
  Wilson interval (:func:`reduction_lab.statistics.wilson_bounds`) and n;
- ``gcr.png``: the distribution of GCR per variant (a box per variant, within [0, 1]).
"""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from reduction_lab.evaluation import metrics
from reduction_lab.evaluation.rows import EvalRow
from reduction_lab.evaluation.store import write_atomic
from reduction_lab.evaluation.tables import VariantSummary, ruled_out_before_solving
from reduction_lab.planning.status import Status
from reduction_lab.planning.variants import VARIANTS, Variant

FLOOR = 1e-3
"""The smallest time drawn on the log axis (s): a solved T_ASP below it is drawn at it."""


@dataclass(frozen=True)
class SolvedCurve:
    """The fraction of a variant's ``n`` instances solved by each time: ``times`` are the
    sorted T_ASP of the solved ones; ``ruled_out`` (before solving), ``timeouts`` and the
    other unsolved ones never reach the curve, which ends at R_sol."""

    variant: Variant
    n: int
    times: tuple[float, ...]
    ruled_out: int
    timeouts: int

    def steps(self) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """The curve's corners: (time, fraction solved by then), from (FLOOR, 0)."""
        xs = (FLOOR, *(max(t, FLOOR) for t in self.times))
        ys = (0.0, *((i + 1) / self.n for i in range(len(self.times))))
        return xs, ys

    def label(self) -> str:
        return (
            f"{self.variant.name} (n={self.n}; {self.ruled_out} ruled out before solving, "
            f"{self.timeouts} timeouts)"
        )


def solved_curves(rows: Sequence[EvalRow]) -> tuple[SolvedCurve, ...]:
    """One curve per variant that runs the planner, in the order of the paper's tables."""
    curves = []
    for variant in VARIANTS:
        group = [r for r in rows if r.variant == variant and r.status is not Status.NO_ASP]
        if not variant.asp or not group:
            continue
        times = sorted(r.t_asp for r in group if r.status is Status.SOLVED and r.t_asp is not None)
        ruled_out = sum(1 for r in group if ruled_out_before_solving(r))
        timeouts = sum(1 for r in group if r.status is Status.TIMEOUT)
        curves.append(SolvedCurve(variant, len(group), tuple(times), ruled_out, timeouts))
    return tuple(curves)


@dataclass(frozen=True)
class RateBar:
    """One bar: a rate of a variant with its Wilson interval."""

    variant: Variant
    metric: str
    rate: metrics.Rate


RATE_METRICS = ("R_sol", "R_exec", "R_exec whole plan")


def rate_bars(summaries: Mapping[Variant, VariantSummary]) -> tuple[RateBar, ...]:
    """R_sol (variants that plan), R_exec and whole-plan R_exec (where simulated)."""
    bars = []
    for variant, s in summaries.items():
        for metric, found in zip(
            RATE_METRICS, (s.solved, s.r_exec_rate, s.whole_plan), strict=True
        ):
            if found.n:
                bars.append(RateBar(variant, metric, found))
    return tuple(bars)


def gcr_values(rows: Sequence[EvalRow]) -> dict[Variant, tuple[float, ...]]:
    """The GCR of every instance, per variant (sorted), where the simulator ran."""
    found: dict[Variant, list[float]] = {}
    for variant in VARIANTS:
        values = [r.gcr for r in rows if r.variant == variant and r.gcr is not None]
        if values:
            found[variant] = values
    return {v: tuple(sorted(values)) for v, values in found.items()}


def _save_figure(figure: Any, path: Path) -> None:
    """A PNG written whole or not at all (rendered in memory, then an atomic rename);
    no timestamp in it, so the same rows give the same bytes."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=120, metadata={"Software": None})
    write_atomic(path, buffer.getvalue())


def draw_t_asp(axis: Any, curves: Sequence[SolvedCurve], budget: float | None) -> None:
    for curve in curves:
        xs, ys = curve.steps()
        axis.step(xs, ys, where="post", label=curve.label())
    if budget is not None:
        axis.axvline(budget, color="grey", linestyle=":", label=f"budget (--timeout) {budget:g} s")
    axis.set_xscale("log")
    axis.set_xlabel(f"T_ASP (s, log scale; below {FLOOR:g} s drawn at it)")
    axis.set_ylabel("fraction of instances solved by then")
    axis.set_ylim(0, 1)
    axis.set_title("T_ASP: instances solved within each time")
    axis.grid(True, which="both", alpha=0.3)
    axis.legend(loc="lower right", fontsize="small")


def draw_rates(axis: Any, bars: Sequence[RateBar]) -> None:
    chosen = list(dict.fromkeys(b.variant for b in bars))
    width = 0.8 / len(RATE_METRICS)
    for k, metric in enumerate(RATE_METRICS):
        mine = [b for b in bars if b.metric == metric]
        xs = [chosen.index(b.variant) + (k - 1) * width for b in mine]
        values = [100 * b.rate.value for b in mine]
        below = [100 * (b.rate.value - b.rate.low) for b in mine]
        above = [100 * (b.rate.high - b.rate.value) for b in mine]
        axis.bar(xs, values, width, yerr=[below, above], capsize=3, label=metric)
    ns: dict[Variant, int] = {}
    for b in bars:
        ns[b.variant] = max(ns.get(b.variant, 0), b.rate.n)
    axis.set_xticks(range(len(chosen)), [f"{v.name}\nn={ns[v]}" for v in chosen])
    axis.set_ylabel("% of instances (95% Wilson interval)")
    axis.set_ylim(0, 100)
    axis.set_title("Rates per variant")
    axis.legend(loc="upper right", fontsize="small")


def draw_gcr(axis: Any, values: Mapping[Variant, Sequence[float]]) -> None:
    chosen = list(values)
    if not chosen:
        axis.text(0.5, 0.5, "no GCR: the simulator did not run", ha="center")
    else:
        axis.boxplot([list(values[v]) for v in chosen], showmeans=True)
        ticks = [f"{v.name}\nn={len(values[v])}" for v in chosen]
        axis.set_xticks(range(1, len(chosen) + 1), ticks)
    axis.set_ylabel("GCR per instance (triangle: mean)")
    axis.set_ylim(0, 1)
    axis.set_title("GCR per variant")


def plot(
    rows: Sequence[EvalRow],
    summaries: Mapping[Variant, VariantSummary],
    directory: Path,
    budget: float | None = None,
) -> list[Path]:
    """The PNG plots of a run (see the module); ``budget`` is its ``--timeout``."""
    try:
        import matplotlib
    except ImportError:
        from reduction_lab.extras import Extra, missing_error

        raise missing_error(Extra.EVAL, "the plots", ("matplotlib",)) from None

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    directory.mkdir(parents=True, exist_ok=True)
    written = []
    curves = solved_curves(rows)
    bars = rate_bars(summaries)
    gcr = gcr_values(rows)
    for filename, ready, draw in (
        ("t_asp.png", bool(curves), lambda axis: draw_t_asp(axis, curves, budget)),
        ("r_exec.png", True, lambda axis: draw_rates(axis, bars)),
        ("gcr.png", True, lambda axis: draw_gcr(axis, gcr)),
    ):
        if not ready:
            continue
        figure, axis = plt.subplots(figsize=(8, 4.5))
        draw(axis)
        figure.tight_layout()
        path = directory / filename
        _save_figure(figure, path)
        plt.close(figure)
        written.append(path)
    return written
