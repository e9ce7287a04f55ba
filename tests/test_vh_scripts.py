"""VirtualHome script lines: parsing, formatting, resolving to node ids, clear errors."""

from __future__ import annotations

import pytest

from reduction_lab.errors import ReductionLabError
from reduction_lab.virtualhome.scripts import (
    ACTION_ARITY,
    ScriptObject,
    format_script,
    parse_line,
    parse_script,
    to_node_ids,
)


def test_parses_node_id_lines() -> None:
    line = parse_line("[PUTIN] <cup> (27) <sink> (41)")
    assert line.action == "PUTIN"
    assert line.objects == (ScriptObject("cup", 27), ScriptObject("sink", 41))
    assert line.node_ids() == (27, 41)
    assert line.format() == "[PUTIN] <cup> (27) <sink> (41)"


def test_parses_class_instance_and_dump_forms() -> None:
    assert parse_line("[Walk] <Living Room> (1)").objects == (ScriptObject("living_room", 1),)
    dumped = parse_line("[Grab] <cup> (1.2001)")
    assert dumped.objects == (ScriptObject("cup", 1, 2001),)
    assert dumped.format() == "[GRAB] <cup> (2001)"
    assert parse_line("[StandUp]").objects == ()


def test_script_skips_titles_blank_lines_and_comments() -> None:
    text = "Work\nwork on the computer\n\n# a comment\n[Walk] <home_office> (1)\n[StandUp]\n"
    lines = parse_script(text)
    assert [line.action for line in lines] == ["WALK", "STANDUP"]
    assert format_script(lines) == "[WALK] <home_office> (1)\n[STANDUP]\n"


def test_knows_the_executor_actions() -> None:
    assert len(ACTION_ARITY) == 45  # VirtualHome's Action enum, LOOKAT_MEDIUM an alias
    assert ACTION_ARITY["PUTBACK"] == 2 and ACTION_ARITY["SLEEP"] == 0


@pytest.mark.parametrize(
    ("text", "message", "column"),
    [
        ("[Fly] <cup> (1)", "unknown action [Fly]", 2),
        ("<cup> [Walk] (1)", "malformed script line", 1),
        ("[Walk] <cup> 1", "malformed object", 8),
        ("[PutIn] <cup> (1)", "takes 2 object(s), got 1", 1),
    ],
)
def test_bad_lines_name_file_line_and_column(text: str, message: str, column: int) -> None:
    with pytest.raises(ReductionLabError) as caught:
        parse_script(f"[Walk] <kitchen> (1)\n{text}\n", filename="plan.txt")
    assert message in str(caught.value)
    assert str(caught.value).startswith(f"plan.txt:2:{column}:")


def test_resolves_both_forms_to_node_ids() -> None:
    classes = {11: "kitchen", 27: "cup", 41: "sink"}
    mapping = {("kitchen", 1): 11, ("cup", 1): 27}
    lines = parse_script("[Walk] <kitchen> (1)\n[Grab] <cup> (27)\n[PutIn] <cup> (1) <sink> (41)")
    resolved = to_node_ids(lines, classes, mapping)
    assert [line.node_ids() for line in resolved] == [(11,), (27,), (27, 41)]
    assert format_script(resolved).splitlines()[0] == "[WALK] <kitchen> (11)"


def test_unknown_object_id_is_a_clear_error() -> None:
    lines = parse_script("[Walk] <kitchen> (1)\n[Grab] <cup> (99)\n")
    with pytest.raises(ReductionLabError, match=r"plan.txt:2:1: .*neither a node id"):
        to_node_ids(lines, {11: "kitchen"}, {("kitchen", 1): 11}, filename="plan.txt")
