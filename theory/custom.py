"""Claims of the user's own: a function over (Π, D) or over a planning problem.

:func:`program_claim` turns a function ``check(program, domain)`` that returns a
counterexample (a :class:`~reduction_lab.theory.base.Counterexample`, or a string saying
what went wrong) or ``None`` into a :class:`~reduction_lab.theory.base.Claim` that
:func:`~reduction_lab.theory.battery.run_battery` runs on the battery's random (Π, D)
samples, serially or in parallel, exactly as it runs the paper's claims;
:func:`planning_claim` does the same over the planning problems of the planning claims.
For a parallel run the function must be a module-level function of an importable module
(the claim is pickled to the workers).

>>> from reduction_lab.syntax import Program
>>> def at_most_99_rules(program: Program, domain: frozenset) -> str | None:
...     return "more than 99 rules" if len(program.rules) > 99 else None
>>> claim = program_claim("few-rules", "Every sampled program has at most 99 rules.",
...                       at_most_99_rules)
>>> from reduction_lab.theory.battery import run_battery
>>> [result] = run_battery([claim], samples=20, seed=0)
>>> result.verdict_text, result.as_expected
('holds on 20 random samples (seed 0)', True)
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from clingo import Symbol

from reduction_lab.generators.choices import RandomChooser
from reduction_lab.generators.domains import ProgramWithDomain, build_program_with_domain
from reduction_lab.generators.planning import PlanningProblem
from reduction_lab.generators.programs import ProgramShape
from reduction_lab.generators.shapes import resolve_shape
from reduction_lab.syntax import Program
from reduction_lab.theory.base import Claim, Counterexample, Kind, atoms_text, program_size
from reduction_lab.theory.common import (
    PROGRAM_DOMAIN_FAMILY,
    PROGRAM_DOMAIN_SIZES,
    sample_program_with_domain,
)
from reduction_lab.theory.skeleton_property import PLANNING_SIZES
from reduction_lab.theory.skeleton_property import sample as sample_planning_problem
from reduction_lab.theory.verdicts import ClaimVerdict

Found = Counterexample | str | None
"""What a user's check returns: a counterexample, what went wrong, or ``None`` (holds)."""
ProgramCheck = Callable[[Program, frozenset[Symbol]], Found]
PlanningCheck = Callable[[PlanningProblem], Found]


@dataclass(frozen=True)
class OnProgram:
    """A claim's check over a (Π, D) sample: calls ``function(Π, D)`` (picklable when
    ``function`` is)."""

    function: ProgramCheck

    def __call__(self, sample: ProgramWithDomain) -> Counterexample | None:
        found = self.function(sample.program(), sample.domain)
        if found is None or isinstance(found, Counterexample):
            return found
        text = sample.spec.text()
        return Counterexample(
            text,
            {"domain": atoms_text(sample.domain), "failed": str(found)},
            program_size(text) * 10 + len(sample.domain),
        )


@dataclass(frozen=True)
class OnPlanningProblem:
    """A claim's check over a planning problem: calls ``function(problem)``."""

    function: PlanningCheck

    def __call__(self, problem: PlanningProblem) -> Counterexample | None:
        found = self.function(problem)
        if found is None or isinstance(found, Counterexample):
            return found
        plan = "; ".join(f"{a} {o}" for a, o in problem.skeleton)
        return Counterexample(
            problem.program_text(),
            {"skeleton plan P": plan, "failed": str(found)},
            problem.horizon * 100 + len(problem.objects) * 10 + len(problem.skeleton),
        )


@dataclass(frozen=True)
class ShapedSampler:
    """A (Π, D) sampler of a given :class:`ProgramShape` (``max_rules`` caps its rules)."""

    shape: ProgramShape

    def __call__(self, seed: int, max_rules: int) -> ProgramWithDomain:
        rules = min(self.shape.max_rules, max_rules)
        shape = self.shape.with_(max_rules=rules, min_rules=min(self.shape.min_rules, rules))
        return build_program_with_domain(RandomChooser.from_seed(seed), shape)


def program_claim(
    name: str,
    statement: str,
    check: ProgramCheck,
    *,
    title: str = "",
    kind: Kind = Kind.UNIVERSAL,
    expected: ClaimVerdict | None = None,
    shape: ProgramShape | str | None = None,
) -> Claim:
    """A claim about a program Π and a set D ⊆ HU(Π) of constants.

    ``check(program, domain)`` returns ``None`` when the claim holds on (Π, D), else a
    counterexample or a string saying what failed (for an existential claim: the
    witness). Without ``shape`` the claim draws the samples of the paper's claims about
    (Π, D) (same seeds, same programs; one run grounds each sample once for all of
    them); with one (a :class:`ProgramShape` or ``"uniform"``, ``"positive"``,
    ``"negative"``) it draws its own stream of that shape.
    """
    if shape is None:
        return Claim(
            name,
            title or name,
            statement,
            sample=sample_program_with_domain,
            check=OnProgram(check),
            kind=kind,
            sizes=PROGRAM_DOMAIN_SIZES,
            family=PROGRAM_DOMAIN_FAMILY,
            expected=expected,
        )
    resolved = resolve_shape(shape, {})
    return Claim(
        name,
        title or name,
        statement,
        sample=ShapedSampler(resolved),
        check=OnProgram(check),
        kind=kind,
        sizes=f"random (Π, D), bias {resolved.bias}, ≤ {resolved.max_rules} rules",
        expected=expected,
    )


def planning_claim(
    name: str,
    statement: str,
    check: PlanningCheck,
    *,
    title: str = "",
    kind: Kind = Kind.UNIVERSAL,
    expected: ClaimVerdict | None = None,
) -> Claim:
    """A claim about a planning problem with a skeleton plan (the samples of the
    paper's planning claims: Property 1 and Property 2)."""
    return Claim(
        name,
        title or name,
        statement,
        sample=sample_planning_problem,
        check=OnPlanningProblem(check),
        kind=kind,
        sizes=PLANNING_SIZES,
        family="planning",
        expected=expected,
    )


__all__ = [
    "Found",
    "OnPlanningProblem",
    "OnProgram",
    "PlanningCheck",
    "ProgramCheck",
    "ShapedSampler",
    "planning_claim",
    "program_claim",
]
