"""The examples in the docstrings run and print what they say.

The modules are found through the installed package (``reduction_lab``, with its
``theory`` and ``generators`` subpackages), so the examples are checked against the code
that ``pip install .`` put in place, under the names a user imports.
"""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest

# theory/ and generators/ are mapped into the package by setuptools; an editable install
# does not list them under reduction_lab.__path__, so each is walked in its own right.
PACKAGES = ("reduction_lab", "reduction_lab.theory", "reduction_lab.generators")


def _modules_with_examples() -> list[str]:
    names: set[str] = set()
    for package_name in PACKAGES:
        package = importlib.import_module(package_name)
        for info in pkgutil.walk_packages(package.__path__, prefix=f"{package_name}."):
            module = importlib.import_module(info.name)
            if any(test.examples for test in doctest.DocTestFinder().find(module)):
                names.add(info.name)
    return sorted(names)


MODULES = _modules_with_examples()


def test_the_examples_are_found() -> None:
    # The ground program, grounding and the dependency graph all carry examples; finding
    # none would mean the walk above is broken, not that every example passes.
    assert {
        "reduction_lab.ground_program",
        "reduction_lab.grounding",
        "reduction_lab.dependency_graph",
        "reduction_lab.generators.programs",
    } <= set(MODULES)


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name: str) -> None:
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0, f"{result.failed} of {result.attempted} examples failed in {name}"
