"""``letgo bench``: per-step latency of the full controller (Algorithm 1 for three fingers).

The stream mixes steady grasp with perturbations of every class, so event frames (which add
the classifier and the release rule) are part of the measurement, as on a real hand. Each
``step`` is timed with ``perf_counter_ns``; the garbage collector stays on, as it would in a
real loop.
"""

from __future__ import annotations

import platform
import time
from typing import Any

import numpy as np

from letgo.analysis.synthetic import DT_S, grasp_frames, perturbation_frames, train_synthetic_model
from letgo.core.classifier import DEFAULT_CLASSES
from letgo.core.controller import ControllerConfig, HandoverController


def bench_core(
    n_frames: int = 10_000, seed: int = 0, config: ControllerConfig | None = None
) -> dict[str, Any]:
    """Time ``HandoverController.step`` over at least ``n_frames`` frames (``config``:
    default ``ControllerConfig()``, learnt forces included: the synthetic stream means little
    to them, but a step takes as long, :mod:`letgo.analysis.synthetic`)."""
    config = config or ControllerConfig()
    model, tare, calib = train_synthetic_model(seed, config=config)
    ctl = HandoverController(model=model, config=config)
    ctl.tare(tare)
    ctl.calibrate(calib)
    rng = np.random.default_rng(seed + 1)
    latencies_ns: list[int] = []
    n_events = n_releases = 0
    t = calib[-1].timestamp_s + DT_S
    k = 0
    while len(latencies_ns) < n_frames:
        kind = DEFAULT_CLASSES[k % len(DEFAULT_CLASSES)]
        k += 1
        segment = grasp_frames(t, 0.5, rng) + perturbation_frames(t + 0.5, kind, rng)
        for frame in segment:
            t0 = time.perf_counter_ns()
            r = ctl.step(frame)
            latencies_ns.append(time.perf_counter_ns() - t0)
            n_events += r.event
        t = segment[-1].timestamp_s + DT_S
        if ctl.released:
            n_releases += 1
            ctl.reset()  # next handover: not timed
    us = np.array(latencies_ns) / 1e3
    return {
        "frames": len(us),
        "fingers": 3,
        "event_fraction": n_events / len(us),
        "releases": n_releases,
        "step_us_mean": float(us.mean()),
        "step_us_p50": float(np.percentile(us, 50)),
        "step_us_p90": float(np.percentile(us, 90)),
        "step_us_p99": float(np.percentile(us, 99)),
        "step_us_max": float(us.max()),
        "budget_us_1khz": 1000.0,
        "python": platform.python_version(),
        "machine": platform.machine(),
    }
