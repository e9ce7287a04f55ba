"""The repaired theorem: condition 1 with the supports of I_D preserved implies admissibility.

The proof of the theorem "loop-admissible implies admissible" breaks in its
case 2 (see ``docs/theory-findings.md``): it evaluates LF(L, Π) on I_D, but
the answer set it builds is I_D ∪ I′, and I′ may contain an atom that a
negative literal of I_D's supporting rule forbids. The weakest repair we can
justify strengthens condition 1 only there, and needs no condition 2 at all:

    Repaired theorem. Let Π|_D ⊆ Π|_HU(Π). If for every answer set I_D of Π|_D
    there is an interpretation I′ such that I_D ∪ I′ satisfies the rules of
    Π|_HU(Π) and the loop formulas of every loop L′ ⊆ I′ of Π, and I′ contains
    no atom a with `not a` in the body of a rule of Π|_D whose body I_D
    satisfies, then D is an admissible reduction of Π.

Proof. Let J = I_D ∪ I′ (I′ disjoint from I_D without loss of generality).
J is a model of Π|_HU(Π). Let L ⊆ J be a loop of Π. If L ∩ I_D = ∅ then L ⊆ I′
and LF(L, Π) holds by assumption. Otherwise let h be the first atom of L ∩ I_D
derived in the least model of the reduct (Π|_D)^{I_D}, by a rule r: body⁺(r) ⊆ I_D
holds atoms derived before h, so body⁺(r) ∩ L = ∅, and r ∈ R⁻(L, Π) because
Π|_D ⊆ Π|_HU(Π). body⁻(r) ∩ I_D = ∅ (r is in the reduct) and body⁻(r) ∩ I′ = ∅
(the assumption), so body(r) holds in J and LF(L, Π) holds. By Theorem 1 J is an
answer set of Π, and I_D ⊆ J. ∎

The two variants of the checker (``loop-admissible-guarded``: I′ avoids every
atom under ``not`` in Π|_D; ``loop-admissible-fresh``: I′ avoids every atom of
Π|_D) are special cases; the check tests all three.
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
    "If for every answer set I_D of Π|_D there is an I′ with I_D ∪ I′ ⊨ Π|_HU(Π), "
    "I_D ∪ I′ ⊨ LF(L′, Π) for every loop L′ ⊆ I′, and I′ avoiding every atom under `not` "
    "in a rule of Π|_D whose body I_D satisfies, then D is admissible (no condition 2 needed)."
)


def support_preserving(case: Case) -> bool:
    """Condition 1*: condition 1 with an I′ that keeps I_D's supporting bodies true."""
    return reference.uncompletable(case.full, case.reduced, preserve_supports=True) is None


def check(sample: ProgramWithDomain) -> Counterexample | None:
    case = Case.of(sample)
    if case.holds(Property.ADMISSIBLE):
        return None
    if support_preserving(case):
        return case.counterexample(failed="condition 1* holds but D is not admissible")
    for variant in (Property.LOOP_ADMISSIBLE_GUARDED, Property.LOOP_ADMISSIBLE_FRESH):
        if case.holds(variant):
            return case.counterexample(failed=f"D is {variant} but not admissible")
    return None


CLAIM = Claim(
    name="loop-admissible-repaired",
    title="Repaired theorem: condition 1 preserving I_D's supports implies admissible",
    statement=STATEMENT,
    sample=sample_program_with_domain,
    check=check,
    sizes=PROGRAM_DOMAIN_SIZES,
    family=PROGRAM_DOMAIN_FAMILY,
)
