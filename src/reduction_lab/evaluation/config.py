"""The settings of an evaluation run, and the skeleton source they name."""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from reduction_lab.errors import ReductionLabError
from reduction_lab.skeletons import embeddings as em
from reduction_lab.skeletons import llm
from reduction_lab.skeletons import sources as ss
from reduction_lab.skeletons.embeddings import Backend
from reduction_lab.virtualhome.environment import Environment
from reduction_lab.virtualhome.instances import Instance


@dataclass(frozen=True)
class EvalConfig:
    """Everything a worker needs to evaluate a job (picklable; the run's identity)."""

    skeletons: str = "synthetic:low"
    embeddings: Backend = Backend.LEXICAL
    seed: int = 0
    timeout: float = 60.0
    tmax: int = 40
    certify: bool = False
    # the paper's planner: no plan when none satisfies the whole skeleton (else soft
    # skeletons, reduction_lab.planning.soft)
    strict_skeleton: bool = False
    llm_base_url: str | None = None
    llm_model: str | None = None
    llm_cache: str | None = None
    instances: str = ""
    environment: Environment = field(kw_only=True)  # the data directory and the simulator
    # The LLM endpoint as resolved where the run starts (flags, then that machine's
    # variables), so that a worker does not read its own; not part of the identity.
    llm_endpoint: llm.EndpointSettings | None = field(default=None, kw_only=True, repr=False)
    # The same for ``--embeddings openai`` (:func:`reduction_lab.skeletons.embeddings.
    # openai_endpoint`); ``None``: the client's default endpoint and model.
    embedding_endpoint: llm.EndpointSettings | None = field(default=None, kw_only=True, repr=False)

    def identity(self) -> dict[str, Any]:
        """What must match for a run to resume another (not the key, not the cache): the
        settings, the embedding model of the ``openai`` backend, then what of the machine
        the rows depend on (:meth:`Environment.record`)."""
        fields = asdict(self)
        fields.pop("llm_cache")
        fields.pop("instances")
        fields.pop("environment")
        fields.pop("llm_endpoint")
        fields.pop("embedding_endpoint")
        if self.embeddings is Backend.OPENAI:
            fields["embedding_model"] = embedding_model(self)
        return fields | self.environment.record()


def embedding_model(config: EvalConfig) -> str:
    """The model ``--embeddings openai`` asks for in a run with ``config``."""
    endpoint = config.embedding_endpoint
    return (endpoint.model if endpoint else None) or em.DEFAULT_EMBEDDING_MODEL


def embedding_backend(config: EvalConfig) -> em.EmbeddingBackend:
    """SGR's backend for a run with ``config``: the ``openai`` backend with the endpoint
    the run carries (nothing read from the environment of the process running it). One
    per process and (backend, endpoint), so its in-memory vectors serve every job."""
    return _backend(config.embeddings, config.embedding_endpoint)


@functools.cache
def _backend(backend: Backend, endpoint: llm.EndpointSettings | None) -> em.EmbeddingBackend:
    if backend is not Backend.OPENAI or endpoint is None:
        return em.make_backend(backend)
    return em.make_backend(
        backend, base_url=endpoint.base_url, model=endpoint.model, api_key=endpoint.api_key
    )


def skeleton_source(config: EvalConfig, pool: Sequence[Instance] = ()) -> ss.SkeletonSource:
    """The source ``--skeletons`` names: ``synthetic[:LEVEL or SPEC]``, ``replay:FILE``,
    ``llm``."""
    spec = config.skeletons
    if spec == "synthetic" or spec.startswith("synthetic:"):
        level = spec.partition(":")[2] or "low"
        located = config.environment.data_dir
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
        # Without an endpoint resolved by the CLI: the flags alone, never this process's
        # variables (a worker's).
        settings = config.llm_endpoint or llm.endpoint_settings(
            config.llm_base_url, config.llm_model, environ={}
        )
        cache = llm.ResponseCache(Path(config.llm_cache)) if config.llm_cache else None
        return ss.LLMSource(llm.ChatClient(settings, cache=cache), pool)
    raise ReductionLabError(
        "use synthetic[:LEVEL], replay:FILE or llm", parameter="skeletons", value=repr(spec)
    )
