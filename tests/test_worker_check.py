"""A worker's check: what keeps it from serving a run (another reduction-lab or clingo, a
data directory it cannot read, a replay file it lacks), and what run.json records of it."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

from reduction_lab.evaluation.config import EvalConfig, skeleton_source
from reduction_lab.evaluation.readiness import EvalReadiness, absolute
from reduction_lab.jobs import worker_check
from reduction_lab.planning import examples as home
from reduction_lab.skeletons import llm
from reduction_lab.skeletons.sources import LLMSource
from reduction_lab.virtualhome import environment
from reduction_lab.virtualhome.data import DataDir


def test_another_version_cannot_serve_the_run() -> None:
    here = worker_check.probe(None)
    assert worker_check.problems(here, here) == ()
    older = replace(here, address="tcp://10.0.0.7:1", clingo="5.4.0")
    [found] = worker_check.problems(older, here)
    assert found.startswith(f"clingo 5.4.0 there, {here.clingo} here")
    error = worker_check.refuse(older, (found,), "dask://10.0.0.5:8786")
    assert str(error).startswith(
        "--executor dask://10.0.0.5:8786: worker tcp://10.0.0.7:1 cannot serve this run: clingo"
    )


def test_a_data_directory_the_worker_cannot_read_is_a_problem(tmp_path: Path) -> None:
    missing = tmp_path / "vh"
    located = DataDir(missing, missing / "scenes", missing / "resources")
    config = EvalConfig(environment=environment.Environment(located, "not needed here"))
    readiness = EvalReadiness(config)()
    assert readiness.problems == (f"no readable VirtualHome data directory {missing}",)
    assert dict(readiness.facts)["data_dir"] == str(missing)


def test_a_replay_file_the_worker_lacks_is_a_problem(tmp_path: Path) -> None:
    config = EvalConfig(
        skeletons=f"replay:{tmp_path / 'absent.jsonl'}", environment=environment.offline()
    )
    [problem] = EvalReadiness(config)().problems
    assert "absent.jsonl" in problem


def test_the_data_directory_travels_as_an_absolute_path() -> None:
    relative = DataDir(Path("../vh"), Path("../vh/scenes"), Path("../vh/resources"))
    config = EvalConfig(environment=environment.Environment(relative, None))
    located = absolute(config).environment.data_dir
    assert located is not None
    assert all(p.is_absolute() for p in (located.root, located.scenes_dir, located.resources_dir))
    assert ".." not in located.root.parts


def test_run_json_records_address_versions_and_facts() -> None:
    readiness = worker_check.Readiness((), (("simulator", True), ("data_dir", "/d")))
    record = worker_check.probe(lambda: readiness, "tcp://h:1").to_json()
    assert list(record) == ["address", "python", "reduction_lab", "clingo", "simulator", "data_dir"]
    assert record["address"] == "tcp://h:1" and record["simulator"] is True


def test_the_llm_endpoint_travels_in_the_config_but_is_not_recorded(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    endpoint = llm.EndpointSettings("http://client.example:1/v1", "model-a", "secret-key")
    config = EvalConfig(skeletons="llm", environment=environment.offline(), llm_endpoint=endpoint)
    assert "secret-key" not in json.dumps(config.identity())
    monkeypatch.setenv(llm.ENV_BASE_URL, "http://worker.example:2/v1")  # the worker's own
    base, reserved, k = home.home_instance(), [], 0
    while len(reserved) < 3:
        candidate = replace(base, id=f"builtin/home{k}@scene0")
        if llm.reserved_for_prompting(candidate.id):
            reserved.append(candidate)
        k += 1
    source = skeleton_source(config, reserved)
    assert isinstance(source, LLMSource) and source.client.settings == endpoint
