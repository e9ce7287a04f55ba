"""Π|_D read back from clingo's grounding of the meta program.

Each instance ``__rl_r(i, σ, head, pos, neg, bounds)`` is the ground rule r_iσ of
``Π|_𝒟 = ⋃_{r∈Π} r|_𝒟`` (Section "Answer Set Programming with Variables"), its
arguments already evaluated by clingo; a choice rule collects its elements from the
``__rl_e`` instances whose condition holds, the condition itself being dropped (it must
be decided at grounding time, as for domain predicates). The rules come out in source
order, and every pair ``p``, ``-p`` of atoms of the ground program gets the constraint
``:- p, -p.`` (classical negation ``-p`` is an atom of its own).
"""

from __future__ import annotations

from collections.abc import Callable

import clingo
from clingo import Symbol, SymbolType

from reduction_lab.atom_table import (
    Atom,
    Interner,
    NumberedProgram,
    NumberedRule,
    arguments,
    atom_reps,
    is_negative,
    symbol_of,
)
from reduction_lab.errors import GroundingLimitError, ReductionLabError
from reduction_lab.ground_program import GroundRule
from reduction_lab.grounding.compile import NORMAL_RECORD
from reduction_lab.grounding.plan import RulePlan
from reduction_lab.syntax import location_of
from reduction_lab.unsupported import Construct, refusal

__all__ = ["decode_atom", "identity", "read_rules"]


def identity(symbol: Symbol) -> Symbol:
    """The ground atom an atom term evaluates to (atoms written by ``compile.atom_term``)."""
    return symbol


def decode_atom(record: Symbol) -> Symbol:
    """The ground atom of a record ("name", (args), sign) (written by ``compile.atom_record``)."""
    name, arguments, sign = record.arguments
    return clingo.Function(name.string, arguments.arguments, sign.number == 1)


def _bound(value: Symbol, plan: RulePlan) -> int | None:
    if value.type == SymbolType.Number:
        return value.number
    if value.type in (SymbolType.Infimum, SymbolType.Supremum):
        return None
    raise ReductionLabError(f"choice bound '{value}' is not an integer", location_of(plan.source))


def read_rules(
    control: clingo.Control,
    plans: list[RulePlan],
    check_facts: bool,
    max_rules: int,
    decode: Callable[[Symbol], Symbol],
) -> NumberedProgram:
    """The ground rules recorded in ``control`` (grounded), at most ``max_rules`` of them,
    over atoms numbered once (read by clingo's symbol representation, so no atom is
    hashed or compared through cffi per occurrence).

    With ``check_facts``, the atoms of a choice element's condition are looked up among
    clingo's atoms: a fact holds, an absent atom does not, any other atom is refused."""
    atoms = control.symbolic_atoms
    elements: dict[tuple[int, Symbol], list[tuple[int, Symbol, Symbol, Symbol]]] = {}
    for atom in atoms.by_signature("__rl_e", 7):
        rule_number, j, sigma, _local, head, positive, negative = atom.symbol.arguments
        key = (rule_number.number, sigma)
        elements.setdefault(key, []).append((j.number, head, positive, negative))

    def condition_holds(plan: RulePlan, positive: Symbol, negative: Symbol) -> bool:
        holds = True
        for record, wanted in ((positive, True), (negative, False)):
            for item in record.arguments:
                condition_atom = decode(item)
                entry = atoms[condition_atom] if check_facts else None
                if entry is not None and not entry.is_fact:
                    raise refusal(
                        Construct.UNDECIDED_CONDITION,
                        location_of(plan.source),
                        f"a choice element's condition atom {condition_atom}, not decided at "
                        "grounding time,",
                    )
                is_true = entry is not None
                if is_true != wanted:
                    holds = False
        return holds

    interner = Interner()
    numbers, table, number = interner.numbers, interner.atoms, interner.number

    by_symbol_order = table.__getitem__

    def canonical(body: list[int]) -> tuple[int, ...]:
        """A body's canonical order: clingo's symbol order, as GroundRule's (bodies are
        short), without duplicates."""
        return tuple(sorted(set(body), key=by_symbol_order)) if len(body) > 1 else tuple(body)

    def numbered(reps: list[int]) -> tuple[int, ...]:
        if decode is not identity:
            reps = [decode(symbol_of(rep))._rep for rep in reps]
        found = []
        for rep in reps:
            k = numbers.get(rep)
            found.append(number(rep) if k is None else k)
        return canonical(found)

    plan_numbers: dict[int, int] = {}

    def plan_number(rep: int) -> int:
        found = plan_numbers.get(rep)
        if found is None:
            found = plan_numbers[rep] = symbol_of(rep).number
        return found

    indexed: list[tuple[int, NumberedRule]] = []
    arities = [arity for name, arity, _ in atoms.signatures if name == NORMAL_RECORD]
    normal_records = (
        rep for arity in sorted(arities) for rep in atom_reps(control, NORMAL_RECORD, arity)
    )
    get = numbers.get
    new_rule = tuple.__new__  # NumberedRule's own __new__ is a Python call per rule
    for record in normal_records:
        i_rep, *parts = arguments(record)
        i = plan_number(i_rep)
        plan = plans[i]
        if decode is not identity:
            parts = [decode(symbol_of(rep))._rep for rep in parts]
        found = [get(rep, -1) for rep in parts]
        if -1 in found:
            found = [number(rep) for rep in parts]
        heads = 0 if plan.head is None else 1
        split = heads + len(plan.positive)
        pos, neg = canonical(found[heads:split]), canonical(found[split:])
        rule = new_rule(NumberedRule, (tuple(found[:heads]), pos, neg, False, None, None))
        indexed.append((i, rule))
        if len(indexed) > max_rules:
            raise GroundingLimitError(
                f"the ground program has more than {max_rules} rules; raise --max-ground-rules"
            )
    for record in atom_reps(control, "__rl_r", 6):
        i_rep, sigma_rep, _head, positive_rep, negative_rep, bounds_rep = arguments(record)
        i = plan_number(i_rep)
        plan = plans[i]
        in_body, out_body = numbered(arguments(positive_rep)), numbered(arguments(negative_rep))
        chosen = [
            decode(element_head)
            for _j, element_head, c_pos, c_neg in elements.get((i, symbol_of(sigma_rep)), [])
            if condition_holds(plan, c_pos, c_neg)
        ]
        low, up = (_bound(symbol_of(value), plan) for value in arguments(bounds_rep))
        choice = GroundRule.choice_rule(
            [Atom.of(a) for a in chosen],
            [table[a] for a in in_body],
            [table[a] for a in out_body],
            low,
            up,
        )
        chosen_atoms = tuple(number(a._rep) for a in choice.head)
        bounds = (choice.choice, choice.lower, choice.upper)
        rule = NumberedRule(chosen_atoms, in_body, out_body, *bounds)
        indexed.append((i, rule))
        if len(indexed) > max_rules:
            raise GroundingLimitError(
                f"the ground program has more than {max_rules} rules; raise --max-ground-rules"
            )
    # Source order of the rules; within a rule, clingo's (deterministic) order of instances.
    indexed.sort(key=lambda item: item[0])
    rules = [rule for _index, rule in indexed]
    rules.extend(_consistency_constraints(interner))
    return NumberedProgram(interner.table(), tuple(dict.fromkeys(rules)))


def _consistency_constraints(interner: Interner) -> list[NumberedRule]:
    """``:- p, -p.`` for every classically negated atom whose complement occurs."""
    table = interner.atoms
    negated = [atom for atom in table if is_negative(atom._rep)]
    if not negated:
        return []
    constraints = []
    for atom in sorted(negated):
        complement = clingo.Function(atom.name, atom.arguments, True)
        found = interner.numbers.get(complement._rep)
        if found is not None:  # every atom numbered is mentioned by a rule
            pair = (found, interner.numbers[atom._rep])
            constraints.append(NumberedRule((), tuple(sorted(pair, key=table.__getitem__)), ()))
    return constraints
