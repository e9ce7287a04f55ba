"""The plots of a run: T_ASP per variant, R_exec and GCR per variant with error bars."""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from reduction_lab.evaluation.rows import EvalRow
from reduction_lab.evaluation.store import write_atomic
from reduction_lab.evaluation.tables import VariantSummary
from reduction_lab.planning.variants import Variant


def _save_figure(figure: Any, path: Path) -> None:
    """A PNG written whole or not at all (rendered in memory, then an atomic rename)."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=120)
    write_atomic(path, buffer.getvalue())


def plot(
    rows: Sequence[EvalRow], summaries: Mapping[Variant, VariantSummary], directory: Path
) -> list[Path]:
    """PNG plots: T_ASP per variant, R_exec and GCR per variant with error bars."""
    try:
        import matplotlib
    except ImportError:
        from reduction_lab.extras import Extra, missing_error

        raise missing_error(Extra.EVAL, "the plots", ("matplotlib",)) from None

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    directory.mkdir(parents=True, exist_ok=True)
    written = []
    planned = [v for v in summaries if v.asp]
    if planned:
        figure, axis = plt.subplots(figsize=(7, 4))
        data = [[r.t_asp for r in rows if r.variant == v and r.t_asp is not None] for v in planned]
        axis.boxplot(data, tick_labels=[v.name for v in planned])
        axis.set_yscale("symlog", linthresh=0.1)
        axis.set_ylabel("T_ASP (s)")
        axis.set_title("ASP planning time per variant")
        path = directory / "t_asp.png"
        figure.tight_layout()
        _save_figure(figure, path)
        plt.close(figure)
        written.append(path)
    chosen = list(summaries)
    names = [v.name for v in chosen]
    for key, label, filename in (
        ("r_exec", "R_exec", "r_exec.png"),
        ("gcr", "mean GCR", "gcr.png"),
    ):
        figure, axis = plt.subplots(figsize=(7, 4))
        values = [getattr(summaries[v], key) for v in chosen]
        axis.bar(
            names,
            [100 * m.mean if m.n else 0 for m in values],
            yerr=[100 * m.std if m.n else 0 for m in values],
            capsize=4,
        )
        axis.set_ylabel(f"{label} (%)")
        axis.set_ylim(0, 110)
        axis.set_title(f"{label} per variant (mean ± std)")
        path = directory / filename
        figure.tight_layout()
        _save_figure(figure, path)
        plt.close(figure)
        written.append(path)
    return written
