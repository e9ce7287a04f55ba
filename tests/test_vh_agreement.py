"""Agreement of the world model with VirtualHome's simulator on real task instances.

The regression sample: 80 programs drawn with seed 5, each mapped onto all six scenes
by VirtualHome's own preparation (about 180 executable instances), replayed in the
model and perturbed twice each. Needs the data directory and the simulator; skips
cleanly without them. The full run is bench/vh_agreement.py.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import virtualhome_simulator_or_skip

from reduction_lab.cli import main
from reduction_lab.virtualhome import agreement, data, instances, world_model
from reduction_lab.virtualhome.scripts import parse_script

SAMPLE_PROGRAMS = 80
SAMPLE_SEED = 5


@pytest.fixture(scope="module")
def located() -> data.DataDir:
    return virtualhome_simulator_or_skip()


@pytest.fixture(scope="module")
def sample(located: data.DataDir) -> list[instances.Instance]:
    outcomes = instances.generate(
        located, located.scenes(), SAMPLE_PROGRAMS, SAMPLE_SEED, processes=2
    )
    return [o.instance for o in outcomes if o.instance is not None]


@pytest.fixture(scope="module")
def report(sample: list[instances.Instance], located: data.DataDir) -> agreement.Report:
    return agreement.run(sample, 2, SAMPLE_SEED, processes=2, data_dir=located)


def test_the_sample_covers_every_scene(
    sample: list[instances.Instance], located: data.DataDir
) -> None:
    assert len(sample) >= 150
    assert {instance.scene for instance in sample} == set(located.scenes())


def test_replay_agrees_on_at_least_98_percent(report: agreement.Report) -> None:
    summary = report.to_json()["replay"]
    assert summary["instances"] >= 150  # an empty report would agree on 98% of nothing
    assert summary["agree"] >= 0.98 * summary["instances"], summary["disagreements"]


def test_no_perturbed_script_is_a_false_accept(report: agreement.Report) -> None:
    confusion = report.confusion()
    assert confusion["model_only"] == 0, report.to_json()["model_only"]
    assert confusion["both_reject"] > 0 and confusion["both_accept"] > 0


# Three instances of the full run (seed 1) where a [Find] follows a [Grab] with several
# origins, so the character may or may not be close to the target and the executor may
# walk or only find (``ufinds``), while the character carries an object: a walk drops
# the carried object's CLOSE edges to other objects and takes out what is inside it.
# Before the model made those edges maybe-close, the first two ended with CLOSE edges
# only the model had, and the third with an INSIDE edge only the model had.
UNCERTAIN_FIND_WHILE_CARRYING = [
    # (program, scene, agrees, why the model rejects)
    ("results_text_rebuttal_specialparsed_programs_turk_robot/split79_3", 1, True, ""),
    ("results_intentions_march-13-18/file630_1", 1, True, ""),
    ("results_intentions_march-13-18/file79_2", 1, False, "line 9 [FIND] <sink> (231): uncertain"),
]


@pytest.mark.parametrize(("program_id", "scene", "agrees", "why"), UNCERTAIN_FIND_WHILE_CARRYING)
def test_a_find_that_may_be_a_walk_makes_carried_edges_uncertain(
    located: data.DataDir, program_id: str, scene: int, agrees: bool, why: str
) -> None:
    agreement.configure_simulator(located)
    program = next(p for p in data.load_programs(located) if p.id == program_id)
    instance = instances.prepare(located, program, scene, seed=1).instance
    assert instance is not None
    result = agreement.replay_instance(instance, world_model.graph_facts(instance.init_graph))
    assert result.agree is agrees, result.why
    assert why in result.why


def test_instances_are_deterministic_for_a_seed(located: data.DataDir) -> None:
    def once() -> list[str]:
        outcomes = instances.generate(located, [3], 4, 11)
        return [
            json.dumps(o.instance.to_json(), sort_keys=True) if o.instance else o.reason
            for o in outcomes
        ]

    assert once() == once()


def test_instance_records_have_the_documented_fields(sample: list[instances.Instance]) -> None:
    record = sample[0].to_json()
    for key in (
        "id",
        "scene",
        "title",
        "description",
        "init_graph",
        "final_graph",
        "script",
        "counts",
    ):
        assert key in record
    assert set(record["init_graph"]) >= {"nodes", "edges"}
    assert record["script"][0].startswith("[")
    assert record["counts"]["objects"] == len(record["init_graph"]["nodes"])


def _run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as exited:
        main(argv)
    captured = capsys.readouterr()
    return int(exited.value.code or 0), captured.out, captured.err


@pytest.fixture(scope="module")
def small_file(sample: list[instances.Instance], tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("vh") / "small.jsonl.gz"
    instances.write_jsonl(sample[:4], path)
    return path


def test_cli_agree_prints_the_json_report(
    small_file: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, _ = _run(
        ["vh", "agree", "--instances", str(small_file), "--perturb", "1", "--format", "json"],
        capsys,
    )
    assert code == 0
    result = json.loads(out)
    assert result["replay"]["instances"] == 4
    assert set(result["perturbation"]) == {
        "both_accept",
        "both_reject",
        "model_only",
        "simulator_only",
    }


def test_cli_execute_reports_the_first_failing_line(
    small_file: Path,
    sample: list[instances.Instance],
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    instance = sample[0]
    good = tmp_path / "good.txt"
    good.write_text("\n".join(instance.script) + "\n")
    code, out, _ = _run(
        ["vh", "execute", str(good), "--instance", instance.id, "--instances", str(small_file)],
        capsys,
    )
    assert code == 0 and out.startswith("executable")

    # Grabbing something far away, first thing: the simulator refuses line 1.
    target = max(instance.initial.ids())
    name = instance.initial.node(target).class_name
    bad = tmp_path / "bad.txt"
    bad.write_text(f"[Grab] <{name}> ({target})\n")
    code, out, _ = _run(
        ["vh", "execute", str(bad), "--instance", instance.id, "--instances", str(small_file)],
        capsys,
    )
    assert code == 1 and out.startswith("line 1: [GRAB]")


@pytest.mark.parametrize(
    ("script", "message"),
    [
        ("[Fly] <kitchen> (1)\n", "bad.txt:1:2: unknown action [Fly]"),
        ("[Walk] <kitchen> (99999)\n", "bad.txt:1:8: object <kitchen> (99999) is neither"),
        ("[Walk] <kitchen>\n", "bad.txt:1:8: malformed object '<kitchen>'"),
        ("[StandUp] <kitchen> (1)\n", "bad.txt:1:1: [STANDUP] takes 0 object(s), got 1"),
    ],
)
def test_cli_execute_bad_scripts_are_one_line_errors(
    small_file: Path,
    sample: list[instances.Instance],
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    script: str,
    message: str,
) -> None:
    path = tmp_path / "bad.txt"
    path.write_text(script)
    code, _, err = _run(
        ["vh", "execute", str(path), "--instance", sample[0].id, "--instances", str(small_file)],
        capsys,
    )
    assert code == 2
    assert err.count("\n") == 1 and message in err.replace(str(tmp_path) + "/", "")


def test_cli_errors_for_missing_data_and_unknown_instance(
    small_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, _, err = _run(
        [
            "vh",
            "instances",
            "--data-dir",
            str(tmp_path / "nowhere"),
            "--out",
            str(tmp_path / "x.jsonl"),
        ],
        capsys,
    )
    assert code == 2 and "--data-dir" in err and err.count("\n") == 1
    script = tmp_path / "s.txt"
    script.write_text("[StandUp]\n")
    code, _, err = _run(
        ["vh", "execute", str(script), "--instance", "nope", "--instances", str(small_file)], capsys
    )
    assert code == 2 and "--instance: no instance 'nope'" in err


def test_cli_execute_reads_the_class_instance_form(
    small_file: Path,
    sample: list[instances.Instance],
    located: data.DataDir,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    programs = {p.id: p for p in data.load_programs(located)}
    instance = sample[0]
    program = programs[instance.id.split("@")[0]]
    path = tmp_path / "program.txt"
    path.write_text(f"{program.title}\n{program.description}\n\n\n" + "\n".join(program.script))
    code, out, _ = _run(
        ["vh", "execute", str(path), "--instance", instance.id, "--instances", str(small_file)],
        capsys,
    )
    assert code == 0, out
    ran = [line.node_ids() for line in parse_script("\n".join(out.splitlines()[1:]))]
    assert ran == [line.node_ids() for line in agreement.instance_lines(instance)]
