"""Atoms numbered once: the integer view of a ground program.

Modelled on clingox's ground program (``clingox.program``), where a rule is a head and a
body of integer literals and the symbols live in one output table: an
:class:`AtomTable` numbers every atom of a ground program once (index → atom, and
atom → index built once), and a :class:`NumberedProgram` holds the rules as tuples of
those numbers. The consumers that walk a program many times (the dependency graph G_Π of
Section "Loops and Loop Formulas" and its SCCs, completion and loop formulas, least
models of reducts) read numbers; :class:`~reduction_lab.ground_program.GroundRule`
values and their ``clingo.Symbol`` atoms are what the API and the printed output show.

Every ``clingo.Symbol`` hash and comparison is a call into libclingo through cffi. The
atoms of a table are :class:`Atom` values: the same symbols, whose hash is computed once
and whose equality compares clingo's symbol representation (clingo keeps one
representation per symbol, so equal symbols have equal representations). They mix freely
with plain symbols in sets and dicts.

>>> from clingo import Function
>>> table = AtomTable.of([Function("b"), Function("a"), Function("b")])
>>> [str(atom) for atom in table.symbols], table.index[Function("b")]
(['b', 'a'], 0)
>>> Atom.of(Function("a")) == Function("a"), hash(Atom.of(Function("a"))) == hash(Function("a"))
(True, True)
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from functools import cached_property
from typing import NamedTuple

from clingo import Control, Symbol, SymbolType
from clingo._internal import _ffi, _handle_error, _lib  # type: ignore[attr-defined, unused-ignore]

__all__ = [
    "Atom",
    "AtomTable",
    "Interner",
    "NumberedProgram",
    "NumberedRule",
    "arguments",
    "atom_reps",
]

_ARGUMENTS = _ffi.new("clingo_symbol_t**")
_SIZE = _ffi.new("size_t*")


def arguments(rep: int) -> list[int]:
    """The representations of the arguments of the function symbol with representation
    ``rep`` (``Symbol.arguments`` without a ``Symbol`` per argument)."""
    _handle_error(_lib.clingo_symbol_arguments(rep, _ARGUMENTS, _SIZE))
    size: int = _SIZE[0]
    return list(_ffi.unpack(_ARGUMENTS[0], size)) if size else []


_NEGATIVE = _ffi.new("bool*")


def is_negative(rep: int) -> bool:
    """Whether the symbol with representation ``rep`` is a classically negated function."""
    if _lib.clingo_symbol_type(rep) != _lib.clingo_symbol_type_function:
        return False
    _handle_error(_lib.clingo_symbol_is_negative(rep, _NEGATIVE))
    return bool(_NEGATIVE[0])


def atom_reps(control: Control, name: str, arity: int) -> Iterator[int]:
    """The representations of clingo's symbolic atoms ``name/arity`` (positive), in
    clingo's order (``control.symbolic_atoms.by_signature`` without an object per atom)."""
    atoms = control.symbolic_atoms._rep
    signature = _ffi.new("clingo_signature_t*")
    _handle_error(_lib.clingo_signature_create(name.encode(), arity, True, signature))
    iterator = _ffi.new("clingo_symbolic_atom_iterator_t*")
    valid = _ffi.new("bool*")
    symbol = _ffi.new("clingo_symbol_t*")
    begin, is_valid = _lib.clingo_symbolic_atoms_begin, _lib.clingo_symbolic_atoms_is_valid
    get, step = _lib.clingo_symbolic_atoms_symbol, _lib.clingo_symbolic_atoms_next
    _handle_error(begin(atoms, signature, iterator))
    while True:
        _handle_error(is_valid(atoms, iterator[0], valid))
        if not valid[0]:
            return
        _handle_error(get(atoms, iterator[0], symbol))
        yield symbol[0]
        _handle_error(step(atoms, iterator[0], iterator))


SymbolKey = tuple[object, ...]


def symbol_key(symbol: Symbol) -> SymbolKey:
    """A key that sorts symbols in clingo's order (``Symbol.__lt__``) with Python's own
    comparisons: ``#inf`` < numbers < positive constants < negated constants < strings <
    compound terms (positive first, then by arity, name and arguments) < ``#sup``;
    sorting n atoms by it costs n keys, not n log n comparisons through cffi."""
    kind = symbol.type
    if kind == SymbolType.Number:
        return (1, symbol.number)
    if kind == SymbolType.Function:
        items = symbol.arguments
        if not items:
            return (2 if symbol.positive else 3, symbol.name)
        return (5, 0 if symbol.positive else 1, len(items), symbol.name, *map(symbol_key, items))
    if kind == SymbolType.String:
        return (4, symbol.string)
    return (0,) if kind == SymbolType.Infimum else (7,)


def symbol_of(rep: int) -> Symbol:
    """The symbol with clingo's representation ``rep``."""
    return Symbol(rep)  # type: ignore[no-untyped-call, unused-ignore]


class Atom(Symbol):
    """A ``clingo.Symbol`` with its hash computed once and equality by representation."""

    __slots__ = ("_hash",)

    def __init__(self, rep: int) -> None:
        super().__init__(rep)  # type: ignore[no-untyped-call, unused-ignore]
        self._hash: int = _lib.clingo_symbol_hash(rep)

    @staticmethod
    def of(symbol: Symbol) -> Atom:
        return symbol if isinstance(symbol, Atom) else Atom(symbol._rep)

    def __hash__(self) -> int:
        return self._hash

    def __eq__(self, other: object) -> bool:
        if isinstance(other, Symbol):
            return bool(self._rep == other._rep)
        return NotImplemented

    def __ne__(self, other: object) -> bool:
        if isinstance(other, Symbol):
            return bool(self._rep != other._rep)
        return NotImplemented


class Interner:
    """Numbers atoms in the order first seen, keyed by clingo's representation (no
    ``Symbol`` is made twice for one atom)."""

    def __init__(self) -> None:
        self.numbers: dict[int, int] = {}
        self.atoms: list[Atom] = []

    def number(self, rep: int) -> int:
        found = self.numbers.get(rep)
        if found is None:
            found = self.numbers[rep] = len(self.atoms)
            self.atoms.append(Atom(rep))
        return found

    def table(self) -> AtomTable:
        return AtomTable(tuple(self.atoms))


@dataclass(frozen=True)
class AtomTable:
    """Atoms numbered 0, 1, ...: ``symbols[k]`` is atom k, ``index[atom]`` its number."""

    symbols: tuple[Atom, ...]

    @staticmethod
    def of(atoms: Iterable[Symbol]) -> AtomTable:
        """The table of ``atoms`` in the order first seen (duplicates numbered once)."""
        return AtomTable(tuple(dict.fromkeys(Atom.of(atom) for atom in atoms)))

    @cached_property
    def index(self) -> dict[Symbol, int]:
        return {atom: number for number, atom in enumerate(self.symbols)}

    @cached_property
    def order(self) -> tuple[int, ...]:
        """The numbers of the atoms sorted by clingo's symbol order."""
        keys = [symbol_key(atom) for atom in self.symbols]
        return tuple(sorted(range(len(keys)), key=keys.__getitem__))

    def __len__(self) -> int:
        return len(self.symbols)


class NumberedRule(NamedTuple):
    """A ground rule over atom numbers: ``head``, ``positive`` and ``negative`` as in
    :class:`~reduction_lab.ground_program.GroundRule` (bodies free of duplicates, in the
    rule's order), ``choice`` and its bounds."""

    head: tuple[int, ...]
    positive: tuple[int, ...]
    negative: tuple[int, ...]
    choice: bool = False
    lower: int | None = None
    upper: int | None = None


@dataclass(frozen=True)
class NumberedProgram:
    """A ground program as numbers: its atoms in ``atoms``, its rules in the program's order."""

    atoms: AtomTable
    rules: tuple[NumberedRule, ...]

    @cached_property
    def positive_arcs(self) -> tuple[tuple[int, int], ...]:
        """The arcs of G_Π, head → positive body atom, once each, in rule order."""
        arcs = dict.fromkeys(
            (head, body) for rule in self.rules for head in rule.head for body in rule.positive
        )
        return tuple(arcs)

    @cached_property
    def mentioned(self) -> tuple[int, ...]:
        """The numbers of the atoms some rule mentions, in clingo's symbol order."""
        seen: set[int] = set()
        for rule in self.rules:
            seen.update(rule.head)
            seen.update(rule.positive)
            seen.update(rule.negative)
        return tuple(number for number in self.atoms.order if number in seen)
