"""``report.html``: a run's tables and plots in one self-contained page (the tables as
HTML tables with their legends, the plots as base64 PNG images; no network, no external
CSS or JavaScript), written by ``reduction-lab eval`` beside ``tables.md``."""

from __future__ import annotations

import base64
import html
from collections.abc import Mapping, Sequence
from pathlib import Path

from reduction_lab.evaluation.tables import COMMON_LEGEND, Table

STYLE = (
    "body{font-family:sans-serif;max-width:80em;margin:1em auto;padding:0 1em}"
    "table{border-collapse:collapse;margin:0.5em 0}"
    "th,td{border:1px solid #bbb;padding:0.2em 0.5em;font-size:0.9em;text-align:left}"
    "th{background:#eee}img{max-width:100%}"
)


def _table(table: Table) -> list[str]:
    e = html.escape
    out = [f"<h2>{e(table.title)}</h2>", "<table>"]
    out.append("<tr>" + "".join(f"<th>{e(h)}</th>" for h in table.header) + "</tr>")
    for row in table.rows:
        out.append("<tr>" + "".join(f"<td>{e(c)}</td>" for c in row) + "</tr>")
    out.append("</table>")
    out += ["<ul>", *(f"<li>{e(line)}</li>" for line in table.legend), "</ul>"]
    return out


def report_html(title: str, tables: Sequence[Table], images: Mapping[str, bytes]) -> str:
    """The page: ``tables`` in order, then each PNG of ``images`` (by name) embedded."""
    e = html.escape
    out = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        f"<title>{e(title)}</title><style>{STYLE}</style></head><body>",
        f"<h1>{e(title)}</h1>",
    ]
    for table in tables:
        out += _table(table)
    out += ["<h2>Legend</h2>", "<ul>", *(f"<li>{e(x)}</li>" for x in COMMON_LEGEND), "</ul>"]
    out.append("<h2>Plots</h2>")
    for name, data in images.items():
        encoded = base64.b64encode(data).decode("ascii")
        out.append(
            f'<figure><img alt="{e(name)}" src="data:image/png;base64,{encoded}">'
            f"<figcaption>{e(name)}</figcaption></figure>"
        )
    out.append("</body></html>")
    return "\n".join(out) + "\n"


def write_report(path: Path, title: str, tables: Sequence[Table], plots: Sequence[Path]) -> Path:
    """``report.html`` of ``tables`` and the PNG files ``plots``, written whole or not at
    all."""
    from reduction_lab.evaluation.store import write_atomic

    images = {p.name: p.read_bytes() for p in plots}
    write_atomic(path, report_html(title, tables, images))
    return path
