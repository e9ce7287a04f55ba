"""Three facts that follow from the definitions of Section "Reduce Domains of Variables".

    (a) "An admissible reduction D of Π is also a safe reduction of Π, if [...]":
        every safe reduction is admissible;
    (b) "Note that for D ⊆ HU(Π), while Π|_D ⊆ Π|_HU(Π) [...]";
    (c) D = HU(Π) is always a safe reduction (Π|_HU(Π) is Π's own grounding).

(a) is checked on the checker's verdicts and on the references, (b) rule by rule
on the exact grounding (the paper's definition), (c) with both.
"""

from __future__ import annotations

from reduction_lab.generators.domains import ProgramWithDomain
from reduction_lab.reductions import Property
from reduction_lab.theory import reference
from reduction_lab.theory.base import Claim, Counterexample
from reduction_lab.theory.common import (
    PROGRAM_DOMAIN_FAMILY,
    PROGRAM_DOMAIN_SIZES,
    Case,
    sample_program_with_domain,
)

STATEMENT = (
    "Every safe reduction is admissible; for D ⊆ HU(Π), Π|_D ⊆ Π|_HU(Π); "
    "D = HU(Π) is a safe reduction of Π."
)


def check(sample: ProgramWithDomain) -> Counterexample | None:
    case = Case.of(sample)
    if case.holds(Property.SAFE) and not case.holds(Property.ADMISSIBLE):
        return case.counterexample(failed="the checker: safe but not admissible")
    if reference.is_safe(case.full, case.reduced) and not reference.is_admissible(
        case.full, case.reduced
    ):
        return case.counterexample(failed="the reference: safe but not admissible")
    if not case.reduced.is_subprogram_of(case.full):
        extra = sorted(set(case.reduced.rules) - set(case.full.rules))[0]
        return case.counterexample(failed=f"Π|_D has the rule {extra}, which Π|_HU(Π) lacks")
    whole = case.whole() if case.instance.universe else None
    if whole is not None:
        if not whole.holds(Property.SAFE):
            return whole.counterexample(failed="the checker: HU(Π) is not a safe reduction")
        if not reference.is_safe(whole.full, whole.reduced):
            return whole.counterexample(failed="the reference: HU(Π) is not a safe reduction")
    return None


CLAIM = Claim(
    name="definitions",
    title="Safe implies admissible; Π|_D ⊆ Π|_HU(Π); HU(Π) is safe",
    statement=STATEMENT,
    sample=sample_program_with_domain,
    check=check,
    sizes=PROGRAM_DOMAIN_SIZES,
    family=PROGRAM_DOMAIN_FAMILY,
)
