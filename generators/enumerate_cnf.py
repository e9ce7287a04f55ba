"""Every CNF formula of a small scope, up to isomorphism, for the coNP-hardness reduction.

The sampler (:func:`~reduction_lab.generators.sat_reduction.build_formula`) draws a
formula over variables 1..v whose clauses have ``min(3, v)`` distinct variables, each
with a polarity, literals sorted by variable. A :class:`CnfScope` bounds v and the
number of clauses; :func:`formula_numbers` yields every such formula once per
isomorphism class, by increasing number of clauses, then variables (the order of the
claim's :attr:`~reduction_lab.theory.base.Counterexample.size`), then the canonical
clause tuple.

**Isomorphism.** Clause order does not matter (a formula is a set of clauses, and the
reduction's Π a set of rules: a repeated clause repeats a rule, which changes no answer
set, so clause sets are enumerated), nor does literal order within a clause (sorted).
The group G acting on the formulas of v variables is that of the signed permutations
of the variables (|G| = 2^v · v!): a renaming π of the variables and a set of variables
whose polarity is flipped. The claim ``conp-reduction`` is invariant under G: renaming
variable i to π(i) renames the atoms ``x_i``, ``nx_i`` of Π, and flipping variable i
maps Π to the program Π′ of the flipped formula up to swapping the atoms ``x_i`` and
``nx_i``: the two rules ``x_i :- not nx_i. nx_i :- not x_i.`` are swapped with each
other, and a constraint's ``not x_i`` becomes ``not nx_i`` where Π′ has ``x_i``. A
constraint only removes candidate answer sets, and every candidate satisfies those two
rules, so exactly one of ``x_i``, ``nx_i`` is in it and the two constraints remove the
same ones. The atoms are propositional (no constant of HU(Π) = {o1, o2} occurs in
them), so Π|_{o1} and Π|_HU(Π) are changed in the same way: their answer sets
correspond one to one under the swap, which preserves ⊆, hence the admissibility and
safety of {o1} (both defined by answer sets and their inclusion, the paper's
Definitions 1 and 2), and the flipped formula is satisfiable iff the formula is. So the
check's verdict is constant on each orbit (``tests/test_enumeration.py`` also checks the
satisfiability and the two properties on every member of every orbit of ``cnf-small``).

**Canonical form.** The least image ``min_{g ∈ G} sorted(g(F))`` (clauses as sorted
literal tuples); classes of k clauses are grown from those of k - 1 by adding one
clause and keeping the canonical forms (every k-set has a (k-1)-subset, and the
canonical form of a set does not depend on the representative it was grown from).

>>> scope = CNF_SCOPES["cnf-tiny"]
>>> print(scope.describe())
cnf-tiny: formulas over ≤ 2 variables, ≤ 4 clauses of min(3, v) literals
>>> [f.clauses for f in enumerate_formulas(scope)][:4]
[(), (), ((-1,),), ((-1, -2),)]
>>> count_formulas(scope), count_formulas(scope, reduce=False)
(9, 20)
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, fields, replace
from functools import cache
from itertools import combinations, permutations, product

from reduction_lab.generators.sat_reduction import Formula

Clause = tuple[int, ...]
Clauses = tuple[Clause, ...]
Signed = tuple[tuple[int, ...], tuple[int, ...]]
"""A signed permutation: the image of each variable 1..v (index i - 1) and its sign."""


@dataclass(frozen=True)
class CnfScope:
    """Inclusive bounds on a formula: ``variables`` and ``clauses``."""

    name: str
    variables: int
    clauses: int

    def __post_init__(self) -> None:
        if self.variables < 1 or self.clauses < 0:
            raise ValueError("a CNF scope needs ≥ 1 variable and ≥ 0 clauses")
        if self.variables > 4:
            raise ValueError("scope too wide: at most 4 variables")

    @property
    def max_total(self) -> int:
        """The bound on the first component of the size order (clauses)."""
        return self.clauses

    def with_(self, **changes: object) -> CnfScope:
        """A copy with some bounds changed (its name records the change)."""
        suffix = ",".join(f"{key}={value}" for key, value in changes.items())
        named = {"name": f"{self.name},{suffix}"} if "name" not in changes else {}
        return replace(self, **named, **changes)  # type: ignore[arg-type]

    def describe(self) -> str:
        return (
            f"{self.name}: formulas over ≤ {self.variables} variables, ≤ {self.clauses} "
            "clauses of min(3, v) literals"
        )


CNF_SCOPES: dict[str, CnfScope] = {
    "cnf-tiny": CnfScope("cnf-tiny", 2, 4),
    "cnf-small": CnfScope("cnf-small", 3, 8),
    "cnf-medium": CnfScope("cnf-medium", 4, 4),
}
"""The named CNF scopes, smallest first. ``cnf-tiny`` and ``cnf-small`` hold every
formula over their variables (2 of width 2 have 4 possible clauses, 3 of width 3 have 8),
so each holds unsatisfiable ones (all the clauses of v variables)."""


def all_clauses(variables: int) -> tuple[Clause, ...]:
    """The clauses of ``min(3, variables)`` distinct variables with polarities, sorted."""
    width = min(3, variables)
    found = []
    for chosen in combinations(range(1, variables + 1), width):
        for signs in product((1, -1), repeat=width):
            found.append(tuple(s * v for s, v in zip(signs, chosen, strict=True)))
    return tuple(sorted(found))


@cache
def signed_permutations(variables: int) -> tuple[Signed, ...]:
    """G: every renaming of 1..v with every choice of flipped polarities."""
    return tuple(
        (perm, signs)
        for perm in permutations(range(1, variables + 1))
        for signs in product((1, -1), repeat=variables)
    )


def image(g: Signed, clauses: Clauses) -> Clauses:
    """``g(F)``, clauses and their literals sorted as the sampler writes them."""
    perm, signs = g

    def literal(lit: int) -> int:
        mapped = signs[abs(lit) - 1] * perm[abs(lit) - 1]
        return mapped if lit > 0 else -mapped

    mapped = (tuple(sorted((literal(lit) for lit in clause), key=abs)) for clause in clauses)
    return tuple(sorted(mapped))


def canonical(variables: int, clauses: Clauses) -> Clauses:
    """The least member of the orbit of a clause set under G."""
    return min(image(g, clauses) for g in signed_permutations(variables))


def _plain(variables: int, count: int) -> Iterator[Clauses]:
    yield from combinations(all_clauses(variables), count)


def _classes(variables: int, count: int) -> list[Clauses]:
    """The canonical clause sets of ``count`` clauses, sorted (grown one clause at a time)."""
    layer: set[Clauses] = {()}
    pool = all_clauses(variables)
    for _ in range(count):
        layer = {
            canonical(variables, tuple(sorted((*clauses, extra))))
            for clauses in layer
            for extra in pool
            if extra not in clauses
        }
    return sorted(layer)


def formula_numbers(scope: CnfScope, reduce: bool = True) -> Iterator[Formula]:
    """The formulas of a scope in the module's order (``reduce=False``: every clause
    set, isomorphic ones included)."""
    for count in range(scope.clauses + 1):
        for variables in range(1, scope.variables + 1):
            if count > len(all_clauses(variables)):
                continue
            sets = _classes(variables, count) if reduce else _plain(variables, count)
            for clauses in sets:
                yield Formula(variables, clauses)


enumerate_formulas = formula_numbers


def count_formulas(scope: CnfScope, reduce: bool = True) -> int:
    return sum(1 for _ in formula_numbers(scope, reduce))


def formula_size(formula: Formula) -> tuple[int, int]:
    """The order's key: (clauses, variables)."""
    return (len(formula.clauses), formula.variables)


def parse_cnf_scope(head: str, overrides: list[str]) -> CnfScope:
    """A named CNF scope with ``field=value`` overrides (``cnf-small,clauses=3``)."""
    base = CNF_SCOPES[head]
    names = {f.name for f in fields(CnfScope)} - {"name"}
    changes: dict[str, object] = {}
    for item in overrides:
        key, _, value = item.partition("=")
        if key not in names:
            raise ValueError(f"unknown CNF scope bound {key!r} (one of {', '.join(sorted(names))})")
        changes[key] = int(value)
    return base.with_(**changes) if changes else base


__all__ = [
    "CNF_SCOPES",
    "CnfScope",
    "all_clauses",
    "canonical",
    "count_formulas",
    "enumerate_formulas",
    "formula_numbers",
    "formula_size",
    "image",
    "parse_cnf_scope",
    "signed_permutations",
]
