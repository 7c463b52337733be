"""``letgo bench --sim``: simulation speed with the full core in the loop, on one core."""

from __future__ import annotations

import time
from typing import Any

from letgo.core.controller import ControllerConfig
from letgo.sim.handover import run_trial
from letgo.sim.scenario import parse_scenario

_TRIAL = {
    "object": {"shape": "cube", "mass": 0.05},
    "perturbations": [
        {"kind": "pull", "direction": "front", "magnitude": 2.0, "onset": 0.5, "duration": 1.5,
         "rise": 0.4},
        {"kind": "hold", "magnitude": 0.3, "onset": 2.5, "duration": 3.0, "rise": 0.3},
    ],
}  # fmt: skip


def bench_sim(seed: int = 0) -> dict[str, Any]:
    """Wall time of one trial (tare, grasp, calibration, 6.5 s of handover), no model (the
    core holds, detects and filters; classification costs a few us more per event frame)."""
    trial = parse_scenario({"seed": seed, "trials": [_TRIAL]}).trials[0]
    run_trial(trial, 0, seed, None, ControllerConfig())  # warm-up: imports, model compile
    t0 = time.perf_counter()
    result = run_trial(trial, 0, seed, None, ControllerConfig())
    wall = time.perf_counter() - t0
    simulated = 0.6 + 0.5 + 5.0 + result.series["t"][-1] + 0.01
    return {
        "simulated_s": simulated,
        "wall_s": wall,
        "sim_realtime_factor": simulated / wall,
        "physics_step_s": 0.002,
        "frame_period_s": 0.01,
    }
