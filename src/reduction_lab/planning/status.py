"""How a planning run ends: its status, and why it ended (the records of every plan).

``Status`` is the outcome the paper's metrics read (R_sol counts ``solved``); ``Ended``
says which stage of the planner decided it, for the reader of a row; ``Work`` what a
running planner was doing when it last reported (T_ASP's grounding and solving parts).
"""

from __future__ import annotations

from enum import StrEnum


class Status(StrEnum):
    """The outcome of one planning run (or one evaluation row)."""

    SOLVED = "solved"  # a plan was found (and passed the certificates that ran)
    UNSOLVABLE = "unsolvable"  # no plan exists up to T_max, or none passed a certificate
    TIMEOUT = "timeout"  # the budget ran out first: nothing is known about a plan
    NO_ASP = "no_asp"  # the variant runs no planner (-ASP, -SGR-ASP): the skeleton is the plan
    ERROR = "error"  # the row could not be made (no skeleton for the instance, say)


class Ended(StrEnum):
    """Which stage of the planner ended the run."""

    NONE = ""  # the run did not reach the planner
    PLAN = "plan"  # a plan is returned
    PRECHECK = "precheck"  # a skeleton item can never be satisfied
    TMAX = "tmax"  # no plan up to T_max over all objects
    CERTIFICATE = "certificate"  # no plan passed the full-program certificate
    SIMULATOR = "simulator"  # the simulator rejected the world model's plan
    DEADLINE = "deadline"  # the timeout


class Work(StrEnum):
    """What a planning run's time goes to, as its progress reports say."""

    GROUND = "ground"  # clingo grounding a part (counted in T_ASP's grounding time)
    SOLVE = "solve"  # clingo solving (T_ASP's solving time)
    OTHER = "other"  # the rest: checking the skeleton, the certificates (not in T_ASP)
