"""A skeleton plan as ASP rules (CLMASP paper, Listing "ASP Encoding for wash and find").

The Listing encodes P = find(2); wash(2) as ``goal(subtask(p,find(2),1),t) :-
occurs(find(2),t)`` per item and one rule ``goal(p,t) :- goal(...,T1), ...,
goal(...,Tm), T1<=T2, ..., Tm<=t`` with m time variables, checked by ``:- query(t),
not goal(p,t)``. Two changes make it exact and incremental (both are findings of
the theory suite, ``docs/theory-findings.md``, Property 1 repaired):

* the order is strict between actions (one action per step, so two equal
  consecutive actions need two steps) and the last item ends at t (n^m = n);
* the m-variable rule, which grounds O(t^m) instances, is replaced by the chain
  ``ready(i,t)`` = "items 1..i are satisfied by the trajectory up to some n^i ≤ t"::

      goal(subtask(p,a,i),t) :- ready(i-1,t-1), occurs(a,t).      % an action a
      goal(subtask(p,φ,i),t) :- ready(i-1,t), φ holds at t.       % a fluent spec φ
      ready(i,t) :- goal(subtask(p,_,i),t).    ready(i,t) :- ready(i,t-1).
      goal(p,t) :- goal(subtask(p,_,m),t).

  which is O(m) rules per step and has the same answer sets' trajectories.

A fluent f holds at t when ``h(f,t)`` (a fluent of the world model) or ``s(f)`` (a
static relation or state, which the world model keeps out of ``h``). Formulas get
one auxiliary atom ``sk_phi(k,t)`` per subformula k (negation is stratified).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from reduction_lab.skeletons.language import (
    Act,
    And,
    Fluent,
    Formula,
    Not,
    Or,
    Part,
    Skeleton,
    Spec,
)

CHECK = "#external query(t).\n:- query(t), not goal(p,t).\n"


@dataclass(frozen=True)
class SkeletonEncoding:
    """The rules of a skeleton: ``base`` (time 0), ``step`` (``#program step(t)``), check."""

    base: str
    step: str
    check: str = CHECK
    actions: int = 0  # the number of action items: no shorter plan can satisfy it

    def program(self) -> str:
        """All three parts as one text with ``#program`` directives."""
        return (
            f"#program base.\n{self.base}#program step(t).\n{self.step}"
            f"#program check(t).\n{self.check}"
        )


def encode(skeleton: Skeleton) -> SkeletonEncoding:
    """The skeleton's rules, for the world model's ``base`` / ``step(t)`` / ``check(t)``."""
    parts = skeleton.flat()
    formulas: list[str] = []
    compiled: dict[int, int] = {}  # part index -> formula id
    counter = [0]

    def compile_formula(formula: Formula) -> int:
        counter[0] += 1
        k = counter[0]
        if isinstance(formula, Fluent):
            formulas.append(f"sk_phi({k},{{t}}) :- h({formula.term},{{t}}).")
            formulas.append(f"sk_phi({k},{{t}}) :- s({formula.term}).")
        elif isinstance(formula, Not):
            j = compile_formula(formula.operand)
            formulas.append(f"sk_phi({k},{{t}}) :- not sk_phi({j},{{t}}).")
        elif isinstance(formula, And):
            body = [f"sk_phi({compile_formula(o)},{{t}})" for o in formula.operands]
            formulas.append(f"sk_phi({k},{{t}})" + (f" :- {', '.join(body)}." if body else "."))
        elif isinstance(formula, Or):
            for operand in formula.operands:
                formulas.append(f"sk_phi({k},{{t}}) :- sk_phi({compile_formula(operand)},{{t}}).")
        return k

    for index, part in enumerate(parts, start=1):
        if not isinstance(part, Act):
            compiled[index] = compile_formula(part.formula)

    m = len(parts)
    base = ["ready(0,0)."]
    step = ["ready(0,t)."]
    for index, part in enumerate(parts, start=1):
        label = _label(part)
        head = f"goal(subtask(p,{label},{index}),{{t}})"
        if isinstance(part, Act):
            step.append(f"{head.format(t='t')} :- ready({index - 1},t-1), occurs({part.term()},t).")
        else:
            body = f"ready({index - 1},{{t}}), sk_phi({compiled[index]},{{t}})"
            base.append(f"{head.format(t='0')} :- {body.format(t='0')}.")
            step.append(f"{head.format(t='t')} :- {body.format(t='t')}.")
        for rules, t in ((base, "0"), (step, "t")):
            rules.append(f"ready({index},{t}) :- goal(subtask(p,{label},{index}),{t}).")
        step.append(f"ready({index},t) :- ready({index},t-1).")
    if m == 0:
        base.append("goal(p,0).")
        step.append("goal(p,t).")
    else:
        base.append(f"goal(p,0) :- ready({m},0), goal(subtask(p,{_label(parts[-1])},{m}),0).")
        step.append(f"goal(p,t) :- goal(subtask(p,{_label(parts[-1])},{m}),t).")
    base += [rule.format(t="0") for rule in formulas]
    step += [rule.format(t="t") for rule in formulas]
    actions = sum(isinstance(p, Act) for p in parts)
    return SkeletonEncoding("\n".join(base) + "\n", "\n".join(step) + "\n", CHECK, actions)


def encode_soft(parts: Sequence[Part], goal: Formula) -> SkeletonEncoding:
    """Soft skeleton rules: any subsequence of ``parts`` (in their order), then ``goal``.

    A choice ``{ keep(I) }`` says which items are kept; a kept item is encoded as in
    :func:`encode`, an item not kept imposes nothing (``ready(i,t) :- ready(i-1,t),
    not keep(i)``). The goal condition is item m+1, always kept: it must hold in the
    last state. ``#maximize`` prefers more kept items; with ``#show keep/1`` a model
    names the kept ones. Every model's trajectory satisfies the skeleton of the kept
    items followed by ``{goal}`` (the paper's definition, checked by :func:`encode`'s
    rules in the full-program certificate).
    """
    items: tuple[Part, ...] = tuple(parts)
    everything = Skeleton((*items, Spec(goal)))
    strict = encode(everything)
    m = len(items)
    base, step = strict.base.splitlines(), strict.step.splitlines()
    keep: list[str] = []
    for index, part in enumerate(items, start=1):
        label = _label(part)
        head = f"goal(subtask(p,{label},{index}),"
        base = [_guard(rule, head, index) for rule in base]
        step = [_guard(rule, head, index) for rule in step]
        base.append(f"ready({index},0) :- ready({index - 1},0), not keep({index}).")
        step.append(f"ready({index},t) :- ready({index - 1},t), not keep({index}).")
    if m:
        keep = [f"{{ keep(1..{m}) }}.", "#maximize { 1,I : keep(I) }.", "#show keep/1."]
    text_base = "\n".join([*keep, *base]) + "\n"
    return SkeletonEncoding(text_base, "\n".join(step) + "\n", CHECK, 0)


def _guard(rule: str, head: str, index: int) -> str:
    """``rule`` with ``keep(index)`` added to its body when it derives item ``index``."""
    if rule.startswith(head) and rule.endswith("."):
        return f"{rule[:-1]}, keep({index})."
    return rule


def _label(part: Part) -> str:
    # The Listing names a subtask by its action (find(2)); a fluent item by "spec".
    return part.term() if isinstance(part, Act) else "spec"
