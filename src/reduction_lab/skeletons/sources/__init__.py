"""Where initial plans τ_s^0 come from: an LLM, a replay file, or a seeded noise model.

CLMASP (Section "Couple LLMs with Answer Set Planning") starts from an LLM's initial
plan over object categories, which SGR then grounds (:mod:`reduction_lab.skeletons.sgr`).
Three sources give such a plan for an :class:`~reduction_lab.virtualhome.instances.Instance`:

- :class:`LLMSource`: the paper's prompt (:func:`reduction_lab.skeletons.llm.build_prompt`)
  sent to an OpenAI-compatible endpoint, with three examples from instances reserved
  for prompting.
- :class:`ReplaySource`: a JSONL file of recorded LLM outputs, one object a line,
  ``{"instance": ID, "output": TEXT}`` (the model's raw answer) or
  ``{"instance": ID, "plan": [LINE, ...]}``; an optional ``"model"`` is reported.
- :class:`SyntheticSource`: a seeded noise model over the instance's ground-truth
  plan that makes the errors the paper describes of LLM plans (:class:`NoiseModel`,
  named levels in :data:`NOISE_LEVELS`). CI and the offline benchmarks use it.

An initial plan is a tuple of :class:`RoughStep`: an action and object terms as the
LLM wrote them, which may not be VirtualHome's (``[TURN_ON] <tv>``,
``<kitchencounter>``) and name categories, with an optional instance number, never
node ids.
"""

from reduction_lab.skeletons.sources.llm import LLMSource, choose_examples, prompt_example
from reduction_lab.skeletons.sources.replay import ReplaySource
from reduction_lab.skeletons.sources.rough import (
    Corruption,
    InitialPlan,
    RoughObject,
    RoughStep,
    SkeletonSource,
    category_form,
    ground_truth,
    parse_initial_plan,
    parse_step,
    scene_classes,
)
from reduction_lab.skeletons.sources.synthetic import (
    ACTION_SYNONYMS,
    BUILTIN_HALLUCINATIONS,
    NOISE_LEVELS,
    PREPARATORY,
    NoiseModel,
    NoiseVocabulary,
    SyntheticSource,
    corrupt,
    misnamings,
    noise_model,
    plural,
    stable_seed,
)

__all__ = [
    "ACTION_SYNONYMS",
    "BUILTIN_HALLUCINATIONS",
    "NOISE_LEVELS",
    "PREPARATORY",
    "Corruption",
    "InitialPlan",
    "LLMSource",
    "NoiseModel",
    "NoiseVocabulary",
    "ReplaySource",
    "RoughObject",
    "RoughStep",
    "SkeletonSource",
    "SyntheticSource",
    "category_form",
    "choose_examples",
    "corrupt",
    "ground_truth",
    "misnamings",
    "noise_model",
    "parse_initial_plan",
    "parse_step",
    "plural",
    "prompt_example",
    "scene_classes",
    "stable_seed",
]
