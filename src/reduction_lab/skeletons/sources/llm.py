"""The paper's prompt (:func:`reduction_lab.skeletons.llm.build_prompt`) sent to an
OpenAI-compatible endpoint, with three examples from instances reserved for prompting.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from reduction_lab.errors import ReductionLabError
from reduction_lab.skeletons import llm
from reduction_lab.skeletons.embeddings import lexical_vector
from reduction_lab.skeletons.similarity import cosine
from reduction_lab.skeletons.sources.rough import (
    InitialPlan,
    category_form,
    ground_truth,
    parse_initial_plan,
    scene_classes,
)
from reduction_lab.virtualhome.instances import Instance
from reduction_lab.virtualhome.scripts import ACTION_ARITY


def prompt_example(instance: Instance) -> llm.PromptExample:
    """A reserved instance as a planning example: its reference plan over categories."""
    steps = category_form(ground_truth(instance))
    return llm.PromptExample(instance.title, instance.description, tuple(s.format() for s in steps))


def choose_examples(
    instance: Instance, pool: Sequence[Instance], count: int = 3
) -> tuple[Instance, ...]:
    """The ``count`` reserved instances whose task reads most like this one's
    (lexical cosine of title and description; ties by id), one per program."""
    target = lexical_vector(f"{instance.title} {instance.description}")
    seen: set[str] = {llm.program_id(instance.id)}
    scored = sorted(
        pool, key=lambda e: (-cosine(target, lexical_vector(f"{e.title} {e.description}")), e.id)
    )
    chosen = []
    for example in scored:
        program = llm.program_id(example.id)
        if program not in seen:
            seen.add(program)
            chosen.append(example)
        if len(chosen) == count:
            break
    return tuple(chosen)


class LLMSource:
    """Initial plans from an LLM given the paper's prompt (three reserved examples)."""

    def __init__(
        self,
        client: llm.ChatClient,
        pool: Sequence[Instance],
        examples: int = 3,
        temperature: float = 0.0,
    ) -> None:
        if examples and len(pool) < examples:
            raise ReductionLabError(
                f"the LLM prompt needs {examples} reserved example instances, got {len(pool)}"
            )
        self.client = client
        self.pool = tuple(pool)
        self.examples = examples
        self.temperature = temperature

    @property
    def name(self) -> str:
        return f"llm:{self.client.model}"

    def describe(self) -> dict[str, Any]:
        return {
            "source": "llm",
            "model": self.client.model,
            "base_url": self.client.settings.base_url,
            "examples": self.examples,
            "temperature": self.temperature,
            "pool": len(self.pool),
        }

    def messages(self, instance: Instance) -> tuple[tuple[str, str], ...]:
        examples = [prompt_example(e) for e in choose_examples(instance, self.pool, self.examples)]
        return llm.build_prompt(
            instance.title,
            instance.description,
            ACTION_ARITY,
            sorted(scene_classes(instance.initial)),
            examples,
        )

    def initial_plan(self, instance: Instance) -> InitialPlan:
        request = self.client.request(self.messages(instance), self.temperature)
        completion = self.client.complete(request, validate=parse_initial_plan)
        meta = (
            ("model", completion.model),
            ("cached", str(completion.cached)),
            ("attempts", str(completion.attempts)),
        )
        return InitialPlan(
            instance.id, self.name, parse_initial_plan(completion.text), completion.text, meta=meta
        )
