"""The remark after the proof: a loop-admissible reduction need not be safe.

    Notice that, a loop-admissible reduction D does not imply a safe reduction,
    as for a loop L ⊆ I_D in both Π|_D and Π|_HU(D), LF(L, Π|_D) ⊃ LF(L, Π|_HU(D))
    but not vice versa.

An existential claim: a witness is a (Π, D) with D loop-admissible and not
safe. Since the literal loop-admissibility does not even imply admissibility
(:mod:`reduction_lab.theory.loop_admissible_implies_admissible`), a witness
that is also admissible and meets the repaired condition 1*
(:mod:`reduction_lab.theory.loop_admissible_repaired`) is ranked first: it shows
the remark for the repaired notion too.
"""

from __future__ import annotations

from reduction_lab.generators.domains import ProgramWithDomain
from reduction_lab.reductions import Property
from reduction_lab.theory import reference
from reduction_lab.theory.base import Claim, Counterexample, Kind, atoms_text
from reduction_lab.theory.common import (
    PROGRAM_DOMAIN_FAMILY,
    PROGRAM_DOMAIN_SIZES,
    Case,
    sample_program_with_domain,
)
from reduction_lab.theory.loop_admissible_repaired import support_preserving

STATEMENT = "A loop-admissible reduction D does not imply a safe reduction."


def check(sample: ProgramWithDomain) -> Counterexample | None:
    """The witness, or None when this sample is not one."""
    case = Case.of(sample)
    if not case.holds(Property.LOOP_ADMISSIBLE) or case.holds(Property.SAFE):
        return None
    strong = case.holds(Property.ADMISSIBLE) and support_preserving(case)
    witness = case.counterexample(
        witness="D is loop-admissible but not safe",
        **{
            "also admissible and meets the repaired condition 1*": "yes" if strong else "no",
            "answer set of Π containing no answer set of Π|_D": atoms_text(
                reference.uncovered(case.full, case.reduced) or ()
            ),
        },
    )
    if strong:
        return witness
    return type(witness)(witness.program, witness.details, witness.size + 1000)


CLAIM = Claim(
    name="loop-admissible-not-safe",
    title="Remark: a loop-admissible reduction need not be safe (search for a witness)",
    statement=STATEMENT,
    sample=sample_program_with_domain,
    check=check,
    kind=Kind.EXISTENTIAL,
    sizes=PROGRAM_DOMAIN_SIZES,
    family=PROGRAM_DOMAIN_FAMILY,
)
