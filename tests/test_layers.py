"""One-way imports between the layers the folders show: ``letgo.core`` imports only the core;
``letgo.io`` the core and IO; ``letgo.analysis`` those and ``letgo.ros1.bridge`` (message
conversion, no middleware); nothing of them imports the simulator or the command line."""

import ast
from pathlib import Path

import letgo

PKG = Path(letgo.__file__).parent
MIDDLEWARE = ("rospy", "genpy", "actionlib", "std_msgs", "sensor_msgs", "std_srvs")
ALLOWED = {
    "core": ("letgo.core",),
    "io": ("letgo.core", "letgo.io"),
    "analysis": ("letgo.core", "letgo.io", "letgo.analysis", "letgo.ros1.bridge"),
}
TOP_LEVEL = {"__init__", "__main__", "cli", "execution"}


def imports_of(path: Path) -> set[str]:
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


def test_each_layer_imports_only_the_layers_below() -> None:
    for layer, allowed in ALLOWED.items():
        files = sorted((PKG / layer).glob("*.py"))
        assert len(files) > 2, f"letgo.{layer} is missing"
        for path in files:
            names = imports_of(path)
            bad = {m for m in names if m.startswith("letgo.") and not m.startswith(allowed)}
            bad |= {m for m in names if m.startswith(MIDDLEWARE)}
            assert not bad, f"letgo.{layer}.{path.stem} imports {bad}"


def test_every_module_is_placed_in_a_layer() -> None:
    loose = {p.stem for p in PKG.glob("*.py")} - TOP_LEVEL
    assert not loose, f"modules outside a layer: {loose}"
