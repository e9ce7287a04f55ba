"""Loop-admissible reductions (Definition "loop-admissible reduction"), read literally.

    Definition. Given an ASP program Π (with variables), a set 𝒟 of constants
    with 𝒟 ⊆ HU(Π) is a *loop-admissible reduction* of Π, if

    1. for every answer set I_𝒟 of Π|_𝒟, there exists an interpretation I′
       such that I_𝒟 ∪ I′ satisfies rules in Π|_HU(Π) and loop formulas for
       every loop L′ of Π with L′ ⊆ I′, and
    2. there does not exist a loop L of Π such that L is not a loop of Π|_𝒟
       and L contains a loop L′ of Π|_𝒟 with R⁻(L′, Π|_𝒟) ≠ ∅.

"Loop of Π" and LF(L′, Π) are taken on Π|_HU(Π) (Section "Loops and Loop
Formulas"); "loop of Π|_𝒟" on the ground program Π|_D, whose singletons are
its atoms. I′ ranges over all sets of ground atoms (it may share atoms with
I_D; that makes no difference, see :func:`find_uncompletable_answer_set`).

Two stricter variants of condition 1 have names of their own (they keep
condition 2): ``loop-admissible-guarded`` requires I′ to avoid every atom
that occurs under ``not`` in Π|_D (outside I_D), and ``loop-admissible-fresh``
requires I′ to consist of atoms that Π|_D does not mention. Both imply
admissibility in ``exact`` mode; the literal definition does not (see
``docs/definitions.md``).
"""

from __future__ import annotations

from collections.abc import Callable
from enum import StrEnum

from clingo import Symbol
from pysat.formula import IDPool
from pysat.solvers import Solver

from reduction_lab.dependency_graph import (
    DependencyGraph,
    Digraph,
    induced,
    is_nontrivial,
    is_strongly_connected,
    source_and_sink_components,
    strongly_connected_components,
)
from reduction_lab.formulas import Encoding
from reduction_lab.ground_program import GroundProgram
from reduction_lab.loops import external_supports, is_loop
from reduction_lab.reductions._results import SearchProgress, decide
from reduction_lab.reductions.budget import CHECK_SAT_BACKEND, Budget, solve_within
from reduction_lab.reductions.instance import ReductionInstance
from reduction_lab.reductions.sat import BudgetedAnswerSetSolver
from reduction_lab.reductions.verdicts import (
    LoopConflict,
    Property,
    PropertyResult,
    UncompletableAnswerSet,
    Witness,
)
from reduction_lab.semantics.reduct import IndexedProgram
from reduction_lab.semantics.sat_oracle import terminating_loops


class ExtensionScope(StrEnum):
    """Which atoms the interpretation I′ of condition 1 may contain (outside I_D)."""

    ANY = "any"
    """The definition read literally: any ground atoms."""
    GUARDED = "guarded"
    """No atom that occurs in the negative body of a rule of Π|_D."""
    FRESH = "fresh"
    """No atom of Π|_D at all."""


def forbidden_atoms(reduced: GroundProgram, scope: ExtensionScope) -> frozenset[Symbol]:
    """The atoms I′ may not contain (unless they are already in I_D)."""
    if scope == ExtensionScope.ANY:
        return frozenset()
    if scope == ExtensionScope.GUARDED:
        return frozenset(atom for rule in reduced.rules for atom in rule.negative)
    return frozenset(reduced.atoms)


class _CompletionSearch:
    """Condition 1 for one I_D at a time: is there J ⊇ I_D, J ⊨ Π|_HU(Π), with
    LF(L′, Π) true in J for every loop L′ ⊆ J \\ I_D (and J \\ I_D avoiding ``forbidden``)?

    SAT over the rule clauses of Π|_HU(Π) (no completion: I′ need not be
    supported). Loop formulas are added lazily, each guarded by selectors
    ``in_D(a)`` for a ∈ L′, because LF(L′) is only required when L′ ∩ I_D = ∅.
    """

    def __init__(self, instance: ReductionInstance, forbidden: frozenset[Symbol]) -> None:
        self.program = instance.full
        self.graph = instance.full_graph
        self.forbidden = forbidden
        self.encoding = Encoding(self.program)
        clauses = [*self.encoding.body_definitions, *self.encoding.program_clauses()]
        self.solver = Solver(name=CHECK_SAT_BACKEND, bootstrap_with=clauses)
        # A large J (many atoms of Π|_D true) serves many answer sets of Π|_D at once.
        atom_ids = self.encoding.atom_ids
        self.solver.set_phases([atom_ids[a] for a in instance.reduced.head_atoms if a in atom_ids])
        self.in_reduced_answer_set: dict[Symbol, int] = {}
        self.loop_formulas_added = 0
        self.indexed = IndexedProgram(self.program)
        """Π|_HU(Π) numbered once, for the founded closure of each SAT model."""

    def close(self) -> None:
        self.solver.delete()

    def _selector(self, atom: Symbol) -> int:
        if atom not in self.in_reduced_answer_set:
            self.in_reduced_answer_set[atom] = self.encoding.new_variable()
        return self.in_reduced_answer_set[atom]

    def extend(
        self, reduced_answer_set: frozenset[Symbol], budget: Budget
    ) -> frozenset[Symbol] | None:
        """Some J = I_D ∪ I′ meeting condition 1 for I_D, or ``None`` if there is none."""
        atom_ids = self.encoding.atom_ids
        fixed = [atom_ids[a] for a in sorted(reduced_answer_set) if a in atom_ids]
        avoided = [
            -atom_ids[a]
            for a in sorted(self.forbidden)
            if a in atom_ids and a not in reduced_answer_set
        ]
        while True:
            selectors = [
                variable if atom in reduced_answer_set else -variable
                for atom, variable in self.in_reduced_answer_set.items()
            ]
            if not solve_within(self.solver, [*fixed, *avoided, *selectors], budget):
                return None
            model = self.encoding.interpretation(self.solver.get_model())
            candidate = model | reduced_answer_set
            # The atoms of J derivable from I_D by rules whose body J makes true: an atom
            # of J outside them lies in a set U ⊆ J \ I_D unfounded with respect to J, so
            # the closure is all of J iff J satisfies LF(L, Π) for every loop L ⊆ J \ I_D.
            founded = self.indexed.founded(candidate, reduced_answer_set)
            unfounded = frozenset(candidate - founded)
            if not unfounded:
                return candidate
            for loop in terminating_loops(self.graph, unfounded):
                guard = [self._selector(atom) for atom in sorted(loop)]
                self.solver.add_clause(guard + self.encoding.loop_formula_clause(loop))
                self.loop_formulas_added += 1


def find_uncompletable_answer_set(
    instance: ReductionInstance,
    budget: Budget,
    scope: ExtensionScope = ExtensionScope.ANY,
    progress: SearchProgress | None = None,
) -> UncompletableAnswerSet | None:
    """An answer set I_D of Π|_D with no I′ as condition 1 demands, or ``None``.

    Whether I′ may share atoms with I_D does not matter: if I′ works, so does
    I′ \\ I_D (same union, fewer loops inside it). So the search is for J ⊇ I_D
    with I′ = J \\ I_D. A J found for I_D₀ also serves every I_D with
    B ⊆ I_D ⊆ J, where B = (I_D₀ \\ LM(Π^J)) ∪ (J ∩ forbidden): the atoms of J
    derivable from B by rules true in J include LM(Π^J) ∪ I_D₀ and hence all of
    J. The proposer then learns the clause ⋁_{a∈B} ¬a ∨ ⋁_{a ∈ atoms(Π|_D) \\ J} a.
    """
    forbidden = forbidden_atoms(instance.reduced, scope)
    candidate_atoms = sorted(instance.reduced.head_atoms)
    search = _CompletionSearch(instance, forbidden)
    try:
        with BudgetedAnswerSetSolver(instance.reduced, instance.reduced_graph) as proposer:
            while True:
                candidate = proposer.solve_under(budget)
                if candidate is None:
                    return None
                if progress is not None:
                    progress.candidates += 1
                completion = search.extend(candidate, budget)
                if completion is None:
                    return UncompletableAnswerSet(candidate, forbidden - candidate)
                self_founded = search.indexed.founded(completion)  # LM(Π^J)
                needed = (candidate - self_founded) | (completion & forbidden)
                clause = [
                    proposer.literal(a, False) for a in sorted(needed) if proposer.has_atom(a)
                ]
                clause += [proposer.literal(a) for a in candidate_atoms if a not in completion]
                if not clause:
                    return None
                proposer.add_clause(clause)
    finally:
        search.close()


def supported_atoms(reduced: GroundProgram) -> frozenset[Symbol]:
    """Atoms h of Π|_D with R⁻({h}, Π|_D) ≠ ∅: the head of some rule without h in its positive body.

    A loop L′ of Π|_D has R⁻(L′, Π|_D) ≠ ∅ only if it contains such an atom
    (an external support r of L′ with head h ∈ L′ has h ∉ body⁺(r), so r is an
    external support of the loop {h}); conversely such an {h} is a loop of Π|_D
    with an external support. So "L contains a loop L′ of Π|_D with
    R⁻(L′, Π|_D) ≠ ∅" means "L contains an atom of this set".
    """
    return frozenset(
        atom for rule in reduced.rules for atom in rule.head if atom not in rule.positive
    )


def _conflict(
    instance: ReductionInstance, loop: frozenset[Symbol], anchor: Symbol, reason: str
) -> LoopConflict:
    inner = frozenset([anchor])
    return LoopConflict(loop, inner, tuple(external_supports(inner, instance.reduced)), reason)


def _missing_reduced_loop(
    full_graph: Digraph,
    reduced_graph: Digraph,
    component: frozenset[Symbol],
    anchors: list[Symbol],
    budget: Budget,
) -> frozenset[Symbol] | None:
    """A loop L ⊆ component of G_full, meeting ``anchors``, that is not a loop of G_reduced.

    SAT proposes L (variables x_v) together with a witness that G_reduced[L] is
    not strongly connected: a non-empty proper part A ⊆ L (variables a_v) that no
    arc of G_reduced leaves inside L. Strong connectivity of G_full[L] is
    enforced lazily: when G_full[L] is not strongly connected, each source or
    sink SCC T of it yields the cut "if L meets T and leaves T, L contains one
    of the vertices through which G_full enters or leaves T".
    """
    pool = IDPool()
    inside = {v: pool.id(("in", v)) for v in sorted(component)}
    part = {v: pool.id(("part", v)) for v in sorted(component)}
    rest = {v: pool.id(("rest", v)) for v in sorted(component)}
    clauses: list[list[int]] = []
    for v in sorted(component):
        clauses += [[-part[v], inside[v]], [-rest[v], inside[v]], [-rest[v], -part[v]]]
        clauses.append([rest[v], -inside[v], part[v]])
    clauses.append([part[v] for v in sorted(component)])
    clauses.append([rest[v] for v in sorted(component)])
    clauses.append([inside[h] for h in anchors])
    for u, w in induced(reduced_graph, component).edges:
        if u != w:
            clauses.append([-part[u], -inside[w], part[w]])
    full_sub = induced(full_graph, component)
    with Solver(name=CHECK_SAT_BACKEND, bootstrap_with=clauses) as solver:
        while solve_within(solver, [], budget):
            model = set(solver.get_model())
            loop = frozenset(v for v in component if inside[v] in model)
            if is_strongly_connected(full_sub.subgraph(loop)):
                return loop
            sources, sinks = source_and_sink_components(full_sub, loop)
            for side in sinks:
                doors = {w for t in side for w in full_sub.successors(t)} - side
                _add_cut(solver, pool, inside, component, side, doors)
            for side in sources:
                doors = {w for t in side for w in full_sub.predecessors(t)} - side
                _add_cut(solver, pool, inside, component, side, doors)
    return None


def _add_cut(
    solver: Solver,
    pool: IDPool,
    inside: dict[Symbol, int],
    component: frozenset[Symbol],
    side: frozenset[Symbol],
    doors: set[Symbol],
) -> None:
    leaves = pool.id()
    for y in sorted(component - side):
        solver.add_clause([-inside[y], leaves])
    door_literals = [inside[w] for w in sorted(doors)]
    for t in sorted(side):
        solver.add_clause([-inside[t], -leaves, *door_literals])


def _cycle_through(graph: Digraph, first: Symbol, second: Symbol) -> frozenset[Symbol]:
    """The atoms of a shortest closed walk through two atoms of one SCC (a loop)."""
    import networkx as nx  # only when a witness is built: networkx is slow to import

    digraph = graph.to_networkx() if isinstance(graph, DependencyGraph) else graph
    there = nx.shortest_path(digraph, first, second)
    back = nx.shortest_path(digraph, second, first)
    return frozenset(there) | frozenset(back)


def find_loop_conflict(instance: ReductionInstance, budget: Budget) -> LoopConflict | None:
    """Loops L, L′ breaking condition 2, or ``None`` when it holds.

    Only loops inside one non-trivial SCC C of G_Π can matter (singletons of
    Π|_D's atoms are loops of Π|_D). If C meets :func:`supported_atoms` and
    either mentions an atom Π|_D lacks or is not strongly connected in the graph
    of Π|_D, a loop inside C is the witness (a shortest cycle through the
    supported atom and a missing one, or C itself). If every arc of G_Π inside C is an arc
    of Π|_D's graph, no L ⊆ C can be a loop of Π but not of Π|_D. Otherwise a
    SAT search (:func:`_missing_reduced_loop`) decides the component.
    """
    full_graph, reduced_graph = instance.full_graph, instance.reduced_graph
    reduced_atoms = frozenset(instance.reduced.atoms)
    supported = supported_atoms(instance.reduced)
    for component in strongly_connected_components(full_graph):
        if not is_nontrivial(full_graph, component):
            continue
        anchors = sorted(component & supported)
        if not anchors:
            continue
        absent = sorted(component - reduced_atoms)
        if absent:
            loop = _cycle_through(induced(full_graph, component), anchors[0], absent[0])
            reason = f"Π|_D does not mention {absent[0]}"
            return _conflict(instance, loop, anchors[0], reason)
        if not is_loop(reduced_graph, component):
            reason = "its subgraph in the dependency graph of Π|_D is not strongly connected"
            return _conflict(instance, component, anchors[0], reason)
        inner_arcs = induced(full_graph, component).edges
        if all(reduced_graph.has_edge(u, w) for u, w in inner_arcs):
            continue
        missing = _missing_reduced_loop(full_graph, reduced_graph, component, anchors, budget)
        if missing is not None:
            anchor = min(missing & supported)
            reason = "its subgraph in the dependency graph of Π|_D is not strongly connected"
            return _conflict(instance, missing, anchor, reason)
    return None


WHOLE_UNIVERSE = (
    "D = HU(Π), so Π|_D is Π|_HU(Π): I′ = ∅ completes every answer set of Π|_D (condition 1), "
    "and the two programs have the same loops (condition 2)."
)
"""The explanation of the verdict when D = HU(Π), decided without a search."""

SCOPE_PROPERTIES = {
    ExtensionScope.ANY: Property.LOOP_ADMISSIBLE,
    ExtensionScope.GUARDED: Property.LOOP_ADMISSIBLE_GUARDED,
    ExtensionScope.FRESH: Property.LOOP_ADMISSIBLE_FRESH,
}

_SCOPE_WORDS = {
    ExtensionScope.ANY: "",
    ExtensionScope.GUARDED: " avoiding the atoms under 'not' in Π|_D",
    ExtensionScope.FRESH: " made of atoms that Π|_D does not mention",
}


def _explain(scope: ExtensionScope) -> Callable[[Witness], str]:
    def explain(witness: Witness) -> str:
        if isinstance(witness, LoopConflict):
            return (
                "Condition 2 fails: L is a loop of Π|_HU(Π) but not of Π|_D, and it contains "
                "the loop L′ of Π|_D, which has an external support in Π|_D."
            )
        return (
            "Condition 1 fails: for this answer set I_D of Π|_D no interpretation I′"
            f"{_SCOPE_WORDS[scope]} makes I_D ∪ I′ satisfy the rules of Π|_HU(Π) and the loop "
            "formulas of the loops inside I′."
        )

    return explain


def decide_loop_admissible(
    instance: ReductionInstance, budget: Budget, scope: ExtensionScope = ExtensionScope.ANY
) -> PropertyResult:
    """The verdict on loop-admissibility (or a stricter variant, by ``scope``).

    Condition 2 (graphs and SAT, usually cheap) is decided first; condition 1
    only when condition 2 holds. When D = HU(Π) nothing is searched: Π|_D is then
    Π|_HU(Π) itself, so I′ = ∅ completes every answer set (condition 1, in every
    scope) and the two programs have the same loops (condition 2). The search is
    checked to agree on that case (``tests/test_reductions_properties.py``).
    """
    if instance.domain == instance.universe:
        return decide(
            SCOPE_PROPERTIES[scope], budget, lambda: None, WHOLE_UNIVERSE, _explain(scope)
        )

    progress = SearchProgress()

    def search() -> Witness | None:
        conflict = find_loop_conflict(instance, budget)
        if conflict is not None:
            return conflict
        return find_uncompletable_answer_set(instance, budget, scope, progress)

    def holds() -> str:
        if progress.candidates == 0:
            return "Condition 2 holds, and condition 1 holds vacuously: Π|_D has no answer set."
        return (
            "Both conditions hold: every answer set of Π|_D has an interpretation I′"
            f"{_SCOPE_WORDS[scope]} as condition 1 demands, and no loop of Π|_HU(Π) outside "
            "Π|_D's loops contains an externally supported loop of Π|_D."
        )

    return decide(
        SCOPE_PROPERTIES[scope],
        budget,
        search,
        holds,
        _explain(scope),
    )
