"""The package type-checks: mypy strict on the core, and the project's configuration everywhere.

setuptools installs ``theory/`` and ``generators/`` as ``reduction_lab.theory`` and
``reduction_lab.generators``, a mapping mypy cannot follow (an editable install resolves
it with an import hook, which mypy does not run). So mypy reads a tree of symbolic links
that lays the sources out as they are installed, and the errors it reports are given
back under the repository's paths.

mypy keeps its cache in the temporary directory, so only the first run is cold.
"""

from __future__ import annotations

import hashlib
import shutil
import tempfile
import tomllib
from pathlib import Path

import pytest

api = pytest.importorskip("mypy.api", reason="mypy is not installed (it is in the test extra)")

ROOT = Path(__file__).resolve().parent.parent

CORE_MODULES = (
    "syntax",
    "herbrand",
    "ground_program",
    "dependency_graph",
    "loops",
    "formulas",
    "errors",
)
CORE_PACKAGES = ("grounding", "semantics", "reductions", "generators", "theory")
"""The theory engine, the reduction checker, the executable theory and its generators
(modules and packages of ``reduction_lab``)."""

NOT_STRICT_YET = ("theory/battery.py",)
"""Core files left to the second check for now (strict there too, by the configuration)."""

SOURCES = {"": ROOT / "src" / "reduction_lab", "theory": ROOT / "theory"}
SOURCES["generators"] = ROOT / "generators"


def _installed_layout(tree: Path) -> Path:
    """Links under ``tree`` laying the sources out as installed; returns the package."""
    package = tree / "reduction_lab"
    if tree.exists():
        shutil.rmtree(tree)
    package.mkdir(parents=True)
    for entry in SOURCES[""].iterdir():
        if entry.name != "__pycache__":
            (package / entry.name).symlink_to(entry)
    for name, source in SOURCES.items():
        if name:
            (package / name).symlink_to(source, target_is_directory=True)
    return package


def _repository_paths(report: str, package: Path) -> str:
    """mypy's report with the linked paths replaced by the repository's."""
    for name, source in sorted(SOURCES.items(), reverse=True):
        linked = package / name if name else package
        report = report.replace(f"{linked}/", f"{source.relative_to(ROOT)}/")
    return report


def _mypy(name: str, targets: list[str], *options: str) -> tuple[int, str]:
    """Run mypy with the project's configuration on ``targets`` (paths in the package)."""
    work = Path(tempfile.gettempdir()) / (
        "reduction-lab-mypy-" + hashlib.sha256(str(ROOT).encode()).hexdigest()[:12]
    )
    package = _installed_layout(work / f"tree-{name}")
    stdout, stderr, status = api.run(
        [
            "--config-file",
            str(ROOT / "pyproject.toml"),
            "--cache-dir",
            str(work / f"cache-{name}"),
            *options,
            *(str(package / target) for target in targets),
        ]
    )
    return status, _repository_paths(stdout + stderr, package)


def test_the_core_is_strict_clean() -> None:
    targets = [f"{module}.py" for module in CORE_MODULES] + list(CORE_PACKAGES)
    exclude = "|".join(path.replace(".", r"\.") + "$" for path in NOT_STRICT_YET)
    status, report = _mypy("strict", targets, "--strict", "--exclude", exclude)
    assert status == 0, report


def test_the_whole_package_is_clean_under_the_configuration() -> None:
    status, report = _mypy("config", ["."])
    assert status == 0, report


STRICT_FLAGS = (
    "disallow_any_generics",
    "disallow_subclassing_any",
    "disallow_untyped_calls",
    "disallow_untyped_defs",
    "disallow_incomplete_defs",
    "check_untyped_defs",
    "disallow_untyped_decorators",
    "warn_return_any",
    "no_implicit_reexport",
    "strict_equality",
    "extra_checks",
)
"""The per-module flags that ``--strict`` turns on."""


def test_the_configuration_makes_the_core_strict() -> None:
    """pyproject.toml gives every core module each per-module flag of ``--strict``, so
    that the check of the whole package holds the core to the strict standard too."""
    config = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["mypy"]
    assert config["warn_redundant_casts"] and config["warn_unused_ignores"]
    strict = {
        module
        for override in config["overrides"]
        if all(override.get(flag) for flag in STRICT_FLAGS)
        for module in override["module"]
    }
    expected = {f"reduction_lab.{m}" for m in CORE_MODULES}
    expected |= {f"reduction_lab.{p}.*" for p in CORE_PACKAGES}
    assert expected <= strict
