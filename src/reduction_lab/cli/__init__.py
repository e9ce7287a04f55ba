"""The ``reduction-lab`` command line.

The root group lives in :mod:`reduction_lab.cli.group`; each family of commands
lives in its own module and registers itself on it; this module assembles them
and :func:`main` turns every user error into one line on stderr,
``reduction-lab: error: WHERE: WHAT``, and exit code 2, never a traceback. The exit
codes of every command are tabled in ``docs/commands.md`` ("Exit codes").

>>> from reduction_lab.cli.options import ERROR_PREFIX
>>> ERROR_PREFIX
'reduction-lab: error: '
"""

from __future__ import annotations

import importlib
import os
import sys
from typing import NoReturn

import click
from click.shell_completion import shell_complete

from reduction_lab.cli.group import main_group
from reduction_lab.cli.options import ERROR_PREFIX, error_text, usage_error_text
from reduction_lab.errors import ReductionLabError

__all__ = ["COMPLETE_VAR", "EXIT_INTERRUPTED", "EXIT_PIPE", "EXIT_USAGE", "main", "main_group"]

PROG_NAME = "reduction-lab"

COMPLETE_VAR = "_REDUCTION_LAB_COMPLETE"
"""click's shell-completion variable for the ``reduction-lab`` script: ``bash_source``
(``zsh_source``, ``fish_source``) prints the shell's completion script; the script then
calls back with ``bash_complete`` (...) and the words typed so far."""

EXIT_USAGE = 2
"""Bad usage or bad input: one line on stderr."""

EXIT_INTERRUPTED = 130
"""Ctrl-C or SIGTERM (128 + SIGINT, as a shell reports it)."""

EXIT_PIPE = 141
"""The reader of stdout went away (128 + SIGPIPE); nothing more is printed."""


def _register_commands() -> None:
    # Imported for their side effect of adding commands to main_group; imported here,
    # not at the top, so that importing reduction_lab.cli stays light.
    from reduction_lab.cli import (  # noqa: F401
        engine,
        evaluation,
        planning,
        reductions,
        theory,
        vh,
    )


_COMMAND_MODULES = {
    "ground": "engine",
    "graph": "engine",
    "loops": "engine",
    "models": "engine",
    "demo": "engine",
    "check": "reductions",
    "reduce": "reductions",
    "eval": "evaluation",
    "plan": "planning",
    "verify": "theory",
    "vh": "vh",
}
"""The module that defines each command: a run imports only its command's module."""


def _register_command_of(argv: list[str]) -> None:
    """Register the command ``argv`` names, or every command when it names none we know
    (``--help``, a typo: click then lists them all)."""
    name = next((argument for argument in argv if not argument.startswith("-")), None)
    module = _COMMAND_MODULES.get(name or "")
    if module is None:
        _register_commands()
        return
    importlib.import_module(f"reduction_lab.cli.{module}")
    if name not in main_group.commands:  # a command moved: fall back to all of them
        _register_commands()


def _complete(instruction: str) -> NoReturn:
    """Answer the shell's completion request. :func:`main` runs the group itself rather
    than through ``click.Command.main`` (which handles completion), and registers only
    the command the arguments name, which a completion request does not carry (its
    words are in ``COMP_WORDS``): so every command is registered, then click completes."""
    _register_commands()
    sys.exit(shell_complete(main_group, {}, PROG_NAME, COMPLETE_VAR, instruction))


def _fail(text: str) -> NoReturn:
    click.echo(f"{ERROR_PREFIX}{text}", err=True)
    sys.exit(EXIT_USAGE)


def _interrupted() -> NoReturn:
    click.echo("reduction-lab: interrupted", err=True)
    sys.exit(EXIT_INTERRUPTED)


def _broken_pipe() -> NoReturn:
    # Python would print "Exception ignored ... BrokenPipeError" when flushing at exit.
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())
    sys.exit(EXIT_PIPE)


def _run(argv: list[str]) -> int:
    """The command's exit code; click's own error handling is left out (it adds usage
    lines, and turns ``EOFError`` into an interruption), errors are rendered by
    :func:`main`."""
    try:
        with main_group.make_context(PROG_NAME, argv) as ctx:
            code = main_group.invoke(ctx)
    except click.exceptions.Exit as done:
        return done.exit_code
    return code if isinstance(code, int) else 0


def main(argv: list[str] | None = None) -> None:
    """Entry point of the console script: run the command, render errors in one style."""
    instruction = os.environ.get(COMPLETE_VAR)
    if instruction:
        _complete(instruction)
    _register_command_of(sys.argv[1:] if argv is None else argv)
    try:
        exit_code = _run(sys.argv[1:] if argv is None else list(argv))
    except click.exceptions.NoArgsIsHelpError as error:
        click.echo(error.ctx.get_help() if error.ctx else str(error))
        sys.exit(0)
    except click.UsageError as error:
        _fail(usage_error_text(error))
    except click.ClickException as error:
        _fail(" ".join(error.format_message().split()))
    except ReductionLabError as error:
        _fail(error_text(error))
    except (KeyboardInterrupt, click.exceptions.Abort):
        _interrupted()
    except EOFError as error:
        # A reader that met the end of its input too early (a truncated .gz).
        _fail(f"the input ended early ({error or 'end of file'})")
    except BrokenPipeError:
        _broken_pipe()
    except OSError as error:
        # The system refused a file operation (read-only file system, permission denied).
        where = f"{error.filename}: " if error.filename else ""
        _fail(f"{where}{error.strerror or error}")
    sys.exit(exit_code)
