"""A complete CLMASP run on the built-in home, for ``reduction-lab demo``; no data, network
or model: a synthetic initial plan (level ``high``, the built-in vocabulary), SGR with
the lexical backend, the planner with D*, its certificates and the plan in
VirtualHome's script format (paper, Figure "CLMASP workflow")."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from reduction_lab.virtualhome.environment import Environment

# Seed 1 of level "high" on the home shows every kind of repair: dropped preparatory
# steps, a hallucinated object, a plural and a synonym ("refrigerator").
DEMO_SEED = 1


def run(echo: Callable[[str], object], environment: Environment | None = None) -> None:
    """Print the run through ``echo``; the simulator certifies the plan when
    ``environment`` has it (by default there is no data and no simulator)."""
    from reduction_lab.planning import examples as home
    from reduction_lab.planning import planner as pipeline
    from reduction_lab.planning.variants import FULL
    from reduction_lab.skeletons import embeddings, sgr
    from reduction_lab.skeletons import sources as ss
    from reduction_lab.virtualhome.environment import offline

    instance = home.home_instance()
    source = ss.SyntheticSource("high", seed=DEMO_SEED, vocabulary=ss.NoiseVocabulary.builtin())
    plan = source.initial_plan(instance)
    echo(f"== CLMASP on the built-in home: {instance.title.lower()} ==")
    echo(
        f"initial plan τ_s^0 ({source.name}, seed {DEMO_SEED}; errors the noise model made: "
        f"{', '.join(sorted({c.kind for c in plan.corruptions}))}):"
    )
    for step in plan.steps:
        echo(f"  {step.format()}")
    result = sgr.ground(plan, instance.init_graph, embeddings.LexicalBackend())
    echo(f"SGR ({result.backend} embeddings):")
    for correction in result.corrections:
        similarity = (
            f" (cos {correction.similarity:.2f})" if correction.similarity is not None else ""
        )
        echo(
            f"  step {correction.step + 1}: {correction.kind} {correction.original!r} -> "
            f"{correction.replacement!r}{similarity}"
        )
    echo("skeleton τ_s (node ids):")
    for line in result.lines:
        echo(f"  {line.format()}")
    planned = pipeline.plan_instance(
        instance,
        result.lines,
        variant=FULL,
        environment=offline() if environment is None else environment,
        timeout=30.0,
    )
    mark = {True: "yes", False: "NO", None: "not checked (simulator not installed)"}
    echo(
        f"planner with D*: {planned.status}, |D*| {planned.domain_reduced} of "
        f"{planned.domain_full} objects, T_ASP {planned.t_asp:.2f} s"
    )
    echo(
        f"certified against the full program: {mark[planned.certified_full_program]}; "
        f"VirtualHome's simulator: {mark[planned.certified_simulator]}"
    )
    echo("final plan τ_f (VirtualHome script):")
    for text in planned.plan:
        echo(f"  {text}")
    if planned.reason:
        echo(f"  ({planned.reason})")
