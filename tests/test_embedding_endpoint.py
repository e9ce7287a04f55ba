"""``--embeddings openai`` resolves its endpoint where ``eval`` runs and carries it in the
jobs: below the command line nothing reads the process's variables (a worker's), and the
key never reaches run.json."""

from __future__ import annotations

import json
from collections.abc import Callable, Iterator
from dataclasses import replace
from pathlib import Path

import pytest
from conftest import built_in_homes

pytest.importorskip("openai")

from reduction_lab.evaluation import run as evaluation
from reduction_lab.evaluation import store
from reduction_lab.evaluation.config import EvalConfig, embedding_backend
from reduction_lab.planning.variants import NO_ASP
from reduction_lab.skeletons import embeddings as em
from reduction_lab.skeletons import llm
from reduction_lab.virtualhome import environment
from reduction_lab.virtualhome.instances import write_jsonl
from tests.conftest import CliResult
from tests.test_llm import ChatServer

WORKER_VARIABLES = {
    llm.ENV_BASE_URL: "http://127.0.0.1:9/v1",  # nothing listens: a request there fails
    llm.ENV_API_KEY: "worker-key",
    llm.ENV_EMBEDDING_MODEL: "worker-model",
    "OPENAI_BASE_URL": "http://127.0.0.1:9/v1",
}


@pytest.fixture
def server() -> Iterator[ChatServer]:
    chat = ChatServer()
    yield chat
    chat.close()


@pytest.fixture
def homes(tmp_path: Path) -> Path:
    path = tmp_path / "homes.jsonl"
    write_jsonl(built_in_homes(2), path)
    return path


def test_the_endpoint_comes_from_the_variables_given() -> None:
    variables = {
        llm.ENV_BASE_URL: "http://here.example:1/v1",
        llm.ENV_API_KEY: "k",
        llm.ENV_EMBEDDING_MODEL: "emb-1",
    }
    endpoint = em.openai_endpoint(environ=variables)
    assert (endpoint.base_url, endpoint.model, endpoint.api_key) == (
        "http://here.example:1/v1",
        "emb-1",
        "k",
    )
    fallback = em.openai_endpoint(environ={"OPENAI_BASE_URL": "http://o.example:2/v1"})
    assert (fallback.base_url, fallback.model, fallback.api_key) == (
        "http://o.example:2/v1",
        em.DEFAULT_EMBEDDING_MODEL,
        "EMPTY",
    )
    assert em.openai_endpoint(model="m", environ=variables).model == "m"


def test_the_carried_endpoint_wins_over_the_workers_variables(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    for name, value in WORKER_VARIABLES.items():
        monkeypatch.setenv(name, value)
    endpoint = llm.EndpointSettings("http://client.example:1/v1", "model-a", "secret-key")
    config = EvalConfig(
        embeddings=em.Backend.OPENAI, environment=environment.offline(), embedding_endpoint=endpoint
    )
    backend = embedding_backend(config)
    assert isinstance(backend, em.OpenAIBackend) and backend.name == "openai:model-a"
    identity = json.dumps(config.identity())
    assert "secret-key" not in identity and "client.example" not in identity
    assert config.identity()["embedding_model"] == "model-a"
    # Without an endpoint in the job: the client's default, not the worker's variables.
    bare = embedding_backend(replace(config, embedding_endpoint=None))
    assert bare.name == f"openai:{em.DEFAULT_EMBEDDING_MODEL}"
    # The openai client is given its base URL: it does not fall back to $OPENAI_BASE_URL.
    client = llm._client(llm.EndpointSettings(None, "m"), 1.0)
    assert str(client.base_url).rstrip("/") == llm.OPENAI_BASE_URL


def test_a_run_asks_the_carried_endpoint_only(
    server: ChatServer, homes: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A run whose process has other variables (as a worker's) asks the endpoint the job
    carries, for the model it names."""
    for name, value in WORKER_VARIABLES.items():
        monkeypatch.setenv(name, value)
    config = EvalConfig(
        skeletons="synthetic:high",
        seed=2,
        embeddings=em.Backend.OPENAI,
        environment=environment.offline(),
        embedding_endpoint=llm.EndpointSettings(server.base_url, "carried-model", "k"),
    )
    evaluation.run(homes, tmp_path / "out", config, (NO_ASP,))
    assert server.requests, "SGR asked nothing: no misnamed term in the skeletons"
    assert {r["body"]["model"] for r in server.requests} == {"carried-model"}
    assert {h.get("authorization") for h in server.headers} == {"Bearer k"}


def test_eval_resolves_the_endpoint_and_keeps_the_key_out_of_run_json(
    server: ChatServer,
    homes: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    run_cli: Callable[..., CliResult],
) -> None:
    monkeypatch.setenv(llm.ENV_BASE_URL, server.base_url)
    monkeypatch.setenv(llm.ENV_API_KEY, "sk-secret")
    monkeypatch.setenv(llm.ENV_EMBEDDING_MODEL, "emb-cli")
    out = tmp_path / "out"
    arguments = ["eval", "--instances", str(homes), "--skeletons", "synthetic:high"]
    arguments += ["--seed", "2", "--variants", "-ASP", "--embeddings", "openai"]
    result = run_cli(*arguments, "--out", str(out))
    assert result.exit_code == 0, result.stderr
    manifest = (out / store.MANIFEST).read_text(encoding="utf-8")
    assert "sk-secret" not in manifest and json.loads(manifest)["embedding_model"] == "emb-cli"
    assert server.requests and {r["body"]["model"] for r in server.requests} == {"emb-cli"}
    # Another model in the same --out: refused, naming the setting.
    monkeypatch.setenv(llm.ENV_EMBEDDING_MODEL, "emb-other")
    again = run_cli(*arguments, "--out", str(out))
    assert again.exit_code == 2
    assert "REDUCTION_LAB_EMBEDDING_MODEL emb-other here" in again.stderr
