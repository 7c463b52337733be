"""Kinematic three-finger pinch of an object (offline, used by ``make_grasps.py``).

Unknowns: the 13 finger joints ``q``, where on each BioTAC skin the contact lies (along the
finger ``s_j``, around it ``phi_j``) and where on the object's faces (``offset``). Least squares on

* contact: the thumb's contact point ``P_T`` and normal ``a = n_T`` face the first and middle
  finger's, ``n_F = n_M = -a``, across the object's grasp width ``w``:
  ``(P_F - P_T) . a = (P_M - P_T) . a = w`` and ``P_T + w a = (P_F + P_M) / 2`` (for the sphere:
  ``P_j + (w/2) n_j`` is the same centre for all three and the thumb's normal is opposite the
  fingers' mean normal, ``n_T = -(n_F + n_M) / |n_F + n_M|``); ``|P_F - P_M|`` = the finger
  spacing;
* clearance: every other hand link at least :data:`CLEARANCE_M` from the object
  (``mj_geomDistance``);
* soft preferences: joints a margin inside their limits, near the documented pinch pose, the
  contacts near the pad centre and the face centres.

Fixed: the wrist angles (a candidate's choice).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray
from scipy.optimize import least_squares

from letgo.core.kinematics import PINCH_POSE_RAD, ShadowHandKinematics, joint_vector
from letgo.sim.fingertips import HandIndex, fingertip_kinematics
from letgo.sim.hand_model import FOREARM_POS_M, TIP_GEOM, TIP_RADIUS_M, WORLD_R_BASE
from letgo.sim.objects import OBJECT_GEOM, OBJECT_JOINT, ObjectSpec
from letgo.sim.scene import build_scene_spec

KIN = ShadowHandKinematics()  # joint order and ranges; poses come from MuJoCo
LO, HI = KIN.joint_ranges_rad.T
FINGER_IDX = np.array([j for joints in KIN.finger_joints for j in joints])

CLEARANCE_M = 0.002
"""Least gap between the object and any hand link but the BioTACs."""
LIMIT_MARGIN_RAD = 0.12
N_SEEDS = 4
CONTACT_WEIGHT = 30.0
MAX_PHI_RAD = 1.0
"""How far round the BioTAC from the pad a contact may lie (the side electrodes reach ~75 deg)."""


@dataclass(frozen=True)
class Candidate:
    """The choices a pinch is solved for."""

    wrist_rad: tuple[float, float]
    spacing_m: float
    squeeze_N: float
    pad_offset_m: float = 0.004


@dataclass(frozen=True)
class Pinch:
    q: NDArray[np.float64]
    centre_B: NDArray[np.float64]
    R_B_O: NDArray[np.float64]
    residual: float
    clearance_m: float

    def world_pose(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Object position and quaternion in the world."""
        return np.asarray(FOREARM_POS_M) + WORLD_R_BASE @ self.centre_B, mat_to_quat(
            WORLD_R_BASE @ self.R_B_O
        )


def mat_to_quat(R: NDArray[np.float64]) -> NDArray[np.float64]:
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(R).ravel())
    return quat


class PinchModel:
    """MuJoCo kinematics of hand + object for the pinch (no dynamics)."""

    def __init__(self, obj: ObjectSpec) -> None:
        self.model = build_scene_spec(obj, "effort", use_stored_grasp=False).compile()
        self.data = mujoco.MjData(self.model)
        self.index = HandIndex(self.model)
        self.obj_geom = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_GEOM, OBJECT_GEOM)
        joint = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_JOINT, OBJECT_JOINT)
        self.obj_qpos = int(self.model.jnt_qposadr[joint])
        tips = {
            mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_GEOM, g) for g in TIP_GEOM.values()
        }
        obj_body = self.model.geom_bodyid[self.obj_geom]
        self.link_geoms = [
            g
            for g in range(self.model.ngeom)
            if self.model.geom_bodyid[g] not in (0, obj_body) and g not in tips
        ]
        finger_geoms = {
            f: [
                g
                for g in range(self.model.ngeom)
                if self.model.geom(g).name.lower().startswith(f.lower())
            ]
            for f in ("TH", "FF", "MF")
        }
        self.finger_pairs = [
            (g1, g2)
            for a, b in (("TH", "FF"), ("TH", "MF"), ("FF", "MF"))
            for g1 in finger_geoms[a]
            for g2 in finger_geoms[b]
        ]
        self._fromto = np.zeros(6)

    def contacts(
        self, q: NDArray[np.float64], s: NDArray[np.float64], phi: NDArray[np.float64]
    ) -> tuple[NDArray, NDArray]:
        """Contact points and inward normals (B) on the BioTAC skins (capsules).

        Around the finger the normal turns by ``phi`` from the pad towards ``+y_tip``:
        ``n_0 = -cos(phi) z_tip + sin(phi) y_tip``. Along it, ``s >= 0`` is on the cylinder,
        ``s`` behind the tip frame origin: point ``p - s x_tip + r n_0``; ``s < 0`` is on the
        hemispherical end at ``t = -s / r`` towards the tip: ``n = cos(t) n_0 + sin(t) x_tip``,
        point ``p + r n``.
        """
        self.data.qpos[self.index.qpos_adr] = q
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_comPos(self.model, self.data)
        fk = fingertip_kinematics(self.model, self.data, self.index)
        x = fk.base_R_tip[:, :, 0]
        y = fk.base_R_tip[:, :, 1]
        z = fk.base_R_tip[:, :, 2]
        n0 = -np.cos(phi)[:, None] * z + np.sin(phi)[:, None] * y
        t = np.maximum(0.0, -s) / TIP_RADIUS_M
        n = np.cos(t)[:, None] * n0 + np.sin(t)[:, None] * x
        back = np.maximum(0.0, s)
        return fk.base_p_tip_m - back[:, None] * x + TIP_RADIUS_M * n, n

    def clearances(self, centre_B: NDArray[np.float64], R_B_O: NDArray[np.float64]) -> NDArray:
        """Signed distances (m) from the object at ``(centre_B, R_B_O)`` to every hand link but
        the BioTACs, and between the links of different fingers, for the hand pose of the last
        :meth:`contacts` call."""
        adr = self.obj_qpos
        self.data.qpos[adr : adr + 3] = np.asarray(FOREARM_POS_M) + WORLD_R_BASE @ centre_B
        self.data.qpos[adr + 3 : adr + 7] = mat_to_quat(WORLD_R_BASE @ R_B_O)
        mujoco.mj_kinematics(self.model, self.data)
        m, d, ft = self.model, self.data, self._fromto
        pairs = [(g, self.obj_geom) for g in self.link_geoms] + self.finger_pairs
        return np.array([mujoco.mj_geomDistance(m, d, g1, g2, 0.05, ft) for g1, g2 in pairs])


def object_frame(
    obj: ObjectSpec, P: NDArray[np.float64], N: NDArray[np.float64], offset_m: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Object centre and axes (B) implied by contact points ``P`` and normals ``N``: ``z_O``
    from the thumb towards the fingers, ``y_O`` from the middle to the first finger; the
    contacts sit ``offset_m`` (along ``x_O``, ``y_O``) away from the face centres."""
    mid = (P[1] + P[2]) / 2
    if obj.shape == "sphere":
        centre = (P + (obj.grasp_width_m / 2) * N).mean(axis=0)
        z = mid - P[0]
    else:
        centre = (P[0] + mid) / 2
        z = N[0] - N[1] - N[2]
    z = z / np.linalg.norm(z)
    y = P[1] - P[2]
    y = y - (y @ z) * z
    y /= np.linalg.norm(y)
    x = np.cross(y, z)
    if obj.shape != "sphere":
        centre = centre - offset_m[0] * x - offset_m[1] * y
    return centre, np.column_stack([x, y, z])


def offset_bounds(obj: ObjectSpec) -> NDArray[np.float64]:
    """How far (``x_O``, ``y_O``) the contacts may sit from the face centres, keeping the pads
    on the face (the cylinder's line contacts stay on its crest)."""
    if obj.shape == "box":
        return np.array([obj.size_m[0] / 2 - 0.010, obj.size_m[1] / 2 - 0.019])
    if obj.shape == "prism" and obj.n_sides == 8:
        return np.array([0.004, obj.size_m[1] / 2 - 0.015])
    if obj.shape == "prism":
        return np.array([0.004, 0.002])
    if obj.shape == "cylinder":
        return np.array([1e-4, obj.size_m[1] / 2 - 0.015])
    return np.array([1e-4, 1e-4])


def solve_pinch(
    obj: ObjectSpec,
    cand: Candidate,
    pm: PinchModel | None = None,
    q_seed: NDArray[np.float64] | None = None,
) -> Pinch:
    """The kinematic pinch of ``obj`` for ``cand`` (see the module docstring). ``q_seed``
    is tried first; random seeds follow."""
    pm = pm if pm is not None else PinchModel(obj)
    q_nom = joint_vector(PINCH_POSE_RAD)
    q_nom[:2] = cand.wrist_rad
    sphere = obj.shape == "sphere"
    width = obj.grasp_width_m
    off_max = offset_bounds(obj)
    lo_f, hi_f = LO[FINGER_IDX], HI[FINGER_IDX]

    def unpack(x: NDArray[np.float64]) -> tuple[NDArray, NDArray, NDArray, NDArray]:
        q = q_nom.copy()
        q[FINGER_IDX] = x[:13]
        return q, x[13:16], x[16:19], x[19:21]

    def contact_residual(P: NDArray, N: NDArray) -> NDArray[np.float64]:
        mid = (P[1] + P[2]) / 2
        spacing = [np.linalg.norm(P[1] - P[2]) - cand.spacing_m]
        if sphere:
            c = P + (width / 2) * N
            # Opposed: the thumb's normal against the fingers' mean normal (without it the
            # thumb may sit anywhere on the sphere; the stored grasp had it 69 deg off).
            fingers = N[1] + N[2]
            oppose = 0.1 * (N[0] + fingers / np.linalg.norm(fingers))
            return np.concatenate([c[1] - c[0], c[2] - c[0], oppose, spacing])
        a = N[0]
        gaps = [(P[1] - P[0]) @ a - width, (P[2] - P[0]) @ a - width]
        # Normals in rad-ish units weigh 0.1 against metres: 1 deg ~ 1.7 mm.
        return np.concatenate(
            [0.1 * (N[1] + a), 0.1 * (N[2] + a), P[0] + width * a - mid, gaps, spacing]
        )

    def residual(x: NDArray[np.float64]) -> NDArray[np.float64]:
        q, s, phi, off = unpack(x)
        P, N = pm.contacts(q, s, phi)
        centre, R = object_frame(obj, P, N, off)
        qf = q[FINGER_IDX]
        return np.concatenate(
            [
                CONTACT_WEIGHT * contact_residual(P, N),
                3.0 * np.maximum(0.0, CLEARANCE_M - pm.clearances(centre, R)),
                0.1 * (s - cand.pad_offset_m),
                0.05 * phi,
                0.05 * off,
                0.5 * np.maximum(0.0, lo_f + LIMIT_MARGIN_RAD - qf),
                0.5 * np.maximum(0.0, qf - hi_f + LIMIT_MARGIN_RAD),
                0.005 * (qf - q_nom[FINGER_IDX]),
            ]
        )

    rng = np.random.default_rng(0)
    lb = np.concatenate([lo_f, [-0.008] * 3, [-MAX_PHI_RAD] * 3, -off_max])
    ub = np.concatenate([hi_f, [0.010] * 3, [MAX_PHI_RAD] * 3, off_max])
    best = None
    for trial in range(N_SEEDS):
        if trial == 0:
            q0 = (q_nom if q_seed is None else q_seed)[FINGER_IDX]
        else:
            q0 = rng.uniform(lo_f, hi_f)
        x0 = np.clip(np.concatenate([q0, [cand.pad_offset_m] * 3, [0.0] * 5]), lb, ub)
        sol = least_squares(residual, x0, bounds=(lb, ub), diff_step=1e-6)
        if best is None or sol.cost < best.cost:
            best = sol
    assert best is not None
    q, s, phi, off = unpack(best.x)
    P, N = pm.contacts(q, s, phi)
    centre, R = object_frame(obj, P, N, off)
    err = float(np.linalg.norm(contact_residual(P, N)))
    return Pinch(q, centre, R, err, float(pm.clearances(centre, R).min()))
