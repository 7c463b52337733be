"""tools/handover_breakdown.py and tools/compare_campaigns.py: the counts and intervals the
results pages quote."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parents[1]


def load_tool(name: str) -> Any:
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_breakdown_counts_by_the_last_backward_pull_and_the_mass() -> None:
    from letgo.sim.scenario import parse_scenario

    tool = load_tool("handover_breakdown")

    def pull(direction: str, magnitude: float, onset: float = 0.5) -> dict:
        return {"kind": "pull", "direction": direction, "magnitude": magnitude,
                "onset": onset, "duration": 1.0, "rise": 0.2}  # fmt: skip

    def trial(label: str, mass: float, *perturbations: dict) -> dict:
        return {"label": label, "object": {"shape": "cube", "mass": mass},
                "perturbations": list(perturbations)}  # fmt: skip

    protocol = parse_scenario({"seed": 0, "trials": [
        trial("back", 0.1, pull("back", 3.0)),
        # a sequence: its last backward pull (1.5 N) counts, not the front one
        trial("sequence", 0.4, pull("front", 4.0), pull("up", 2.0, 2.0), pull("back", 1.5, 3.5)),
        trial("back", 0.4, pull("back", 3.0)),  # not held
        trial("front", 0.25, pull("front", 3.0)),  # must not release
    ]})  # fmt: skip
    rows = [
        {"trial": 0, "object": "cube", "must_release": True, "held_at_calibration": True,
         "live": {"taken": True}},
        {"trial": 1, "object": "cube", "must_release": True, "held_at_calibration": True,
         "live": {"taken": False}},
        {"trial": 2, "object": "cube", "must_release": True, "held_at_calibration": False},
        {"trial": 3, "object": "cube", "must_release": False, "held_at_calibration": True,
         "live": {"taken": False}},
    ]  # fmt: skip
    t = tool.breakdown(protocol, rows)
    assert t["size"][("cube", ">= 2 N")] == [1, 1]
    assert t["size"][("cube", "1-2 N")] == [0, 1]
    assert t["mass"][("all", "< 0.2 kg")] == [1, 1]
    assert t["mass"][("all", ">= 0.35 kg")] == [0, 1]
    assert t["not_held"][("cube", ">= 0.35 kg")] == [1, 2]
    assert t["not_held"][("cube", "0.2-0.35 kg")] == [0, 1]


def test_clopper_pearson_interval() -> None:
    cp = load_tool("compare_campaigns").clopper_pearson
    assert cp(0, 10)[0] == 0.0 and cp(10, 10)[1] == 1.0
    lo, hi = cp(5, 10)
    assert lo == pytest.approx(0.187, abs=1e-3) and hi == pytest.approx(0.813, abs=1e-3)
