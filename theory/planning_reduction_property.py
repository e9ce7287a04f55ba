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

When D* = HU(Π*), Π*|_D* is Π*|_HU(Π*) itself: D* is loop-admissible by the definition
(I′ = ∅, and every loop of Π* is one of Π*|_D*; ``docs/definitions.md``) and every answer
set of Π*|_D* is one of Π*. :func:`d_star_is_whole_universe` recognises these samples,
and the battery counts them as holding by definition instead of checking them (about
60% of the generated problems); :func:`check` still decides them, by computation.
"""

from __future__ import annotations

from functools import lru_cache

from clingo import Symbol

from reduction_lab.generators.planning import PlanningProblem, trajectory
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.reductions import Property
from reduction_lab.syntax import Program, parse_program
from reduction_lab.theory import reference
from reduction_lab.theory.base import Claim, Counterexample, atoms_text
from reduction_lab.theory.common import Case
from reduction_lab.theory.skeleton_property import PLANNING_SIZES, sample

STATEMENT = (
    "Given the encoding Π* of a planning problem with a skeleton plan (Π, P), the expanded "
    "set D* of constants is a loop-admissible reduction of Π*. A solution of (Π, P) can be "
    "obtained from the answer set of Π*|_D*."
)


@lru_cache(maxsize=4)
def _encoding(
    problem: PlanningProblem,
) -> tuple[str, Program, frozenset[Symbol], frozenset[Symbol]]:
    """Π*'s text, parsed, HU(Π*) and D* (memoised: the battery asks
    :func:`d_star_is_whole_universe` and then :func:`check` of the same problem)."""
    text = problem.program_text()
    program = parse_program(text)
    universe = herbrand_universe(program)
    return text, program, universe, problem.closure(universe)


def d_star_is_whole_universe(problem: PlanningProblem) -> bool:
    """D* = HU(Π*): then Property 2 holds by definition (see the module docstring)."""
    _text, _program, universe, closure = _encoding(problem)
    return closure == universe


def check(problem: PlanningProblem) -> Counterexample | None:
    text, program, _universe, closure = _encoding(problem)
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
    holds_by_definition=d_star_is_whole_universe,
)
