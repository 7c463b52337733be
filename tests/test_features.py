"""Algorithm 1, lines 8-13: angle deviations and the constant-velocity Kalman filter."""

import numpy as np
import pytest

from letgo.core.features import (
    FEATURE_NAMES,
    ConstantVelocityKalmanFilter,
    angle_deviation,
    spherical_angles,
    wrap_angle,
)


def test_pad_force_is_at_azimuth_and_elevation_zero() -> None:
    """A force straight out of the pad (-z of the tip frame) is at the feature frame's
    equator, where both angles are well defined."""
    np.testing.assert_allclose(spherical_angles(np.array([0.0, 0.0, -2.0])), [0.0, 0.0])
    # Tilting towards +y (lateral) is azimuth, towards +x (the tip) is elevation.
    az, el = spherical_angles(np.array([0.0, 1.0, -1.0]))
    assert az == pytest.approx(np.pi / 4) and el == pytest.approx(0.0)
    az, el = spherical_angles(np.array([1.0, 0.0, -1.0]))
    assert az == pytest.approx(0.0) and el == pytest.approx(np.pi / 4)


def test_deviation_wraps_across_the_branch_cut() -> None:
    rest = np.tile(spherical_angles(np.array([0.0, 0.01, 1.0])), (3, 1))  # azimuth ~ +pi
    f = np.tile([0.0, -0.01, 1.0], (3, 1))  # azimuth ~ -pi: a small real change
    dev = angle_deviation(f, rest)
    assert np.all(np.abs(dev) < 0.05)
    assert wrap_angle(np.pi) == pytest.approx(-np.pi)
    assert len(FEATURE_NAMES) == 12


def test_kalman_recovers_a_ramps_slope() -> None:
    rng = np.random.default_rng(0)
    R = np.eye(6) * 0.01**2
    kf = ConstantVelocityKalmanFilter(R, process_psd=0.01)
    slopes = np.array([0.5, -0.2, 0.0, 1.0, -1.0, 0.3])  # rad/s
    dt = 0.01
    for k in range(1, 301):
        kf.predict(dt)
        kf.update(slopes * k * dt + rng.normal(0, 0.01, 6))
    np.testing.assert_allclose(kf.x[6:], slopes, atol=0.05)
    np.testing.assert_allclose(kf.x[:6], slopes * 3.0, atol=0.02)


def test_kalman_filters_noise_and_uses_timestamps() -> None:
    rng = np.random.default_rng(1)
    R = np.eye(6) * 0.05**2
    kf = ConstantVelocityKalmanFilter(R, process_psd=0.1)
    est = []
    for _ in range(500):
        kf.predict(0.01)
        kf.update(rng.normal(0, 0.05, 6))
        est.append(kf.x[:6].copy())
    assert np.std(est[100:]) < 0.3 * 0.05  # smoother than the measurements
    # Irregular steps: predicting 0.02 s at once equals two steps of 0.01 s without data.
    a = ConstantVelocityKalmanFilter(R, 1.0)
    b = ConstantVelocityKalmanFilter(R, 1.0)
    a.rate = [1.0] * 6  # a moving state, so the comparison of x says something
    b.rate = [1.0] * 6
    a.predict(0.02)
    b.predict(0.01)
    b.predict(0.01)
    np.testing.assert_allclose(a.x, b.x)
    np.testing.assert_allclose(a.P, b.P)


def test_steady_state_shortcut_is_exact() -> None:
    """The converged-gain shortcut gives the full recursion's result, through dt changes and
    steps without a measurement."""
    rng = np.random.default_rng(3)
    R = np.diag(rng.uniform(1e-5, 1e-3, 6))
    fast = ConstantVelocityKalmanFilter(R, 20.0)
    slow = ConstantVelocityKalmanFilter(R, 20.0)
    for k in range(3000):
        dt = 0.01 if k < 1500 or k > 1600 else 0.012
        z = rng.normal(0, 0.05, 6) + 0.1 * np.sin(0.01 * k)
        fast.predict(dt)
        slow.predict(dt)
        slow._steady_dt = float("nan")  # never takes the shortcut
        slow._skipped = False
        if k % 700 != 0:  # now and then a step without a measurement
            fast.update(z)
            slow.update(z)
            slow._steady_dt = float("nan")
        np.testing.assert_allclose(fast.x, slow.x, atol=1e-12)
    assert fast._gains is not None  # the shortcut was taken
    np.testing.assert_allclose(fast.P, slow.P, rtol=1e-9)
