"""The LLM of CLMASP's first phase: the paper's prompt and an OpenAI-compatible client.

Section "Couple LLMs with Answer Set Planning", Initial Plan Generation: "Given a task
description, primitive actions, environmental object categories, and three planning
examples, LLMs generate an initial plan τ_s^0. This plan uses object categories
instead of specific IDs due to LLM input capacity limitations." :func:`build_prompt`
writes exactly those four parts; the examples come from instances reserved for
prompting (:func:`reserved_for_prompting`), which are never evaluated (the paper
reserves 23 of 292 task instances).

:class:`ChatClient` talks to any OpenAI-compatible chat-completions endpoint (OpenAI,
vLLM, llama.cpp's server, Ollama) through the official ``openai`` client (the
optional extra ``llm``). The endpoint comes from arguments (the CLI's flags) or the
variables the CLI passes (:data:`ENV_BASE_URL`, :data:`ENV_MODEL`, :data:`ENV_API_KEY`,
falling back to ``OPENAI_BASE_URL`` and ``OPENAI_API_KEY``), resolved once where the
command runs: nothing here reads ``os.environ``, and the client is always given a base
URL and a key, so the ``openai`` package does not read its own variables either. Each
request has a timeout; rate limits (429, honouring ``Retry-After``), server errors,
timeouts, dropped connections and malformed answers are retried with exponential
backoff; other client errors (401, 404, ...) fail at once. Answers are cached on disk
keyed by the model and the whole request, so a run repeats without calling the model
again.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from reduction_lab.errors import ReductionLabError

ENV_BASE_URL = "REDUCTION_LAB_LLM_BASE_URL"
ENV_MODEL = "REDUCTION_LAB_LLM_MODEL"
ENV_API_KEY = "REDUCTION_LAB_LLM_API_KEY"
ENV_EMBEDDING_MODEL = "REDUCTION_LAB_EMBEDDING_MODEL"

# The paper's evaluation: 292 VirtualHome task instances, 23 reserved for prompting.
PAPER_RESERVED_FRACTION = 23 / 292


# --------------------------------------------------------------------------- prompt


@dataclass(frozen=True)
class PromptExample:
    """A planning example: a task and its plan over object categories."""

    title: str
    description: str
    lines: tuple[str, ...]


SYSTEM_PROMPT = (
    "You are the task planner of a household robot in the VirtualHome simulator. "
    "Given a task, the robot's primitive actions and the categories of the objects in "
    "the home, write a plan: one action per line, in VirtualHome's script format "
    "'[ACTION] <object_category> (1)', numbering objects of the same category 1, 2, ... "
    "Use only the listed actions and object categories. Answer with the plan only."
)


def action_signature(action: str, arity: int) -> str:
    """``[PUTIN] <object> (1) <object> (1)``: an action as the prompt lists it."""
    return " ".join([f"[{action}]"] + ["<object> (1)"] * arity)


def build_prompt(
    title: str,
    description: str,
    actions: Mapping[str, int],
    categories: Sequence[str],
    examples: Sequence[PromptExample],
) -> tuple[tuple[str, str], ...]:
    """The chat messages of the paper's prompt: task, primitive actions, object
    categories and planning examples (role, content)."""
    parts = ["Primitive actions:"]
    parts += [action_signature(a, n) for a, n in sorted(actions.items())]
    parts += ["", "Object categories in the environment:", ", ".join(sorted(set(categories)))]
    for number, example in enumerate(examples, start=1):
        parts += ["", f"Example {number}:", f"Task: {example.title}"]
        if example.description:
            parts.append(f"Description: {example.description}")
        parts += ["Plan:", *example.lines]
    parts += ["", f"Task: {title}"]
    if description:
        parts.append(f"Description: {description}")
    parts.append("Plan:")
    return (("system", SYSTEM_PROMPT), ("user", "\n".join(parts)))


def program_id(instance_id: str) -> str:
    """The program an instance id (``PROGRAM@sceneN``) was made from."""
    return instance_id.split("@", 1)[0]


def reserved_for_prompting(
    instance_id: str, fraction: float = PAPER_RESERVED_FRACTION, seed: int = 0
) -> bool:
    """Whether an instance's program is reserved for prompting examples (never evaluated).

    Decided by a hash of the program id and ``seed``, so a program is reserved on every
    scene at once and the split does not depend on which instances a file holds.
    """
    if not 0.0 <= fraction < 1.0:
        raise ReductionLabError(f"reserved fraction {fraction} is not in [0, 1)")
    digest = hashlib.sha256(f"{seed}:{program_id(instance_id)}".encode()).digest()
    return int.from_bytes(digest[:8], "big") / 2**64 < fraction


# --------------------------------------------------------------------------- endpoint


@dataclass(frozen=True)
class EndpointSettings:
    """Where the model is: base URL (``None``: the ``openai`` client's default), model
    name and key (``EMPTY`` for servers that take none, as vLLM's convention)."""

    base_url: str | None
    model: str | None
    api_key: str = field(repr=False, default="EMPTY")


def endpoint_settings(
    base_url: str | None = None,
    model: str | None = None,
    api_key: str | None = None,
    *,
    environ: Mapping[str, str],
) -> EndpointSettings:
    """Flags first, then ``REDUCTION_LAB_LLM_*``, then ``OPENAI_BASE_URL``/``OPENAI_API_KEY``
    of ``environ`` (the CLI passes its process's variables; ``{}``: the flags alone)."""
    env = environ
    base = base_url or env.get(ENV_BASE_URL) or env.get("OPENAI_BASE_URL") or None
    key = api_key or env.get(ENV_API_KEY) or env.get("OPENAI_API_KEY") or "EMPTY"
    return EndpointSettings(base, model or env.get(ENV_MODEL) or None, key)


@dataclass(frozen=True)
class RetryPolicy:
    """Per-request timeout (seconds), retries after the first attempt, and exponential
    backoff ``backoff * 2**k`` capped at ``max_backoff`` (a ``Retry-After`` header
    of a 429 answer is honoured up to the cap)."""

    timeout: float = 60.0
    max_retries: int = 4
    backoff: float = 1.0
    max_backoff: float = 30.0

    def delay(self, attempt: int, retry_after: float | None = None) -> float:
        wait = self.backoff * 2**attempt
        if retry_after is not None:
            wait = max(wait, retry_after)
        return min(wait, self.max_backoff)


def _import_openai() -> Any:
    try:
        import openai
    except ImportError as error:
        raise ReductionLabError(
            "the LLM and OpenAI embeddings need the openai package: "
            "pip install 'reduction-lab[llm]'"
        ) from error
    return openai


OPENAI_BASE_URL = "https://api.openai.com/v1"
"""The ``openai`` client's own default endpoint, passed explicitly: given no base URL the
client would read ``$OPENAI_BASE_URL`` of the process it runs in (a worker's)."""


def _client(settings: EndpointSettings, timeout: float) -> Any:
    openai = _import_openai()
    return openai.OpenAI(
        api_key=settings.api_key,
        base_url=settings.base_url or OPENAI_BASE_URL,
        timeout=timeout,
        max_retries=0,
    )


def write_atomic(path: Path, text: str) -> None:
    """Write a file so that a reader never sees half of it (temporary file + rename)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    temporary.write_text(text, encoding="utf-8")
    os.replace(temporary, path)


class MalformedOutput(Exception):
    """The model answered, but not with something usable (retried)."""


def _retry_after(error: Any) -> float | None:
    response = getattr(error, "response", None)
    if response is None:
        return None
    value = response.headers.get("retry-after")
    try:
        return float(value) if value is not None else None
    except ValueError:
        return None


def _call_with_retries(
    action: Callable[[], Any], policy: RetryPolicy, where: str, sleep: Callable[[float], None]
) -> tuple[Any, int]:
    """Run ``action``; retry what is transient; return (result, attempts)."""
    openai = _import_openai()
    transient = (
        openai.RateLimitError,
        openai.APITimeoutError,
        openai.APIConnectionError,
        openai.InternalServerError,
        openai.APIResponseValidationError,
        MalformedOutput,
    )
    last = ""
    for attempt in range(policy.max_retries + 1):
        try:
            return action(), attempt + 1
        except transient as error:
            last = _describe(error)
            if attempt == policy.max_retries:
                break
            sleep(policy.delay(attempt, _retry_after(error)))
        except openai.APIStatusError as error:
            raise ReductionLabError(f"{where}: {_describe(error)}") from error
        except openai.APIError as error:
            raise ReductionLabError(f"{where}: {_describe(error)}") from error
    raise ReductionLabError(
        f"{where}: gave up after {policy.max_retries + 1} attempts; last: {last}"
    )


def _describe(error: BaseException) -> str:
    status = getattr(error, "status_code", None)
    text = str(error).splitlines()[0] if str(error) else type(error).__name__
    prefix = f"HTTP {status} " if status is not None else ""
    return f"{prefix}{type(error).__name__}: {text[:200]}"


# --------------------------------------------------------------------------- chat


@dataclass(frozen=True)
class ChatRequest:
    """One chat-completions request; its :meth:`key` names its cache entry."""

    model: str
    messages: tuple[tuple[str, str], ...]
    temperature: float = 0.0
    max_tokens: int = 1024

    def payload(self) -> dict[str, Any]:
        return {
            "model": self.model,
            "messages": [{"role": r, "content": c} for r, c in self.messages],
            "temperature": self.temperature,
            "max_tokens": self.max_tokens,
        }

    def key(self) -> str:
        text = json.dumps(self.payload(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()


@dataclass(frozen=True)
class Completion:
    """The model's answer; ``cached`` when it came from disk, ``attempts`` made."""

    text: str
    model: str
    cached: bool
    attempts: int


class ResponseCache:
    """Answers on disk: ``DIR/chat/<sha256 of the request>.json``."""

    def __init__(self, directory: Path) -> None:
        self.directory = Path(directory)

    def path(self, request: ChatRequest) -> Path:
        return self.directory / "chat" / f"{request.key()}.json"

    def get(self, request: ChatRequest) -> str | None:
        path = self.path(request)
        if not path.is_file():
            return None
        try:
            record = json.loads(path.read_text(encoding="utf-8"))
            if record["request"] != request.payload():
                return None
            return str(record["text"])
        except (json.JSONDecodeError, KeyError, TypeError):
            return None  # a damaged entry is asked again and rewritten

    def put(self, request: ChatRequest, text: str, model: str) -> None:
        record = {
            "request": request.payload(),
            "text": text,
            "model": model,
            "created": time.time(),
        }
        write_atomic(self.path(request), json.dumps(record, indent=1))


class ChatClient:
    """Chat completions with timeouts, retries with backoff and the on-disk cache."""

    def __init__(
        self,
        settings: EndpointSettings,
        policy: RetryPolicy | None = None,
        cache: ResponseCache | None = None,
        sleep: Callable[[float], None] = time.sleep,
    ) -> None:
        if not settings.model:
            raise ReductionLabError(f"no LLM model: pass --llm-model or set ${ENV_MODEL}")
        self.settings = settings
        self.policy = policy or RetryPolicy()
        self.cache = cache
        self._sleep = sleep
        self._openai: Any = None
        self.requests = 0

    @property
    def model(self) -> str:
        assert self.settings.model is not None
        return self.settings.model

    def request(
        self, messages: Sequence[tuple[str, str]], temperature: float = 0.0, max_tokens: int = 1024
    ) -> ChatRequest:
        return ChatRequest(self.model, tuple((r, c) for r, c in messages), temperature, max_tokens)

    def complete(
        self, request: ChatRequest, validate: Callable[[str], object] | None = None
    ) -> Completion:
        """The model's answer to ``request``; ``validate`` raises :class:`MalformedOutput`
        (or ``ValueError``) on an answer that cannot be used, which is then asked again."""
        if self.cache is not None:
            text = self.cache.get(request)
            if text is not None:
                return Completion(text, request.model, cached=True, attempts=0)
        if self._openai is None:
            self._openai = _client(self.settings, self.policy.timeout)

        def attempt() -> str:
            self.requests += 1
            try:
                response = self._openai.chat.completions.create(**request.payload())
            except ValueError as error:  # a body that is not JSON
                raise MalformedOutput(f"the body is not JSON ({error})") from error
            choices = getattr(response, "choices", None)
            if not choices or getattr(choices[0], "message", None) is None:
                raise MalformedOutput("the answer has no choices")
            content = choices[0].message.content
            if not isinstance(content, str) or not content.strip():
                raise MalformedOutput("the answer is empty")
            if validate is not None:
                try:
                    validate(content)
                except ValueError as error:
                    raise MalformedOutput(str(error)) from error
            return content

        where = f"LLM {request.model} at {self.settings.base_url or 'the OpenAI API'}"
        text, attempts = _call_with_retries(attempt, self.policy, where, self._sleep)
        if self.cache is not None:
            self.cache.put(request, text, request.model)
        return Completion(text, request.model, cached=False, attempts=attempts)


def create_embeddings(
    settings: EndpointSettings,
    model: str,
    texts: Sequence[str],
    *,
    timeout: float = 30.0,
    max_retries: int = 3,
    sleep: Callable[[float], None] = time.sleep,
) -> list[tuple[float, ...]]:
    """Embeddings of ``texts`` from an OpenAI-compatible ``/embeddings`` endpoint."""
    client = _client(settings, timeout)
    policy = RetryPolicy(timeout=timeout, max_retries=max_retries)

    def attempt() -> list[tuple[float, ...]]:
        try:
            response = client.embeddings.create(model=model, input=list(texts))
        except ValueError as error:  # a body that is not JSON
            raise MalformedOutput(f"the body is not JSON ({error})") from error
        data = sorted(getattr(response, "data", None) or [], key=lambda d: d.index)
        if len(data) != len(texts):
            raise MalformedOutput(f"{len(data)} embeddings for {len(texts)} texts")
        vectors = [tuple(float(x) for x in d.embedding) for d in data]
        if any(not v for v in vectors):
            raise MalformedOutput("an empty embedding")
        return vectors

    where = f"embeddings {model} at {settings.base_url or 'the OpenAI API'}"
    vectors, _ = _call_with_retries(attempt, policy, where, sleep)
    return vectors
