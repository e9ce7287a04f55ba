"""The optional dependencies: which extra of ``pip install 'reduction-lab[X]'`` brings
which modules, and the one-line error that names the extra when one is missing.

A command checks the extras it needs before it does any work (:func:`require`), so a
missing one is an error at once, not a ``ModuleNotFoundError`` after the work. A module
counts as missing when it cannot be found (or an import hook refuses it); it is not
imported here, so checking ``sentence_transformers`` does not load torch.

>>> Extra.EVAL.modules
('matplotlib', 'numpy', 'termcolor', 'tqdm')
>>> install_hint(Extra.LLM)
"pip install 'reduction-lab[llm]'"
"""

from __future__ import annotations

import importlib.util
from enum import StrEnum

from reduction_lab.errors import ReductionLabError

SIMULATOR_VERSION = "2.3.0"
"""The VirtualHome wheel the simulator adapter is written for (the paper's v2.3.0)."""

SIMULATOR_INSTALL = f"pip install --no-deps virtualhome=={SIMULATOR_VERSION}"
"""How to install it: its own pins are from 2019, so it is no extra's dependency."""


class Extra(StrEnum):
    """An extra of ``pyproject.toml`` ``[project.optional-dependencies]``."""

    VH = "vh"
    EVAL = "eval"
    LLM = "llm"
    DASK = "dask"
    EMBEDDINGS = "embeddings"

    @property
    def modules(self) -> tuple[str, ...]:
        """The top-level modules the extra brings (that the code imports)."""
        return _MODULES[self]


_VH_MODULES = ("numpy", "termcolor", "tqdm")
_MODULES: dict[Extra, tuple[str, ...]] = {
    Extra.VH: _VH_MODULES,  # what the simulator's evolving-graph executor imports
    Extra.EVAL: ("matplotlib", *_VH_MODULES),
    Extra.LLM: ("openai",),
    Extra.DASK: ("distributed",),
    Extra.EMBEDDINGS: ("numpy", "tokenizers", "safetensors"),
}


def install_hint(extra: Extra) -> str:
    return f"pip install 'reduction-lab[{extra}]'"


def importable(module: str) -> bool:
    """Whether ``module`` (a top-level name) can be found, without importing it."""
    try:
        return importlib.util.find_spec(module) is not None
    except (ImportError, ValueError):
        return False


def missing(extra: Extra) -> tuple[str, ...]:
    """The modules of ``extra`` that cannot be imported."""
    return tuple(module for module in extra.modules if not importable(module))


def missing_error(extra: Extra, purpose: str, modules: tuple[str, ...]) -> ReductionLabError:
    """The one-line error: ``purpose`` needs ``modules``, which ``extra`` installs."""
    names = " and ".join(modules)
    verb = "is" if len(modules) == 1 else "are"
    return ReductionLabError(f"{purpose}: {names} {verb} not installed ({install_hint(extra)})")


def require(extra: Extra, purpose: str, modules: tuple[str, ...] | None = None) -> None:
    """An error naming the extra when a module of ``extra`` (or of ``modules``, those of
    it that are needed) is missing.

    ``purpose`` says what needs it (``eval``, ``--executor``), the WHERE of the message:

    >>> missing_error(Extra.EVAL, "eval", ("matplotlib",)).message
    "eval: matplotlib is not installed (pip install 'reduction-lab[eval]')"
    """
    absent = tuple(m for m in modules or extra.modules if not importable(m))
    if absent:
        raise missing_error(extra, purpose, absent)
