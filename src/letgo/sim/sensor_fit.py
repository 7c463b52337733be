"""Fit one force model per simulated BioTAC on the simulator's contact forces (issue #14).

    python -m letgo.sim.sensor_fit --seed 0 --per-class 8 --out MODELS.json [--workers 2]

The simulator's BioTACs are emulated (:mod:`letgo.sim.biotac_emulator`) and unlike the real
ones the shipped model was fitted on (``docs/force/emulator.md``), so in simulation the learnt
force needs models of the simulated sensors, as a real hand needs its own sensors calibrated.
This fits them as a force sensor would, on the training trials of the cube (the object the
direction models are trained on, :func:`letgo.sim.training.training_scenario`), with each
handover frame's raw electrodes beside the simulator's true contact force, per finger
(:meth:`letgo.core.force_model.ForceModel.fit_in_frame`). The result is a
:class:`letgo.core.force_model.FingertipForceModels` file, the one letgo ships as
:data:`letgo.sim.biotac_emulator.SIMULATED_FORCE_MODELS` and every simulated controller runs on.
Only the fit reads the simulator's truth, never the core.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from letgo.core.force_model import FingertipForceModels, ForceModel
from letgo.core.frames import FINGERS
from letgo.sim.campaign import trial_seeds
from letgo.sim.scenario import Trial
from letgo.sim.training import training_scenario
from letgo.sim.truth import run_with_truth

SIMULATED_PULL_SIGMAS = (0.0, 0.37, 0.035, 0.59)
""":class:`letgo.core.pull.PullEstimator`'s ``(sigma_n N, sigma_t N, sigma_theta rad, kappa)``
for forces from :data:`letgo.sim.biotac_emulator.SIMULATED_FORCE_MODELS`: fitted by maximum
likelihood on their pull errors (``python -m letgo.sim.pull_check --seed 61 --per-class 2
--fit-sigmas``, rounded; ``docs/results/pull/``). The errors grow with each finger's force
change (``kappa``) far more than they stand still (``sigma_n`` fitted to 0)."""
MIN_FORCE_N = 0.05
"""Frames in which a fingertip's true force is weaker carry no contact to fit on."""


def _rows(args: tuple[Trial, int, int]):
    tt = run_with_truth(*args)
    if not tt.handover:
        return None
    tare = np.median([f.electrodes_counts for f in tt.tare], axis=0)  # as the controller tares
    drops = tare[None] - np.array([f.electrodes_counts for f in tt.handover])
    return drops, tt.force_E_N


def fit_sensors(
    seed: int = 0, per_class: int = 8, workers: int = 2, ridge: float = 3e-4
) -> FingertipForceModels:
    """Per-finger models from the cube's training trials (module docstring)."""
    sc = training_scenario(seed, per_class)
    jobs = [(t, i, s) for i, (t, s) in enumerate(zip(sc.trials, trial_seeds(sc), strict=True))]
    with ProcessPoolExecutor(workers) as pool:
        got = [g for g in pool.map(_rows, jobs) if g is not None]
    drops = np.concatenate([g[0] for g in got])  # (n, 3, 19)
    force = np.concatenate([g[1] for g in got])  # (n, 3, 3)
    models = []
    for j, finger in enumerate(FINGERS):
        touch = np.linalg.norm(force[:, j], axis=1) >= MIN_FORCE_N
        models.append(ForceModel.fit_in_frame(
            drops[touch, j], force[touch, j], ridge=ridge,
            meta={"fitted_on": f"simulated {finger} BioTAC, training_scenario(seed={seed}, "
                                f"per_class={per_class}), {len(got)} trials"},
        ))  # fmt: skip
    return FingertipForceModels(tuple(models), {"seed": seed, "per_class": per_class})


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m letgo.sim.sensor_fit", description=__doc__)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--per-class", type=int, default=8)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    models = fit_sensors(a.seed, a.per_class, a.workers)
    models.save(a.out)
    print(f"wrote {a.out}: {[m.meta['rows'] for m in models.models]} rows per finger")
    return 0


if __name__ == "__main__":
    sys.exit(main())
