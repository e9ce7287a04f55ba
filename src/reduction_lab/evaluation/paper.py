"""The CLMASP paper's published numbers (IJCAI 2025, Section "Evaluation", Tables 1-3),
one record per printed cell, so that ``tables.md`` can set a run beside them.

Table 1 compares CLMASP-Clingo with published baselines; Table 2 ablates the skeleton
plan and the loop-admissible reduction (clingo and DLV2); Table 3 ablates SGR and ASP
solving. Every number below is the paper's text as printed (``>2h`` included).

>>> [n.text for n in numbers(2, Metric.T_ASP, FULL)]
['4.16s', '4.63s', '11.20s']
>>> numbers(1, Metric.GCR, NO_ASP)[0].method.value
'Huang et al. 2022 (LLM plan + semantic translation)'
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from reduction_lab.planning.variants import (
    FULL,
    NEITHER,
    NO_ASP,
    NO_REDUCTION,
    NO_SGR,
    NO_SGR_NO_ASP,
    NO_SKELETON,
    Variant,
)


class Solver(StrEnum):
    CLINGO = "Clingo"
    DLV2 = "DLV2"  # not installable here: its rows are shown, never reproduced


class Model(StrEnum):
    """The LLM that wrote the initial plans."""

    LLAMA = "Llama-3.1"
    GPT35 = "GPT-3.5"
    GPT4O = "GPT-4o"


class Metric(StrEnum):
    T_ASP = "T_ASP"
    R_SOL = "R_sol"
    LENGTH = "L_τf"
    DELTA_T = "Δ T_ASP"
    DELTA_R = "Δ R_sol"
    GCR = "mean GCR"
    R_EXEC = "R_exec"


class Method(StrEnum):
    """The published methods of the paper's tables."""

    HUANG = "Huang et al. 2022 (LLM plan + semantic translation)"
    PROGPROMPT = "ProgPrompt (Singh et al. 2023)"
    EMBODIEDGPT = "EmbodiedGPT (Mu et al. 2024, fine-tuned LLM)"
    CLMASP = "CLMASP"


NEEDS_REAL_LLM: tuple[Method, ...] = (Method.PROGPROMPT, Method.EMBODIEDGPT)
"""Baselines with no variant here: they are their own LLM pipelines (ProgPrompt's
programmatic prompts; EmbodiedGPT's fine-tuned Llama-3.1), so they need a real LLM."""


@dataclass(frozen=True)
class PaperNumber:
    """One printed cell: its table, row and column as the paper labels them, and the
    variant of :mod:`reduction_lab.planning.variants` it corresponds to (if any)."""

    table: int
    row: str
    column: str
    metric: Metric
    model: Model
    text: str
    method: Method = Method.CLMASP
    variant: Variant | None = None
    solver: Solver | None = None


MODELS = (Model.LLAMA, Model.GPT35, Model.GPT4O)

_TABLE1: tuple[tuple[Method, Variant | None, Model, str, str], ...] = (
    (Method.HUANG, NO_ASP, Model.GPT35, "6.27 ± 3.79%", "9.29 ± 8.43%"),
    (Method.HUANG, NO_ASP, Model.GPT4O, "9.94 ± 6.10%", "11.90 ± 10.48%"),
    (Method.PROGPROMPT, None, Model.GPT35, "20.42 ± 6.02%", "16.67 ± 9.60%"),
    (Method.PROGPROMPT, None, Model.GPT4O, "21.70 ± 8.04%", "13.75 ± 11.86%"),
    (Method.EMBODIEDGPT, None, Model.LLAMA, "26.73 ± 8.07%", "32.71 ± 22.01%"),
    (Method.CLMASP, FULL, Model.LLAMA, "13.69 ± 4.09%", "81.04 ± 15.36%"),
    (Method.CLMASP, FULL, Model.GPT35, "37.07 ± 9.72%", "89.59 ± 9.33%"),
    (Method.CLMASP, FULL, Model.GPT4O, "41.90 ± 10.75%", "86.99 ± 11.32%"),
)

_T2_COLUMNS = (
    (Metric.T_ASP, "-S-R", NEITHER),
    (Metric.T_ASP, "-R", NO_REDUCTION),
    (Metric.T_ASP, "-S", NO_SKELETON),
    (Metric.T_ASP, "Full", FULL),
    (Metric.DELTA_T, "Δ", None),
    (Metric.R_SOL, "-S-R", NEITHER),
    (Metric.R_SOL, "-R", NO_REDUCTION),
    (Metric.R_SOL, "-S", NO_SKELETON),
    (Metric.R_SOL, "Full", FULL),
    (Metric.DELTA_R, "Δ", None),
    (Metric.LENGTH, "-S", NO_SKELETON),
    (Metric.LENGTH, "Full", FULL),
)
_H = ">2h"
_S = "(4.75/6/13)"
_TABLE2: tuple[tuple[Solver, Model, tuple[str, ...]], ...] = (
    (
        Solver.DLV2,
        Model.LLAMA,
        (
            _H,
            _H,
            "39.37s",
            "23.33s",
            "-40.7%",
            "0",
            "0",
            "7.4%",
            "65.4%",
            "+58.0%",
            _S,
            "(6.08/7/29)",
        ),
    ),
    (
        Solver.DLV2,
        Model.GPT35,
        (
            _H,
            _H,
            "37.24s",
            "24.38s",
            "-34.5%",
            "0",
            "0",
            "7.4%",
            "93.3%",
            "+85.9%",
            _S,
            "(7.53/10/30)",
        ),
    ),
    (
        Solver.DLV2,
        Model.GPT4O,
        (
            _H,
            _H,
            "38.75s",
            "29.29s",
            "-24.4%",
            "0",
            "0",
            "7.4%",
            "91.4%",
            "+84.0%",
            _S,
            "(8.23/11/30)",
        ),
    ),
    (
        Solver.CLINGO,
        Model.LLAMA,
        (
            _H,
            _H,
            "32.06s",
            "4.16s",
            "-87.1%",
            "0",
            "0",
            "7.4%",
            "84.0%",
            "+76.6%",
            _S,
            "(5.37/7/24)",
        ),
    ),
    (
        Solver.CLINGO,
        Model.GPT35,
        (
            _H,
            _H,
            "30.52s",
            "4.63s",
            "-84.8%",
            "0",
            "0",
            "7.4%",
            "93.7%",
            "+86.3%",
            _S,
            "(7.17/9/28)",
        ),
    ),
    (
        Solver.CLINGO,
        Model.GPT4O,
        (
            _H,
            _H,
            "31.17s",
            "11.20s",
            "-64.1%",
            "0",
            "0",
            "7.4%",
            "91.4%",
            "+84.0%",
            _S,
            "(8.20/11/28)",
        ),
    ),
)

_T3_COLUMNS: tuple[tuple[str, Variant, Solver | None], ...] = (
    ("-SGR-ASP", NO_SGR_NO_ASP, None),
    ("-ASP", NO_ASP, None),
    ("(DLV2)-SGR", NO_SGR, Solver.DLV2),
    ("(Clingo)-SGR", NO_SGR, Solver.CLINGO),
    ("(DLV2) Full", FULL, Solver.DLV2),
    ("(Clingo) Full", FULL, Solver.CLINGO),
)
_TABLE3: tuple[tuple[Model, Metric, tuple[str, ...]], ...] = (
    (
        Model.LLAMA,
        Metric.GCR,
        (
            "3.83 ± 1.48%",
            "11.32 ± 3.01%",
            "8.28 ± 3.53%",
            "8.61 ± 3.51%",
            "11.41 ± 3.81%",
            "13.69 ± 4.09%",
        ),
    ),
    (
        Model.LLAMA,
        Metric.R_EXEC,
        (
            "3.72 ± 3.58%",
            "27.14 ± 19.77%",
            "39.41 ± 23.88%",
            "42.01 ± 24.36%",
            "62.45 ± 23.45%",
            "81.04 ± 15.36%",
        ),
    ),
    (
        Model.GPT35,
        Metric.GCR,
        (
            "14.05 ± 6.35%",
            "23.69 ± 8.07%",
            "35.93 ± 9.98%",
            "35.35 ± 9.92%",
            "37.18 ± 9.89%",
            "37.07 ± 9.72%",
        ),
    ),
    (
        Model.GPT35,
        Metric.R_EXEC,
        (
            "8.55 ± 7.82%",
            "11.15 ± 9.91%",
            "85.87 ± 12.13%",
            "86.99 ± 11.32%",
            "88.48 ± 10.20%",
            "89.59 ± 9.33%",
        ),
    ),
    (
        Model.GPT4O,
        Metric.GCR,
        (
            "22.55 ± 7.41%",
            "28.62 ± 8.06%",
            "42.40 ± 10.68%",
            "41.76 ± 10.94%",
            "42.34 ± 10.84%",
            "41.90 ± 10.75%",
        ),
    ),
    (
        Model.GPT4O,
        Metric.R_EXEC,
        (
            "11.52 ± 10.20%",
            "15.24 ± 12.92%",
            "87.36 ± 11.04%",
            "86.25 ± 11.86%",
            "87.73 ± 10.76%",
            "86.99 ± 11.32%",
        ),
    ),
)


def _build() -> tuple[PaperNumber, ...]:
    found: list[PaperNumber] = []
    for method, chosen, model, gcr, r_exec in _TABLE1:
        solver = Solver.CLINGO if method is Method.CLMASP else None
        row = f"{'CLMASP-Clingo (ours)' if solver else method.value}, {model}"
        for metric, text in ((Metric.GCR, gcr), (Metric.R_EXEC, r_exec)):
            found.append(
                PaperNumber(1, row, metric.value, metric, model, text, method, chosen, solver)
            )
    for solver, model, cells in _TABLE2:
        for (metric, column, chosen), text in zip(_T2_COLUMNS, cells, strict=True):
            label = f"{metric.value.removeprefix('Δ ')} {column}"
            found.append(
                PaperNumber(
                    2,
                    f"{solver}, {model}",
                    label,
                    metric,
                    model,
                    text,
                    Method.CLMASP,
                    chosen,
                    solver,
                )
            )
    for model, metric, cells in _TABLE3:
        for (column, chosen, solver), text in zip(_T3_COLUMNS, cells, strict=True):
            method = Method.HUANG if chosen == NO_ASP else Method.CLMASP
            found.append(
                PaperNumber(
                    3, f"{model}, {metric}", column, metric, model, text, method, chosen, solver
                )
            )
    return tuple(found)


PAPER: tuple[PaperNumber, ...] = _build()
"""Every number of the paper's Tables 1-3."""


def numbers(
    table: int,
    metric: Metric,
    chosen: Variant | None,
    solver: Solver | None = Solver.CLINGO,
    method: Method | None = None,
) -> tuple[PaperNumber, ...]:
    """The paper's numbers of one table, metric and variant (clingo's rows by default; a
    column without a solver, -ASP and -SGR-ASP, matches any), in the order of
    :data:`MODELS`."""
    found = [
        n
        for n in PAPER
        if n.table == table
        and n.metric is metric
        and n.variant == chosen
        and (n.solver is None or n.solver is solver)
        and (method is None or n.method is method)
    ]
    return tuple(sorted(found, key=lambda n: MODELS.index(n.model)))


def cell(found: tuple[PaperNumber, ...]) -> str:
    """The paper's numbers as one table cell: ``a / b / c (Llama-3.1 / GPT-3.5 / GPT-4o)``,
    one value when the models agree, ``–`` when the paper has none."""
    if not found:
        return "–"
    texts = [n.text for n in found]
    models = " / ".join(n.model.value for n in found)
    if len(set(texts)) == 1 and len(texts) > 1:
        return f"{texts[0]} (each of {models})"
    return f"{' / '.join(texts)} ({models})"
