"""Shared plumbing for the claims about (Π, D): sample, ground once, decide with the checker.

The samples are a mixture: sample ``k`` of a run has the shape
``SHAPE_NAMES[seed % 6]``, the three structural shapes of the generator (uniform,
positive loops, negative cycles) and the three directed ones
(:mod:`reduction_lab.generators.motifs`: a ``not`` on an atom only an instance outside
D derives, in a rule, through a loop, in a cycle). The structural ones keep the
older distribution in the stream: a sample seed ≡ 0, 1, 2 (mod 6) gives the program
and D it gave when the round robin had only those three (≡ 0, 1, 2 mod 3 then).
The directed ones make the counterexamples of the false claims common (about 6 in 100
samples instead of 1.4 in 1 000, ``bench/theory_hit_rates.py``), so that 200 samples
find them at every seed.

>>> shape_for(6, 4).bias, shape_for(9, 4).bias
('uniform', 'support-gap')
>>> sample_program_with_domain(9, 4) == sample_program_with_domain(9, 4)
True
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property, lru_cache

from clingo import Symbol

from reduction_lab.generators.choices import RandomChooser
from reduction_lab.generators.domains import ProgramWithDomain, build_program_with_domain
from reduction_lab.generators.programs import SHAPES, ProgramShape
from reduction_lab.ground_program import GroundingMode, GroundProgram
from reduction_lab.grounding import ground
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.reductions import Budget, Property, Verdict
from reduction_lab.reductions.check import decide_property
from reduction_lab.reductions.instance import ReductionInstance
from reduction_lab.syntax import Program, parse_program
from reduction_lab.theory.base import Counterexample, atoms_text, program_size

SHAPE_NAMES: tuple[str, ...] = tuple(SHAPES)
"""The round robin of a run's samples: the registered shapes, structural then directed."""
STRUCTURAL_SHAPE_NAMES: tuple[str, ...] = SHAPE_NAMES[:3]
"""The round robin before the directed shapes (``--shapes structural`` of the bench)."""
PROGRAM_SIZES = (
    "random programs (three structural and three directed shapes in turn), ≤ K rules, ≤ 3 constants"
)
"""How big the sampled programs are (for a claim's report)."""
PROGRAM_DOMAIN_SIZES = PROGRAM_SIZES + (
    ", random non-empty D (a strict subset missing a fact's constant for a directed shape)"
)
PROGRAM_DOMAIN_FAMILY = "program-with-domain"
"""The family of the claims about a random (Π, D): they share their samples."""


def shape_for(seed: int, max_rules: int, names: tuple[str, ...] = SHAPE_NAMES) -> ProgramShape:
    """The shape of a sample: the shapes ``names`` in turn, at most ``max_rules`` rules."""
    shape = SHAPES[names[seed % len(names)]]
    return shape.with_(max_rules=max_rules, min_rules=min(shape.min_rules, max_rules))


def sample_program_with_domain(
    seed: int, max_rules: int, names: tuple[str, ...] = SHAPE_NAMES
) -> ProgramWithDomain:
    """A random (Π, D) for a seed (``names``: the round robin of shapes; the default
    mixes the structural and the directed shapes)."""
    shape = shape_for(seed, max_rules, names)
    return build_program_with_domain(RandomChooser.from_seed(seed), shape)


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
        full = ground(self.program, None, GroundingMode.EXACT)
        # D = HU(Π) (often so for a planning problem's D*): Π|_D is Π|_HU(Π), ground once.
        same = self.domain == universe
        reduced = full if same else ground(self.program, self.domain, GroundingMode.EXACT)
        return ReductionInstance(
            self.program, self.domain, universe, GroundingMode.EXACT, full, reduced
        )

    def whole(self) -> Case:
        """The case D = HU(Π), sharing this case's ground program Π|_HU(Π)."""
        instance = self.instance
        case = Case.parsed(self.text, self.program, instance.universe)
        whole = ReductionInstance(
            instance.program,
            instance.universe,
            instance.universe,
            GroundingMode.EXACT,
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
