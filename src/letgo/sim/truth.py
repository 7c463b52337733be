"""The simulator's truth beside the raw frames a trial gave the core: for fitting and scoring
what the core estimates (the fingertip forces, the pull), never for the core itself."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from letgo.core.classifier import GaussianDirectionClassifier
from letgo.core.controller import ControllerConfig
from letgo.core.frames import SensorFrame
from letgo.io.recording import phases
from letgo.sim.fingertips import fingertip_kinematics
from letgo.sim.handover import HandoverSim, TrialResult, run_trial
from letgo.sim.scenario import Trial


class _Frames:
    """A :class:`letgo.io.sinks.Sink` that keeps the raw frames and the metadata."""

    def __init__(self) -> None:
        self.frames: list[SensorFrame] = []
        self.meta: dict[str, Any] = {}

    def write_frame(self, frame: SensorFrame) -> None:
        self.frames.append(frame)

    def update_metadata(self, meta: dict[str, Any]) -> None:
        self.meta.update(meta)

    def write_step(self, *args: Any) -> None:
        pass

    def write_wrench(self, *args: Any) -> None:
        pass

    def write_decision(self, *args: Any, **kwargs: Any) -> None:
        pass


@dataclass
class TrialTruth:
    """One trial's raw frames and, per handover frame, the simulator's truth.

    Attributes:
        result: the trial's outcome, as ``letgo simulate`` reports it.
        tare, calibration, handover: the raw frames of each phase.
        hold_efforts_Nm: the grasp's efforts (what the robot commanded; Eq. 1's input).
        force_E_N: ``(n, 3, 3)`` the force each fingertip exerts on the object, in its
            fingertip frame, per handover frame (N).
        force_B_N: ``(n, 3, 3)`` the same in the base frame.
        base_R_tip, base_p_tip_m: ``(n, 3, 3, 3)``, ``(n, 3, 3)`` the true fingertip frames.
        receiver_B_N: ``(n, 3)`` the receiver's force on the object, base frame (N).
    """

    result: TrialResult
    tare: list[SensorFrame] = field(default_factory=list)
    calibration: list[SensorFrame] = field(default_factory=list)
    handover: list[SensorFrame] = field(default_factory=list)
    hold_efforts_Nm: NDArray[np.float64] | None = None
    force_E_N: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 3, 3)))
    force_B_N: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 3, 3)))
    base_R_tip: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 3, 3, 3)))
    base_p_tip_m: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 3, 3)))
    receiver_B_N: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 3)))


def run_with_truth(
    trial: Trial,
    index: int,
    seed: int,
    model: GaussianDirectionClassifier | None = None,
    config: ControllerConfig | None = None,
) -> TrialTruth:
    """Run a trial as ``letgo simulate`` does, keeping its frames and the truth beside them."""
    rec, rows = _Frames(), []

    def hook(sim: HandoverSim, t_s: float) -> None:
        contacts = sim.contacts()  # the state the frame of this step was made from
        fk = fingertip_kinematics(sim.model, sim.data, sim.index)
        world_R_B = sim.data.xmat[sim.index.base_id].reshape(3, 3)
        # What each finger exerts on the object, E: F_n n - F_t (F_t acts on the skin).
        f_E = np.array([c.normal_force_n * c.normal - c.tangential_force_n for c in contacts])
        rows.append((f_E, fk.base_R_tip.copy(), fk.base_p_tip_m.copy(),
                     world_R_B.T @ sim.data.xfrc_applied[sim._obj_body][:3]))  # fmt: skip

    result = run_trial(trial, index, seed, model, config, frame_hook=hook, recorder=rec)
    out = TrialTruth(result)
    if not result.held_at_calibration or not rows:
        return out
    m = rec.meta
    out.tare, out.calibration, out.handover = phases(
        rec.frames, m["tare_end_s"], m["calibration_start_s"]
    )
    assert len(out.handover) == len(rows)  # one truth row per handover frame
    out.hold_efforts_Nm = np.asarray(m["hold_efforts_Nm"], dtype=np.float64)
    out.force_E_N = np.array([r[0] for r in rows])
    out.base_R_tip = np.array([r[1] for r in rows])
    out.base_p_tip_m = np.array([r[2] for r in rows])
    out.force_B_N = np.einsum("tfij,tfj->tfi", out.base_R_tip, out.force_E_N)
    out.receiver_B_N = np.array([r[3] for r in rows])
    return out
