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

from reduction_lab.errors import GroundingLimitError, ReductionLabError
from reduction_lab.ground_program import GroundRule
from reduction_lab.grounding.plan import RulePlan
from reduction_lab.syntax import location_of
from reduction_lab.unsupported import Construct, refusal

__all__ = ["consistency_constraints", "decode_atom", "identity", "read_rules"]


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
) -> list[GroundRule]:
    """The ground rules recorded in ``control`` (grounded), at most ``max_rules`` of them.

    With ``check_facts``, the atoms of a choice element's condition are looked up among
    clingo's atoms: a fact holds, an absent atom does not, any other atom is refused."""
    atoms = control.symbolic_atoms
    elements: dict[tuple[int, Symbol], list[tuple[int, Symbol, Symbol, Symbol]]] = {}
    for atom in atoms.by_signature("__rl_e", 7):
        i, j, sigma, _local, head, positive, negative = atom.symbol.arguments
        elements.setdefault((i.number, sigma), []).append((j.number, head, positive, negative))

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

    indexed: list[tuple[int, GroundRule]] = []
    for atom in atoms.by_signature("__rl_r", 6):
        i, sigma, head, positive, negative, bounds = atom.symbol.arguments
        plan = plans[i.number]
        pos = [decode(a) for a in positive.arguments]
        neg = [decode(a) for a in negative.arguments]
        if plan.choice:
            chosen = [
                decode(element_head)
                for _j, element_head, c_pos, c_neg in elements.get((i.number, sigma), [])
                if condition_holds(plan, c_pos, c_neg)
            ]
            low, up = (_bound(value, plan) for value in bounds.arguments)
            rule = GroundRule.choice_rule(chosen, pos, neg, low, up)
        elif not head.arguments:
            rule = GroundRule.constraint(pos, neg)
        else:
            rule = GroundRule.normal(decode(head.arguments[0]), pos, neg)
        indexed.append((i.number, rule))
        if len(indexed) > max_rules:
            raise GroundingLimitError(
                f"the ground program has more than {max_rules} rules; raise --max-ground-rules"
            )
    # Source order of the rules; within a rule, clingo's (deterministic) order of instances.
    indexed.sort(key=lambda item: item[0])
    rules = [rule for _index, rule in indexed]
    rules.extend(consistency_constraints(rules))
    return rules


def consistency_constraints(rules: list[GroundRule]) -> list[GroundRule]:
    """``:- p, -p.`` for every classically negated atom whose complement occurs."""
    atoms = {atom for rule in rules for atom in rule.atoms}
    constraints = []
    for atom in sorted(atoms):
        if atom.type == SymbolType.Function and atom.negative:
            complement = clingo.Function(atom.name, atom.arguments, True)
            if complement in atoms:
                constraints.append(GroundRule.constraint([complement, atom]))
    return constraints
