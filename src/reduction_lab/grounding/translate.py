"""Extended programs: clingo's grounding, translated into normal and choice rules.

A program outside the fragment (aggregates, conditional literals, disjunction, ``not not``,
``#external``, ``#minimize``, ... : :data:`reduction_lab.syntax.TRANSLATED`) is grounded by
clingo itself, over the universe its grounding reaches, and a :class:`clingo.Observer`
reads the ground program clingo hands to its solver (aspif: rules, weight rules, the
output table, externals, directives). That program is then translated into the rules
:class:`~reduction_lab.ground_program.GroundRule` holds, so that G_Π, the loops, the loop
formulas and the three oracles apply to it unchanged:

* an atom clingo names keeps its name; an atom it does not name (its own auxiliary atoms
  for aggregates, conditions and ``not not``) becomes ``__rl_aux(N)``;
* a normal, choice or constraint rule is kept as it is;
* a weight rule ``h :- L ≤ Σ wᵢ·lᵢ`` (clingo's form of ``#count``/``#sum``/choice bounds,
  weights positive) becomes a *sequential weight counter*: ``c(i, s)`` ("the first i
  literals weigh at least s", for 1 ≤ s ≤ L) with ``c(i, s) :- c(i-1, s)`` and
  ``c(i, s) :- lᵢ, c(i-1, s-wᵢ)`` (just ``lᵢ`` when wᵢ ≥ s), and ``h :- c(n, L)``. The
  counter is monotone in the literals, each ``c`` is defined by rules whose positive
  bodies are the positive literals, so the translation has, for every answer set of the
  weight rule program, exactly one answer set agreeing with it off the counters (the
  standard normalisation of cardinality and weight rules; Bomanson and Janhunen, 2013);
* a disjunctive rule ``a₁ ; … ; aₖ :- B`` is *shifted* to ``aᵢ :- B, not aⱼ (j ≠ i)``,
  which is faithful iff the program is head-cycle-free (Ben-Eliyahu and Dechter, 1994):
  no two atoms of one disjunctive head in one SCC of G_Π; otherwise the program is
  refused (disjunction with head cycles is Σ₂ᴾ-complete, with no polynomial translation
  into normal rules unless the hierarchy collapses);
* an external is what clingo makes of it by default: false (``#external e.``, or
  ``[false]``/``[release]``), a fact (``[true]``) or a free choice ``{e}.`` (``[free]``),
  unless an :class:`Assignment` gives it another of these values;
* ``#minimize``, weak constraints and ``#heuristic`` change which answer sets clingo
  reports or how it searches, not the answer sets: they are noted and ignored (all answer
  sets are listed, as ``clingo --opt-mode=ignore`` lists them); the cost terms are kept
  (:attr:`GroundProgram.costs`), so that the optimal answer sets can be picked out on
  request;
* ``#project`` does not change the answer sets either: its atoms are kept
  (:attr:`GroundProgram.projection`) and "all answer sets" still means every answer set,
  as clingo without ``--project`` lists them; on request (:func:`projected_answer_sets`,
  ``models --project``) the distinct projections A ∩ P onto the ``#project`` atoms P are
  listed instead, one per class of answer sets that agree on P, as ``clingo --project``
  enumerates them;
* the output table (``#show``) is kept as :attr:`GroundProgram.shown`.

>>> from reduction_lab.syntax import parse_program
>>> program = translate(parse_program("{ p(1..2) }. a :- #count { X : p(X) } >= 2."))
>>> print(program.text(), end="")
{ p(1) }.
{ p(2) }.
__rl_aux(c,1,1,1) :- p(1).
__rl_aux(c,1,2,1) :- __rl_aux(c,1,1,1).
__rl_aux(c,1,2,1) :- p(2).
__rl_aux(c,1,2,2) :- p(2), __rl_aux(c,1,1,1).
__rl_aux(3) :- __rl_aux(c,1,2,2).
a :- __rl_aux(3).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from enum import StrEnum

import clingo
from clingo import Function, Number, Symbol, TruthValue, ast

from reduction_lab.bulk import collector_paused
from reduction_lab.dependency_graph import dependency_graph, strongly_connected_components
from reduction_lab.errors import (
    GroundingLimitError,
    ReductionLabError,
    SourceLocation,
    clingo_error_line,
)
from reduction_lab.ground_program import (
    AUXILIARY,
    CostTerm,
    GroundingMode,
    GroundProgram,
    GroundRule,
    ShownSymbol,
    is_auxiliary,
)
from reduction_lab.limits import DEFAULT_MAX_GROUND_RULES
from reduction_lab.syntax import Program
from reduction_lab.unsupported import Construct, refusal

__all__ = [
    "PROJECT_NOTE",
    "Assignment",
    "ExternalValue",
    "Part",
    "projected_answer_sets",
    "translate",
]

PROJECT_NOTE = (
    "#project: every answer set is listed; --project lists their distinct projections "
    "onto the #project atoms instead"
)
"""The note of a program with ``#project`` statements."""


class ExternalValue(StrEnum):
    """The value an external atom is given (``--assign ATOM=VALUE``)."""

    TRUE = "true"
    FALSE = "false"
    FREE = "free"


@dataclass(frozen=True)
class Assignment:
    """``--assign ATOM=VALUE``: an external atom's value, overriding its declaration."""

    atom: Symbol
    value: ExternalValue

    def __str__(self) -> str:
        return f"{self.atom}={self.value}"


_DECLARED = {
    TruthValue.True_: ExternalValue.TRUE,
    TruthValue.Free: ExternalValue.FREE,
    TruthValue.False_: ExternalValue.FALSE,
    TruthValue.Release: ExternalValue.FALSE,
}


@dataclass(frozen=True)
class Part:
    """A ``#program`` part to ground, with its arguments (``step(1)``)."""

    name: str
    arguments: tuple[Symbol, ...] = ()

    def __str__(self) -> str:
        if not self.arguments:
            return self.name
        return f"{self.name}({','.join(map(str, self.arguments))})"


BASE = (Part("base"),)


@dataclass(frozen=True)
class _Rule:
    choice: bool
    head: tuple[int, ...]
    body: tuple[int, ...]


@dataclass(frozen=True)
class _WeightRule:
    choice: bool
    head: tuple[int, ...]
    lower: int
    body: tuple[tuple[int, int], ...]


class _Reader(clingo.Observer):
    """Collects clingo's ground program as it is handed to the solver."""

    def __init__(self, limit: int) -> None:
        self.limit = limit
        self.rules: list[_Rule | _WeightRule] = []
        self.output: list[tuple[Symbol, tuple[int, ...]]] = []
        self.externals: list[tuple[int, TruthValue]] = []
        self.directives: set[str] = set()
        self.costs: list[tuple[int, int, int]] = []
        self.projected: list[int] = []

    def _count(self) -> None:
        if len(self.rules) > self.limit:
            raise _LimitPassed

    def rule(self, choice: bool, head: Sequence[int], body: Sequence[int]) -> None:
        self.rules.append(_Rule(choice, tuple(head), tuple(body)))
        self._count()

    def weight_rule(
        self, choice: bool, head: Sequence[int], lower_bound: int, body: Sequence[tuple[int, int]]
    ) -> None:
        self.rules.append(_WeightRule(choice, tuple(head), lower_bound, tuple(body)))
        self._count()

    def output_atom(self, symbol: Symbol, atom: int) -> None:
        self.output.append((symbol, (atom,) if atom else ()))

    def output_term(self, symbol: Symbol, condition: Sequence[int]) -> None:
        self.output.append((symbol, tuple(condition)))

    def external(self, atom: int, value: TruthValue) -> None:
        self.externals.append((atom, value))

    def minimize(self, priority: int, literals: Sequence[tuple[int, int]]) -> None:
        self.directives.add("#minimize and weak constraints")
        self.costs += [(priority, literal, weight) for literal, weight in literals]

    def heuristic(self, *_args: object) -> None:
        self.directives.add("#heuristic")

    def project(self, atoms: Sequence[int]) -> None:
        self.projected.extend(atoms)


class _LimitPassed(Exception):
    pass


def _auxiliary(*arguments: Symbol) -> Symbol:
    return Function(AUXILIARY, list(arguments))


class _Translation:
    """The translation of one observed ground program into :class:`GroundRule`\\ s."""

    def __init__(self, names: dict[int, Symbol], max_rules: int) -> None:
        self.names = names
        self.max_rules = max_rules
        self.rules: list[GroundRule] = []
        self.disjunctive: list[tuple[Symbol, ...]] = []
        self.counters = 0

    def atom(self, atom: int) -> Symbol:
        name = self.names.get(atom)
        if name is None:
            name = self.names[atom] = _auxiliary(Number(atom))
        return name

    def split(self, body: Iterable[int]) -> tuple[list[Symbol], list[Symbol]]:
        positive: list[Symbol] = []
        negative: list[Symbol] = []
        for literal in body:
            (positive if literal > 0 else negative).append(self.atom(abs(literal)))
        return positive, negative

    def add(self, choice: bool, head: tuple[int, ...], body: Iterable[int]) -> None:
        positive, negative = self.split(body)
        self.add_symbols(choice, [self.atom(a) for a in head], positive, negative)

    def add_symbols(
        self, choice: bool, atoms: list[Symbol], positive: list[Symbol], negative: list[Symbol]
    ) -> None:
        if choice:
            self.rules.append(GroundRule.choice_rule(atoms, positive, negative))
        elif not atoms:
            self.rules.append(GroundRule.constraint(positive, negative))
        elif len(atoms) == 1:
            self.rules.append(GroundRule.normal(atoms[0], positive, negative))
        else:
            self.disjunctive.append(tuple(atoms))
            for chosen in atoms:
                others = [a for a in atoms if a != chosen]
                self.rules.append(GroundRule.normal(chosen, positive, [*negative, *others]))

    def add_weight_rule(self, rule: _WeightRule) -> None:
        """``head :- lower ≤ Σ wᵢ lᵢ`` through a sequential weight counter."""
        body = [(literal, weight) for literal, weight in rule.body if weight > 0]
        if rule.lower <= 0:
            self.add(rule.choice, rule.head, ())
            return
        if sum(weight for _, weight in body) < rule.lower:
            return  # the body never holds
        if len(body) * rule.lower > self.max_rules:
            raise GroundingLimitError(
                f"the weight counter of a ground aggregate needs {len(body) * rule.lower} "
                f"atoms (bound {rule.lower}, {len(body)} elements), past the limit of "
                f"{self.max_rules}; raise --max-ground-rules"
            )
        self.counters += 1
        number = Number(self.counters)

        def counter(index: int, at_least: int) -> Symbol:
            return _auxiliary(Function("c"), number, Number(index), Number(at_least))

        reached = 0  # the largest sum the first i literals can weigh, capped at the bound
        for index, (literal, weight) in enumerate(body, start=1):
            positive, negative = self.split([literal])
            for at_least in range(1, min(reached + weight, rule.lower) + 1):
                head = counter(index, at_least)
                if at_least <= reached:
                    self.rules.append(GroundRule.normal(head, [counter(index - 1, at_least)]))
                rest = at_least - weight
                earlier = [counter(index - 1, rest)] if rest > 0 else []
                self.rules.append(GroundRule.normal(head, [*positive, *earlier], negative))
            reached = min(reached + weight, rule.lower)
        final = counter(len(body), rule.lower)
        self.add_symbols(rule.choice, [self.atom(a) for a in rule.head], [final], [])


def _check_head_cycle_free(program: GroundProgram, disjunctive: list[tuple[Symbol, ...]]) -> None:
    """Refuse a program whose shifted disjunctive heads share an SCC of G_Π."""
    if not disjunctive:
        return
    component_of: dict[Symbol, int] = {}
    for number, component in enumerate(strongly_connected_components(dependency_graph(program))):
        for atom in component:
            component_of[atom] = number
    for head in disjunctive:
        seen: dict[int, Symbol] = {}
        for atom in head:
            number = component_of.get(atom, -1)
            if number >= 0 and number in seen:
                raise _HeadCycle(seen[number], atom)
            seen[number] = atom


class _HeadCycle(Exception):
    def __init__(self, first: Symbol, second: Symbol) -> None:
        super().__init__(f"{first}, {second}")
        self.atoms = (first, second)


def _location(program: Program, construct: Construct) -> SourceLocation | None:
    return next((where for found, where in program.extensions if found is construct), None)


def translate(
    program: Program,
    parts: Sequence[Part] = BASE,
    max_rules: int = DEFAULT_MAX_GROUND_RULES,
    assignments: Sequence[Assignment] = (),
) -> GroundProgram:
    """clingo's grounding of ``program`` (the ``parts`` given), translated into normal and
    choice rules with auxiliary atoms ``__rl_aux(...)`` (see the module's description).

    Raises :class:`GroundingLimitError` past ``max_rules`` ground statements, and an
    :class:`~reduction_lab.errors.UnsupportedConstructError` for a disjunctive program that
    is not head-cycle-free. ``assignments`` give external atoms a value other than their
    declaration's (an atom that is not an external of the ground program is a
    :class:`ReductionLabError` naming the parameter ``assign``).
    """
    with collector_paused():  # 10^5 acyclic rules: see reduction_lab.bulk
        return _translated(program, parts, max_rules, assignments)


def _translated(
    program: Program, parts: Sequence[Part], max_rules: int, assignments: Sequence[Assignment]
) -> GroundProgram:
    """:func:`translate` with the collector paused."""
    messages: list[str] = []
    control = clingo.Control(["--warn=none"], logger=lambda _code, text: messages.append(text))
    reader = _Reader(max_rules)
    control.register_observer(reader)
    try:
        with ast.ProgramBuilder(control) as builder:
            for statement in program.statements or (*program.definitions, *program.rules):
                builder.add(statement)
        control.ground([(part.name, list(part.arguments)) for part in parts])
    except _LimitPassed:
        raise GroundingLimitError(
            f"clingo's grounding passed the limit of {max_rules} ground statements and was "
            "stopped; raise --max-ground-rules"
        ) from None
    except RuntimeError as error:
        line = clingo_error_line(messages, f"clingo could not ground the program: {error}")
        raise ReductionLabError(line) from None
    names: dict[int, Symbol] = {}
    for symbolic in control.symbolic_atoms:
        if is_auxiliary(symbolic.symbol):
            raise ReductionLabError(
                f"the predicate {AUXILIARY} is reserved for the translation's auxiliary "
                f"atoms; rename it (atom {symbolic.symbol})",
                program.extensions[0][1] if program.extensions else None,
            )
        names.setdefault(symbolic.literal, symbolic.symbol)
    translation = _Translation(names, max_rules)
    for rule in reader.rules:
        if isinstance(rule, _Rule):
            translation.add(rule.choice, rule.head, rule.body)
        else:
            translation.add_weight_rule(rule)
    values = {translation.atom(atom): _DECLARED[value] for atom, value in reader.externals}
    for assignment in assignments:
        if assignment.atom not in values:
            raise ReductionLabError(
                "not an external atom of the ground program (declare it with #external)",
                parameter="assign",
                value=str(assignment),
            )
        values[assignment.atom] = assignment.value
    for atom, chosen in values.items():
        if chosen is ExternalValue.TRUE:
            translation.rules.append(GroundRule.normal(atom))
        elif chosen is ExternalValue.FREE:
            translation.rules.append(GroundRule.choice_rule([atom]))
    shown = []
    for symbol, condition in reader.output:
        positive, negative = translation.split(condition)
        shown.append(ShownSymbol(symbol, tuple(positive), tuple(negative)))
    if len(translation.rules) > max_rules:
        raise GroundingLimitError(
            f"the translation has {len(translation.rules)} rules, past the limit of "
            f"{max_rules}; raise --max-ground-rules"
        )
    notes = tuple(
        f"{directive}: ignored (it does not change the answer sets; all are listed)"
        for directive in sorted(reader.directives)
    )
    if reader.projected:
        notes += (PROJECT_NOTE,)
    result = GroundProgram(
        tuple(dict.fromkeys(translation.rules)),
        frozenset(),
        GroundingMode.CLINGO,
        translated=True,
        shown=tuple(shown),
        notes=notes,
        costs=tuple(
            CostTerm(priority, translation.atom(abs(literal)), literal > 0, weight)
            for priority, literal, weight in reader.costs
        ),
        projection=frozenset(translation.atom(atom) for atom in reader.projected)
        if reader.projected
        else None,
    )
    try:
        _check_head_cycle_free(result, translation.disjunctive)
    except _HeadCycle as cycle:
        first, second = cycle.atoms
        raise refusal(
            Construct.DISJUNCTION,
            _location(program, Construct.DISJUNCTION),
            f"disjunctive head with a head cycle ({first} and {second} of one head share a loop)",
        ) from None
    return result


def projected_answer_sets(
    program: GroundProgram, answers: Iterable[Iterable[Symbol]]
) -> list[list[Symbol]]:
    """The distinct projections A ∩ P of the answer sets onto the ``#project`` atoms P, in
    a canonical order: what ``clingo --project`` enumerates, one per class of answer sets
    that agree on P (clingo prints the ``#show`` atoms of one member of each class; both
    print alike when the shown atoms are among P). A program without ``#project`` is a
    :class:`ReductionLabError` naming the flag ``--project``."""
    if program.projection is None:
        raise ReductionLabError(
            "the program has no #project statement to project onto", parameter="project"
        )
    chosen = program.projection
    distinct = {tuple(sorted(atom for atom in answer if atom in chosen)) for answer in answers}
    return [list(projection) for projection in sorted(distinct)]
