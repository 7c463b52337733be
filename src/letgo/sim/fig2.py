"""The paper's Fig. 2 experiment: one small perturbation on one finger, under position control
and under letgo's effort controller.

The cube is held in its stored grasp; after settling, a person pushes the object a few
millimetres into the middle finger (a stiff hand, 2000 N/m, moving its target by
``push_mm`` along the finger's pad normal with a smooth 0.1 s ramp, held 0.5 s). The middle
finger's contact force (simulator truth) is recorded. Under position control the servos hold
the joint angles and the finger resists the displacement; under the effort controller (the
full core in the loop, sensing only through the emulated BioTACs) it gives way and keeps its
contact force near the reference.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from letgo.sim.handover import HandoverSim, simulated_controller
from letgo.sim.scenario import parse_scenario

_TRIAL = {
    "object": {"shape": "cube", "mass": 0.05},
    "grasp_force": 1.5,  # the stored grasp's squeeze, which the position servos also hold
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


PUSHER_K_N_PER_M = 2000.0


def _push(t: float, onset: float, push_m: float) -> float:
    """Target displacement of the pusher: smooth 0.1 s ramps, held 0.5 s."""
    if t < onset or t > onset + 0.7:
        return 0.0
    s = min(1.0, (t - onset) / 0.1, (onset + 0.7 - t) / 0.1)
    return push_m * (0.5 - 0.5 * math.cos(math.pi * s))


def _run(actuation: str, push_mm: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    trial = parse_scenario({"seed": seed, "trials": [_TRIAL]}).trials[0]
    sim = HandoverSim(trial, seed, actuation=actuation)
    m, d = sim.model, sim.data
    obj = sim._obj_body
    mass = sim.obj.mass_kg
    damping = min(2 * 0.7 * math.sqrt(PUSHER_K_N_PER_M * mass), 0.4 * mass / sim.dt)
    ctl = None
    period = sim.config.frame_period_s
    t = -6.0
    frames, calib, calib_efforts = [], [], []
    if actuation == "effort":
        ctl = simulated_controller()
        ctl.tare([sim.frame(-7.0 + k * period, None) for k in range(60)])
    times, forces = [], []
    onset = 0.5
    anchor = None
    into_finger = np.zeros(3)
    while t < 2.0 - 1e-9:
        contacts = sim.contacts()
        frame = sim.frame(t, contacts)
        if actuation == "effort":
            assert ctl is not None
            if t < 0.0:  # the robot's grasp, as a trial's (HandoverSim.hold_grasp)
                efforts = sim.grasp_efforts_now()
                sim.apply_efforts(efforts)
                if t >= -5.0:
                    calib.append(frame)
                    calib_efforts.append(efforts)
            else:
                if ctl.calibration is None:
                    hold = np.mean(calib_efforts, axis=0)  # what it commanded meanwhile
                    ctl.calibrate(calib, hold_efforts_Nm=hold)
                sim.apply_efforts(ctl.step(frame).efforts_Nm)
        frames.append(frame)
        if t >= 0.0 and anchor is None:
            anchor = d.xpos[obj].copy()
            # Into the middle finger: against the direction its pad pushes the object.
            site = sim.index.site_ids[2]
            into_finger = d.site_xmat[site].reshape(3, 3)[:, 2]  # pad normal is -z_E
        for _ in range(sim.substeps):
            if anchor is not None:
                target = anchor + _push(t, onset, push_mm * 1e-3) * into_finger
                force = PUSHER_K_N_PER_M * (target - d.xpos[obj]) - damping * d.cvel[obj][3:]
                d.xfrc_applied[obj, :3] = force if t >= onset else 0.0
            mujoco.mj_step(m, d)
        t = round(t + period, 9)
        if t >= 0.0:
            times.append(t)
            forces.append(sim.true_tip_forces_N(sim.contacts())[2])  # middle finger
    return np.array(times), np.array(forces)


def run_fig2(push_mm: float = 3.0, seed: int = 3) -> Fig2Result:
    t, f_pos = _run("position", push_mm, seed)
    _, f_eff = _run("effort", push_mm, seed)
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
    ax.set_title("Fig. 2: the object pushed into the middle finger")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
