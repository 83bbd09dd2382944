"""The house (issue 31, docs/design.md section 9): src/exogen's imports, function-local ones and those for type
checkers included, run one way down its layers, and no module imports itself back through others.

Read from the source (ast), not by importing: every `from . import x`, `from ..pkg.mod import name` and
`import exogen.x` of every module of src/exogen, resolved to the module it loads (a package's name is its
__init__; a name that is a submodule is that submodule).
"""
import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src" / "exogen"
#: the layers, lowest first: a module may import from its own layer and those below it
LAYERS = [
    {"_version", "_native", "_cpu", "_lanes", "errors", "names", "bounds", "safety", "folders", "derive"},
    {"models"},
    {"scenario"},
    {"results"},
    {"sim"},
    {"sweep", "fmu"},
    {"run", "cache_cli", "__init__"},
]


def modules():
    """{dotted module under exogen ("" the package): its file}."""
    out = {}
    for p in SRC.rglob("*.py"):
        parts = p.relative_to(SRC).with_suffix("").parts
        out[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = p
    for p in SRC.glob("*.pyx"):                  # the compiled modules: C, they import nothing of exogen
        out[p.stem] = p
    return out


#: imports that are not dependencies: the probe a Dask worker runs imports exogen there, to report its version
EXEMPT = {("sweep.cluster", "")}


def imports(name, path, known):
    """The modules of exogen that module `name` (at path) imports, each once."""
    if path.suffix == ".pyx":
        return set()
    is_pkg = path.name == "__init__.py"
    pkg = name.split(".") if is_pkg else name.split(".")[:-1]
    pkg = [p for p in pkg if p]
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.level > 0:
            base = pkg[:len(pkg) - (node.level - 1)]
            mod = base + (node.module.split(".") if node.module else [])
            for a in node.names:
                sub = ".".join(mod + [a.name])
                found.add(sub if sub in known else ".".join(mod))
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("exogen"):
            found.add(node.module.removeprefix("exogen").lstrip("."))
        elif isinstance(node, ast.Import):
            found |= {a.name.removeprefix("exogen").lstrip(".") for a in node.names if a.name.startswith("exogen")}
    found.discard(name)
    return {f for f in found if (f in known or f.split(".")[0] == "derive") and (name, f) not in EXEMPT}


def graph():
    known = modules()
    return {name: imports(name, path, known) for name, path in known.items()}


def layer(name):
    top = name.split(".")[0] or "__init__"
    return next(i for i, room in enumerate(LAYERS) if top in room)


def test_every_module_has_a_layer():
    for name in graph():
        assert layer(name) is not None, name


def test_imports_run_down_the_layers():
    """No module imports from a layer above its own (models never reaches up into scenario, results or sim)."""
    up = [(a, b) for a, deps in graph().items() for b in deps if layer(b) > layer(a)]
    assert not up, up


def test_no_import_cycle():
    """No module reaches itself through the imports of others (Tarjan's strongly connected components)."""
    g = graph()
    index, low, stack, on, cycles = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in g.get(v, ()):
            if w not in g:
                continue
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                cycles.append(sorted(comp))

    for v in sorted(g):
        if v not in index:
            visit(v)
    assert not cycles, cycles


def test_the_check_sees_an_upward_import(tmp_path):
    """The reader is not vacuous: models/registry.py imports models.build, and a package face counts."""
    g = graph()
    assert "models.build" in g["models.registry"] and "models" in g["sim.simulate"]
