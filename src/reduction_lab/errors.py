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
