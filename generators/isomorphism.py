"""The items of a scope's programs and the renamings that act on them.

A program of a :class:`~reduction_lab.generators.scopes.Scope` is a *set* of items:
facts (ground atoms) and rules. Every item is stored in a normal form that is the
same for all its variants up to renaming its variables and reordering its body:
body literals are sorted, and the variables are renamed by the permutation that
makes the sorted tuple smallest (rules have at most 3 variables, so all
permutations are tried). The :class:`Alphabet` of a scope numbers every item in
normal form; a renaming g of predicates (within one kind and arity) and
constants maps each item to another one, so it is a permutation of the item
numbers, computed once (:attr:`Alphabet.actions`).

Terms are integers: a constant is ``i ≥ 0`` (``a``, ``b``, ...), a variable
``-1, -2, ...`` (``X``, ``Y``, ...). An atom is ``(predicate, arguments)``; a
comparison ``(operator, left, right)``.

>>> from reduction_lab.generators.scopes import SCOPES
>>> alphabet = Alphabet.of(SCOPES["tiny"])
>>> [str(alphabet.rule(i)) for i in range(3)]
['e(a).', 'e(b).', ':- not e(a).']
>>> len(alphabet.actions)  # p ↔ q, a ↔ b
4
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from itertools import combinations, permutations, product

from reduction_lab.generators.scopes import Scope
from reduction_lab.generators.shapes import VARIABLE_NAMES
from reduction_lab.generators.specs import Atom, Comparison, Rule

CONSTANTS = ("a", "b", "c", "i")
NAMES: dict[tuple[str, int], tuple[str, ...]] = {
    ("ext", 0): ("h", "k", "l", "m"),
    ("ext", 1): ("e", "f", "g", "o"),
    ("ext", 2): ("d", "j", "n", "y"),
    ("int", 0): ("p", "q", "r", "s"),
    ("int", 1): ("t", "u", "v", "w"),
    ("int", 2): ("x", "z", "rel", "link"),
}
"""Predicate names by kind and arity (with ``split=False`` every predicate is ``int``)."""
FLIP = {"!=": "!=", "=": "=", "<": ">", "<=": ">=", ">": "<", ">=": "<="}

AtomKey = tuple[int, tuple[int, ...]]
CmpKey = tuple[str, int, int]
Item = tuple[int, AtomKey | None, tuple[AtomKey, ...], tuple[AtomKey, ...], tuple[CmpKey, ...]]
"""``(kind, head, positive, negative, comparisons)``; kind 0 is a fact, 1 a rule, and a
constraint has head ``None``."""


@dataclass(frozen=True)
class Predicate:
    name: str
    arity: int
    block: tuple[str, int]
    """Predicates of one block may be renamed into each other."""


def vocabulary(scope: Scope) -> tuple[Predicate, ...]:
    """The predicates of a scope: extensional ones first, then intensional ones."""
    if not scope.split:
        counts = {("int", a): n for a, n in enumerate(scope.arity_counts())}
    else:
        counts = {("ext", a): n for a, n in enumerate(scope.extensional)}
        counts |= {("int", a): n for a, n in enumerate(scope.intensional)}
    return tuple(
        Predicate(NAMES[block][k], block[1], block)
        for block, n in sorted(counts.items())
        for k in range(n)
    )


def _terms(item: Item) -> set[int]:
    _, head, pos, neg, cmps = item
    atoms = [*pos, *neg, *([head] if head is not None else [])]
    return {t for _, args in atoms for t in args} | {t for c in cmps for t in c[1:]}


def _variables(item: Item) -> list[int]:
    return sorted((t for t in _terms(item) if t < 0), reverse=True)


def _comparison(op: str, left: int, right: int) -> CmpKey:
    """A comparison with a variable on the left (``a != X`` is ``X != a``); between two
    variables, the smaller of the two readings."""
    if left >= 0:
        op, left, right = FLIP[op], right, left
    if right < 0:
        return min((op, left, right), (FLIP[op], right, left))
    return (op, left, right)


def _rename(item: Item, preds: dict[int, int], consts: dict[int, int]) -> Item:
    """The item with its predicates, constants and variables renamed, body re-sorted."""

    def term(t: int) -> int:
        return consts.get(t, t)

    def atom(a: AtomKey) -> AtomKey:
        return (preds.get(a[0], a[0]), tuple(term(t) for t in a[1]))

    kind, head, pos, neg, cmps = item
    return (
        kind,
        None if head is None else atom(head),
        tuple(sorted({atom(a) for a in pos})),
        tuple(sorted({atom(a) for a in neg})),
        tuple(sorted({_comparison(op, term(left), term(right)) for op, left, right in cmps})),
    )


def normal_form(item: Item) -> Item:
    """The item's normal form under renaming its variables (and reordering its body)."""
    names = _variables(item)
    targets = [-1 - k for k in range(len(names))]
    return min(
        _rename(item, {}, dict(zip(names, perm, strict=True))) for perm in permutations(targets)
    )


def _safe(item: Item) -> bool:
    bound = {t for _, args in item[2] for t in args if t < 0}
    return set(_variables(item)) <= bound


@dataclass(frozen=True)
class Alphabet:
    """Every item of a scope in normal form, facts first (their order is the enumeration's),
    and the renamings of the scope as permutations of the item numbers."""

    scope: Scope
    predicates: tuple[Predicate, ...]
    items: tuple[Item, ...]
    facts: int
    """Items ``0..facts-1`` are facts, the others rules."""
    actions: tuple[tuple[int, ...], ...]
    """One permutation of the item numbers per renaming; the identity is first."""
    constant_actions: tuple[tuple[int, ...], ...]
    """The renaming of the constants of each action (``constant_actions[g][c]``)."""

    @staticmethod
    def of(scope: Scope) -> Alphabet:
        return _alphabet(scope)

    def rule(self, index: int) -> Rule:
        """Item ``index`` as a :class:`~reduction_lab.generators.specs.Rule`."""
        _, head, pos, neg, cmps = self.items[index]

        def term(t: int) -> str:
            return CONSTANTS[t] if t >= 0 else VARIABLE_NAMES[-1 - t]

        def atom(a: AtomKey) -> Atom:
            return Atom(self.predicates[a[0]].name, tuple(term(t) for t in a[1]))

        return Rule(
            None if head is None else atom(head),
            tuple(atom(a) for a in pos),
            tuple(atom(a) for a in neg),
            tuple(Comparison(term(left), op, term(right)) for op, left, right in cmps),
        )

    def atoms(self, index: int) -> int:
        """The atoms and literals of an item: its head (if any) and its body literals."""
        _, head, pos, neg, cmps = self.items[index]
        return (head is not None) + len(pos) + len(neg) + len(cmps)

    def constants(self, index: int) -> frozenset[int]:
        """The constants an item mentions (its contribution to HU(Π))."""
        return frozenset(t for t in _terms(self.items[index]) if t >= 0)


def _atoms(preds: tuple[Predicate, ...], which: list[int], terms: list[int]) -> list[AtomKey]:
    return [(p, args) for p in which for args in product(terms, repeat=preds[p].arity)]


@cache
def _alphabet(scope: Scope) -> Alphabet:
    preds = vocabulary(scope)
    constants = list(range(scope.constants))
    variables = [-1 - k for k in range(scope.variables)]
    terms = constants + variables
    everything = list(range(len(preds)))
    extensional = [p for p in everything if preds[p].block[0] == "ext" or not scope.split]
    intensional = [p for p in everything if preds[p].block[0] == "int"]
    facts = sorted({(0, a, (), (), ()) for a in _atoms(preds, extensional, constants)})
    literals: list[tuple[int, object]] = [(0, a) for a in _atoms(preds, everything, terms)]
    if scope.negation:
        literals += [(1, a) for a in _atoms(preds, everything, terms)]
    literals += [
        (2, _comparison(op, v, t))
        for op in scope.comparisons
        for v in variables
        for t in terms
        if t != v
    ]
    literals = list(dict.fromkeys(literals))
    heads: list[AtomKey | None] = [None] if scope.constraints else []
    heads += _atoms(preds, intensional, terms)
    rules: set[Item] = set()
    for size in range(1, scope.body + 1):
        for body in combinations(literals, size):
            pos = tuple(a for k, a in body if k == 0)
            neg = tuple(a for k, a in body if k == 1)
            cmps = tuple(c for k, c in body if k == 2)
            for head in heads:
                item: Item = (1, head, pos, neg, cmps)  # type: ignore[assignment]
                if _safe(item) and len(_variables(item)) <= scope.variables:
                    rules.add(normal_form(item))
    items = (*facts, *sorted(rules, key=_order))
    return Alphabet(scope, preds, items, len(facts), *_actions(scope, preds, items))


def _order(item: Item) -> tuple[object, ...]:
    """Rules from the fewest literals up (so that small programs come first), then by value."""
    _, head, pos, neg, cmps = item
    size = (head is not None) + len(pos) + len(neg) + len(cmps)
    return (size, head is None, (-1, ()) if head is None else head, pos, neg, cmps)


def _actions(
    scope: Scope, preds: tuple[Predicate, ...], items: tuple[Item, ...]
) -> tuple[tuple[tuple[int, ...], ...], tuple[tuple[int, ...], ...]]:
    blocks: dict[tuple[str, int], list[int]] = {}
    for index, pred in enumerate(preds):
        blocks.setdefault(pred.block, []).append(index)
    block_perms = [
        [dict(zip(members, perm, strict=True)) for perm in permutations(members)]
        for members in blocks.values()
    ]
    constants = list(range(scope.constants))
    const_perms = list(permutations(constants)) if scope.renames_constants else [tuple(constants)]
    number = {item: k for k, item in enumerate(items)}
    actions: list[tuple[int, ...]] = []
    constant_actions: list[tuple[int, ...]] = []
    for parts in product(*block_perms):
        pred_map = {k: v for part in parts for k, v in part.items()}
        for perm in const_perms:
            const_map = dict(zip(constants, perm, strict=True))
            actions.append(
                tuple(number[normal_form(_rename(it, pred_map, const_map))] for it in items)
            )
            constant_actions.append(tuple(perm))
    return tuple(actions), tuple(constant_actions)
