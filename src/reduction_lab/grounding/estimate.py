"""How many rule instances grounding would enumerate, counted before any is made.

``Π|_𝒟 = ⋃_{r∈Π} r|_𝒟`` (Section "Answer Set Programming with Variables") has, for a rule
r, at most one instance per assignment σ: in ``exact`` mode ``|D|`` values for each of its
guarded variables, and in both modes one value per element of each interval ``l..u``
(intervals are syntactic sugar, their values need not be in D). The estimate of r is

    ``Π sizes(intervals of r) · |D|^guarded(r)``
    ``+ Σ_elements Π sizes(intervals of r and of the element) · |D|^(guarded(r) + guarded(e))``

with ``|D| = 1`` when the domain does not bound the enumeration (``clingo`` mode, or before
HU(Π) is known). It is an upper bound on the rules r contributes and the work clingo does
to enumerate them, so it is checked against ``--max-ground-rules`` first: a rule whose
interval alone exceeds the limit is refused in milliseconds, not after expanding it.

What it covers: an interval whose bounds are ground is sized by evaluating its bounds
with clingo (``#const`` and arithmetic included, never the interval itself); an interval
with a variable in a bound (``X..X+3``) counts as one value, so such rules are bounded
only by the limit on the rules read back after grounding. Pools are already expanded
into separate rules by the parser, so each alternative is a rule of its own.

>>> from reduction_lab.syntax import parse_program
>>> from reduction_lab.grounding.plan import plan_rule
>>> program = parse_program("#const n=1000. p(1..n, 1..3). q(X) :- r(X).")
>>> plans = [plan_rule(i, rule) for i, rule in enumerate(program.rules)]
>>> sizes = rule_sizes(program, plans)
>>> [estimated_instances(plan, size, 5) for plan, size in zip(plans, sizes)]
[3000, 5]
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from clingo import Symbol, SymbolType, ast

from reduction_lab.errors import GroundingLimitError
from reduction_lab.grounding.plan import RulePlan
from reduction_lab.herbrand import evaluate_ground_terms, has_variable
from reduction_lab.syntax import Program, location_of

__all__ = [
    "RuleSize",
    "check_estimate",
    "estimated_instances",
    "rule_sizes",
    "total_estimate",
]


@dataclass(frozen=True)
class RuleSize:
    """The product of a rule's interval sizes, and of each choice element's own."""

    rule: int
    elements: tuple[int, ...]


def _ground_bounds(interval: ast.AST) -> tuple[str, str] | None:
    if has_variable(interval.left) or has_variable(interval.right):
        return None
    return str(interval.left), str(interval.right)


def _size(lower: Sequence[Symbol], upper: Sequence[Symbol]) -> int:
    """Values of ``l..u`` given the values of its bounds (clingo yields none if not numbers)."""
    lows = [value.number for value in lower if value.type == SymbolType.Number]
    ups = [value.number for value in upper if value.type == SymbolType.Number]
    if not lows or not ups:
        return 0
    return max(0, max(ups) - min(lows) + 1)


def rule_sizes(program: Program, plans: Sequence[RulePlan]) -> list[RuleSize]:
    """The :class:`RuleSize` of each plan, its ground interval bounds evaluated by clingo
    in one call (under Π's ``#const`` definitions)."""
    groups = [[plan.intervals, *(element.intervals for element in plan.elements)] for plan in plans]
    bounds = [
        _ground_bounds(interval)
        for group in groups
        for intervals in group
        for interval in intervals
    ]
    texts = [text for pair in bounds if pair is not None for text in pair]
    values = iter(evaluate_ground_terms(program, texts) if texts else [])
    sizes = iter([1 if pair is None else _size(next(values), next(values)) for pair in bounds])
    result = []
    for group in groups:
        products = [math.prod(next(sizes) for _ in intervals) for intervals in group]
        result.append(RuleSize(products[0], tuple(products[1:])))
    return result


def estimated_instances(plan: RulePlan, size: RuleSize, domain_size: int = 1) -> int:
    """The estimate of the module docstring for one rule over ``domain_size`` constants."""
    guarded = len(plan.guarded_variables)
    total: int = size.rule * math.prod([domain_size] * guarded)
    for element, product in zip(plan.elements, size.elements, strict=True):
        variables = guarded + len(element.guarded_variables)
        total += size.rule * product * math.prod([domain_size] * variables)
    return total


def total_estimate(
    plans: Sequence[RulePlan], sizes: Sequence[RuleSize], domain_size: int = 1
) -> int:
    """The estimate of the whole program over ``domain_size`` constants."""
    return sum(
        estimated_instances(plan, size, domain_size)
        for plan, size in zip(plans, sizes, strict=True)
    )


def check_estimate(
    plans: Sequence[RulePlan],
    sizes: Sequence[RuleSize],
    max_rules: int,
    domain_size: int | None = None,
) -> None:
    """Raise :class:`GroundingLimitError` when the rules' estimates add up to more than
    ``max_rules`` (``domain_size``: the exact mode's |D|; ``None``: intervals only)."""
    total = 0
    for plan, size in zip(plans, sizes, strict=True):
        estimate = estimated_instances(plan, size, 1 if domain_size is None else domain_size)
        total += estimate
        if total <= max_rules:
            continue
        location = location_of(plan.source)
        if domain_size is None:
            detail, hint = f"{_amount(estimate)} instances from its intervals", ""
        else:
            detail = (
                f"{_amount(estimate)} instances over {domain_size} constants and "
                f"{len(plan.guarded_variables)} variables"
            )
            hint = "use --mode clingo or "
        if total > estimate:
            detail += f", {_amount(total)} with the rules before it"
        raise GroundingLimitError(
            f"grounding would enumerate more than {max_rules} rule instances (the rule at "
            f"{location}: {detail}); {hint}raise --max-ground-rules"
        )


def _amount(number: int) -> str:
    return str(number) if number < 10**15 else f"about 10^{len(str(number)) - 1}"
