"""The reduction checker: admissible, safe and loop-admissible reductions.

Public API (every function returns a :class:`PropertyResult` or a
:class:`CheckReport`; a failing result carries a witness):

* :func:`check_admissible`, :func:`check_safe`, :func:`check_loop_admissible`,
  :func:`check_all` take a :class:`~reduction_lab.syntax.Program` and a set D of
  constants; :func:`prepare_instance` and :func:`check_instance` separate the
  grounding from the checks;
* :func:`brute_force_admissible`, :func:`brute_force_safe`,
  :func:`brute_force_loop_admissible` are the enumeration references (tiny
  programs) on a prepared instance;
* :func:`compute_closure` computes the paper's D* (Section "Application to
  Answer Set Planning") for any program;
* :func:`witness_problems` re-verifies a failing result's witness with other
  oracles (empty list: confirmed).
"""

from reduction_lab.reductions.brute_force import (
    brute_force_admissible,
    brute_force_loop_admissible,
    brute_force_safe,
)
from reduction_lab.reductions.budget import Budget
from reduction_lab.reductions.check import (
    check_admissible,
    check_all,
    check_instance,
    check_loop_admissible,
    check_safe,
    decide_property,
)
from reduction_lab.reductions.domain_closure import DomainClosure, compute_closure, fact_relations
from reduction_lab.reductions.instance import ReductionInstance, prepare_instance
from reduction_lab.reductions.loop_admissible import ExtensionScope
from reduction_lab.reductions.verdicts import (
    PAPER_PROPERTIES,
    CheckReport,
    LoopConflict,
    Property,
    PropertyResult,
    UncompletableAnswerSet,
    UncoveredAnswerSet,
    UnextendableAnswerSet,
    Verdict,
    Witness,
)
from reduction_lab.reductions.witness_check import witness_problems

__all__ = [
    "PAPER_PROPERTIES",
    "Budget",
    "CheckReport",
    "DomainClosure",
    "ExtensionScope",
    "LoopConflict",
    "Property",
    "PropertyResult",
    "ReductionInstance",
    "UncompletableAnswerSet",
    "UncoveredAnswerSet",
    "UnextendableAnswerSet",
    "Verdict",
    "Witness",
    "brute_force_admissible",
    "brute_force_loop_admissible",
    "brute_force_safe",
    "check_admissible",
    "check_all",
    "check_instance",
    "check_loop_admissible",
    "check_safe",
    "compute_closure",
    "decide_property",
    "fact_relations",
    "prepare_instance",
    "witness_problems",
]
