"""Property 1 (skeleton plans).

    Property 1. Given an encoding of the answer set planning problem Π and a
    skeleton plan P, a solution τ of (Π, P) always contains a plan for Π and
    can be computed from the answer set of the encoding of Π appending with the
    encoding for the skeleton plan P.

For a generated planning problem (:mod:`reduction_lab.generators.planning`)
with horizon n, let Π* = Π ∪ Π_P be the Listing's encoding at step n. Three
parts are checked: (a) every answer set of Π* contains a trajectory of Π (a
plan for Π); (b) that trajectory satisfies P under the paper's definition of
satisfaction (so it is a solution of (Π, P)); (c) every solution of (Π, P) of
length n is the trajectory of an answer set of Π*. Answer sets do not depend on
the grounding mode, so clingo's grounding is used here.
"""

from __future__ import annotations

from reduction_lab.generators.planning import (
    PlanningProblem,
    Trajectory,
    random_problem,
    satisfies,
    trajectory,
)
from reduction_lab.theory.base import Claim, Counterexample

from reduction_lab.grounding import ground
from reduction_lab.semantics import answer_sets

STATEMENT = (
    "Given an encoding of the answer set planning problem Π and a skeleton plan P, a "
    "solution τ of (Π, P) always contains a plan for Π and can be computed from the answer "
    "set of the encoding of Π appending with the encoding for the skeleton plan P."
)


def trajectories(text: str, horizon: int) -> set[Trajectory]:
    from reduction_lab.syntax import parse_program

    program = ground(parse_program(text, "<planning>"), None, "clingo")
    return {trajectory(answer, horizon) for answer in answer_sets(program, "clingo")}


def violation(problem: PlanningProblem, strict: bool) -> tuple[str, Trajectory] | None:
    n = problem.horizon
    plans = trajectories(problem.domain_text(), n)
    encoded = trajectories(problem.program_text(strict=strict), n)
    for tau in sorted(encoded, key=str):
        if tau not in plans:
            return "(a) an answer set of Π* whose trajectory is no plan for Π", tau
    for tau in sorted(encoded, key=str):
        if not satisfies(tau.actions, problem.skeleton):
            return "(b) an answer set of Π* whose trajectory does not satisfy P", tau
    for tau in sorted(plans, key=str):
        if satisfies(tau.actions, problem.skeleton) and tau not in encoded:
            return "(c) a solution of (Π, P) that no answer set of Π* gives", tau
    return None


def counterexample(problem: PlanningProblem, strict: bool) -> Counterexample | None:
    found = violation(problem, strict)
    if found is None:
        return None
    part, tau = found
    plan = "; ".join(f"{a} {o}" for a, o in problem.skeleton)
    return Counterexample(
        problem.program_text(strict=strict),
        {
            "skeleton plan P": plan,
            "horizon": str(problem.horizon),
            "failed": part,
            "trajectory": str(tau),
        },
        problem.horizon * 100 + len(problem.objects) * 10 + len(problem.skeleton),
    )


def check(problem: PlanningProblem) -> Counterexample | None:
    return counterexample(problem, strict=False)


def sample(seed: int, max_rules: int) -> PlanningProblem:
    # K bounds the objects (at most 3: the full program must stay groundable).
    return random_problem(seed, max_objects=max(1, min(3, max_rules)), max_horizon=3)


CLAIM = Claim(
    name="skeleton-property",
    title="Property 1: answer sets of Π ∪ Π_P are exactly the solutions of (Π, P)",
    statement=STATEMENT,
    sample=sample,
    check=check,
    sizes="planning problems: 1-3 objects, horizon 1-3, skeleton of 1-3 actions",
    family="planning",
)


def check_repaired(problem: PlanningProblem) -> Counterexample | None:
    return counterexample(problem, strict=True)


REPAIRED = Claim(
    name="skeleton-property-repaired",
    title="Property 1 repaired: with T_i < T_(i+1) and T_m = t the correspondence is exact",
    statement=(
        "With the skeleton encoded as goal(p) :- goal(1,T1), ..., goal(m,Tm), T1 < T2, ..., "
        "Tm = t, the trajectories of the answer sets of Π ∪ Π_P at step t are exactly the "
        "solutions of (Π, P) of length t."
    ),
    sample=sample,
    check=check_repaired,
    sizes="planning problems: 1-3 objects, horizon 1-3, skeleton of 1-3 actions",
    family="planning",
)
