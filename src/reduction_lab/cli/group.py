"""The root ``reduction-lab`` click group, on which every command module registers."""

from __future__ import annotations

import click

_EPILOG = """\b
Examples:
  reduction-lab demo
  reduction-lab check pi_prime.lp --domain a
  reduction-lab plan --demo
  reduction-lab COMMAND --help
"""


@click.group(context_settings={"help_option_names": ["-h", "--help"]}, epilog=_EPILOG)
@click.version_option(package_name="reduction-lab")
def main_group() -> None:
    """Grounding reductions in ASP: theory engine, reduction checker and CLMASP planner."""
