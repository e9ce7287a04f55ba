"""Skeleton plans (CLMASP paper, Section "Answer Set Planning with Skeleton Plans").

A skeleton plan P is an action name a, a fluent specification φ (fluents with
propositional connectives), a subtask name p, or a sequence P1; ...; Pm. A
trajectory τ = ⟨s0, a1, s1, ..., an, sn⟩ satisfies

* a   iff a = a_n (its last action; a trajectory without actions has none);
* φ   iff s_n satisfies φ;
* p   iff τ satisfies the skeleton plan of subtask p;
* P1; ...; Pm iff there are 0 ≤ n¹ ≤ ... ≤ n^{m-1} ≤ n (n⁰ = 0, n^m = n) such that
  each ⟨s_{n^{i-1}}, ..., s_{n^i}⟩ satisfies P_i.

Sequences are associative under this definition and subtasks are not circular, so
every skeleton *flattens* to a sequence of actions and fluent specifications
(:meth:`Skeleton.flat`), which is what the encoding and :func:`satisfies` use.

Text syntax (one item per ``;`` or per line; ``#`` and ``%`` start comments)::

    find(2); wash(2)                         % action terms of the world model
    [FIND] <clothes_shirt> (2)               % VirtualHome script lines (node ids)
    {state(2,clean) & !state(2,dirty)}       % fluent specification: & | ! ( )
    define fetch: walk(11); grab(27)         % a subtask, used below by its name
    fetch; putin(27,41)

JSON: a list of items, or ``{"plan": [...], "subtasks": {"name": [...]}}``; an item
is a string in the text syntax or ``{"action": "find", "args": [2]}``,
``{"fluent": "state(2,clean)"}``, ``{"not": F}``, ``{"and": [F, ...]}``,
``{"or": [F, ...]}``, ``{"subtask": "name"}``.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Union

from reduction_lab.errors import ReductionLabError, SourceLocation
from reduction_lab.virtualhome.scripts import ScriptLine

# Actions the ground-truth skeleton drops: they only establish the preconditions of
# later steps (location, closeness, facing), so the planner must put them back.
MOVEMENT_ACTIONS = frozenset({"WALK", "RUN", "FIND", "TURNTO"})
# Actions dropped when their direct effect is not part of the task's goal condition.
ENABLING_ACTIONS = frozenset(
    {"OPEN", "CLOSE", "SWITCHON", "SWITCHOFF", "PLUGIN", "PLUGOUT", "GRAB", "STANDUP", "SIT", "LIE"}
)


# --- the skeleton language ----------------------------------------------------------


@dataclass(frozen=True)
class ScriptSource:
    """A script-line item as written, and where (for errors when resolving it)."""

    line: ScriptLine
    location: SourceLocation


@dataclass(frozen=True)
class Act:
    """An action name: a VirtualHome action (upper case) with node ids, ``find(2)``."""

    action: str
    args: tuple[int, ...]
    names: tuple[str, ...] = field(default=(), compare=False)  # class names, for display
    # The script line this item was read from, while its ``<class> (n)`` objects are not
    # resolved against an instance yet (see resolve_script_objects); ``args`` reads the
    # numbers as node ids until then.
    source: ScriptSource | None = field(default=None, compare=False)

    def term(self) -> str:
        """The world model's action term, ``putin(27,41)``."""
        name = self.action.lower()
        return f"{name}({','.join(map(str, self.args))})" if self.args else name

    def __str__(self) -> str:
        return self.term()


@dataclass(frozen=True)
class Fluent:
    """A fluent name of the world model, ``state(2,clean)`` or ``in(27,41)``."""

    term: str

    def __str__(self) -> str:
        return self.term


@dataclass(frozen=True)
class Not:
    operand: Formula

    def __str__(self) -> str:
        return f"!{_wrap(self.operand)}"


@dataclass(frozen=True)
class And:
    operands: tuple[Formula, ...]

    def __str__(self) -> str:
        return " & ".join(_wrap(o) for o in self.operands) if self.operands else "true"


@dataclass(frozen=True)
class Or:
    operands: tuple[Formula, ...]

    def __str__(self) -> str:
        return " | ".join(_wrap(o) for o in self.operands) if self.operands else "false"


Formula = Union[Fluent, Not, And, Or]  # noqa: UP007 (a runtime alias used in isinstance)


def _wrap(formula: Formula) -> str:
    return (
        f"({formula})"
        if isinstance(formula, And | Or) and len(formula.operands) > 1
        else str(formula)
    )


@dataclass(frozen=True)
class Spec:
    """A fluent specification φ as a skeleton item."""

    formula: Formula

    def __str__(self) -> str:
        return "{" + str(self.formula) + "}"


@dataclass(frozen=True)
class Subtask:
    """A reference to a subtask by name."""

    name: str

    def __str__(self) -> str:
        return self.name


Item = Union[Act, Spec, Subtask]  # noqa: UP007
Part = Union[Act, Spec]  # noqa: UP007  (the items of a flattened skeleton)


@dataclass(frozen=True)
class Skeleton:
    """A skeleton plan: the top-level sequence and the subtask definitions it uses."""

    items: tuple[Item, ...]
    subtasks: tuple[tuple[str, tuple[Item, ...]], ...] = ()

    def flat(self) -> tuple[Part, ...]:
        """The equivalent sequence of actions and fluent specifications."""
        definitions = dict(self.subtasks)

        def expand(items: Iterable[Item], active: tuple[str, ...]) -> Iterable[Part]:
            for item in items:
                if isinstance(item, Subtask):
                    if item.name in active:
                        raise ReductionLabError(
                            f"skeleton: circular subtask {' -> '.join((*active, item.name))}"
                        )
                    if item.name not in definitions:
                        raise ReductionLabError(f"skeleton: undefined subtask {item.name!r}")
                    yield from expand(definitions[item.name], (*active, item.name))
                else:
                    yield item

        return tuple(expand(self.items, ()))

    def actions(self) -> tuple[Act, ...]:
        return tuple(p for p in self.flat() if isinstance(p, Act))

    def objects(self) -> frozenset[int]:
        """Every node id the skeleton mentions (actions and fluents)."""
        found: set[int] = set()
        for part in self.flat():
            found.update(part_objects(part))
        return frozenset(found)

    def __str__(self) -> str:
        lines = [f"define {name}: {'; '.join(map(str, items))}" for name, items in self.subtasks]
        lines.append("; ".join(map(str, self.items)))
        return "\n".join(lines)


def part_objects(part: Part) -> frozenset[int]:
    """The node ids an action or a fluent specification mentions."""
    if isinstance(part, Act):
        return frozenset(part.args)
    return frozenset(_formula_objects(part.formula))


def _formula_objects(formula: Formula) -> set[int]:
    if isinstance(formula, Fluent):
        return {int(n) for n in re.findall(r"(?<![A-Za-z_])(\d+)", formula.term)}
    if isinstance(formula, Not):
        return _formula_objects(formula.operand)
    return set().union(*(_formula_objects(o) for o in formula.operands))


# --- satisfaction (the paper's definition, by brute force) ---------------------------

State = frozenset[str]  # the true fluents of a state, as terms ``state(2,clean)``


def holds(formula: Formula, state: State) -> bool:
    """Whether a state (its set of true fluent terms) satisfies φ."""
    if isinstance(formula, Fluent):
        return formula.term in state
    if isinstance(formula, Not):
        return not holds(formula.operand, state)
    if isinstance(formula, And):
        return all(holds(o, state) for o in formula.operands)
    return any(holds(o, state) for o in formula.operands)


def satisfies(
    skeleton: Skeleton | Sequence[Part], actions: Sequence[str], states: Sequence[State]
) -> bool:
    """Whether ⟨s0, a1, ..., an, sn⟩ satisfies the skeleton, straight from the definition.

    ``actions[j-1]`` is a_j (an action term) and ``states[i]`` is s_i, so
    ``len(states) == len(actions) + 1``. Exponential in the number of parts: a
    reference for tests, not for planning.
    """
    parts = skeleton.flat() if isinstance(skeleton, Skeleton) else tuple(skeleton)
    n = len(actions)
    if len(states) != n + 1:
        raise ValueError("a trajectory has one more state than actions")

    def part_holds(part: Part, start: int, end: int) -> bool:
        if isinstance(part, Act):
            return end > start and actions[end - 1] == part.term()
        return holds(part.formula, states[end])

    def split(i: int, start: int) -> bool:
        if i == len(parts):
            return start == n
        ends = (n,) if i == len(parts) - 1 else range(start, n + 1)
        return any(part_holds(parts[i], start, end) and split(i + 1, end) for end in ends)

    if not parts:
        return True
    return split(0, 0)


# --- skeletons from scripts -----------------------------------------------------------


def skeleton_from_script(lines: Sequence[ScriptLine]) -> Skeleton:
    """The sequence of the script's actions (node-id form), one skeleton item a line."""
    return Skeleton(
        tuple(
            Act(line.action, line.node_ids(), tuple(o.name for o in line.objects)) for line in lines
        )
    )
