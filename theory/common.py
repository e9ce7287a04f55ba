"""Shared plumbing for the claims about (Π, D): ground once, decide with the checker."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property, lru_cache

from clingo import Symbol

from reduction_lab.generators.choices import RandomChooser
from reduction_lab.generators.domains import ProgramWithDomain, build_program_with_domain
from reduction_lab.generators.programs import SHAPES, ProgramShape
from reduction_lab.ground_program import GroundProgram
from reduction_lab.grounding import ground
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.reductions import Budget, Property, Verdict
from reduction_lab.reductions.check import decide_property
from reduction_lab.reductions.instance import ReductionInstance
from reduction_lab.syntax import Program, parse_program
from reduction_lab.theory.base import Counterexample, atoms_text, program_size

SHAPE_NAMES: tuple[str, ...] = ("uniform", "positive", "negative")
PROGRAM_DOMAIN_FAMILY = "program-with-domain"
"""The family of the claims about a random (Π, D): they share their samples."""


def shape_for(seed: int, max_rules: int) -> ProgramShape:
    """The shape of a sample: the three biases in turn, at most ``max_rules`` rules."""
    shape = SHAPES[SHAPE_NAMES[seed % len(SHAPE_NAMES)]]
    return shape.with_(max_rules=max_rules, min_rules=min(shape.min_rules, max_rules))


def sample_program_with_domain(seed: int, max_rules: int) -> ProgramWithDomain:
    """A random (Π, D) for a seed."""
    return build_program_with_domain(RandomChooser.from_seed(seed), shape_for(seed, max_rules))


@dataclass(frozen=True)
class Case:
    """A (Π, D) with both ground programs and the checker's verdicts, computed lazily."""

    text: str
    domain: frozenset[Symbol]

    @staticmethod
    def of(sample: ProgramWithDomain) -> Case:
        """The case of a sample; the last few are memoised, so that the claims of a family
        evaluated one after the other on the same sample ground it once."""
        return _case(sample.spec.text(), sample.domain)

    @staticmethod
    def parsed(text: str, program: Program, domain: frozenset[Symbol]) -> Case:
        """The case of ``text`` when it is already parsed as ``program`` (not parsed again)."""
        case = Case(text, domain)
        case.__dict__["program"] = program  # seeds the cached property below
        return case

    @cached_property
    def program(self) -> Program:
        # The default name: clingo's own "<string>" needs no renaming of locations (faster).
        return parse_program(self.text)

    @cached_property
    def instance(self) -> ReductionInstance:
        # Built directly (not with prepare_instance, which refuses D = ∅: here an
        # empty D is a legitimate input, HU(Π) itself when Π has no constants).
        universe = herbrand_universe(self.program)
        full = ground(self.program, None, "exact")
        # D = HU(Π) (often so for a planning problem's D*): Π|_D is Π|_HU(Π), ground once.
        same = self.domain == universe
        reduced = full if same else ground(self.program, self.domain, "exact")
        return ReductionInstance(self.program, self.domain, universe, "exact", full, reduced)

    def whole(self) -> Case:
        """The case D = HU(Π), sharing this case's ground program Π|_HU(Π)."""
        instance = self.instance
        case = Case.parsed(self.text, self.program, instance.universe)
        whole = ReductionInstance(
            instance.program,
            instance.universe,
            instance.universe,
            "exact",
            instance.full,
            instance.full,
        )
        case.__dict__["instance"] = whole
        return case

    @property
    def full(self) -> GroundProgram:
        return self.instance.full

    @property
    def reduced(self) -> GroundProgram:
        return self.instance.reduced

    @cached_property
    def _verdicts(self) -> dict[Property, Verdict]:
        return {}

    def holds(self, prop: Property) -> bool:
        """The checker's verdict (never unknown: no budget is set)."""
        if prop not in self._verdicts:
            result = decide_property(self.instance, prop, Budget())
            if result.verdict == Verdict.UNKNOWN:
                raise RuntimeError(f"the checker left {prop} undecided without a budget")
            self._verdicts[prop] = result.verdict
        return self._verdicts[prop] == Verdict.HOLDS

    def counterexample(self, **details: str) -> Counterexample:
        return Counterexample(
            program=self.text,
            details={"domain": atoms_text(self.domain), **details},
            size=program_size(self.text) * 10 + len(self.domain),
        )


@lru_cache(maxsize=4)
def _case(text: str, domain: frozenset[Symbol]) -> Case:
    return Case(text, domain)


def domain_text(domain: frozenset[Symbol]) -> str:
    return atoms_text(domain)
