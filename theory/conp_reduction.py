"""The reduction in the proof of the coNP-hardness theorem.

    Theorem. Given a subset D of HU(Π) for an ASP program Π, deciding whether D
    is an admissible reduction or a safe reduction of Π is coNP-hard.

    Proof. [...] HU(Π) = {o1, o2}, Π|_HU(Π) has no answer sets, Π|_{o1} has an
    answer set iff the 3-SAT problem is satisfiable. Then {o1} is an admissible
    or a safe reduction iff the 3-SAT problem is unsatisfiable.

For a random 3-CNF formula, the program is built as in the proof
(:mod:`reduction_lab.generators.sat_reduction`); python-sat decides the formula;
the four statements are checked with the reduction checker and the references.
"""

from __future__ import annotations

from reduction_lab.generators.sat_reduction import (
    O1,
    O2,
    Formula,
    is_satisfiable,
    random_formula,
    reduction_text,
)
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.reductions import Property
from reduction_lab.theory import reference
from reduction_lab.theory.base import Claim, Counterexample
from reduction_lab.theory.common import Case

STATEMENT = (
    "HU(Π) = {o1, o2}, Π|_HU(Π) has no answer sets, Π|_{o1} has an answer set iff the 3-SAT "
    "problem is satisfiable. Then {o1} is an admissible or a safe reduction iff the 3-SAT "
    "problem is unsatisfiable."
)


def check(formula: Formula) -> Counterexample | None:
    text = reduction_text(formula)
    case = Case(text, frozenset([O1]))
    satisfiable = is_satisfiable(formula)
    failures = []
    if herbrand_universe(case.program) != {O1, O2}:
        failures.append("HU(Π) is not {o1, o2}")
    if reference.has_answer_set(case.full):
        failures.append("Π|_HU(Π) has an answer set")
    if reference.has_answer_set(case.reduced) != satisfiable:
        failures.append(
            f"Π|_{{o1}} has an answer set: {not satisfiable}, formula satisfiable: {satisfiable}"
        )
    for prop in (Property.ADMISSIBLE, Property.SAFE):
        if case.holds(prop) == satisfiable:
            failures.append(f"{{o1}} {prop}: {not satisfiable}, formula satisfiable: {satisfiable}")
    if not failures:
        return None
    return Counterexample(
        text,
        {
            "domain": "{o1}",
            "formula (DIMACS)": formula.dimacs().replace("\n", " | "),
            "failed": "; ".join(failures),
        },
        len(formula.clauses) * 10 + formula.variables,
    )


def sample(seed: int, max_rules: int) -> Formula:
    # K bounds the clauses at 3K (each clause is one constraint of Π).
    return random_formula(seed, max_variables=5, max_clauses=3 * max_rules)


CLAIM = Claim(
    name="conp-reduction",
    title="coNP-hardness reduction: {o1} is admissible (and safe) iff the 3-CNF is unsatisfiable",
    statement=STATEMENT,
    sample=sample,
    check=check,
    sizes="random 3-CNF, 1-5 variables, 0-3K clauses",
)
