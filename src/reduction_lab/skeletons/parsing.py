"""Reading skeleton plans: the text syntax and its JSON form (see
:mod:`reduction_lab.skeletons.language` for both and for what the items mean).

Errors name the file (or flag), line and column of the offending item.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import replace
from typing import Any

from reduction_lab.errors import ReductionLabError, SourceLocation
from reduction_lab.skeletons.language import (
    Act,
    And,
    Fluent,
    Formula,
    Item,
    Not,
    Or,
    ScriptSource,
    Skeleton,
    Spec,
    Subtask,
    skeleton_from_script,
)
from reduction_lab.virtualhome.scripts import ACTION_ARITY, parse_line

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


def require_items(skeleton: Skeleton, filename: str = "<skeleton>") -> Skeleton:
    """``skeleton``, refused when its plan has no items (blank text, only separators or
    comments, ``[]``): a skeleton plan P = p_1; ...; p_n has at least one item, and an
    empty one would constrain nothing (the planner would answer with an empty plan).

    >>> require_items(parse_skeleton("% nothing; here", "plan.txt"), "plan.txt")
    Traceback (most recent call last):
    reduction_lab.errors.ReductionLabError: plan.txt: the skeleton has no items
    """
    if not skeleton.items:
        raise ReductionLabError(f"{filename}: the skeleton has no items")
    return skeleton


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
    return validated(Skeleton(tuple(items), tuple(subtasks)), filename)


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
        return error.relocated(location)
    column = location.column + error.location.column - 1
    return error.relocated(SourceLocation(location.filename, location.line, column))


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
    return validated(Skeleton(_json_items(plan, filename), tuple(subtasks)), filename)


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


def validated(skeleton: Skeleton, filename: str) -> Skeleton:
    names = [name for name, _ in skeleton.subtasks]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise ReductionLabError(
            f"skeleton: subtask {duplicates[0]!r} defined twice", SourceLocation(filename, 1, 1)
        )
    try:
        skeleton.flat()  # undefined or circular subtasks
    except ReductionLabError as error:
        if error.location is not None:
            raise
        raise error.relocated(SourceLocation(filename, 1, 1)) from None
    return skeleton
