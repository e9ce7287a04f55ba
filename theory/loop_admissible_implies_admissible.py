"""The theorem "if D is a loop-admissible reduction of Π, then D is an admissible reduction of Π".

    Theorem. Given a subset D of HU(Π) for an ASP program Π, if D is a
    loop-admissible reduction of Π, then D is an admissible reduction of Π.

Read literally (``docs/definitions.md``), the claim is false: see
``docs/theory-findings.md``. The smallest counterexample found is kept in
``tests/test_theory_loop_admissible.py`` as a test asserting that the claim
fails on it; :mod:`reduction_lab.theory.loop_admissible_repaired` states and
tests the repaired claim.
"""

from __future__ import annotations

from reduction_lab.generators.domains import ProgramWithDomain
from reduction_lab.reductions import Property
from reduction_lab.theory import reference
from reduction_lab.theory.base import Claim, Counterexample, atoms_text
from reduction_lab.theory.common import (
    PROGRAM_DOMAIN_FAMILY,
    PROGRAM_DOMAIN_SIZES,
    Case,
    sample_program_with_domain,
)

STATEMENT = (
    "Given a subset D of HU(Π) for an ASP program Π, if D is a loop-admissible reduction "
    "of Π, then D is an admissible reduction of Π."
)


def check(sample: ProgramWithDomain) -> Counterexample | None:
    case = Case.of(sample)
    if not case.holds(Property.LOOP_ADMISSIBLE) or case.holds(Property.ADMISSIBLE):
        return None
    witness = reference.unextendable(case.full, case.reduced)
    return case.counterexample(
        failed="D is loop-admissible but not admissible",
        **{"answer set of Π|_D in no answer set of Π": atoms_text(witness or ())},
    )


CLAIM = Claim(
    name="loop-admissible-implies-admissible",
    title="Theorem: every loop-admissible reduction is admissible",
    statement=STATEMENT,
    sample=sample_program_with_domain,
    check=check,
    sizes=PROGRAM_DOMAIN_SIZES,
    family=PROGRAM_DOMAIN_FAMILY,
)
