"""Agreement of the ASP world model with VirtualHome's evolving-graph executor.

Two checks. Replay: the ground-truth script of each
instance, fixed as ``occurs`` facts, must be consistent in the model, and the final
state the model derives must equal the simulator's final graph. Perturbation: scripts
with steps dropped or swapped are judged by both; a script the model accepts and the
simulator rejects is a false accept, which must not happen ("a plan we call
executable must execute").
"""

from __future__ import annotations

import random
from collections import Counter
from collections.abc import Callable, Iterable, Iterator, Set
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from reduction_lab import jobs
from reduction_lab.errors import ReductionLabError
from reduction_lab.virtualhome import files, simulator, world_model
from reduction_lab.virtualhome.data import DataDir
from reduction_lab.virtualhome.instances import Instance
from reduction_lab.virtualhome.scene import Relation
from reduction_lab.virtualhome.scripts import ScriptLine, format_script, parse_script, to_node_ids

# Relations compared exactly, and the character's states SITTING/LYING with the rest.
EXACT_RELATIONS = (Relation.INSIDE, Relation.ON, Relation.HOLDS_RH, Relation.HOLDS_LH)


@dataclass(frozen=True)
class ReplayResult:
    """One instance's replay: whether the model agrees, and why not."""

    id: str
    scene: int
    actions: frozenset[str]
    agree: bool
    why: str


@dataclass(frozen=True)
class PerturbationResult:
    """One perturbed script: how it was made and what each side said."""

    id: str
    kind: str
    script: tuple[str, ...]
    model_accepts: bool
    simulator_accepts: bool
    model_reason: str
    simulator_reason: str


@dataclass(frozen=True)
class InstanceResult:
    replay: ReplayResult
    perturbations: tuple[PerturbationResult, ...]


@dataclass(frozen=True)
class Report:
    """The aggregate of :class:`InstanceResult` s, in the form ``vh agree`` prints."""

    replays: tuple[ReplayResult, ...]
    perturbations: tuple[PerturbationResult, ...] = field(default=())

    def confusion(self) -> dict[str, int]:
        counts: Counter[str] = Counter()
        for p in self.perturbations:
            if p.model_accepts and p.simulator_accepts:
                counts["both_accept"] += 1
            elif not p.model_accepts and not p.simulator_accepts:
                counts["both_reject"] += 1
            elif p.model_accepts:
                counts["model_only"] += 1
            else:
                counts["simulator_only"] += 1
        return {
            key: counts[key]
            for key in ("both_accept", "both_reject", "model_only", "simulator_only")
        }

    def to_json(self) -> dict[str, Any]:
        per_action: dict[str, Counter[str]] = {}
        per_scene: dict[int, Counter[str]] = {}
        for r in self.replays:
            for action in r.actions:
                per_action.setdefault(action, Counter())["instances"] += 1
                per_action[action]["agree"] += int(r.agree)
            per_scene.setdefault(r.scene, Counter())["instances"] += 1
            per_scene[r.scene]["agree"] += int(r.agree)
        kinds: dict[str, Counter[str]] = {}
        for p in self.perturbations:
            kinds.setdefault(p.kind, Counter())[_cell(p)] += 1
        return {
            "replay": {
                "instances": len(self.replays),
                "agree": sum(r.agree for r in self.replays),
                "disagreements": [{"id": r.id, "why": r.why} for r in self.replays if not r.agree],
            },
            "perturbation": self.confusion(),
            "replay_per_scene": {str(s): dict(c) for s, c in sorted(per_scene.items())},
            "replay_per_action": {a: dict(c) for a, c in sorted(per_action.items())},
            "perturbation_per_kind": {k: dict(c) for k, c in sorted(kinds.items())},
            "model_only": [
                {
                    "id": p.id,
                    "kind": p.kind,
                    "script": list(p.script),
                    "simulator": p.simulator_reason,
                }
                for p in self.perturbations
                if p.model_accepts and not p.simulator_accepts
            ],
        }

    def to_text(self) -> str:
        report = self.to_json()
        replay = report["replay"]
        lines = [f"replay: {replay['agree']} of {replay['instances']} instances agree"]
        for scene, counts in report["replay_per_scene"].items():
            lines.append(f"  scene {scene}: {counts.get('agree', 0)} of {counts['instances']}")
        for action, counts in report["replay_per_action"].items():
            lines.append(f"  {action:12s} {counts.get('agree', 0)} of {counts['instances']}")
        for item in replay["disagreements"]:
            lines.append(f"  disagreement {item['id']}: {item['why']}")
        confusion = report["perturbation"]
        lines.append("perturbation: " + ", ".join(f"{k} {v}" for k, v in confusion.items()))
        for item in report["model_only"]:
            lines.append(f"  FALSE ACCEPT {item['id']} ({item['kind']}): {item['simulator']}")
        return "\n".join(lines)


def _cell(p: PerturbationResult) -> str:
    if p.model_accepts == p.simulator_accepts:
        return "both_accept" if p.model_accepts else "both_reject"
    return "model_only" if p.model_accepts else "simulator_only"


def configure_simulator(located: DataDir) -> None:
    """Point the simulator at the data directory's resource files."""
    simulator.configure(located.resources_dir)


def instance_lines(instance: Instance) -> tuple[ScriptLine, ...]:
    """The instance's ground-truth script, parsed (node-id form)."""
    return parse_script("\n".join(instance.script), filename=f"{instance.id}:script")


def _difference(what: str, ours: Set[Any], theirs: Set[Any]) -> str:
    """``what``, with up to three elements that only the model or only the simulator has."""
    only_model, only_simulator = sorted(ours - theirs)[:3], sorted(theirs - ours)[:3]
    return f"{what}: model-only {only_model}, simulator-only {only_simulator}"


def compare(replay: world_model.Replay, expected: world_model.WorldState) -> str | None:
    """``None`` when the model's final state equals the simulator's, else what differs.

    States and INSIDE, ON and HOLDS are compared exactly; CLOSE and FACING too, except
    for the pairs ``replay.uncertain_close`` and ``replay.uncertain_facing``.
    """
    model = replay.final
    if model.states != expected.states:
        return _difference("states differ", model.states, expected.states)
    for kind in EXACT_RELATIONS:
        ours, theirs = model.restricted([kind]), expected.restricted([kind])
        if ours != theirs:
            return _difference(f"{kind} differs", ours, theirs)

    loose = ((Relation.CLOSE, replay.uncertain_close), (Relation.FACING, replay.uncertain_facing))
    for kind, uncertain in loose:
        ours = frozenset(r for r in model.restricted([kind]) if (r[0], r[2]) not in uncertain)
        theirs = frozenset(r for r in expected.restricted([kind]) if (r[0], r[2]) not in uncertain)
        if ours != theirs:
            return _difference(f"{kind} differs", ours, theirs)
    return None


def replay_instance(instance: Instance, facts: world_model.GraphFacts) -> ReplayResult:
    """Replay the ground-truth script in the model and compare with the simulator."""
    lines = instance_lines(instance)
    actions = frozenset(line.action for line in lines)
    replay = world_model.replay(facts, lines)
    if replay.violations:
        first = replay.violations[0]
        why = f"model rejects line {first.line + 1} {instance.script[first.line]}: {first.reason}"
        return ReplayResult(instance.id, instance.scene, actions, False, why)
    difference = compare(replay, world_model.WorldState.from_graph(instance.final))
    if difference is not None:
        return ReplayResult(instance.id, instance.scene, actions, False, difference)
    return ReplayResult(instance.id, instance.scene, actions, True, "")


PERTURBATIONS = (
    "drop_find",
    "drop_walk",
    "drop_open_before_put",
    "drop_switchon",
    "drop_grab",
    "drop_any",
    "swap_adjacent",
)


def perturb(
    lines: tuple[ScriptLine, ...], kind: str, rng: random.Random
) -> tuple[ScriptLine, ...] | None:
    """One perturbation of ``kind``, or ``None`` when it does not apply to ``lines``."""
    indices = list(range(len(lines)))
    targets = {
        "drop_find": "FIND",
        "drop_walk": "WALK",
        "drop_switchon": "SWITCHON",
        "drop_grab": "GRAB",
    }
    if kind in targets:
        choices = [i for i in indices if lines[i].action == targets[kind]]
    elif kind == "drop_open_before_put":
        # The programs have no [PutIn]: they put things into containers with [PutBack].
        choices = [
            i
            for i in indices
            if lines[i].action == "OPEN"
            and any(
                line.action in ("PUTIN", "PUTBACK") and line.node_ids()[1:] == lines[i].node_ids()
                for line in lines[i + 1 :]
            )
        ]
    elif kind == "drop_any":
        choices = indices
    elif kind == "swap_adjacent":
        choices = [i for i in indices[:-1] if lines[i] != lines[i + 1]]
        if not choices:
            return None
        i = rng.choice(choices)
        return (*lines[:i], lines[i + 1], lines[i], *lines[i + 2 :])
    else:
        raise ReductionLabError(f"unknown perturbation {kind!r}")
    if not choices or len(lines) < 2:
        return None
    i = rng.choice(choices)
    return (*lines[:i], *lines[i + 1 :])


def perturbations(
    lines: tuple[ScriptLine, ...], count: int, rng: random.Random
) -> list[tuple[str, tuple[ScriptLine, ...]]]:
    """Up to ``count`` distinct perturbed scripts, kinds drawn with ``rng``."""
    result: list[tuple[str, tuple[ScriptLine, ...]]] = []
    seen = {lines}
    for _ in range(count * 4):
        if len(result) >= count:
            break
        kind = rng.choice(PERTURBATIONS)
        perturbed = perturb(lines, kind, rng)
        if perturbed is None or perturbed in seen:
            continue
        seen.add(perturbed)
        result.append((kind, perturbed))
    return result


def check_instance(instance: Instance, perturb_count: int, seed: int) -> InstanceResult:
    """Replay one instance and judge its perturbations with both the model and VirtualHome."""
    facts = world_model.graph_facts(instance.initial)
    replay = replay_instance(instance, facts)
    rng = random.Random(f"{seed}:{instance.id}")
    results = []
    for kind, lines in perturbations(instance_lines(instance), perturb_count, rng):
        model = world_model.replay(facts, lines)
        text = [line.format() for line in lines]
        execution = simulator.execute(text, instance.init_graph, with_graph=False)
        model_reason = (
            ""
            if model.consistent
            else f"line {model.violations[0].line + 1}: {model.violations[0].reason}"
        )
        results.append(
            PerturbationResult(
                instance.id,
                kind,
                tuple(text),
                model.consistent,
                execution.executable,
                model_reason,
                execution.message,
            )
        )
    return InstanceResult(replay, tuple(results))


def _init_worker(data_dir: DataDir | None) -> None:
    if data_dir is not None:
        configure_simulator(data_dir)


def _check_job(job: tuple[Instance, int, int]) -> InstanceResult:
    return check_instance(*job)


def run(
    instances: Iterable[Instance],
    perturb_count: int,
    seed: int,
    progress: Callable[[], None] | None = None,
    processes: int = 1,
    data_dir: DataDir | None = None,
) -> Report:
    """Both checks over ``instances`` (read lazily), in parallel when ``processes`` > 1.

    Worker processes point their simulator at ``data_dir``'s resource files; this
    process must be configured already (:func:`configure_simulator`).
    """
    replays: list[ReplayResult] = []
    perturbed: list[PerturbationResult] = []
    for result in _results(instances, perturb_count, seed, processes, data_dir):
        replays.append(result.replay)
        perturbed.extend(result.perturbations)
        if progress is not None:
            progress()
    return Report(tuple(replays), tuple(perturbed))


def _results(
    instances: Iterable[Instance],
    perturb_count: int,
    seed: int,
    processes: int,
    data_dir: DataDir | None,
) -> Iterator[InstanceResult]:
    work = ((instance, perturb_count, seed) for instance in instances)  # read lazily
    # In this process, the caller has configured the simulator; a worker configures its own.
    return jobs.run(
        _check_job,
        work,
        jobs.Executor(processes),
        initializer=_init_worker if processes > 1 else None,
        initargs=(data_dir,),
    )


@dataclass(frozen=True)
class ExecuteResult:
    executable: bool
    text: str


def execute_file(instance: Instance, path: Path) -> ExecuteResult:
    """Run the script in ``path`` (node-id or class-instance form) on the instance.

    The file is UTF-8 text (:func:`reduction_lab.virtualhome.files.read_text`: a binary
    file is an error naming it, its bytes never echoed).
    """
    text = files.read_text(path)
    lines = parse_script(text, filename=str(path))
    if not lines:
        raise ReductionLabError(f"{path}: no script lines")
    resolved = to_node_ids(
        lines,
        instance.node_classes(),
        instance.object_ids(),
        filename=str(path),
        aliases=simulator.script_aliases,
    )
    execution = simulator.execute([line.format() for line in resolved], instance.init_graph)
    if execution.executable:
        return ExecuteResult(
            True, f"executable: all {len(resolved)} lines ran\n" + format_script(resolved).rstrip()
        )
    assert execution.failed_line is not None
    failing = resolved[execution.failed_line]
    return ExecuteResult(
        False, f"line {execution.failed_line + 1}: {failing.format()}: {execution.message}"
    )
