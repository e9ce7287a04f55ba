"""The public API for claims of the user's own (``docs/api.md``).

Define a claim over (Π, D) with :func:`program_claim` (or over a planning problem with
:func:`planning_claim`), or build a :class:`Claim` directly, and run it with
:func:`run_battery` on the same seeded random samples and parallel engines as
``reduction-lab verify``; a module of such claims runs from the command line with
``reduction-lab verify --claim-module my_claims.py``. Each result says what it covers
(:class:`Coverage`) and whether it is the verdict the claim records (``expected``):

>>> from reduction_lab.reductions import check_safe
>>> from reduction_lab.reductions import Verdict
>>> def whole_universe_is_safe(program, domain):
...     from reduction_lab.herbrand import herbrand_universe
...     universe = herbrand_universe(program)
...     if universe and check_safe(program, universe).verdict != Verdict.HOLDS:
...         return "HU(Π) is not a safe reduction"
...     return None
>>> claim = program_claim("hu-safe", "HU(Π) is a safe reduction of Π.", whole_universe_is_safe)
>>> [result] = run_battery([claim], samples=10, seed=1)
>>> print(result.verdict_text, exit_status([result]))
holds on 10 random samples (seed 1) 0
"""

from __future__ import annotations

from reduction_lab.theory.base import Claim, Counterexample, Kind
from reduction_lab.theory.battery import run_battery
from reduction_lab.theory.claims import CLAIMS, ClaimModuleError, load_claims
from reduction_lab.theory.custom import Found, planning_claim, program_claim
from reduction_lab.theory.report import (
    EXIT_AS_EXPECTED,
    EXIT_UNEXPECTED,
    EXIT_UNKNOWN,
    ClaimResult,
    exit_status,
)
from reduction_lab.theory.verdicts import ClaimVerdict, Coverage, HitRate, Mode, wilson

__all__ = [
    "CLAIMS",
    "EXIT_AS_EXPECTED",
    "EXIT_UNEXPECTED",
    "EXIT_UNKNOWN",
    "Claim",
    "ClaimModuleError",
    "ClaimResult",
    "ClaimVerdict",
    "Counterexample",
    "Coverage",
    "Found",
    "HitRate",
    "Kind",
    "Mode",
    "exit_status",
    "load_claims",
    "planning_claim",
    "program_claim",
    "run_battery",
    "wilson",
]
