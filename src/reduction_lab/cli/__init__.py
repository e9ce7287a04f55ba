"""The ``reduction-lab`` command line.

The root group lives in :mod:`reduction_lab.cli.group`; each family of commands
lives in its own module and registers itself on it; this module assembles them
and :func:`main` turns every user error into one line on stderr and exit code 2,
never a traceback.
"""

from __future__ import annotations

import importlib
import sys

import click

from reduction_lab.cli.group import main_group
from reduction_lab.cli.options import error_text
from reduction_lab.errors import ReductionLabError

__all__ = ["main", "main_group"]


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


def main(argv: list[str] | None = None) -> None:
    """Entry point of the console script."""
    _register_command_of(sys.argv[1:] if argv is None else argv)
    try:
        exit_code = main_group.main(args=argv, prog_name="reduction-lab", standalone_mode=False)
    except click.exceptions.Abort:
        click.echo("reduction-lab: interrupted", err=True)
        sys.exit(130)
    except click.exceptions.NoArgsIsHelpError as error:
        click.echo(error.ctx.get_help() if error.ctx else str(error))
        sys.exit(0)
    except click.UsageError as error:
        # One line, like every other error (click's default adds usage lines).
        command = error.ctx.command_path if error.ctx else "reduction-lab"
        click.echo(f"{command}: error: {error.format_message()}", err=True)
        sys.exit(2)
    except click.ClickException as error:
        click.echo(f"reduction-lab: error: {error.format_message()}", err=True)
        sys.exit(2)
    except ReductionLabError as error:
        click.echo(f"reduction-lab: error: {error_text(error)}", err=True)
        sys.exit(2)
    except KeyboardInterrupt:
        click.echo("reduction-lab: interrupted", err=True)
        sys.exit(130)
    sys.exit(exit_code if isinstance(exit_code, int) else 0)
