"""The planning encodings: which action terms are candidates, one action per step, and
preconditions as constraints (CLMASP paper, Section "Encoding of Answer Set Planning");
and the paper's Listing "ASP Encoding for wash and find" as printed.

The world model they extend (``domain.lp``, ``step.lp``, ``replay.lp``) is
:mod:`reduction_lab.virtualhome.world_model`'s.
"""

from __future__ import annotations

from functools import cache
from importlib import resources

from reduction_lab.errors import ReductionLabError

NAMES = ("candidates", "skeleton_candidates", "generate", "enforce", "skeleton_wash")


@cache
def load(name: str) -> str:
    """The text of a planning encoding, by name.

    >>> load("generate").splitlines()[1]
    '#program step(t).'
    """
    if name not in NAMES:
        raise ReductionLabError(f"unknown planning encoding {name!r}; known: {', '.join(NAMES)}")
    return resources.files(__name__).joinpath(f"{name}.lp").read_text(encoding="utf-8")
