"""The package's layer rule (docs/ARCHITECTURE.md): a module imports only from its own layer
or below, and no imports form a circle. A new module goes into LAYERS here and in the doc."""
from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "motn_kaitai"

#: Bottom to top. Keep in step with docs/ARCHITECTURE.md.
LAYERS: list[set[str]] = [
    {"errors", "layout", "limits", "output", "progress", "bones", "rotation", "_generated", "_spec"},
    {"spec", "checks", "decode", "filekeys", "encode", "validate", "kinds", "extra"},
    {"evaluate"},
    {"model"},
    {"loader", "writer", "authoring"},
    {"export", "audit", "generator", "plot", "dump_layout", "schema", "pack", "stats", "realistic",
     "conformance"},
    {"cli", "__init__", "__main__"},
]
LAYER = {name: i for i, layer in enumerate(LAYERS) for name in layer}


def _imports(path: Path) -> set[str]:
    """Package modules ``path`` imports at run time (anywhere in it; not under TYPE_CHECKING
    nor in a script's ``if __name__ == "__main__":`` block)."""
    tree = ast.parse(path.read_text(), str(path))
    skip: set[int] = set()
    for node in ast.walk(tree):
        # `if __name__ == "__main__":` runs only as a script (python -m), above every layer
        if isinstance(node, ast.If) and ("TYPE_CHECKING" in ast.unparse(node.test)
                                         or ast.unparse(node.test) == "__name__ == '__main__'"):
            skip.update(id(n) for b in node.body for n in ast.walk(b))
    found: set[str] = set()
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            if node.module:
                found.add(node.module.split(".")[0])
            else:  # from . import a, b
                found.update(a.name for a in node.names if (PACKAGE / f"{a.name}.py").exists())
                if any(not (PACKAGE / f"{a.name}.py").exists() for a in node.names):
                    found.add("__init__")
        elif isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("motn_kaitai"):
            parts = node.module.split(".")
            found.add(parts[1] if len(parts) > 1 else "__init__")
    return found


def _graph() -> dict[str, set[str]]:
    return {p.stem: _imports(p) for p in sorted(PACKAGE.glob("*.py"))}


def test_every_module_has_a_layer():
    missing = sorted(set(_graph()) - set(LAYER))
    assert not missing, f"add {missing} to LAYERS in tests/test_layers.py and docs/ARCHITECTURE.md"


def test_imports_point_down():
    upward = [(m, dep) for m, deps in _graph().items() for dep in sorted(deps)
              if m in LAYER and dep in LAYER and LAYER[dep] > LAYER[m]]
    assert not upward, f"upward imports (module, imported): {upward}"


def test_no_import_circle():
    graph = _graph()
    state: dict[str, int] = {}

    def visit(m: str, path: list[str]) -> None:
        state[m] = 1
        for dep in sorted(graph.get(m, ())):
            if dep == m:
                continue
            assert state.get(dep) != 1, f"import circle: {' -> '.join(path + [dep])}"
            if dep not in state:
                visit(dep, path + [dep])
        state[m] = 2

    for m in graph:
        if m not in state:
            visit(m, [m])


def test_the_model_layer_does_not_reach_up():
    # model.py is what every layer above shares: it must not know the loader, writer,
    # authoring or exports (the import circle this rule replaced).
    assert _graph()["model"] <= {"errors", "layout", "bones", "decode", "encode", "validate",
                                 "kinds", "extra", "evaluate"}
