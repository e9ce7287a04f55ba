"""Every program of a scope, and every (Π, D) with D ⊆ HU(Π), each up to isomorphism once.

The small-scope hypothesis (Alloy, SmallCheck): a false claim about programs
usually has a small counterexample, so deciding it on *every* small input is
evidence of a different kind than random samples. A program of a
:class:`~reduction_lab.generators.scopes.Scope` is a set of items of its
:class:`~reduction_lab.generators.isomorphism.Alphabet` (facts and rules in
normal form under variable renaming and body reordering), i.e. a sorted tuple of
item numbers. The renamings G (predicates within their kind and arity, constants
unless an order comparison can occur) act on those tuples, and two programs are
isomorphic iff one is the image of the other under some g ∈ G (rule order does
not matter, as a program is a set).

**Canonical form.** A program P is yielded iff it is the lexicographically least
member of its orbit: ``sorted(g(P)) ≥ P`` for every g ∈ G. Every orbit has exactly
one least member, so the programs yielded are pairwise non-isomorphic and every
program of the scope is isomorphic to one of them. For pairs, D ranges over the
non-empty subsets of HU(Π) (the empty set when HU(Π) = ∅, as the random sampler
draws them), one per orbit of Aut(Π) = {g ∈ G | g(Π) = Π} acting on constants
(least sorted tuple again): (Π, D) ≅ (Π′, D′) iff some g maps Π to Π′ and D to D′.

**Order.** Programs come by increasing number of rules (facts included), then
number of atoms (heads and body literals), then item numbers; pairs by the same,
then |D|. So the first counterexample an exhaustive run meets is a smallest one of
the scope.

>>> from reduction_lab.generators.scopes import SCOPES
>>> scope = SCOPES["tiny"]
>>> [str(p.rules[0]) for p in enumerate_programs(scope) if len(p.rules) == 1][:3]
['e(a).', ':- not e(a).', ':- not p.']
>>> count_programs(scope) < count_programs(scope, reduce=False)
True
>>> next(iter(enumerate_pairs(scope)))  # the empty program, D = HU(Π) = ∅
ProgramWithDomain<ProgramSpec<> D={}>
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from itertools import combinations
from math import comb

from clingo import Function, Symbol

from reduction_lab.generators.domains import ProgramWithDomain
from reduction_lab.generators.isomorphism import CONSTANTS, Alphabet
from reduction_lab.generators.scopes import Scope
from reduction_lab.generators.specs import ProgramSpec

Program = tuple[int, ...]
"""A program as the sorted tuple of its item numbers."""


def _image(action: tuple[int, ...], program: Program) -> Program:
    return tuple(sorted(action[i] for i in program))


def is_canonical(alphabet: Alphabet, program: Program) -> bool:
    """Whether ``program`` is the least member of its orbit (the one that is yielded)."""
    return all(_image(action, program) >= program for action in alphabet.actions[1:])


def canonical_form(alphabet: Alphabet, program: Program) -> Program:
    """The least member of the orbit of ``program``: equal for isomorphic programs only."""
    return min(_image(action, program) for action in alphabet.actions)


def automorphisms(alphabet: Alphabet, program: Program) -> list[int]:
    """The renamings (by number) that map ``program`` onto itself."""
    return [g for g, action in enumerate(alphabet.actions) if _image(action, program) == program]


def _raw(alphabet: Alphabet, rules: int) -> Iterator[Program]:
    """Every program with exactly ``rules`` items (facts and rules), by fact count."""
    scope = alphabet.scope
    facts = range(alphabet.facts)
    others = range(alphabet.facts, len(alphabet.items))
    for f in range(max(0, rules - scope.rules), min(scope.facts, rules) + 1):
        for fact_part in combinations(facts, f):
            for rule_part in combinations(others, rules - f):
                yield fact_part + rule_part


def program_numbers(scope: Scope, reduce: bool = True) -> Iterator[Program]:
    """The programs of a scope as item tuples, in the module's order (``reduce=False``:
    every program, isomorphic ones included)."""
    alphabet = Alphabet.of(scope)
    for rules in range(scope.max_total + 1):
        bucket = [p for p in _raw(alphabet, rules) if not reduce or is_canonical(alphabet, p)]
        bucket.sort(key=lambda p: (sum(alphabet.atoms(i) for i in p), p))
        yield from bucket


def spec_of(alphabet: Alphabet, program: Program) -> ProgramSpec:
    """The program as a :class:`~reduction_lab.generators.specs.ProgramSpec`."""
    return ProgramSpec(tuple(alphabet.rule(i) for i in program))


def enumerate_programs(scope: Scope, reduce: bool = True) -> Iterator[ProgramSpec]:
    """Every program of the scope, one per isomorphism class (``reduce=False``: all)."""
    alphabet = Alphabet.of(scope)
    for program in program_numbers(scope, reduce):
        yield spec_of(alphabet, program)


def universe(alphabet: Alphabet, program: Program) -> frozenset[int]:
    """HU(Π) as constant numbers: every constant of an atom or a comparison."""
    return frozenset().union(*(alphabet.constants(i) for i in program))


def domains(alphabet: Alphabet, program: Program, reduce: bool = True) -> list[tuple[int, ...]]:
    """The D ⊆ HU(Π) of a program, smallest first: non-empty (∅ when HU(Π) = ∅), one
    per orbit of the program's automorphisms (``reduce=False``: all of them)."""
    constants = sorted(universe(alphabet, program))
    if not constants:
        return [()]
    subsets = [d for k in range(1, len(constants) + 1) for d in combinations(constants, k)]
    if not reduce:
        return subsets
    moves = [alphabet.constant_actions[g] for g in automorphisms(alphabet, program)[1:]]
    return [d for d in subsets if all(tuple(sorted(m[c] for c in d)) >= d for m in moves)]


@dataclass(frozen=True)
class Pair:
    """A (Π, D) of a scope as numbers, with its place in the order."""

    program: Program
    domain: tuple[int, ...]
    rules: int
    atoms: int

    def sample(self, alphabet: Alphabet) -> ProgramWithDomain:
        """The pair as the claims' input type."""
        return ProgramWithDomain(spec_of(alphabet, self.program), domain_symbols(self.domain))


def domain_symbols(domain: tuple[int, ...]) -> frozenset[Symbol]:
    return frozenset(Function(CONSTANTS[c]) for c in domain)


def pair_numbers(scope: Scope, reduce: bool = True) -> Iterator[Pair]:
    """The (Π, D) pairs of a scope in the module's order."""
    alphabet = Alphabet.of(scope)
    bucket: list[Pair] = []
    for program in program_numbers(scope, reduce):
        size = (len(program), sum(alphabet.atoms(i) for i in program))
        if bucket and (bucket[0].rules, bucket[0].atoms) != size:
            yield from sorted(bucket, key=lambda pair: len(pair.domain))
            bucket = []
        bucket += [Pair(program, d, *size) for d in domains(alphabet, program, reduce)]
    yield from sorted(bucket, key=lambda pair: len(pair.domain))


def enumerate_pairs(scope: Scope, reduce: bool = True) -> Iterator[ProgramWithDomain]:
    """Every (Π, D) of the scope, one per isomorphism class (``reduce=False``: all)."""
    alphabet = Alphabet.of(scope)
    for pair in pair_numbers(scope, reduce):
        yield pair.sample(alphabet)


def count_programs(scope: Scope, reduce: bool = True) -> int:
    return sum(1 for _ in program_numbers(scope, reduce))


def estimate_programs(scope: Scope) -> int:
    """A lower bound on the number of programs of a scope up to isomorphism, without
    enumerating them: the plain count divided by |G| (an orbit has at most |G| members)."""
    alphabet = Alphabet.of(scope)
    others = len(alphabet.items) - alphabet.facts
    plain = sum(
        comb(alphabet.facts, f) * comb(others, n - f)
        for n in range(scope.max_total + 1)
        for f in range(max(0, n - scope.rules), min(scope.facts, n) + 1)
    )
    return -(-plain // len(alphabet.actions))
