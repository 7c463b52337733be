"""The same fingertip kinematics as :mod:`letgo.core.kinematics`, compiled by MuJoCo.

MuJoCo is used here only as a kinematics library (like Pinocchio or KDL would be): a model
of bodies and hinges built from :data:`letgo.core.kinematics.SHADOW_LINKS`, with no geometry,
dynamics or simulation state. Its compiled ``mj_kinematics`` / ``mj_jacSite`` do in a few
microseconds what the numpy reference does in about a hundred, which is what a 1 kHz loop
needs. ``tests/test_kinematics.py`` checks that both agree to numerical precision.
"""

from __future__ import annotations

import mujoco
import numpy as np
from numpy.typing import NDArray

from letgo.core.frames import FINGERS, JOINT_NAMES, N_JOINTS
from letgo.core.kinematics import (
    DISTAL_P_TIP_M,
    DISTAL_R_TIP,
    FINGER_DISTAL_BODY,
    SHADOW_LINKS,
    FingertipKinematics,
    Link,
)


def _matrix_to_quat(R: NDArray[np.float64]) -> NDArray[np.float64]:
    q = np.empty(4)
    mujoco.mju_mat2Quat(q, R.ravel())
    return q


class MujocoHandKinematics:
    """:class:`letgo.core.kinematics.HandKinematics` evaluated by MuJoCo's compiled kinematics.

    The base frame is MuJoCo's world frame here: the forearm is the world body.
    """

    def __init__(self, links: tuple[Link, ...] = SHADOW_LINKS) -> None:
        spec = mujoco.MjSpec()
        bodies = {"forearm": spec.worldbody}
        for link in links:
            body = bodies[link.parent].add_body(
                name=link.body, pos=list(link.pos_m), quat=list(link.quat_wxyz)
            )
            body.add_joint(
                name=link.joint,
                type=mujoco.mjtJoint.mjJNT_HINGE,
                axis=list(link.axis),
                range=list(link.range_rad),
            )
            # A tiny inertia keeps the compiler content; masses play no role in kinematics.
            body.mass = 1e-3
            body.inertia = [1e-6, 1e-6, 1e-6]
            bodies[link.body] = body
        tip_quat = _matrix_to_quat(DISTAL_R_TIP)
        for finger in FINGERS:
            bodies[FINGER_DISTAL_BODY[finger]].add_site(
                name=f"{finger}_tip", pos=DISTAL_P_TIP_M.tolist(), quat=tip_quat.tolist()
            )
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        m = self.model
        # Bodies were added in SHADOW_LINKS order, so qpos and dofs follow JOINT_NAMES exactly
        # and each finger's dofs are contiguous: plain slices, no fancy indexing in the loop.
        order = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, i) for i in range(m.njnt)]
        if tuple(order) != JOINT_NAMES:
            raise ValueError(f"links must be ordered as JOINT_NAMES, got {order}")
        by_body = {link.body: link for link in links}
        index = {n: i for i, n in enumerate(JOINT_NAMES)}
        joints = []
        for finger in FINGERS:
            body, names = FINGER_DISTAL_BODY[finger], []
            while body in by_body:
                names.append(by_body[body].joint)
                body = by_body[body].parent
            joints.append(tuple(index[n] for n in names[::-1][2:]))  # without the wrist
        self.finger_joints: tuple[tuple[int, ...], ...] = tuple(joints)
        self._dof_slices = [slice(j[0], j[-1] + 1) for j in joints]
        if any(j != tuple(range(j[0], j[-1] + 1)) for j in joints):
            raise ValueError("each finger's joints must be contiguous")
        self._sites = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, f"{f}_tip") for f in FINGERS]
        self._site_index = np.array(self._sites)  # for ``take``: one gathering copy per output
        self._jac_shape = (len(self._sites), 3, m.nv)  # (m.nv is a slow binding lookup)
        # From the table, not m.jnt_range: the spec compiles ranges as degrees (unused here,
        # no simulation), so jnt_range holds them divided by 57.3.
        self.joint_ranges_rad = np.array([link.range_rad for link in links], dtype=np.float64)

    def fingertips(self, joint_positions_rad: NDArray[np.float64]) -> FingertipKinematics:
        if joint_positions_rad.shape != (N_JOINTS,):
            raise ValueError(
                f"joint vector must have shape ({N_JOINTS},), got {joint_positions_rad.shape}"
            )
        m, d = self.model, self.data
        d.qpos[:] = joint_positions_rad
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)  # mj_jacSite needs the com-based motion frames
        # A fresh buffer per call, written in place by MuJoCo: the returned Jacobians are views
        # of it (no per-finger copies) and never alias the engine's memory or another call's.
        jac = np.empty(self._jac_shape)
        s0, s1, s2 = self._sites
        mujoco.mj_jacSite(m, d, jac[0], None, s0)
        mujoco.mj_jacSite(m, d, jac[1], None, s1)
        mujoco.mj_jacSite(m, d, jac[2], None, s2)
        d0, d1, d2 = self._dof_slices
        # ``take`` copies, at a third of the cost of the equivalent fancy indexing.
        return FingertipKinematics(
            d.site_xmat.take(self._site_index, 0).reshape(3, 3, 3),
            d.site_xpos.take(self._site_index, 0),
            (jac[0, :, d0], jac[1, :, d1], jac[2, :, d2]),
        )
