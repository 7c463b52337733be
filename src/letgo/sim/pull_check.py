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
from scipy.optimize import minimize

from letgo.core.controller import ControllerConfig, HandoverController
from letgo.core.force_model import SHIPPED_MODEL, ForceModel, load_force_models
from letgo.core.frames import SensorFrame
from letgo.core.pull import (
    DEFAULT_FORCE_SIGMA_NORMAL_N,
    DEFAULT_FORCE_SIGMA_SHEAR_N,
    DEFAULT_FRAME_SIGMA_RAD,
    PullEstimator,
)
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
Sigmas = tuple[float, float, float, float]
"""``PullEstimator``'s ``(sigma_n, sigma_t, sigma_theta, kappa)``."""


def trial_pulls(
    trial: Trial,
    index: int,
    seed: int,
    fitted_path: str | None = None,
    sigmas: Sigmas | None = None,
) -> dict[str, Any] | None:
    """One trial's per-frame pull estimates and truth (None if not held at calibration);
    with ``fitted_path`` also from those force models (``fitted``), their uncertainty from
    ``sigmas`` (the estimator's defaults if None). ``fitted_inputs`` keeps what the fitted
    estimate was made from, for :func:`fit_sigmas`."""
    tt = run_with_truth(trial, index, seed)
    if not tt.handover:
        return None
    n = len(tt.handover)
    # Eq. 5 calibrates: its forces are the reference the learnt estimates are checked beside
    ctl = HandoverController(config=ControllerConfig(force_estimator="eq5"))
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
        rest = (at_rest[name].mean(0), at_rest["p"].mean(0))
        est = PullEstimator(*rest, *(sigmas or ())) if name == "fitted" else PullEstimator(*rest)
        sets[name] = (est, live[name], live["R"], live["p"])
        if name == "fitted":
            out["fitted_inputs"] = (*rest, live[name], live["R"], live["p"])
    for name, (est, f, R, p) in sets.items():
        pulls = [est.estimate(f[i], R[i], p[i]) for i in range(n)]
        out[name] = np.array([e.force_B_N for e in pulls])
        out[name + "_cov"] = np.array([e.force_cov_B_N2 for e in pulls])
    return out


def _run(args: tuple[Trial, int, int, str | None, Sigmas | None]) -> dict[str, Any] | None:
    return trial_pulls(*args)


def _strong(trial: dict[str, Any]) -> NDArray[np.bool_]:
    return np.linalg.norm(trial["receiver_B"], axis=1) >= MIN_PULL_N


def fitted_pulls(
    trial: dict[str, Any], sigmas: Sigmas, strong_only: bool = True
) -> tuple[NDArray, NDArray]:
    """The fitted set's pulls and covariances on the trial's strong-pull frames (or all), with
    ``sigmas`` (through :class:`letgo.core.pull.PullEstimator` itself)."""
    rest_f, rest_p, f, R, p = trial["fitted_inputs"]
    est = PullEstimator(rest_f, rest_p, *sigmas)
    frames = np.flatnonzero(_strong(trial)) if strong_only else range(len(f))
    got = [est.estimate(f[i], R[i], p[i]) for i in frames]
    return np.array([e.force_B_N for e in got]), np.array([e.force_cov_B_N2 for e in got])


def fit_sigmas(trials: Sequence[dict[str, Any]]) -> Sigmas:
    """``(sigma_n, sigma_t, frame_sigma_rad, kappa)`` of the fitted models by maximum
    likelihood of their pull errors on strong-pull frames (Gaussian, the frame error kept at
    its default): ``min mean(e^T C^-1 e + ln det C)`` over the three force terms."""
    rows = [t for t in trials if _strong(t).any()]
    truths = [t["receiver_B"][_strong(t)] for t in rows]  # fixed while the sigmas vary

    def nll(log_s: NDArray[np.float64]) -> float:
        sn, st, kappa = np.exp(log_s)
        total, n = 0.0, 0
        for t, truth in zip(rows, truths, strict=True):
            est, cov = fitted_pulls(t, (sn, st, DEFAULT_FRAME_SIGMA_RAD, kappa))
            e = est - truth
            total += float((np.einsum("ti,tij,tj->t", e, np.linalg.inv(cov), e)
                            + np.linalg.slogdet(cov)[1]).sum())  # fmt: skip
            n += len(e)
        return total / n

    x0 = np.log([DEFAULT_FORCE_SIGMA_NORMAL_N, DEFAULT_FORCE_SIGMA_SHEAR_N, 0.1])
    res = minimize(nll, x0, method="Nelder-Mead", options={"xatol": 0.01, "fatol": 1e-4})
    sn, st, kappa = (float(v) for v in np.exp(res.x))
    return sn, st, DEFAULT_FRAME_SIGMA_RAD, kappa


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
            m = np.concatenate([_strong(t) for t in rows])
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
        "| estimator | shape | frames | median angle (deg) | median magnitude ratio | RMSE (N) "
        "| truth inside the 95 % ellipsoid |",
        "|---|---|---|---|---|---|---|",
    ]
    for name, scores in report["scores"].items():
        for shape, s in scores.items():
            inside = s["inside_95_ellipsoid"]
            lines.append(
                f"| {name} | {shape} | {s['frames']} | {s['median_angle_deg']:.1f} | "
                f"{s['median_magnitude_ratio']:.2f} | {s['rmse_N']:.2f} | "
                f"{'' if inside is None else f'{100 * inside:.0f} %'} |"
            )
    sig = report.get("fitted_sigmas")
    if sig:
        lines.append("\nThe fitted estimate's uncertainty: " + ", ".join(
            f"{k} {v:.3g}" for k, v in sig.items()) + ".")  # fmt: skip
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m letgo.sim.pull_check", description=__doc__)
    ap.add_argument("--seed", type=int, required=True, help="protocol seed (a fresh draw)")
    ap.add_argument("--per-class", type=int, default=2)
    ap.add_argument("--masses", type=float, nargs=2, default=(0.05, 0.2), metavar=("LO", "HI"))
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--force-models", help="also score these force models (`fitted`)")
    ap.add_argument("--sigmas", type=float, nargs=4, metavar=("SN", "ST", "THETA", "KAPPA"),
                    help="the fitted estimate's uncertainty (PullEstimator's sigma_n N, "
                         "sigma_t N, sigma_theta rad, kappa)")  # fmt: skip
    ap.add_argument("--fit-sigmas", action="store_true",
                    help="fit them instead, by maximum likelihood on this draw")  # fmt: skip
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    if (a.sigmas or a.fit_sigmas) and not a.force_models:
        ap.error("--sigmas and --fit-sigmas need --force-models")
    sc = protocol_scenario(a.seed, ("cube", "cylinder", "octagonal_prism", "triangular_prism",
                                    "sphere"), a.per_class, False, tuple(a.masses))  # fmt: skip
    sigmas = tuple(a.sigmas) if a.sigmas else None
    jobs = [
        (t, i, s, a.force_models, sigmas)
        for i, (t, s) in enumerate(zip(sc.trials, trial_seeds(sc), strict=True))
        if t.label in PULL_LABELS
    ]
    with ProcessPoolExecutor(a.workers) as pool:
        got = [g for g in pool.map(_run, jobs) if g is not None]
    if a.fit_sigmas:
        sigmas = fit_sigmas(got)
        for t in got:
            t["fitted"], t["fitted_cov"] = fitted_pulls(t, sigmas, strong_only=False)
    report = {
        "command": " ".join(["python -m letgo.sim.pull_check", *(argv or sys.argv[1:])]),
        "n_trials": len(jobs),
        "n_held": len(got),
        "min_pull_N": MIN_PULL_N,
        "fitted_sigmas": None
        if sigmas is None
        else dict(zip(("sigma_n_N", "sigma_t_N", "sigma_theta_rad", "kappa"), sigmas, strict=True)),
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
