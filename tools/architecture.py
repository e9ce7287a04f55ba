"""The import structure of reduction-lab, read from the code: module and package graphs,
import cycles, and the package diagram of ``docs/architecture.md``.

``python tools/architecture.py --check`` exits 1 and names the cycle when any module imports
itself through others (a test runs it); ``python tools/architecture.py --plot FILE.png``
draws the packages in pipeline order, an arrow from importer to imported, weighted by the
number of module imports. Written by hand because pydeps needs Graphviz, which this
project does not install; the parsing is :mod:`ast`, the graph work networkx.
"""

from __future__ import annotations

import argparse
import ast
import sys
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import networkx as nx

ROOT = Path(__file__).resolve().parent.parent
SOURCES = {
    "reduction_lab": ROOT / "src" / "reduction_lab",
    "reduction_lab.theory": ROOT / "theory",
    "reduction_lab.generators": ROOT / "generators",
}
# The theory engine's modules sit at the package's top level; the diagram groups them.
CORE = frozenset(
    {
        "syntax",
        "herbrand",
        "grounding",
        "ground_program",
        "dependency_graph",
        "loops",
        "formulas",
        "errors",
        "semantics",
        "universe",
        "source_text",
        "limits",
        "unsupported",
        "statistics",
        "extras",
    }
)


THEORY_LINE = frozenset({"reductions", "generators", "theory"})
PLANNER_LINE = frozenset({"virtualhome", "skeletons", "planning", "evaluation"})


@dataclass(frozen=True)
class Module:
    name: str
    path: Path

    @property
    def package(self) -> str:
        """The diagram's box: ``core`` for the theory engine, else the first subpackage."""
        parts = self.name.split(".")
        head = parts[1] if len(parts) > 1 else "reduction_lab"
        if head in CORE:
            return "core"
        if head in {"demo", "__main__", "reduction_lab"}:
            return "cli"
        return head


def modules() -> dict[str, Module]:
    """Every module of the package, by dotted name."""
    found: dict[str, Module] = {}
    for package, root in SOURCES.items():
        for path in sorted(root.rglob("*.py")):
            parts = [p for p in path.relative_to(root).with_suffix("").parts if p != "__init__"]
            name = ".".join([package, *parts])
            found[name] = Module(name, path)
    return found


def _imports(module: Module, known: dict[str, Module]) -> Iterator[str]:
    tree = ast.parse(module.path.read_text(encoding="utf-8"))
    base = module.name if module.path.name == "__init__.py" else module.name.rpartition(".")[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (a.name for a in node.names if a.name in known)
        elif isinstance(node, ast.ImportFrom):
            source = node.module or ""
            if node.level:
                anchor = base.split(".")[: len(base.split(".")) - node.level + 1]
                source = ".".join([*anchor, *([source] if source else [])])
            if not source.startswith("reduction_lab"):
                continue
            for alias in node.names:
                candidate = f"{source}.{alias.name}"
                if candidate in known:
                    yield candidate
                elif source in known:
                    yield source


def module_graph() -> nx.DiGraph:
    """Module -> imported module, for every import anywhere in a module (functions too)."""
    known = modules()
    graph = nx.DiGraph()
    for module in known.values():
        graph.add_node(module.name)
        for target in _imports(module, known):
            if target != module.name:
                graph.add_edge(module.name, target)
    return graph


def cycles(graph: nx.DiGraph) -> list[list[str]]:
    """The import cycles (strongly connected components with more than one module).

    A package's ``__init__`` importing its own submodules is no cycle by itself; one
    appears only when such a submodule imports the package back.
    """
    return [sorted(c) for c in nx.strongly_connected_components(graph) if len(c) > 1]


def package_graph(graph: nx.DiGraph) -> nx.DiGraph:
    known = modules()
    weights: Counter[tuple[str, str]] = Counter()
    for source, target in graph.edges:
        a, b = known[source].package, known[target].package
        if a != b:
            weights[a, b] += 1
    packages = nx.DiGraph()
    packages.add_nodes_from({m.package for m in known.values()})
    for (a, b), weight in weights.items():
        packages.add_edge(a, b, weight=weight)
    return packages


def plot(packages: nx.DiGraph, out: Path) -> None:
    """Layers by dependency depth (what imports nothing at the left), arrows importer ->
    imported, line width by the number of module imports."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    condensed = nx.condensation(packages)
    depth: dict[str, int] = {}
    for node in reversed(list(nx.topological_sort(condensed))):
        successors = list(condensed.successors(node))
        level = 1 + max(
            (depth[m] for s in successors for m in condensed.nodes[s]["members"]), default=-1
        )
        for member in condensed.nodes[node]["members"]:
            depth[member] = level
    # Two lines of work share the core: the theory above, the planner below.
    row = {name: 0.0 for name in depth}
    row.update({p: 1.0 for p in THEORY_LINE if p in row})
    row.update({p: -1.0 for p in PLANNER_LINE if p in row})
    slots: dict[tuple[int, float], list[str]] = {}
    for name in sorted(depth):
        slots.setdefault((depth[name], row[name]), []).append(name)
    position = {}
    for (level, y), names in slots.items():
        for index, name in enumerate(names):
            position[name] = (level * 2.0, y + 0.5 * (index - (len(names) - 1) / 2))
    sizes = Counter(m.package for m in modules().values())
    figure, axes = plt.subplots(figsize=(13, 6.5))
    widths = [0.4 + 0.25 * packages.edges[e]["weight"] ** 0.5 for e in packages.edges]
    nx.draw_networkx_edges(
        packages,
        position,
        ax=axes,
        width=widths,
        edge_color="#888888",
        arrowsize=14,
        node_size=3200,
        connectionstyle="arc3,rad=0.08",
    )
    nx.draw_networkx_nodes(
        packages, position, ax=axes, node_size=3200, node_color="#dce9f5", edgecolors="#3a6ea5"
    )
    labels = {p: f"{p}\n({sizes[p]} modules)" for p in packages}
    nx.draw_networkx_labels(packages, position, labels, ax=axes, font_size=8)
    axes.set_title("reduction-lab: packages and their imports (arrow: importer → imported)")
    axes.axis("off")
    figure.tight_layout()
    figure.savefig(out, dpi=110)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 on an import cycle")
    parser.add_argument("--plot", type=Path, help="write the package diagram (PNG)")
    args = parser.parse_args(argv)
    graph = module_graph()
    found = cycles(graph)
    for cycle in found:
        print("import cycle: " + " <-> ".join(cycle))
    packages = package_graph(graph)
    package_cycles = [sorted(c) for c in nx.strongly_connected_components(packages) if len(c) > 1]
    for cycle in package_cycles:
        print("package cycle: " + " <-> ".join(cycle))
    if args.plot:
        plot(packages, args.plot)
    if not args.check:
        for a, b, data in sorted(packages.edges(data=True)):
            print(f"{a} -> {b} ({data['weight']})")
    return 1 if args.check and (found or package_cycles) else 0


if __name__ == "__main__":
    sys.exit(main())
