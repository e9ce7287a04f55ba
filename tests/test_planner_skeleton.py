"""Skeleton plans: parsing, the paper's satisfaction semantics, and the ASP encoding.

The encoding is checked against the definition (Section "Answer Set Planning with
Skeleton Plans") by brute force: on a toy domain where every action sequence and
every state sequence is a trajectory, the answer sets of the encoding at horizon n
are exactly the trajectories of length n that satisfy the skeleton.
"""

from __future__ import annotations

import itertools

import clingo
import pytest
from hypothesis import given
from hypothesis import strategies as st

from reduction_lab.errors import ReductionLabError, SourceLocation
from reduction_lab.skeletons.encoding import encode
from reduction_lab.skeletons.language import (
    Act,
    And,
    Fluent,
    Not,
    Or,
    Skeleton,
    Spec,
    Subtask,
    satisfies,
    skeleton_from_script,
)
from reduction_lab.skeletons.parsing import parse_skeleton, require_items
from reduction_lab.skeletons.resolution import resolve_script_objects
from reduction_lab.virtualhome.scripts import parse_script

FIND2, WASH2 = Act("FIND", (2,)), Act("WASH", (2,))


def test_the_papers_example_in_three_syntaxes() -> None:
    text = parse_skeleton("find(2); wash(2)")
    script = parse_skeleton("[FIND] <clothes_shirt> (2)\n[WASH] <clothes_shirt> (2)\n")
    as_json = parse_skeleton('[{"action": "find", "args": [2]}, "wash(2)"]')
    assert text.flat() == script.flat() == as_json.flat() == (FIND2, WASH2)


def test_subtasks_flatten_and_fluent_specifications_parse() -> None:
    skeleton = parse_skeleton(
        "define clean_it: find(2); wash(2)  % a subtask\n"
        "clean_it; {state(2,clean) & !(in(2,3) | on(2,4))}\n"
    )
    formula = And((Fluent("state(2,clean)"), Not(Or((Fluent("in(2,3)"), Fluent("on(2,4)"))))))
    assert skeleton.items == (Subtask("clean_it"), Spec(formula))
    assert skeleton.flat() == (FIND2, WASH2, Spec(formula))
    assert skeleton.objects() == {2, 3, 4}
    again = parse_skeleton(str(skeleton))
    assert again.flat() == skeleton.flat()


def test_json_with_subtasks_and_connectives() -> None:
    skeleton = parse_skeleton(
        '{"plan": [{"subtask": "s"}, {"and": [{"fluent": "state(2,clean)"},'
        ' {"not": "state(2,dirty)"}]}], "subtasks": {"s": ["find(2)"]}}'
    )
    assert skeleton.flat() == (
        FIND2,
        Spec(And((Fluent("state(2,clean)"), Not(Fluent("state(2,dirty)"))))),
    )


@pytest.mark.parametrize(
    ("text", "fragment", "column"),
    [
        ("find(2); fly(3)", "unknown action 'fly'", 10),
        ("find(2,3)", "find takes 1 object(s)", 1),
        ("find(2); {state(2,clean) &}", "ends too early", 10),
        ("define a: b\ndefine b: a\na", "circular subtask", 1),
        ("nosuch", "undefined subtask", 1),
        ("define walk: find(2)\nwalk(1)", "is an action name", 8),
        ("find(x)", "node ids", 1),
    ],
)
def test_bad_skeletons_name_the_place(text: str, fragment: str, column: int) -> None:
    with pytest.raises(ReductionLabError) as raised:
        parse_skeleton(text, "plan.txt")
    assert fragment in str(raised.value)
    assert raised.value.location is not None
    assert raised.value.location.filename == "plan.txt"
    assert raised.value.location.column == column


def test_invalid_json_names_line_and_column() -> None:
    with pytest.raises(ReductionLabError) as raised:
        parse_skeleton('{"plan": [\n  "find(2)",,\n]}', "p.json")
    assert raised.value.location is not None
    assert (raised.value.location.filename, raised.value.location.line) == ("p.json", 2)


def test_script_lines_keep_their_node_ids() -> None:
    lines = parse_script("[PUTIN] <cup> (27) <sink> (41)\n[STANDUP]\n")
    skeleton = skeleton_from_script(lines)
    assert [a.term() for a in skeleton.actions()] == ["putin(27,41)", "standup"]


@pytest.mark.parametrize(
    "text",
    [
        "[WALK] <kitchen> (1); [PUTIN] <cup> (1) <fridge> (1)",
        "[WALK] <kitchen> (1)\n[PUTIN] <cup> (1) <fridge> (1)\n",
        "[WALK] <kitchen> (1);[PUTIN] <cup> (1) <fridge> (1);",
        "walk(2); [PUTIN] <cup> (1) <fridge> (1)  % mixed forms",
        '["[WALK] <kitchen> (1)", "[PUTIN] <cup> (1) <fridge> (1)"]',
    ],
)
def test_script_lines_joined_by_semicolons_or_lines_resolve_alike(text: str) -> None:
    # (n) is the program's instance number where node n is not of that class
    classes = {1: "character", 2: "kitchen", 4: "cup", 5: "fridge"}
    mapping = {("kitchen", 1): 2, ("cup", 1): 4, ("fridge", 1): 5}
    skeleton = resolve_script_objects(parse_skeleton(text), classes, mapping)
    assert [a.term() for a in skeleton.actions()] == ["walk(2)", "putin(4,5)"]
    assert [a.names for a in skeleton.actions()][1] == ("cup", "fridge")
    # node ids stay node ids; a resolved skeleton resolves to itself
    again = resolve_script_objects(parse_skeleton("[FIND] <cup> (4); find(5)"), classes, mapping)
    assert [a.term() for a in again.actions()] == ["find(4)", "find(5)"]
    assert resolve_script_objects(skeleton, classes, mapping).flat() == skeleton.flat()


def test_script_objects_resolve_through_the_names_the_preparation_renamed_them_to() -> None:
    # VirtualHome's preparation renames a program's <tv> to the scene's television;
    # the planner passes the simulator's aliases (pipeline.script_aliases), as vh execute does
    classes = {1: "character", 42: "television"}
    mapping = {("television", 1): 42}
    skeleton = parse_skeleton("[SWITCHON] <tv> (1)", "--skeleton")
    # without the aliases <tv> (1) is neither node 1 (the character) nor a tv of the task
    with pytest.raises(ReductionLabError, match=r"--skeleton:1:12: object <tv> \(1\)"):
        resolve_script_objects(skeleton, classes, mapping)
    aliases = {"tv": ["television"]}
    resolved = resolve_script_objects(skeleton, classes, mapping, lambda n: aliases.get(n, []))
    assert [a.term() for a in resolved.actions()] == ["switchon(42)"]


@pytest.mark.parametrize(
    ("text", "fragment", "line", "column"),
    [
        ("[WALK] <kitchen> (1); [FIND] <cup>", "malformed object '<cup>'", 1, 30),
        ("[WALK] <kitchen> (1); [FIND]", "[FIND] takes 1 object(s), got 0", 1, 23),
        ("[WALK] <kitchen> (1); [JUMP] <cup> (4)", "unknown action [JUMP]", 1, 24),
        ("find(4)\n  [FIND] <cup> (4) <x>", "malformed object '<x>'", 2, 20),
        ("find(4); [FIND] cup (4)", "malformed object 'cup (4)'", 1, 17),
    ],
)
def test_malformed_script_items_name_line_and_column(
    text: str, fragment: str, line: int, column: int
) -> None:
    with pytest.raises(ReductionLabError) as raised:
        parse_skeleton(text, "--skeleton")
    assert fragment in str(raised.value)
    assert raised.value.location == SourceLocation("--skeleton", line, column)


def test_unresolvable_script_objects_name_the_item() -> None:
    skeleton = parse_skeleton("find(4); [GRAB] <cup> (77)", "--skeleton")
    with pytest.raises(ReductionLabError) as raised:
        resolve_script_objects(skeleton, {4: "cup"}, {})
    # the column is the object's, inside the item that starts at column 10
    assert str(raised.value).startswith("--skeleton:1:17: object <cup> (77)")


@pytest.mark.parametrize(
    ("text", "column", "found"),
    [
        ("[FIND] <unicorn> (1)", 8, "node 1 (a <character>)"),
        ("find(4); [SWITCHON] <mouse> (7)", 21, "node 7 (a <lamp>)"),
        ('["[GRAB] <cup> (4)", "[FIND] <unicorn> (5)"]', 8, "node 5 (a <fridge>)"),
    ],
)
def test_a_script_object_of_another_class_than_its_node_is_an_error(
    text: str, column: int, found: str
) -> None:
    # (n) is node n only when node n is of that class; never silently another object
    classes = {1: "character", 4: "cup", 5: "fridge", 7: "lamp"}
    with pytest.raises(ReductionLabError) as raised:
        resolve_script_objects(parse_skeleton(text, "--skeleton"), classes, {("cup", 1): 4})
    assert str(raised.value).startswith(f"--skeleton:1:{column}: object <")
    assert found in str(raised.value)


@pytest.mark.parametrize("text", ["", "   ", ";;;", "[]", "% x", "# x\n;\n", '{"plan": []}'])
def test_a_skeleton_without_items_is_refused_whatever_its_form(text: str) -> None:
    with pytest.raises(ReductionLabError, match=r"^--skeleton: the skeleton has no items$"):
        require_items(parse_skeleton(text, "--skeleton"), "--skeleton")
    assert require_items(parse_skeleton("find(2)")).flat() == (Act("FIND", (2,)),)


def test_a_fluent_item_alone_is_not_json() -> None:
    assert parse_skeleton("{state(2,clean)}").flat() == (Spec(Fluent("state(2,clean)")),)


def test_satisfaction_follows_the_definition() -> None:
    s = frozenset[str]
    states = [s(), s(), s({"state(2,clean)"})]
    assert satisfies(Skeleton((FIND2, WASH2)), ["find(2)", "wash(2)"], states)
    # the last action must be the skeleton's last item (n^m = n)
    assert not satisfies(Skeleton((FIND2,)), ["find(2)", "wash(2)"], states)
    # two equal consecutive items need two steps
    assert not satisfies(Skeleton((FIND2, FIND2)), ["walk(1)", "find(2)"], states)
    assert satisfies(Skeleton((FIND2, FIND2)), ["find(2)", "find(2)"], states)
    # a fluent item may be satisfied without an action of its own
    assert satisfies(
        Skeleton((WASH2, Spec(Fluent("state(2,clean)")))), ["find(2)", "wash(2)"], states
    )
    assert satisfies(Skeleton(()), [], [s()])


# --- the encoding against the definition, by brute force ------------------------------

ACTIONS = (Act("WALK", (1,)), Act("GRAB", (1,)), Act("WALK", (2,)))
FLUENTS = ("state(1,on)", "in(1,2)")

TOY = (
    "#program base.\nact(walk(1)). act(grab(1)). act(walk(2)).\n"
    "fl(state(1,on)). fl(in(1,2)).\n{ h(F,0) : fl(F) }.\n"
    "#program step(t).\n1 { occurs(A,t) : act(A) } 1.\n{ h(F,t) : fl(F) }.\n"
)

formulas = st.recursive(
    st.sampled_from([Fluent(f) for f in FLUENTS]),
    lambda inner: st.one_of(
        inner.map(Not),
        st.lists(inner, min_size=0, max_size=2).map(lambda xs: And(tuple(xs))),
        st.lists(inner, min_size=1, max_size=2).map(lambda xs: Or(tuple(xs))),
    ),
    max_leaves=3,
)
parts = st.one_of(st.sampled_from(ACTIONS), formulas.map(Spec))


def encoded_trajectories(skeleton: Skeleton, n: int) -> set[tuple[tuple[str, ...], tuple]]:
    encoding = encode(skeleton)
    ctl = clingo.Control(["--warn=none", "0"])
    ctl.add("base", [], TOY + "#program base.\n" + encoding.base)
    ctl.add("step", ["t"], encoding.step)
    ctl.add("check", ["t"], encoding.check)
    ctl.add("base", [], "#show occurs/2. #show h/2.")
    ctl.ground(
        [
            ("base", []),
            *(("step", [clingo.Number(t)]) for t in range(1, n + 1)),
            ("check", [clingo.Number(n)]),
        ]
    )
    ctl.assign_external(clingo.Function("query", [clingo.Number(n)]), True)
    found = set()
    with ctl.solve(yield_=True) as handle:
        for model in handle:
            actions = [""] * n
            states: list[set[str]] = [set() for _ in range(n + 1)]
            for symbol in model.symbols(shown=True):
                if symbol.name == "occurs":
                    actions[symbol.arguments[1].number - 1] = str(symbol.arguments[0])
                else:
                    states[symbol.arguments[1].number].add(str(symbol.arguments[0]))
            found.add((tuple(actions), tuple(frozenset(x) for x in states)))
    return found


def brute_force(skeleton: Skeleton, n: int) -> set[tuple[tuple[str, ...], tuple]]:
    subsets = [
        frozenset(c) for k in range(len(FLUENTS) + 1) for c in itertools.combinations(FLUENTS, k)
    ]
    found = set()
    for actions in itertools.product([a.term() for a in ACTIONS], repeat=n):
        for states in itertools.product(subsets, repeat=n + 1):
            if satisfies(skeleton, list(actions), list(states)):
                found.add((tuple(actions), tuple(states)))
    return found


@given(st.lists(parts, min_size=0, max_size=3), st.integers(min_value=0, max_value=2))
def test_the_encoding_has_exactly_the_satisfying_trajectories(items: list, n: int) -> None:
    skeleton = Skeleton(tuple(items))
    assert encoded_trajectories(skeleton, n) == brute_force(skeleton, n)


def test_the_encoding_on_horizon_three() -> None:
    skeleton = Skeleton((ACTIONS[0], Spec(Fluent("state(1,on)")), ACTIONS[0]))
    satisfying = brute_force(skeleton, 3)
    assert satisfying  # equal sets of nothing would show nothing
    assert encoded_trajectories(skeleton, 3) == satisfying
    assert encode(skeleton).actions == 2
