"""The paper's evaluation (CLMASP, Section "Evaluation"): every variant on every instance,
the metrics, the three tables and the plots.

Variants (Tables 2 and 3):

- ``full``: skeleton source -> SGR -> planner with D* (CLMASP).
- ``-R``: the planner without the loop-admissible reduction (all objects).
- ``-S``: the planner without the skeleton (the task's goal condition only).
- ``-S-R``: neither.
- ``-SGR``: the initial plan without SGR (steps that cannot be grounded as written are
  dropped, :func:`reduction_lab.planner.sgr.ground_unrefined`), then the planner.
- ``-ASP``: SGR's skeleton executed as the plan, no planner.
- ``-SGR-ASP``: the initial plan executed as written (as far as it can be grounded).

Per instance and variant a row: ``{"instance", "variant", "status", "plan", "t_asp",
"executable", "gcr", "length", ...}``; plans are VirtualHome script lines with node ids,
executed by VirtualHome's evolving-graph simulator (R_exec) from the initial graph; GCR
compares the graph it leaves (after the last executed line) with the goal graph.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from reduction_lab.errors import ReductionLabError
from reduction_lab.planner import embeddings, llm, metrics, sgr
from reduction_lab.planner import skeleton_sources as ss
from reduction_lab.planner.instances import Instance
from reduction_lab.planner.scripts import ScriptLine

VARIANTS = ("full", "-S", "-R", "-S-R", "-SGR", "-ASP", "-SGR-ASP")
PLANNER_VARIANT = {"full": "full", "-S": "-S", "-R": "-R", "-S-R": "-S-R", "-SGR": "full"}
NO_ASP = "no_asp"  # status of the variants without a planner


def parse_variants(text: str) -> tuple[str, ...]:
    """``full,-S,-R`` as a tuple, in the order given, each once."""
    chosen = tuple(dict.fromkeys(v.strip() for v in text.split(",") if v.strip()))
    for variant in chosen:
        if variant not in VARIANTS:
            raise ReductionLabError(f"--variants: {variant!r} is not one of {', '.join(VARIANTS)}")
    if not chosen:
        raise ReductionLabError("--variants: none given")
    return chosen


@dataclass(frozen=True)
class EvalConfig:
    """Everything a worker needs to evaluate a job (picklable; the run's identity)."""

    skeletons: str = "synthetic:low"
    embeddings: str = "lexical"
    seed: int = 0
    timeout: float = 60.0
    tmax: int = 40
    certify: bool = False
    llm_base_url: str | None = None
    llm_model: str | None = None
    llm_cache: str | None = None
    instances: str = ""

    def identity(self) -> dict[str, Any]:
        """What must match for a run to resume another (not the key, not the cache)."""
        fields = asdict(self)
        fields.pop("llm_cache")
        fields.pop("instances")
        return fields


def skeleton_source(config: EvalConfig, pool: Sequence[Instance] = ()) -> ss.SkeletonSource:
    """The source ``--skeletons`` names: ``synthetic[:LEVEL or SPEC]``, ``replay:FILE``,
    ``llm``."""
    spec = config.skeletons
    if spec == "synthetic" or spec.startswith("synthetic:"):
        level = spec.partition(":")[2] or "low"
        from reduction_lab.planner import data

        located = data.data_dir_available()
        vocabulary = (
            ss.NoiseVocabulary.from_resources(located.resources_dir)
            if located is not None
            else ss.NoiseVocabulary.builtin()
        )
        return ss.SyntheticSource(
            ss.noise_model(level), seed=config.seed, vocabulary=vocabulary, level=level
        )
    if spec.startswith("replay:"):
        return ss.ReplaySource(Path(spec.partition(":")[2]))
    if spec == "llm":
        settings = llm.endpoint_settings(config.llm_base_url, config.llm_model)
        cache = llm.ResponseCache(Path(config.llm_cache)) if config.llm_cache else None
        return ss.LLMSource(llm.ChatClient(settings, cache=cache), pool)
    raise ReductionLabError(f"--skeletons {spec!r}: use synthetic[:LEVEL], replay:FILE or llm")


@dataclass(frozen=True)
class Execution:
    """The simulator's verdict on a plan and the GCR of the graph it leaves."""

    executable: bool | None
    executed_fraction: float | None
    gcr: float | None
    message: str


def execute(instance: Instance, lines: Sequence[ScriptLine]) -> Execution:
    """Run a node-id plan in VirtualHome's simulator from the initial graph; GCR of the
    graph after the last executed line (no plan: the initial graph)."""
    from reduction_lab.planner import pipeline, simulator

    reason = pipeline.simulator_status()
    if reason is not None:
        return Execution(None, None, None, f"no simulator: {reason}")
    if not lines:
        value = metrics.gcr(instance.init_graph, instance.init_graph, instance.final_graph)
        return Execution(False, 0.0, value, "no plan")
    outcome = simulator.execute([line.format() for line in lines], instance.init_graph)
    achieved = outcome.final_graph or instance.init_graph
    value = metrics.gcr(instance.init_graph, achieved, instance.final_graph)
    fraction = metrics.executed_fraction(len(lines), outcome.failed_line, outcome.executable)
    return Execution(outcome.executable, fraction, value, outcome.message)


_sources: dict[EvalConfig, ss.SkeletonSource] = {}
_backends: dict[str, embeddings.EmbeddingBackend] = {}


def evaluate(
    instance: Instance, variant: str, config: EvalConfig, pool: Sequence[Instance] = ()
) -> dict[str, Any]:
    """One row of ``results.jsonl``."""
    from reduction_lab.planner import pipeline

    if config not in _sources:
        _sources[config] = skeleton_source(config, pool)
    if config.embeddings not in _backends:
        _backends[config.embeddings] = embeddings.make_backend(config.embeddings)
    row: dict[str, Any] = {"instance": instance.id, "variant": variant}
    initial = None
    if variant not in ("-S", "-S-R"):
        initial = _sources[config].initial_plan(instance)
        row["initial_plan"] = [s.format() for s in initial.steps]
    if variant in ("-SGR", "-SGR-ASP"):
        grounded = sgr.ground_unrefined(initial, instance.init_graph)
    elif initial is not None:
        grounded = sgr.ground(initial, instance.init_graph, _backends[config.embeddings])
    else:
        grounded = None
    if grounded is not None:
        row["skeleton"] = list(grounded.script())
        row["sgr_backend"] = grounded.backend
        row["corrections"] = len(grounded.corrections)
    if variant in PLANNER_VARIANT:
        skeleton = grounded.lines if grounded is not None else None
        if grounded is not None and not grounded.lines:
            row |= {
                "status": "unsolvable",
                "plan": [],
                "t_asp": 0.0,
                "length": 0,
                "reason": "no step of the skeleton could be grounded",
            }
            lines: tuple[ScriptLine, ...] = ()
        else:
            result = pipeline.plan_instance(
                instance,
                skeleton,
                variant=PLANNER_VARIANT[variant],
                tmax=config.tmax,
                timeout=config.timeout,
                certify=config.certify,
            )
            from reduction_lab.planner.scripts import parse_script

            lines = parse_script("\n".join(result.plan))
            row |= {
                "status": result.status,
                "plan": list(result.plan),
                "t_asp": round(result.t_asp, 4),
                "length": result.length,
                "reason": result.reason,
                "domain": result.domain_reduced,
            }
    else:
        assert grounded is not None
        lines = grounded.lines
        row |= {
            "status": NO_ASP,
            "plan": list(grounded.script()),
            "t_asp": None,
            "length": len(lines),
            "reason": "",
        }
    outcome = execute(instance, lines)
    row |= {
        "executable": outcome.executable,
        "executed_fraction": outcome.executed_fraction,
        "gcr": outcome.gcr,
        "message": outcome.message[:300],
    }
    return row


# --------------------------------------------------------------------------- tables


@dataclass(frozen=True)
class VariantSummary:
    """The metrics of one variant over its rows."""

    variant: str
    n: int
    r_sol: float
    t_asp: metrics.TimeSummary
    lengths: metrics.LengthStats
    gcr: metrics.MeanStd
    r_exec: metrics.MeanStd
    r_exec_strict: float


def summarize(
    rows: Iterable[Mapping[str, Any]],
    budget: float | None = None,
) -> dict[str, VariantSummary]:
    """Per variant: R_sol, T_ASP, L_τf (solved plans), mean GCR and R_exec ± std."""
    by_variant: dict[str, list[Mapping[str, Any]]] = {}
    for row in rows:
        by_variant.setdefault(str(row["variant"]), []).append(row)
    summaries = {}
    for variant in [v for v in VARIANTS if v in by_variant]:
        group = by_variant[variant]
        planned = [r for r in group if r["status"] != NO_ASP]
        solved = [r for r in group if r["status"] in ("solved", NO_ASP)]
        summaries[variant] = VariantSummary(
            variant,
            len(group),
            metrics.solvability_rate(r["status"] for r in planned) if planned else math.nan,
            metrics.time_summary(
                [r["t_asp"] for r in planned], [r["status"] for r in planned], budget
            ),
            metrics.length_stats(r["length"] for r in solved),
            metrics.mean_std(r["gcr"] for r in group if r.get("gcr") is not None),
            metrics.mean_std(
                r["executed_fraction"] for r in group if r.get("executed_fraction") is not None
            ),
            metrics.executable_rate(
                bool(r["executable"]) for r in group if r.get("executable") is not None
            ),
        )
    return summaries


def _pct(value: float) -> str:
    return "n/a" if math.isnan(value) else f"{100 * value:.1f}%"


def tables_markdown(summaries: Mapping[str, VariantSummary], title: str) -> str:
    """The paper's three tables, laid out as in the paper, for this run."""
    s = summaries
    out = [f"# {title}", ""]
    out += [
        "## Table 1: CLMASP (Full)",
        "",
        "| Method | skeletons | mean GCR | R_exec |",
        "| --- | --- | --- | --- |",
    ]
    if "full" in s:
        out.append(
            f"| CLMASP-Clingo (ours) | this run | {s['full'].gcr.percent()} | "
            f"{s['full'].r_exec.percent()} |"
        )
    out += [
        "",
        "## Table 2: skeleton plan and loop-admissible reduction",
        "",
        "| T_ASP -S-R | -R | -S | Full | Δ | R_sol -S-R | -R | -S | Full | Δ | L_τf -S | Full |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    cells = []
    for v in ("-S-R", "-R", "-S", "full"):
        cells.append(s[v].t_asp.format() if v in s else "–")
    delta_t = (
        f"{100 * metrics.relative_change(s['full'].t_asp.mean, s['-S'].t_asp.mean):+.1f}%"
        if "full" in s and "-S" in s
        else "–"
    )
    cells.append(delta_t)
    for v in ("-S-R", "-R", "-S", "full"):
        cells.append(_pct(s[v].r_sol) if v in s else "–")
    delta_r = (
        f"{100 * (s['full'].r_sol - s['-S'].r_sol):+.1f}%" if "full" in s and "-S" in s else "–"
    )
    cells.append(delta_r)
    for v in ("-S", "full"):
        cells.append(s[v].lengths.format() if v in s else "–")
    out.append("| " + " | ".join(cells) + " |")
    out += [
        "",
        "## Table 3: SGR and ASP solving",
        "",
        "| | -SGR-ASP | -ASP | -SGR | Full |",
        "| --- | --- | --- | --- | --- |",
    ]
    order = ("-SGR-ASP", "-ASP", "-SGR", "full")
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
            f"| {v} | {summary.n} | {_pct(summary.r_sol)} | {t.format()} | "
            f"{'n/a' if t.n == 0 else f'{t.median:.2f}s'} | {t.timeouts} | "
            f"{summary.lengths.format()} | {summary.gcr.percent()} | "
            f"{summary.r_exec.percent()} | {_pct(summary.r_exec_strict)} |"
        )
    return "\n".join(out) + "\n"


def plot(
    rows: Sequence[Mapping[str, Any]], summaries: Mapping[str, VariantSummary], directory: Path
) -> list[Path]:
    """PNG plots: T_ASP per variant, R_exec and GCR per variant with error bars."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    directory.mkdir(parents=True, exist_ok=True)
    written = []
    planned = [v for v in summaries if v in PLANNER_VARIANT]
    if planned:
        figure, axis = plt.subplots(figsize=(7, 4))
        data = [
            [r["t_asp"] for r in rows if r["variant"] == v and r["t_asp"] is not None]
            for v in planned
        ]
        axis.boxplot(data, tick_labels=planned)
        axis.set_yscale("symlog", linthresh=0.1)
        axis.set_ylabel("T_ASP (s)")
        axis.set_title("ASP planning time per variant")
        path = directory / "t_asp.png"
        figure.tight_layout()
        figure.savefig(path, dpi=120)
        plt.close(figure)
        written.append(path)
    names = list(summaries)
    for key, label, filename in (
        ("r_exec", "R_exec", "r_exec.png"),
        ("gcr", "mean GCR", "gcr.png"),
    ):
        figure, axis = plt.subplots(figsize=(7, 4))
        values = [getattr(summaries[v], key) for v in names]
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
        figure.savefig(path, dpi=120)
        plt.close(figure)
        written.append(path)
    return written


# --------------------------------------------------------------------------- runs


def read_results(path: Path) -> list[dict[str, Any]]:
    """The rows of a results file; a last line cut off by an interrupt is ignored."""
    if not path.is_file():
        return []
    rows = []
    lines = path.read_text(encoding="utf-8").splitlines()
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            rows.append(json.loads(line))
        except json.JSONDecodeError as error:
            if number == len(lines):
                break
            raise ReductionLabError(f"{path}:{number}: not a result row") from error
    return rows


def check_run(directory: Path, config: EvalConfig) -> None:
    """Refuse to resume a run of other settings in the same ``--out``."""
    path = directory / "run.json"
    identity = config.identity()
    if path.is_file():
        recorded = json.loads(path.read_text(encoding="utf-8"))
        if recorded != identity:
            changed = sorted(k for k in identity if recorded.get(k) != identity[k])
            raise ReductionLabError(
                f"--out {directory} holds a run with other settings ({', '.join(changed)}); "
                "use another --out"
            )
    else:
        directory.mkdir(parents=True, exist_ok=True)
        llm.write_atomic(path, json.dumps(identity, indent=1))


def _job(
    instance: Instance, variant: str, config: EvalConfig, pool: Sequence[Instance]
) -> dict[str, Any]:
    try:
        return evaluate(instance, variant, config, pool)
    except ReductionLabError as error:
        return {
            "instance": instance.id,
            "variant": variant,
            "status": "error",
            "plan": [],
            "t_asp": None,
            "executable": None,
            "executed_fraction": None,
            "gcr": None,
            "length": 0,
            "reason": str(error),
        }


def _repair(path: Path) -> None:
    """Cut a last line that an interrupt left without its newline."""
    if not path.is_file():
        return
    data = path.read_bytes()
    if data and not data.endswith(b"\n"):
        path.write_bytes(data[: data.rfind(b"\n") + 1])


def _results(
    jobs: list[tuple[Instance, str]],
    config: EvalConfig,
    pool: Sequence[Instance],
    workers: int,
    executor: str | None,
) -> Iterable[dict[str, Any]]:
    if executor is not None:
        from distributed import Client, as_completed

        address = executor.removeprefix("dask://")
        with Client(f"tcp://{address}", timeout=30) as client:
            futures = [client.submit(_job, i, v, config, pool, pure=False) for i, v in jobs]
            for future in as_completed(futures):
                yield future.result()
        return
    if workers <= 1:
        for instance, variant in jobs:
            yield _job(instance, variant, config, pool)
        return
    import concurrent.futures
    import multiprocessing

    context = multiprocessing.get_context("spawn")
    processes = concurrent.futures.ProcessPoolExecutor(workers, mp_context=context)
    try:
        futures = [processes.submit(_job, i, v, config, pool) for i, v in jobs]
        for future in concurrent.futures.as_completed(futures):
            yield future.result()
    except BaseException:
        # Ctrl-C: stop at once; rows written so far stay, a rerun resumes after them.
        processes.shutdown(wait=False, cancel_futures=True)
        for process in list(getattr(processes, "_processes", {}).values()):
            process.terminate()
        raise
    processes.shutdown()


@dataclass(frozen=True)
class RunReport:
    """What a run did: rows written now, rows found from before, where the outputs are."""

    evaluated: int
    reserved: int
    new_rows: int
    resumed_rows: int
    tables: Path
    plots: tuple[Path, ...]


def run(
    instances_path: Path,
    out: Path,
    config: EvalConfig,
    variants: Sequence[str],
    limit: int | None = None,
    workers: int = 1,
    executor: str | None = None,
    progress: Any = None,
) -> RunReport:
    """Evaluate ``variants`` on the instances of ``instances_path`` (those not reserved for
    prompting, the first ``limit``), appending rows to ``out/results.jsonl``; resumes.

    ``progress(total)`` returns a callable advanced once per finished job (or ``None``).
    """
    from reduction_lab.planner.instances import iter_jsonl

    everything = list(iter_jsonl(instances_path))
    pool = [i for i in everything if llm.reserved_for_prompting(i.id)]
    chosen = [i for i in everything if not llm.reserved_for_prompting(i.id)][:limit]
    if not chosen:
        raise ReductionLabError(f"--instances: {instances_path} has no instance to evaluate")
    skeleton_source(config, pool if config.skeletons == "llm" else ())  # fail early
    check_run(out, config)
    results = out / "results.jsonl"
    _repair(results)
    done = {(r["instance"], r["variant"]) for r in read_results(results)}
    jobs = [(i, v) for i in chosen for v in variants if (i.id, v) not in done]
    resumed = sum(1 for i in chosen for v in variants if (i.id, v) in done)
    advance = progress(len(jobs)) if progress is not None else None
    new = 0
    job_pool = pool if config.skeletons == "llm" else []
    with results.open("a", encoding="utf-8") as handle:
        for row in _results(jobs, config, job_pool, workers, executor):
            handle.write(json.dumps(row, separators=(",", ":")) + "\n")
            handle.flush()
            new += 1
            if advance is not None:
                advance(row)
    wanted = {i.id for i in chosen}
    rows = [
        r for r in read_results(results) if r["instance"] in wanted and r["variant"] in variants
    ]
    summaries = summarize(rows, config.timeout)
    title = (
        f"CLMASP evaluation: {len(chosen)} instances of {instances_path.name}, "
        f"skeletons {config.skeletons}, SGR backend {config.embeddings}"
    )
    tables = out / "tables.md"
    llm.write_atomic(tables, tables_markdown(summaries, title))
    plots = tuple(plot(rows, summaries, out / "plots"))
    return RunReport(len(chosen), len(pool), new, resumed, tables, plots)
