"""Seeded generators of inputs for the executable theory.

Each generator is both a hypothesis strategy (for the property tests) and a
plain function of a seed (for ``reduction-lab verify`` and the benchmarks); the
two share one construction (:mod:`reduction_lab.generators.choices`), so a
seeded sample and a hypothesis example are drawn from the same family.
"""

from reduction_lab.generators.programs import (
    BIASES,
    NEGATIVE_CYCLES,
    POSITIVE_LOOPS,
    SHAPES,
    SMALL,
    ProgramShape,
    ProgramSpec,
    program_specs,
    program_texts,
    programs,
    random_program,
    random_program_text,
    random_spec,
)

__all__ = [
    "BIASES",
    "NEGATIVE_CYCLES",
    "POSITIVE_LOOPS",
    "SHAPES",
    "SMALL",
    "ProgramShape",
    "ProgramSpec",
    "program_specs",
    "program_texts",
    "programs",
    "random_program",
    "random_program_text",
    "random_spec",
]
