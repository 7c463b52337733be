"""Forward kinematics and Jacobians of the numpy Shadow hand model."""

import numpy as np
import pytest

from letgo.core.frames import JOINT_NAMES
from letgo.core.kinematics import (
    PINCH_POSE_RAD,
    HandKinematics,
    ShadowHandKinematics,
    joint_vector,
)

KIN = ShadowHandKinematics()


def test_implements_protocol() -> None:
    assert isinstance(KIN, HandKinematics)
    names = [[JOINT_NAMES[i] for i in joints] for joints in KIN.finger_joints]
    assert names == [
        ["THJ5", "THJ4", "THJ3", "THJ2", "THJ1"],
        ["FFJ4", "FFJ3", "FFJ2", "FFJ1"],
        ["MFJ4", "MFJ3", "MFJ2", "MFJ1"],
    ]


def test_zero_pose_first_finger_is_straight_along_palm_axis() -> None:
    """At q = 0 the FF chain is a straight line: forearm -> wrist -> palm -> knuckle -> tip."""
    fk = KIN.fingertips(np.zeros(len(JOINT_NAMES)))
    # wrist quat (1,0,0,1): 90 deg about z, so palm x maps to forearm y.
    expected = np.array([0.01, 0.0, 0.21301]) + np.array(
        [0.0, 0.033, 0.034 + 0.095 + 0.045 + 0.025 + 0.020]
    )
    np.testing.assert_allclose(fk.base_p_tip_m[1], expected, atol=1e-12)
    # The tip frame is a proper rotation.
    for R in fk.base_R_tip:
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0)


def test_pinch_pose_fingertips_meet() -> None:
    """In the documented pinch pose the three fingertips are within a few cm of each other."""
    fk = KIN.fingertips(joint_vector(PINCH_POSE_RAD))
    p = fk.base_p_tip_m
    d = np.linalg.norm(p[:, None] - p[None], axis=-1)
    assert d.max() < 0.06


@pytest.mark.parametrize("seed", range(5))
def test_jacobian_matches_finite_differences(seed: int) -> None:
    rng = np.random.default_rng(seed)
    lo, hi = KIN.joint_ranges_rad.T
    q = rng.uniform(lo, hi)
    fk = KIN.fingertips(q)
    eps = 1e-7
    for f, joints in enumerate(KIN.finger_joints):
        J_fd = np.empty((3, len(joints)))
        for c, j in enumerate(joints):
            dq = np.zeros_like(q)
            dq[j] = eps
            J_fd[:, c] = (
                KIN.fingertips(q + dq).base_p_tip_m[f] - KIN.fingertips(q - dq).base_p_tip_m[f]
            ) / (2 * eps)
        np.testing.assert_allclose(fk.jacobians[f], J_fd, atol=1e-7)


def test_flexion_moves_pad_side() -> None:
    """Flexing FFJ1 moves the tip towards where its pad (-z of the tip frame) faces."""
    q = joint_vector(PINCH_POSE_RAD)
    fk0 = KIN.fingertips(q)
    q2 = q.copy()
    q2[JOINT_NAMES.index("FFJ1")] += 0.05
    move = KIN.fingertips(q2).base_p_tip_m[1] - fk0.base_p_tip_m[1]
    pad_normal = -fk0.base_R_tip[1][:, 2]
    assert move @ pad_normal > 0.8 * np.linalg.norm(move)


def test_rejects_wrong_shape() -> None:
    with pytest.raises(ValueError, match="shape"):
        KIN.fingertips(np.zeros(14))
    with pytest.raises(KeyError):
        joint_vector({"XXJ1": 0.0})


@pytest.mark.parametrize("seed", range(5))
def test_mujoco_compiled_kinematics_equals_numpy_reference(seed: int) -> None:
    from letgo.core.kinematics_mj import MujocoHandKinematics

    mj = MujocoHandKinematics()
    assert mj.finger_joints == KIN.finger_joints
    q = np.random.default_rng(100 + seed).uniform(*KIN.joint_ranges_rad.T)
    a, b = KIN.fingertips(q), mj.fingertips(q)
    np.testing.assert_allclose(b.base_p_tip_m, a.base_p_tip_m, atol=1e-12)
    np.testing.assert_allclose(b.base_R_tip, a.base_R_tip, atol=1e-12)
    for ja, jb in zip(a.jacobians, b.jacobians, strict=True):
        np.testing.assert_allclose(jb, ja, atol=1e-12)
    # Results do not alias the engine's buffers.
    before = b.jacobians[0].copy()
    mj.fingertips(np.zeros_like(q))
    np.testing.assert_array_equal(b.jacobians[0], before)


def test_both_kinematics_give_the_tables_joint_ranges() -> None:
    """The core's joint-range fault reads them: MuJoCo's own ``jnt_range`` would hold the
    table's radians read as degrees."""
    from letgo.core.kinematics import SHADOW_LINKS, ShadowHandKinematics
    from letgo.core.kinematics_mj import MujocoHandKinematics

    table = np.array([link.range_rad for link in SHADOW_LINKS])
    np.testing.assert_array_equal(MujocoHandKinematics().joint_ranges_rad, table)
    np.testing.assert_array_equal(ShadowHandKinematics().joint_ranges_rad, table)
