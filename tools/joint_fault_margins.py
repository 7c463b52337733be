"""How close clean simulated trials come to the core's joint-angle faults (offline).

    .venv/bin/python tools/joint_fault_margins.py [--seed 5] [--per-class 2] [--encoder-errors]

Runs the protocol's pulls, twists, bumps and holds (no sequences) on the five shapes with
``docs/results/model.json`` and prints, up to each trial's release, how far the (true)
joints go beyond their ranges, how fast they move and how far from the first handover frame,
and any fault the core raised on the joint readings it got: the figures behind
``ControllerConfig.joint_range_margin_rad`` and the fields after it (docs/design.md, Faults).
``--encoder-errors`` reads the joints through a simple encoder model (Gaussian noise
0.01 rad, a bias uniform in +-0.05 rad per joint and trial, 0.02 rad of backlash) to check
that the thresholds leave room for one; the evaluation's own encoder model is issue 13's.
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from letgo.classifier import GaussianDirectionClassifier
from letgo.frames import JOINT_NAMES, SensorFrame
from letgo.kinematics import ShadowHandKinematics
from letgo.sim import handover
from letgo.sim.campaign import trial_seeds
from letgo.sim.protocol import protocol_scenario
from letgo.sim.scenario import SHAPES

MODEL = Path(__file__).resolve().parents[1] / "docs" / "results" / "model.json"
NOISE_RAD, BIAS_RAD, BACKLASH_RAD = 0.01, 0.05, 0.02
_CLEAN_FRAME = handover.HandoverSim.frame


class _Encoders:
    """Joint readings through noise, a fixed bias and backlash (a reading follows the joint
    only once it is half the backlash away)."""

    def __init__(self, seed: int) -> None:
        self.rng = np.random.default_rng(seed)
        self.bias = self.rng.uniform(-BIAS_RAD, BIAS_RAD, len(JOINT_NAMES))
        self.held: np.ndarray | None = None

    def read(self, q: np.ndarray) -> np.ndarray:
        h = q.copy() if self.held is None else np.clip(self.held, q - BACKLASH_RAD / 2,
                                                       q + BACKLASH_RAD / 2)  # fmt: skip
        self.held = h
        return h + self.bias + self.rng.normal(0.0, NOISE_RAD, len(q))


def _one(args: tuple) -> dict:
    trial, index, seed, errors = args
    model = GaussianDirectionClassifier.load(MODEL)
    qs, ts = [], []
    if errors:
        encoders = _Encoders(seed)  # a fresh set per trial

        def frame(sim, t_s, contacts):
            f = _CLEAN_FRAME(sim, t_s, contacts)
            q = encoders.read(f.joint_positions_rad)
            return SensorFrame(f.timestamp_s, f.pdc_counts, f.electrodes_counts, q,
                               f.joint_timestamp_s)  # fmt: skip

        handover.HandoverSim.frame = frame  # this worker process only

    def hook(sim, t):
        qs.append(sim.data.qpos[sim.index.qpos_adr].copy())
        ts.append(t)

    r = handover.run_trial(trial, index, seed, model, frame_hook=hook)
    end = len(ts) if r.release_time is None else int(np.searchsorted(ts, r.release_time)) + 1
    q, t = np.array(qs[:end]), np.array(ts[:end])
    lo, hi = ShadowHandKinematics().joint_ranges_rad.T
    if len(q) < 2:  # not held at calibration: no handover frames to measure
        return {"name": trial.name, "dropped": True, "faults": r.faults}
    return {
        "name": trial.name, "dropped": r.dropped, "faults": r.faults,
        "beyond_range": float(np.maximum(lo - q, q - hi).max()),
        "speed": float((np.abs(np.diff(q, axis=0)) / np.diff(t)[:, None]).max()),
        "from_grasp": float(np.abs(q - q[0]).max()),
    }  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=5)
    ap.add_argument("--per-class", type=int, default=2)
    ap.add_argument("--encoder-errors", action="store_true")
    args = ap.parse_args()
    sc = protocol_scenario(args.seed, SHAPES, args.per_class, sequences=False)
    jobs = [(tr, i, s, args.encoder_errors) for i, (tr, s) in
            enumerate(zip(sc.trials, trial_seeds(sc), strict=True))]  # fmt: skip
    with ProcessPoolExecutor(2) as ex:
        rows = list(ex.map(_one, jobs))
    held = [r for r in rows if not r["dropped"]]
    print(f"{len(rows)} trials ({len(rows) - len(held)} dropped or not held at calibration, "
          "left out of the maxima)")  # fmt: skip
    for key, unit in (("beyond_range", "rad"), ("speed", "rad/s"), ("from_grasp", "rad")):
        worst = max(held, key=lambda r: r[key])
        print(f"  {key}: max {worst[key]:+.3f} {unit} ({worst['name']})")
    print(f"  faults raised: {[(r['name'], r['faults']) for r in rows if r['faults']]}")


if __name__ == "__main__":
    main()
