"""The paper's tables for a run: the metrics per variant (Tables 1-3 of the CLMASP
paper's Section "Evaluation") and ``tables.md``."""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from reduction_lab.evaluation import metrics
from reduction_lab.evaluation.rows import EvalRow
from reduction_lab.planning.status import Status
from reduction_lab.planning.variants import (
    FULL,
    NEITHER,
    NO_ASP,
    NO_REDUCTION,
    NO_SGR,
    NO_SGR_NO_ASP,
    NO_SKELETON,
    VARIANTS,
    Variant,
)


@dataclass(frozen=True)
class VariantSummary:
    """The metrics of one variant over its rows."""

    variant: Variant
    n: int
    r_sol: float
    t_asp: metrics.TimeSummary
    lengths: metrics.LengthStats
    gcr: metrics.MeanStd
    r_exec: metrics.MeanStd
    r_exec_strict: float


def summarize(
    rows: Iterable[EvalRow],
    budget: float | None = None,
) -> dict[Variant, VariantSummary]:
    """Per variant: R_sol, T_ASP, L_τf (solved plans), mean GCR and R_exec ± std."""
    by_variant: dict[Variant, list[EvalRow]] = {}
    for row in rows:
        by_variant.setdefault(row.variant, []).append(row)
    summaries = {}
    for variant in [v for v in VARIANTS if v in by_variant]:
        group = by_variant[variant]
        planned = [r for r in group if r.status is not Status.NO_ASP]
        solved = [r for r in group if r.status in (Status.SOLVED, Status.NO_ASP)]
        # An "error" row (e.g. no skeleton for the instance) is unsolved, but the planner
        # never ran on it, so it has no T_ASP to average.
        timed = [(r.t_asp, r.status) for r in planned if r.t_asp is not None]
        summaries[variant] = VariantSummary(
            variant,
            len(group),
            metrics.solvability_rate(r.status for r in planned) if planned else math.nan,
            metrics.time_summary([t for t, _ in timed], [s for _, s in timed], budget),
            metrics.length_stats(r.length for r in solved),
            metrics.mean_std(r.gcr for r in group if r.gcr is not None),
            metrics.mean_std(r.executed_fraction for r in group if r.executed_fraction is not None),
            metrics.executable_rate(bool(r.executable) for r in group if r.executable is not None),
        )
    return summaries


def _pct(value: float) -> str:
    return "n/a" if math.isnan(value) else f"{100 * value:.1f}%"


def tables_markdown(summaries: Mapping[Variant, VariantSummary], title: str) -> str:
    """The paper's three tables, laid out as in the paper, for this run."""
    s = summaries
    out = [f"# {title}", ""]
    out += [
        "## Table 1: CLMASP (Full)",
        "",
        "| Method | skeletons | mean GCR | R_exec |",
        "| --- | --- | --- | --- |",
    ]
    if FULL in s:
        out.append(
            f"| CLMASP-Clingo (ours) | this run | {s[FULL].gcr.percent()} | "
            f"{s[FULL].r_exec.percent()} |"
        )
    out += [
        "",
        "## Table 2: skeleton plan and loop-admissible reduction",
        "",
        "| T_ASP -S-R | -R | -S | Full | Δ | R_sol -S-R | -R | -S | Full | Δ | L_τf -S | Full |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    cells = []
    for v in (NEITHER, NO_REDUCTION, NO_SKELETON, FULL):
        cells.append(s[v].t_asp.format() if v in s else "–")
    delta_t = (
        f"{100 * metrics.relative_change(s[FULL].t_asp.mean, s[NO_SKELETON].t_asp.mean):+.1f}%"
        if FULL in s and NO_SKELETON in s
        else "–"
    )
    cells.append(delta_t)
    for v in (NEITHER, NO_REDUCTION, NO_SKELETON, FULL):
        cells.append(_pct(s[v].r_sol) if v in s else "–")
    delta_r = (
        f"{100 * (s[FULL].r_sol - s[NO_SKELETON].r_sol):+.1f}%"
        if FULL in s and NO_SKELETON in s
        else "–"
    )
    cells.append(delta_r)
    for v in (NO_SKELETON, FULL):
        cells.append(s[v].lengths.format() if v in s else "–")
    out.append("| " + " | ".join(cells) + " |")
    out += [
        "",
        "## Table 3: SGR and ASP solving",
        "",
        "| | -SGR-ASP | -ASP | -SGR | Full |",
        "| --- | --- | --- | --- | --- |",
    ]
    order = (NO_SGR_NO_ASP, NO_ASP, NO_SGR, FULL)
    out.append(
        "| mean GCR | " + " | ".join(s[v].gcr.percent() if v in s else "–" for v in order) + " |"
    )
    out.append(
        "| R_exec | " + " | ".join(s[v].r_exec.percent() if v in s else "–" for v in order) + " |"
    )
    out += [
        "",
        "## Every variant",
        "",
        "| variant | rows | R_sol | T_ASP mean | T_ASP median | timeouts | L_τf | "
        "mean GCR | R_exec | R_exec (whole plan) |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for v, summary in s.items():
        t = summary.t_asp
        out.append(
            f"| {v.name} | {summary.n} | {_pct(summary.r_sol)} | {t.format()} | "
            f"{'n/a' if t.n == 0 else f'{t.median:.2f}s'} | {t.timeouts} | "
            f"{summary.lengths.format()} | {summary.gcr.percent()} | "
            f"{summary.r_exec.percent()} | {_pct(summary.r_exec_strict)} |"
        )
    return "\n".join(out) + "\n"
