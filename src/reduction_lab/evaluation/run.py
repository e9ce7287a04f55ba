"""The paper's evaluation (CLMASP, Section "Evaluation"): every variant on every instance,
the metrics, the three tables and the plots.

Variants (Tables 2 and 3):

- ``full``: skeleton source -> SGR -> planner with D* (CLMASP).
- ``-R``: the planner without the loop-admissible reduction (all objects).
- ``-S``: the planner without the skeleton (the task's goal condition only).
- ``-S-R``: neither.
- ``-SGR``: the initial plan without SGR (steps that cannot be grounded as written are
  dropped, :func:`reduction_lab.skeletons.sgr.ground_unrefined`), then the planner.
- ``-ASP``: SGR's skeleton executed as the plan, no planner.
- ``-SGR-ASP``: the initial plan executed as written (as far as it can be grounded).

Per instance and variant a row: ``{"instance", "variant", "status", "plan", "t_asp",
"executable", "gcr", "length", ..., "instance_digest"}``; plans are VirtualHome script
lines with node ids, executed by VirtualHome's evolving-graph simulator (R_exec) from
the initial graph; GCR compares the graph it leaves (after the last executed line)
with the goal graph.
"""

from __future__ import annotations

import hashlib
import io
import json
import math
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from reduction_lab.errors import ReductionLabError
from reduction_lab.evaluation import metrics
from reduction_lab.skeletons import embeddings, llm, sgr
from reduction_lab.skeletons import sources as ss
from reduction_lab.virtualhome.instances import Instance
from reduction_lab.virtualhome.scripts import ScriptLine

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
        from reduction_lab.virtualhome import data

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
    from reduction_lab.planning import planner as pipeline
    from reduction_lab.virtualhome import simulator

    if not lines:  # needs no simulator
        value = metrics.gcr(instance.init_graph, instance.init_graph, instance.final_graph)
        return Execution(False, 0.0, value, "no plan")
    reason = pipeline.simulator_status()
    if reason is not None:
        return Execution(None, None, None, f"no simulator: {reason}")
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
    from reduction_lab.planning import planner as pipeline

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
            from reduction_lab.virtualhome.scripts import parse_script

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
        # An "error" row (e.g. no skeleton for the instance) is unsolved, but the planner
        # never ran on it, so it has no T_ASP to average.
        timed = [r for r in planned if r["t_asp"] is not None]
        summaries[variant] = VariantSummary(
            variant,
            len(group),
            metrics.solvability_rate(r["status"] for r in planned) if planned else math.nan,
            metrics.time_summary([r["t_asp"] for r in timed], [r["status"] for r in timed], budget),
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


def _save_figure(figure: Any, path: Path) -> None:
    """A PNG written whole or not at all (rendered in memory, then an atomic rename)."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=120)
    write_atomic(path, buffer.getvalue())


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
        _save_figure(figure, path)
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
        _save_figure(figure, path)
        plt.close(figure)
        written.append(path)
    return written


# --------------------------------------------------------------------------- runs
#
# A run owns its --out directory (a lock file), records its settings in run.json and
# appends one line per (instance, variant) to results.jsonl, each line written whole by
# one system call with Ctrl-C held back meanwhile. Rerunning the same command skips the
# pairs already there; a last line without its newline (a hard kill during a write) is
# dropped with a notice; tables.md and plots/ are written to a temporary file and renamed.

RESULTS = "results.jsonl"
MANIFEST = "run.json"
LOCK = ".lock"
TEMPORARY = ".tmp"
TIMING_FIELDS = frozenset({"t_asp"})
"""Row fields measured by the clock: the only ones two runs of the same settings may
disagree on (everything else is a function of the instance, the variant and the run's
settings)."""

SETTING_FLAGS = {
    "skeletons": "--skeletons",
    "embeddings": "--embeddings",
    "seed": "--seed",
    "timeout": "--timeout",
    "tmax": "--tmax",
    "certify": "--certify/--no-certify",
    "llm_base_url": "--llm-base-url",
    "llm_model": "--llm-model",
    "data_dir": "a VirtualHome data directory ($REDUCTION_LAB_DATA_DIR or ../shared/virtualhome):",
    "simulator": "VirtualHome's simulator:",
}
"""The flag of each setting recorded in ``run.json``."""


def environment() -> dict[str, bool]:
    """What of the machine a run's rows depend on, recorded beside its settings: whether a
    data directory was found (the synthetic source's vocabulary comes from its resource
    files, the built-in one otherwise) and whether the simulator runs (R_exec and GCR)."""
    from reduction_lab.planning import planner as pipeline
    from reduction_lab.virtualhome import data

    return {
        "data_dir": data.data_dir_available() is not None,
        "simulator": pipeline.simulator_status() is None,
    }


JOB_THREAD = "reduction-lab-eval-job"


def without_timing(row: Mapping[str, Any]) -> dict[str, Any]:
    """A row without its :data:`TIMING_FIELDS`: what an identical rerun reproduces."""
    return {key: value for key, value in row.items() if key not in TIMING_FIELDS}


def instance_fingerprint(instance: Instance) -> str:
    """A digest of everything an instance's rows depend on (its script, id mapping and
    both graphs): instances prepared with another ``vh instances --seed`` keep their ids
    but not their fingerprints."""
    text = json.dumps(
        [
            instance.id,
            instance.scene,
            list(instance.script),
            [list(m) for m in instance.id_mapping],
            instance.init_graph,
            instance.final_graph,
        ],
        separators=(",", ":"),
        sort_keys=True,
    )
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def write_atomic(path: Path, data: str | bytes) -> None:
    """Write a file whole or not at all: a temporary file beside it, flushed to disk,
    then renamed over ``path`` (an interrupt leaves the old file or the new one)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f".{path.name}.{os.getpid()}{TEMPORARY}")
    payload = data.encode("utf-8") if isinstance(data, str) else data
    try:
        with temporary.open("wb") as handle:
            handle.write(payload)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(temporary, path)
    except OSError as error:
        raise ReductionLabError(f"{path}: {error.strerror}") from None
    finally:
        temporary.unlink(missing_ok=True)


def _remove_temporaries(out: Path) -> None:
    """Temporary files a hard kill left behind (only one run holds ``out``: all stale)."""
    for directory in (out, out / "plots"):
        if directory.is_dir():
            for path in directory.glob(f".*{TEMPORARY}"):
                path.unlink(missing_ok=True)


@contextmanager
def _exclusive(out: Path) -> Iterator[None]:
    """Hold ``out/.lock`` for the run: a second run on the same ``--out`` is refused
    (two writers would duplicate rows). The kernel releases the lock however the
    process ends."""
    try:
        out.mkdir(parents=True, exist_ok=True)
        descriptor = os.open(out / LOCK, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as error:
        raise ReductionLabError(f"--out {out}: {error.strerror}") from None
    try:
        try:
            import fcntl
        except ImportError:  # not POSIX: no lock
            yield
            return
        try:
            fcntl.flock(descriptor, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise ReductionLabError(
                f"--out {out}: another reduction-lab eval is running on it; "
                "wait for it to end or use another --out"
            ) from None
        yield
    finally:
        os.close(descriptor)


def drop_truncated_tail(path: Path) -> str | None:
    """Cut a last line left without its newline (a hard kill during its write); returns a
    one-line notice saying so, or ``None`` when the file ends cleanly."""
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        return None
    except OSError as error:
        raise ReductionLabError(f"{path}: {error.strerror}") from None
    if not data or data.endswith(b"\n"):
        return None
    keep = data.rfind(b"\n") + 1
    with path.open("r+b") as handle:
        handle.truncate(keep)
        handle.flush()
        os.fsync(handle.fileno())
    line = data.count(b"\n", 0, keep) + 1
    return (
        f"{path}:{line}: dropped a truncated last line ({len(data) - keep} bytes, "
        "cut short by an interrupted write); its pair is evaluated again"
    )


def read_results(path: Path) -> list[dict[str, Any]]:
    """The rows of a results file; a line that is not a row is an error naming it.

    A last line without its newline is a write in progress or cut short, and is not
    read (:func:`run` drops it first, with a notice).
    """
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        return []
    except OSError as error:
        raise ReductionLabError(f"{path}: {error.strerror}") from None
    lines = data.split(b"\n")
    lines.pop()  # b"" after the last newline, or the unterminated tail
    rows = []
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except ValueError:
            raise ReductionLabError(
                f"{path}:{number}: not a result row (not JSON); "
                "repair or remove the line, or use another --out"
            ) from None
        if not (
            isinstance(row, dict)
            and isinstance(row.get("instance"), str)
            and isinstance(row.get("variant"), str)
        ):
            raise ReductionLabError(
                f"{path}:{number}: not a result row (no instance and variant); "
                "repair or remove the line, or use another --out"
            )
        rows.append(row)
    return rows


def _show(key: str, value: Any) -> str:
    if key == "certify":
        return "--certify" if value else "--no-certify"
    if key in ("data_dir", "simulator"):
        return f"{SETTING_FLAGS[key]} {'found' if value else 'missing'}"
    if value is None:
        return f"{SETTING_FLAGS.get(key, key)} unset"
    if isinstance(value, float):
        value = f"{value:g}"
    return f"{SETTING_FLAGS.get(key, key)} {value}"


def check_run(directory: Path, config: EvalConfig) -> None:
    """Record the run's settings in ``run.json``, or check them against the recorded ones.

    Rows made with other settings (skeleton source and noise level, seed, budget, tmax,
    SGR backend, certification, LLM) are not comparable with new ones, so resuming with
    other settings is refused, naming the flag; ``--limit`` and ``--variants`` may change.
    So is resuming on a machine without the data directory or the simulator the recorded
    run had (:func:`environment`).
    """
    path = directory / MANIFEST
    identity = config.identity() | environment()
    if not path.exists():
        results = directory / RESULTS
        if results.is_file() and results.stat().st_size > 0:
            raise ReductionLabError(
                f"--out {directory}: {RESULTS} without {MANIFEST}, so the settings of its "
                "rows are unknown; use another --out"
            )
        write_atomic(path, json.dumps(identity, indent=1) + "\n")
        return
    try:
        recorded = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as error:
        raise ReductionLabError(
            f"{path}: not a run manifest of reduction-lab eval ({type(error).__name__}); "
            "use another --out"
        ) from None
    if not isinstance(recorded, dict):
        raise ReductionLabError(
            f"{path}: not a run manifest of reduction-lab eval; use another --out"
        )
    keys = list(identity) + [k for k in recorded if k not in identity]
    changed = [k for k in keys if k not in recorded or recorded.get(k) != identity.get(k)]
    if changed:
        differences = "; ".join(
            f"{_show(k, identity.get(k))} here, {_show(k, recorded.get(k))} there" for k in changed
        )
        raise ReductionLabError(
            f"--out {directory} holds a run with other settings ({differences}; see {path}): "
            "its rows are not comparable; rerun with its settings or use another --out"
        )


def _check_fingerprints(
    rows: Iterable[Mapping[str, Any]],
    chosen: Sequence[Instance],
    fingerprint: Callable[[Instance], str],
    instances_path: Path,
) -> None:
    """Refuse to resume rows of an instance that has changed under the same id."""
    recorded = {r["instance"]: r.get("instance_digest") for r in rows if r.get("instance_digest")}
    for instance in chosen:
        digest = recorded.get(instance.id)
        if digest is not None and digest != fingerprint(instance):
            raise ReductionLabError(
                f"--instances {instances_path}: {instance.id} is not the instance its rows "
                "in --out were made from (its script or graphs differ); use another --out"
            )


def _job(
    instance: Instance, variant: str, config: EvalConfig, pool: Sequence[Instance]
) -> dict[str, Any]:
    try:
        row = evaluate(instance, variant, config, pool)
    except ReductionLabError as error:
        row = {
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
    return row


def _init_worker() -> None:
    """Start of a worker process: Ctrl-C is the parent's to handle (it stops the workers;
    a terminal sends SIGINT to the whole process group), and on Linux a worker dies with
    its parent, so that a hard kill of the run leaves no orphan computing."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if sys.platform.startswith("linux"):
        try:
            import ctypes

            ctypes.CDLL(None).prctl(1, int(signal.SIGKILL))  # PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            pass


def _in_thread(function: Callable[..., dict[str, Any]], *args: Any) -> dict[str, Any]:
    """``function(*args)`` in a daemon thread, waited for so that Ctrl-C interrupts the
    wait at once: clingo grounds and solves in C code, during which the main thread
    would not see a KeyboardInterrupt before the planner's budget ran out. An
    interrupted job is abandoned (:func:`abandoned_jobs`)."""
    outcome: list[tuple[bool, Any]] = []
    finished = threading.Event()

    def target() -> None:
        try:
            outcome.append((True, function(*args)))
        except BaseException as error:  # handed to the caller
            outcome.append((False, error))
        finally:
            finished.set()

    threading.Thread(target=target, name=JOB_THREAD, daemon=True).start()
    while not finished.is_set():  # no lock held while Ctrl-C may land (budget.run_cancellable)
        time.sleep(0.05)
    ok, value = outcome[0]
    if not ok:
        raise value
    return value  # type: ignore[no-any-return]


def abandoned_jobs() -> int:
    """Jobs of this process that an interrupt left running in their threads (the CLI
    then ends the process at once rather than wait for them)."""
    return sum(1 for t in threading.enumerate() if t.name == JOB_THREAD and t.is_alive())


def _stop_processes(processes: Any) -> None:
    """Cancel what has not started and end the workers now (terminate, then kill); a
    second Ctrl-C meanwhile is held back until they are gone."""
    with _interrupts_deferred():
        children = list((getattr(processes, "_processes", None) or {}).values())
        processes.shutdown(wait=False, cancel_futures=True)
        for child in children:
            if child.is_alive():
                child.terminate()
        for child in children:
            child.join(5)
            if child.is_alive():
                child.kill()
                child.join(5)


def _results(
    jobs: list[tuple[Instance, str]],
    config: EvalConfig,
    pool: Sequence[Instance],
    workers: int,
    executor: str | None,
) -> Iterator[dict[str, Any]]:
    if executor is not None:
        from distributed import Client, as_completed

        address = executor.removeprefix("dask://")
        with Client(f"tcp://{address}", timeout=30) as client:
            futures = [client.submit(_job, i, v, config, pool, pure=False) for i, v in jobs]
            try:
                for future in as_completed(futures):
                    yield future.result()
            except BaseException:
                client.cancel(futures)
                raise
        return
    if workers <= 1:
        for instance, variant in jobs:
            yield _in_thread(_job, instance, variant, config, pool)
        return
    import concurrent.futures
    import multiprocessing

    context = multiprocessing.get_context("spawn")
    processes = concurrent.futures.ProcessPoolExecutor(
        workers, mp_context=context, initializer=_init_worker
    )
    try:
        futures = [processes.submit(_job, i, v, config, pool) for i, v in jobs]
        for future in concurrent.futures.as_completed(futures):
            yield future.result()
    except concurrent.futures.process.BrokenProcessPool:
        _stop_processes(processes)
        raise ReductionLabError(
            "--workers: a worker process died (killed, or out of memory); "
            "the rows written so far stay, the same command resumes"
        ) from None
    except BaseException:
        # Ctrl-C (or the consumer gave up): stop at once; rows written so far stay.
        _stop_processes(processes)
        raise
    processes.shutdown()


@contextmanager
def _interrupts_deferred() -> Iterator[None]:
    """Hold Ctrl-C back while a row is written, so that the row is written whole; the
    interrupt is raised right after."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    received: list[int] = []
    previous = signal.signal(signal.SIGINT, lambda number, _frame: received.append(number))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
        if received and previous is not signal.SIG_IGN:
            if callable(previous):
                previous(signal.SIGINT, None)
            else:
                raise KeyboardInterrupt


def _append(descriptor: int, data: bytes) -> None:
    with _interrupts_deferred():
        view = memoryview(data)
        while view:
            view = view[os.write(descriptor, view) :]


def time_left(elapsed: float, finished: int, remaining: int) -> float | None:
    """Seconds left, from the pairs finished in this session only (pairs resumed from an
    earlier run took no time now): ``elapsed / finished * remaining``; ``None`` before
    the first pair finishes."""
    if remaining <= 0:
        return 0.0
    if finished <= 0 or elapsed <= 0:
        return None
    return elapsed / finished * remaining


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
    progress: Callable[[int, int], Callable[[dict[str, Any]], None] | None] | None = None,
    notice: Callable[[str], None] | None = None,
) -> RunReport:
    """Evaluate ``variants`` on the instances of ``instances_path`` (those not reserved for
    prompting, the first ``limit``), appending rows to ``out/results.jsonl``; resumes.

    ``progress(total, done_before)`` (pairs in all, pairs found from an earlier run)
    returns a callable advanced once per finished pair (or ``None``); ``notice`` gets
    one-line notices (a truncated last line dropped). A KeyboardInterrupt leaves
    ``results.jsonl`` with whole lines only and every other output as it was.
    """
    from reduction_lab.virtualhome.instances import iter_jsonl

    everything = list(iter_jsonl(instances_path))
    pool = [i for i in everything if llm.reserved_for_prompting(i.id)]
    chosen = [i for i in everything if not llm.reserved_for_prompting(i.id)][:limit]
    if not chosen:
        raise ReductionLabError(f"--instances: {instances_path} has no instance to evaluate")
    skeleton_source(config, pool if config.skeletons == "llm" else ())  # fail early
    _sources.clear()  # a source reads its file when made: a new run sees the file as it is
    with _exclusive(out):
        _remove_temporaries(out)
        check_run(out, config)
        results = out / RESULTS
        dropped = drop_truncated_tail(results)
        if dropped is not None and notice is not None:
            notice(dropped)
        existing = read_results(results)
        # Each instance's digest is computed once (~20 ms for two scene graphs), here,
        # not once per variant in the jobs.
        by_id = {i.id: i for i in chosen}
        digests: dict[str, str] = {}

        def fingerprint(instance: Instance) -> str:
            if instance.id not in digests:
                digests[instance.id] = instance_fingerprint(instance)
            return digests[instance.id]

        _check_fingerprints(existing, chosen, fingerprint, instances_path)
        # A row with status "error" (an unreachable endpoint, say) is not a result: a
        # resumed run tries its pair again, and the new row replaces it below.
        done = {(r["instance"], r["variant"]) for r in existing if r["status"] != "error"}
        jobs = [(i, v) for i in chosen for v in variants if (i.id, v) not in done]
        resumed = len(chosen) * len(variants) - len(jobs)
        advance = progress(len(chosen) * len(variants), resumed) if progress else None
        new = 0
        job_pool = pool if config.skeletons == "llm" else []
        try:
            descriptor = os.open(results, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        except OSError as error:
            raise ReductionLabError(f"{results}: {error.strerror}") from None
        try:
            for row in _results(jobs, config, job_pool, workers, executor):
                row["instance_digest"] = fingerprint(by_id[row["instance"]])
                line = json.dumps(row, separators=(",", ":")) + "\n"
                try:
                    _append(descriptor, line.encode("utf-8"))
                except OSError as error:
                    raise ReductionLabError(f"{results}: {error.strerror}") from None
                new += 1
                if advance is not None:
                    advance(row)
        finally:
            os.close(descriptor)
        wanted = {i.id for i in chosen}
        written = read_results(results)
        latest: dict[tuple[str, str], dict[str, Any]] = {}
        for r in written:
            latest[(r["instance"], r["variant"])] = r
        if len(latest) < len(written):  # retried error rows: keep one row per pair
            write_atomic(
                results,
                "".join(json.dumps(r, separators=(",", ":")) + "\n" for r in latest.values()),
            )
        rows = [
            r
            for (instance_id, variant), r in latest.items()
            if instance_id in wanted and variant in variants
        ]
        summaries = summarize(rows, config.timeout)
        title = (
            f"CLMASP evaluation: {len(chosen)} instances of {instances_path.name}, "
            f"skeletons {config.skeletons}, SGR backend {config.embeddings}"
        )
        tables = out / "tables.md"
        write_atomic(tables, tables_markdown(summaries, title))
        plots = tuple(plot(rows, summaries, out / "plots"))
    return RunReport(len(chosen), len(pool), new, resumed, tables, plots)
