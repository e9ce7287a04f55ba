"""VirtualHome's preparation gives the same instances under any string-hash seed.

The wheel iterates sets of strings and of enums (which hash by name); Python salts
string hashes per process unless PYTHONHASHSEED is fixed. The same command must give
the same rows in every run, so two processes with different seeds must agree.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

from conftest import virtualhome_simulator_or_skip

from reduction_lab.virtualhome import data

# Programs that execute on scene 1 (among `vh instances --scene 1 --limit 40 --seed 0`);
# on the unpatched wheel the first two get different node ids for the objects the
# preparation adds under PYTHONHASHSEED 1 and 2, and all three differ in list orders.
PROGRAMS = (
    "results_intentions_march-13-18/file240_2",
    "results_intentions_march-13-18/file1070_1",
    "results_intentions_march-13-18/file294_2",
)

_PREPARE = """
import json, sys
from reduction_lab.virtualhome import data, instances, simulator
located = data.resolve_data_dir(sys.argv[1])
simulator.configure(located.resources_dir)
by_id = {program.id: program for program in data.load_programs(located)}
records = {}
for program_id in sys.argv[2:]:
    outcome = instances.prepare(located, by_id[program_id], 1, 0)
    records[program_id] = outcome.instance.to_json() if outcome.instance else outcome.reason
print(json.dumps(records, separators=(",", ":")))
"""


def _prepare_with_hash_seed(located: data.DataDir, hash_seed: str) -> dict[str, object]:
    env = {**os.environ, "PYTHONHASHSEED": hash_seed}
    done = subprocess.run(
        [sys.executable, "-c", _PREPARE, str(located.root.resolve()), *PROGRAMS],
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
    )
    records: dict[str, object] = json.loads(done.stdout)
    return records


def test_preparation_does_not_depend_on_the_hash_seed() -> None:
    located = virtualhome_simulator_or_skip()
    first = _prepare_with_hash_seed(located, "1")
    second = _prepare_with_hash_seed(located, "2")
    assert sorted(first) == sorted(PROGRAMS)
    for program_id in PROGRAMS:
        a, b = first[program_id], second[program_id]
        assert isinstance(a, dict), f"{program_id} no longer executes on scene 1: {a}"
        differing = [key for key in a if a[key] != b.get(key)]  # type: ignore[union-attr]
        assert not differing, f"{program_id}: {differing} differ under PYTHONHASHSEED 1 and 2"


def test_objects_are_numbered_in_order_of_first_appearance() -> None:
    located = virtualhome_simulator_or_skip()
    from reduction_lab.virtualhome import simulator

    scripts = simulator.configure(located.resources_dir)["scripts"]
    script = scripts.read_script_from_list_string(
        ["[Walk] <sofa> (1)", "[Grab] <cup> (2)", "[Walk] <sofa> (1)", "[Grab] <cup> (1)"]
    )
    assert script.obtain_objects() == [("sofa", 1), ("cup", 2), ("cup", 1)]
