"""The variants of the CLMASP paper's evaluation, one record each (Tables 2 and 3).

A variant says which of CLMASP's four parts run: the skeleton plan (the LLM's rough
plan as the planner's goal), the loop-admissible reduction D*, Semantic Grounding and
Refinement, and answer set planning itself.

=========  ========  =========  ===  ===  ==============================================
name       skeleton  reduction  SGR  ASP  what runs
=========  ========  =========  ===  ===  ==============================================
full       yes       yes        yes  yes  CLMASP: skeleton, SGR, planner over D*
-S         no        yes        no   yes  the planner with the task's goal, over D*
-R         yes       no         yes  yes  the planner with the skeleton, over all objects
-S-R       no        no         no   yes  the goal condition over all objects
-SGR       yes       yes        no   yes  the initial plan without SGR, then the planner
-ASP       yes       no         yes  no   SGR's skeleton executed as the plan
-SGR-ASP   yes       no         no   no   the initial plan executed as it is
=========  ========  =========  ===  ===  ==============================================

>>> variant("-S-R").skeleton, variant("-S-R").reduction
(False, False)
>>> [v.name for v in VARIANTS if not v.asp]
['-ASP', '-SGR-ASP']
>>> variant("-SGR").planner_variant.name
'full'
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from reduction_lab.errors import ReductionLabError


@dataclass(frozen=True)
class Variant:
    """One variant: which of CLMASP's parts run."""

    name: str
    skeleton: bool  # the skeleton plan is the planner's goal (else the task's goal condition)
    reduction: bool  # the planner grounds over D* (else over every object)
    sgr: bool  # SGR refines the initial plan (else ungroundable steps are dropped)
    asp: bool  # the planner runs (else the skeleton itself is the plan)
    description: str

    def __str__(self) -> str:
        return self.name

    @property
    def planner_variant(self) -> Variant:
        """The variant of the planner this one runs: the planner only knows whether it
        has a skeleton and a reduction (-SGR plans as ``full`` does, on another skeleton)."""
        for candidate in PLANNER_VARIANTS:
            if (candidate.skeleton, candidate.reduction) == (self.skeleton, self.reduction):
                return candidate
        raise ReductionLabError(f"variant {self.name} does not run the planner")


FULL = Variant("full", True, True, True, True, "CLMASP: skeleton, SGR and the planner over D*")
NO_SKELETON = Variant("-S", False, True, False, True, "the planner with the goal, over D*")
NO_REDUCTION = Variant("-R", True, False, True, True, "skeleton and planner over all objects")
NEITHER = Variant("-S-R", False, False, False, True, "the goal condition over all objects")
NO_SGR = Variant("-SGR", True, True, False, True, "the initial plan without SGR, then planning")
NO_ASP = Variant("-ASP", True, False, True, False, "SGR's skeleton executed as the plan")
NO_SGR_NO_ASP = Variant("-SGR-ASP", True, False, False, False, "the initial plan executed as is")

VARIANTS: tuple[Variant, ...] = (
    FULL,
    NO_SKELETON,
    NO_REDUCTION,
    NEITHER,
    NO_SGR,
    NO_ASP,
    NO_SGR_NO_ASP,
)
"""Every variant, in the order of the paper's tables."""

PLANNER_VARIANTS: tuple[Variant, ...] = (FULL, NO_SKELETON, NO_REDUCTION, NEITHER)
"""The planner's own variants (Table "Ablation study on the skeleton plan and
loop-admissible reduction")."""

_BY_NAME = {v.name: v for v in VARIANTS}


def planner_variant_of(*, skeleton: bool, reduction: bool) -> Variant:
    """The planner's variant with (or without) the skeleton plan and the reduction D*.

    >>> planner_variant_of(skeleton=False, reduction=True).name
    '-S'
    """
    for candidate in PLANNER_VARIANTS:
        if (candidate.skeleton, candidate.reduction) == (skeleton, reduction):
            return candidate
    raise AssertionError("PLANNER_VARIANTS has every pair of skeleton and reduction")


def variant(name: str, among: Iterable[Variant] = VARIANTS) -> Variant:
    """The variant called ``name``; a :class:`ReductionLabError` names the known ones.

    >>> variant("-R").description
    'skeleton and planner over all objects'
    """
    allowed = tuple(among)
    found = _BY_NAME.get(name.strip())
    if found is None or found not in allowed:
        raise ReductionLabError(f"{name!r} is not one of {', '.join(v.name for v in allowed)}")
    return found


def parse_variants(text: str, among: Iterable[Variant] = VARIANTS) -> tuple[Variant, ...]:
    """A comma-separated list of variant names, in the order given, without repeats.

    >>> [v.name for v in parse_variants("-S, full,-S")]
    ['-S', 'full']
    """
    allowed = tuple(among)
    chosen: list[Variant] = []
    for name in text.split(","):
        if not name.strip():
            continue
        found = variant(name, allowed)
        if found not in chosen:
            chosen.append(found)
    if not chosen:
        raise ReductionLabError("no variant given")
    return tuple(chosen)
