"""Whether a worker can evaluate the pairs of a run with its settings: the check each
worker runs before its first job (:mod:`reduction_lab.jobs.worker_check`).

A worker that could only give degraded rows (no data directory where the run has one,
no simulator where the run executes plans, a missing extra of the SGR backend, a replay
file it cannot read) refuses the run: its rows would not be those this machine gives.
"""

from __future__ import annotations

import importlib.util
import os
from dataclasses import dataclass, replace
from pathlib import Path

from reduction_lab.errors import ReductionLabError
from reduction_lab.evaluation.config import EvalConfig, skeleton_source
from reduction_lab.jobs.worker_check import Readiness
from reduction_lab.skeletons import embeddings
from reduction_lab.virtualhome.data import DataDir


def _readable_dir(path: Path) -> bool:
    return path.is_dir() and os.access(path, os.R_OK | os.X_OK)


def absolute(config: EvalConfig) -> EvalConfig:
    """``config`` with its data directory's paths absolute: a worker started in another
    directory reads the same files (a relative default is relative to this process)."""
    located = config.environment.data_dir
    if located is None:
        return config
    root, scenes, resources = (
        Path(os.path.abspath(p)) for p in (located.root, located.scenes_dir, located.resources_dir)
    )
    data_dir = DataDir(root, scenes, resources)
    return replace(config, environment=replace(config.environment, data_dir=data_dir))


def _minilm_installed(backend: embeddings.Backend) -> None:
    """The packages and the model of a MiniLM backend, without loading the model."""
    embeddings.minilm_model_dir()
    if backend is embeddings.Backend.MINILM_ST and (
        importlib.util.find_spec("sentence_transformers") is None
    ):
        raise ReductionLabError(
            "--embeddings minilm-st needs sentence-transformers (and so torch): "
            "pip install sentence-transformers"
        )


@dataclass(frozen=True)
class EvalReadiness:
    """The check of a worker for an evaluation with ``config`` (picklable)."""

    config: EvalConfig

    def __call__(self) -> Readiness:
        from reduction_lab.virtualhome import simulator

        config, problems = self.config, []
        located = config.environment.data_dir
        if located is not None:
            for path in (located.root, located.scenes_dir, located.resources_dir):
                if not _readable_dir(path):
                    problems.append(f"no readable VirtualHome data directory {path}")
                    break
        simulated = simulator.available() is None
        if config.environment.simulator and not simulated:
            problems.append(f"no VirtualHome simulator ({simulator.available()})")
        elif config.environment.simulator and not problems and located is not None:
            simulator.configure(located.resources_dir)
        if not problems:
            try:
                if config.skeletons != "llm":  # the LLM's endpoint is checked by its calls
                    skeleton_source(config)
                embeddings.make_backend(config.embeddings)  # the endpoint's settings
                if config.embeddings in (embeddings.Backend.MINILM, embeddings.Backend.MINILM_ST):
                    _minilm_installed(embeddings.Backend(config.embeddings))
            except ReductionLabError as error:
                problems.append(str(error))
        facts = (
            ("data_dir", None if located is None else str(located.root)),
            ("simulator", simulated),
            ("embeddings", config.embeddings),
        )
        return Readiness(tuple(problems), facts)
