"""Errors the user can act on: one line, naming the file, line and column or the flag.

Every error that reaches the command line is a :class:`ReductionLabError`; the CLI
prints ``str(error)`` and exits with code 2. Anything else is a bug.
"""

from __future__ import annotations

import re
from dataclasses import dataclass


@dataclass(frozen=True)
class SourceLocation:
    """A position in a program file (1-based line and column, as clingo reports them)."""

    filename: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.filename}:{self.line}:{self.column}"


class ReductionLabError(Exception):
    """A clear, one-line error about the user's input.

    ``parameter`` names the library function's parameter the error is about (``seed``,
    ``relations``) and ``value`` the value given to it, when the message is about that
    value; the CLI renders them as the flag that set it (``--seed``, ``--scene 7``), the
    library's own message as ``parameter value: message``.
    """

    def __init__(
        self,
        message: str,
        location: SourceLocation | None = None,
        *,
        parameter: str | None = None,
        value: object = None,
    ) -> None:
        self.message = " ".join(message.split())
        self.location = location
        self.parameter = parameter
        self.value = None if value is None else str(value)
        super().__init__(str(self))

    def relocated(self, location: SourceLocation | None) -> ReductionLabError:
        """The same error (its parameter and value kept) at another location."""
        return ReductionLabError(self.message, location, parameter=self.parameter, value=self.value)

    def subject(self, name: str) -> str:
        """``name`` (the parameter or its flag) followed by the value, if any."""
        return name if self.value is None else f"{name} {self.value}"

    def __str__(self) -> str:
        text = self.message
        if self.parameter is not None:
            text = f"{self.subject(self.parameter)}: {text}"
        if self.location is None:
            return text
        return f"{self.location}: {text}"

    def __reduce__(self) -> tuple[object, ...]:
        # Sent between processes with its parameter, which ``args`` alone would lose.
        return (
            _rebuild,
            (type(self), self.message, self.location, self.parameter, self.value),
        )


def _rebuild(
    kind: type[ReductionLabError],
    message: str,
    location: SourceLocation | None,
    parameter: str | None,
    value: str | None,
) -> ReductionLabError:
    return kind(message, location, parameter=parameter, value=value)


class UnsupportedConstructError(ReductionLabError):
    """A construct outside the fragment the theory engine handles."""


class ProgramSyntaxError(ReductionLabError):
    """clingo could not parse the program."""


class DomainError(ReductionLabError):
    """A bad ``--domain`` (or other set of constants)."""


class GroundingLimitError(ReductionLabError):
    """A ground program larger than the configured limit."""


def clingo_error_line(messages: list[str], fallback: str) -> str:
    """clingo's first error message, in one line: ``file:2:1: unsafe variables in:
    p(X):-not q(X). (file:2:3: 'X' is unsafe)``; ``fallback`` when clingo logged no
    error (its messages span several lines, each place as ``file:line:col-col``).

    >>> clingo_error_line(["<b>:2:1-18: error: unsafe variables in:\\n  p(X):-[#inc_base];"
    ...     "not q(X).\\n<b>:2:3-4: note: 'X' is unsafe\\n"], "stopped")
    "<b>:2:1: unsafe variables in: p(X):-not q(X). (<b>:2:3: 'X' is unsafe)"
    """
    for message in messages:
        lines = [line.strip() for line in message.strip().splitlines() if line.strip()]
        if not lines or ": error: " not in lines[0]:
            continue
        places = [_PLACE.sub(r"\1", line).replace("[#inc_base];", "") for line in lines]
        notes = [line.replace(": note: ", ": ") for line in places[1:] if ": note: " in line]
        text = " ".join(line for line in places if ": note: " not in line)
        return text.replace(": error: ", ": ", 1) + "".join(f" ({note})" for note in notes)
    return fallback


_PLACE = re.compile(r"^(.*?:\d+:\d+)-[\d:]+(?=: )")
