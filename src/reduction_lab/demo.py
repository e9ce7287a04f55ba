"""The built-in demonstration: the paper's example Π′ grounded over D = {a} and D = {a, b}.

Each ground program is printed with its answer sets from all three oracles
(clingo, SAT with loop formulas, the Gelfond-Lifschitz definition) and the
reduction checker's verdicts (admissible, safe, loop-admissible).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from importlib.resources import files
from typing import TYPE_CHECKING

from clingo import Function

from reduction_lab.grounding import ground
from reduction_lab.reductions import check_all
from reduction_lab.semantics import ORACLES, sorted_answer_sets
from reduction_lab.syntax import Program, parse_program

if TYPE_CHECKING:
    from reduction_lab.virtualhome.environment import Environment


def example_text(name: str) -> str:
    """The text of a built-in example program (``src/reduction_lab/examples/NAME.lp``)."""
    return files("reduction_lab").joinpath("examples", f"{name}.lp").read_text(encoding="utf-8")


def example_program(name: str) -> Program:
    """A built-in example program, parsed."""
    return parse_program(example_text(name), f"{name}.lp")


def _format_answers(answers: Sequence[Sequence[object]]) -> str:
    if not answers:
        return "none"
    return "  ".join("{" + ", ".join(map(str, answer)) + "}" for answer in answers)


def run(echo: Callable[[str], object], environment: Environment) -> None:
    """Print the demo through ``echo``; the planner's part uses the simulator when
    ``environment`` has it."""
    program = example_program("pi_prime")
    echo('== The paper\'s Π′ (Section "Reduce Domains of Variables") ==')
    echo(example_text("pi_prime").rstrip("\n"))
    for domain in ([Function("a")], [Function("a"), Function("b")]):
        ground_program = ground(program, domain)
        names = ", ".join(map(str, domain))
        echo("")
        echo(f"-- Π′|_D for D = {{{names}}} ({len(ground_program)} rules) --")
        echo(ground_program.text().rstrip("\n"))
        for oracle in ORACLES:
            answers = sorted_answer_sets(ground_program, oracle)
            echo(f"answer sets ({oracle:>6}): {_format_answers(answers)}")
        report = check_all(program, frozenset(domain))
        verdicts = ", ".join(f"{result.property}: {result.verdict}" for result in report.results)
        echo(f"is D a reduction of Π′? {verdicts}")
    # The CLMASP planner: the paper's wash example and a built-in home; then the whole
    # pipeline: synthetic skeleton, SGR, planner, certificates.
    from reduction_lab.planning import demo as clmasp_demo
    from reduction_lab.planning import examples as home

    echo("")
    home.run(echo, environment)
    echo("")
    clmasp_demo.run(echo, environment)
