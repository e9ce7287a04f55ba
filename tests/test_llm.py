"""The LLM client against a real chat-completions server on 127.0.0.1 (started here):
answers, 429 rate limits, server errors, malformed bodies, slow answers, the cache,
the paper's prompt, the LLM skeleton source and the OpenAI embeddings backend."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Iterator
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("openai")

from reduction_lab.errors import ReductionLabError
from reduction_lab.skeletons import embeddings as em
from reduction_lab.skeletons import llm, sgr
from reduction_lab.skeletons import sources as ss
from reduction_lab.virtualhome.instances import Instance
from reduction_lab.virtualhome.scripts import ACTION_ARITY

PLAN = "Here is the plan:\n```\n1. [Walk] <kitchencounter> (1)\n2. [Switch On] <tv> (1)\n```\n"


class ChatServer:
    """A chat-completions (and embeddings) server; ``behaviours`` are consumed one per
    request: ``ok``, ``ok:TEXT``, ``429``, ``500``, ``401``, ``garbage`` (a non-JSON
    body), ``empty`` (no choices), ``slow`` (answers after ``slow_seconds``)."""

    def __init__(self) -> None:
        self.behaviours: list[str] = []
        self.requests: list[dict[str, Any]] = []
        self.headers: list[dict[str, str]] = []
        self.answer = PLAN
        self.slow_seconds = 1.5
        server = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *args: Any) -> None:
                pass

            def do_POST(self) -> None:
                length = int(self.headers.get("content-length", 0))
                body = json.loads(self.rfile.read(length) or b"{}")
                server.requests.append({"path": self.path, "body": body})
                server.headers.append(dict(self.headers))
                behaviour = server.behaviours.pop(0) if server.behaviours else "ok"
                if behaviour == "slow":
                    time.sleep(server.slow_seconds)
                    behaviour = "ok"
                if behaviour in ("429", "500", "401"):
                    error = {"error": {"message": f"status {behaviour}", "type": "test"}}
                    extra = {"retry-after": "0"} if behaviour == "429" else {}
                    return self._send(int(behaviour), json.dumps(error).encode(), extra)
                if behaviour == "garbage":
                    return self._send(200, b"<html>not json", {})
                if self.path.endswith("/embeddings"):
                    return self._send(200, json.dumps(server.embeddings(body)).encode(), {})
                text = behaviour[3:] if behaviour.startswith("ok:") else server.answer
                choices = (
                    []
                    if behaviour == "empty"
                    else [
                        {
                            "index": 0,
                            "finish_reason": "stop",
                            "message": {"role": "assistant", "content": text},
                        }
                    ]
                )
                answer = {
                    "id": "c1",
                    "object": "chat.completion",
                    "created": 0,
                    "model": body.get("model"),
                    "choices": choices,
                    "usage": {"prompt_tokens": 1, "completion_tokens": 1, "total_tokens": 2},
                }
                self._send(200, json.dumps(answer).encode(), {})

            def _send(self, status: int, payload: bytes, extra: dict[str, str]) -> None:
                try:
                    self.send_response(status)
                    self.send_header("content-type", "application/json")
                    self.send_header("content-length", str(len(payload)))
                    for key, value in extra.items():
                        self.send_header(key, value)
                    self.end_headers()
                    self.wfile.write(payload)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up (its timeout)

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)
        self.thread.start()
        self.base_url = f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"

    @staticmethod
    def embeddings(body: dict[str, Any]) -> dict[str, Any]:
        # The server's own embedding: lexical trigram counts hashed into 64 dims.
        data = []
        for index, text in enumerate(body["input"]):
            vector = [0.0] * 64
            for key, value in em.lexical_vector(text).items():
                vector[int.from_bytes(key.encode(), "big") % 64] += value
            data.append({"object": "embedding", "index": index, "embedding": vector})
        return {
            "object": "list",
            "data": data,
            "model": body["model"],
            "usage": {"prompt_tokens": 1, "total_tokens": 1},
        }

    def close(self) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()


@pytest.fixture
def server() -> Iterator[ChatServer]:
    chat = ChatServer()
    yield chat
    chat.close()


def _client(server: ChatServer, tmp_path: Path | None = None, **policy: Any) -> llm.ChatClient:
    settings = llm.endpoint_settings(server.base_url, "test-model", "sk-test", environ={})
    retry = llm.RetryPolicy(**({"timeout": 5.0, "max_retries": 3, "backoff": 0.01} | policy))
    cache = llm.ResponseCache(tmp_path) if tmp_path is not None else None
    return llm.ChatClient(settings, retry, cache)


MESSAGES = (("system", "s"), ("user", "Task: wash clothes"))


def test_a_plain_answer(server: ChatServer) -> None:
    client = _client(server)
    completion = client.complete(client.request(MESSAGES))
    assert completion.text == PLAN and not completion.cached and completion.attempts == 1
    (request,) = server.requests
    assert request["path"] == "/v1/chat/completions"
    assert request["body"]["model"] == "test-model"
    assert request["body"]["messages"][1] == {"role": "user", "content": "Task: wash clothes"}
    headers = {k.lower(): v for k, v in server.headers[0].items()}
    assert headers["authorization"] == "Bearer sk-test", headers


def test_rate_limits_and_server_errors_are_retried_with_backoff(server: ChatServer) -> None:
    server.behaviours = ["429", "500", "429"]
    waits: list[float] = []
    settings = llm.endpoint_settings(server.base_url, "m", None, environ={})
    client = llm.ChatClient(
        settings, llm.RetryPolicy(max_retries=3, backoff=0.01), sleep=waits.append
    )
    completion = client.complete(client.request(MESSAGES))
    assert completion.attempts == 4 and len(server.requests) == 4
    assert waits == [0.01, 0.02, 0.04]  # exponential; Retry-After: 0 does not shorten it


def test_retry_after_is_honoured_up_to_the_cap() -> None:
    policy = llm.RetryPolicy(backoff=0.5, max_backoff=10.0)
    assert policy.delay(0, retry_after=3.0) == 3.0
    assert policy.delay(0, retry_after=60.0) == 10.0
    assert policy.delay(5) == 10.0


def test_giving_up_after_the_retries_is_a_one_line_error(server: ChatServer) -> None:
    server.behaviours = ["429"] * 10
    client = _client(server, max_retries=2)
    with pytest.raises(ReductionLabError, match="gave up after 3 attempts; last: HTTP 429"):
        client.complete(client.request(MESSAGES))
    assert len(server.requests) == 3


def test_client_errors_fail_at_once(server: ChatServer) -> None:
    server.behaviours = ["401"]
    client = _client(server)
    with pytest.raises(ReductionLabError, match="HTTP 401") as error:
        client.complete(client.request(MESSAGES))
    assert "\n" not in str(error.value)
    assert len(server.requests) == 1


def test_malformed_bodies_and_empty_answers_are_retried(server: ChatServer) -> None:
    server.behaviours = ["garbage", "empty", "ok: "]
    client = _client(server)
    completion = client.complete(client.request(MESSAGES))
    assert completion.text == PLAN and completion.attempts == 4


def test_unusable_output_is_asked_again_then_reported(server: ChatServer) -> None:
    server.behaviours = ["ok:I am sorry, I cannot plan that."]
    client = _client(server)
    completion = client.complete(client.request(MESSAGES), validate=ss.parse_initial_plan)
    assert completion.attempts == 2
    server.behaviours = ["ok:no plan here"] * 5
    with pytest.raises(ReductionLabError, match="holds no"):
        _client(server, max_retries=1).complete(
            client.request(MESSAGES), validate=ss.parse_initial_plan
        )


def test_slow_answers_time_out_and_are_retried(server: ChatServer) -> None:
    server.behaviours = ["slow"]
    client = _client(server, timeout=0.3)
    started = time.monotonic()
    completion = client.complete(client.request(MESSAGES))
    assert completion.attempts == 2 and completion.text == PLAN
    assert time.monotonic() - started < server.slow_seconds + 1.0
    server.behaviours = ["slow"] * 3
    with pytest.raises(ReductionLabError, match="APITimeoutError"):
        _client(server, timeout=0.2, max_retries=1).complete(client.request(MESSAGES))


def test_the_cache_repeats_a_run_without_calling_the_model(
    server: ChatServer, tmp_path: Path
) -> None:
    client = _client(server, tmp_path)
    first = client.complete(client.request(MESSAGES))
    again = _client(server, tmp_path).complete(client.request(MESSAGES))
    assert (first.cached, again.cached) == (False, True) and again.text == first.text
    assert len(server.requests) == 1
    # Keyed by prompt and model: another model or prompt is asked.
    other = llm.ChatClient(
        llm.EndpointSettings(server.base_url, "other-model"), cache=llm.ResponseCache(tmp_path)
    )
    other.complete(other.request(MESSAGES))
    client.complete(client.request((("user", "another task"),)))
    assert len(server.requests) == 3
    # A damaged entry is asked again and rewritten.
    path = llm.ResponseCache(tmp_path).path(client.request(MESSAGES))
    path.write_text("{", encoding="utf-8")
    assert not _client(server, tmp_path).complete(client.request(MESSAGES)).cached
    assert json.loads(path.read_text())["text"] == PLAN


def test_endpoint_settings_from_flags_and_environment() -> None:
    env = {
        llm.ENV_BASE_URL: "http://127.0.0.1:1/v1",
        llm.ENV_MODEL: "m",
        "OPENAI_API_KEY": "sk-env",
    }
    settings = llm.endpoint_settings(environ=env)
    assert (settings.base_url, settings.model, settings.api_key) == (
        "http://127.0.0.1:1/v1",
        "m",
        "sk-env",
    )
    assert "sk-env" not in repr(settings)
    flagged = llm.endpoint_settings("http://127.0.0.1:2/v1", "n", "k", environ=env)
    assert (flagged.base_url, flagged.model, flagged.api_key) == ("http://127.0.0.1:2/v1", "n", "k")
    assert llm.endpoint_settings(environ={}).api_key == "EMPTY"
    with pytest.raises(ReductionLabError, match="no LLM model"):
        llm.ChatClient(llm.endpoint_settings(environ={}))


# --------------------------------------------------------------------------- prompt


def _instance(number: int, title: str, script: tuple[str, ...]) -> Instance:
    graph = {
        "nodes": [
            {"id": 10, "class_name": "kitchen", "category": "Rooms"},
            {"id": 22, "class_name": "tv", "category": "Electronics"},
            {"id": 30, "class_name": "cup", "category": "Props"},
            {"id": 31, "class_name": "cup", "category": "Props"},
        ],
        "edges": [],
    }
    return Instance(
        f"prog{number}@scene1", 1, title, f"{title.lower()} please", graph, graph, script
    )


POOL = [
    _instance(1, "Watch TV", ("[WALK] <kitchen> (10)", "[SWITCHON] <tv> (22)")),
    _instance(2, "Drink water", ("[GRAB] <cup> (31)", "[DRINK] <cup> (31)")),
    _instance(3, "Wash cups", ("[GRAB] <cup> (30)", "[GRAB] <cup> (31)")),
    _instance(4, "Turn on TV", ("[SWITCHON] <tv> (22)",)),
]


def test_the_prompt_has_the_papers_four_parts() -> None:
    target = _instance(9, "Watch television", ("[SWITCHON] <tv> (22)",))
    source = ss.LLMSource(llm.ChatClient(llm.EndpointSettings("http://127.0.0.1:9", "m")), POOL)
    system, user = source.messages(target)
    assert system[0] == "system" and "VirtualHome" in system[1]
    text = user[1]
    assert text.endswith("Task: Watch television\nDescription: watch television please\nPlan:")
    for action, arity in ACTION_ARITY.items():
        assert llm.action_signature(action, arity) in text
    assert "cup, kitchen, tv" in text
    assert text.count("Example ") == 3
    # Examples over categories, numbered per class (two cups: (1) and (2)).
    assert "[GRAB] <cup> (1)\n[GRAB] <cup> (2)" in text
    assert "(22)" not in text
    chosen = ss.choose_examples(target, POOL)
    assert chosen[0].title == "Watch TV" and len({e.id for e in chosen}) == 3


def test_reserved_programs_are_a_stable_split_across_scenes() -> None:
    ids = [f"results/file{i}_1@scene{s}" for i in range(2000) for s in (1, 2)]
    reserved = {i for i in ids if llm.reserved_for_prompting(i)}
    share = len(reserved) / len(ids)
    assert 0.05 < share < 0.11  # the paper's 23/292 = 7.9%
    for i in range(2000):  # a program is reserved on every scene or on none
        assert (f"results/file{i}_1@scene1" in reserved) == (
            f"results/file{i}_1@scene2" in reserved
        )
    with pytest.raises(ReductionLabError):
        llm.reserved_for_prompting("x", fraction=1.5)


def test_llm_source_end_to_end_then_sgr(server: ChatServer, tmp_path: Path) -> None:
    server.behaviours = ["429", "ok:Sorry.", "ok"]
    source = ss.LLMSource(_client(server, tmp_path), POOL)
    target = _instance(9, "Watch television", ("[SWITCHON] <tv> (22)",))
    plan = source.initial_plan(target)
    assert [s.format() for s in plan.steps] == [
        "[WALK] <kitchencounter> (1)",
        "[SWITCH_ON] <tv> (1)",
    ]
    assert dict(plan.meta)["attempts"] == "3"
    result = sgr.ground(plan, target.init_graph, em.LexicalBackend())
    assert result.script() == ("[WALK] <kitchen> (10)", "[SWITCHON] <tv> (22)")
    again = ss.LLMSource(_client(server, tmp_path), POOL).initial_plan(target)
    assert dict(again.meta)["cached"] == "True" and len(server.requests) == 3


def test_openai_embeddings_backend(server: ChatServer, tmp_path: Path) -> None:
    backend = em.OpenAIBackend(
        base_url=server.base_url, model="emb", api_key="k", cache_dir=tmp_path
    )
    assert backend.name == "openai:emb"
    match = em.closest(backend, "kitchencounter", ["kitchen", "tv", "bathroom"])
    assert match.candidate == "kitchen"
    assert server.requests[0]["path"] == "/v1/embeddings"
    assert server.requests[0]["body"]["input"][0] == "kitchencounter"
    # Cached on disk: a new backend asks nothing.
    fresh = em.OpenAIBackend(base_url=server.base_url, model="emb", cache_dir=tmp_path)
    assert em.closest(fresh, "kitchencounter", ["kitchen", "tv", "bathroom"]) == match
    assert fresh.requests == 0 and len(server.requests) == 1
    server.behaviours = ["429", "garbage"]
    assert len(em.OpenAIBackend(base_url=server.base_url, model="emb").embed(["cup"])[0]) == 64
