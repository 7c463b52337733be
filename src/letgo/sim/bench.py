"""``letgo bench --sim``: simulation speed with the full core in the loop, on one core, and
the core's step as the default runs it in the loop."""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from letgo.core.controller import ControllerConfig
from letgo.sim.campaign import trial_seeds
from letgo.sim.handover import run_trial
from letgo.sim.scenario import parse_scenario
from letgo.sim.training import train_model, training_scenario

_TRIAL = {
    "object": {"shape": "cube", "mass": 0.05},
    "perturbations": [
        {"kind": "pull", "direction": "front", "magnitude": 2.0, "onset": 0.5, "duration": 1.5,
         "rise": 0.4},
        {"kind": "hold", "magnitude": 0.3, "onset": 2.5, "duration": 3.0, "rise": 0.3},
    ],
}  # fmt: skip

# Pulls of four directions on two shapes, for the core's step in the loop.
_PULLS = [
    {"object": {"shape": shape, "mass": 0.2},
     "perturbations": [{"kind": "pull", "direction": d, "magnitude": 3.0, "onset": 0.8,
                        "duration": 2.0, "rise": 0.6, "tremor": 0.03}]}
    for shape in ("cube", "cylinder") for d in ("back", "up", "down", "front")
]  # fmt: skip


def bench_sim(seed: int = 0) -> dict[str, Any]:
    """Wall time of one trial (tare, grasp, calibration, 6.5 s of handover), no model (the
    core holds, detects and filters); then the core's own step, timed inside simulated
    handovers with a model, as the default runs on a hand: its calibration in newtons, so the
    pull gates, the grip reflex and the ramp event run, which ``letgo bench``'s synthetic
    stream cannot give them (:func:`letgo.analysis.bench.bench_core`)."""
    trial = parse_scenario({"seed": seed, "trials": [_TRIAL]}).trials[0]
    run_trial(trial, 0, seed, None, ControllerConfig())  # warm-up: imports, model compile
    t0 = time.perf_counter()
    result = run_trial(trial, 0, seed, None, ControllerConfig())
    wall = time.perf_counter() - t0
    simulated = 0.6 + 0.5 + 5.0 + result.series["t"][-1] + 0.01
    model = train_model(training_scenario(seed=seed, trials_per_class=1))
    config = ControllerConfig().for_model(model)
    pulls = parse_scenario({"seed": seed, "trials": _PULLS})
    latencies_ns: list[int] = []
    classified = 0
    for i, (pull, s) in enumerate(zip(pulls.trials, trial_seeds(pulls), strict=True)):
        r = run_trial(pull, i, s, model, config, step_latencies_ns=latencies_ns)
        classified += sum(r.series["classified"])
    us = np.array(latencies_ns) / 1e3
    return {
        "simulated_s": simulated,
        "wall_s": wall,
        "sim_realtime_factor": simulated / wall,
        "physics_step_s": 0.002,
        "frame_period_s": 0.01,
        "core_steps": len(us),
        "core_classified_fraction": classified / len(us),
        "core_step_us_p50": float(np.percentile(us, 50)),
        "core_step_us_p99": float(np.percentile(us, 99)),
        "core_step_us_max": float(us.max()),
        "budget_us_1khz": 1000.0,
    }
