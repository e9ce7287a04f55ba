"""Deciding claims on every input of a scope (the small-scope hypothesis), with the
random engine's result type.

:func:`run_exhaustive` runs each claim's ``check`` (through
:meth:`~reduction_lab.theory.base.Claim.evaluate`, unchanged) on every input of a
:class:`~reduction_lab.generators.scopes.Scope`, one per isomorphism class, in the
order of :mod:`~reduction_lab.generators.enumeration` (fewest rules, then atoms, then
|D|), and returns a :class:`~reduction_lab.theory.report.ClaimResult` per claim whose
:class:`~reduction_lab.theory.verdicts.Coverage` is ``Mode.EXHAUSTIVE``: the table, the
JSON and :func:`~reduction_lab.theory.report.exit_status` are the random engine's.
What a claim is about decides what is enumerated (:func:`input_kind`):

* a claim about (Π, D) (the paper's Definitions 1 to 5, a user's
  :func:`~reduction_lab.theory.custom.program_claim`) runs on every pair D ⊆ HU(Π) of
  every program (:func:`~reduction_lab.generators.enumeration.pair_numbers`);
* a claim about a program alone (Theorem 1, :mod:`~reduction_lab.theory.lin_zhao`) runs
  on every program (:func:`~reduction_lab.generators.enumeration.program_numbers`);
* a claim about a 3-CNF formula (the coNP-hardness reduction) runs on every formula of
  a ``cnf-*`` scope (:mod:`~reduction_lab.generators.enumerate_cnf`), and a claim about a
  planning problem (Properties 1 and 2) on every problem of a ``plan-*`` scope
  (:mod:`~reduction_lab.generators.enumerate_planning`);
* a claim about the one program Π′ of the paper, or about an input of another type, is
  :class:`NotEnumerable`, with the reason; so is a claim whose inputs are not those the
  given scope enumerates (:func:`split`).

A claim's verdict says what was covered: ``holds (exhaustive, scope S: N programs / M
pairs)``; the first counterexample met, which is a smallest one of the scope since every
input before it held (:attr:`ClaimResult.proof` is the command whose run on the scope with
one rule fewer shows that nothing smaller exists); or ``unknown`` when the time limit
cut the run first. A scope with more inputs than ``max_pairs`` is refused
(:class:`ScopeTooLarge`) before any claim is run.

>>> from reduction_lab.generators.scopes import SCOPES
>>> [result] = run_exhaustive(["definitions"], SCOPES["tiny"])
>>> result.verdict_text
'holds (exhaustive, scope tiny: 140 programs / 212 pairs)'
>>> [first] = run_exhaustive(["lin-zhao"], SCOPES["tiny"])
>>> first.verdict_text
'holds (exhaustive, scope tiny: 140 programs)'
>>> input_kind(get_claim("conp-reduction"))
<Inputs.FORMULAS: 'formulas'>
>>> [skipped] = split(["conp-reduction"], SCOPES["tiny"])[1]
>>> skipped.name, skipped.reason[:51]
('conp-reduction', 'its input is a 3-CNF formula, not a program of the ')
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, fields
from enum import StrEnum
from functools import partial
from itertools import islice
from typing import Any

from clingo import Symbol

from reduction_lab.generators.domains import ProgramWithDomain
from reduction_lab.generators.enumerate_cnf import (
    CNF_SCOPES,
    CnfScope,
    formula_numbers,
    formula_size,
)
from reduction_lab.generators.enumerate_planning import (
    PLAN_SCOPES,
    PlanScope,
    problem_numbers,
    problem_size,
)
from reduction_lab.generators.enumeration import (
    Pair,
    estimate_programs,
    pair_numbers,
    program_numbers,
    spec_of,
)
from reduction_lab.generators.isomorphism import Alphabet
from reduction_lab.generators.planning import PlanningProblem
from reduction_lab.generators.sat_reduction import Formula
from reduction_lab.generators.scopes import SCOPES, AnyScope, Scope, parse_any_scope
from reduction_lab.generators.specs import ProgramSpec
from reduction_lab.ground_program import GroundingMode, GroundProgram
from reduction_lab.grounding import ground
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.reductions.instance import ReductionInstance
from reduction_lab.syntax import Program
from reduction_lab.theory.base import DEFAULT_MAX_RULES, Claim
from reduction_lab.theory.claims import get_claim
from reduction_lab.theory.common import PROGRAM_DOMAIN_FAMILY, Case
from reduction_lab.theory.exhaustive_loop import Tally, decide_all, smallest_text
from reduction_lab.theory.report import ClaimResult
from reduction_lab.theory.verdicts import Coverage, Mode, Unit

DEFAULT_MAX_PAIRS = 100_000
"""The default budget: a scope with more inputs (pairs, or programs) is refused."""
COMMAND = "reduction-lab verify"


class ScopeTooLarge(ValueError):
    """The scope has more inputs than the budget (nothing was run)."""


class Inputs(StrEnum):
    """What an enumerable claim is about."""

    PAIRS = "pairs"
    """A program Π and a set D ⊆ HU(Π) (a :class:`ProgramWithDomain`)."""
    PROGRAMS = "programs"
    """A program alone (a :class:`~reduction_lab.generators.specs.ProgramSpec`)."""
    FORMULAS = "formulas"
    """A CNF formula (a :class:`~reduction_lab.generators.sat_reduction.Formula`)."""
    PROBLEMS = "problems"
    """A planning problem (a :class:`~reduction_lab.generators.planning.PlanningProblem`)."""


INPUT_TEXT = {
    Inputs.PAIRS: "a program of the fragment with a domain",
    Inputs.PROGRAMS: "a program of the fragment",
    Inputs.FORMULAS: "a 3-CNF formula",
    Inputs.PROBLEMS: "a planning problem",
}


def scope_inputs(scope: AnyScope) -> tuple[Inputs, ...]:
    """What a scope enumerates."""
    if isinstance(scope, CnfScope):
        return (Inputs.FORMULAS,)
    if isinstance(scope, PlanScope):
        return (Inputs.PROBLEMS,)
    return (Inputs.PAIRS, Inputs.PROGRAMS)


def _scopes_of(kind: Inputs) -> str:
    if kind is Inputs.FORMULAS:
        return ", ".join(CNF_SCOPES)
    return ", ".join(PLAN_SCOPES if kind is Inputs.PROBLEMS else SCOPES)


@dataclass(frozen=True)
class NotEnumerable:
    """A claim whose input no scope enumerates, and why (``verify --scope`` lists it
    apart: it has no verdict, and does not change the exit status)."""

    name: str
    reason: str

    def text(self) -> str:
        return f"{self.name}: not enumerable: {self.reason}"

    def to_json(self) -> dict[str, object]:
        return {"name": self.name, "reason": self.reason}


INPUT_NAMES = {"Formula": "a 3-CNF formula", "PlanningProblem": "a planning problem"}


def input_kind(claim: Claim) -> Inputs | NotEnumerable:
    """What a scope enumerates for ``claim``: told by its family, else by the type of the
    input its sampler draws (one sample is drawn to see it)."""
    if claim.fixed:
        return NotEnumerable(claim.name, "it is about one fixed input, which runs once")
    if claim.family == PROGRAM_DOMAIN_FAMILY:
        return Inputs.PAIRS
    try:
        drawn: object = claim.sample(0, DEFAULT_MAX_RULES)
    except Exception as error:  # the sampler is the claim's: say why it cannot be told
        return NotEnumerable(claim.name, f"its sampler raised {type(error).__name__}: {error}")
    if isinstance(drawn, ProgramWithDomain):
        return Inputs.PAIRS
    if isinstance(drawn, ProgramSpec):
        return Inputs.PROGRAMS
    if isinstance(drawn, Formula):
        return Inputs.FORMULAS
    if isinstance(drawn, PlanningProblem):
        return Inputs.PROBLEMS
    kind = type(drawn).__name__
    return NotEnumerable(
        claim.name,
        f"its input is {INPUT_NAMES.get(kind, 'a ' + kind)}, not a program of the fragment",
    )


def fit(claim: Claim, scope: AnyScope) -> Inputs | NotEnumerable:
    """What ``scope`` enumerates for ``claim``, or why it enumerates nothing for it (its
    input is not enumerable, or is of another type than the scope's)."""
    kind = input_kind(claim)
    accepted = scope_inputs(scope)
    if isinstance(kind, NotEnumerable) or kind in accepted:
        return kind
    unit = Inputs.PROGRAMS if Inputs.PROGRAMS in accepted else accepted[0]
    reason = (
        f"its input is {INPUT_TEXT[kind]}, not {INPUT_TEXT[unit]} "
        f"(scopes {_scopes_of(kind)} enumerate {kind})"
    )
    return NotEnumerable(claim.name, reason)


def split(
    claims: Sequence[str | Claim], scope: AnyScope | None = None
) -> tuple[list[tuple[Claim, Inputs]], list[NotEnumerable]]:
    """The claims ``scope`` enumerates (with their inputs) and the others, in order
    (``None``: a scope of programs)."""
    where: AnyScope = SCOPES["tiny"] if scope is None else scope
    chosen = [c if isinstance(c, Claim) else get_claim(c) for c in claims]
    kinds = [(claim, fit(claim, where)) for claim in chosen]
    runnable = [(c, k) for c, k in kinds if isinstance(k, Inputs)]
    return runnable, [k for _c, k in kinds if isinstance(k, NotEnumerable)]


def check_budget(scope: Scope, max_pairs: int | None) -> None:
    """Refuse a scope whose lower-bound estimate of programs exceeds ``max_pairs``
    (without enumerating it)."""
    estimate = estimate_programs(scope)
    if max_pairs is not None and estimate > max_pairs:
        raise ScopeTooLarge(
            f"scope {scope.name} has at least {estimate} programs up to isomorphism, "
            f"more than the budget of {max_pairs} (raise --max-pairs or pick a smaller scope)"
        )


def _numbers(scope: AnyScope, what: Inputs) -> Iterator[Any]:
    if isinstance(scope, CnfScope):
        return formula_numbers(scope)
    if isinstance(scope, PlanScope):
        return problem_numbers(scope)
    return pair_numbers(scope) if what is Inputs.PAIRS else program_numbers(scope)


def _listed(scope: AnyScope, what: Inputs, max_pairs: int | None) -> list[Any]:
    numbers = _numbers(scope, what)
    listed = list(numbers if max_pairs is None else islice(numbers, max_pairs + 1))
    if max_pairs is not None and len(listed) > max_pairs:
        raise ScopeTooLarge(
            f"scope {scope.name} has more than {max_pairs} {what} up to isomorphism "
            "(raise --max-pairs or pick a smaller scope)"
        )
    return listed


Shared = dict[str, tuple[Program, frozenset[Symbol], GroundProgram]]


def prime(sample: ProgramWithDomain, shared: Shared) -> Case:
    """The claims' :class:`~reduction_lab.theory.common.Case` of a pair, with Π parsed and
    Π|_HU(Π) ground once per program (``shared``) rather than once per D: the instance
    :attr:`Case.instance` would build, Π|_D ground in ``exact`` mode as there."""
    case = Case.of(sample)
    if "instance" not in case.__dict__:
        text = sample.spec.text()
        if text not in shared:
            program = case.program
            shared[text] = (
                program,
                herbrand_universe(program),
                ground(program, None, GroundingMode.EXACT),
            )
        program, universe, full = shared[text]
        reduced = (
            full
            if sample.domain == universe
            else ground(program, sample.domain, GroundingMode.EXACT)
        )
        case.__dict__["program"] = program
        case.__dict__["instance"] = ReductionInstance(
            program, sample.domain, universe, GroundingMode.EXACT, full, reduced
        )
    return case


def _program_size(alphabet: Alphabet, program: tuple[int, ...]) -> tuple[int, int]:
    return (len(program), sum(alphabet.atoms(i) for i in program))


def _pair_size(pair: Pair) -> tuple[int, int, int]:
    return (pair.rules, pair.atoms, len(pair.domain))


def _pair_maker(alphabet: Alphabet) -> Callable[[Pair], ProgramWithDomain]:
    """The claims' input of a pair, primed (:func:`prime`); the ground programs are kept
    for the current (rules, atoms) bucket only, which holds all the pairs of a program."""
    shared: Shared = {}
    bucket = [(-1, -1)]

    def make(pair: Pair) -> ProgramWithDomain:
        if (pair.rules, pair.atoms) != bucket[0]:
            bucket[0] = (pair.rules, pair.atoms)
            shared.clear()
        sample = pair.sample(alphabet)
        prime(sample, shared)
        return sample

    return make


FIRST_BOUND = {Scope: "total", CnfScope: "clauses", PlanScope: "horizon"}
"""The bound of each kind of scope on the first component of its order: rules in all,
clauses, the horizon."""


def proof_scope(scope: AnyScope, first: int) -> str | None:
    """The scope ``S,total=k-1`` (``clauses=``, ``horizon=`` for formulas and planning
    problems: :data:`FIRST_BOUND`) whose exhaustive run shows that no counterexample of
    ``scope`` is smaller than one whose size begins with ``first``, as ``--scope`` takes
    it (``None``: nothing smaller exists, or ``scope``'s name does not parse back to it)."""
    if first == 0:
        return None
    bound = FIRST_BOUND[type(scope)]
    base = ",".join(part for part in scope.name.split(",") if not part.startswith(f"{bound}="))
    text = f"{base},{bound}={first - 1}"
    try:
        parsed = parse_any_scope(text)
    except ValueError:
        return None
    below = scope.with_(**{bound: first - 1})
    same = type(parsed) is type(below) and all(
        getattr(parsed, f.name) == getattr(below, f.name) for f in fields(below) if f.name != "name"
    )
    return text if same else None


def run_exhaustive(
    claims: Sequence[str | Claim],
    scope: AnyScope,
    max_pairs: int | None = DEFAULT_MAX_PAIRS,
    time_limit: float | None = None,
    command: str = COMMAND,
) -> list[ClaimResult]:
    """Decide each claim (registry names or :class:`Claim` objects) on every input of
    ``scope`` (see the module docstring), in the order of ``claims``.

    Raises :class:`ScopeTooLarge` before running anything when the scope has more
    inputs than ``max_pairs`` (``None``: no bound), and :class:`ValueError` for a claim
    that is :class:`NotEnumerable` (:func:`split` sorts them out first). ``time_limit``
    seconds bound the whole run, enumeration included: the claims not settled by then
    are ``unknown``. ``command`` prefixes :attr:`ClaimResult.proof` (a user's claims need
    their ``--claim-module``).
    """
    runnable, skipped = split(claims, scope)
    if skipped:
        raise ValueError(skipped[0].text())
    if isinstance(scope, Scope):
        check_budget(scope, max_pairs)
    start = time.perf_counter()
    deadline = None if time_limit is None else start + time_limit
    tallies = {claim.name: Tally(claim) for claim, _kind in runnable}
    alphabet = Alphabet.of(scope) if isinstance(scope, Scope) else None
    planned: dict[Inputs, tuple[int, int]] = {}
    for what in Inputs:
        group = [tallies[c.name] for c, kind in runnable if kind is what]
        if not group:
            continue
        inputs = _listed(scope, what, max_pairs)
        programs = len(inputs)
        if isinstance(scope, CnfScope):
            decide_all(group, inputs, lambda f: f, formula_size, "formula", deadline)
        elif isinstance(scope, PlanScope):
            decide_all(group, inputs, lambda p: p, problem_size, "problem", deadline)
        elif what is Inputs.PAIRS and alphabet is not None:
            programs = len({pair.program for pair in inputs})
            decide_all(group, inputs, _pair_maker(alphabet), _pair_size, "pair", deadline)
        elif alphabet is not None:
            decide_all(
                group,
                inputs,
                partial(spec_of, alphabet),
                partial(_program_size, alphabet),
                "program",
                deadline,
            )
        planned[what] = (len(inputs), programs)
    wall = time.perf_counter() - start
    total_busy = sum(t.busy for t in tallies.values()) or 1.0
    return [
        _result(tallies[claim.name], kind, scope, planned[kind], wall, total_busy, command)
        for claim, kind in runnable
    ]


def _result(
    tally: Tally,
    kind: Inputs,
    scope: AnyScope,
    planned: tuple[int, int],
    wall: float,
    total_busy: float,
    command: str,
) -> ClaimResult:
    claim = tally.claim
    units: dict[Inputs, Unit] = {
        Inputs.PAIRS: "pairs",
        Inputs.PROGRAMS: "programs",
        Inputs.FORMULAS: "formulas",
        Inputs.PROBLEMS: "problems",
    }
    unit = units[kind]
    coverage = Coverage(
        Mode.EXHAUSTIVE,
        planned=planned[0],
        decided=tally.decided,
        scope=scope.name,
        programs=planned[1],
        by_definition=tally.by_definition,
        hits=int(tally.found is not None),
        errors=tally.errors,
        unit=unit,
    )
    proof = None
    if tally.smallest is not None:
        below = proof_scope(scope, tally.smallest[0])
        proof = None if below is None else f"{command} --claim {claim.name} --scope '{below}'"
    return ClaimResult(
        claim.name,
        claim.title,
        claim.kind,
        coverage,
        tally.found,
        wall * tally.busy / total_busy,
        claim.expectation_within(scope.max_total),
        tally.first_error,
        scope.describe(),
        tally.smallest,
        proof,
    )


__all__ = [
    "COMMAND",
    "DEFAULT_MAX_PAIRS",
    "Inputs",
    "NotEnumerable",
    "ScopeTooLarge",
    "check_budget",
    "fit",
    "input_kind",
    "prime",
    "proof_scope",
    "run_exhaustive",
    "scope_inputs",
    "smallest_text",
    "split",
]
