"""Safe reductions (Section "Reduce Domains of Variables").

    Definition. An admissible reduction 𝒟 of Π is also a *safe reduction* of
    Π, if for every answer set I of Π, there always exists an answer set I_𝒟
    of Π|_𝒟 such that I_𝒟 ⊆ I.

So D is safe iff it is admissible and every answer set of Π *covers* an answer
set of Π|_D. The covering condition is decided like admissibility, with the
roles swapped: a proposer over Π|_HU(Π) yields I, a coverer over Π|_D looks for
an answer set I_D ⊆ I (assumptions: every atom of Π|_D outside I is false).
When I_D is found, every I ⊇ I_D is ruled out by the clause ⋁_{a ∈ I_D} ¬a.
"""

from __future__ import annotations

from reduction_lab.reductions._results import decide
from reduction_lab.reductions.admissible import find_unextendable_answer_set
from reduction_lab.reductions.budget import Budget, BudgetExhausted
from reduction_lab.reductions.instance import ReductionInstance
from reduction_lab.reductions.sat import BudgetedAnswerSetSolver
from reduction_lab.reductions.verdicts import (
    Property,
    PropertyResult,
    UncoveredAnswerSet,
    UnextendableAnswerSet,
    Verdict,
    Witness,
)


def find_uncovered_answer_set(
    instance: ReductionInstance, budget: Budget
) -> UncoveredAnswerSet | None:
    """An answer set of Π|_HU(Π) containing no answer set of Π|_D, or ``None``."""
    with (
        BudgetedAnswerSetSolver(instance.full, instance.full_graph) as proposer,
        BudgetedAnswerSetSolver(instance.reduced, instance.reduced_graph) as coverer,
    ):
        reduced_atoms = instance.reduced.head_atoms
        while True:
            candidate = proposer.solve_under(budget)
            if candidate is None:
                return None
            outside = [coverer.literal(a, False) for a in reduced_atoms if a not in candidate]
            covered_by = coverer.solve_under(budget, outside)
            if covered_by is None:
                return UncoveredAnswerSet(candidate)
            if not covered_by:
                return None  # the empty answer set of Π|_D is inside every I
            proposer.add_clause([proposer.literal(a, False) for a in covered_by])


def _explain(witness: Witness) -> str:
    if isinstance(witness, UnextendableAnswerSet):
        return (
            "D is not admissible (this answer set I_D of Π|_D has no extension to an "
            "answer set of Π|_HU(Π)), so it is not a safe reduction either."
        )
    return (
        "This I is an answer set of Π|_HU(Π) that contains no answer set of Π|_D, "
        "so D is not a safe reduction."
    )


def decide_safe(
    instance: ReductionInstance,
    budget: Budget,
    admissible: PropertyResult | None = None,
) -> PropertyResult:
    """The verdict on safety; reuses an admissibility result already computed for ``instance``."""

    def search() -> Witness | None:
        if admissible is not None and admissible.verdict == Verdict.FAILS:
            return admissible.witness
        uncovered = find_uncovered_answer_set(instance, budget)
        if uncovered is not None:
            return uncovered
        if admissible is not None and admissible.verdict == Verdict.HOLDS:
            return None
        if admissible is not None:  # unknown: do not claim more than was computed
            raise BudgetExhausted(
                "every answer set of Π|_HU(Π) covers one of Π|_D, but admissibility is undecided"
            )
        return find_unextendable_answer_set(instance, budget)

    return decide(
        Property.SAFE,
        budget,
        search,
        "D is admissible, and every answer set of Π|_HU(Π) contains an answer set of Π|_D.",
        _explain,
    )
