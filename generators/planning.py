"""Small planning problems with skeleton plans, in the paper's encoding style.

The encoding follows Listing "ASP Encoding for wash and find": fluents
``h(f(o),t)``, actions ``occurs(a(o),t)`` (one per step, a choice rule),
preconditions as constraints, effect axioms, frame axioms with ``not -h``, and
the skeleton plan as ``goal`` rules with a final check. The horizon is fixed
(the base part of the paper's incremental program at step t). Fluents and
actions are compound terms, as in the Listing (``occurs(wash(o1),t)``): their
names are function symbols, not constants of HU(Π) (``docs/definitions.md``),
so Π|_HU(Π) ranges its variables over the objects, the robot, the time steps
and ``p`` only. No variable stands for a fluent or an action (there is one
frame axiom per fluent), so no variable needs a compound value, which Π|_D
would not give it. Every rule has at most three variables.

Actions: ``find O`` (O must not be inside a closed container), ``open C``
(C a found container), ``grab O`` (O found, hand empty), ``put O`` (O held),
``wash O`` (O held). Relations ``in(o,c)``, ``on(o,o')`` and ``holds(r,o)``
(the robot holds o initially) are facts, as in VirtualHome's environment graph;
they define the relation R of the paper's closure D*.

The horizon is the length of a shortest solution of (Π, P) (by the paper's
definition of a solution, found by breadth-first search over the states,
:func:`shortest_solution`) plus a slack of 0 or 1 steps, so that Π ∪ Π_P has
answer sets in most problems (Algorithm 1 stops at the first horizon with an
answer set; the slack keeps the later horizons, where Property 1 can fail).

>>> problem = random_problem(3)
>>> problem == random_problem(3)
True
>>> "occurs" in problem.program_text()
True
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from itertools import pairwise

from clingo import Function, Number, Symbol
from hypothesis import strategies as st

from reduction_lab.generators.choices import Chooser, DrawChooser, RandomChooser
from reduction_lab.syntax import Program, parse_program

ROBOT = "r"
ACTIONS = ("find", "open", "grab", "put", "wash")
FLUENTS = ("found", "open", "held", "clean")
OBJECT_NAMES = ("o1", "o2", "o3", "o4", "o5")
Action = tuple[str, str]  # (action name, object)
NUMBER = Number(0).type


@dataclass(frozen=True)
class PlanningProblem:
    """A planning problem (Π, P): objects, relations, initial state, skeleton, horizon."""

    objects: tuple[str, ...]
    containers: tuple[str, ...]
    relations: tuple[tuple[str, str, str], ...]
    initial: tuple[tuple[str, str], ...]
    skeleton: tuple[Action, ...]
    horizon: int

    def __repr__(self) -> str:
        plan = "; ".join(f"{a} {o}" for a, o in self.skeleton)
        return f"PlanningProblem<objects={self.objects} P={plan} horizon={self.horizon}>"

    # --- the encodings -------------------------------------------------------------------

    def domain_text(self, horizon: int | None = None) -> str:
        """Π: domain, actions, preconditions, effects and frame axioms (Π_domain ∪ Π_step)."""
        n = self.horizon if horizon is None else horizon
        lines = [f"time(0..{n}).", f"step(1..{n}).", f"robot({ROBOT})."]
        lines += [f"object({o})." for o in self.objects]
        lines += [f"container({c})." for c in self.containers]
        lines += [f"{rel}({a},{b})." for rel, a, b in self.relations]
        lines += [f"h({f}({o}),0)." for f, o in self.initial]
        elements = "; ".join(f"occurs({a}(O),T) : object(O)" for a in ACTIONS)
        lines += [
            f"1 {{ {elements} }} 1 :- step(T).",
            # effects
            "h(found(O),T) :- occurs(find(O),T), step(T).",
            "h(open(O),T) :- occurs(open(O),T), step(T).",
            "h(held(O),T) :- occurs(grab(O),T), step(T).",
            "-h(held(O),T) :- occurs(put(O),T), step(T).",
            "h(clean(O),T) :- occurs(wash(O),T), step(T).",
            # preconditions
            "hidden(O,T) :- in(O,C), not h(open(C),T), time(T).",
            ":- occurs(find(O),T), hidden(O,T-1), step(T).",
            ":- occurs(open(O),T), not container(O), step(T).",
            ":- occurs(open(O),T), not h(found(O),T-1), step(T).",
            ":- occurs(grab(O),T), not h(found(O),T-1), step(T).",
            "holding(T) :- h(held(O),T), time(T).",
            ":- occurs(grab(O),T), holding(T-1), step(T).",
            ":- occurs(put(O),T), not h(held(O),T-1), step(T).",
            ":- occurs(wash(O),T), not h(held(O),T-1), step(T).",
        ]
        # frame axioms, one per fluent (the paper's "not -h(f,t)")
        lines += [f"h({f}(O),T) :- h({f}(O),T-1), not -h({f}(O),T), step(T)." for f in FLUENTS]
        return "\n".join(lines) + "\n"

    def skeleton_text(self, horizon: int | None = None, strict: bool = False) -> str:
        """Π_P: the skeleton plan as in the Listing's lines 23-25 and 28.

        ``goal(i,T)`` says subtask i (the i-th action of P) occurs at T, and
        ``goal(p)`` that they occur in order (``T1 <= T2``, as the Listing, or
        ``T1 < T2`` when ``strict``) no later than the horizon (``Tm <= t``, or
        ``Tm = t`` when ``strict``); the check is ``:- not goal(p).``
        """
        n = self.horizon if horizon is None else horizon
        lines = [
            f"goal({i},T) :- occurs({a}({o}),T), step(T)."
            for i, (a, o) in enumerate(self.skeleton, start=1)
        ]
        times = [f"T{i}" for i in range(1, len(self.skeleton) + 1)]
        body = [f"goal({i},{t})" for i, t in enumerate(times, start=1)]
        order = "<" if strict else "<="
        body += [f"{a} {order} {b}" for a, b in pairwise(times)]
        if times:
            body.append(f"{times[-1]} {'=' if strict else '<='} {n}")
        lines.append(f"goal(p) :- {', '.join(body)}." if body else "goal(p).")
        lines.append(":- not goal(p).")
        return "\n".join(lines) + "\n"

    def program_text(self, horizon: int | None = None, strict: bool = False) -> str:
        """Π* = Π ∪ Π_P."""
        return self.domain_text(horizon) + self.skeleton_text(horizon, strict)

    def domain_program(self, horizon: int | None = None) -> Program:
        return parse_program(self.domain_text(horizon), "<planning Π>")

    def program(self, horizon: int | None = None, strict: bool = False) -> Program:
        return parse_program(self.program_text(horizon, strict), "<planning Π*>")

    # --- the closure D* -------------------------------------------------------------------

    def relation_pairs(self) -> frozenset[tuple[Symbol, Symbol]]:
        """R: (o1, o2) for every relation fact rel(o1, o2)."""
        return frozenset((Function(a), Function(b)) for _rel, a, b in self.relations)

    def relevant(self, universe: frozenset[Symbol]) -> frozenset[Symbol]:
        """D, the initial relevant constants: every constant that is not an object
        (time steps, subtask numbers, the robot, ``p``) and the objects the skeleton
        plan mentions."""
        objects = {Function(o) for o in self.objects}
        mentioned = {Function(o) for _a, o in self.skeleton}
        return frozenset(c for c in universe if c not in objects or c in mentioned)

    def closure(self, universe: frozenset[Symbol]) -> frozenset[Symbol]:
        """D*: the least superset of D closed under R (see ``docs/theory-findings.md``
        on the paper's formula, whose union of all closed supersets is HU(Π))."""
        return close_under(self.relevant(universe), self.relation_pairs())


def close_under(
    domain: frozenset[Symbol], pairs: frozenset[tuple[Symbol, Symbol]]
) -> frozenset[Symbol]:
    """The least set ⊇ ``domain`` with (o1, o2) ∈ pairs and o1 in it implying o2 in it."""
    closed = set(domain)
    changed = True
    while changed:
        changed = False
        for a, b in pairs:
            if a in closed and b not in closed:
                closed.add(b)
                changed = True
    return frozenset(closed)


# --- trajectories and the skeleton semantics ---------------------------------------------


@dataclass(frozen=True)
class Trajectory:
    """⟨s0, a1, s1, ..., an, sn⟩: actions by step and states (true fluents) by time."""

    actions: tuple[Action, ...]
    states: tuple[frozenset[tuple[str, str]], ...]

    def __str__(self) -> str:
        return "; ".join(f"{a} {o}" for a, o in self.actions) or "(no action)"


def trajectory(answer: frozenset[Symbol], horizon: int) -> Trajectory:
    """The trajectory an answer set contains (``occurs(a(o),t)`` and ``h(f(o),t)`` atoms)."""
    actions: dict[int, Action] = {}
    states: dict[int, set[tuple[str, str]]] = {t: set() for t in range(horizon + 1)}
    for atom in answer:
        if not atom.positive or len(atom.arguments) != 2 or atom.arguments[1].type != NUMBER:
            continue
        term, t = atom.arguments
        if atom.name == "occurs" and len(term.arguments) == 1:
            actions[t.number] = (term.name, str(term.arguments[0]))
        elif atom.name == "h" and len(term.arguments) == 1 and t.number in states:
            states[t.number].add((term.name, str(term.arguments[0])))
    return Trajectory(
        tuple(actions[t] for t in sorted(actions)),
        tuple(frozenset(states[t]) for t in range(horizon + 1)),
    )


def satisfies(actions: tuple[Action, ...], skeleton: tuple[Action, ...]) -> bool:
    """Whether a trajectory with these actions satisfies the sequence P1; ...; Pm of actions.

    The paper: there are 0 ≤ n¹ ≤ ... ≤ n^{m-1} ≤ n (n⁰ = 0, n^m = n) such that
    each sub-trajectory ⟨s_{n^{i-1}}, ..., s_{n^i}⟩ satisfies P_i, and a
    trajectory satisfies an action a iff a is its last action. A sub-trajectory
    with no action has no last action, so the n^i strictly increase, and the
    last action of the whole trajectory is P_m.
    """
    if not skeleton:
        return True  # the empty sequence: no condition (not generated)

    def match(i: int, start: int) -> bool:
        if i == len(skeleton):
            return start == len(actions)
        ends = [len(actions)] if i == len(skeleton) - 1 else range(start + 1, len(actions) + 1)
        return any(
            actions[end - 1] == skeleton[i] and match(i + 1, end) for end in ends if end > start
        )

    return match(0, 0)


# --- the transition system and shortest solutions ------------------------------------------

State = frozenset[tuple[str, str]]


def applicable(problem: PlanningProblem, state: State) -> list[Action]:
    """The actions whose preconditions (the encoding's constraints) hold in a state."""
    hidden = {o for rel, o, c in problem.relations if rel == "in" and ("open", c) not in state}
    holding = any(fluent == "held" for fluent, _o in state)
    actions: list[Action] = []
    for o in problem.objects:
        if o not in hidden:
            actions.append(("find", o))
        if o in problem.containers and ("found", o) in state:
            actions.append(("open", o))
        if ("found", o) in state and not holding:
            actions.append(("grab", o))
        if ("held", o) in state:
            actions += [("put", o), ("wash", o)]
    return actions


EFFECTS = {"find": "found", "open": "open", "grab": "held", "wash": "clean"}
"""The fluent each action makes true (``put`` makes ``held`` false)."""


def successor(state: State, action: Action) -> State:
    """The effect axioms and the frame axioms (every fluent persists unless ``put``)."""
    name, o = action
    if name == "put":
        return state - {("held", o)}
    return state | {(EFFECTS[name], o)}


def shortest_solution(problem: PlanningProblem, limit: int) -> int | None:
    """The length of a shortest solution of (Π, P) (:func:`satisfies`), if one has at most
    ``limit`` actions: breadth-first search over (state, number of subtasks P₁, ..., P_{m-1}
    matched so far, earliest first); a solution ends with P_m once P₁ ... P_{m-1} are matched.
    """
    skeleton = problem.skeleton
    if not skeleton:
        return 0
    last = len(skeleton) - 1
    frontier = {(frozenset(problem.initial), 0)}
    seen = set(frontier)
    for length in range(1, limit + 1):
        following = set()
        for state, matched in frontier:
            for action in applicable(problem, state):
                if matched == last and action == skeleton[last]:
                    return length
                advanced = matched + (matched < last and action == skeleton[matched])
                node = (successor(state, action), advanced)
                if node not in seen:
                    seen.add(node)
                    following.add(node)
        frontier = following
    return None


# --- generation --------------------------------------------------------------------------

MAX_HORIZON = 6
"""The default bound on the horizon (Π|_HU(Π) has about |objects| + horizon + 3 constants)."""


def build_problem(
    chooser: Chooser, max_objects: int = 3, max_horizon: int = MAX_HORIZON
) -> PlanningProblem:
    """A random problem: objects, some containers holding others, an initial state, a
    skeleton of 1-3 actions (consecutive repeats possible; ``open`` only of a container)
    and a horizon: the length of a shortest solution plus a slack of 0 or 1, at most
    ``max_horizon`` (the skeleton's length when no solution is that short)."""
    objects = OBJECT_NAMES[: chooser.integer(1, max_objects)]
    containers = tuple(o for o in objects[1:] if chooser.flag(0.5))
    relations: list[tuple[str, str, str]] = []
    for o in objects:
        if containers and chooser.flag(0.4):
            c = chooser.choice(containers)
            if c != o:
                relations.append(("in", o, c))
        elif chooser.flag(0.3):
            other = chooser.choice(objects)
            if other != o:
                relations.append(("on", o, other))
    initial: list[tuple[str, str]] = []
    for o in objects:
        for fluent in ("found", "open", "clean"):
            if (fluent != "open" or o in containers) and chooser.flag(0.25):
                initial.append((fluent, o))
    if chooser.flag(0.25):
        held = chooser.choice(objects)
        initial.append(("held", held))
        relations.append(("holds", ROBOT, held))
    names = ACTIONS if containers else tuple(a for a in ACTIONS if a != "open")

    def subtask(c: Chooser) -> Action:
        name = c.choice(names)
        return name, c.choice(containers if name == "open" else objects)

    skeleton = tuple(chooser.items(1, min(3, max_horizon), subtask))
    slack = chooser.integer(0, 1)
    problem = PlanningProblem(
        objects, containers, tuple(relations), tuple(initial), skeleton, len(skeleton)
    )
    shortest = shortest_solution(problem, max_horizon)
    horizon = min(max_horizon, len(skeleton) if shortest is None else shortest + slack)
    return replace(problem, horizon=horizon)


def random_problem(
    seed: int, max_objects: int = 3, max_horizon: int = MAX_HORIZON
) -> PlanningProblem:
    """The random planning problem of a seed."""
    return build_problem(RandomChooser.from_seed(seed), max_objects, max_horizon)


def problems(
    max_objects: int = 3, max_horizon: int = MAX_HORIZON
) -> st.SearchStrategy[PlanningProblem]:
    """Hypothesis strategy for planning problems (shrinks to one object, ``find o1``,
    horizon 1)."""

    @st.composite
    def strategy(draw: st.DrawFn) -> PlanningProblem:
        return build_problem(DrawChooser(draw), max_objects, max_horizon)

    return strategy()
