"""A seeded noise model over an instance's ground-truth plan that makes the errors the
paper describes of LLM plans (:class:`NoiseModel`, named levels in :data:`NOISE_LEVELS`).
CI and the offline benchmarks use it.
"""

from __future__ import annotations

import hashlib
import random
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

from reduction_lab.errors import ReductionLabError
from reduction_lab.skeletons.sources.rough import (
    Corruption,
    CorruptionKind,
    InitialPlan,
    RoughObject,
    RoughStep,
    category_form,
    ground_truth,
    scene_classes,
)
from reduction_lab.virtualhome import files
from reduction_lab.virtualhome.instances import Instance
from reduction_lab.virtualhome.scripts import ScriptLine

# Preparatory actions an LLM plan tends to leave out (the paper: "an LLM-generated plan
# might skip essential actions like plugin washing_machine before switch_on").
PREPARATORY = frozenset({"WALK", "FIND", "TURNTO", "LOOKAT", "OPEN", "PLUGIN", "STANDUP"})

# Action names that LLMs write for VirtualHome's actions; none is a VirtualHome action,
# even with its underscores removed.
ACTION_SYNONYMS: Mapping[str, tuple[str, ...]] = {
    "WALK": ("GOTO", "GO_TO", "NAVIGATE"),
    "FIND": ("LOCATE", "SEARCH"),
    "GRAB": ("PICKUP", "PICK_UP", "TAKE"),
    "PUTBACK": ("PLACE", "PUT", "PUT_DOWN"),
    "PUTIN": ("PUT_INSIDE", "INSERT"),
    "SWITCHON": ("TURN_ON", "TURNON", "POWER_ON"),
    "SWITCHOFF": ("TURN_OFF", "TURNOFF"),
    "OPEN": ("UNCLOSE", "OPEN_UP"),
    "CLOSE": ("SHUT",),
    "LOOKAT": ("LOOK", "VIEW"),
    "TURNTO": ("FACE", "TURN_TOWARDS"),
    "SIT": ("SIT_DOWN", "SITDOWN"),
    "STANDUP": ("STAND", "GET_UP"),
    "PLUGIN": ("PLUG", "CONNECT"),
    "WASH": ("CLEAN",),
    "DRINK": ("SIP",),
    "WIPE": ("DUST",),
    "TYPE": ("KEYBOARD_TYPE",),
    "LIE": ("LIE_DOWN",),
    "POUR": ("POUR_INTO",),
    "WATCH": ("SEE",),
    "READ": ("PERUSE",),
}

# Hallucinations when no resource files are at hand: household objects that
# VirtualHome has no class for.
BUILTIN_HALLUCINATIONS = (
    "blender",
    "dishwasher",
    "toaster_oven",
    "laundry_basket",
    "spice_rack",
    "ironing_board",
    "umbrella",
    "vacuum_cleaner",
)


@dataclass(frozen=True)
class NoiseModel:
    """The noise model of :class:`SyntheticSource`; every probability is in [0, 1].

    Applied to the ground-truth plan, in this order, with one seeded generator:

    1. ``drop_preparatory``: each step whose action is in :data:`PREPARATORY` (WALK,
       FIND, TURNTO, LOOKAT, OPEN, PLUGIN, STANDUP) is left out (at least one step
       stays): the missing preparatory actions, e.g. PLUGIN before SWITCHON.
    2. ``swap``: each pair of neighbouring steps is swapped.
    3. ``hallucinate``: after each step a step on an object that the scene does not
       have is inserted (``[FIND]``/``[GRAB]``/``[TURNTO]``/``[LOOKAT]`` of a class of
       VirtualHome's ``properties_data.json`` absent from the scene).
    4. ``misname``: each object category of the plan is, everywhere in it, renamed to a
       name that is not in the environment: run together (``kitchencounter`` for
       ``kitchen_counter``), a plural (``cups``), or a synonym from VirtualHome's
       ``class_name_equivalence.json`` (``face_cream`` for ``after_shave``), one of
       those that apply, at random.
    5. ``action_synonym``: each step's action is replaced by a name that is not a
       VirtualHome action (:data:`ACTION_SYNONYMS`: ``TURN_ON`` for ``SWITCHON``).

    Objects are always written as categories with instance numbers (``<cup> (2)``),
    never node ids, as the paper's LLM plans are ("this plan uses object categories
    instead of specific IDs").
    """

    drop_preparatory: float = 0.0
    swap: float = 0.0
    hallucinate: float = 0.0
    misname: float = 0.0
    action_synonym: float = 0.0

    def __post_init__(self) -> None:
        for name, value in asdict(self).items():
            if not 0.0 <= value <= 1.0:
                raise ReductionLabError(f"noise parameter {name}={value} is not in [0, 1]")


NOISE_LEVELS: Mapping[str, NoiseModel] = {
    "none": NoiseModel(),
    "low": NoiseModel(
        drop_preparatory=0.2, swap=0.05, hallucinate=0.05, misname=0.2, action_synonym=0.05
    ),
    "high": NoiseModel(
        drop_preparatory=0.5, swap=0.15, hallucinate=0.15, misname=0.4, action_synonym=0.15
    ),
    # `high` with every rate times 1.2: calibrated so that -ASP's whole-plan R_exec on the
    # 209 instances of docs/results.md is the paper's GPT-4o figure, 15.24 % (14.35 %
    # with the default SGR backend; `python tools/calibrate_noise.py`, docs/sgr.md).
    "paper": NoiseModel(
        drop_preparatory=0.6, swap=0.18, hallucinate=0.18, misname=0.48, action_synonym=0.18
    ),
}


def noise_model(spec: str) -> NoiseModel:
    """A named level (``none``, ``low``, ``high``, ``paper``) or ``key=value,...`` over a level:
    ``high,swap=0`` or ``misname=0.3``."""
    base, overrides = NOISE_LEVELS["none"], {}
    for part in filter(None, (p.strip() for p in spec.split(","))):
        if "=" not in part:
            if part not in NOISE_LEVELS:
                raise ReductionLabError(
                    f"noise level {part!r}: the levels are {', '.join(NOISE_LEVELS)}"
                )
            base = NOISE_LEVELS[part]
            continue
        key, _, value = part.partition("=")
        if key.strip() not in NoiseModel.__dataclass_fields__:
            raise ReductionLabError(
                f"noise parameter {key.strip()!r}: the parameters are "
                f"{', '.join(NoiseModel.__dataclass_fields__)}"
            )
        try:
            overrides[key.strip()] = float(value)
        except ValueError as error:
            raise ReductionLabError(f"noise parameter {part!r}: not a number") from error
    return replace(base, **overrides)


@dataclass(frozen=True)
class NoiseVocabulary:
    """Names the noise model draws from: object classes VirtualHome knows (for
    hallucinations) and synonyms of class names (``class_name_equivalence.json``)."""

    classes: tuple[str, ...]
    synonyms: Mapping[str, tuple[str, ...]] = field(hash=False)

    @staticmethod
    def from_resources(resources_dir: Path) -> NoiseVocabulary:
        """From VirtualHome's ``properties_data.json`` and ``class_name_equivalence.json``."""
        from reduction_lab.virtualhome.simulator import check_resource

        for name in ("properties_data.json", "class_name_equivalence.json"):
            check_resource(resources_dir / name)
        properties = files.read_json(resources_dir / "properties_data.json")
        equivalence = files.read_json(resources_dir / "class_name_equivalence.json")
        synonyms: dict[str, set[str]] = {}
        for name, others in equivalence.items():
            group = {name, *others}
            for member in group:
                synonyms.setdefault(member, set()).update(group - {member})
        return NoiseVocabulary(
            tuple(sorted(properties)), {k: tuple(sorted(v)) for k, v in sorted(synonyms.items())}
        )

    @staticmethod
    def builtin() -> NoiseVocabulary:
        """A small vocabulary for when no resource files are at hand."""
        return NoiseVocabulary(
            BUILTIN_HALLUCINATIONS,
            {
                "tv": ("television",),
                "sofa": ("couch",),
                "fridge": ("refrigerator",),
                "kitchen_counter": ("countertop",),
                "faucet": ("tap",),
            },
        )


def plural(name: str) -> str:
    """The English plural of a category name's last word."""
    if name.endswith(("s", "x", "ch", "sh")):
        return name + "es"
    if name.endswith("y") and len(name) > 1 and name[-2] not in "aeiou":
        return name[:-1] + "ies"
    return name + "s"


def misnamings(
    name: str, vocabulary: NoiseVocabulary, valid: frozenset[str]
) -> dict[str, tuple[str, ...]]:
    """The names not in ``valid`` that the noise model may write for category ``name``,
    by kind: ``compound`` (underscores removed), ``plural``, ``synonym``."""
    kinds: dict[str, tuple[str, ...]] = {}
    if "_" in name and name.replace("_", "") not in valid:
        kinds["compound"] = (name.replace("_", ""),)
    if plural(name) not in valid:
        kinds["plural"] = (plural(name),)
    synonyms = tuple(
        s
        for s in vocabulary.synonyms.get(name, ())
        if s not in valid and s.replace("_", "") != name.replace("_", "")
    )
    if synonyms:
        kinds["synonym"] = synonyms
    return kinds


def stable_seed(*parts: object) -> int:
    """A seed from values, the same in every process (unlike ``hash``)."""
    digest = hashlib.sha256(":".join(map(str, parts)).encode()).digest()
    return int.from_bytes(digest[:8], "big")


def corrupt(
    lines: Sequence[ScriptLine],
    valid: frozenset[str],
    model: NoiseModel,
    vocabulary: NoiseVocabulary,
    seed: int,
) -> tuple[tuple[RoughStep, ...], tuple[int | None, ...], tuple[Corruption, ...]]:
    """The noise model on a node-id plan (pure): steps, their origins and the errors."""
    rng = random.Random(seed)
    steps = list(category_form(lines))
    origin: list[int | None] = list(range(len(steps)))
    corruptions: list[Corruption] = []

    kept = [
        i
        for i, s in enumerate(steps)
        if not (s.action in PREPARATORY and rng.random() < model.drop_preparatory)
    ]
    if not kept and steps:
        kept = [len(steps) - 1]
    dropped = [steps[i].format() for i in range(len(steps)) if i not in set(kept)]
    steps, origin = [steps[i] for i in kept], [origin[i] for i in kept]

    i = 0
    while i + 1 < len(steps):
        if rng.random() < model.swap:
            steps[i], steps[i + 1] = steps[i + 1], steps[i]
            origin[i], origin[i + 1] = origin[i + 1], origin[i]
            corruptions.append(
                Corruption(CorruptionKind.SWAP, i, steps[i + 1].format(), steps[i].format())
            )
            i += 2
        else:
            i += 1

    absent = [c for c in vocabulary.classes if c not in valid]
    if absent and model.hallucinate > 0:
        out_steps, out_origin = [], []
        for step, source in zip(steps, origin, strict=True):
            out_steps.append(step)
            out_origin.append(source)
            if rng.random() < model.hallucinate:
                action = rng.choice(("FIND", "GRAB", "TURNTO", "LOOKAT"))
                invented = RoughStep(action, (RoughObject(rng.choice(absent), 1),))
                out_steps.append(invented)
                out_origin.append(None)
        steps, origin = out_steps, out_origin
    for index, source in enumerate(origin):
        if source is None:
            corruptions.append(
                Corruption(CorruptionKind.HALLUCINATE, index, "", steps[index].format())
            )

    renamed: dict[str, tuple[str, str]] = {}
    for name in sorted({o.name for s in steps for o in s.objects if o.name in valid}):
        if rng.random() < model.misname:
            kinds = misnamings(name, vocabulary, valid)
            if kinds:
                kind = rng.choice(sorted(kinds))
                renamed[name] = (kind, rng.choice(kinds[kind]))
    for index, step in enumerate(steps):
        objects = []
        for obj in step.objects:
            if obj.name in renamed:
                kind, new = renamed[obj.name]
                corruptions.append(
                    Corruption(CorruptionKind(f"misname:{kind}"), index, obj.name, new)
                )
                obj = RoughObject(new, obj.number)
            objects.append(obj)
        steps[index] = RoughStep(step.action, tuple(objects))

    for index, step in enumerate(steps):
        if step.action in ACTION_SYNONYMS and rng.random() < model.action_synonym:
            new = rng.choice(ACTION_SYNONYMS[step.action])
            corruptions.append(Corruption(CorruptionKind.ACTION_SYNONYM, index, step.action, new))
            steps[index] = RoughStep(new, step.objects)

    corruptions += [Corruption(CorruptionKind.DROP_PREPARATORY, -1, text, "") for text in dropped]
    return tuple(steps), tuple(origin), tuple(corruptions)


class SyntheticSource:
    """Initial plans from the ground truth through a :class:`NoiseModel` (seeded per
    instance: the plan of an instance does not depend on order or parallelism)."""

    def __init__(
        self,
        model: NoiseModel | str = "low",
        seed: int = 0,
        vocabulary: NoiseVocabulary | None = None,
        level: str | None = None,
    ) -> None:
        if isinstance(model, str):
            level, model = level or model, noise_model(model)
        self.model = model
        self.level = level
        self.seed = seed
        self.vocabulary = vocabulary or NoiseVocabulary.builtin()

    @property
    def name(self) -> str:
        return f"synthetic:{self.level}" if self.level else "synthetic"

    def describe(self) -> dict[str, Any]:
        return {
            "source": "synthetic",
            "level": self.level,
            "seed": self.seed,
            "noise": asdict(self.model),
        }

    def initial_plan(self, instance: Instance) -> InitialPlan:
        steps, origin, corruptions = corrupt(
            ground_truth(instance),
            scene_classes(instance.initial),
            self.model,
            self.vocabulary,
            stable_seed(self.seed, instance.id),
        )
        return InitialPlan(
            instance.id,
            self.name,
            steps,
            "".join(s.format() + "\n" for s in steps),
            origin,
            corruptions,
        )
