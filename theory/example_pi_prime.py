"""The example Π′ of Section "Reduce Domains of Variables".

    Consider program Π′: f(a). f(b). g(a,b). ← g(x,y), f(x), f(y). where
    HU(Π′) = {a, b} [...]. With D = {a}, Π′|_D has answer set
    {f(a), f(b), g(a,b)}, but Π′ has none. Thus {a} is neither an admissible
    nor a safe reduction, while {a, b} is both.

One fixed input; every sentence of the example is checked, with the reduction
checker and with the independent references of :mod:`reduction_lab.theory.reference`.
"""

from __future__ import annotations

from clingo import Function

from reduction_lab.grounding import ground
from reduction_lab.herbrand import herbrand_universe
from reduction_lab.reductions import Property
from reduction_lab.syntax import parse_program
from reduction_lab.theory import reference
from reduction_lab.theory.base import Claim, Counterexample
from reduction_lab.theory.common import Case

PI_PRIME = "f(a). f(b). g(a,b). :- g(X,Y), f(X), f(Y).\n"
STATEMENT = (
    "With D = {a}, Π′|_D has answer set {f(a), f(b), g(a,b)}, but Π′ has none. Thus {a} is "
    "neither an admissible nor a safe reduction, while {a,b} is both."
)
A, B = Function("a"), Function("b")


def check(text: str) -> Counterexample | None:
    program = parse_program(text, "Π′")
    failures = []
    if herbrand_universe(program) != {A, B}:
        failures.append("HU(Π′) is not {a, b}")
    full, small = ground(program), ground(program, [A])
    expected = frozenset(map(Function, ("f", "f", "g"), ([A], [B], [A, B])))
    if reference.all_answer_sets(small) != [expected]:
        failures.append("Π′|_{a} does not have exactly the answer set {f(a), f(b), g(a,b)}")
    if reference.all_answer_sets(full):
        failures.append("Π′ has an answer set")
    for domain, wanted in (([A], False), ([A, B], True)):
        case = Case(text, frozenset(domain))
        for prop, by_reference in (
            (Property.ADMISSIBLE, reference.is_admissible(case.full, case.reduced)),
            (Property.SAFE, reference.is_safe(case.full, case.reduced)),
        ):
            for who, verdict in (("checker", case.holds(prop)), ("reference", by_reference)):
                if verdict != wanted:
                    failures.append(f"{who}: {sorted(map(str, domain))} {prop} is {verdict}")
    if not failures:
        return None
    return Counterexample(text, {"failed": "; ".join(failures)}, 4)


def sample(_seed: int, _max_rules: int) -> str:
    return PI_PRIME


CLAIM = Claim(
    name="example-pi-prime",
    title="Example Π′: {a} is neither admissible nor safe, {a,b} is both",
    statement=STATEMENT,
    sample=sample,
    check=check,
    fixed=True,
    sizes="the one program Π′ of the paper",
)
