"""Skeleton items from script lines, resolved against a task instance.

A script-line item ``[GRAB] <mug> (1)`` names an object by class and instance number;
resolving it against an instance's graph and id mapping gives node ids
(:func:`reduction_lab.virtualhome.scripts.to_node_ids`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

from reduction_lab.errors import ReductionLabError, SourceLocation
from reduction_lab.skeletons.language import (
    Act,
    Item,
    Skeleton,
    Spec,
    Subtask,
    skeleton_from_script,
)
from reduction_lab.skeletons.parsing import parse_skeleton, validated
from reduction_lab.virtualhome.scripts import ScriptLine, no_aliases


def resolve_script_objects(
    skeleton: Skeleton,
    classes: Mapping[int, str],
    id_mapping: Mapping[tuple[str, int], int],
    aliases: Callable[[str], Iterable[str]] = no_aliases,
) -> Skeleton:
    """Resolve the ``<class> (n)`` objects of script-line items against an instance.

    ``classes`` maps the graph's node ids to class names and ``id_mapping`` the
    program's (class, instance number) to node ids; the rule is
    :func:`reduction_lab.virtualhome.scripts.to_node_ids`: ``(n)`` is node n when node n
    is of that class or of one of ``aliases(class)`` (the names VirtualHome's preparation
    may have renamed it to), else instance n of the class or of an alias; when neither
    is there it is an error, never another class's node. Items that are not script lines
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
            # the error's column is within the item's text: count it from the item's start
            column = where.column + (error.location.column - 1 if error.location else 0)
            raise error.relocated(SourceLocation(where.filename, where.line, column)) from None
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
        return validated(Skeleton(tuple(items)), "<skeleton>")  # type: ignore[arg-type]
    raise ReductionLabError("a skeleton is script lines or skeleton items, not a mixture")
