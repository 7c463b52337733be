"""One-way imports: the core never imports the tools, the simulator or the command line."""

import ast
from pathlib import Path

import letgo

PKG = Path(letgo.__file__).parent
CORE = {
    "frames", "biotac", "kinematics", "kinematics_mj", "window", "events", "features",
    "classifier", "release", "control", "calibration", "faults", "controller", "force_model",
    "pull",
}  # fmt: skip
ABOVE_CORE = (
    "letgo.sim", "letgo.cli", "letgo.bench", "letgo.plots", "letgo.synthetic", "letgo.evaluation",
    "letgo.report", "letgo.recording", "letgo.replay", "letgo.messages", "letgo.sinks",
    "letgo.live", "letgo.ros1", "letgo.execution", "letgo.force_io", "letgo.force_report",
)  # fmt: skip
MIDDLEWARE = ("rospy", "genpy", "actionlib", "std_msgs", "sensor_msgs", "std_srvs")


def imports_of(path: Path) -> set[str]:
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


def test_core_modules_import_only_the_core() -> None:
    for name in sorted(CORE):
        bad = {m for m in imports_of(PKG / f"{name}.py") if m.startswith(ABOVE_CORE + MIDDLEWARE)}
        assert not bad, f"letgo.{name} imports {bad}"


def test_every_module_is_placed_in_a_layer() -> None:
    modules = {p.stem for p in PKG.glob("*.py")} - {"__init__", "__main__"}
    known = CORE | {m.split(".")[1] for m in ABOVE_CORE}
    assert modules <= known, f"unplaced modules: {modules - known}"
