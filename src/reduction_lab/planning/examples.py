"""Built-in examples of the planner that need no data: the paper's wash example and a
small home.

* The CLMASP paper's Listing "ASP Encoding for wash and find"
  (``encodings/skeleton_wash.lp``), solved as printed, and the same domain with the
  skeleton P = find(2); wash(2) encoded by :mod:`reduction_lab.skeletons.encoding`;
  the paper's answer is ``occurs(find(2),1). occurs(wash(2),2).``
* A two-room home in VirtualHome's graph format (a kitchen with a cup, a fridge and
  a coffee maker; a bedroom with a lamp, a bed, a book and a pillow), with the task
  "put the cup in the fridge and switch the lamp on" and its skeleton
  ``[PUTIN] <cup> (4) <fridge> (5); [SWITCHON] <lamp> (7)``.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from typing import TYPE_CHECKING, Any

import clingo

from reduction_lab.planning import encodings, incremental
from reduction_lab.skeletons.encoding import encode
from reduction_lab.skeletons.language import Skeleton
from reduction_lab.skeletons.parsing import parse_skeleton
from reduction_lab.virtualhome import world_model
from reduction_lab.virtualhome.instances import Instance
from reduction_lab.virtualhome.scene import SceneGraph, graph_edges, graph_node

if TYPE_CHECKING:
    from reduction_lab.virtualhome.environment import Environment

WASH_SKELETON = "find(2); wash(2)"
HOME_SKELETON = "[PUTIN] <cup> (4) <fridge> (5); [SWITCHON] <lamp> (7)"
HOME_SCRIPT = (
    "[WALK] <cup> (4)",
    "[GRAB] <cup> (4)",
    "[WALK] <fridge> (5)",
    "[OPEN] <fridge> (5)",
    "[PUTIN] <cup> (4) <fridge> (5)",
    "[WALK] <lamp> (7)",
    "[SWITCHON] <lamp> (7)",
)


@cache
def wash_listing() -> str:
    """The text of the paper's Listing (with ``#external query(t)`` for the loop)."""
    return encodings.load("skeleton_wash")


def _parts(text: str) -> dict[str, str]:
    parts: dict[str, list[str]] = {"base": [], "step": [], "check": []}
    current = "base"
    for line in text.splitlines():
        stripped = line.strip()
        if stripped.startswith("#program"):
            current = stripped.split()[1].split("(")[0].rstrip(".")
            continue
        parts[current].append(line)
    return {name: "\n".join(lines) + "\n" for name, lines in parts.items()}


def _solve(base: str, step: str, check: str, t_max: int = 5) -> incremental.Outcome:
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], base)
    ctl.add("step", ["t"], step)
    ctl.add("check", ["t"], check)
    return incremental.solve(ctl, t_min=0, t_max=t_max, timeout=10.0)


def solve_wash_listing() -> incremental.Outcome:
    """The Listing as printed: its own ``goal(p,t)`` rule with T1<=T2, T2<=t."""
    parts = _parts(wash_listing())
    return _solve(parts["base"], parts["step"], parts["check"])


def solve_wash_encoded(skeleton: Skeleton | None = None) -> incremental.Outcome:
    """The Listing's domain (lines 3-21) with the skeleton encoded by this package."""
    parts = _parts(wash_listing())
    step = "\n".join(line for line in parts["step"].splitlines() if not line.startswith("goal("))
    encoding = encode(skeleton or parse_skeleton(WASH_SKELETON))
    return _solve(
        parts["base"] + encoding.base + "#show occurs/2.\n",
        step + "\n" + encoding.step,
        encoding.check,
    )


def home_graph() -> dict[str, Any]:
    """The built-in home as a VirtualHome environment graph."""
    nodes = [
        graph_node(1, "character", "Characters", [], []),
        graph_node(2, "kitchen", "Rooms", [], []),
        graph_node(3, "kitchentable", "Furniture", ["SURFACES"], []),
        graph_node(4, "cup", "Props", ["GRABBABLE", "RECIPIENT"], ["CLEAN"]),
        graph_node(
            5,
            "fridge",
            "Appliances",
            ["CAN_OPEN", "CONTAINERS", "HAS_PLUG"],
            ["CLOSED", "PLUGGED_IN"],
        ),
        graph_node(6, "bedroom", "Rooms", [], []),
        graph_node(7, "lamp", "Lamps", ["HAS_SWITCH"], ["OFF"]),
        graph_node(8, "bed", "Furniture", ["LIEABLE", "SITTABLE", "SURFACES"], []),
        graph_node(9, "book", "Props", ["GRABBABLE", "READABLE", "CAN_OPEN"], ["CLOSED"]),
        graph_node(10, "pillow", "Props", ["GRABBABLE", "MOVABLE"], []),
        graph_node(
            11,
            "coffeemaker",
            "Appliances",
            ["HAS_SWITCH", "HAS_PLUG", "RECIPIENT"],
            ["OFF", "PLUGGED_OUT"],
        ),
        graph_node(12, "nightstand", "Furniture", ["SURFACES"], []),
    ]
    triples = [
        (1, "INSIDE", 6),
        (3, "INSIDE", 2),
        (4, "INSIDE", 2),
        (4, "ON", 3),
        (5, "INSIDE", 2),
        (11, "INSIDE", 2),
        (11, "ON", 3),
        (7, "INSIDE", 6),
        (7, "ON", 12),
        (12, "INSIDE", 6),
        (8, "INSIDE", 6),
        (9, "INSIDE", 6),
        (9, "ON", 12),
        (10, "INSIDE", 6),
        (10, "ON", 8),
        (4, "CLOSE", 3),
        (3, "CLOSE", 4),
        (11, "CLOSE", 3),
        (3, "CLOSE", 11),
        (4, "CLOSE", 11),
        (11, "CLOSE", 4),
        (7, "CLOSE", 12),
        (12, "CLOSE", 7),
        (9, "CLOSE", 12),
        (12, "CLOSE", 9),
        (10, "CLOSE", 8),
        (8, "CLOSE", 10),
    ]
    return {"nodes": nodes, "edges": graph_edges(*triples)}


def _graph_of(state: world_model.WorldState, init: SceneGraph) -> dict[str, Any]:
    """The JSON graph of a world-model state: ``init``'s nodes with the state's states,
    the state's relations and ``init``'s BETWEEN edges (which no action changes)."""
    states: dict[int, list[str]] = {}
    for node_id, name in sorted(state.states):
        states.setdefault(node_id, []).append(name)
    nodes = [{**node.to_json(), "states": states.get(node.id, [])} for node in init.nodes]
    edges = graph_edges(*sorted(state.relations))
    edges += [e.to_json() for e in init.edges if e.relation == "BETWEEN"]
    return {"nodes": nodes, "edges": edges}


def home_instance() -> Instance:
    """The built-in home as a task instance; the final graph is the world model's
    replay of :data:`HOME_SCRIPT` (no simulator needed)."""
    from reduction_lab.virtualhome.scripts import parse_script

    init = home_graph()
    scene = SceneGraph.from_json(init)
    replay = world_model.replay(scene, parse_script("\n".join(HOME_SCRIPT)))
    if not replay.consistent:  # pragma: no cover - the built-in script is executable
        raise AssertionError(f"built-in home script rejected: {replay.violations}")
    return Instance(
        id="builtin/home",
        scene=0,
        title="Put the cup in the fridge and switch the lamp on",
        description="Built-in example of the planner.",
        init_graph=init,
        final_graph=_graph_of(replay.final, scene),
        script=HOME_SCRIPT,
    )


def _occurs(atoms: list[str]) -> str:
    return " ".join(f"{atom}." for atom in atoms)


def demo_record(environment: Environment) -> dict[str, Any]:
    """What the planner demo computes, as JSON (``plan --demo --format json``): the
    Listing's answer as printed and with the encoded skeleton, then the built-in home's
    skeleton, D* and one :meth:`PlanResult.to_json` per planner variant."""
    from reduction_lab.planning import planner as pipeline
    from reduction_lab.planning import reducer
    from reduction_lab.planning.goal import ground_truth_skeleton
    from reduction_lab.planning.variants import PLANNER_VARIANTS

    def occurs(outcome: incremental.Outcome) -> list[str]:
        return [f"occurs({a},{t})" for t, a in enumerate(outcome.actions, start=1)]

    instance = home_instance()
    skeleton = parse_skeleton(HOME_SKELETON)
    domain = reducer.reduce_domain(instance.initial, skeleton.objects())
    classes = instance.initial.classes()
    return {
        "wash_listing": {
            "skeleton": WASH_SKELETON,
            "as_printed": occurs(solve_wash_listing()),
            "encoded": occurs(solve_wash_encoded()),
        },
        "home": {
            "instance": instance.id,
            "title": instance.title,
            "skeleton": str(skeleton),
            "ground_truth_skeleton": str(ground_truth_skeleton(instance)),
            "domain": [f"{classes[i]}({i})" for i in sorted(domain.domain)],
            "domain_size": {"reduced": domain.size, "full": domain.full},
            "results": [
                pipeline.plan_instance(
                    instance, skeleton, variant=variant, environment=environment, timeout=30.0
                ).to_json()
                for variant in PLANNER_VARIANTS
            ],
        },
    }


def run(echo: Callable[[str], object], environment: Environment) -> None:
    """Print the planner demo through ``echo`` (part of ``reduction-lab demo``); the
    simulator certifies the plans when ``environment`` has it."""
    record = demo_record(environment)
    wash, home = record["wash_listing"], record["home"]
    echo('== The paper\'s Listing "ASP Encoding for wash and find" ==')
    echo(f"as printed (goal(p,t) with T1<=T2, T2<=t): {_occurs(wash['as_printed'])}")
    echo(f"skeleton {WASH_SKELETON!r}, chained encoding:   {_occurs(wash['encoded'])}")
    echo("")
    echo(f"== A built-in home: {home['title'].lower()} ==")
    echo(f"skeleton: {home['skeleton']}")
    echo(
        f"ground-truth skeleton (preparatory steps of the script removed): "
        f"{home['ground_truth_skeleton']}"
    )
    size = home["domain_size"]
    echo(f"D* = {{{', '.join(home['domain'])}}} ({size['reduced']} of {size['full']} nodes)")
    certified = {True: "yes", False: "NO", None: "not checked"}
    for result in home["results"]:
        checks = result["certified"]
        echo("")
        echo(
            f"-- {result['variant']}: {result['status']}, {result['length']} steps, |D*| "
            f"{result['domain_size']['reduced']}/{result['domain_size']['full']}, "
            f"{result['ground_rules']} ground rules, certified: full program "
            f"{certified[checks['full_program']]}, simulator {certified[checks['simulator']]} --"
        )
        for line in result["plan"]:
            echo(f"  {line}")
        if result["reason"]:
            echo(f"  ({result['reason']})")
