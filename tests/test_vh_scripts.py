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
    with pytest.raises(ReductionLabError, match=r"plan.txt:2:8: object <cup> \(99\) is neither"):
        to_node_ids(lines, {11: "kitchen"}, {("kitchen", 1): 11}, filename="plan.txt")


CLASSES = {1: "bathroom", 11: "dining_room", 27: "cup", 417: "computer"}


@pytest.mark.parametrize(
    ("text", "column", "found"),
    [
        ("[FIND] <unicorn> (1)", 8, "node 1 (a <bathroom>)"),
        ("[SWITCHON] <mouse> (417)", 12, "node 417 (a <computer>)"),
        ("[PUTIN] <cup> (27) <unicorn> (417)", 20, "node 417 (a <computer>)"),
    ],
)
def test_a_number_is_never_taken_as_a_node_of_another_class(
    text: str, column: int, found: str
) -> None:
    # (n) is node n only when node n is of the line's class; here it is not, and the
    # task has no instance n of that class either.
    (line,) = parse_script(f"# a comment\n\n{text}\n")
    with pytest.raises(ReductionLabError) as caught:
        to_node_ids([line], CLASSES, {("cup", 1): 27}, filename="plan.txt")
    assert str(caught.value).startswith(f"plan.txt:3:{column}: object <")
    assert found in str(caught.value) and "among the task's objects" in str(caught.value)


def test_a_class_mismatch_falls_back_to_the_instance_number() -> None:
    # <cup> (1): node 1 is a bathroom, so (1) is the program's cup 1, node 27.
    (line,) = parse_script("[GRAB] <cup> (1)")
    assert to_node_ids([line], CLASSES, {("cup", 1): 27})[0].node_ids() == (27,)


def test_a_renamed_class_matches_its_node_and_its_instances() -> None:
    def aliases(name: str) -> list[str]:
        return ["dining_room"] if name == "kitchen" else []

    lines = parse_script("[WALK] <kitchen> (11)\n[WALK] <kitchen> (1)")
    with pytest.raises(ReductionLabError, match="neither node 11"):
        to_node_ids(lines[:1], CLASSES, {})
    resolved = to_node_ids(lines, CLASSES, {("dining_room", 1): 11}, aliases=aliases)
    assert [line.format() for line in resolved] == ["[WALK] <dining_room> (11)"] * 2


def test_a_class_name_with_control_characters_is_refused_without_echoing_them() -> None:
    with pytest.raises(ReductionLabError) as caught:
        parse_script("[FIND] <cup\x1b[31m> (1)", filename="plan.txt")
    assert str(caught.value).startswith("plan.txt:1:8: malformed object")
    assert "\x1b" not in str(caught.value) and "\\x1b" in str(caught.value)
