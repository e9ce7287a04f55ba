"""The layout's own rules, read from the code: no import cycles, no file that has grown
past one question's size, and the planner's packages importing only down the pipeline."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MAX_LINES = 450  # "about 400": a file past this answers more than one question


def _architecture():  # type: ignore[no-untyped-def]
    spec = importlib.util.spec_from_file_location("architecture", ROOT / "tools/architecture.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["architecture"] = module
    spec.loader.exec_module(module)
    return module


def test_no_module_imports_itself_through_others() -> None:
    architecture = _architecture()
    assert architecture.cycles(architecture.module_graph()) == []


def test_the_planner_packages_import_only_down_the_pipeline() -> None:
    architecture = _architecture()
    packages = architecture.package_graph(architecture.module_graph())
    order = ["core", "virtualhome", "skeletons", "planning", "evaluation"]
    for later, package in enumerate(order):
        for earlier in order[:later]:
            assert not packages.has_edge(earlier, package), f"{earlier} imports {package}"


def test_a_cycle_is_found_where_there_is_one(tmp_path: Path) -> None:
    architecture = _architecture()
    import networkx as nx

    graph = nx.DiGraph([("a", "b"), ("b", "c"), ("c", "a"), ("c", "d")])
    assert architecture.cycles(graph) == [["a", "b", "c"]]


@pytest.mark.parametrize(
    "root", ["src/reduction_lab", "theory", "generators"], ids=["package", "theory", "generators"]
)
def test_no_source_file_is_past_one_question(root: str) -> None:
    long = {
        str(path.relative_to(ROOT)): n
        for path in (ROOT / root).rglob("*.py")
        if (n := len(path.read_text(encoding="utf-8").splitlines())) > MAX_LINES
    }
    assert long == {}


def test_every_package_is_installed() -> None:
    """A package missing from pyproject's explicit list works in an editable install and
    is absent from a wheel: every folder with an ``__init__.py`` must be listed."""
    import tomllib

    listed = set(
        tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"]
    )
    found = {
        ".".join(path.parent.relative_to(ROOT / "src").parts)
        for path in (ROOT / "src/reduction_lab").rglob("__init__.py")
    }
    mapped = {"reduction_lab.theory", "reduction_lab.generators"}
    assert found | mapped == listed
