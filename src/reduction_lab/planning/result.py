"""What a planning run returns (:class:`PlanResult`) and reports while it runs
(:class:`Progress`).

A result carries the measures of the CLMASP paper's Table "Ablation study on the
skeleton plan and loop-admissible reduction": the status (R_sol counts ``solved``),
T_ASP (grounding plus solving), |D*| against every object of the scene, and the size
of the ground program; and the two certificates every returned plan passed.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from reduction_lab.planning.status import Ended, Status, Work
from reduction_lab.planning.variants import PLANNER_VARIANTS, Variant, variant


@dataclass(frozen=True)
class PlanResult:
    """The outcome of planning one instance with one variant."""

    instance: str
    variant: Variant
    status: Status
    plan: tuple[str, ...]
    length: int
    t_ground: float
    t_solve: float
    domain_reduced: int
    domain_full: int
    ground_rules: int
    certified_full_program: bool | None
    certified_simulator: bool | None
    reason: str
    widenings: int = 0
    notes: tuple[str, ...] = ()  # plans over D* that a certificate rejected, and why
    ended: Ended = Ended.NONE
    t_wall: float = 0.0  # seconds the run took, all included
    # skeleton items a soft run dropped, each "skeleton item I TEXT: why" (1-based,
    # subtasks expanded); () when every item was kept or the run was strict
    dropped: tuple[str, ...] = ()

    @property
    def t_asp(self) -> float:
        """T_ASP: the time spent grounding and solving."""
        return self.t_ground + self.t_solve

    def to_json(self) -> dict[str, Any]:
        """The result as ``reduction-lab plan --format json`` prints it (times in
        seconds, rounded to 0.1 ms)."""
        return {
            "instance": self.instance,
            "variant": self.variant.name,
            "status": self.status.value,
            "plan": list(self.plan),
            "length": self.length,
            "t_asp": {
                "ground": round(self.t_ground, 4),
                "solve": round(self.t_solve, 4),
                "total": round(self.t_asp, 4),
            },
            "domain_size": {"reduced": self.domain_reduced, "full": self.domain_full},
            "ground_rules": self.ground_rules,
            "certified": {
                "full_program": self.certified_full_program,
                "simulator": self.certified_simulator,
            },
            "reason": self.reason,
            "ended": self.ended.value,
            "t_wall": round(self.t_wall, 4),
            "widenings": self.widenings,
            "notes": list(self.notes),
            "dropped": list(self.dropped),
        }

    @staticmethod
    def from_json(record: dict[str, Any]) -> PlanResult:
        """The result :meth:`to_json` wrote (with its times as rounded there)."""
        t_asp = record["t_asp"]
        certified = record["certified"]
        return PlanResult(
            instance=str(record["instance"]),
            variant=variant(str(record["variant"]), PLANNER_VARIANTS),
            status=Status(record["status"]),
            plan=tuple(str(line) for line in record["plan"]),
            length=int(record["length"]),
            t_ground=float(t_asp["ground"]),
            t_solve=float(t_asp["solve"]),
            domain_reduced=int(record["domain_size"]["reduced"]),
            domain_full=int(record["domain_size"]["full"]),
            ground_rules=int(record["ground_rules"]),
            certified_full_program=certified["full_program"],
            certified_simulator=certified["simulator"],
            reason=str(record["reason"]),
            widenings=int(record["widenings"]),
            notes=tuple(str(note) for note in record["notes"]),
            ended=Ended(record["ended"]),
            t_wall=float(record["t_wall"]),
            dropped=tuple(str(item) for item in record.get("dropped", ())),
        )


@dataclass(frozen=True)
class Progress:
    """Where a planning run is (sent from the planning process before each phase)."""

    activity: str  # "grounding step(3)", "solving for length 3", "certifying ..."
    kind: Work  # where the time since the report goes
    level: int
    domain: int  # |D*| at this level
    ground_rules: int
    t_ground: float  # grounding and solving time of the phases before this one
    t_solve: float
    widenings: int
    notes: tuple[str, ...]
    # a certified plan the run already holds (the soft search's goal-only plan), returned
    # if the run is killed while it looks for a better one
    standing: PlanResult | None = None
