"""A worker that joins the cluster during a run makes rows, so run.json lists it with the
workers checked at the start (its address, versions and what its check found)."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import pytest
from conftest import built_in_homes

from reduction_lab.evaluation import run as evaluation
from reduction_lab.evaluation import store
from reduction_lab.evaluation.config import EvalConfig
from reduction_lab.jobs import worker_check
from reduction_lab.planning.variants import NO_ASP, NO_SGR_NO_ASP
from reduction_lab.virtualhome import environment
from reduction_lab.virtualhome.instances import write_jsonl

CONFIG = EvalConfig(skeletons="synthetic:none", environment=environment.offline())


@pytest.fixture
def homes(tmp_path: Path) -> Path:
    path = tmp_path / "homes.jsonl"
    write_jsonl(built_in_homes(3), path)
    return path


def _addresses(out: Path) -> list[str]:
    manifest = json.loads((out / store.MANIFEST).read_text(encoding="utf-8"))
    return [w["address"] for w in manifest[store.WORKERS]]


def test_a_worker_that_joins_during_the_run_is_recorded(
    homes: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # The first job runs where the run started; every later one on a worker that joined.
    where = itertools.chain(["local"], itertools.repeat("tcp://10.0.0.9:4001"))
    monkeypatch.setattr(worker_check, "current_address", lambda: next(where))
    out = tmp_path / "out"
    evaluation.run(homes, out, CONFIG, (NO_ASP, NO_SGR_NO_ASP))
    assert _addresses(out) == ["local", "tcp://10.0.0.9:4001"]
    manifest = json.loads((out / store.MANIFEST).read_text(encoding="utf-8"))
    late = manifest[store.WORKERS][1]
    assert late == manifest[store.WORKERS][0] | {"address": "tcp://10.0.0.9:4001"}
    assert {"simulator", "data_dir", "embeddings", "clingo"} <= set(late)


def test_a_run_on_the_workers_it_started_with_records_each_once(
    homes: Path, tmp_path: Path
) -> None:
    out = tmp_path / "out"
    evaluation.run(homes, out, CONFIG, (NO_ASP,))
    evaluation.run(homes, out, CONFIG, (NO_ASP, NO_SGR_NO_ASP))  # resumed
    assert _addresses(out) == ["local"]


def test_adding_a_worker_keeps_the_settings(tmp_path: Path) -> None:
    store.check_run(tmp_path, CONFIG, [worker_check.probe(None, "tcp://a:1")])
    before = json.loads((tmp_path / store.MANIFEST).read_text(encoding="utf-8"))
    late = worker_check.probe(None, "tcp://b:2")
    store.add_workers(tmp_path, [late])
    store.add_workers(tmp_path, [late])  # once
    after = json.loads((tmp_path / store.MANIFEST).read_text(encoding="utf-8"))
    assert after == before | {store.WORKERS: [*before[store.WORKERS], late.to_json()]}
    store.check_run(tmp_path, CONFIG)  # still the same run's settings


def test_a_dask_worker_that_joins_mid_run_is_in_run_json(homes: Path, tmp_path: Path) -> None:
    """A cluster of one worker; after the first row a second joins and the first retires,
    so the pairs submitted from then on (the pool keeps two ahead) run on the new one."""
    distributed = pytest.importorskip("distributed")
    with (
        distributed.LocalCluster(
            n_workers=1,
            threads_per_worker=1,
            processes=False,
            protocol="tcp",
            host="127.0.0.1",
            dashboard_address=None,
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        first = list(client.scheduler_info()["workers"])

        def progress(total: int, done: int) -> object:
            rows: list[object] = []

            def advance(row: object) -> None:
                rows.append(row)
                if len(rows) == 1:
                    cluster.scale(2)
                    client.wait_for_workers(2, timeout=60)
                    client.retire_workers(first)

            return advance

        scheduler = cluster.scheduler_address.removeprefix("tcp://")
        out = tmp_path / "out"
        report = evaluation.run(
            homes,
            out,
            CONFIG,
            (NO_ASP, NO_SGR_NO_ASP),
            executor=f"dask://{scheduler}",
            progress=progress,  # type: ignore[arg-type]
        )
    assert report.new_rows == 6
    [joined] = [a for a in _addresses(out) if a not in first]
    assert _addresses(out) == [*first, joined]
