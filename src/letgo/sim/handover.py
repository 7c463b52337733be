"""One simulated handover with the full letgo core in the loop.

A trial, in simulated time:

1. **Tare** (0.6 s): the hand is open, the BioTACs touch nothing; the emulator's frames give
   the sensors' no-contact levels (:meth:`HandoverController.tare`).
2. **Grasp and calibration** (0.5 s settle + 5 s): the stored grasp keyframe is loaded and held
   by the hand's own pre-handover grasp (the keyframe's tip forces, their squeeze scaled to
   the trial's grasp force and following the fingertips, :meth:`HandoverSim.grasp_efforts_now`)
   while the core records 5 s of steady grasp (:meth:`HandoverController.calibrate`). Time 0
   of the scenario is the end of calibration.
3. **Handover**: every 10 ms the emulator turns the fingertip contacts into a raw BioTAC frame,
   the core steps on it (with the joint angles) and its efforts drive the finger motors until
   the next frame; the receiver acts on the object every physics step.

What the core sees is only what a real hand gives: raw counts, joint angles, timestamps. The
simulator's truth (true contact forces, object pose, what the receiver does) is recorded for
scoring only.

The hand's low level (what a real Shadow hand's joint controllers provide under letgo's
efforts) adds gravity compensation of the fingers, joint damping and a weak posture spring
towards the grasp, as in the simulation notes.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np
from numpy.typing import NDArray

from letgo.core.calibration import CalibrationError
from letgo.core.classifier import GaussianDirectionClassifier
from letgo.core.control import effort_limits_vector, grasp_wrench
from letgo.core.controller import ControllerConfig, HandoverController, StepResult
from letgo.core.faults import Fault, FaultKind
from letgo.core.frames import FINGERS, N_JOINTS, SensorFrame
from letgo.core.grip import STANDARD_GRAVITY_M_PER_S2, FollowingSqueeze, FrictionGrip
from letgo.io.messages import RECEIVER_WRENCH_TOPIC
from letgo.io.sinks import Sink
from letgo.sim.approach import ApproachPath
from letgo.sim.biotac_emulator import (
    BiotacEmulator,
    BiotacEmulatorParams,
    FingertipContact,
    combine_contacts,
    contact_from_mujoco,
    simulated_force_models,
)
from letgo.sim.fault_injection import FaultInjector
from letgo.sim.fingertips import HandIndex, fingertip_kinematics
from letgo.sim.grasps import Grasp, get_grasp
from letgo.sim.hand_errors import HandErrorModel
from letgo.sim.hand_model import TIP_GEOM
from letgo.sim.objects import OBJECT_BODY, OBJECT_GEOM, get_object
from letgo.sim.receiver import Receiver
from letgo.sim.scenario import Trial
from letgo.sim.scene import build_scene, reset_to_grasp

SHAPE_TO_OBJECT = {
    "cube": "cube",
    "cylinder": "cylinder",
    "octagonal_prism": "octagon",
    "triangular_prism": "triangle",
    "sphere": "sphere",
}
"""Scenario shape names to :data:`letgo.sim.objects.OBJECTS` keys."""


@dataclass(frozen=True)
class SimConfig:
    """Timing and the hand's low level.

    Attributes:
        frame_period_s: BioTAC frame period (100 Hz).
        tare_s, settle_s, calibration_s: phase lengths (s).
        tail_s: simulated time after the last perturbation ends.
        after_release_s: simulated time after a release (to see a drop or the taking).
        posture_kp_Nm_per_rad, damping_Nms_per_rad: the low level's posture spring and damping.
        drop_height_m: the object counts as dropped once this far below its grasp height.
        grip: how the robot's grasp squeezes when a trial gives no ``grasp_force``: the
            squeeze per finger that carries the object's weight by friction with a margin
            (:class:`letgo.core.grip.FrictionGrip`). The simulated robot knows the mass of
            what it picked up, as it does for its grasp efforts' weight share.
        sensor_timeout_s: during a ``dropout`` fault (no frames), the driver's watchdog
            latches ``SENSOR_LOST`` after this long without a frame and commands the fault
            hold, as the ROS node does (its ``~sensor_timeout_s``, 0.1 s); until then the
            hand's last efforts stay applied.
    """

    frame_period_s: float = 0.01
    tare_s: float = 0.6
    settle_s: float = 0.5
    calibration_s: float = 5.0
    tail_s: float = 1.0
    after_release_s: float = 0.6
    posture_kp_Nm_per_rad: float = 0.3
    damping_Nms_per_rad: float = 0.01
    drop_height_m: float = 0.05
    grip: FrictionGrip = field(default_factory=FrictionGrip)
    sensor_timeout_s: float = 0.1


@dataclass
class TrialResult:
    """Outcome and time series of one trial (times in s from the end of calibration)."""

    trial: int
    name: str | None
    label: str | None
    object: str
    released: bool
    release_time: float | None
    dropped: bool
    taken: bool
    false_release: bool
    peak_contact_force_N: float
    peak_joint_effort_Nm: float
    fault: str | None
    release_force_N: float | None = None
    """The receiver's force on the object (N) in the physics step before the release."""
    held_at_calibration: bool = True
    """False: the grasp lost the object before the handover began (an outcome, no error)."""
    peak_load_N: float = math.nan
    """The largest load the grasp carried before a release (N): the magnitude of the
    receiver's force plus the weight, as the simulator applies them."""
    hold_limit_N: float = math.nan
    """What the grasp could hold with every contact at the effort limits
    (:meth:`HandoverSim.effort_hold_limit_N`, N); ``peak_load_N / hold_limit_N < 1`` is a
    load the hand could have held."""
    error: str | None = None
    """The traceback of a trial that failed (``letgo.sim.campaign``); nothing else is set."""
    series: dict[str, Any] = field(default_factory=dict)
    faults: list[dict[str, Any]] = field(default_factory=list)
    """The faults the controller raised: ``{"kind": FaultKind name, lower case, "t_s": trial
    time of the frame that raised it}`` (one: a fault latches)."""
    steps: list[StepResult] = field(default_factory=list, repr=False)

    def to_json(self, with_series: bool = True) -> dict[str, Any]:
        d = {k: v for k, v in dataclasses.asdict(self).items() if k not in ("series", "steps")}
        if with_series:
            d["series"] = self.series
        return d


def decision_fields(r: StepResult) -> dict[str, Any]:
    """A step's per-frame decision quantities, as a :class:`TrialResult`'s series keeps them
    (what :func:`letgo.sim.protocol.decision_sequence` reads)."""
    return {
        "t": r.timestamp_s,
        "event": r.event,
        "posterior": None if r.posterior is None else r.posterior.tolist(),
        "direction": r.direction,
        "pull_N": r.pull_N,
        "classified": r.classified,
        "pull_cos": r.pull_cos,
        "in_contact": r.in_contact,
        "struck": r.struck,
        "release_input": r.release_input,
        "release_event": r.release_event,
        "new_episode": r.new_episode,
    }


def object_spec_for(trial: Trial):
    """The trial's object: the stored grasp's geometry with the trial's mass and friction.

    A ``size`` other than the stored grasp's (beyond 2 %) is refused: the grasp keyframe was
    computed for that geometry and a different one would start in a wrong contact state.
    """
    base = get_object(SHAPE_TO_OBJECT[trial.object.shape])
    if trial.object.size is not None:
        size = tuple(trial.object.size)
        if len(size) != len(base.size_m) or not np.allclose(size, base.size_m, rtol=0.02):
            raise ValueError(
                f"object.size {list(size)} differs from the stored {trial.object.shape} grasp's "
                f"{list(base.size_m)}; only mass and friction may change without a new grasp"
            )
    changes: dict[str, float] = {"mass_kg": trial.object.mass}
    if trial.object.friction is not None:
        changes["friction"] = trial.object.friction
    return base.with_(**changes)


def grasp_force_N(trial: Trial, config: SimConfig | None = None) -> float:
    """The trial's squeeze per finger (N): its ``grasp_force``, else what the configured grip
    needs for the object's weight (:class:`letgo.core.grip.FrictionGrip`)."""
    if trial.grasp_force:
        return trial.grasp_force
    weight_N = object_spec_for(trial).mass_kg * STANDARD_GRAVITY_M_PER_S2
    return (config or SimConfig()).grip.squeeze_N(weight_N)


def grasp_friction_limit_N(trial: Trial, config: SimConfig | None = None) -> float:
    """The largest load the trial's pinch holds by friction alone, ``mu sum_j |s_j| = 3 mu s``
    (N), with ``mu`` the object's sliding friction and ``s`` the squeeze per finger.

    An estimate: the squeeze forces point at the grasp centre, not exactly along the contact
    normals, and the weight share is left out. A force beyond it must be carried by the
    fingers' joints, or the object slides; what it says of a bump is in docs/results."""
    return 3.0 * object_spec_for(trial).friction * grasp_force_N(trial, config)


class HandoverSim:
    """The simulated hand, object, sensors and receiver of one trial."""

    def __init__(
        self,
        trial: Trial,
        seed: int,
        config: SimConfig | None = None,
        actuation: str = "effort",
        grasp: Grasp | None = None,
    ) -> None:
        """``grasp``: a grasp other than the stored one (the offline tools check candidates
        with the trial's own hold); default: the object's stored grasp."""
        self.trial = trial
        self.config = config or SimConfig()
        self.obj = object_spec_for(trial)
        self.grasp = get_grasp(self.obj.name) if grasp is None else grasp
        self.model = build_scene(self.obj, actuation=actuation, grasp=self.grasp)  # type: ignore[arg-type]
        self.data = mujoco.MjData(self.model)
        self.index = HandIndex(self.model)
        m = self.model
        self.dt = float(m.opt.timestep)
        self.substeps = round(self.config.frame_period_s / self.dt)
        self._tip_geoms = [
            mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, TIP_GEOM[f]) for f in FINGERS
        ]
        self._obj_geom = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, OBJECT_GEOM)
        self._obj_body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, OBJECT_BODY)
        self._motor = np.array(
            [m.actuator_biastype[a] == mujoco.mjtBias.mjBIAS_NONE for a in range(m.nu)]
        )
        rng = np.random.default_rng(seed)
        noise = trial.sensor_noise
        base = BiotacEmulatorParams()
        params = dataclasses.replace(
            base,
            electrode_noise_std_counts=base.electrode_noise_std_counts * noise,
            pdc_noise_std_counts=base.pdc_noise_std_counts * noise,
        )
        self.emulator = BiotacEmulator(3, params, seed=int(rng.integers(2**31)))
        self.receiver = Receiver(
            list(trial.perturbations),
            np.random.default_rng(rng.integers(2**31)),
            self.obj.mass_kg,
            float(m.body_inertia[self._obj_body].min()),
            self.dt,
        )
        # Drawn last: with hand_errors off the trial's other draws are those of before.
        self.errors = (
            None
            if trial.hand_errors is False
            else HandErrorModel(trial.hand_errors, 3, int(rng.integers(2**31)))
        )
        self.approach = (
            None if trial.approach is None else ApproachPath(trial.approach, m.opt.gravity)
        )
        self._force_buf = np.zeros(6)
        reset_to_grasp(self.model, self.data)
        self.q_ref = self.data.qpos[self.index.qpos_adr].copy()
        # The keyframe's torques held the object offline and include the fingers' gravity
        # compensation; the low level adds that itself, so keep the rest, scaled to the
        # trial's grasp force.
        scale = grasp_force_N(trial, self.config) / self.grasp.hold.squeeze_N
        bias = np.zeros(N_JOINTS)
        bias[self.index.finger_mask] = self.data.qfrc_bias[self.index.finger_dof_all]
        tau = np.zeros(N_JOINTS)
        tau[self._motor] = self.data.ctrl[self._motor]
        # Split off the share of the object's weight the fingers carry, so that only the
        # squeeze scales and the weight is that of this trial's object (a 2x squeeze on the
        # weight share too lifted round objects out of the pinch).
        fk = fingertip_kinematics(m, self.data, self.index)
        R_B = self.data.xmat[self.index.base_id].reshape(3, 3)
        share = np.asarray(self.grasp.hold.weight_share)
        g = np.asarray(m.opt.gravity)

        def weight_efforts(mass_kg: float) -> NDArray[np.float64]:
            out = np.zeros(N_JOINTS)
            for f, joints in enumerate(self.index.finger_joint_idx):
                out[joints] = (R_B.T @ (-share[f] * mass_kg * g)) @ fk.jacobians[f]
            return out

        squeeze = tau - bias - weight_efforts(self.grasp.object_mass_kg)
        self.grasp_efforts_Nm = scale * squeeze + weight_efforts(self.obj.mass_kg)
        # The robot's grasp holds these efforts' tip forces (Eq. 1 at the keyframe) with the
        # squeeze following its fingertips, as letgo's effort law does
        # (letgo.core.grip.FollowingSqueeze): fixed efforts let heavy objects turn out.
        forces, self._grasp_residual_Nm = grasp_wrench(
            fk.jacobians, self.index.finger_joint_idx, self.grasp_efforts_Nm
        )
        self._grasp_squeeze = FollowingSqueeze.from_reference(forces, fk.base_p_tip_m)
        self.z0 = float(self.data.xpos[self._obj_body][2])

    # -- sensing -----------------------------------------------------------------------------
    def contacts(self) -> list[FingertipContact]:
        """The fingertip contact states (simulator truth, for the emulator only)."""
        m, d = self.model, self.data
        per_finger: list[list[FingertipContact]] = [[], [], []]
        for k in range(d.ncon):
            c = d.contact[k]
            g1, g2 = c.geom1, c.geom2
            for f, tip in enumerate(self._tip_geoms):
                if (g1 == tip and g2 == self._obj_geom) or (g2 == tip and g1 == self._obj_geom):
                    mujoco.mj_contactForce(m, d, k, self._force_buf)
                    site = self.index.site_ids[f]
                    per_finger[f].append(
                        contact_from_mujoco(
                            c.pos,
                            c.frame,
                            self._force_buf,
                            g1 == tip,
                            d.site_xmat[site].reshape(3, 3),
                            d.site_xpos[site],
                        )
                    )
        return [combine_contacts(cs) for cs in per_finger]

    def true_tip_forces_N(self, contacts: list[FingertipContact]) -> NDArray[np.float64]:
        """Magnitude of each fingertip's contact force (simulator truth, for scoring)."""
        return np.array(
            [
                math.hypot(c.normal_force_n, float(np.linalg.norm(c.tangential_force_n)))
                for c in contacts
            ]
        )

    def frame(self, t_s: float, contacts: list[FingertipContact] | None) -> SensorFrame:
        """A raw frame as a real hand would deliver it."""
        cs: list[FingertipContact | None] = (
            [None, None, None] if contacts is None else list(contacts)
        )
        el, pdc = self.emulator.emulate(cs, t_s)
        q = self.data.qpos[self.index.qpos_adr]
        if self.errors is not None:  # what a real hand's sensors make of the truth
            el, pdc = self.errors.counts(el, pdc)
            q, t_s = self.errors.joints(q), self.errors.stamp(t_s)
        return SensorFrame.from_arrays(t_s, pdc, el, q, t_s)  # joints measured with the frame

    # -- acting ------------------------------------------------------------------------------
    def apply_efforts(self, efforts_Nm: NDArray[np.float64]) -> None:
        """The hand's low level: letgo's efforts plus gravity compensation, damping and a weak
        posture spring, into the finger motors (MuJoCo clips to the actuator limits)."""
        d, idx, cfg = self.data, self.index, self.config
        tau = np.array(efforts_Nm, dtype=np.float64)
        dofs, fingers = idx.finger_dof_all, idx.finger_mask
        tau[fingers] += (
            d.qfrc_bias[dofs]
            - cfg.damping_Nms_per_rad * d.qvel[dofs]
            + cfg.posture_kp_Nm_per_rad * (self.q_ref[fingers] - d.qpos[idx.finger_qpos_all])
        )
        d.ctrl[self._motor] = tau[self._motor]

    def physics(self, t_trial_s: float, released: bool, n: int) -> None:
        """``n`` physics steps with the receiver acting on the object."""
        m, d, b, receiver = self.model, self.data, self._obj_body, self.receiver
        for i in range(n):
            t = t_trial_s + i * self.dt
            if self.approach is not None:  # the robot carries the object: apparent gravity
                m.opt.gravity[:] = self.approach.gravity(t)
            if receiver.acting(t, released):
                vel = d.cvel[b][3:]  # linear velocity (com-based)
                omega = d.cvel[b][:3]
                f, tau = receiver.wrench(t, d.xpos[b], d.xquat[b], vel, omega, released)
                d.xfrc_applied[b, :3] = f
                d.xfrc_applied[b, 3:] = tau
            else:  # nobody touches the object (most steps): the wrench would be zero
                d.xfrc_applied[b] = 0.0
            mujoco.mj_step(m, d)

    def grasp_efforts_now(self) -> NDArray[np.float64]:
        """``(15,)`` the robot's grasp efforts at the hand's present configuration (N m):
        ``J_j(q)^T F^ref_j(q)`` plus the keyframe's joint-space rest, with the keyframe's tip
        forces and their squeeze following the fingertips
        (:class:`letgo.core.grip.FollowingSqueeze`). The robot reads its own joints
        (simulator truth: its encoders' bias is a letgo-side error, ``hand_errors``)."""
        fk = fingertip_kinematics(self.model, self.data, self.index)
        ref = self._grasp_squeeze.reference(fk.base_p_tip_m)
        out = self._grasp_residual_Nm.copy()
        for f, joints in enumerate(self.index.finger_joint_idx):
            out[joints] += ref[f] @ fk.jacobians[f]
        return out

    def hold_grasp(self) -> Iterator[float]:
        """The grasp phase after the tare (settling, then calibration): each frame period,
        apply the robot's grasp efforts (:meth:`grasp_efforts_now`), step the physics and
        yield the frame time (s from the end of calibration, negative). It stops before
        ``t = 0``, the handover's first frame. Afterwards :attr:`grasp_efforts_Nm` is the
        mean of the efforts commanded during the calibration (Eq. 1's input)."""
        cfg = self.config
        period = cfg.frame_period_s
        t_cal_end = cfg.tare_s + cfg.settle_s + cfg.calibration_s
        t = cfg.tare_s - t_cal_end
        during_calibration: list[NDArray[np.float64]] = []
        for k in range(round((cfg.settle_s + cfg.calibration_s) / period)):
            efforts = self.grasp_efforts_now()
            if t >= -cfg.calibration_s - 1e-9:
                during_calibration.append(efforts)
            self.apply_efforts(efforts)
            self.physics(t, False, self.substeps)
            t = round(cfg.tare_s + (k + 1) * period - t_cal_end, 9)
            if t >= -1e-9:
                break
            yield t
        if during_calibration:
            self.grasp_efforts_Nm = np.mean(during_calibration, axis=0)

    def object_height_drop_m(self) -> float:
        return self.z0 - float(self.data.xpos[self._obj_body][2])

    def effort_hold_limit_N(self, effort_limits_Nm: NDArray[np.float64]) -> float:
        """The largest load the pinch could hold by friction with every contact squeezed to
        the effort limits (N; simulator truth, for scoring).

        Each fingertip's largest normal force is the ``s_j`` at which one of its joints
        reaches its limit, ``s_j = min_i tau_max_i / |(J_j^T n_j)_i|`` (``n_j`` its contact
        normal, ``J_j`` its Jacobian, base frame). The thumb opposes the two fingers, so the
        squeeze both sides can reach is ``N = min(s_TH, s_FF + s_MF)``, and friction holds
        up to ``mu 2 N``. An estimate, like :func:`grasp_friction_limit_N`: the normals are
        taken as opposed and the weight share is left out. 0 when a fingertip touches
        nothing."""
        contacts = self.contacts()
        if any(c.normal_force_n <= 0.0 for c in contacts):
            return 0.0
        fk = fingertip_kinematics(self.model, self.data, self.index)
        s = []
        for f, (c, jac) in enumerate(zip(contacts, fk.jacobians, strict=True)):
            n_B = fk.base_R_tip[f] @ c.normal
            per_joint = np.abs(jac.T @ n_B)
            limits = effort_limits_Nm[self.index.finger_joint_idx[f]]
            with np.errstate(divide="ignore"):
                s.append(float(np.min(np.where(per_joint > 0, limits / per_joint, np.inf))))
        return 2.0 * self.obj.friction * min(s[0], s[1] + s[2])

    def load_N(self) -> float:
        """The load on the grasp now (N): the receiver's force plus the object's weight
        (under the apparent gravity of an approach), as the simulator applies them."""
        weight = self.obj.mass_kg * self.model.opt.gravity
        return float(np.linalg.norm(self.data.xfrc_applied[self._obj_body][:3] + weight))


def armed_from_s(trial: Trial) -> float:
    """When the trial's handover is armed: at the stop of its approach, else from the start."""
    return -math.inf if trial.approach is None else trial.approach.duration


class Arming:
    """The handover armed only once the arm has stopped, as the ROS node arms a goal: until
    then the controller holds with ``t_th = inf`` (it never releases); at the first frame from
    :func:`armed_from_s` on it takes the handover's configuration and restarts
    (``HandoverController.arm``: fresh windows and filter, uniform priors, release clock, and
    the load features' rest measured again where the arm stopped)."""

    def __init__(self, trial: Trial, config: ControllerConfig | None) -> None:
        self.config = config or ControllerConfig()
        self.at_s = armed_from_s(trial)

    def initial(self) -> ControllerConfig:
        if math.isinf(self.at_s):
            return self.config
        return dataclasses.replace(self.config, t_th_s=math.inf)

    def before_step(self, ctl: HandoverController, t_s: float) -> None:
        if ctl.config is not self.config and t_s >= self.at_s - 1e-9:
            ctl.config = self.config
            ctl.arm()


def simulated_controller(
    model: GaussianDirectionClassifier | None = None, config: ControllerConfig | None = None
) -> HandoverController:
    """A controller on the simulated hand: ``config`` run on the emulated BioTACs' own force
    models (:func:`letgo.sim.biotac_emulator.simulated_force_models`), as a real hand runs on
    its own calibration, unless ``config.force_model_path`` names another file. Every
    simulated loop (trials, training replays, Fig. 2) builds its controller here."""
    config = config or ControllerConfig()
    own = config.force_estimator == "learnt" and config.force_model_path is None
    return HandoverController(
        model=model, config=config, force_models=simulated_force_models() if own else None
    )


def run_trial(
    trial: Trial,
    index: int,
    seed: int,
    model: GaussianDirectionClassifier | None,
    controller_config: ControllerConfig | None = None,
    sim_config: SimConfig | None = None,
    on_frame: Callable[[StepResult], None] | None = None,
    frame_hook: Callable[[HandoverSim, float], None] | None = None,
    recorder: Sink | None = None,
    step_latencies_ns: list[int] | None = None,
) -> TrialResult:
    """Simulate one handover with the core in the loop (see the module docstring).

    With ``recorder`` every raw frame (tare, calibration, handover), the receiver's
    ground-truth wrench and every core decision are recorded, with the trial, its seed, the
    phase times and the grasp's hold efforts as metadata, so the recording can be replayed
    through the core exactly as it ran. ``recorder`` is any :class:`letgo.io.sinks.Sink`: a
    :class:`~letgo.io.recording.RecordingWriter`, a live view, or a :class:`~letgo.io.sinks.Tee` of
    both. ``step_latencies_ns``, if given, receives the wall time of each handover
    ``HandoverController.step`` (``letgo bench --sim``)."""
    sim = HandoverSim(trial, seed, sim_config)
    cfg = sim.config
    arming = Arming(trial, controller_config)
    ctl = simulated_controller(model, arming.initial())
    period = cfg.frame_period_s
    # 1. Tare: nothing touches the fingertips.
    t_cal_end = cfg.tare_s + cfg.settle_s + cfg.calibration_s
    n_tare = round(cfg.tare_s / period)
    # With a driver's late stamps (hand_errors.frame_jitter_s) one frame more, so that the
    # calibration still covers calibration_s of them; an exact hand calibrates as before.
    late = trial.hand_errors is not False and trial.hand_errors.frame_jitter_s > 0.0
    calibration_start = -cfg.calibration_s - (period if late else 0.0) - 1e-9
    tare = [sim.frame(k * period - t_cal_end, None) for k in range(n_tare)]
    ctl.tare(tare)
    if recorder is not None:
        recorder.update_metadata(
            {
                "trial": trial.model_dump(exclude_none=True),
                "trial_index": index,
                "seed": seed,
                "label": trial.label,
                "tare_end_s": cfg.tare_s - t_cal_end,
                "calibration_start_s": calibration_start,
                "hold_efforts_Nm": sim.grasp_efforts_Nm.tolist(),
                "sim_config": dataclasses.asdict(cfg),
                # the hand's sensor calibration, for replaying the learnt forces without the
                # simulator (letgo.analysis.replay)
                "force_models": (ctl.force_models or simulated_force_models()).to_json(),
            }
        )
        for f in tare:
            recorder.write_frame(f)
    # 2. Grasp (the robot's grasp efforts, HandoverSim.hold_grasp) and 5 s of calibration frames.
    calib: list[SensorFrame] = []
    for t in sim.hold_grasp():
        frame = sim.frame(t, sim.contacts())
        if recorder is not None:
            recorder.write_frame(frame)
        if t >= calibration_start:
            calib.append(frame)
    fell = sim.object_height_drop_m() >= cfg.drop_height_m
    if recorder is not None:  # what the robot commanded while the controller calibrated
        recorder.update_metadata({"hold_efforts_Nm": sim.grasp_efforts_Nm.tolist()})
    try:
        if fell:
            raise CalibrationError("the object fell out of the grasp before calibration ended")
        ctl.calibrate(calib, hold_efforts_Nm=sim.grasp_efforts_Nm)
    except CalibrationError as exc:  # the grasp could not hold this object: an outcome
        if recorder is not None:
            recorder.update_metadata({"held_at_calibration": False, "calibration": str(exc)})
        return TrialResult(
            trial=index, name=trial.name, label=trial.label, object=trial.object.shape,
            # dropped: the object fell; otherwise the calibration refused a grasp that still
            # held it (a fingertip's force read too weak or unsteady, Eq. 5's contact check).
            released=False, release_time=None, dropped=fell, taken=False, false_release=False,
            peak_contact_force_N=math.nan, peak_joint_effort_Nm=math.nan, fault=str(exc),
            held_at_calibration=False,
        )  # fmt: skip
    # 3. Handover.
    t_end = max(p.end for p in trial.perturbations) + cfg.tail_s
    series: dict[str, list[Any]] = {
        k: [] for k in ("t", "force_E_N", "true_force_N", "load_change", "event", "posterior",
                        "direction", "pull_N", "object_pos_m", "efforts_Nm", "classified",
                        "pull_cos", "in_contact", "struck", "release_input", "release_event",
                        "new_episode")
    }  # fmt: skip
    steps: list[StepResult] = []
    release_t: float | None = None
    release_force: float | None = None
    peak_force = 0.0
    peak_effort = 0.0
    t = 0.0
    max_drop = 0.0
    injector = FaultInjector(trial.faults) if trial.faults else None
    last_efforts, released_now, raised = sim.grasp_efforts_Nm, False, []
    last_frame_t = 0.0
    hold_limit = sim.effort_hold_limit_N(effort_limits_vector(ctl.config.effort_limits_Nm))
    peak_load = sim.load_N()
    while t < t_end - 1e-9:
        contacts = sim.contacts()
        frame = sim.frame(t, contacts)
        if injector is not None and (frame := injector.apply(t, frame)) is None:
            # A dropout: no frame reaches the core; the hand's last efforts stay applied
            # until the driver's watchdog latches the fault and commands the fault hold.
            if t - last_frame_t >= cfg.sensor_timeout_s - 1e-9:
                lost = ctl.latch_fault(
                    Fault(FaultKind.SENSOR_LOST, f"no frames for {t - last_frame_t:.3f} s", t)
                )
                if not raised:
                    raised.append({"kind": lost.fault.kind.name.lower(), "t_s": t})
                last_efforts, released_now = lost.efforts_Nm, lost.released
            sim.apply_efforts(last_efforts)
            sim.physics(t, released_now, sim.substeps)
            t = round(t + period, 9)
            max_drop = max(max_drop, sim.object_height_drop_m())
            continue
        last_frame_t = t
        arming.before_step(ctl, t)
        t0_ns = time.perf_counter_ns()
        r = ctl.step(frame)
        if step_latencies_ns is not None:
            step_latencies_ns.append(time.perf_counter_ns() - t0_ns)
        if r.fault is not None and not raised:
            raised.append({"kind": r.fault.kind.name.lower(), "t_s": t})
        last_efforts, released_now = r.efforts_Nm, r.released
        if recorder is not None:
            recorder.write_frame(frame)
            recorder.write_step(r, ctl.model.classes if ctl.model is not None else ())
            applied = sim.data.xfrc_applied[sim._obj_body]
            recorder.write_wrench(RECEIVER_WRENCH_TOPIC, t, applied[:3], applied[3:], "world")
        steps.append(r)
        if on_frame is not None:
            on_frame(r)
        if frame_hook is not None:
            frame_hook(sim, t)
        if r.released and release_t is None:
            release_t = r.release_time_s
            release_force = float(np.linalg.norm(sim.data.xfrc_applied[sim._obj_body][:3]))
            sim.receiver.on_release(t, sim.data.xpos[sim._obj_body].copy())
            t_end = min(t_end, t + cfg.after_release_s)
        true_f = sim.true_tip_forces_N(contacts)
        peak_force = max(peak_force, float(true_f.max()))
        if not r.released:
            peak_effort = max(peak_effort, float(np.abs(r.efforts_Nm).max()))
        row = {
            **decision_fields(r),
            "force_E_N": r.tip_force_E_N.tolist(),
            "true_force_N": true_f.tolist(),
            "load_change": None if math.isnan(r.load_change) else r.load_change,
            "object_pos_m": sim.data.xpos[sim._obj_body].tolist(),
            "efforts_Nm": r.efforts_Nm.tolist(),
        }
        for key, value in row.items():
            series[key].append(value)
        sim.apply_efforts(r.efforts_Nm)
        sim.physics(t, r.released, sim.substeps)
        t = round(t + period, 9)
        max_drop = max(max_drop, sim.object_height_drop_m())
        if not r.released:
            peak_load = max(peak_load, sim.load_N())
    released = release_t is not None
    taken = sim.receiver.taken
    if recorder is not None:
        recorder.update_metadata(
            {"released": released, "release_time_s": release_t, "taken": taken}
        )
    dropped = (not taken) and max_drop >= cfg.drop_height_m
    return TrialResult(
        trial=index,
        name=trial.name,
        label=trial.label,
        object=trial.object.shape,
        released=released,
        release_time=release_t,
        dropped=dropped,
        taken=taken,
        false_release=released and not taken,
        peak_contact_force_N=peak_force,
        peak_joint_effort_Nm=peak_effort,
        fault=None if ctl.fault is None else ctl.fault.message,
        release_force_N=release_force,
        peak_load_N=peak_load,
        hold_limit_N=hold_limit,
        series=series,
        faults=raised,
        steps=steps,
    )
