"""Answer sets by the definition (Gelfond and Lifschitz 1988).

The reduct Π^I deletes every rule with ``not A`` in its body for some A ∈ I and
then every ``not A`` from the remaining rules; I is an answer set iff I is the
least model of Π^I (Section "Answer Set Programming with Variables"). For a
choice rule ``l {H} u :- B`` whose negative body is not blocked, the reduct
holds ``h :- B⁺`` for each h ∈ H ∩ I, and its bounds act as a constraint that I
must satisfy (the standard reading of choice rules, as in clingo).

>>> from reduction_lab.syntax import parse_program
>>> from reduction_lab.grounding import ground
>>> program = ground(parse_program("a :- not b. b :- not a. p :- q. q :- p."))
>>> sorted(sorted(map(str, s)) for s in answer_sets_by_definition(program))
[['a'], ['b']]
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Iterator
from itertools import combinations

from clingo import Symbol

from reduction_lab.errors import ReductionLabError
from reduction_lab.ground_program import GroundProgram, GroundRule

DEFAULT_MAX_CANDIDATE_ATOMS = 20
"""The definition oracle enumerates 2^n candidates; it refuses larger n."""


def satisfies(interpretation: Collection[Symbol], rule: GroundRule) -> bool:
    """Whether I satisfies a ground rule (choice bounds included)."""
    if not all(a in interpretation for a in rule.positive):
        return True
    if any(a in interpretation for a in rule.negative):
        return True
    if rule.choice:
        count = sum(1 for a in rule.head if a in interpretation)
        return (rule.lower is None or count >= rule.lower) and (
            rule.upper is None or count <= rule.upper
        )
    return bool(rule.head) and rule.head[0] in interpretation


def is_model(program: GroundProgram, interpretation: Collection[Symbol]) -> bool:
    """Whether I satisfies every rule of the program."""
    interpretation = frozenset(interpretation)
    return all(satisfies(interpretation, rule) for rule in program.rules)


def reduct(
    program: GroundProgram, interpretation: Collection[Symbol]
) -> list[tuple[Symbol, tuple[Symbol, ...]]]:
    """Π^I as definite rules ``(head, positive body)`` (constraints are left out)."""
    interpretation = frozenset(interpretation)
    definite: list[tuple[Symbol, tuple[Symbol, ...]]] = []
    for rule in program.rules:
        if any(a in interpretation for a in rule.negative):
            continue
        heads = [a for a in rule.head if a in interpretation] if rule.choice else list(rule.head)
        definite.extend((head, rule.positive) for head in heads)
    return definite


def least_model(rules: list[tuple[Symbol, tuple[Symbol, ...]]]) -> frozenset[Symbol]:
    """The least model of a definite program, by counting unsatisfied body atoms."""
    waiting: dict[Symbol, list[int]] = {}
    missing = []
    derived: set[Symbol] = set()
    queue: list[Symbol] = []
    for index, (head, body) in enumerate(rules):
        body_atoms = set(body)
        missing.append(len(body_atoms))
        for atom in body_atoms:
            waiting.setdefault(atom, []).append(index)
        if not body_atoms and head not in derived:
            derived.add(head)
            queue.append(head)
    while queue:
        atom = queue.pop()
        for index in waiting.get(atom, ()):
            missing[index] -= 1
            if missing[index] == 0:
                head = rules[index][0]
                if head not in derived:
                    derived.add(head)
                    queue.append(head)
    return frozenset(derived)


class IndexedProgram:
    """A ground program with numbered atoms, for many reducts and least models of it.

    :meth:`founded` computes LM(Π^I ∪ {a. | a ∈ base}), the same set as
    ``least_model(reduct(program, I) + [(a, ()) for a in base])``, over integers
    (the rules are numbered once; a call hashes only the atoms of I and base).
    """

    def __init__(self, program: GroundProgram) -> None:
        self.atoms: tuple[Symbol, ...] = tuple(program.atoms)
        self.index: dict[Symbol, int] = {atom: k for k, atom in enumerate(self.atoms)}
        index = self.index
        rules: list[tuple[tuple[int, ...], int, bool]] = []
        watchers: list[list[int]] = [[] for _ in self.atoms]
        blockers: list[list[int]] = [[] for _ in self.atoms]
        for rule in program.rules:
            if not rule.head:
                continue  # a constraint has no definite rule in the reduct
            positive = rule.positive  # sorted and free of duplicates (GroundRule)
            number = len(rules)
            for atom in positive:
                watchers[index[atom]].append(number)
            for atom in rule.negative:
                blockers[index[atom]].append(number)
            rules.append((tuple(index[a] for a in rule.head), len(positive), rule.choice))
        self._rules = rules
        self._watchers = [tuple(w) for w in watchers]
        self._blockers = [tuple(b) for b in blockers]
        """The rules with the atom in their negative body (deleted from Π^I when it is in I)."""
        self._unconditional = tuple(k for k, (_h, count, _c) in enumerate(rules) if count == 0)

    def founded(
        self, interpretation: Collection[Symbol], base: Iterable[Symbol] = ()
    ) -> frozenset[Symbol]:
        """LM(Π^I ∪ base): the atoms derivable from ``base`` by the reduct Π^I."""
        index = self.index
        inside = {index[a] for a in interpretation if a in index}
        deleted: set[int] = set()
        for atom in inside:
            deleted.update(self._blockers[atom])
        derived: set[int] = set()
        outside: set[Symbol] = set()
        queue: list[int] = []
        for symbol in base:
            k = index.get(symbol)
            if k is None:
                outside.add(symbol)
            elif k not in derived:
                derived.add(k)
                queue.append(k)
        rules = self._rules

        def fire(number: int) -> None:
            head, _count, choice = rules[number]
            for atom in head:
                if atom not in derived and (not choice or atom in inside):
                    derived.add(atom)
                    queue.append(atom)

        for number in self._unconditional:
            if number not in deleted:
                fire(number)
        missing = [count for _h, count, _c in rules]
        watchers = self._watchers
        while queue:
            atom = queue.pop()
            for number in watchers[atom]:
                missing[number] -= 1
                if missing[number] == 0 and number not in deleted:
                    fire(number)
        atoms = self.atoms
        return frozenset(atoms[k] for k in derived) | outside


def is_answer_set(program: GroundProgram, interpretation: Collection[Symbol]) -> bool:
    """Whether I is an answer set: a model of Π equal to the least model of Π^I."""
    interpretation = frozenset(interpretation)
    if not is_model(program, interpretation):
        return False
    return least_model(reduct(program, interpretation)) == interpretation


def answer_sets_by_definition(
    program: GroundProgram, max_atoms: int = DEFAULT_MAX_CANDIDATE_ATOMS
) -> Iterator[frozenset[Symbol]]:
    """Every answer set, by testing each subset of the head atoms (tiny programs only)."""
    candidates = sorted(program.head_atoms)
    if len(candidates) > max_atoms:
        raise ReductionLabError(
            f"--oracle reduct enumerates 2^{len(candidates)} candidates; it is meant for programs "
            f"with at most {max_atoms} head atoms (use --oracle clingo or sat)"
        )
    for size in range(len(candidates) + 1):
        for chosen in combinations(candidates, size):
            if is_answer_set(program, chosen):
                yield frozenset(chosen)
