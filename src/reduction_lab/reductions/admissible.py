"""Admissible reductions (Section "Reduce Domains of Variables"), decided by CEGAR.

    Definition. Given an ASP program Π (with variables), a set 𝒟 of constants
    with 𝒟 ⊆ HU(Π) is an *admissible reduction* of Π, if for every answer set
    I_𝒟 of the ground program Π|_𝒟, there always exists an answer set I of Π
    such that I_𝒟 ⊆ I.

The ∀∃ question is answered with two incremental SAT-based answer-set solvers
(completion plus lazily added loop formulas, :mod:`reduction_lab.semantics`):
the *proposer* over Π|_D yields a candidate I_D, the *extender* over Π|_HU(Π)
looks for an answer set I ⊇ I_D under the assumptions I_D. When I is found,
every candidate contained in I is ruled out at once by the clause
⋁_{a ∈ atoms(Π|_D) \\ I} a; when none is found, I_D is the witness. The loop
ends after at most as many rounds as there are answer sets of Π needed to cover
those of Π|_D, not after enumerating the answer sets of Π|_D.
"""

from __future__ import annotations

from reduction_lab.reductions._results import SearchProgress, decide
from reduction_lab.reductions.budget import Budget
from reduction_lab.reductions.instance import ReductionInstance
from reduction_lab.reductions.sat import BudgetedAnswerSetSolver
from reduction_lab.reductions.verdicts import (
    Property,
    PropertyResult,
    UnextendableAnswerSet,
    Witness,
)


def find_unextendable_answer_set(
    instance: ReductionInstance, budget: Budget, progress: SearchProgress | None = None
) -> UnextendableAnswerSet | None:
    """An answer set of Π|_D contained in no answer set of Π|_HU(Π), or ``None``.

    Raises :class:`~reduction_lab.reductions.budget.BudgetExhausted` when the
    budget runs out before the question is decided.
    """
    candidates_atoms = sorted(instance.reduced.head_atoms)
    with (
        BudgetedAnswerSetSolver(instance.reduced, instance.reduced_graph) as proposer,
        BudgetedAnswerSetSolver(instance.full, instance.full_graph) as extender,
    ):
        # An extension with many atoms of Π|_D true covers many candidates at once.
        extender.prefer(candidates_atoms, True)
        while True:
            candidate = proposer.solve_under(budget)
            if candidate is None:
                return None
            if progress is not None:
                progress.candidates += 1
            if not all(extender.has_atom(atom) for atom in candidate):
                # An atom Π|_HU(Π) does not even mention is in no answer set of it.
                return UnextendableAnswerSet(candidate)
            extension = extender.solve_under(budget, [extender.literal(atom) for atom in candidate])
            if extension is None:
                return UnextendableAnswerSet(candidate)
            escape = [proposer.literal(a) for a in candidates_atoms if a not in extension]
            if not escape:
                return None  # every answer set of Π|_D lies inside `extension`
            proposer.add_clause(escape)


def explain_unextendable(witness: Witness) -> str:
    assert isinstance(witness, UnextendableAnswerSet)
    return (
        "This I_D is an answer set of Π|_D, but no answer set of Π|_HU(Π) contains it, "
        "so D is not an admissible reduction."
    )


def decide_admissible(instance: ReductionInstance, budget: Budget) -> PropertyResult:
    """The verdict on admissibility of ``instance.domain``, with a witness when it fails."""
    progress = SearchProgress()
    return decide(
        Property.ADMISSIBLE,
        budget,
        lambda: find_unextendable_answer_set(instance, budget, progress),
        progress.holds_explanation(
            "Every answer set of Π|_D is contained in an answer set of Π|_HU(Π)."
        ),
        explain_unextendable,
    )
