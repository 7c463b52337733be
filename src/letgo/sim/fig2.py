"""The paper's Fig. 2 experiment: one small perturbation on one finger, under position control
and under letgo's effort controller.

The cube is held in its stored grasp; after settling, a force of ``push_N`` presses on the
middle finger's middle phalanx towards the object (smooth ramp of 0.1 s, held 0.5 s), as a
person pressing the finger would. The middle finger's contact force (simulator truth) is
recorded. Under position control the servos hold the joint angles, so the finger transmits
the push into the object; under the effort controller (the full core in the loop, sensing only
through the emulated BioTACs) the finger gives way to keep its contact force.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from letgo.controller import ControllerConfig, HandoverController
from letgo.sim.handover import HandoverSim
from letgo.sim.scenario import parse_scenario

_TRIAL = {
    "object": {"shape": "cube", "mass": 0.05},
    "perturbations": [{"kind": "hold", "magnitude": 0.0, "onset": 100.0, "duration": 1.0}],
}


@dataclass
class Fig2Result:
    t_s: np.ndarray
    position_N: np.ndarray
    effort_N: np.ndarray

    @property
    def position_peak_N(self) -> float:
        return float(self.position_N.max())

    @property
    def effort_peak_N(self) -> float:
        return float(self.effort_N.max())

    def to_json(self) -> dict[str, float]:
        base_p, base_e = float(self.position_N[0]), float(self.effort_N[0])
        return {
            "position_peak_N": self.position_peak_N,
            "effort_peak_N": self.effort_peak_N,
            "ratio": self.position_peak_N / self.effort_peak_N,
            "position_rise_N": self.position_peak_N - base_p,
            "effort_rise_N": self.effort_peak_N - base_e,
            "rise_ratio": (self.position_peak_N - base_p) / max(self.effort_peak_N - base_e, 1e-9),
        }


def _push(t: float, onset: float, push_N: float) -> float:
    if t < onset or t > onset + 0.7:
        return 0.0
    s = min(1.0, (t - onset) / 0.1, (onset + 0.7 - t) / 0.1)
    return push_N * (0.5 - 0.5 * math.cos(math.pi * s))


def _run(actuation: str, push_N: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    trial = parse_scenario({"seed": seed, "trials": [_TRIAL]}).trials[0]
    sim = HandoverSim(trial, seed, actuation=actuation)
    m, d = sim.model, sim.data
    body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "mfmiddle")
    ctl = None
    period = sim.config.frame_period_s
    t = -6.0
    frames, calib = [], []
    if actuation == "effort":
        ctl = HandoverController(config=ControllerConfig())
        ctl.tare([sim.frame(-7.0 + k * period, None) for k in range(60)])
    times, forces = [], []
    onset = 0.5
    while t < 2.0 - 1e-9:
        contacts = sim.contacts()
        frame = sim.frame(t, contacts)
        if actuation == "effort":
            assert ctl is not None
            if t < 0.0:
                sim.apply_efforts(sim.grasp_efforts_Nm)
                if t >= -5.0:
                    calib.append(frame)
            else:
                if ctl.calibration is None:
                    ctl.calibrate(calib, hold_efforts_Nm=sim.grasp_efforts_Nm)
                sim.apply_efforts(ctl.step(frame).efforts_Nm)
        frames.append(frame)
        # The push: towards the object along the finger's flexion (the pad's direction).
        R = d.xmat[body].reshape(3, 3)
        for _ in range(sim.substeps):
            d.xfrc_applied[body, :3] = _push(t, onset, push_N) * (-R[:, 1])
            mujoco.mj_step(m, d)
        t = round(t + period, 9)
        if t >= 0.0:
            times.append(t)
            forces.append(sim.true_tip_forces_N(sim.contacts())[2])  # middle finger
    return np.array(times), np.array(forces)


def run_fig2(push_N: float = 1.0, seed: int = 3) -> Fig2Result:
    t, f_pos = _run("position", push_N, seed)
    _, f_eff = _run("effort", push_N, seed)
    return Fig2Result(t, f_pos, f_eff)


def plot_fig2(result: Fig2Result, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(result.t_s, result.position_N, label="position control")
    ax.plot(result.t_s, result.effort_N, label="effort controller (letgo)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("middle finger |f| (N)")
    ax.set_title("Fig. 2: a push on the middle finger")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
