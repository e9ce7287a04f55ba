"""Answer sets computed by clingo, with the ground program fed through its backend.

>>> from reduction_lab.syntax import parse_program
>>> from reduction_lab.grounding import ground
>>> program = ground(parse_program("{a; b} 1. c :- a."))
>>> sorted(sorted(map(str, s)) for s in clingo_answer_sets(program))
[[], ['a', 'c'], ['b']]
"""

from __future__ import annotations

from collections.abc import Iterator

import clingo
from clingo import Symbol

from reduction_lab.ground_program import GroundProgram


def load_into_backend(program: GroundProgram, control: clingo.Control) -> dict[Symbol, int]:
    """Add a ground program to a clingo control; returns the atom literals."""
    with control.backend() as backend:
        literals = {atom: backend.add_atom(atom) for atom in program.atoms}
        for rule in program.rules:
            body = [literals[a] for a in rule.positive] + [-literals[a] for a in rule.negative]
            head = [literals[a] for a in rule.head]
            if not rule.choice:
                backend.add_rule(head, body)
                continue
            backend.add_rule(head, body, choice=True)
            weighted = [(literal, 1) for literal in head]
            if rule.lower is not None:
                enough = backend.add_atom()
                backend.add_weight_rule([enough], rule.lower, weighted)
                backend.add_rule([], [*body, -enough])
            if rule.upper is not None:
                too_many = backend.add_atom()
                backend.add_weight_rule([too_many], rule.upper + 1, weighted)
                backend.add_rule([], [*body, too_many])
    return literals


def clingo_answer_sets(
    program: GroundProgram, limit: int | None = None
) -> Iterator[frozenset[Symbol]]:
    """Every answer set (at most ``limit``) as computed by clingo."""
    control = clingo.Control([str(limit or 0), "--warn=none"])
    load_into_backend(program, control)
    # The control's symbolic atoms are exactly the program's atoms (the auxiliary atoms of
    # the choice bounds have no symbol), so the model's atoms are the answer set.
    with control.solve(yield_=True) as handle:
        for model in handle:
            yield frozenset(model.symbols(atoms=True))
