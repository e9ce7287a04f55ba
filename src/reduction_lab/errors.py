"""Errors the user can act on: one line, naming the file, line and column or the flag.

Every error that reaches the command line is a :class:`ReductionLabError`; the CLI
prints ``str(error)`` and exits with code 2. Anything else is a bug.
"""

from __future__ import annotations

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
    ``relations``); the CLI renders it as the flag that set it (``--seed``,
    ``--relation``), the library's own message as ``parameter: message``.
    """

    def __init__(
        self,
        message: str,
        location: SourceLocation | None = None,
        *,
        parameter: str | None = None,
    ) -> None:
        self.message = " ".join(message.split())
        self.location = location
        self.parameter = parameter
        super().__init__(str(self))

    def __str__(self) -> str:
        text = self.message if self.parameter is None else f"{self.parameter}: {self.message}"
        if self.location is None:
            return text
        return f"{self.location}: {text}"


class UnsupportedConstructError(ReductionLabError):
    """A construct outside the fragment the theory engine handles."""


class ProgramSyntaxError(ReductionLabError):
    """clingo could not parse the program."""


class DomainError(ReductionLabError):
    """A bad ``--domain`` (or other set of constants)."""


class GroundingLimitError(ReductionLabError):
    """A ground program larger than the configured limit."""
