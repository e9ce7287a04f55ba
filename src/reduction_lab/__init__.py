"""reduction-lab: grounding reductions in Answer Set Programming.

Implements the theory of the CLMASP paper (Lin et al., IJCAI 2025, "Improving
Efficiency of Answer Set Planning with Rough Solutions from Large Language
Models for Robotic Task Planning"): the ground program Π|_D, the positive
dependency graph, loops and loop formulas, three answer-set oracles, the
admissible / safe / loop-admissible reduction checks, and a VirtualHome planner.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("reduction-lab")
except PackageNotFoundError:  # run from a source tree that was never installed
    __version__ = "0+unknown"
