"""reduction-lab: grounding reductions in Answer Set Programming.

Implements the theory of the CLMASP paper (Lin et al., IJCAI 2025, "Improving
Efficiency of Answer Set Planning with Rough Solutions from Large Language
Models for Robotic Task Planning"): the ground program Π|_D, the positive
dependency graph, loops and loop formulas, three answer-set oracles, the
admissible / safe / loop-admissible reduction checks, and a VirtualHome planner.

``__version__`` is read from the installed metadata when first asked for (reading
it costs more than the rest of this package's import):

>>> import reduction_lab
>>> isinstance(reduction_lab.__version__, str)
True
"""

from __future__ import annotations


def __getattr__(name: str) -> str:
    if name != "__version__":
        raise AttributeError(f"module 'reduction_lab' has no attribute {name!r}")
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("reduction-lab")
    except PackageNotFoundError:  # run from a source tree that was never installed
        return "0+unknown"
