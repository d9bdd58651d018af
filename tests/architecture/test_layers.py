"""The package's shape, checked on its source: no import cycle (module level or inside functions,
the CLI's lazy imports aside), the layers import downwards only, no function longer than a screen
or two. These are the seams docs/architecture.md describes."""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "pantocat"
# lowest first: a layer may import its own and lower layers only
LAYERS = ["errors|units|machine|exudyn_settings|cache|laws", "config", "catenary|pantograph|contact", "solver", "post",
          "studies|realtime", "cli"]
MAX_LINES = 60


def _module_name(path: Path) -> str:
    rel = path.relative_to(PACKAGE.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _modules() -> dict[str, Path]:
    return {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _imports(name: str, path: Path, modules: set[str]) -> set[str]:
    """pantocat modules that ``name`` imports anywhere in its body (``from . import x`` is an
    import of the submodule x, not of the package's own ``__init__``)."""
    tree = ast.parse(path.read_text())
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            subs = [f"{mod}.{a.name}" for a in node.names if f"{mod}.{a.name}" in modules]
            targets = subs if len(subs) == len(node.names) else [mod] + subs
        elif isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        else:
            continue
        out.update(t for t in targets if t.startswith("pantocat"))
    return out


def import_graph() -> dict[str, set[str]]:
    mods = _modules()
    graph = {}
    for name, path in mods.items():
        if name == "pantocat.cli":
            graph[name] = set()  # the CLI imports lazily, per command: it sits on top of everything
            continue
        graph[name] = {t for t in _imports(name, path, set(mods)) if t in mods and t != name}
    return graph


def _layer(module: str) -> int:
    top = module.split(".")[1] if "." in module else ""
    for i, layer in enumerate(LAYERS):
        if top in layer.split("|"):
            return i
    return -1  # pantocat/__init__, __main__


def test_no_import_cycle():
    graph = import_graph()
    state: dict[str, int] = {}
    stack: list[str] = []
    cycles = []

    def visit(m: str) -> None:
        state[m] = 1
        stack.append(m)
        for n in sorted(graph[m]):
            if state.get(n) == 1:
                cycles.append(stack[stack.index(n):] + [n])
            elif n not in state:
                visit(n)
        stack.pop()
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m)
    assert not cycles, "import cycles:\n" + "\n".join(" -> ".join(c) for c in cycles)


def test_layers_import_downwards_only():
    bad = [f"{m} ({LAYERS[_layer(m)]}) imports {n} ({LAYERS[_layer(n)]})"
           for m, deps in import_graph().items() for n in deps
           if _layer(m) >= 0 and _layer(n) >= 0 and _layer(n) > _layer(m)]
    assert not bad, "\n".join(bad)


def test_builders_do_not_import_each_other_across_kinds():
    """Catenary, pantograph and contact builders are siblings; contact may read both."""
    bad = [f"{m} imports {n}" for m, deps in import_graph().items() for n in deps
           if m.split(".")[1:2] == ["catenary"] and n.split(".")[1:2] in (["pantograph"], ["contact"])
           or m.split(".")[1:2] == ["pantograph"] and n.split(".")[1:2] in (["catenary"], ["contact"])]
    assert not bad, "\n".join(bad)


def long_functions() -> list[str]:
    out = []
    for name, path in _modules().items():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                n = node.end_lineno - node.lineno + 1
                if n > MAX_LINES:
                    out.append(f"{name}.{node.name}: {n} lines")
    return out


def test_no_function_longer_than_a_screen_or_two():
    assert not long_functions(), "\n".join(long_functions())


def test_the_checker_sees_cycles_and_long_functions(tmp_path, monkeypatch):
    """The checks above would fail on a cycle and on a long function (they are not vacuous)."""
    pkg = tmp_path / "pantocat"
    (pkg / "config").mkdir(parents=True)
    (pkg / "solver").mkdir()
    for d in (pkg, pkg / "config", pkg / "solver"):
        (d / "__init__.py").write_text("")
    (pkg / "config" / "a.py").write_text("from ..solver import b\n")
    (pkg / "solver" / "b.py").write_text("def f():\n    from ..config import a\n" + "    x = 1\n" * 90)
    monkeypatch.setattr(__import__(__name__, fromlist=["PACKAGE"]), "PACKAGE", pkg)
    with pytest.raises(AssertionError, match="cycles"):
        test_no_import_cycle()
    with pytest.raises(AssertionError, match="imports pantocat.solver"):
        test_layers_import_downwards_only()
    assert long_functions() == ["pantocat.solver.b.f: 92 lines"]


def _is_package_module(module: str | None) -> bool:
    """An absolute import of pantocat itself (``pantocat`` or ``pantocat.x``, not ``pantocatx``)."""
    return module is not None and (module == "pantocat" or module.startswith("pantocat."))


def private_reads() -> list[str]:
    """``x._name`` on anything but ``self`` / ``cls``, and ``from m import _name``: a module reading
    another one's private parts."""
    out = []
    for name, path in _modules().items():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__"):
                base = node.value
                if not (isinstance(base, ast.Name) and base.id in ("self", "cls")):
                    out.append(f"{name}:{node.lineno}: .{node.attr}")
            elif isinstance(node, ast.ImportFrom) and (node.level or _is_package_module(node.module)):
                out += [f"{name}:{node.lineno}: imports {a.name}" for a in node.names
                        if a.name.startswith("_") and not a.name.startswith("__")]
    return out


def test_no_module_reads_another_ones_private_parts():
    assert not private_reads(), "\n".join(private_reads())


def test_the_private_check_sees_relative_and_absolute_imports(tmp_path, monkeypatch):
    """A private name imported relatively or absolutely, or read as an attribute, is reported; a
    public one and another library's private name are not."""
    pkg = tmp_path / "pantocat"
    (pkg / "solver").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "solver" / "__init__.py").write_text("")
    (pkg / "solver" / "a.py").write_text("_y = 1\nz = 2\n")
    (pkg / "solver" / "b.py").write_text(
        "from pantocat.solver.a import _y\n"       # absolute: reported
        "from .a import _y as y2\n"                # relative: reported
        "from pantocat.solver.a import z\n"        # public: fine
        "from numpy import _globals\n"             # another library's: not ours to police
        "import pantocat.solver.a as a\n"
        "w = a._y\n")                               # attribute: reported
    monkeypatch.setattr(__import__(__name__, fromlist=["PACKAGE"]), "PACKAGE", pkg)
    assert private_reads() == ["pantocat.solver.b:1: imports _y", "pantocat.solver.b:2: imports _y",
                               "pantocat.solver.b:6: ._y"]


def test_no_solver_module_over_400_lines():
    """The solvers stay a package of one-job modules: none grows past 400 lines."""
    long = {name: len(path.read_text().splitlines()) for name, path in _modules().items()
            if name.startswith("pantocat.solver")}
    assert not {n: k for n, k in long.items() if k > 400}, long
