"""The registry of claims, in the order of the paper, and the loading of a user's claims.

Each registered claim records the verdict it is known to have
(:attr:`~reduction_lab.theory.base.Claim.expected`): the two claims that
``docs/theory-findings.md`` shows false expect a counterexample, the remark that a
loop-admissible reduction need not be safe expects a witness, and the others hold.

:func:`load_claims` reads claims of a user's own from a Python file or an importable
module (``reduction-lab verify --claim-module my_claims.py``).

>>> CLAIMS["loop-admissible-implies-admissible"].expectation
<ClaimVerdict.COUNTEREXAMPLE: 'counterexample'>
>>> CLAIMS["loop-admissible-not-safe"].expectation
<ClaimVerdict.WITNESSED: 'witnessed'>
>>> get_claim("nope")
Traceback (most recent call last):
KeyError: "unknown claim 'nope' (one of lin-zhao, example-pi-prime, ...)"
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Iterable, Mapping
from dataclasses import replace
from pathlib import Path
from types import ModuleType

from reduction_lab.theory import (
    conp_reduction,
    definitions,
    example_pi_prime,
    lin_zhao,
    loop_admissible_implies_admissible,
    loop_admissible_not_safe,
    loop_admissible_repaired,
)
from reduction_lab.theory.base import Claim
from reduction_lab.theory.verdicts import ClaimVerdict

_MODULES = [
    lin_zhao,
    example_pi_prime,
    conp_reduction,
    definitions,
    loop_admissible_implies_admissible,
    loop_admissible_repaired,
    loop_admissible_not_safe,
]

try:  # the planning claims need the planning generator
    from reduction_lab.theory import planning_reduction_property, skeleton_property

    _MODULES += [skeleton_property, planning_reduction_property]
    _EXTRA = [skeleton_property.REPAIRED]
except ImportError:  # pragma: no cover - only while the planning modules are missing
    _EXTRA = []

KNOWN_FALSE: tuple[str, ...] = ("loop-admissible-implies-admissible", "skeleton-property")
"""The claims of the paper that are false as stated (``docs/theory-findings.md``)."""

SMALLEST_RULES: dict[str, int] = {
    "loop-admissible-implies-admissible": 3,
    "loop-admissible-not-safe": 3,
    "skeleton-property": 1,
}
"""The first component of the size of each claim's smallest counterexample or witness:
for a claim about (Π, D), the rules of Π (facts included), proven by ``verify --scope
small`` finding one with 3 and ``--scope 'small,total=2'`` none; for a planning claim, the
horizon (the order of :mod:`~reduction_lab.generators.enumerate_planning`), proven by
``--scope plan-tiny`` finding one at horizon 1 and ``--scope 'plan-tiny,horizon=0'`` none
(``docs/theory-findings.md``)."""


def _recorded(claim: Claim) -> Claim:
    if claim.name in KNOWN_FALSE and claim.expected is None:
        claim = replace(claim, expected=ClaimVerdict.COUNTEREXAMPLE)
    if claim.name in SMALLEST_RULES and claim.smallest_rules is None:
        claim = replace(claim, smallest_rules=SMALLEST_RULES[claim.name])
    return claim


CLAIMS: dict[str, Claim] = {module.CLAIM.name: _recorded(module.CLAIM) for module in _MODULES}
for _claim in _EXTRA:  # a repaired claim right after the claim it repairs
    _items = list(CLAIMS.items())
    _at = next(k for k, (name, _c) in enumerate(_items) if _claim.name.startswith(name)) + 1
    CLAIMS = dict([*_items[:_at], (_claim.name, _recorded(_claim)), *_items[_at:]])
"""Every claim by name."""


def get_claim(name: str) -> Claim:
    if name not in CLAIMS:
        raise KeyError(f"unknown claim '{name}' (one of {', '.join(CLAIMS)})")
    return CLAIMS[name]


class ClaimModuleError(Exception):
    """A claim module that does not import or defines no usable claim (one line)."""


def _import(source: str) -> ModuleType:
    """A module given as a file (``my_claims.py``) or a dotted name (``pkg.claims``).

    A file is imported under its stem with its folder first on ``sys.path``, so that
    worker processes, which start with this ``sys.path``, import it by the same name when
    they unpickle its claims.
    """
    path = Path(source)
    if source.endswith(".py") or path.exists():
        if not path.is_file():
            raise ClaimModuleError(f"{source}: no such file")
        name = path.stem
        if not name.isidentifier():
            raise ClaimModuleError(f"{source}: the file name is not a module name")
        loaded = sys.modules.get(name)
        if loaded is not None:
            if Path(getattr(loaded, "__file__", "") or "").resolve() == path.resolve():
                return loaded
            raise ClaimModuleError(f"{source}: its name {name!r} is taken by another module")
        folder = str(path.resolve().parent)
        if folder not in sys.path:
            sys.path.insert(0, folder)
        source = name
    try:
        return importlib.import_module(source)
    except Exception as error:  # any failure to import is the user's to fix: one line
        detail = " ".join(str(error).split()) or "no message"
        raise ClaimModuleError(
            f"{source}: cannot import it: {type(error).__name__}: {detail}"
        ) from error


def claims_of(module: ModuleType) -> tuple[Claim, ...]:
    """The claims a module defines: its ``CLAIMS`` (a list or a mapping of
    :class:`Claim`), else every module-level :class:`Claim`, in definition order."""
    declared = getattr(module, "CLAIMS", None)
    found: Iterable[object]
    if declared is None:
        found = vars(module).values()
        claims = tuple(value for value in found if isinstance(value, Claim))
    else:
        found = list(declared.values() if isinstance(declared, Mapping) else declared)
        claims = tuple(value for value in found if isinstance(value, Claim))
        if len(claims) != len(found):
            raise ClaimModuleError(f"{module.__name__}: CLAIMS holds something not a Claim")
    if not claims:
        raise ClaimModuleError(f"{module.__name__}: defines no Claim")
    return claims


def load_claims(source: str) -> tuple[Claim, ...]:
    """The claims of a user's module (a ``.py`` file or a dotted module name); raises
    :class:`ClaimModuleError` when it does not import, defines none, or reuses a name."""
    claims = claims_of(_import(source))
    names = [claim.name for claim in claims]
    clash = sorted(n for n in set(names) if n in CLAIMS or names.count(n) > 1)
    if clash:
        raise ClaimModuleError(f"{source}: claim name(s) already taken: {', '.join(clash)}")
    return claims


__all__ = [
    "CLAIMS",
    "KNOWN_FALSE",
    "SMALLEST_RULES",
    "ClaimModuleError",
    "claims_of",
    "get_claim",
    "load_claims",
]
