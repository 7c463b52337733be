"""Eq. 2 with feed-forward, and the effort limits."""

import numpy as np

from letgo.core.control import EffortController, effort_limits_vector, grasp_wrench
from letgo.core.frames import JOINT_NAMES
from letgo.core.kinematics import PINCH_POSE_RAD, ShadowHandKinematics, joint_vector

KIN = ShadowHandKinematics()
FK = KIN.fingertips(joint_vector(PINCH_POSE_RAD))
REF = np.array([[0.0, 1.0, 0.5], [0.0, -1.0, 0.2], [0.1, -1.0, 0.2]])


def test_at_reference_force_the_effort_is_the_feed_forward_squeeze() -> None:
    ctl = EffortController(KIN.finger_joints, force_gain=0.5)
    tau = ctl.efforts(FK.jacobians, REF, REF)
    for f, joints in enumerate(KIN.finger_joints):
        np.testing.assert_allclose(tau[list(joints)], FK.jacobians[f].T @ REF[f])
    assert tau[JOINT_NAMES.index("WRJ1")] == 0.0


def test_feedback_is_eq_2() -> None:
    K = 0.7
    ctl = EffortController(KIN.finger_joints, force_gain=K)
    measured = REF + np.array([[0.2, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, -0.1]])
    tau = ctl.efforts(FK.jacobians, REF, measured)
    ff = ctl.efforts(FK.jacobians, REF, None)
    for f, joints in enumerate(KIN.finger_joints):
        expected = K * FK.jacobians[f].T @ (REF[f] - measured[f])  # Eq. 2
        np.testing.assert_allclose(tau[list(joints)] - ff[list(joints)], expected, atol=1e-12)


def test_joint_space_gain_matrix() -> None:
    Ks = [np.diag(np.arange(1, len(j) + 1, dtype=float)) for j in KIN.finger_joints]
    ctl = EffortController(KIN.finger_joints, joint_gain=Ks)
    measured = REF * 0.5
    tau = ctl.efforts(FK.jacobians, REF, measured)
    for f, joints in enumerate(KIN.finger_joints):
        J = FK.jacobians[f]
        np.testing.assert_allclose(
            tau[list(joints)], J.T @ REF[f] + Ks[f] @ J.T @ (REF[f] - measured[f])
        )


def test_limits_are_never_exceeded() -> None:
    rng = np.random.default_rng(0)
    limits = effort_limits_vector()
    ctl = EffortController(KIN.finger_joints, force_gain=3.0, limits_Nm=limits)
    for _ in range(200):
        q = rng.uniform(*KIN.joint_ranges_rad.T)
        fk = KIN.fingertips(q)
        tau = ctl.efforts(fk.jacobians, rng.normal(0, 50, (3, 3)), rng.normal(0, 50, (3, 3)))
        assert np.all(np.abs(tau) <= limits)
    assert np.any(np.abs(tau) == limits)  # the forces were large enough to saturate


def test_eq1_gives_back_the_hold_efforts() -> None:
    """Eq. 1's forces and residual rebuild the efforts on every finger joint, zero elsewhere."""
    rng = np.random.default_rng(4)
    joints = ShadowHandKinematics().finger_joints
    jacobians = [rng.normal(size=(3, len(j))) * 0.05 for j in joints]
    tau = rng.normal(size=15) * 0.2
    forces, residual = grasp_wrench(jacobians, joints, tau)
    rebuilt = residual.copy()
    for f, j in enumerate(joints):
        rebuilt[list(j)] += forces[f] @ jacobians[f]
        # least squares: the residual is orthogonal to what a tip force can do
        assert np.allclose(jacobians[f] @ residual[list(j)], 0.0, atol=1e-12)
    fingers = sorted(k for j in joints for k in j)
    assert np.allclose(rebuilt[fingers], tau[fingers])
    others = [k for k in range(15) if k not in fingers]
    assert np.all(residual[others] == 0.0)
