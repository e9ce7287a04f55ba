"""The public entry points: check a program and a domain D for each property.

>>> from clingo import Function
>>> from reduction_lab.syntax import parse_program
>>> program = parse_program("f(a). f(b). g(a,b). :- g(X,Y), f(X), f(Y).")
>>> check_admissible(program, [Function("a")]).verdict
<Verdict.FAILS: 'fails'>
>>> check_admissible(program, [Function("a"), Function("b")]).verdict
<Verdict.HOLDS: 'holds'>
"""

from __future__ import annotations

import time
from collections.abc import Iterable, Sequence

from clingo import Symbol

from reduction_lab.ground_program import GroundingMode
from reduction_lab.grounding import DEFAULT_MAX_GROUND_RULES
from reduction_lab.reductions.admissible import decide_admissible
from reduction_lab.reductions.budget import Budget, Cancellation, run_cancellable
from reduction_lab.reductions.instance import ReductionInstance, prepare_instance
from reduction_lab.reductions.loop_admissible import ExtensionScope, decide_loop_admissible
from reduction_lab.reductions.safe import decide_safe
from reduction_lab.reductions.verdicts import (
    PAPER_PROPERTIES,
    CheckReport,
    Property,
    PropertyResult,
    Verdict,
)
from reduction_lab.syntax import Program

_SCOPES = {
    Property.LOOP_ADMISSIBLE: ExtensionScope.ANY,
    Property.LOOP_ADMISSIBLE_GUARDED: ExtensionScope.GUARDED,
    Property.LOOP_ADMISSIBLE_FRESH: ExtensionScope.FRESH,
}


def decide_property(
    instance: ReductionInstance,
    prop: Property,
    budget: Budget,
    known: dict[Property, PropertyResult] | None = None,
) -> PropertyResult:
    """One property of a prepared instance, under a budget (``known``: results to reuse)."""
    known = known or {}
    if prop == Property.ADMISSIBLE:
        return decide_admissible(instance, budget)
    if prop == Property.SAFE:
        return decide_safe(instance, budget, known.get(Property.ADMISSIBLE))
    return decide_loop_admissible(instance, budget, _SCOPES[prop])


def _interrupted(prop: Property) -> PropertyResult:
    return PropertyResult(prop, Verdict.UNKNOWN, None, "Undecided: the check was interrupted.")


def _cancelled(cancellation: Cancellation | None) -> bool:
    return cancellation is not None and cancellation.cancelled


def check_instance(
    instance: ReductionInstance,
    properties: Sequence[Property] = PAPER_PROPERTIES,
    timeout: float | None = None,
    max_sat_calls: int | None = None,
    cancellation: Cancellation | None = None,
) -> CheckReport:
    """Decide each property in turn; ``timeout`` and ``max_sat_calls`` apply to each property.

    When ``cancellation`` is raised (or KeyboardInterrupt arrives in this thread)
    the properties not yet decided are ``unknown`` and the report says the run
    was interrupted. :func:`check_instance_interruptibly` wires Ctrl-C to it.
    """
    start = time.perf_counter()
    results: dict[Property, PropertyResult] = {}
    interrupted = False
    for prop in properties:
        if interrupted or _cancelled(cancellation):
            interrupted = True
            results[prop] = _interrupted(prop)
            continue
        budget = Budget(timeout, max_sat_calls, cancellation)
        try:
            results[prop] = decide_property(instance, prop, budget, results)
        except KeyboardInterrupt:
            interrupted = True
            results[prop] = _interrupted(prop)
        if _cancelled(cancellation):
            interrupted = True
    return CheckReport(
        domain=instance.domain,
        universe=instance.universe,
        results=tuple(results[prop] for prop in properties),
        seconds=time.perf_counter() - start,
        ground_rules_full=len(instance.full),
        ground_rules_reduced=len(instance.reduced),
        interrupted=interrupted,
    )


def check_instance_interruptibly(
    instance: ReductionInstance,
    properties: Sequence[Property] = PAPER_PROPERTIES,
    timeout: float | None = None,
    max_sat_calls: int | None = None,
) -> CheckReport:
    """:func:`check_instance` in a worker thread, so that Ctrl-C yields a partial report."""
    return run_cancellable(
        lambda cancellation: check_instance(
            instance, properties, timeout, max_sat_calls, cancellation
        )
    )


def check_all(
    program: Program,
    domain: Iterable[Symbol],
    properties: Sequence[Property | str] = PAPER_PROPERTIES,
    *,
    mode: GroundingMode = GroundingMode.EXACT,
    timeout: float | None = None,
    max_sat_calls: int | None = None,
    max_rules: int = DEFAULT_MAX_GROUND_RULES,
) -> CheckReport:
    """Ground Π over HU(Π) and D, then decide the properties (default: the paper's three)."""
    instance = prepare_instance(program, domain, mode, max_rules)
    return check_instance(instance, [Property(p) for p in properties], timeout, max_sat_calls)


def _check_one(
    prop: Property,
    program: Program,
    domain: Iterable[Symbol],
    mode: GroundingMode,
    timeout: float | None,
    max_sat_calls: int | None,
    max_rules: int,
) -> PropertyResult:
    instance = prepare_instance(program, domain, mode, max_rules)
    return decide_property(instance, prop, Budget(timeout, max_sat_calls))


def check_admissible(
    program: Program,
    domain: Iterable[Symbol],
    *,
    mode: GroundingMode = GroundingMode.EXACT,
    timeout: float | None = None,
    max_sat_calls: int | None = None,
    max_rules: int = DEFAULT_MAX_GROUND_RULES,
) -> PropertyResult:
    """Is D an admissible reduction of Π? (witness: an answer set of Π|_D with no extension)"""
    return _check_one(Property.ADMISSIBLE, program, domain, mode, timeout, max_sat_calls, max_rules)


def check_safe(
    program: Program,
    domain: Iterable[Symbol],
    *,
    mode: GroundingMode = GroundingMode.EXACT,
    timeout: float | None = None,
    max_sat_calls: int | None = None,
    max_rules: int = DEFAULT_MAX_GROUND_RULES,
) -> PropertyResult:
    """Is D a safe reduction of Π? (witness: an unextendable I_D or an uncovered I)"""
    return _check_one(Property.SAFE, program, domain, mode, timeout, max_sat_calls, max_rules)


def check_loop_admissible(
    program: Program,
    domain: Iterable[Symbol],
    *,
    variant: Property | str = Property.LOOP_ADMISSIBLE,
    mode: GroundingMode = GroundingMode.EXACT,
    timeout: float | None = None,
    max_sat_calls: int | None = None,
    max_rules: int = DEFAULT_MAX_GROUND_RULES,
) -> PropertyResult:
    """Is D a loop-admissible reduction of Π (or a stricter ``variant``)?"""
    prop = Property(variant)
    if prop not in _SCOPES:
        raise ValueError(f"not a loop-admissibility variant: {variant}")
    return _check_one(prop, program, domain, mode, timeout, max_sat_calls, max_rules)
