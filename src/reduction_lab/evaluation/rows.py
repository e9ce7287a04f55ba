"""The row of an evaluation: one (instance, variant) pair, as ``results.jsonl`` holds it.

``reduction-lab eval`` writes rows in :meth:`EvalRow.to_json`'s shape; the planner
ablation (``bench/planner_ablation.py``) writes the planner's own records, with
``t_asp`` split into grounding and solving, ``domain_size`` and ``certified``.
:meth:`EvalRow.from_json` reads both, so the tables, the plots and the ablation's
summary read one type.

>>> row = EvalRow.from_json({"instance": "i", "variant": "-S", "status": "solved",
...     "plan": ["[WALK] <sink> (1)"], "length": 1,
...     "t_asp": {"ground": 0.25, "solve": 0.5, "total": 0.75}})
>>> row.variant.skeleton, row.status is Status.SOLVED, row.t_asp, row.t_ground
(False, True, 0.75, 0.25)
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from reduction_lab.errors import ReductionLabError
from reduction_lab.planning.status import Ended, Status
from reduction_lab.planning.variants import Variant, variant


@dataclass(frozen=True)
class EvalRow:
    """One (instance, variant) pair: its plan, status, T_ASP and the simulator's verdict.

    Optional parts are ``None`` when the row has none (no skeleton for -S, no planner
    for -ASP); :meth:`to_json` then leaves their fields out, as the rows always have.
    """

    instance: str
    variant: Variant
    status: Status
    plan: tuple[str, ...] = ()
    t_asp: float | None = None  # T_ASP: grounding + solving (s); None: the planner never ran
    length: int = 0
    reason: str = ""
    initial_plan: tuple[str, ...] | None = None  # the skeleton source's plan
    skeleton: tuple[str, ...] | None = None  # after SGR (or without it, for -SGR)
    sgr_backend: str | None = None
    corrections: int | None = None
    # SGR's steps grounded other than by similarity alone (skeletons.feasibility), as text
    regrounded: tuple[str, ...] | None = None
    domain: int | None = None  # |D*| (all objects for -R, -S-R)
    executable: bool | None = None  # None: no simulator
    executed_fraction: float | None = None
    gcr: float | None = None
    message: str | None = None  # the simulator's message
    instance_digest: str | None = None
    # the planner's own record (bench/planner_ablation.py)
    t_ground: float | None = None
    t_solve: float | None = None
    domain_full: int | None = None
    ground_rules: int | None = None
    certified_full_program: bool | None = None
    certified_simulator: bool | None = None
    ended: Ended | None = None
    t_wall: float | None = None
    widenings: int | None = None
    notes: tuple[str, ...] | None = None
    commit: str | None = None  # the ablation's stamp: the checkout it ran on
    budget: float | None = None  # the ablation's stamp: its --timeout (field "timeout")
    # skeleton items the planner dropped (soft skeletons), "skeleton item I TEXT: why";
    # None: no skeleton planned, or a row written before the field existed
    dropped: tuple[str, ...] | None = None

    @classmethod
    def error(cls, instance: str, chosen: Variant, reason: str) -> EvalRow:
        """The row of a pair that could not be evaluated (no skeleton for it, say)."""
        return cls(instance, chosen, Status.ERROR, reason=reason)

    def to_json(self) -> dict[str, Any]:
        """The row as a line of ``results.jsonl`` (fields in the order always written)."""
        head: dict[str, Any] = {"instance": self.instance, "variant": self.variant.name}
        if self.status is Status.ERROR and self.message is None:
            out = head | {
                "status": self.status.value,
                "plan": list(self.plan),
                "t_asp": self.t_asp,
                "executable": self.executable,
                "executed_fraction": self.executed_fraction,
                "gcr": self.gcr,
                "length": self.length,
                "reason": self.reason,
            }
        else:
            out = head
            if self.initial_plan is not None:
                out["initial_plan"] = list(self.initial_plan)
            if self.skeleton is not None:
                out["skeleton"] = list(self.skeleton)
                out["sgr_backend"] = self.sgr_backend
                out["corrections"] = self.corrections
                if self.regrounded is not None:
                    out["regrounded"] = list(self.regrounded)
            out |= {
                "status": self.status.value,
                "plan": list(self.plan),
                "t_asp": self.t_asp,
                "length": self.length,
                "reason": self.reason,
            }
            if self.domain is not None:
                out["domain"] = self.domain
            out |= {
                "executable": self.executable,
                "executed_fraction": self.executed_fraction,
                "gcr": self.gcr,
                "message": self.message,
            }
        if self.dropped is not None:
            out["dropped"] = list(self.dropped)
        if self.instance_digest is not None:
            out["instance_digest"] = self.instance_digest
        return out

    @classmethod
    def from_json(cls, record: Mapping[str, Any]) -> EvalRow:
        """A row of ``results.jsonl``, or a record of the planner ablation; a
        :class:`ReductionLabError` when it is neither."""
        if not (
            isinstance(record, Mapping)
            and isinstance(record.get("instance"), str)
            and isinstance(record.get("variant"), str)
        ):
            raise ReductionLabError("not a result row (no instance and variant)")
        try:
            return cls._from_json(record)
        except (KeyError, TypeError, ValueError, ReductionLabError) as error:
            raise ReductionLabError(f"not a result row ({error})") from None

    @classmethod
    def _from_json(cls, r: Mapping[str, Any]) -> EvalRow:
        t_asp = r.get("t_asp")
        t_ground = t_solve = None
        if isinstance(t_asp, Mapping):  # the planner's record: grounding and solving apart
            t_ground, t_solve, t_asp = t_asp.get("ground"), t_asp.get("solve"), t_asp["total"]
        domain = r.get("domain")
        domain_full = None
        if isinstance(r.get("domain_size"), Mapping):
            domain, domain_full = r["domain_size"].get("reduced"), r["domain_size"].get("full")
        found = r.get("certified")
        certified: Mapping[str, Any] = found if isinstance(found, Mapping) else {}
        return cls(
            instance=r["instance"],
            variant=variant(r["variant"]),
            status=Status(r["status"]),
            plan=tuple(r.get("plan") or ()),
            t_asp=t_asp,
            length=int(r.get("length") or 0),
            reason=str(r.get("reason") or ""),
            initial_plan=_lines(r.get("initial_plan")),
            skeleton=_lines(r.get("skeleton")),
            sgr_backend=r.get("sgr_backend"),
            corrections=r.get("corrections"),
            regrounded=_lines(r.get("regrounded")),
            domain=domain,
            executable=r.get("executable"),
            executed_fraction=r.get("executed_fraction"),
            gcr=r.get("gcr"),
            message=r.get("message"),
            instance_digest=r.get("instance_digest"),
            t_ground=t_ground,
            t_solve=t_solve,
            domain_full=domain_full,
            ground_rules=r.get("ground_rules"),
            certified_full_program=certified.get("full_program"),
            certified_simulator=certified.get("simulator"),
            ended=Ended(r["ended"]) if "ended" in r else None,
            t_wall=r.get("t_wall"),
            widenings=r.get("widenings"),
            notes=_lines(r.get("notes")),
            commit=r.get("commit"),
            budget=r.get("timeout"),
            dropped=_lines(r.get("dropped")),
        )


def _lines(value: Any) -> tuple[str, ...] | None:
    return None if value is None else tuple(value)
