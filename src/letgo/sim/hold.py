"""A simple grasp-holding controller, simulator side, for building and checking keyframes.

Per finger ``j`` (TH, FF, MF), with ``J_j`` the positional Jacobian of its BioTAC frame over
its own joints, ``p_j`` the frame origins and ``c = mean_j p_j`` the grasp centre:

    ``f_ref_j = s (c - p_j) / mean_k |c - p_k|  +  w_j m g u``
    ``tau_j  = J_j^T (f_ref_j + K (f_ref_j - F_j)) + b_j(q, q_dot) - D q_dot_j
              + K_q (q_ref_j - q_j)``

* the squeeze terms sum to zero (``sum_j (c - p_j) = 0``), so they only pinch the object; their
  mean magnitude is ``s`` (:attr:`HoldParams.squeeze_N`);
* ``w_j m g u`` carries share ``w_j`` of the object's weight upwards (``u`` = world up);
* ``F_j`` is the measured force of BioTAC ``j`` on the object (simulator truth, MuJoCo's
  contact sensor), fed back with ``K <= 1`` (larger gains ejected objects in earlier trials,
  ``simulation-notes.md``);
* ``b_j`` is MuJoCo's bias force (gravity and velocity terms) on the finger's joints;
* ``D`` is extra joint damping and ``K_q`` a weak posture spring towards ``q_ref``.

Forces and Jacobians are taken in world axes (``J^T f`` is frame-independent); the base-frame
values the core uses come from :func:`letgo.sim.fingertips.fingertip_kinematics`. The torques
go to the effort actuators, which clip them to the limits of :mod:`letgo.sim.actuation`. The
project's own controller replaces this one in the loop; this one only has to prove that a
keyframe holds.

Timing: called after ``mj_step``, it uses the kinematics and contact forces MuJoCo computed
during that step (one step, 2 ms, old), as a real controller reads its sensors.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray

from letgo.core.frames import FINGERS
from letgo.sim.fingertips import HandIndex
from letgo.sim.objects import contact_sensor_name


@dataclass(frozen=True, slots=True)
class HoldParams:
    """Gains of :class:`HoldController` (see the module docstring for the law)."""

    squeeze_N: float = 1.5
    weight_share: tuple[float, float, float] = (1 / 3, 1 / 3, 1 / 3)
    feedback_gain: float = 0.5
    damping_Nms_per_rad: float = 0.01
    posture_kp_Nm_per_rad: float = 0.3

    def to_dict(self) -> dict[str, float | list[float]]:
        d: dict[str, float | list[float]] = asdict(self)
        d["weight_share"] = list(self.weight_share)
        return d

    @classmethod
    def from_dict(cls, d: dict[str, float | list[float]]) -> HoldParams:
        share = d.get("weight_share", [1 / 3, 1 / 3, 1 / 3])
        assert isinstance(share, list)
        scalars = {k: float(v) for k, v in d.items() if k != "weight_share"}  # type: ignore[arg-type]
        return cls(weight_share=(float(share[0]), float(share[1]), float(share[2])), **scalars)


class ContactReader:
    """Forces of the three BioTACs on the object (world axes) from the contact sensors that
    :func:`letgo.sim.objects.add_object` adds (MuJoCo's net contact force, computed in C)."""

    def __init__(self, model: mujoco.MjModel) -> None:
        adr = []
        for finger in FINGERS:
            name = contact_sensor_name(finger)
            sensor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, name)
            if sensor < 0:
                raise ValueError("model has no BioTAC-object contact sensors (no object?)")
            adr.append(model.sensor_adr[sensor] + np.arange(4))
        self._adr = np.concatenate(adr)

    def tip_forces(self, data: mujoco.MjData) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
        """``(forces (3, 3), n_contacts (3,))``: per finger, the net force its BioTAC applies
        to the object (world axes, N) and its number of contacts with the object."""
        values = data.sensordata[self._adr].reshape(3, 4)
        return values[:, 1:], values[:, 0].astype(np.int64)


def _index(a: NDArray[np.int64]) -> slice | NDArray[np.int64]:
    """A slice when the indices are contiguous (cheaper than fancy indexing each step)."""
    if a.size and np.array_equal(a, np.arange(a[0], a[0] + a.size)):
        return slice(int(a[0]), int(a[0]) + a.size)
    return a


class HoldController:
    """Torques that keep a three-finger pinch (see the module docstring)."""

    def __init__(
        self,
        model: mujoco.MjModel,
        object_mass_kg: float,
        q_ref_rad: NDArray[np.float64],
        params: HoldParams | None = None,
    ) -> None:
        self.params = params if params is not None else HoldParams()
        self.index = idx = HandIndex(model)
        self.contacts = ContactReader(model)
        g = np.asarray(model.opt.gravity, dtype=np.float64)
        # Force the fingers add to carry the weight: -share * m * g, in world axes.
        share = np.asarray(self.params.weight_share, dtype=np.float64)
        self._weight_force = -object_mass_kg * np.outer(share, g)
        self.q_ref_rad = np.asarray(q_ref_rad, dtype=np.float64).copy()
        self._sites = [int(s) for s in idx.site_ids]
        self._site_index = _index(idx.site_ids)
        self._jac = np.zeros((3, 3, model.nv))
        # dof_owner[f, v] = 1 if dof v is one of finger f's joints.
        self._dof_owner = np.zeros((3, model.nv))
        for f, dofs in enumerate(idx.finger_dofs):
            self._dof_owner[f, dofs] = 1.0
        self._fingers = _index(np.flatnonzero(idx.finger_mask))
        self._finger_dofs = _index(idx.finger_dof_all)
        self._finger_qpos = _index(idx.finger_qpos_all)
        self._q_ref_fingers = self.q_ref_rad[self._fingers].copy()
        self._motor = np.array(
            [model.actuator_biastype[a] == mujoco.mjtBias.mjBIAS_NONE for a in range(model.nu)]
        )
        self.last_f_ref_world = np.zeros((3, 3))
        self.last_f_meas_world = np.zeros((3, 3))
        self.last_counts = np.zeros(3, dtype=np.int64)

    def torques(self, model: mujoco.MjModel, data: mujoco.MjData) -> NDArray[np.float64]:
        """Joint torques ``(15,)`` in :data:`letgo.core.frames.JOINT_NAMES` order (wrist entries
        0)."""
        p = self.params
        jac = self._jac
        for f, site in enumerate(self._sites):
            mujoco.mj_jacSite(model, data, jac[f], None, site)
        pos = data.site_xpos[self._site_index]
        to_centre = pos.mean(axis=0) - pos
        mean_dist = float(np.sqrt(np.einsum("ij,ij->i", to_centre, to_centre)).mean())
        f_ref = to_centre * (p.squeeze_N / max(mean_dist, 1e-6)) + self._weight_force
        f_meas, counts = self.contacts.tip_forces(data)
        cmd = (1.0 + p.feedback_gain) * f_ref - p.feedback_gain * f_meas
        # Row f: J_f^T cmd_f over all dofs; keep each finger's own dofs.
        tau_dofs = (np.einsum("fi,fiv->fv", cmd, jac) * self._dof_owner).sum(axis=0)
        d = self._finger_dofs
        tau = np.zeros(len(self.q_ref_rad))
        tau[self._fingers] = (
            tau_dofs[d]
            + data.qfrc_bias[d]
            - p.damping_Nms_per_rad * data.qvel[d]
            + p.posture_kp_Nm_per_rad * (self._q_ref_fingers - data.qpos[self._finger_qpos])
        )
        self.last_f_ref_world, self.last_f_meas_world, self.last_counts = f_ref, f_meas, counts
        return tau

    def apply(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Write the torques into the finger motors' ``ctrl`` (actuator ``i`` drives joint
        ``JOINT_NAMES[i]``); servo actuators (wrist) keep their set-points."""
        tau = self.torques(model, data)
        data.ctrl[self._motor] = tau[self._motor]

    def tips_in_contact(self, min_force_N: float = 0.01) -> int:
        """How many BioTACs pressed on the object (with at least ``min_force_N``) at the last
        call."""
        f = self.last_f_meas_world
        pressing = (self.last_counts > 0) & (np.einsum("ij,ij->i", f, f) > min_force_N**2)
        return int(pressing.sum())
