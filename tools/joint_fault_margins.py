"""How close clean simulated trials come to the core's joint-angle faults (offline).

    .venv/bin/python tools/joint_fault_margins.py [--seed 5] [--per-class 2] [--campaign]
        [--no-hand-errors] [--offsets 3000]

Runs the protocol's pulls, twists, bumps, holds, insisting receivers and approaches (no
sequences) on the five shapes with ``docs/results/model.json`` (``--campaign``: the fault
campaign's fault-free base trials instead, ``letgo.sim.fault_campaign``) and prints, up to
each trial's release:

* from the true joints: how far they go beyond their ranges, how fast they move and how far
  from the first handover frame, the figures behind ``ControllerConfig.joint_range_margin_rad``
  and the fields after it (docs/design.md, Faults);
* from the readings the core got (through the trial's hand errors, issue 13's encoder noise,
  bias and backlash, unless ``--no-hand-errors``): the largest change between two frames,
  and the largest step statistic of ``ControllerConfig.max_joint_step_rad``, a change beyond
  both the change before it and the change after it;
* with ``--offsets N``: of N encoder offsets of 0.05-0.15 rad (either sign, a random joint,
  at a random held frame of a random trial, added to the recorded readings), how many the
  step check at ``max_joint_step_rad`` misses;
* any fault the core raised.
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from letgo.core.classifier import GaussianDirectionClassifier
from letgo.core.controller import ControllerConfig, HandoverController
from letgo.core.frames import JOINT_NAMES
from letgo.core.kinematics import ShadowHandKinematics
from letgo.sim import handover
from letgo.sim.campaign import trial_seeds
from letgo.sim.fault_campaign import campaign_trials
from letgo.sim.protocol import protocol_scenario
from letgo.sim.scenario import SHAPES

MODEL = Path(__file__).resolve().parents[1] / "docs" / "results" / "model.json"
OFFSETS_RAD = (0.05, 0.15)


def step_statistic(q: np.ndarray) -> np.ndarray:
    """Per frame ``k`` of ``q`` (frames x joints) from the second to the last but one, per
    joint: ``|d_k| - max(|d_{k-1}|, |d_{k+1}|)`` with ``d_k = q_k - q_{k-1}``, the quantity
    the step check compares with ``max_joint_step_rad``."""
    d = np.diff(q, axis=0)
    return np.abs(d[1:-1]) - np.maximum(np.abs(d[:-2]), np.abs(d[2:]))


def _one(args: tuple) -> dict:
    trial, index, seed = args
    model = GaussianDirectionClassifier.load(MODEL)
    qs, readings, held = [], [], []
    step = HandoverController.step

    def recording_step(ctl: HandoverController, frame):  # what the core got, until release
        was = ctl.released
        r = step(ctl, frame)
        readings.append(frame.joint_positions_rad.copy())
        held.append(not (was or r.released))
        return r

    def hook(sim, t):
        qs.append(sim.data.qpos[sim.index.qpos_adr].copy())

    HandoverController.step = recording_step  # this worker process only
    try:
        r = handover.run_trial(trial, index, seed, model, frame_hook=hook)
    finally:
        HandoverController.step = step
    n = int(np.sum(held))
    q, read = np.array(qs[:n]), np.array(readings[:n])
    if n < 4 or r.dropped:  # not held at calibration, or lost: no grasp to measure
        return {"name": trial.name, "dropped": True, "faults": r.faults}
    lo, hi = ShadowHandKinematics().joint_ranges_rad.T
    stat = step_statistic(read)
    j = int(stat.argmax()) % stat.shape[1]
    return {
        "name": trial.name, "dropped": False, "faults": r.faults, "readings": read,
        "beyond_range": float(np.maximum(lo - q, q - hi).max()),
        "speed": float((np.abs(np.diff(q, axis=0)) / handover.SimConfig().frame_period_s).max()),
        "from_grasp": float(np.abs(q - q[0]).max()),
        "reading_change": float(np.abs(np.diff(read, axis=0)).max()),
        "step": float(stat.max()), "step_joint": JOINT_NAMES[j],
    }  # fmt: skip


def missed_offsets(segments: list[np.ndarray], n: int, threshold: float, seed: int = 1) -> int:
    """How many of ``n`` random offsets (module docstring) the step check misses."""
    rng = np.random.default_rng(seed)
    missed = 0
    for _ in range(n):
        q = segments[int(rng.integers(len(segments)))].copy()
        k, j = int(rng.integers(3, len(q) - 2)), int(rng.integers(len(JOINT_NAMES)))
        q[k:, j] += float(rng.choice([-1.0, 1.0]) * rng.uniform(*OFFSETS_RAD))
        missed += not (step_statistic(q[k - 3 : k + 3]) > threshold).any()
    return missed


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=5)
    ap.add_argument("--per-class", type=int, default=2)
    ap.add_argument("--campaign", action="store_true", help="the fault campaign's base trials")
    ap.add_argument("--no-hand-errors", action="store_true", help="exact joint readings")
    ap.add_argument("--offsets", type=int, default=0, help="offsets to inject offline")
    args = ap.parse_args()
    if args.campaign:
        base = [ct for ct in campaign_trials() if ct.kind is None and ct.releasing]
        trials, seeds = [ct.trial for ct in base], [ct.seed for ct in base]
    else:
        sc = protocol_scenario(args.seed, SHAPES, args.per_class, sequences=False)
        trials, seeds = list(sc.trials), trial_seeds(sc)
    if args.no_hand_errors:
        trials = [t.model_copy(update={"hand_errors": False}) for t in trials]
    jobs = [(tr, i, s) for i, (tr, s) in enumerate(zip(trials, seeds, strict=True))]
    with ProcessPoolExecutor(2) as ex:
        rows = list(ex.map(_one, jobs))
    held = [r for r in rows if not r["dropped"]]
    n_frames = sum(len(r["readings"]) for r in held)
    print(f"{len(rows)} trials ({len(rows) - len(held)} dropped or not held at calibration, "
          f"left out of the maxima), {n_frames} held frames")  # fmt: skip
    for key, unit in (("beyond_range", "rad"), ("speed", "rad/s"), ("from_grasp", "rad"),
                      ("reading_change", "rad"), ("step", "rad")):  # fmt: skip
        worst = max(held, key=lambda r: r[key])
        where = f", {worst['step_joint']}" if key == "step" else ""
        print(f"  {key}: max {worst[key]:+.4f} {unit} ({worst['name']}{where})")
    threshold = ControllerConfig().max_joint_step_rad
    if args.offsets:
        segments = [r["readings"] for r in held if len(r["readings"]) >= 6]
        missed = missed_offsets(segments, args.offsets, threshold)
        print(f"  offsets of {OFFSETS_RAD[0]}-{OFFSETS_RAD[1]} rad missed by the step check at "
              f"{threshold} rad: {missed} of {args.offsets}")  # fmt: skip
    print(f"  faults raised: {[(r['name'], r['faults']) for r in rows if r['faults']]}")


if __name__ == "__main__":
    main()
