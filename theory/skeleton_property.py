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
the grounding mode, so clingo grounds and solves the program text itself here.

Part (a) asks, for each answer set of Π*, whether its trajectory is one of Π;
part (c) asks it for each solution of (Π, P), and a solution ends with P_m and
has P₁, ..., P_{m-1} before its last step (the definition of satisfaction). So
the plans of Π that matter are those whose action sequence is one of the answer
sets of Π* or that meet these two necessary conditions, and only those are
enumerated (:func:`plans_among`; the others cannot change a verdict): the same
parts are checked as on the set of all plans, which at horizon 6 has thousands.
"""

from __future__ import annotations

from collections.abc import Iterable

import clingo

from reduction_lab.generators.planning import (
    MAX_HORIZON,
    Action,
    PlanningProblem,
    Trajectory,
    random_problem,
    satisfies,
    trajectory,
)
from reduction_lab.theory.base import Claim, Counterexample

PLANNING_SIZES = (
    "planning problems: 1-3 objects, skeleton of 1-3 actions, horizon a shortest solution's "
    "length plus 0-1 (1-6)"
)
STATEMENT = (
    "Given an encoding of the answer set planning problem Π and a skeleton plan P, a "
    "solution τ of (Π, P) always contains a plan for Π and can be computed from the answer "
    "set of the encoding of Π appending with the encoding for the skeleton plan P."
)


def trajectories(text: str, horizon: int) -> set[Trajectory]:
    """The trajectories of the answer sets of a program text (clingo, every answer set)."""
    control = clingo.Control(["0", "--warn=none"])
    control.add("base", [], text + "#show occurs/2. #show h/2.\n")
    control.ground([("base", [])])
    found: set[Trajectory] = set()
    with control.solve(yield_=True) as handle:
        for model in handle:
            found.add(trajectory(frozenset(model.symbols(shown=True)), horizon))
    return found


def _occurs(action: Action, step: int | str) -> str:
    return f"occurs({action[0]}({action[1]}),{step})"


def plans_among(
    problem: PlanningProblem, sequences: Iterable[tuple[Action, ...]]
) -> set[Trajectory]:
    """The plans of Π (trajectories of its answer sets at horizon n) whose action sequence
    is one of ``sequences``, or that end with P_m and have P₁, ..., P_{m-1} before step n.

    Π is extended with fresh atoms ``__rl_seq(k)`` (one of them chosen) and constraints
    that only keep, for ``__rl_seq(k)``, the answer sets with the k-th action sequence
    (for k = 0: the two conditions). The fresh atoms occur in no rule of Π, so by the
    splitting set theorem the answer sets of the extension are X ∪ {__rl_seq(k)} for the
    answer sets X of Π that satisfy the constraints of k (Lifschitz and Turner 1994).
    """
    n = problem.horizon
    lines = [problem.domain_text()]
    listed = sorted(set(sequences))
    lines.append(f"1 {{ __rl_seq(0..{len(listed)}) }} 1.")
    if problem.skeleton:
        *before, last = problem.skeleton
        lines.append(f":- __rl_seq(0), not {_occurs(last, n)}.")
        for i, action in enumerate(before, start=1):
            lines.append(f"__rl_before({i}) :- {_occurs(action, 'T')}, step(T), T < {n}.")
            lines.append(f":- __rl_seq(0), not __rl_before({i}).")
    for k, actions in enumerate(listed, start=1):
        if len(actions) != n:
            lines.append(f":- __rl_seq({k}).")
            continue
        lines += [f":- __rl_seq({k}), not {_occurs(a, t)}." for t, a in enumerate(actions, 1)]
    return trajectories("\n".join(lines) + "\n", n)


def violation(problem: PlanningProblem, strict: bool) -> tuple[str, Trajectory] | None:
    n = problem.horizon
    encoded = trajectories(problem.program_text(strict=strict), n)
    # Every plan that parts (a) and (c) look at: those of the answer sets of Π* and those
    # that can satisfy P (a solution of length n ends with P_m, P₁ ... P_{m-1} before).
    plans = plans_among(problem, (tau.actions for tau in encoded))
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
    """The planning problem of a seed: K bounds the objects (at most 3, so that Π|_HU(Π)
    stays small); the horizon is a shortest solution's length plus 0 or 1, at most 6."""
    return random_problem(seed, max_objects=max(1, min(3, max_rules)), max_horizon=MAX_HORIZON)


CLAIM = Claim(
    name="skeleton-property",
    title="Property 1: answer sets of Π ∪ Π_P are exactly the solutions of (Π, P)",
    statement=STATEMENT,
    sample=sample,
    check=check,
    sizes=PLANNING_SIZES,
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
    sizes=PLANNING_SIZES,
    family="planning",
)
