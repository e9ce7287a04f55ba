"""The paper's tables for a run: the metrics per variant (Tables 1-3 of the CLMASP
paper's Section "Evaluation"), each table with a legend and, where a row is one of the
paper's, the paper's numbers (:mod:`reduction_lab.evaluation.paper`) beside it; rendered
as ``tables.md`` (:func:`tables_markdown`) and in ``report.html``
(:mod:`reduction_lab.evaluation.report`) from the same :class:`Table` records.

A statistic a timeout can move is printed as a bound (``≥``), and a difference or ratio
of two bounds is printed ``n/a (bounds)`` (:func:`metrics.bounded_relative_change`); the
Δ row adds the median of per-instance ratios over the instances both variants solved,
which no timeout moves.
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass

from reduction_lab.evaluation import metrics
from reduction_lab.evaluation import paper as published
from reduction_lab.evaluation.rows import EvalRow
from reduction_lab.planning.status import Ended, Status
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

STANDS_FOR: Mapping[Variant, str] = {
    FULL: "CLMASP-Clingo (the paper's method)",
    NO_SKELETON: "CLMASP without the skeleton plan (ablation)",
    NO_REDUCTION: "CLMASP without the loop-admissible reduction (ablation)",
    NEITHER: "CLMASP without either (ablation)",
    NO_SGR: "CLMASP without SGR (ablation)",
    NO_ASP: "Huang et al. 2022: LLM plan + semantic translation (SGR), no planner",
    NO_SGR_NO_ASP: "the LLM's initial plan executed as written",
}
"""The published method, or the paper's ablation, that each variant stands for."""


@dataclass(frozen=True)
class Table:
    """One table of the outputs: a title, a header, rows of cells, and its legend."""

    title: str
    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    legend: tuple[str, ...]


def ruled_out_before_solving(row: EvalRow) -> bool:
    """The planner rejected the skeleton before any solving: the precheck found a step
    that can never apply, or no step could be grounded. Such a row spends no ASP time
    (``t_asp`` 0); the ablation's records say so in ``ended``."""
    if row.ended is not None:
        return row.ended is Ended.PRECHECK
    return row.status is Status.UNSOLVABLE and row.t_asp == 0


@dataclass(frozen=True)
class VariantSummary:
    """The metrics of one variant over its rows.

    ``t_asp`` and the ``t_*`` estimates cover the runs that reached the solver (not the
    ``ruled_out`` ones), a timeout counted at the budget; ``solved_times`` are the
    measured T_ASP of the solved instances, by instance.
    """

    variant: Variant
    n: int
    r_sol: float
    t_asp: metrics.TimeSummary
    lengths: metrics.LengthStats
    gcr: metrics.MeanStd
    r_exec: metrics.MeanStd
    r_exec_strict: float
    ruled_out: int
    solved: metrics.Rate
    r_exec_rate: metrics.Rate
    whole_plan: metrics.Rate
    t_mean: metrics.Estimate
    t_median: metrics.Estimate
    t_max: metrics.Estimate
    solved_times: tuple[tuple[str, float], ...]

    @property
    def r_sol_estimate(self) -> metrics.Estimate:
        """R_sol, a lower bound of the share solvable at all when some runs timed out."""
        bound = metrics.Bound.LOWER if self.t_asp.timeouts else metrics.Bound.EXACT
        return metrics.Estimate(self.r_sol, bound)


def _bounded(
    values: list[float], cut: list[bool], statistic: Callable[[Sequence[float]], float]
) -> metrics.Estimate:
    if not values:
        return metrics.Estimate(math.nan)
    found = metrics.bounded_statistic(values, cut, statistic)
    bound = metrics.Bound.LOWER if found.lower_bound else metrics.Bound.EXACT
    return metrics.Estimate(found.value, bound)


def summarize(
    rows: Iterable[EvalRow],
    budget: float | None = None,
) -> dict[Variant, VariantSummary]:
    """Per variant: R_sol, T_ASP, L_τf (solved plans), mean GCR and R_exec ± std, and
    the rates with their Wilson intervals."""
    by_variant: dict[Variant, list[EvalRow]] = {}
    for row in rows:
        by_variant.setdefault(row.variant, []).append(row)
    summaries = {}
    for variant in [v for v in VARIANTS if v in by_variant]:
        group = by_variant[variant]
        planned = [r for r in group if r.status is not Status.NO_ASP]
        solved = [r for r in group if r.status in (Status.SOLVED, Status.NO_ASP)]
        ruled_out = [r for r in planned if ruled_out_before_solving(r)]
        # An "error" row (e.g. no skeleton for the instance) is unsolved, but the planner
        # never ran on it, so it has no T_ASP to average; nor has a row ruled out before
        # solving (its 0 s is no solver time).
        timed = [
            (r.t_asp, r.status)
            for r in planned
            if r.t_asp is not None and not ruled_out_before_solving(r)
        ]
        times = metrics.time_summary([t for t, _ in timed], [s for _, s in timed], budget)
        cut = [s is Status.TIMEOUT for _, s in timed]
        values = [
            max(t, budget) if c and budget else t for (t, _), c in zip(timed, cut, strict=True)
        ]
        executed = [r.executed_fraction for r in group if r.executed_fraction is not None]
        whole = [bool(r.executable) for r in group if r.executable is not None]
        summaries[variant] = VariantSummary(
            variant,
            len(group),
            metrics.solvability_rate(r.status for r in planned) if planned else math.nan,
            times,
            metrics.length_stats(r.length for r in solved),
            metrics.mean_std(r.gcr for r in group if r.gcr is not None),
            metrics.mean_std(executed),
            metrics.executable_rate(whole),
            len(ruled_out),
            metrics.rate(r.status is Status.SOLVED for r in planned),
            metrics.rate(executed),
            metrics.rate(whole),
            _bounded(values, cut, statistics.fmean),
            _bounded(values, cut, statistics.median),
            _bounded(values, cut, lambda v: max(v)),
            tuple(
                (r.instance, r.t_asp)
                for r in planned
                if r.status is Status.SOLVED and r.t_asp is not None
            ),
        )
    return summaries


def _pct(value: float) -> str:
    return "n/a" if math.isnan(value) else f"{100 * value:.1f}%"


def _times(s: VariantSummary) -> str:
    if s.t_asp.n == 0:
        return "n/a"
    return f"({s.t_mean.format()} / {s.t_median.format()} / {s.t_max.format()}) s"


def _paper(table: int, metric: published.Metric, chosen: Variant | None) -> str:
    return published.cell(published.numbers(table, metric, chosen))


def median_ratio(full: VariantSummary, other: VariantSummary) -> tuple[float, int]:
    """The median over instances solved by both of ``T_ASP(full) / T_ASP(other)`` (an
    instance where ``other`` took 0 s left out), and how many instances it covers.
    Both times are measured, so no timeout moves it; it covers only the solved."""
    theirs = dict(other.solved_times)
    ratios = [t / theirs[i] for i, t in full.solved_times if theirs.get(i, 0) > 0]
    return (statistics.median(ratios) if ratios else math.nan), len(ratios)


COMMON_LEGEND = (
    "n: the instances (rows) of the variant; every share is over them.",
    "(mean/median/max): the average, median and maximum over the instances.",
    "≥ (the paper's >): a lower bound, because some runs hit the budget (--timeout) and "
    "count at it; 'n/a (bounds)': a difference or ratio of two bounds, which says nothing.",
    "[a, b]: the 95% Wilson interval of a share (for the per-instance R_exec, a "
    "conservative approximation: its values lie in [0, 1]).",
    "paper: the paper's Clingo rows, one number per LLM (Llama-3.1 / GPT-3.5 / GPT-4o), "
    "from real LLMs' plans on 269 instances, runs cut at 2 h (its >2h); this run's "
    "skeletons and budget are its own (the title). Compare which variant is ahead, not the "
    "absolute numbers.",
    "The paper's ± are not standard deviations over instances: a per-instance R_exec that "
    "is about 1 where the instance is solved and 0 where not, with Full's R_sol of 84-94%, "
    "spreads by at least 23-35 points, against the 9-15 it prints. Compare means only.",
    "Not reproduced: the DLV2 rows of Tables 2 and 3 (DLV2 cannot be installed here), and "
    "the baselines ProgPrompt (Singh et al. 2023) and EmbodiedGPT (Mu et al. 2024, a "
    "fine-tuned Llama-3.1), which need a real LLM.",
)


def _table1(s: Mapping[Variant, VariantSummary]) -> Table:
    rows = []
    for method, chosen in (
        (published.Method.HUANG, NO_ASP),
        (published.Method.PROGPROMPT, None),
        (published.Method.EMBODIEDGPT, None),
        (published.Method.CLMASP, FULL),
    ):
        found = {
            metric: published.cell(published.numbers(1, metric, chosen, method=method))
            for metric in (published.Metric.GCR, published.Metric.R_EXEC)
        }
        here = s.get(chosen) if chosen is not None else None
        name = "CLMASP-Clingo (ours)" if method is published.Method.CLMASP else method.value
        if here is None:
            reason = "needs a real LLM" if method in published.NEEDS_REAL_LLM else "not run"
            cells = (chosen.name if chosen else "–", "–", f"not run ({reason})", "–")
        else:
            cells = (here.variant.name, str(here.n), here.gcr.percent(), here.r_exec.percent())
        rows.append((name, *cells, found[published.Metric.GCR], found[published.Metric.R_EXEC]))
    legend = (
        "Huang et al. 2022 (an LLM's plan, each step translated to an admissible action) is "
        "-ASP here: SGR's skeleton executed as the plan.",
        "mean GCR and R_exec: mean ± standard deviation over instances, as the paper prints.",
    )
    header = ("method", "variant", "n", "mean GCR", "R_exec", "paper mean GCR", "paper R_exec")
    return Table("Table 1: CLMASP against the published baselines", header, tuple(rows), legend)


def _table2(s: Mapping[Variant, VariantSummary]) -> Table:
    m = published.Metric
    rows: list[tuple[str, ...]] = []
    for v in (NEITHER, NO_REDUCTION, NO_SKELETON, FULL):
        if v not in s:
            continue
        x = s[v]
        rows.append(
            (
                v.name,
                STANDS_FOR[v],
                str(x.n),
                str(x.ruled_out),
                str(x.t_asp.timeouts),
                _times(x),
                _paper(2, m.T_ASP, v),
                x.solved.format(x.r_sol_estimate.bound),
                _paper(2, m.R_SOL, v),
                x.lengths.format(),
                _paper(2, m.LENGTH, v),
            )
        )
    if FULL in s and NO_SKELETON in s:
        full, ablated = s[FULL], s[NO_SKELETON]
        change = metrics.bounded_relative_change(full.t_mean, ablated.t_mean)
        ratio, k = median_ratio(full, ablated)
        ratio_text = "n/a" if math.isnan(ratio) else f"{ratio:.2f}"
        delta_t = (
            f"{change.format(1, percent=True, signed=True)}; median ratio {ratio_text} (k={k})"
        )
        delta_r = metrics.bounded_difference(full.r_sol_estimate, ablated.r_sol_estimate)
        rows.append(
            (
                "Δ full vs -S",
                "",
                "",
                "",
                "",
                delta_t,
                _paper(2, m.DELTA_T, None),
                delta_r.format(1, "pp", percent=True, signed=True),
                _paper(2, m.DELTA_R, None),
                "",
                "",
            )
        )
    legend = (
        "T_ASP: grounding plus solving, in seconds, over the runs that reached the solver; "
        "a timeout counts at the budget. 'ruled out': rejected before solving (a skeleton "
        "step that can never apply, or none grounded), counted apart, not as 0 s.",
        "R_sol: solved within the budget; with timeouts, the share solvable at all is at "
        "least that (≥).",
        "L_τf: the length of the final plans of the solved instances (mean/median/max).",
        "Δ T_ASP: the paper's (Full - (-S)) / (-S) of the means; of two bounds it is "
        "'n/a (bounds)'. 'median ratio': the median over the k instances solved by both of "
        "T_ASP(full) / T_ASP(-S), measured times only (it leaves out the unsolved).",
        "Δ R_sol: Full's R_sol minus -S's, in percentage points (pp), as the paper's Δ.",
    )
    header = (
        "variant",
        "stands for",
        "n",
        "ruled out",
        "timeouts",
        "T_ASP (mean/median/max)",
        "paper T_ASP",
        "R_sol",
        "paper R_sol",
        "L_τf (mean/median/max)",
        "paper L_τf",
    )
    return Table(
        "Table 2: skeleton plan and loop-admissible reduction", header, tuple(rows), legend
    )


def _table3(s: Mapping[Variant, VariantSummary]) -> Table:
    m = published.Metric
    rows = []
    for v in (NO_SGR_NO_ASP, NO_ASP, NO_SGR, FULL):
        if v not in s:
            continue
        x = s[v]
        rows.append(
            (
                v.name,
                STANDS_FOR[v],
                str(x.n),
                x.gcr.percent(),
                _paper(3, m.GCR, v),
                x.r_exec.percent(),
                x.r_exec_rate.format(),
                _paper(3, m.R_EXEC, v),
                x.whole_plan.format(),
            )
        )
    legend = (
        "R_exec of an instance: the share of its plan the simulator executes before the first "
        "rejected line (no plan: 0); 'whole plan': the share of instances whose plan executes "
        "completely. Both with their Wilson interval; mean ± std as the paper prints.",
        "mean GCR: the goal condition recall (the paper's formula), mean ± std over instances.",
        "-SGR and Full compare with the paper's (Clingo)-SGR and (Clingo) Full columns.",
    )
    header = (
        "variant",
        "stands for",
        "n",
        "mean GCR",
        "paper mean GCR",
        "R_exec (mean ± std)",
        "R_exec [95%]",
        "paper R_exec",
        "R_exec whole plan [95%]",
    )
    return Table("Table 3: SGR and ASP solving", header, tuple(rows), legend)


def _every(s: Mapping[Variant, VariantSummary]) -> Table:
    rows = []
    for v, x in s.items():
        rows.append(
            (
                v.name,
                str(x.n),
                x.solved.format(x.r_sol_estimate.bound) if x.solved.n else "n/a",
                _times(x),
                str(x.t_asp.timeouts),
                str(x.ruled_out),
                x.lengths.format(),
                x.gcr.percent(),
                x.r_exec.percent(),
                x.whole_plan.format(),
            )
        )
    header = (
        "variant",
        "n",
        "R_sol",
        "T_ASP (mean/median/max)",
        "timeouts",
        "ruled out",
        "L_τf (mean/median/max)",
        "mean GCR",
        "R_exec",
        "R_exec whole plan",
    )
    legend = ("-ASP and -SGR-ASP run no planner: no R_sol or T_ASP; L_τf is their plan's.",)
    return Table("Every variant", header, tuple(rows), legend)


def tables(summaries: Mapping[Variant, VariantSummary]) -> tuple[Table, ...]:
    """Tables 1-3 and one of every variant, each with its legend."""
    return _table1(summaries), _table2(summaries), _table3(summaries), _every(summaries)


def tables_markdown(summaries: Mapping[Variant, VariantSummary], title: str) -> str:
    """The paper's three tables and one of every variant, for this run, each with its
    legend (the legend common to all at the end)."""
    out = [f"# {title}", ""]
    for table in tables(summaries):
        out += [f"## {table.title}", ""]
        out.append("| " + " | ".join(table.header) + " |")
        out.append("| " + " | ".join("---" for _ in table.header) + " |")
        out += ["| " + " | ".join(row) + " |" for row in table.rows]
        out += ["", *(f"- {line}" for line in table.legend), ""]
    out += ["## Legend", "", *(f"- {line}" for line in COMMON_LEGEND)]
    return "\n".join(out) + "\n"
