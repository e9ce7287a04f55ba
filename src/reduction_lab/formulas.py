"""Loop formulas and Clark's completion, as sympy expressions and as CNF.

The loop formula of a loop L (Section "Loops and Loop Formulas") is

    LF(L, Π) = ⋀_{A∈L} A  ⊃  ⋁_{r∈R⁻(L,Π)} body(r).

:class:`Encoding` fixes one numbering of a ground program for python-sat:
atom ``k`` of ``program.atoms`` is variable ``k+1``, and every rule gets a
*body variable* ``β_r`` defined by ``β_r ↔ body(r)`` (Tseitin). Loop formulas
and the completion are clauses over these variables; the sympy versions are the
same formulas over sympy symbols named after the atoms.

Choice rules ``l {H} u :- B`` contribute, as in clingo: their atoms may be true
only with support (``h → ⋁ β``), and ``β_r → l ≤ |H ∩ I| ≤ u`` (cardinality
constraints from ``pysat.card``).

>>> from reduction_lab.syntax import parse_program
>>> from reduction_lab.grounding import ground
>>> program = ground(parse_program("p :- q. q :- p. p :- not r."))
>>> from clingo import Function
>>> loop_formula_sympy([Function("p"), Function("q")], program)
Implies(p & q, ~r)
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Iterator
from functools import cached_property
from typing import TYPE_CHECKING

from clingo import Symbol
from pysat.card import CardEnc, EncType
from pysat.formula import CNF, IDPool

from reduction_lab.ground_program import GroundProgram, GroundRule
from reduction_lab.loops import external_supports

if TYPE_CHECKING:
    import sympy

Clause = list[int]


def atom_symbol(atom: Symbol) -> sympy.Symbol:
    """The sympy symbol of a ground atom (named by its clingo text)."""
    import sympy  # here, not at the top: only the sympy forms need it, and it is slow

    return sympy.Symbol(str(atom))


def body_sympy(rule: GroundRule) -> sympy.Basic:
    """body(r) as a sympy conjunction (``true`` for an empty body)."""
    import sympy  # here, not at the top: only the sympy forms need it, and it is slow

    literals = [atom_symbol(a) for a in rule.positive]
    literals += [sympy.Not(atom_symbol(a)) for a in rule.negative]
    return sympy.And(*literals)


def loop_formula_sympy(loop: Collection[Symbol], program: GroundProgram) -> sympy.Basic:
    """LF(L, Π) as a sympy expression."""
    import sympy  # here, not at the top: only the sympy forms need it, and it is slow

    premise = sympy.And(*(atom_symbol(a) for a in sorted(loop)))
    supports = sympy.Or(*(body_sympy(r) for r in external_supports(loop, program)))
    return sympy.Implies(premise, supports, evaluate=False)


class Encoding:
    """A shared numbering of a ground program's atoms and rule bodies for SAT."""

    def __init__(self, program: GroundProgram) -> None:
        self.program = program
        self.atom_ids: dict[Symbol, int] = {a: k + 1 for k, a in enumerate(program.atoms)}
        self.atoms_by_id: dict[int, Symbol] = {k: a for a, k in self.atom_ids.items()}
        self.pool = IDPool(start_from=len(self.atom_ids) + len(program.rules) + 1)
        self._first_body = len(self.atom_ids) + 1  # β of the k-th rule is this + k

    @cached_property
    def rule_ids(self) -> dict[GroundRule, int]:
        """The body variable β_r of each rule, by rule. Built on first use: the clauses
        of the whole program number the rules by position, since hashing every rule
        (a tuple of clingo symbols) is a large share of the cost of starting a solver."""
        return {rule: self._first_body + k for k, rule in enumerate(self.program.rules)}

    def _numbered_rules(self) -> Iterator[tuple[int, GroundRule]]:
        """Each rule with its body variable β_r, in the program's order."""
        return enumerate(self.program.rules, start=self._first_body)

    @property
    def atom_count(self) -> int:
        return len(self.atom_ids)

    def atom(self, atom: Symbol) -> int:
        """The variable of an atom."""
        return self.atom_ids[atom]

    def body(self, rule: GroundRule) -> int:
        """The body variable β_r of a rule."""
        return self.rule_ids[rule]

    def new_variable(self) -> int:
        """A fresh auxiliary variable."""
        return int(self.pool.id())

    def body_definition(self, rule: GroundRule, beta: int | None = None) -> list[Clause]:
        """Clauses for β_r ↔ body(r) (``beta``: β_r when the caller knows it)."""
        beta = self.body(rule) if beta is None else beta
        ids = self.atom_ids
        literals = [ids[a] for a in rule.positive] + [-ids[a] for a in rule.negative]
        clauses = [[-beta, literal] for literal in literals]
        clauses.append([beta] + [-literal for literal in literals])
        return clauses

    @cached_property
    def body_definitions(self) -> list[Clause]:
        """β_r ↔ body(r) for every rule."""
        return [
            clause
            for beta, rule in self._numbered_rules()
            for clause in self.body_definition(rule, beta)
        ]

    def loop_formula_clause(self, loop: Collection[Symbol]) -> Clause:
        """LF(L, Π) as one clause over atom and body variables."""
        clause = [-self.atom(a) for a in sorted(loop)]
        clause += [self.body(rule) for rule in external_supports(loop, self.program)]
        return clause

    def loop_formula_cnf(self, loop: Collection[Symbol]) -> CNF:
        """LF(L, Π) as a CNF: the clause plus the definitions of the bodies it uses."""
        supports = external_supports(loop, self.program)
        clauses = [c for rule in supports for c in self.body_definition(rule)]
        clauses.append(self.loop_formula_clause(loop))
        return CNF(from_clauses=clauses)

    def rule_clauses(self, rule: GroundRule, beta: int | None = None) -> list[Clause]:
        """The rule as clauses: β_r → head, ¬β_r, or β_r → bounds for a choice
        (``beta``: β_r when the caller knows it)."""
        beta = self.body(rule) if beta is None else beta
        if rule.choice:
            return self._bound_clauses(rule, beta)
        if not rule.head:
            return [[-beta]]
        return [[-beta, self.atom(rule.head[0])]]

    def _bound_clauses(self, rule: GroundRule, beta: int) -> list[Clause]:
        literals = [self.atom(a) for a in rule.head]
        clauses: list[Clause] = []
        for bound, encode in ((rule.lower, CardEnc.atleast), (rule.upper, CardEnc.atmost)):
            if bound is None:
                continue
            cnf = encode(lits=literals, bound=bound, vpool=self.pool, encoding=EncType.seqcounter)
            # Appending ¬β_r to every clause of a fresh encoding makes it conditional.
            clauses += [[*clause, -beta] for clause in cnf.clauses]
        return clauses

    def support_clauses(self) -> list[Clause]:
        """Completion's support part: an atom is true only if a rule with it in the head fires."""
        supports: dict[Symbol, list[int]] = {}
        for beta, rule in self._numbered_rules():
            for atom in rule.head:
                supports.setdefault(atom, []).append(beta)
        return [[-variable, *supports.get(atom, ())] for atom, variable in self.atom_ids.items()]

    def program_clauses(self) -> list[Clause]:
        """Every rule as clauses (:meth:`rule_clauses`), in the program's order."""
        return [
            clause
            for beta, rule in self._numbered_rules()
            for clause in self.rule_clauses(rule, beta)
        ]

    def completion_clauses(self) -> list[Clause]:
        """Clark's completion of the program as clauses (with body definitions).

        A plain list: wrapping it in a pysat ``CNF`` copies every clause, which is
        a large share of the cost of starting a solver on a big program."""
        return [*self.body_definitions, *self.program_clauses(), *self.support_clauses()]

    def completion(self) -> CNF:
        """Clark's completion of the program as a CNF (with body definitions)."""
        return CNF(from_clauses=self.completion_clauses())

    def interpretation(self, model: Iterable[int]) -> frozenset[Symbol]:
        """The atoms true in a SAT model."""
        return frozenset(self.atoms_by_id[v] for v in model if 0 < v <= self.atom_count)


def completion_sympy(program: GroundProgram) -> sympy.Basic:
    """Clark's completion as a sympy formula (for small programs and tests)."""
    import sympy  # here, not at the top: only the sympy forms need it, and it is slow

    conjuncts: list[sympy.Basic] = []
    for rule in program.rules:
        body = body_sympy(rule)
        if rule.choice:
            count = [atom_symbol(a) for a in rule.head]
            if rule.lower is not None or rule.upper is not None:
                conjuncts.append(sympy.Implies(body, _cardinality(count, rule.lower, rule.upper)))
        elif rule.head:
            conjuncts.append(sympy.Implies(body, atom_symbol(rule.head[0])))
        else:
            conjuncts.append(sympy.Not(body))
    for atom in program.atoms:
        bodies = [body_sympy(r) for r in program.rules_with_head(atom)]
        conjuncts.append(sympy.Implies(atom_symbol(atom), sympy.Or(*bodies)))
    return sympy.And(*conjuncts)


def _cardinality(atoms: list[sympy.Symbol], lower: int | None, upper: int | None) -> sympy.Basic:
    from itertools import combinations

    import sympy  # here, not at the top: only the sympy forms need it, and it is slow

    options = []
    for size in range(len(atoms) + 1):
        if (lower is None or size >= lower) and (upper is None or size <= upper):
            for chosen in combinations(atoms, size):
                options.append(sympy.And(*(a if a in chosen else sympy.Not(a) for a in atoms)))
    return sympy.Or(*options)
