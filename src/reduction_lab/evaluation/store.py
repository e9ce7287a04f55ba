"""The run directory of ``reduction-lab eval``: its lock, its manifest ``run.json``, its
rows ``results.jsonl`` and the files written whole or not at all.

A run owns its ``--out`` directory (a lock file), records its settings in ``run.json``
and appends one line per (instance, variant) to ``results.jsonl``, each line written
whole by one system call with Ctrl-C held back meanwhile. Rerunning the same command
skips the pairs already there; a last line without its newline (a hard kill during a
write) is dropped with a notice; ``tables.md`` and ``plots/`` are written to a temporary
file and renamed.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable, Iterable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from reduction_lab.errors import ReductionLabError
from reduction_lab.evaluation.config import EvalConfig
from reduction_lab.evaluation.rows import EvalRow
from reduction_lab.jobs.worker_check import WorkerInfo
from reduction_lab.virtualhome.instances import Instance

RESULTS = "results.jsonl"
MANIFEST = "run.json"
LOCK = ".lock"
TEMPORARY = ".tmp"
WORKERS = "workers"
"""The key of ``run.json`` listing the workers that made rows (not a setting: a resumed
run may use others, each checked to serve the run's settings)."""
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
    "embedding_model": "$REDUCTION_LAB_EMBEDDING_MODEL",
    "data_dir": "a VirtualHome data directory ($REDUCTION_LAB_DATA_DIR or ../shared/virtualhome):",
    "simulator": "VirtualHome's simulator:",
}
"""The flag of each setting recorded in ``run.json``."""


def without_timing(row: EvalRow) -> dict[str, Any]:
    """A row's JSON without its :data:`TIMING_FIELDS`: what an identical rerun reproduces."""
    return {key: value for key, value in row.to_json().items() if key not in TIMING_FIELDS}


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


def remove_temporaries(out: Path) -> None:
    """Temporary files a hard kill left behind (only one run holds ``out``: all stale)."""
    for directory in (out, out / "plots"):
        if directory.is_dir():
            for path in directory.glob(f".*{TEMPORARY}"):
                path.unlink(missing_ok=True)


@contextmanager
def exclusive(out: Path) -> Iterator[None]:
    """Hold ``out/.lock`` for the run: a second run on the same ``--out`` is refused
    (two writers would duplicate rows). The kernel releases the lock however the
    process ends."""
    if out.exists() and not out.is_dir():
        raise ReductionLabError("is a file, not a directory", parameter="out", value=out)
    try:
        out.mkdir(parents=True, exist_ok=True)
        descriptor = os.open(out / LOCK, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as error:
        raise ReductionLabError(str(error.strerror), parameter="out", value=out) from None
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
                "another reduction-lab eval is running on it; "
                "wait for it to end or use another --out",
                parameter="out",
                value=out,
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


def read_results(path: Path) -> list[EvalRow]:
    """The rows of a results file; a line that is not a row is an error naming it.

    A last line without its newline is a write in progress or cut short, and is not
    read (:func:`reduction_lab.evaluation.run.run` drops it first, with a notice).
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
            record = json.loads(line)
        except ValueError:
            raise ReductionLabError(
                f"{path}:{number}: not a result row (not JSON); "
                "repair or remove the line, or use another --out"
            ) from None
        try:
            rows.append(EvalRow.from_json(record))
        except ReductionLabError as error:
            raise ReductionLabError(
                f"{path}:{number}: {error}; repair or remove the line, or use another --out"
            ) from None
    return rows


def row_line(row: EvalRow) -> str:
    """A row as one line of ``results.jsonl``."""
    return json.dumps(row.to_json(), separators=(",", ":")) + "\n"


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


def _with_workers(manifest: dict[str, Any], workers: Sequence[WorkerInfo]) -> dict[str, Any]:
    """``manifest`` with ``workers`` added to its list (each different record once)."""
    known = list(manifest.get(WORKERS) or [])
    for worker in workers:
        if (record := worker.to_json()) not in known:
            known.append(record)
    return manifest | {WORKERS: known}


def check_run(directory: Path, config: EvalConfig, workers: Sequence[WorkerInfo] = ()) -> None:
    """Record the run's settings in ``run.json``, or check them against the recorded ones.

    Rows made with other settings (skeleton source and noise level, seed, budget, tmax,
    SGR backend, certification, LLM) are not comparable with new ones, so resuming with
    other settings is refused, naming the flag; ``--limit`` and ``--variants`` may change.
    So is resuming on a machine without the data directory or the simulator the recorded
    run had (:meth:`reduction_lab.virtualhome.environment.Environment.record`).

    ``workers`` (what each worker had: address, versions, simulator, data directory) are
    added to the list under :data:`WORKERS`, which is not compared.
    """
    path = directory / MANIFEST
    identity = config.identity()
    if not path.exists():
        results = directory / RESULTS
        if results.is_file() and results.stat().st_size > 0:
            raise ReductionLabError(
                f"{RESULTS} without {MANIFEST}, so the settings of its "
                "rows are unknown; use another --out",
                parameter="out",
                value=directory,
            )
        write_atomic(path, json.dumps(_with_workers(identity, workers), indent=1) + "\n")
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
    keys = list(identity) + [k for k in recorded if k not in identity and k != WORKERS]
    changed = [k for k in keys if k not in recorded or recorded.get(k) != identity.get(k)]
    if changed:
        differences = "; ".join(
            f"{_show(k, identity.get(k))} here, {_show(k, recorded.get(k))} there" for k in changed
        )
        raise ReductionLabError(
            f"--out {directory} holds a run with other settings ({differences}; see {path}): "
            "its rows are not comparable; rerun with its settings or use another --out"
        )
    updated = _with_workers(recorded, workers)
    if updated != recorded:
        write_atomic(path, json.dumps(updated, indent=1) + "\n")


def add_workers(directory: Path, workers: Sequence[WorkerInfo]) -> None:
    """Add ``workers`` to the list in ``run.json`` (:data:`WORKERS`) of a run that
    :func:`check_run` recorded or checked: a worker that joined the cluster during the
    run. A record already there is not added twice; nothing else is changed."""
    path = directory / MANIFEST
    try:
        recorded = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as error:
        kind = type(error).__name__
        raise ReductionLabError(f"{path}: cannot record a worker ({kind})") from None
    updated = _with_workers(recorded, workers)
    if updated != recorded:
        write_atomic(path, json.dumps(updated, indent=1) + "\n")


def check_fingerprints(
    rows: Iterable[EvalRow],
    chosen: Sequence[Instance],
    fingerprint: Callable[[Instance], str],
    instances_path: Path,
) -> None:
    """Refuse to resume rows of an instance that has changed under the same id."""
    recorded = {r.instance: r.instance_digest for r in rows if r.instance_digest}
    for instance in chosen:
        digest = recorded.get(instance.id)
        if digest is not None and digest != fingerprint(instance):
            raise ReductionLabError(
                f"{instance.id} is not the instance its rows "
                "in --out were made from (its script or graphs differ); use another --out",
                parameter="instances",
                value=instances_path,
            )
