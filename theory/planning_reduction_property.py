"""Property 2: the expanded set D* is a loop-admissible reduction of Π*.

    Property 2. Given the encoding Π* of a planning problem with a skeleton plan
    (Π, P), the expanded set D* of constants is a loop-admissible reduction of
    Π*. A solution of (Π, P) can be obtained from the answer set of Π*|_D*.

D* is the least superset of the relevant constants D closed under the
relation R of the relation facts (``in``, ``on``, ``holds``); D holds every
constant that is not an object and the objects of the skeleton plan
(:meth:`~reduction_lab.generators.planning.PlanningProblem.closure`). Checked,
in ``exact`` mode (the paper's Π|_D): D* is loop-admissible (the checker, the
definition read literally), and every answer set of Π*|_D* is contained in an
answer set of Π* (admissibility: its plan is a plan of the full encoding).
"""

from __future__ import annotations

from reduction_lab.generators.planning import PlanningProblem, trajectory
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.reductions import Property
from reduction_lab.syntax import parse_program
from reduction_lab.theory import reference
from reduction_lab.theory.base import Claim, Counterexample, atoms_text
from reduction_lab.theory.common import Case
from reduction_lab.theory.skeleton_property import PLANNING_SIZES, sample

STATEMENT = (
    "Given the encoding Π* of a planning problem with a skeleton plan (Π, P), the expanded "
    "set D* of constants is a loop-admissible reduction of Π*. A solution of (Π, P) can be "
    "obtained from the answer set of Π*|_D*."
)


def check(problem: PlanningProblem) -> Counterexample | None:
    text = problem.program_text()
    program = parse_program(text)
    closure = problem.closure(herbrand_universe(program))
    case = Case.parsed(text, program, closure)
    failures = []
    if not case.holds(Property.LOOP_ADMISSIBLE):
        failures.append("D* is not loop-admissible")
    lost = reference.unextendable(case.full, case.reduced)
    if lost is not None:
        failures.append(
            f"the plan {trajectory(lost, problem.horizon)} of an answer set of Π*|_D* "
            "is in no answer set of Π*"
        )
    if not failures:
        return None
    plan = "; ".join(f"{a} {o}" for a, o in problem.skeleton)
    return Counterexample(
        text,
        {"skeleton plan P": plan, "D*": atoms_text(closure), "failed": "; ".join(failures)},
        problem.horizon * 100 + len(problem.objects) * 10 + len(problem.skeleton),
    )


CLAIM = Claim(
    name="planning-reduction-property",
    title="Property 2: D* is loop-admissible for Π* and keeps the solutions",
    statement=STATEMENT,
    sample=sample,
    check=check,
    sizes=PLANNING_SIZES,
    family="planning",
)
