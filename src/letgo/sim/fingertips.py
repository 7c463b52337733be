"""Fingertip (BioTAC frame) poses and Jacobians from MuJoCo, in the forearm frame B.

For a site ``s`` on a body of the hand, MuJoCo gives its world pose ``(p_s, R_s)`` and the
positional Jacobian ``J_w = d p_s / d q`` (``mj_jacSite``, world axes). With the forearm's world
pose ``(o_B, R_B)``, fixed in the world, the same quantities in B are

    ``B_p = R_B^T (p_s - o_B)``,  ``B_R = R_B^T R_s``,  ``B_J = R_B^T J_w``,

keeping the columns of the finger's own joints in the order of
``letgo.core.kinematics.ShadowHandKinematics().finger_joints``.
"""

from __future__ import annotations

import mujoco
import numpy as np
from numpy.typing import NDArray

from letgo.core.frames import FINGERS, JOINT_NAMES, N_JOINTS
from letgo.core.kinematics import FingertipKinematics, ShadowHandKinematics
from letgo.sim.hand_model import BASE_BODY, TIP_SITE

FINGER_JOINTS: tuple[tuple[int, ...], ...] = ShadowHandKinematics().finger_joints
"""Per finger (TH, FF, MF), indices into :data:`letgo.core.frames.JOINT_NAMES`."""


class HandIndex:
    """Model addresses of the hand: joint qpos/dof addresses in :data:`JOINT_NAMES` order, tip
    sites, base body."""

    def __init__(self, model: mujoco.MjModel) -> None:
        joint_ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in JOINT_NAMES]
        if min(joint_ids) < 0:
            raise ValueError("model lacks some Shadow hand joints")
        self.qpos_adr = np.array([model.jnt_qposadr[j] for j in joint_ids])
        self.dof_adr = np.array([model.jnt_dofadr[j] for j in joint_ids])
        self.site_ids = np.array(
            [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, TIP_SITE[f]) for f in FINGERS]
        )
        self.base_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, BASE_BODY)
        self.finger_joint_idx = [np.array(joints) for joints in FINGER_JOINTS]
        self.finger_dofs = [self.dof_adr[j] for j in self.finger_joint_idx]
        self.finger_mask = np.zeros(N_JOINTS, dtype=bool)
        self.finger_mask[np.concatenate(self.finger_joint_idx)] = True
        self.jac_buffer = np.zeros((3, 3, model.nv))
        # Finger joints in JOINT_NAMES order (the order of finger_mask).
        self.finger_qpos_all = self.qpos_adr[self.finger_mask]
        self.finger_dof_all = self.dof_adr[self.finger_mask]


def fingertip_kinematics(
    model: mujoco.MjModel, data: mujoco.MjData, index: HandIndex | None = None
) -> FingertipKinematics:
    """Tip poses and per-finger positional Jacobians in B from the kinematics MuJoCo last
    computed in ``data`` (after ``mj_step``, or ``mj_kinematics`` + ``mj_comPos``)."""
    idx = index if index is not None else HandIndex(model)
    R_B = data.xmat[idx.base_id].reshape(3, 3)
    o_B = data.xpos[idx.base_id]
    sites = idx.site_ids
    p_tips = (data.site_xpos[sites] - o_B) @ R_B  # rows: R_B^T (p - o_B)
    R_tips = R_B.T @ data.site_xmat[sites].reshape(3, 3, 3)
    jac = idx.jac_buffer
    for f, site in enumerate(sites):
        mujoco.mj_jacSite(model, data, jac[f], None, int(site))
    jac_B = R_B.T @ jac
    jacs = tuple(jac_B[f][:, dofs] for f, dofs in enumerate(idx.finger_dofs))
    return FingertipKinematics(R_tips, p_tips, jacs)


class SimHandKinematics:
    """:class:`letgo.core.kinematics.HandKinematics` computed by MuJoCo on a private ``MjData``."""

    finger_joints: tuple[tuple[int, ...], ...] = FINGER_JOINTS

    def __init__(self, model: mujoco.MjModel) -> None:
        self._model = model
        self._data = mujoco.MjData(model)
        self._index = HandIndex(model)
        self.joint_ranges_rad = np.array([model.joint(n).range for n in JOINT_NAMES])

    def fingertips(self, joint_positions_rad: NDArray[np.float64]) -> FingertipKinematics:
        q = np.asarray(joint_positions_rad, dtype=np.float64)
        if q.shape != (N_JOINTS,):
            raise ValueError(f"joint vector must have shape ({N_JOINTS},), got {q.shape}")
        self._data.qpos[self._index.qpos_adr] = q
        mujoco.mj_kinematics(self._model, self._data)
        mujoco.mj_comPos(self._model, self._data)
        return fingertip_kinematics(self._model, self._data, self._index)
