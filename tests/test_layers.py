"""The package's layer rule (docs/ARCHITECTURE.md): a module imports only from its own layer
or below, no imports form a circle, from outside a folder one imports its face (or a module
the docs name), and nothing below the command line imports it, ``__main__`` blocks included.
A new module goes into LAYERS here and in the doc."""
from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "motn_kaitai"

#: Bottom to top. A folder's name stands for all of its modules unless one is named on its
#: own. Keep in step with docs/ARCHITECTURE.md.
LAYERS: list[set[str]] = [
    {"errors", "layout", "limits", "output", "progress", "bones", "rotation", "_version", "_generated",
     "_spec"},
    {"spec", "spec_dump", "checks", "decode", "filekeys", "encode", "validate", "kinds", "extra", "audit"},
    {"evaluate"},
    {"tracks", "records", "model", "merge"},
    {"loader", "writer", "authoring"},
    {"export", "synth", "viewer", "plot"},
    {"cli", "__init__", "__main__"},
]
LAYER = {name: i for i, layer in enumerate(LAYERS) for name in layer}

#: Modules inside a folder that other folders may import by path (the docs name them);
#: anything else in a folder is reached through its face, the folder's ``__init__``.
NAMED_MODULES = {"export.pack", "export.schema", "export.merge", "export.gltf", "export.rig",
                 "synth.generator", "synth.conformance",
                 "synth.realistic", "synth.stats", "synth.realism"}


def module_name(path: Path) -> str:
    """Dotted name inside the package: ``export.document``; a face is its folder's name."""
    parts = list(path.relative_to(PACKAGE).with_suffix("").parts)
    if parts[-1] == "__init__" and len(parts) > 1:
        parts.pop()
    return ".".join(parts)


def _resolve(path: Path, node: ast.ImportFrom) -> list[str]:
    """The package modules an ``import from`` names (dotted), resolved from ``path``."""
    if node.level:
        base = list(path.relative_to(PACKAGE).parent.parts)
        base = base[:len(base) - (node.level - 1)] if node.level > 1 else base
        prefix = base + (node.module.split(".") if node.module else [])
    elif node.module and node.module.split(".")[0] == "motn_kaitai":
        prefix = node.module.split(".")[1:]
    else:
        return []
    found = []
    if not prefix:  # from . import a, b at the top of the package
        for a in node.names:
            found.append(a.name if _exists([a.name]) else "__init__")
        return found
    if not node.module:  # from . import a (inside a folder) or from .. import a
        for a in node.names:
            found.append(".".join(prefix + [a.name]) if _exists(prefix + [a.name]) else ".".join(prefix))
        return found
    return [".".join(prefix)]  # from X import name: the names come from module X


def _exists(parts: list[str]) -> bool:
    where = PACKAGE.joinpath(*parts)
    return where.with_suffix(".py").is_file() or (where / "__init__.py").is_file()


def _imports(path: Path) -> set[str]:
    """Package modules ``path`` imports at run time (anywhere in it, ``__main__`` blocks
    included; not under TYPE_CHECKING)."""
    tree = ast.parse(path.read_text(), str(path))
    skip: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            skip.update(id(n) for b in node.body for n in ast.walk(b))
    found: set[str] = set()
    me = module_name(path)
    for node in ast.walk(tree):
        if id(node) not in skip and isinstance(node, ast.ImportFrom):
            found.update(m or "__init__" for m in _resolve(path, node))
        elif id(node) not in skip and isinstance(node, ast.Import):
            found.update(".".join(a.name.split(".")[1:]) or "__init__" for a in node.names
                         if a.name.split(".")[0] == "motn_kaitai")
    found.discard(me)
    return found


def _graph() -> dict[str, set[str]]:
    return {module_name(p): _imports(p) for p in sorted(PACKAGE.rglob("*.py"))
            if "_generated" not in p.parts}


def layer_of(name: str) -> int | None:
    """A module's layer: its own entry, else its folder's."""
    while name:
        if name in LAYER:
            return LAYER[name]
        name = name.rpartition(".")[0]
    return None


def test_the_graph_sees_the_folders():
    graph = _graph()
    assert {"cli.main", "cli.args", "export.document", "export.pack", "synth.generator"} <= set(graph)
    assert "export.document" in graph["export.json_text"]


def test_every_module_has_a_layer():
    missing = sorted(m for m in _graph() if layer_of(m) is None)
    assert not missing, f"add {missing} to LAYERS in tests/test_layers.py and docs/ARCHITECTURE.md"


def test_imports_point_down():
    upward = [(m, dep) for m, deps in _graph().items() for dep in sorted(deps)
              if layer_of(dep) is not None and layer_of(dep) > layer_of(m)]
    assert not upward, f"upward imports (module, imported): {upward}"


def test_no_import_circle():
    graph = _graph()
    state: dict[str, int] = {}

    def visit(m: str, path: list[str]) -> None:
        state[m] = 1
        for dep in sorted(graph.get(m, ())):
            assert state.get(dep) != 1, f"import circle: {' -> '.join(path + [dep])}"
            if dep not in state:
                visit(dep, path + [dep])
        state[m] = 2

    for m in graph:
        if m not in state:
            visit(m, [m])


def test_from_outside_a_folder_import_its_face():
    graph = _graph()
    folders = {m.rpartition(".")[0] for m in graph if "." in m}
    reaches = [(m, dep) for m, deps in graph.items() for dep in sorted(deps)
               if dep.rpartition(".")[0] in folders and not m.startswith(dep.rpartition(".")[0] + ".")
               and m != dep.rpartition(".")[0] and dep not in NAMED_MODULES]
    assert not reaches, f"imports past a folder's face (module, imported): {reaches}"


def test_nothing_below_the_command_line_imports_it():
    below = [m for m, deps in _graph().items()
             if not m.startswith("cli") and m not in ("__main__",)
             and any(d == "cli" or d.startswith("cli.") for d in deps)]
    assert not below, f"modules below the command line that import it: {below}"


def test_the_model_layer_does_not_reach_up():
    # the model is what every layer above shares: it must not know the loader, writer,
    # authoring or exports
    allowed = {"errors", "layout", "bones", "decode", "encode", "validate", "kinds", "extra",
               "evaluate", "tracks", "records", "merge"}
    graph = _graph()
    for m in ("tracks", "records", "model", "merge"):
        assert graph[m] <= allowed, (m, graph[m] - allowed)


def test_modules_and_functions_stay_small():
    """No module over 800 lines and no function over 80 (docs/ARCHITECTURE.md); a vectorised
    decoder may be longer where splitting would cost speed, and its docstring says so."""
    too_long = []
    for path in sorted(PACKAGE.rglob("*.py")):
        if "_generated" in path.parts:
            continue
        text = path.read_text()
        name = module_name(path)
        if text.count("\n") > 800:
            too_long.append(f"{name}: {text.count(chr(10))} lines")
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                length = node.end_lineno - node.lineno + 1
                if length > 80 and "on purpose" not in (ast.get_docstring(node) or ""):
                    too_long.append(f"{name}.{node.name}: {length} lines")
    assert not too_long, too_long
