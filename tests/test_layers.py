"""The package's layers: no module imports a layer above its own, and the sandbox child stays light.

An AST walk over ``src/autosketch`` (every import: top-level, in functions, under
TYPE_CHECKING). ``LAYERS`` lists the layers lowest first; a module belongs to the layer
of its longest prefix there, and may import its own layer and those below.
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src"
ROOT = "autosketch"

LAYERS: tuple[tuple[str, ...], ...] = (
    ("errors",),
    ("limits", "fileio", "jsontext", "hub", "options", "examples", "data"),  # data: fetched data sets (errors, fileio)
    ("geometry",),
    ("sketch",),
    ("measure",),  # ink samples, shape numbers, style statistics: numpy only
    ("svg", "raster"),
    ("region",),  # where new strokes may go (raster's canvas transform)
    ("progress", "style"),
    ("adjust",),  # the sandbox: stroke API, validator, child, runner
    ("vlm",),  # the VLM client layer the critics and the vlm guide share (transport, retries, transcript)
    ("critic",),
    ("guide", "optimize"),
    ("adjust.loop", "adjust.guard"),  # the stage-2 loop
    ("backends", "run_report"),
    ("candidates",),  # ranking candidate completions (optimize's maps, raster, measure)
    ("pipeline", "restyle"),
    ("completion", ""),  # the front door ("": the package itself)
    ("bench",),
    ("executor",),  # worker processes: a local pool or Ray tasks (errors only)
    ("eval",),
    ("batch",),  # autosketch batch: eval's scores, the executor
    ("web",),  # autosketch serve: the app over the front door
    ("cli", "__main__"),
)
# Where the sandbox child starts (``adjust.sandbox.BOOT``); ``autosketch`` and
# ``autosketch.adjust`` are bare packages there (their __init__ does not run).
CHILD_ENTRY = "autosketch.adjust._child"
CHILD_BARE = {"autosketch", "autosketch.adjust"}
# Loaded in the child only when the code calls ``sketch.consolidate()`` (scipy,
# scikit-image, networkx), before the lock-down (``_child.warm_up``).
CHILD_ON_DEMAND = {"autosketch.adjust.consolidate"}
CHILD_THIRD_PARTY = {"numpy"}


def module_files() -> dict[str, Path]:
    """Every module of the package by dotted name (a package by its own name)."""
    out = {}
    for path in sorted((SRC / ROOT).rglob("*.py")):
        parts = list(path.relative_to(SRC).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = path
    return out


MODULES = module_files()


def imports(name: str) -> list[tuple[int, str]]:
    """(line, imported module) for every import in module ``name``; ``from p import m`` of a
    submodule counts as importing ``p.m``. ``from autosketch import __version__`` is left out
    (the version is every layer's)."""
    path = MODULES[name]
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            names = [alias.name for alias in node.names]
            if base == ROOT and names == ["__version__"]:
                continue
            subs = [f"{base}.{n}" for n in names if f"{base}.{n}" in MODULES]
            found += [(node.lineno, target) for target in subs or [base]]
    return found


def layer(name: str) -> int:
    """The index in LAYERS of module ``name`` (its longest matching prefix)."""
    rest = name[len(ROOT) + 1 :] if name != ROOT else ""
    best, depth = None, -1
    for index, prefixes in enumerate(LAYERS):
        for prefix in prefixes:
            matches = rest == prefix if prefix == "" else rest == prefix or rest.startswith(prefix + ".")
            if matches and len(prefix) > depth:
                best, depth = index, len(prefix)
    assert best is not None, f"{name} is in no layer: add it to LAYERS in tests/test_layers.py"
    return best


def owning_module(target: str) -> str | None:
    """The package module an imported name lives in (``autosketch.x.y`` or its package)."""
    while target and target not in MODULES:
        target = target.rpartition(".")[0]
    return target or None


def test_every_module_has_a_layer():
    for name in MODULES:
        layer(name)


def test_no_module_imports_a_layer_above_its_own():
    upward = []
    for name in MODULES:
        for line, target in imports(name):
            if target != ROOT and not target.startswith(ROOT + "."):
                continue
            owner = owning_module(target)
            assert owner is not None, f"{MODULES[name]}:{line} imports {target}, which does not exist"
            if layer(owner) > layer(name):
                upward.append(
                    f"{MODULES[name].relative_to(SRC)}:{line}: {name} (layer {layer(name)}: {LAYERS[layer(name)]}) "
                    f"imports {owner} (layer {layer(owner)}: {LAYERS[layer(owner)]})"
                )
    assert not upward, "imports of a higher layer:\n" + "\n".join(upward)


def child_modules() -> tuple[set[str], dict[str, str]]:
    """The package modules the sandbox child may import, and its other imports: {top-level
    name: the first module importing it}."""
    seen, other, todo = set(), {}, [CHILD_ENTRY]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        parent = name.rpartition(".")[0]
        if parent and parent not in CHILD_BARE:  # a package's __init__ runs before its modules
            todo.append(parent)
        if name in CHILD_ON_DEMAND:
            continue
        for _, target in imports(name):
            top = target.split(".")[0]
            if top == ROOT:
                todo.append(owning_module(target) or target)
            elif top != "__future__":
                other.setdefault(top, name)
    return seen, other


def test_the_sandbox_child_imports_numpy_the_stdlib_and_the_layers_up_to_the_stroke_api():
    modules, other = child_modules()
    heavy = {top: by for top, by in other.items() if top not in sys.stdlib_module_names | CHILD_THIRD_PARTY}
    assert not heavy, f"the sandbox child would import {heavy} (module: first importer)"
    api_layer = LAYERS.index(("adjust",))
    above = sorted(m for m in modules if layer(m) > api_layer)
    assert not above, f"the sandbox child would import {above}"
    assert {"autosketch.adjust.api", "autosketch.measure.shape"} <= modules
    assert "autosketch.adjust.sandbox" not in modules and "autosketch.adjust.loop" not in modules
