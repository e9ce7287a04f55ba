"""D*: the least superset of a seed closed under the program's fact relations."""

from __future__ import annotations

import networkx as nx
import pytest
from clingo import Function, Number
from hypothesis import example, given
from hypothesis import strategies as st

from reduction_lab.errors import ReductionLabError
from reduction_lab.reductions import Property, Verdict, check_all
from reduction_lab.reductions.domain_closure import (
    closed_under,
    compute_closure,
    fact_relations,
    parse_relation,
)
from reduction_lab.syntax import parse_program

HOUSE = parse_program(
    "on(cup,table; plate,table). inside(table,kitchen). inside(bed,bedroom). obj(cup;plate;table;"
    "kitchen;bed;bedroom). near(X,Y) :- on(X,Y). near(X,Z) :- near(X,Y), inside(Y,Z)."
)


def names(constants) -> list[str]:
    return sorted(map(str, constants))


def test_default_relations_are_binary_predicates_defined_only_by_facts() -> None:
    # near/2 is defined by rules, obj/1 is unary: neither is a relation for D*.
    assert fact_relations(HOUSE) == (("inside", 2), ("on", 2))


def test_closure_follows_the_direction_of_the_relation() -> None:
    assert names(compute_closure(HOUSE, [Function("cup")]).domain) == ["cup", "kitchen", "table"]
    assert names(compute_closure(HOUSE, [Function("table")]).domain) == ["kitchen", "table"]
    only_on = compute_closure(HOUSE, [Function("cup")], [("on", 2)])
    assert names(only_on.domain) == ["cup", "table"]
    assert names(only_on.added) == ["table"]


def test_relation_flags() -> None:
    assert parse_relation(" on/2 ") == ("on", 2)
    for bad in ("on", "on/x", "/2", "obj/1"):
        with pytest.raises(ReductionLabError):
            parse_relation(bad)
    with pytest.raises(ReductionLabError, match="under/2"):
        compute_closure(HOUSE, [Function("cup")], [("under", 2)])


pairs_strategy = st.lists(st.tuples(st.integers(0, 6), st.integers(0, 6)), max_size=12)


@given(pairs=pairs_strategy, seed=st.sets(st.integers(0, 6), min_size=1, max_size=3))
@example(pairs=[(0, 1), (1, 2), (2, 0)], seed={0})
@example(pairs=[(1, 0)], seed={0})
def test_closure_is_the_least_closed_superset(pairs, seed) -> None:
    closed = closed_under(seed, pairs)
    assert seed <= closed
    assert all(second in closed for first, second in pairs if first in closed)
    graph = nx.DiGraph(pairs)
    graph.add_nodes_from(seed)
    reachable = set().union(*(nx.descendants(graph, s) | {s} for s in seed))
    assert closed == reachable


def test_closure_over_program_facts_matches_the_reachability_in_the_facts() -> None:
    text = " ".join(f"r(c{i},c{(i * 3) % 7})." for i in range(7)) + " u(c0;c1;c2;c3;c4;c5;c6)."
    closure = compute_closure(parse_program(text), [Function("c1")])
    assert names(closure.domain) == ["c1", "c2", "c3", "c4", "c5", "c6"]  # c0 is a fixpoint


def test_planning_like_closure_is_loop_admissible() -> None:
    # Objects relevant to the task (cup) pull in what they stand on (table); the bed
    # and its room stay out; every rule is restricted by a domain predicate.
    program = parse_program(
        "on(cup,table). on(book,shelf). obj(cup;table;book;shelf). "
        "{ pick(X) } :- obj(X). :- pick(X), pick(Y), X != Y. "
        "clear(Y) :- obj(Y), not covered(Y). covered(Y) :- on(X,Y), not pick(X)."
    )
    closure = compute_closure(program, [Function("cup")])
    assert names(closure.domain) == ["cup", "table"]
    report = check_all(program, closure.domain, [Property.ADMISSIBLE, Property.LOOP_ADMISSIBLE])
    assert [r.verdict for r in report.results] == [Verdict.HOLDS, Verdict.HOLDS]


TOY_PLANNING = """
#const n=2.
time(0..n).
obj(cup;plate;table;book;shelf;lamp).
on(cup,plate). on(plate,table). on(book,shelf). on(lamp,shelf).
grabbable(cup;plate;book;lamp).
holds(on(X,Y),0) :- on(X,Y).
{ grab(X,T) : grabbable(X) } 1 :- time(T), T < n.
free(X,T) :- obj(X), time(T), not covered(X,T).
covered(Y,T) :- holds(on(X,Y),T), obj(X).
:- grab(X,T), not free(X,T).
holding(X,T+1) :- grab(X,T), time(T).
holding(X,T+1) :- holding(X,T), time(T), T < n.
holds(on(X,Y),T+1) :- holds(on(X,Y),T), time(T), T < n, not grab(X,T).
:- grab(X,T), holding(Y,T).
:- not holding(cup,n).
"""


def test_toy_planning_d_star_needs_the_time_steps_in_the_seed() -> None:
    program = parse_program(TOY_PLANNING)
    objects_only = compute_closure(program, [Function("cup")])
    assert names(objects_only.domain) == ["cup", "plate", "table"]
    report = check_all(program, objects_only.domain)
    # Without time steps Π|_D cannot reach the goal: admissible only vacuously, not safe.
    assert report.result("admissible").verdict == Verdict.HOLDS
    assert "vacuously" in report.result("admissible").explanation
    assert report.result("safe").verdict == Verdict.FAILS
    seed = [Function("cup"), *(Number(t) for t in range(3))]
    with_time = compute_closure(program, seed)
    report = check_all(program, with_time.domain)
    assert [r.verdict for r in report.results] == [Verdict.HOLDS] * 3
    assert "vacuously" not in report.result("admissible").explanation
