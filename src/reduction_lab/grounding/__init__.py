"""Grounding a program over a set of constants: the paper's Π|_D.

Section "Answer Set Programming with Variables" defines, for a rule r and a set
of constants 𝒟, ``r|_𝒟 = { rσ | σ is a complete variable assignment for r over 𝒟 }``
and ``Π|_𝒟 = ⋃_{r∈Π} r|_𝒟``. Two modes compute it, both through clingo:

``exact``
    The definition read literally. Every rule is instantiated with every
    assignment of its variables to constants of D (including variables that are
    local to a choice element); built-in comparisons and arithmetic are
    evaluated by clingo, and an instance is kept iff its comparisons hold.
    Rules without variables are kept as they are, even when they mention
    constants outside D. Positive and negative body atoms are *not* consulted:
    an instance whose body can never hold is still a rule of Π|_D.

``clingo``
    clingo's own (intelligent) grounding of Π with every variable guarded by D
    (``X`` may only take a value whose constants lie in D). clingo instantiates
    a rule only where its positive body atoms are possibly derivable and its
    negative body atoms are not facts, so Π|_D in this mode is a subset of the
    exact one with the same answer sets; bodies are kept whole (clingo's removal
    of fact atoms from bodies is not applied), so dependency arcs to facts stay.

Both modes follow the same mechanics: each rule ``r_i`` is compiled into a meta
rule ``__rl_i(i, σ) :- guards, ...`` whose instances are exactly the kept
assignments σ, and a record ``__rl_r(i, σ, head, pos, neg, bounds)`` whose
arguments clingo evaluates (arithmetic, intervals, ``#const``); the engine never
evaluates a term itself (a normal rule or constraint has the one flat record
``__rl_n(i, head, pos…, neg…) :- guards, ...`` instead, see
:mod:`~reduction_lab.grounding.compile`). An instance whose terms are undefined
(``a+1``) is dropped, as clingo drops it. The records are read back over atoms
numbered once (:mod:`reduction_lab.atom_table`).

Details that matter for the theory (see ``docs/definitions.md``):

* intervals and pools are syntactic sugar: ``p(1..3).`` is three rules in both
  modes, whatever D is; an interval's values need not be in D;
* a choice element's condition must be decided at grounding time (its atoms
  are facts or underivable, as for domain predicates); elements whose condition
  holds are kept and the condition is dropped;
* classical negation ``-p`` is an atom of its own and every pair ``p``, ``-p``
  of atoms of the ground program gets the constraint ``:- p, -p.``;
* anonymous variables ``_`` are ordinary variables, except in negative literals,
  where clingo's projection semantics differs from instantiation and they are refused.

An *extended* program (one using a construct of :data:`reduction_lab.syntax.TRANSLATED`:
aggregates, conditional literals, disjunction, ...) has no Π|_D in the paper's sense: it
is grounded by clingo over the universe clingo reaches and translated into normal and
choice rules (:mod:`reduction_lab.grounding.translate`); ``exact`` mode and a domain D
are refused for it, with the reason.

>>> from reduction_lab.syntax import parse_program
>>> from clingo import Function
>>> program = parse_program("f(a). f(b). g(a,b). :- g(X,Y), f(X), f(Y).")
>>> print(ground(program, [Function("a")]).text(), end="")
f(a).
f(b).
g(a,b).
:- f(a), g(a,a).
"""

from __future__ import annotations

import weakref
from collections.abc import Iterable
from dataclasses import replace

import clingo
from clingo import Symbol

from reduction_lab.bulk import collector_paused
from reduction_lab.errors import (
    GroundingLimitError,
    ReductionLabError,
    UnsupportedConstructError,
)
from reduction_lab.ground_program import GroundingMode, GroundProgram
from reduction_lab.grounding.compile import (
    DomainContext,
    atom_record,
    atom_term,
    callback_guard,
    const_names_clash,
    domain_guard,
    guarded_rule,
    is_function_free,
    meta_rules,
    no_guard,
)
from reduction_lab.grounding.decode import decode_atom, identity, read_rules
from reduction_lab.grounding.estimate import RuleSize, check_estimate, rule_sizes, total_estimate
from reduction_lab.grounding.plan import RulePlan, plan_rule
from reduction_lab.grounding.translate import BASE, Assignment, ExternalValue, Part, translate
from reduction_lab.limits import (
    DEFAULT_MAX_GROUND_RULES,
    STATEMENTS_PER_RULE,
    StatementLimit,
    StatementLimitPassed,
)
from reduction_lab.syntax import Program
from reduction_lab.universe import program_universe

__all__ = [
    "BASE",
    "DEFAULT_MAX_GROUND_RULES",
    "Assignment",
    "ExternalValue",
    "Part",
    "check_intervals",
    "ground",
]

EXTENDED_EXACT = (
    "{constructs} is not supported in exact mode, which reads the paper's r|_D literally, "
    "defined for normal and choice rules only: use --mode clingo, which grounds it with "
    "clingo and translates it into normal and choice rules (docs/definitions.md)"
)
EXTENDED_DOMAIN = (
    "{constructs} is not supported with a domain D, which restricts the paper's Π|_D, "
    "defined for normal and choice rules only: the program is grounded over the universe "
    "clingo reaches (leave out --domain)"
)
SHOW_IGNORED = (
    "#show: not applied, the program is inside the fragment and grounded as Π|_D: every "
    "atom is printed (docs/definitions.md)"
)
NO_PART = "the program has no part '#program {name}' with {arity} parameter(s)"

_PREPARED: weakref.WeakKeyDictionary[Program, tuple[list[RulePlan], list[RuleSize]]] = (
    weakref.WeakKeyDictionary()
)
"""Each program's rule plans and interval sizes, computed once however many times the
program is checked and grounded (the CLI checks the intervals before HU(Π), then grounds
over HU(Π) and over D)."""


def _prepared(program: Program) -> tuple[list[RulePlan], list[RuleSize]]:
    found = _PREPARED.get(program)
    if found is None:
        plans = [plan_rule(index, rule) for index, rule in enumerate(program.rules)]
        found = plans, rule_sizes(program, plans)
        _PREPARED[program] = found
    return found


def check_intervals(program: Program, max_rules: int = DEFAULT_MAX_GROUND_RULES) -> None:
    """Refuse, with :class:`GroundingLimitError`, a program whose intervals alone give more
    than ``max_rules`` rule instances; cheap, and to be called before HU(Π) is computed
    (which expands every ground interval). An extended program is not sized here: clingo
    grounds it, under the same limit."""
    if program.extended:
        return
    check_estimate(*_prepared(program), max_rules)


def ground(
    program: Program,
    domain: Iterable[Symbol] | None = None,
    mode: GroundingMode = GroundingMode.EXACT,
    max_rules: int = DEFAULT_MAX_GROUND_RULES,
    parts: tuple[Part, ...] = BASE,
    assignments: tuple[Assignment, ...] = (),
) -> GroundProgram:
    """Π|_D for D = ``domain`` (when ``None``, the universe clingo reaches, which is HU(Π)
    for a program whose terms create no values; see :mod:`reduction_lab.universe`).

    Raises :class:`GroundingLimitError` when the ground program would exceed
    ``max_rules`` rules. This is checked before grounding, and before HU(Π) is
    computed, from the estimate of :mod:`reduction_lab.grounding.estimate` (interval
    sizes, and in ``exact`` mode ``|D|^variables``), then again on the rules read back.
    In ``clingo`` mode, which the estimate cannot bound (clingo's recursion may build
    ever larger terms or numbers), clingo's grounding itself is stopped once it has made
    more than :data:`STATEMENTS_PER_RULE` statements per allowed rule (plus |D|), unless
    ``|D|^variables`` already bounds it. An unknown ``mode`` is a :class:`ReductionLabError`
    naming the parameter ``mode``.

    ``parts`` are the ``#program`` parts to ground (default: ``base``); a part other than
    ``base`` makes the program extended; ``assignments`` give its externals values. An
    extended program (``program.extended``) is grounded by
    :func:`~reduction_lab.grounding.translate.translate`, in ``clingo`` mode and without a
    domain only (else an :class:`UnsupportedConstructError` naming the
    parameter ``mode`` or ``domain``, with the reason).
    """
    try:
        mode = GroundingMode(mode)
    except ValueError:
        raise ReductionLabError(
            "unknown grounding mode (exact or clingo)", parameter="mode", value=repr(mode)
        ) from None
    for part in parts:
        known = part.name == "base" or (part.name, len(part.arguments)) in program.parts
        if not known:
            raise ReductionLabError(
                NO_PART.format(name=part.name, arity=len(part.arguments)),
                parameter="part",
                value=str(part),
            )
    if assignments and not program.extended:
        raise ReductionLabError(
            "the program declares no #external atoms", parameter="assign", value=str(assignments[0])
        )
    if program.extended or parts != BASE:
        constructs = program.describe_extensions() or "program parts"
        if mode is GroundingMode.EXACT:
            raise UnsupportedConstructError(
                EXTENDED_EXACT.format(constructs=constructs), parameter="mode", value="exact"
            )
        if domain is not None:
            raise UnsupportedConstructError(
                EXTENDED_DOMAIN.format(constructs=constructs), parameter="domain"
            )
        return translate(program, parts, max_rules, assignments)
    plans, sizes = _prepared(program)
    check_estimate(plans, sizes, max_rules)
    if domain is None:
        constants = program_universe(program, max_rules=max_rules).terms
    else:
        constants = frozenset(domain)
    if mode is GroundingMode.EXACT:
        check_estimate(plans, sizes, max_rules, len(constants))
    needs_facts = mode is GroundingMode.CLINGO or any(
        element.positive or element.negative for plan in plans for element in plan.elements
    )
    lines = [str(definition) for definition in program.definitions]
    lines += [f"__rl_dom({constant})." for constant in sorted(constants)]
    function_free = is_function_free(program)
    if mode is GroundingMode.CLINGO and domain is None:
        guard = no_guard
    else:
        guard = domain_guard if function_free else callback_guard
    if needs_facts:
        lines += [guarded_rule(plan, guard) for plan in plans]
    encode = atom_record if const_names_clash(program) else atom_term
    decode = decode_atom if encode is atom_record else identity
    for plan in plans:
        lines += meta_rules(plan, mode, guard, encode)
    control = clingo.Control(["--warn=none"])
    bounded = function_free and total_estimate(plans, sizes, len(constants)) <= max_rules
    if mode is GroundingMode.CLINGO and not bounded:  # else |D|^variables bounds clingo's work too
        control.register_observer(StatementLimit(STATEMENTS_PER_RULE * max_rules + len(constants)))
    with collector_paused():  # 10^5 acyclic rules: see reduction_lab.bulk
        try:
            control.add("base", [], "\n".join(lines))
            control.ground([("base", [])], context=DomainContext(constants))
        except StatementLimitPassed:
            raise GroundingLimitError(
                f"grounding in clingo mode passed the limit of {max_rules} rules and was stopped "
                f"(more than {STATEMENTS_PER_RULE} ground statements per rule, plus D): a "
                "recursion the estimate cannot bound, through function terms or arithmetic, or "
                "a larger ground program; raise --max-ground-rules"
            ) from None
        except RuntimeError as error:
            raise ReductionLabError(f"clingo could not ground the program: {error}") from None
        numbered = read_rules(control, plans, needs_facts, max_rules, decode)
        result = GroundProgram.from_numbered(numbered, constants, mode)
    return replace(result, notes=(SHOW_IGNORED,)) if program.has_show else result
