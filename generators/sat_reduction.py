"""Random 3-CNF formulas and the 3-SAT to ASP reduction of the coNP-hardness proof.

The proof of the theorem "deciding whether D is an admissible reduction or a
safe reduction of Π is coNP-hard" builds Π from a 3-SAT instance:

    adding {a ← not a′. a′ ← not a.} for each atom a, [...] for each clause
    ¬a ∨ b ∨ ¬c adding {← a, not b, c.}, and adding
    {f(o1). f(o2). ← f(x), f(y), x ≠ y.}

so that HU(Π) = {o1, o2}. :func:`reduction_program` writes exactly that program;
python-sat decides the formula independently (:func:`is_satisfiable`).

>>> formula = Formula(3, ((1, -2, 3),))
>>> print(reduction_text(formula))
x1 :- not nx1.
nx1 :- not x1.
x2 :- not nx2.
nx2 :- not x2.
x3 :- not nx3.
nx3 :- not x3.
:- not x1, x2, not x3.
f(o1).
f(o2).
:- f(X), f(Y), X != Y.
<BLANKLINE>
>>> is_satisfiable(formula)
True
"""

from __future__ import annotations

from dataclasses import dataclass

from clingo import Function, Symbol
from hypothesis import strategies as st
from pysat.solvers import Solver

from reduction_lab.generators.choices import Chooser, DrawChooser, RandomChooser
from reduction_lab.syntax import Program, parse_program

O1: Symbol = Function("o1")
O2: Symbol = Function("o2")


@dataclass(frozen=True)
class Formula:
    """A CNF over variables 1..variables; clauses of DIMACS literals."""

    variables: int
    clauses: tuple[tuple[int, ...], ...]

    def dimacs(self) -> str:
        lines = [f"p cnf {self.variables} {len(self.clauses)}"]
        lines += [" ".join(map(str, clause)) + " 0" for clause in self.clauses]
        return "\n".join(lines)

    def __repr__(self) -> str:
        return f"Formula<{self.variables} vars: {self.clauses}>"


def is_satisfiable(formula: Formula) -> bool:
    """Decided by python-sat, independently of any ASP machinery."""
    with Solver(name="minisat22", bootstrap_with=[list(c) for c in formula.clauses]) as solver:
        return bool(solver.solve())


def _atom(variable: int) -> str:
    return f"x{variable}"


def reduction_text(formula: Formula) -> str:
    """Π for a formula, in clingo syntax (atoms x_i and their complements nx_i)."""
    lines: list[str] = []
    for v in range(1, formula.variables + 1):
        lines += [f"{_atom(v)} :- not n{_atom(v)}.", f"n{_atom(v)} :- not {_atom(v)}."]
    for clause in formula.clauses:
        # The constraint forbids the one assignment that falsifies the clause:
        # a positive literal b becomes `not b`, a negative literal ¬a becomes `a`.
        body = [f"not {_atom(lit)}" if lit > 0 else _atom(-lit) for lit in clause]
        lines.append(f":- {', '.join(body)}.")
    lines += ["f(o1).", "f(o2).", ":- f(X), f(Y), X != Y."]
    return "\n".join(lines) + "\n"


def reduction_program(formula: Formula) -> Program:
    return parse_program(reduction_text(formula), "<3-SAT reduction>")


def build_formula(
    chooser: Chooser, max_variables: int = 5, max_clauses: int = 12, width: int = 3
) -> Formula:
    """A random CNF with clauses of ``width`` distinct variables (fewer if too few variables)."""
    variables = chooser.integer(1, max_variables)

    def clause(c: Chooser) -> tuple[int, ...]:
        pool = list(range(1, variables + 1))
        chosen = []
        for _ in range(min(width, variables)):
            v = pool.pop(c.integer(0, len(pool) - 1))
            chosen.append(v if not c.flag(0.5) else -v)
        return tuple(sorted(chosen, key=abs))

    clauses = chooser.items(0, max_clauses, clause)
    return Formula(variables, tuple(clauses))


def random_formula(seed: int, max_variables: int = 5, max_clauses: int = 12) -> Formula:
    """The random 3-CNF of a seed; with 5 variables and up to 12 clauses about a quarter
    are unsatisfiable (raise ``max_clauses`` for more)."""
    return build_formula(RandomChooser.from_seed(seed), max_variables, max_clauses)


def formulas(max_variables: int = 5, max_clauses: int = 12) -> st.SearchStrategy[Formula]:
    """Hypothesis strategy for 3-CNF formulas (shrinks to fewer variables and clauses)."""

    @st.composite
    def strategy(draw: st.DrawFn) -> Formula:
        return build_formula(DrawChooser(draw), max_variables, max_clauses)

    return strategy()
