"""Deciding the (Π, D) claims on every pair of a scope (the small-scope hypothesis).

:func:`run_exhaustive` runs the claims of the (Π, D) family (their ``check``,
unchanged) on every pair that :func:`~reduction_lab.generators.enumeration.enumerate_pairs`
yields for a :class:`~reduction_lab.generators.scopes.Scope`: one pair per
isomorphism class, by increasing number of rules, then atoms, then |D|. Each
claim's verdict says what was covered:

* ``holds``: no counterexample on any of the N programs / M pairs of the scope;
* ``counterexample`` (``witnessed`` for an existential claim): the first one met,
  which is a smallest of the scope (fewest rules, then atoms, then |D|), since every
  pair before it held; the scope with one rule fewer holds exhaustively;
* ``unknown``: the budget (pairs or seconds) cut the run first, or a check raised;
* ``not enumerable``: the claim is not about a (Π, D) (its input is a formula, a
  planning problem, a fixed program).

>>> from reduction_lab.generators.scopes import SCOPES
>>> [result] = run_exhaustive(["definitions"], SCOPES["tiny"])
>>> print(result.text())
definitions: holds on all 140 programs / 212 (Π, D) pairs of scope tiny (exhaustive)
"""

from __future__ import annotations

import json
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Literal

from clingo import Symbol

from reduction_lab.generators.domains import ProgramWithDomain
from reduction_lab.generators.enumeration import estimate_programs, pair_numbers
from reduction_lab.generators.isomorphism import Alphabet
from reduction_lab.generators.scopes import Scope, parse_scope
from reduction_lab.ground_program import GroundProgram
from reduction_lab.grounding import ground
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.reductions.instance import ReductionInstance
from reduction_lab.syntax import Program
from reduction_lab.theory.base import Claim, Counterexample
from reduction_lab.theory.claims import get_claim
from reduction_lab.theory.common import PROGRAM_DOMAIN_FAMILY, Case

ExhaustiveVerdict = Literal[
    "holds", "counterexample", "witnessed", "not witnessed", "unknown", "not enumerable"
]
DEFAULT_MAX_PAIRS = 100_000
"""The default budget: a scope estimated to have more pairs is refused up front."""


class ScopeTooLarge(ValueError):
    """The scope's estimated size exceeds the pair budget (nothing was run)."""


@dataclass(frozen=True)
class ExhaustiveResult:
    """One claim decided on a scope."""

    name: str
    kind: str
    scope: str
    verdict: ExhaustiveVerdict
    programs: int = 0
    """Programs (isomorphism classes) the claim was decided on."""
    pairs: int = 0
    counterexample: Counterexample | None = None
    size: tuple[int, int, int] | None = None
    """(rules, atoms, |D|) of the counterexample."""
    seconds: float = 0.0
    reason: str = ""
    """Why a verdict is unknown (the budget that cut the run, or the first error)."""

    def text(self) -> str:
        """The verdict in one line (the counterexample's program follows in the CLI)."""
        covered = f"{self.programs} programs / {self.pairs} (Π, D) pairs of scope {self.scope}"
        if self.verdict == "holds":
            return f"{self.name}: holds on all {covered} (exhaustive)"
        if self.verdict == "not witnessed":
            return f"{self.name}: no witness on any of the {covered} (exhaustive)"
        if self.verdict == "not enumerable":
            return f"{self.name}: not enumerable (its input is not a (Π, D) of a scope)"
        if self.verdict == "unknown":
            return f"{self.name}: unknown ({self.reason}); none found in the first {covered}"
        assert self.size is not None
        rules, atoms, domain = self.size
        label = "witness" if self.verdict == "witnessed" else "counterexample"
        below = (
            f"scopes below hold exhaustively: reduction-lab verify --claim {self.name} "
            f"--scope '{self.scope},total={rules - 1}'"
            if rules
            else "no smaller program exists"
        )
        return (
            f"{self.name}: {label} with {rules} rules, {atoms} atoms, |D| = {domain} "
            f"(pair {self.pairs} of scope {self.scope}), smallest in scope {self.scope} "
            f"(every pair before it holds); {below}"
        )

    def to_json(self) -> dict[str, object]:
        return {
            "name": self.name,
            "kind": self.kind,
            "scope": self.scope,
            "verdict": self.verdict,
            "exhaustive": self.verdict in {"holds", "not witnessed"},
            "programs": self.programs,
            "pairs": self.pairs,
            "counterexample": None
            if self.counterexample is None
            else self.counterexample.to_json(),
            "size": None
            if self.size is None
            else dict(zip(("rules", "atoms", "domain"), self.size, strict=True)),
            "reason": self.reason,
            "seconds": round(self.seconds, 3),
        }


def enumerable(claim: Claim) -> bool:
    """Whether a claim's input is a (Π, D), which a scope enumerates."""
    return claim.family == PROGRAM_DOMAIN_FAMILY and not claim.fixed


def check_budget(scope: Scope, max_pairs: int | None) -> None:
    """Refuse a scope whose estimated number of programs exceeds ``max_pairs``."""
    estimate = estimate_programs(scope)
    if max_pairs is not None and estimate > max_pairs:
        raise ScopeTooLarge(
            f"scope {scope.name} has at least {estimate} programs up to isomorphism, "
            f"more than the budget of {max_pairs} pairs (raise --max-pairs or pick a smaller scope)"
        )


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
            shared[text] = (program, herbrand_universe(program), ground(program, None, "exact"))
        program, universe, full = shared[text]
        reduced = full if sample.domain == universe else ground(program, sample.domain, "exact")
        case.__dict__["program"] = program
        case.__dict__["instance"] = ReductionInstance(
            program, sample.domain, universe, "exact", full, reduced
        )
    return case


@dataclass
class _Progress:
    claim: Claim
    seen: set[tuple[int, ...]] = field(default_factory=set)
    pairs: int = 0
    busy: float = 0.0
    found: ExhaustiveResult | None = None


def run_exhaustive(
    claims: Sequence[str | Claim],
    scope: Scope,
    max_pairs: int | None = DEFAULT_MAX_PAIRS,
    max_seconds: float | None = None,
) -> list[ExhaustiveResult]:
    """Decide each claim on every (Π, D) of ``scope`` (see the module docstring), in the
    order of ``claims``. Raises :class:`ScopeTooLarge` before running anything when
    the scope's estimate exceeds ``max_pairs``; a run that reaches ``max_pairs`` pairs
    or ``max_seconds`` seconds stops, and the claims not yet decided are ``unknown``."""
    check_budget(scope, max_pairs)
    chosen = [c if isinstance(c, Claim) else get_claim(c) for c in claims]
    running = [_Progress(claim) for claim in chosen if enumerable(claim)]
    alphabet = Alphabet.of(scope)
    start = time.perf_counter()
    cut = ""
    shared: Shared = {}
    bucket = (-1, -1)
    for pair in pair_numbers(scope):
        live = [p for p in running if p.found is None]
        if not live:
            break
        if max_seconds is not None and time.perf_counter() - start > max_seconds:
            cut = f"time budget of {max_seconds:g} s"
            break
        if max_pairs is not None and live[0].pairs >= max_pairs:
            cut = f"budget of {max_pairs} pairs"
            break
        if (pair.rules, pair.atoms) != bucket:  # a program's pairs all lie in one bucket
            bucket = (pair.rules, pair.atoms)
            shared.clear()
        sample = pair.sample(alphabet)
        prime(sample, shared)
        for progress in live:
            progress.pairs += 1
            progress.seen.add(pair.program)
            began = time.perf_counter()
            try:
                found = progress.claim.check(sample)
            except Exception as error:  # a crash is a finding: the claim is left undecided
                found = None
                progress.found = _result(progress, scope, "unknown")
                reason = f"pair {progress.pairs} raised {type(error).__name__}: {error}"
                progress.found = _with(progress.found, reason=reason)
            progress.busy += time.perf_counter() - began
            if found is not None:
                verdict: ExhaustiveVerdict = (
                    "witnessed" if progress.claim.kind == "existential" else "counterexample"
                )
                size = (pair.rules, pair.atoms, len(pair.domain))
                progress.found = _with(
                    _result(progress, scope, verdict), counterexample=found, size=size
                )
    results: dict[str, ExhaustiveResult] = {}
    for progress in running:
        if progress.found is not None:
            results[progress.claim.name] = progress.found
        elif cut:
            results[progress.claim.name] = _with(
                _result(progress, scope, "unknown"), reason=f"the {cut} cut the run"
            )
        else:
            verdict = "not witnessed" if progress.claim.kind == "existential" else "holds"
            results[progress.claim.name] = _result(progress, scope, verdict)
    return [
        results.get(claim.name)
        or ExhaustiveResult(claim.name, claim.kind, scope.name, "not enumerable")
        for claim in chosen
    ]


def _result(progress: _Progress, scope: Scope, verdict: ExhaustiveVerdict) -> ExhaustiveResult:
    claim = progress.claim
    return ExhaustiveResult(
        claim.name,
        claim.kind,
        scope.name,
        verdict,
        len(progress.seen),
        progress.pairs,
        seconds=progress.busy,
    )


def _with(result: ExhaustiveResult, **changes: object) -> ExhaustiveResult:
    return replace(result, **changes)  # type: ignore[arg-type]


def render(results: Sequence[ExhaustiveResult]) -> str:
    """The verdicts, one line each, each counterexample after its line in clingo syntax."""
    lines: list[str] = []
    for result in results:
        lines.append(result.text())
        if result.counterexample is not None:
            lines += [result.counterexample.clingo_text().rstrip(), ""]
    return "\n".join(lines).rstrip()


def verify_scope(
    names: Sequence[str | Claim],
    scope: str,
    max_pairs: int,
    max_seconds: float | None,
    output: str,
) -> str:
    """``reduction-lab verify --scope``'s report (``output``: ``text`` or ``json``).
    Raises :class:`ValueError` for an unknown scope and :class:`ScopeTooLarge` for one
    whose estimate exceeds ``max_pairs`` (the CLI's one-line errors, exit 2)."""
    parsed = parse_scope(scope)
    results = run_exhaustive(names, parsed, max_pairs, max_seconds)
    if output == "json":
        return json.dumps(
            {"scope": parsed.describe(), "claims": [r.to_json() for r in results]}, indent=2
        )
    return f"scope {parsed.describe()}\n\n{render(results)}"
