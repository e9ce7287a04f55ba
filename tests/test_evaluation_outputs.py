"""eval's outputs from rows made by hand: the T_ASP curve's series, the rates' Wilson
intervals, the tables' legends and paper column, no change of two bounds printed as a
fact, and report.html with every table and image."""

from __future__ import annotations

import base64
import binascii
from html.parser import HTMLParser
from pathlib import Path

import pytest

from reduction_lab.evaluation import paper
from reduction_lab.evaluation.plots import FLOOR, plot, rate_bars, solved_curves
from reduction_lab.evaluation.report import write_report
from reduction_lab.evaluation.rows import EvalRow
from reduction_lab.evaluation.tables import summarize, tables, tables_markdown
from reduction_lab.planning.status import Status
from reduction_lab.planning.variants import FULL, NO_ASP, NO_SKELETON, Variant

BUDGET = 10.0


def _row(name: str, variant: Variant, status: Status, t: float | None, ok: bool) -> EvalRow:
    plan = ("[WALK] <sink> (1)",) if status in (Status.SOLVED, Status.NO_ASP) else ()
    return EvalRow(
        name, variant, status, plan, t, len(plan), "",
        executable=ok, executed_fraction=1.0 if ok else 0.0, gcr=1.0 if ok else 0.25,
    )  # fmt: skip


def _rows() -> list[EvalRow]:
    full = [
        _row("a", FULL, Status.SOLVED, 0.5, True),
        _row("b", FULL, Status.SOLVED, 2.0, True),
        _row("c", FULL, Status.TIMEOUT, 10.3, False),  # past the budget: a bound
        _row("d", FULL, Status.UNSOLVABLE, 0.0, False),  # the precheck's rejection
    ]
    ablated = [
        _row("a", NO_SKELETON, Status.SOLVED, 0.25, True),
        _row("b", NO_SKELETON, Status.TIMEOUT, 10.1, False),
        _row("c", NO_SKELETON, Status.SOLVED, 0.0, True),  # under the axis's floor
        _row("d", NO_SKELETON, Status.SOLVED, 1.0, True),
    ]
    return [*full, *ablated, _row("a", NO_ASP, Status.NO_ASP, None, False)]


def test_the_curve_counts_solved_instances_and_keeps_the_others_apart() -> None:
    curves = {c.variant: c for c in solved_curves(_rows())}
    assert set(curves) == {FULL, NO_SKELETON}  # -ASP plans nothing
    full = curves[FULL]
    assert (full.n, full.times, full.ruled_out, full.timeouts) == (4, (0.5, 2.0), 1, 1)
    xs, ys = full.steps()
    assert xs == (FLOOR, 0.5, 2.0) and ys == (0.0, 0.25, 0.5)  # ends at R_sol
    assert "n=4; 1 ruled out before solving, 1 timeouts" in full.label()
    xs, ys = curves[NO_SKELETON].steps()
    assert xs[1] == FLOOR and ys[-1] == 0.75  # a 0 s solve drawn at the floor


def test_rates_have_wilson_intervals_inside_0_1() -> None:
    bars = rate_bars(summarize(_rows(), BUDGET))
    assert {b.metric for b in bars} == {"R_sol", "R_exec", "R_exec whole plan"}
    for bar in bars:
        assert 0.0 <= bar.rate.low <= bar.rate.value <= bar.rate.high <= 1.0
    all_solved = next(b for b in bars if b.variant == NO_ASP and b.metric == "R_exec")
    assert all_solved.rate.value == 0.0 and all_solved.rate.low == 0.0 < all_solved.rate.high


def test_tables_print_bounds_legends_and_the_papers_numbers() -> None:
    summary = summarize(_rows(), BUDGET)
    assert summary[FULL].ruled_out == 1 and summary[FULL].t_asp.n == 3  # 0 s left out
    text = tables_markdown(summary, "t")
    for line in ("(mean/median/max)", "≥ (the paper's >)", "Δ T_ASP", "n: the instances"):
        assert line in text
    assert "DLV2 cannot be installed" in text and "need a real LLM" in text
    assert "Huang et al. 2022" in text and "ProgPrompt" in text
    # Full's mean and max are bounds, its median is not (the timeout lies above it).
    assert "(≥ 4.27 / 2.00 / ≥ 10.30) s" in text
    table2 = tables(summary)[1]
    delta = next(r for r in table2.rows if r[0].startswith("Δ"))
    assert delta[5].startswith("n/a (bounds)")  # both means are lower bounds
    assert "median ratio 2.00 (k=1)" in delta[5]  # instance a: 0.5 / 0.25
    assert "%" not in delta[5]
    full = next(r for r in table2.rows if r[0] == "full")
    assert full[6] == "4.16s / 4.63s / 11.20s (Llama-3.1 / GPT-3.5 / GPT-4o)"
    assert full[7].startswith("≥ 50.0% [")  # R_sol with a timeout: a lower bound


def test_the_paper_module_holds_every_table() -> None:
    assert {n.table for n in paper.PAPER} == {1, 2, 3}
    assert len([n for n in paper.PAPER if n.table == 2]) == 6 * 12
    assert [n.text for n in paper.numbers(3, paper.Metric.R_EXEC, FULL)] == [
        "81.04 ± 15.36%", "89.59 ± 9.33%", "86.99 ± 11.32%",
    ]  # fmt: skip
    dlv2 = paper.numbers(3, paper.Metric.R_EXEC, FULL, solver=paper.Solver.DLV2)
    assert dlv2[0].text == "62.45 ± 23.45%"


class _Page(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.images: list[str] = []
        self.tables = 0
        self.links: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        found = dict(attrs)
        if tag == "img":
            self.images.append(found.get("src") or "")
        elif tag == "table":
            self.tables += 1
        elif tag in ("link", "script"):
            self.links.append(tag)


def test_the_report_embeds_every_table_and_plot(tmp_path: Path) -> None:
    pytest.importorskip("matplotlib")
    rows = _rows()
    summary = summarize(rows, BUDGET)
    plots = plot(rows, summary, tmp_path / "plots", BUDGET)
    assert [p.name for p in plots] == ["t_asp.png", "r_exec.png", "gcr.png"]
    again = plot(rows, summary, tmp_path / "again", BUDGET)
    assert [p.read_bytes() for p in again] == [p.read_bytes() for p in plots]  # deterministic
    path = write_report(tmp_path / "report.html", "t", tables(summary), plots)
    page = _Page()
    page.feed(path.read_text(encoding="utf-8"))
    assert page.tables == len(tables(summary)) and page.links == []
    assert len(page.images) == len(plots)
    for src, png in zip(page.images, plots, strict=True):
        assert src.startswith("data:image/png;base64,")
        try:
            data = base64.b64decode(src.split(",", 1)[1], validate=True)
        except binascii.Error:
            pytest.fail("an image does not decode")
        assert data == png.read_bytes() and data.startswith(b"\x89PNG")
