r"""How well the core's pull estimate (:mod:`letgo.core.pull`) measures the receiver's force, per
shape and per fingertip-force estimator, against the simulator's truth (issue #14, item 1).

    python -m letgo.sim.pull_check --seed S --per-class K --out DIR [--workers N]

For every pull trial of a protocol draw (backward, forward, up, down pulls and insisting
receivers on the five shapes, the hand's default sensor errors on), the trial runs with the
core in the loop as ``letgo simulate`` runs it, with its raw frames recorded; the simulator's
truth is recorded beside them (never given to the core). Each frame's pull is then estimated
by :class:`letgo.core.pull.PullEstimator` from four sets of fingertip forces:

* ``truth``: the simulator's contact forces, through the true fingertip frames (the physics
  check: the quasi-static balance should hold);
* ``eq5``: the paper's Eq. 5, each finger scaled to newtons by the calibration's Eq. 1
  reference (``Calibration.force_scale``), as the controller computes its load;
* ``learnt``: the force model letgo ships (fitted on real BioTACs, ``docs/force/``);

the last two through the fingertip frames the core computes from the measured joint angles.
On frames where the receiver's force is at least 1 N, it reports the median angle between
estimate and truth, the median ratio of their magnitudes, the error's RMS, and how often the
truth lies inside the estimate's 95 % ellipsoid. Output: ``DIR/report.json`` and
``DIR/report.md``.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from letgo.core.controller import ControllerConfig, HandoverController
from letgo.core.force_model import SHIPPED_MODEL, ForceModel, load_force_models
from letgo.core.frames import SensorFrame
from letgo.core.pull import PullEstimator
from letgo.sim.campaign import trial_seeds
from letgo.sim.protocol import protocol_scenario
from letgo.sim.scenario import Trial
from letgo.sim.truth import run_with_truth

ESTIMATORS = ("truth", "eq5", "learnt")
MIN_PULL_N = 1.0
"""Frames whose true receiver force is at least this strong are scored (N)."""
CHI2_3_95 = 7.815
"""The 95 % quantile of chi-square with 3 degrees of freedom."""
PULL_LABELS = ("back", "front", "up", "down")


def trial_pulls(
    trial: Trial, index: int, seed: int, fitted_path: str | None = None
) -> dict[str, Any] | None:
    """One trial's per-frame pull estimates and truth (None if not held at calibration);
    with ``fitted_path`` also from those force models (``fitted``)."""
    tt = run_with_truth(trial, index, seed)
    if not tt.handover:
        return None
    n = len(tt.handover)
    ctl = HandoverController(config=ControllerConfig())
    ctl.tare(tt.tare)
    cal = ctl.calibrate(tt.calibration, hold_efforts_Nm=tt.hold_efforts_Nm)
    rest_el = ctl.sensor_rest.electrodes_counts  # type: ignore[union-attr]
    models = {"learnt": ForceModel.load(SHIPPED_MODEL)}
    if fitted_path is not None:
        models["fitted"] = load_force_models(fitted_path)

    def measured(frames: Sequence[SensorFrame]) -> dict[str, NDArray[np.float64]]:
        """Per frame: the fingertip frames from the measured joints, and each estimator's
        base-frame forces through them (Eq. 5 scaled to newtons, as the controller loads)."""
        rows: dict[str, list[NDArray[np.float64]]] = {k: [] for k in ("R", "p", "eq5", *models)}
        for f in frames:
            f_E, _, _ = ctl._forces(f)
            k = ctl.kinematics.fingertips(f.joint_positions_rad)
            rows["R"].append(k.base_R_tip)
            rows["p"].append(k.base_p_tip_m)
            rows["eq5"].append(np.matvec(k.base_R_tip, f_E) * cal.force_scale[:, None])
            for name, m in models.items():
                f_m = m.frame_force_E(f.electrodes_counts, rest_el)
                rows[name].append(np.einsum("fij,fj->fi", k.base_R_tip, f_m))
        return {k: np.array(v) for k, v in rows.items()}

    at_rest, live = measured(tt.calibration), measured(tt.handover)
    out: dict[str, Any] = {"shape": trial.object.shape, "label": trial.label,
                           "receiver_B": tt.receiver_B_N}  # fmt: skip
    quiet = slice(0, 10)  # before the first perturbation (onset 0.5 s): nobody pulls yet
    # The truth's rest is its first handover frames (the simulator's truth is recorded only
    # then); it has no sensor or frame error.
    truth = PullEstimator(tt.force_B_N[quiet].mean(0), tt.base_p_tip_m[quiet].mean(0), 0.0,
                          0.0, 0.0)  # fmt: skip
    sets = {"truth": (truth, tt.force_B_N, tt.base_R_tip, tt.base_p_tip_m)}
    for name in ("eq5", *models):
        est = PullEstimator(at_rest[name].mean(0), at_rest["p"].mean(0))
        sets[name] = (est, live[name], live["R"], live["p"])
    for name, (est, f, R, p) in sets.items():
        pulls = [est.estimate(f[i], R[i], p[i]) for i in range(n)]
        out[name] = np.array([e.force_B_N for e in pulls])
        out[name + "_cov"] = np.array([e.force_cov_B_N2 for e in pulls])
    return out


def _run(args: tuple[Trial, int, int, str | None]) -> dict[str, Any] | None:
    return trial_pulls(*args)


def _angle_deg(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    c = np.einsum("ij,ij->i", a, b) / (np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1))
    return np.degrees(np.arccos(np.clip(c, -1.0, 1.0)))


def score(trials: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """Per estimator and shape: the module docstring's measures over strong-pull frames."""
    out: dict[str, Any] = {}
    shapes = sorted({t["shape"] for t in trials})
    for name in [n for n in (*ESTIMATORS, "fitted") if n in trials[0]]:
        out[name] = {}
        for shape in [*shapes, "all"]:
            rows = [t for t in trials if shape in ("all", t["shape"])]
            r = np.concatenate([t["receiver_B"] for t in rows])
            e = np.concatenate([t[name] for t in rows])
            cov = np.concatenate([t[name + "_cov"] for t in rows])
            m = np.linalg.norm(r, axis=1) >= MIN_PULL_N
            if not m.any():
                continue
            err = e[m] - r[m]
            inside = None
            if name in ("learnt", "fitted"):
                d2 = np.einsum("ti,tij,tj->t", err, np.linalg.inv(cov[m]), err)
                inside = float(np.mean(d2 <= CHI2_3_95))
            out[name][shape] = {
                "frames": int(m.sum()),
                "median_angle_deg": float(np.median(_angle_deg(e[m], r[m]))),
                "median_magnitude_ratio": float(
                    np.median(np.linalg.norm(e[m], axis=1) / np.linalg.norm(r[m], axis=1))
                ),
                "rmse_N": float(np.sqrt((err**2).sum(axis=1).mean())),
                "inside_95_ellipsoid": inside,
            }
    return out


def format_table(report: dict[str, Any]) -> str:
    lines = [
        "| estimator | shape | frames | median angle (deg) | median magnitude ratio | RMSE (N) |",
        "|---|---|---|---|---|---|",
    ]
    for name, scores in report["scores"].items():
        for shape, s in scores.items():
            lines.append(
                f"| {name} | {shape} | {s['frames']} | {s['median_angle_deg']:.1f} | "
                f"{s['median_magnitude_ratio']:.2f} | {s['rmse_N']:.2f} |"
            )
    for name in ("learnt", "fitted"):
        inside = report["scores"].get(name, {}).get("all", {}).get("inside_95_ellipsoid")
        if inside is not None:
            lines.append(f"\nTruth inside the {name} estimate's 95 % ellipsoid: "
                         f"{100 * inside:.0f} %.")  # fmt: skip
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m letgo.sim.pull_check", description=__doc__)
    ap.add_argument("--seed", type=int, required=True, help="protocol seed (a fresh draw)")
    ap.add_argument("--per-class", type=int, default=2)
    ap.add_argument("--masses", type=float, nargs=2, default=(0.05, 0.2), metavar=("LO", "HI"))
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--force-models", help="also score these force models (`fitted`)")
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    sc = protocol_scenario(a.seed, ("cube", "cylinder", "octagonal_prism", "triangular_prism",
                                    "sphere"), a.per_class, False, tuple(a.masses))  # fmt: skip
    jobs = [
        (t, i, s, a.force_models)
        for i, (t, s) in enumerate(zip(sc.trials, trial_seeds(sc), strict=True))
        if t.label in PULL_LABELS
    ]
    with ProcessPoolExecutor(a.workers) as pool:
        got = [g for g in pool.map(_run, jobs) if g is not None]
    report = {
        "command": " ".join(["python -m letgo.sim.pull_check", *(argv or sys.argv[1:])]),
        "n_trials": len(jobs),
        "n_held": len(got),
        "min_pull_N": MIN_PULL_N,
        "scores": score(got),
    }
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "report.json").write_text(json.dumps(report, indent=1) + "\n")
    (out / "report.md").write_text(format_table(report))
    print(format_table(report))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
