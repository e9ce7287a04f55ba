"""Regression sample on VirtualHome: solvability, certification and execution.

Needs the VirtualHome data (``../shared/virtualhome`` or ``$REDUCTION_LAB_DATA_DIR``)
and the simulator (``virtualhome==2.3.0``); skips cleanly without them. The instances
are prepared here, into a temporary file, by VirtualHome's own ``check_script``
(20 programs drawn, on each of the six scenes: about 30 instances, 90 s on two
cores). Timings are not checked.
"""

from __future__ import annotations

import pytest
from conftest import virtualhome_simulator_or_skip

from reduction_lab.planning import planner as pipeline
from reduction_lab.planning.goal import ground_truth_skeleton
from reduction_lab.planning.status import Status
from reduction_lab.planning.variants import FULL, NO_SKELETON
from reduction_lab.skeletons.language import MOVEMENT_ACTIONS
from reduction_lab.virtualhome import instances, simulator
from reduction_lab.virtualhome.environment import Environment
from reduction_lab.virtualhome.scripts import parse_script


@pytest.fixture(scope="module")
def with_simulator() -> Environment:
    return Environment(virtualhome_simulator_or_skip(), None)


@pytest.fixture(scope="module")
def sample(
    tmp_path_factory: pytest.TempPathFactory, with_simulator: Environment
) -> list[instances.Instance]:
    located = with_simulator.require_data()
    outcomes = instances.generate(located, located.scenes(), limit=20, seed=7)
    path = tmp_path_factory.mktemp("vh") / "sample.jsonl"
    instances.write_jsonl((o.instance for o in outcomes if o.instance is not None), path)
    chosen = instances.read_jsonl(path)
    if len(chosen) < 20:
        pytest.fail(f"only {len(chosen)} instances prepared")
    return chosen


def test_ground_truth_skeletons_drop_the_preparatory_steps(sample) -> None:  # type: ignore[no-untyped-def]
    for instance in sample:
        skeleton = ground_truth_skeleton(instance)
        script = parse_script("\n".join(instance.script))
        assert not any(a.action in MOVEMENT_ACTIONS for a in skeleton.actions())
        assert len(skeleton.actions()) < len(script) or not any(
            line.action in MOVEMENT_ACTIONS for line in script
        )


def test_full_solves_the_sample_and_every_plan_is_certified_and_executes(  # type: ignore[no-untyped-def]
    sample, with_simulator: Environment
) -> None:
    results = [
        pipeline.plan_instance(i, None, variant=FULL, environment=with_simulator, timeout=60)
        for i in sample
    ]
    solved = [r for r in results if r.status == Status.SOLVED]
    assert len(solved) >= 0.9 * len(results), [
        (r.instance, r.reason) for r in results if r.status != "solved"
    ]
    by_id = {i.id: i for i in sample}
    for result in solved:
        assert result.certified_full_program is True and result.certified_simulator is True
        assert result.domain_reduced < result.domain_full
        instance = by_id[result.instance]
        execution = simulator.execute(list(result.plan), instance.init_graph)
        assert execution.executable, (result.instance, execution.message)
        # the plan refines the skeleton: its actions appear in order, the last one last
        skeleton = [a.term() for a in ground_truth_skeleton(instance).actions()]
        terms = [_term(line) for line in result.plan]
        position = 0
        for term in terms:
            if position < len(skeleton) and term == skeleton[position]:
                position += 1
        assert position == len(skeleton) and terms[-1] == skeleton[-1]


def test_without_skeleton_the_goal_condition_is_reached(  # type: ignore[no-untyped-def]
    sample, with_simulator: Environment
) -> None:
    from reduction_lab.planning.goal import goal_condition

    for instance in sample[:4]:
        result = pipeline.plan_instance(
            instance, None, variant=NO_SKELETON, environment=with_simulator, timeout=60
        )
        assert result.status == Status.SOLVED, result.reason
        assert result.certified_simulator is True
        final = simulator.execute(list(result.plan), instance.init_graph).final_graph
        assert goal_condition(instance).achieved(final)


def _term(line: str) -> str:
    (parsed,) = parse_script(line)
    name = parsed.action.lower()
    ids = parsed.node_ids()
    return f"{name}({','.join(map(str, ids))})" if ids else name


def test_the_sample_is_a_few_dozen_instances(sample) -> None:  # type: ignore[no-untyped-def]
    assert len(sample) >= 20
    assert len({instance.scene for instance in sample}) >= 4
