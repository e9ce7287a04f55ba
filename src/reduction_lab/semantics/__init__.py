"""Answer sets, three independent ways.

* ``clingo``: clingo on the ground program (fed through its backend);
* ``sat``: Clark's completion plus loop formulas with python-sat (ASSAT);
* ``reduct``: the Gelfond-Lifschitz definition, by testing candidates.

All three must agree on every program (the paper's Theorem 1, due to Lin and Zhao).

The answer sets of a translated program (:mod:`reduction_lab.grounding.translate`) hold its
auxiliary atoms; :func:`printed_answer_sets` projects them as clingo prints them.
"""

from __future__ import annotations

from collections.abc import Iterator
from enum import StrEnum

from clingo import Symbol

from reduction_lab.errors import ReductionLabError
from reduction_lab.ground_program import GroundProgram
from reduction_lab.semantics.clingo_oracle import clingo_answer_sets
from reduction_lab.semantics.reduct import answer_sets_by_definition, is_answer_set, is_model
from reduction_lab.semantics.sat_oracle import AnswerSetSolver, sat_answer_sets


class Oracle(StrEnum):
    """The three independent ways to the answer sets (they must agree: Theorem 1)."""

    CLINGO = "clingo"  # clingo on the ground program, fed through its backend
    SAT = "sat"  # Clark's completion plus loop formulas, python-sat (ASSAT)
    REDUCT = "reduct"  # the Gelfond-Lifschitz definition, testing candidates


ORACLES: tuple[Oracle, ...] = tuple(Oracle)

__all__ = [
    "ORACLES",
    "AnswerSetSolver",
    "Oracle",
    "answer_sets",
    "answer_sets_by_definition",
    "clingo_answer_sets",
    "is_answer_set",
    "is_model",
    "optimal_answer_sets",
    "printed_answer_sets",
    "sat_answer_sets",
    "sorted_answer_sets",
]


def answer_sets(
    program: GroundProgram, oracle: Oracle = Oracle.CLINGO, limit: int | None = None
) -> Iterator[frozenset[Symbol]]:
    """The answer sets of a ground program from the chosen oracle (at most ``limit``)."""
    try:
        oracle = Oracle(oracle)
    except ValueError:
        raise ReductionLabError(
            f"unknown oracle '{oracle}' (clingo, sat or reduct)", parameter="oracle"
        ) from None
    if oracle is Oracle.CLINGO:
        return clingo_answer_sets(program, limit)
    if oracle is Oracle.SAT:
        return sat_answer_sets(program, limit)
    generator = answer_sets_by_definition(program)
    if limit is None:
        return generator
    return (answer for _, answer in zip(range(limit), generator, strict=False))


def sorted_answer_sets(
    program: GroundProgram, oracle: Oracle = Oracle.CLINGO, limit: int | None = None
) -> list[list[Symbol]]:
    """Answer sets as sorted lists of atoms, in a canonical order (for output and comparison)."""
    return sorted(sorted(answer) for answer in answer_sets(program, oracle, limit))


def printed_answer_sets(
    program: GroundProgram,
    oracle: Oracle = Oracle.CLINGO,
    limit: int | None = None,
    show_all: bool = False,
    optimal: bool = False,
) -> list[list[Symbol]]:
    """The answer sets as printed, in a canonical order: each one projected by the
    program's output table (``#show``; with ``show_all``, or for a program inside the
    fragment, every atom), auxiliary atoms dropped. One entry per answer set, as clingo
    prints one per model: two may print alike when they differ only in hidden atoms.

    With ``optimal``, only the answer sets of least cost (``#minimize``, weak constraints:
    :meth:`GroundProgram.cost`, compared lexicographically, the highest priority first);
    they are picked out of all answer sets, so ``limit`` must then be ``None``."""
    if optimal:
        if limit is not None:
            raise ReductionLabError(
                "the optimal answer sets are picked out of all of them; leave out -n",
                parameter="limit",
            )
        found = list(optimal_answer_sets(program, oracle)[1])
    else:
        found = list(answer_sets(program, oracle, limit))
    return sorted(sorted(program.project(answer, show_all)) for answer in found)


def optimal_answer_sets(
    program: GroundProgram, oracle: Oracle = Oracle.CLINGO
) -> tuple[tuple[int, ...] | None, list[frozenset[Symbol]]]:
    """The least cost (``None`` without answer sets) and the answer sets that have it,
    picked out of all answer sets: the costs of :meth:`GroundProgram.cost`, compared
    lexicographically, the highest priority first, as clingo's optimisation does."""
    found = list(answer_sets(program, oracle))
    if not found:
        return None, []
    best = min(program.cost(answer) for answer in found)
    return best, [answer for answer in found if program.cost(answer) == best]
