"""The registry of claims, in the order of the paper."""

from __future__ import annotations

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

CLAIMS: dict[str, Claim] = {module.CLAIM.name: module.CLAIM for module in _MODULES}
for _claim in _EXTRA:  # a repaired claim right after the claim it repairs
    _items = list(CLAIMS.items())
    _at = next(k for k, (name, _c) in enumerate(_items) if _claim.name.startswith(name)) + 1
    CLAIMS = dict([*_items[:_at], (_claim.name, _claim), *_items[_at:]])
"""Every claim by name."""


def get_claim(name: str) -> Claim:
    if name not in CLAIMS:
        raise KeyError(f"unknown claim '{name}' (one of {', '.join(CLAIMS)})")
    return CLAIMS[name]
