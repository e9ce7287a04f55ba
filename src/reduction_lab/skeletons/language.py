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

import json
import re
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any, Union

from reduction_lab.errors import ReductionLabError, SourceLocation
from reduction_lab.virtualhome.scripts import ACTION_ARITY, ScriptLine, no_aliases, parse_line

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


# --- parsing -----------------------------------------------------------------------

_ACTION_TERM = re.compile(r"^(?P<name>[a-z][a-z_]*)\s*(?:\((?P<args>[^()]*)\))?$")
_SUBTASK_NAME = re.compile(r"^[a-z][A-Za-z0-9_]*$")
_DEFINE = re.compile(r"^\s*define\s+(?P<name>[A-Za-z0-9_]+)\s*:(?P<body>.*)$")


def parse_skeleton(
    source: str | Mapping[str, Any] | Sequence[Any], filename: str = "<skeleton>"
) -> Skeleton:
    """A skeleton from the text syntax, from JSON text, or from decoded JSON."""
    if isinstance(source, str):
        stripped = source.strip()
        if _looks_like_json(stripped):
            try:
                decoded = json.loads(stripped)
            except json.JSONDecodeError as error:
                raise ReductionLabError(
                    f"invalid JSON skeleton: {error.msg}",
                    SourceLocation(filename, error.lineno, error.colno),
                ) from None
            return _from_json(decoded, filename)
        return _from_text(source, filename)
    return _from_json(source, filename)


def _looks_like_json(text: str) -> bool:
    """A JSON list or object, not a script line ``[WALK] ...`` or a fluent item ``{f}``."""
    if text.startswith("["):
        return not re.match(r"^\[[A-Za-z_]+\]", text)
    return bool(re.match(r'^\{\s*["}]', text))


def _from_text(text: str, filename: str) -> Skeleton:
    items: list[Item] = []
    subtasks: list[tuple[str, tuple[Item, ...]]] = []
    for number, raw in enumerate(text.splitlines(), start=1):
        line = _strip_comment(raw)
        if not line.strip():
            continue
        define = _DEFINE.match(line)
        if define is not None:
            name = define.group("name")
            _check_subtask_name(name, SourceLocation(filename, number, line.index(name) + 1))
            body = _parse_items(define.group("body"), filename, number, define.start("body"))
            subtasks.append((name, tuple(body)))
        else:
            items.extend(_parse_items(line, filename, number, 0))
    return _validated(Skeleton(tuple(items), tuple(subtasks)), filename)


def _strip_comment(line: str) -> str:
    for marker in ("%", "#"):
        position = line.find(marker)
        if position >= 0:
            line = line[:position]
    return line


def _parse_items(text: str, filename: str, line: int, offset: int) -> list[Item]:
    items: list[Item] = []
    start = 0
    depth = 0
    for position, char in enumerate(text + ";"):
        if char == "{":
            depth += 1
        elif char == "}":
            depth -= 1
        elif char == ";" and depth == 0:
            chunk = text[start:position]
            if chunk.strip():
                column = offset + start + len(chunk) - len(chunk.lstrip()) + 1
                items.append(parse_item(chunk.strip(), SourceLocation(filename, line, column)))
            start = position + 1
    return items


def parse_item(text: str, location: SourceLocation | None = None) -> Item:
    """One skeleton item: a script line, an action term, ``{formula}`` or a subtask name."""
    location = location or SourceLocation("<skeleton>", 1, 1)
    if text.startswith("["):
        try:
            line = parse_line(text, location.filename, location.line)
        except ReductionLabError as error:
            raise _shifted(error, location) from None
        (act,) = skeleton_from_script([line]).items
        assert isinstance(act, Act)
        return replace(act, source=ScriptSource(line, location))
    if text.startswith("{"):
        if not text.endswith("}"):
            raise ReductionLabError("fluent specification without closing '}'", location)
        return Spec(parse_formula(text[1:-1], location))
    match = _ACTION_TERM.match(text)
    if match is None:
        raise ReductionLabError(
            f"malformed skeleton item {text!r}: expected an action such as find(2), "
            "a script line, {fluent formula} or a subtask name",
            location,
        )
    name, args_text = match.group("name"), match.group("args")
    if name.upper() in ACTION_ARITY:
        args = _parse_args(args_text or "", location)
        arity = ACTION_ARITY[name.upper()]
        if len(args) != arity:
            raise ReductionLabError(
                f"action {name} takes {arity} object(s), got {len(args)}", location
            )
        return Act(name.upper(), args)
    if args_text is not None:
        raise ReductionLabError(
            f"unknown action {name!r} (VirtualHome's actions: walk, find, grab, putin, ...)",
            location,
        )
    return Subtask(name)


def _shifted(error: ReductionLabError, location: SourceLocation) -> ReductionLabError:
    """An error located in an item's own text, relocated to where the item starts."""
    if error.location is None:
        return ReductionLabError(error.message, location)
    column = location.column + error.location.column - 1
    return ReductionLabError(
        error.message, SourceLocation(location.filename, location.line, column)
    )


def _parse_args(text: str, location: SourceLocation) -> tuple[int, ...]:
    if not text.strip():
        return ()
    args = []
    for part in text.split(","):
        if not part.strip().isdigit():
            raise ReductionLabError(
                f"action arguments are node ids, got {part.strip()!r}", location
            )
        args.append(int(part))
    return tuple(args)


_TOKEN = re.compile(r"\s*(?:(?P<op>[&|!()~,])|(?P<atom>[a-z][A-Za-z0-9_]*(?:\([^()]*\))?))")


def parse_formula(text: str, location: SourceLocation | None = None) -> Formula:
    """``state(2,clean) & !(in(4,5) | on(4,3))``: ``!``/``~`` not, ``&`` and, ``|`` or."""
    location = location or SourceLocation("<skeleton>", 1, 1)
    tokens: list[str] = []
    position = 0
    while position < len(text.rstrip()):
        match = _TOKEN.match(text, position)
        if match is None:
            raise ReductionLabError(
                f"cannot read the fluent formula at {text[position:]!r}", location
            )
        tokens.append(match.group("op") or match.group("atom"))
        position = match.end()
    index = 0

    def peek() -> str | None:
        return tokens[index] if index < len(tokens) else None

    def take() -> str:
        nonlocal index
        if index >= len(tokens):
            raise ReductionLabError(f"fluent formula {text!r} ends too early", location)
        index += 1
        return tokens[index - 1]

    def disjunction() -> Formula:
        operands = [conjunction()]
        while peek() == "|":
            take()
            operands.append(conjunction())
        return operands[0] if len(operands) == 1 else Or(tuple(operands))

    def conjunction() -> Formula:
        operands = [unary()]
        while peek() == "&":
            take()
            operands.append(unary())
        return operands[0] if len(operands) == 1 else And(tuple(operands))

    def unary() -> Formula:
        token = take()
        if token in ("!", "~"):
            return Not(unary())
        if token == "(":
            inner = disjunction()
            if take() != ")":
                raise ReductionLabError(f"missing ')' in {text!r}", location)
            return inner
        if token in "&|),":
            raise ReductionLabError(f"unexpected {token!r} in fluent formula {text!r}", location)
        return Fluent(token.replace(" ", ""))

    formula = disjunction()
    if index != len(tokens):
        raise ReductionLabError(
            f"unexpected {tokens[index]!r} in fluent formula {text!r}", location
        )
    return formula


def _check_subtask_name(name: str, location: SourceLocation) -> None:
    if not _SUBTASK_NAME.match(name):
        raise ReductionLabError(
            f"subtask name {name!r} must start with a lower-case letter", location
        )
    if name.upper() in ACTION_ARITY:
        raise ReductionLabError(
            f"subtask name {name!r} is an action name (the signature's sets are disjoint)", location
        )


def _from_json(value: Any, filename: str) -> Skeleton:
    if isinstance(value, Mapping):
        if "plan" not in value:
            raise ReductionLabError(
                "JSON skeleton: an object needs a 'plan' list", SourceLocation(filename, 1, 1)
            )
        plan, definitions = value["plan"], value.get("subtasks", {})
        if not isinstance(definitions, Mapping):
            raise ReductionLabError(
                "JSON skeleton: 'subtasks' must be an object", SourceLocation(filename, 1, 1)
            )
    else:
        plan, definitions = value, {}
    subtasks = []
    for name, body in definitions.items():
        _check_subtask_name(str(name), SourceLocation(filename, 1, 1))
        subtasks.append((str(name), _json_items(body, filename)))
    return _validated(Skeleton(_json_items(plan, filename), tuple(subtasks)), filename)


def _json_items(value: Any, filename: str) -> tuple[Item, ...]:
    if not isinstance(value, list):
        raise ReductionLabError(
            "JSON skeleton: a plan is a list of items", SourceLocation(filename, 1, 1)
        )
    return tuple(_json_item(item, filename, index) for index, item in enumerate(value))


def _json_item(value: Any, filename: str, index: int) -> Item:
    location = SourceLocation(filename, 1, 1)
    if isinstance(value, str):
        return parse_item(value.strip(), location)
    if isinstance(value, Mapping):
        if "action" in value:
            name = str(value["action"]).strip("[]").upper()
            if name not in ACTION_ARITY:
                raise ReductionLabError(
                    f"JSON skeleton item {index}: unknown action {value['action']!r}", location
                )
            args = value.get("args", [])
            if not isinstance(args, list) or not all(isinstance(a, int) for a in args):
                raise ReductionLabError(
                    f"JSON skeleton item {index}: 'args' must be a list of node ids", location
                )
            if len(args) != ACTION_ARITY[name]:
                raise ReductionLabError(
                    f"JSON skeleton item {index}: {name.lower()} takes "
                    f"{ACTION_ARITY[name]} object(s)",
                    location,
                )
            return Act(name, tuple(args))
        if "subtask" in value:
            return Subtask(str(value["subtask"]))
        return Spec(_json_formula(value, filename, index))
    raise ReductionLabError(f"JSON skeleton item {index}: expected a string or an object", location)


def _json_formula(value: Any, filename: str, index: int) -> Formula:
    location = SourceLocation(filename, 1, 1)
    if isinstance(value, str):
        return parse_formula(value, location)
    if isinstance(value, Mapping) and len(value) == 1:
        ((key, body),) = value.items()
        if key == "fluent":
            return parse_formula(str(body), location)
        if key == "not":
            return Not(_json_formula(body, filename, index))
        if key in ("and", "or") and isinstance(body, list):
            operands = tuple(_json_formula(b, filename, index) for b in body)
            return And(operands) if key == "and" else Or(operands)
    raise ReductionLabError(
        f"JSON skeleton item {index}: expected 'action', 'subtask', 'fluent', 'not', 'and' or 'or'",
        location,
    )


def _validated(skeleton: Skeleton, filename: str) -> Skeleton:
    names = [name for name, _ in skeleton.subtasks]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise ReductionLabError(
            f"skeleton: subtask {duplicates[0]!r} defined twice", SourceLocation(filename, 1, 1)
        )
    skeleton.flat()  # undefined or circular subtasks
    return skeleton


# --- skeletons from scripts -----------------------------------------------------------


def skeleton_from_script(lines: Sequence[ScriptLine]) -> Skeleton:
    """The sequence of the script's actions (node-id form), one skeleton item a line."""
    return Skeleton(
        tuple(
            Act(line.action, line.node_ids(), tuple(o.name for o in line.objects)) for line in lines
        )
    )


def resolve_script_objects(
    skeleton: Skeleton,
    classes: Mapping[int, str],
    id_mapping: Mapping[tuple[str, int], int],
    aliases: Callable[[str], Iterable[str]] = no_aliases,
) -> Skeleton:
    """Resolve the ``<class> (n)`` objects of script-line items against an instance.

    ``classes`` maps the graph's node ids to class names and ``id_mapping`` the
    program's (class, instance number) to node ids; the rule is
    :func:`reduction_lab.virtualhome.scripts.to_node_ids` (``(n)`` is node n when node n is
    of that class, else instance n of the class or of one of ``aliases(class)``, the
    names VirtualHome's preparation may have renamed it to). Items that are not script lines
    (``find(2)``, fluents) already name node ids and stay. Errors name the item's file
    (or flag), line and column.
    """
    from reduction_lab.virtualhome.scripts import to_node_ids

    def resolve(item: Item) -> Item:
        if not isinstance(item, Act) or item.source is None:
            return item
        where = item.source.location
        try:
            (line,) = to_node_ids([item.source.line], classes, id_mapping, where.filename, aliases)
        except ReductionLabError as error:
            raise ReductionLabError(error.message, where) from None
        (act,) = skeleton_from_script([line]).items
        return act

    return Skeleton(
        tuple(resolve(item) for item in skeleton.items),
        tuple((name, tuple(resolve(i) for i in body)) for name, body in skeleton.subtasks),
    )


def resolve_for_instance(
    skeleton: Skeleton,
    instance: Any,
    aliases: Callable[[str], Iterable[str]] = no_aliases,
) -> Skeleton:
    """:func:`resolve_script_objects` against an instance's graph and id mapping."""
    return resolve_script_objects(skeleton, instance.node_classes(), instance.object_ids(), aliases)


def as_skeleton(value: Skeleton | Sequence[ScriptLine] | Sequence[Item] | str) -> Skeleton:
    """Accept a skeleton, script lines in node-id form, skeleton items, or skeleton text."""
    if isinstance(value, Skeleton):
        return value
    if isinstance(value, str):
        return parse_skeleton(value)
    items = list(value)
    if all(isinstance(item, ScriptLine) for item in items):
        return skeleton_from_script(items)  # type: ignore[arg-type]
    if all(isinstance(item, Act | Spec | Subtask) for item in items):
        return _validated(Skeleton(tuple(items)), "<skeleton>")  # type: ignore[arg-type]
    raise ReductionLabError("a skeleton is script lines or skeleton items, not a mixture")
