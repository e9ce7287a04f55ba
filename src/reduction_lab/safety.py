"""Rules that clingo rejects as unsafe, and what the paper's definition makes of them.

clingo requires every variable of a rule to be *safe*: bound by a positive body
literal (or by an equation over bound variables). ``p(X) :- not q(X).`` is not, and
clingo stops with "unsafe variables". The paper's r|_D (Section "Answer Set Programming
with Variables") needs no such condition: it instantiates every variable over D. The
engine grounds a rule of the fragment that way, every variable guarded by the universe
or by D (:mod:`reduction_lab.grounding`), so an unsafe rule has a meaning here that it
has not in clingo; :func:`unsafe_variables` finds these rules, with clingo's own
safety check, so that the command can say so (``docs/definitions.md``).

>>> from reduction_lab.syntax import parse_program
>>> [str(found) for found in unsafe_variables(parse_program("r(a). p(X) :- not q(X)."))]
["<string>:1:9: 'X' is unsafe"]
>>> unsafe_variables(parse_program("r(a). p(X) :- r(X), not q(X)."))
()
"""

from __future__ import annotations

import contextlib
import re
from dataclasses import dataclass

import clingo
from clingo import ast

from reduction_lab.syntax import Program

__all__ = ["UnsafeVariable", "unsafe_note", "unsafe_variables"]

NEVER = "__rl_never"
"""An atom with no rule: added first to every body, it keeps clingo from instantiating
anything, so that only its safety check runs (the cost is parsing, not grounding)."""

_NOTE = re.compile(
    r"^(?P<file>.*):(?P<line>\d+):(?P<column>\d+)(?:-[\d:]+)?: note: '(?P<var>[^']+)' is unsafe$"
)


@dataclass(frozen=True, order=True)
class UnsafeVariable:
    """A variable that clingo's safety check rejects, at its place in the source."""

    file: str
    line: int
    column: int
    variable: str

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}: '{self.variable}' is unsafe"


def unsafe_variables(program: Program) -> tuple[UnsafeVariable, ...]:
    """The unsafe variables of the rules of ``program`` (a program of the fragment), as
    clingo's safety check finds them, in source order."""
    messages: list[str] = []
    control = clingo.Control(["--warn=none"], logger=lambda _code, text: messages.append(text))
    with ast.ProgramBuilder(control) as builder:
        for definition in program.definitions:
            builder.add(definition)
        for rule in program.rules:
            location = rule.location
            never = ast.Literal(
                location,
                ast.Sign.NoSign,
                ast.SymbolicAtom(ast.Function(location, NEVER, [], False)),
            )
            builder.add(rule.update(body=[never, *rule.body]))
    with contextlib.suppress(RuntimeError):  # the messages say why grounding stopped
        control.ground([("base", [])])
    found = {
        UnsafeVariable(m["file"], int(m["line"]), int(m["column"]), m["var"])
        for text in messages
        for line in text.splitlines()
        if (m := _NOTE.match(line.strip()))
    }
    return tuple(sorted(found))


def unsafe_note(program: Program) -> str | None:
    """One line saying that clingo would reject the program and what it means here; none
    when every rule is safe (or the program is extended: clingo grounds it, and reports
    an unsafe rule as the error it is)."""
    if program.extended:
        return None
    found = unsafe_variables(program)
    if not found:
        return None
    more = f" (and {len(found) - 1} more)" if len(found) > 1 else ""
    return (
        f"warning: {found[0]}{more}: clingo rejects such a rule; here it is grounded as the "
        "paper's r|_D, every variable ranging over the universe or D (docs/definitions.md)"
    )
