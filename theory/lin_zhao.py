"""Theorem 1 (Lin and Zhao), checked three ways against the answer-set oracles.

    Theorem 1. Given an ASP ground program Π and an interpretation I. If I is a
    model of Π, then I is an answer set of Π if and only if I satisfies
    LF(L, Π) for all loops L of Π.

For a random program Π we take Π|_HU(Π) and every interpretation I over its
atoms (all 2^n of them for n ≤ :data:`EXHAUSTIVE_ATOMS`, else a seeded sample
plus the answer sets). The loop formulas are evaluated here, directly from the
definition (every loop enumerated, R⁻ computed from the rules), and compared
with (1) the Gelfond-Lifschitz definition (``reduct`` oracle), and the set of
models that satisfy every loop formula with the answer sets found by (2) clingo
and (3) the SAT oracle (completion plus lazily added loop formulas).
"""

from __future__ import annotations

import random
from itertools import combinations

from clingo import Symbol

from reduction_lab.dependency_graph import dependency_graph
from reduction_lab.generators.choices import RandomChooser
from reduction_lab.generators.programs import ProgramSpec, build_program
from reduction_lab.ground_program import GroundProgram, GroundRule
from reduction_lab.grounding import ground
from reduction_lab.loops import enumerate_loops
from reduction_lab.semantics import Oracle, answer_sets
from reduction_lab.semantics.reduct import is_answer_set, is_model
from reduction_lab.theory.base import Claim, Counterexample, atoms_text, program_size
from reduction_lab.theory.common import PROGRAM_SIZES, shape_for

STATEMENT = (
    "Given an ASP ground program Π and an interpretation I. If I is a model of Π, then I is "
    "an answer set of Π if and only if I satisfies LF(L, Π) for all loops L of Π."
)
EXHAUSTIVE_ATOMS = 10
SAMPLED_INTERPRETATIONS = 256
LOOP_LIMIT = 5_000


def body_holds(rule: GroundRule, interpretation: frozenset[Symbol]) -> bool:
    return set(rule.positive) <= interpretation and interpretation.isdisjoint(rule.negative)


def loop_formula_holds(
    loop: frozenset[Symbol], program: GroundProgram, interpretation: frozenset[Symbol]
) -> bool:
    """LF(L, Π) in I, from the definition: L ⊄ I, or some r ∈ R⁻(L, Π) has a true body."""
    if not loop <= interpretation:
        return True
    return any(
        loop.intersection(rule.head)
        and loop.isdisjoint(rule.positive)
        and body_holds(rule, interpretation)
        for rule in program.rules
    )


def interpretations(program: GroundProgram, seed: int) -> list[frozenset[Symbol]]:
    atoms = list(program.atoms)
    if len(atoms) <= EXHAUSTIVE_ATOMS:
        return [frozenset(c) for k in range(len(atoms) + 1) for c in combinations(atoms, k)]
    rng = random.Random(seed)
    sampled = {
        frozenset(a for a in atoms if rng.random() < 0.5) for _ in range(SAMPLED_INTERPRETATIONS)
    }
    sampled |= set(answer_sets(program, Oracle.CLINGO))
    return sorted(sampled, key=sorted)


def check(spec: ProgramSpec) -> Counterexample | None:
    program = ground(spec.program())
    loops = list(enumerate_loops(dependency_graph(program), limit=LOOP_LIMIT + 1))
    if len(loops) > LOOP_LIMIT:
        return None  # too many loops to enumerate: not a sample this claim can decide
    text = spec.text()

    def fail(reason: str, interpretation: frozenset[Symbol] | None = None) -> Counterexample:
        details = {"disagreement": reason}
        if interpretation is not None:
            details["interpretation"] = atoms_text(interpretation)
        return Counterexample(text, details, program_size(text))

    exhaustive = len(program.atoms) <= EXHAUSTIVE_ATOMS
    lf_models: set[frozenset[Symbol]] = set()
    for interpretation in interpretations(program, len(text)):
        if not is_model(program, interpretation):
            continue
        by_loops = all(loop_formula_holds(loop, program, interpretation) for loop in loops)
        if by_loops != is_answer_set(program, interpretation):
            return fail("loop formulas vs the Gelfond-Lifschitz definition", interpretation)
        if by_loops:
            lf_models.add(interpretation)
    for oracle in Oracle:
        if oracle is Oracle.REDUCT and len(program.head_atoms) > 20:
            continue
        found = set(answer_sets(program, oracle))
        if exhaustive and found != lf_models:
            extra = sorted(found ^ lf_models, key=sorted)[0]
            return fail(f"models satisfying every LF vs the {oracle} oracle", extra)
        if not exhaustive and not lf_models <= found:
            return fail(f"a model satisfying every LF that the {oracle} oracle misses")
    return None


def sample(seed: int, max_rules: int) -> ProgramSpec:
    return build_program(RandomChooser.from_seed(seed), shape_for(seed, max_rules))


CLAIM = Claim(
    name="lin-zhao",
    title="Theorem 1 (Lin and Zhao): answer sets are the models satisfying every loop formula",
    statement=STATEMENT,
    sample=sample,
    check=check,
    sizes=PROGRAM_SIZES,
)
