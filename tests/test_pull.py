"""The receiver's pull from the fingertip forces (letgo.core.pull): the balance of forces on the
object, its uncertainty, and the physics in the simulator."""

from __future__ import annotations

import numpy as np
import pytest

from letgo.core.pull import PullEstimator


def _random_rotations(rng: np.random.Generator, n: int) -> np.ndarray:
    q, _ = np.linalg.qr(rng.normal(size=(n, 3, 3)))
    return q * np.sign(np.linalg.det(q))[:, None, None]


def _grasp(rng: np.random.Generator):
    weight = np.array([0.0, 0.0, -0.2 * 9.81])
    squeeze = rng.normal(size=(3, 3))
    squeeze -= squeeze.mean(axis=0)  # internal: sums to zero
    rest = squeeze - weight / 3.0  # the fingers carry the weight: sum f = -m g
    tips = rng.normal(scale=0.03, size=(3, 3))
    return rest, tips


def test_the_pull_is_the_change_of_the_summed_forces_whatever_the_squeeze() -> None:
    rng = np.random.default_rng(0)
    rest, tips = _grasp(rng)
    est = PullEstimator(rest, tips)
    pull = np.array([-2.0, 0.5, 1.0])  # the receiver's force on the object
    harder = rng.normal(size=(3, 3))
    harder -= harder.mean(axis=0)  # the hand squeezes harder: internal, must cancel
    share = rng.dirichlet(np.ones(3))[:, None] * (-pull)  # how the fingers take the pull
    f = rest + share + harder
    e = est.estimate(f, _random_rotations(rng, 3), tips)
    np.testing.assert_allclose(e.force_B_N, pull, atol=1e-12)
    assert e.magnitude_N == pytest.approx(np.linalg.norm(pull))
    along, sd = e.along(np.array([-1.0, 0.0, 0.0]))
    assert along == pytest.approx(2.0) and sd > 0.0


def test_at_rest_there_is_no_pull_and_no_torque() -> None:
    rest, tips = _grasp(np.random.default_rng(1))
    e = PullEstimator(rest, tips).estimate(
        rest, _random_rotations(np.random.default_rng(2), 3), tips
    )
    np.testing.assert_allclose(e.force_B_N, 0.0, atol=1e-12)
    np.testing.assert_allclose(e.torque_B_Nm, 0.0, atol=1e-12)


def test_a_twist_is_a_torque_without_a_force() -> None:
    rest, tips = _grasp(np.random.default_rng(3))
    tau = np.array([0.0, 0.0, 0.05])  # the receiver twists about z (N m)
    c = tips - tips.mean(axis=0)

    # Finger force changes that sum to zero and whose moment about the centre is -tau.
    def skew(v: np.ndarray) -> np.ndarray:
        return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])

    rows = np.vstack([np.hstack([np.eye(3)] * 3), np.hstack([skew(ci) for ci in c])])
    d = np.linalg.lstsq(rows, np.r_[np.zeros(3), -tau], rcond=None)[0].reshape(3, 3)
    e = PullEstimator(rest, tips).estimate(rest + d, np.tile(np.eye(3), (3, 1, 1)), tips)
    np.testing.assert_allclose(e.force_B_N, 0.0, atol=1e-12)
    np.testing.assert_allclose(e.torque_B_Nm, tau, atol=1e-9)


def test_the_covariance_matches_the_spread_of_sensor_errors() -> None:
    rng = np.random.default_rng(4)
    rest, tips = _grasp(rng)
    R = _random_rotations(rng, 3)
    sn, st = 0.4, 0.7
    est = PullEstimator(rest, tips, sn, st, frame_sigma_rad=0.0)
    n = 20000
    noise_E = rng.normal(size=(n, 3, 3)) * np.array([st, st, sn])
    forces = rest + np.einsum("fij,nfj->nfi", R, noise_E)
    pulls = np.array([est.estimate(f, R, tips).force_B_N for f in forces[:4000]])
    cov = est.estimate(rest, R, tips).force_cov_B_N2
    np.testing.assert_allclose(np.cov(pulls, rowvar=False), cov, rtol=0.1, atol=0.02)
    assert np.all(np.linalg.eigvalsh(cov) > 0)


def test_frame_errors_add_uncertainty_across_the_force() -> None:
    rest, tips = _grasp(np.random.default_rng(5))
    R = np.tile(np.eye(3), (3, 1, 1))
    without = PullEstimator(rest, tips, 0.0, 0.0, 0.0).estimate(rest, R, tips).force_cov_B_N2
    with_frames = PullEstimator(rest, tips, 0.0, 0.0, 0.05).estimate(rest, R, tips)
    np.testing.assert_allclose(without, 0.0)
    assert np.trace(with_frames.force_cov_B_N2) > 0.0


def test_the_change_term_grows_with_each_fingers_force_change() -> None:
    rng = np.random.default_rng(7)
    rest, tips = _grasp(rng)
    R = np.tile(np.eye(3), (3, 1, 1))
    est = PullEstimator(rest, tips, 0.0, 0.0, 0.0, change_sigma_fraction=0.2)
    np.testing.assert_allclose(est.estimate(rest, R, tips).force_cov_B_N2, 0.0)
    moved = rest.copy()
    moved[0] += [0.0, 0.0, 2.0]  # the thumb's force changes by 2 N
    cov = est.estimate(moved, R, tips).force_cov_B_N2
    np.testing.assert_allclose(cov, (0.2 * 2.0) ** 2 * np.eye(3), atol=1e-12)
    # an internal squeeze (equal and opposite changes) cancels in r, not in its uncertainty
    squeeze = rest.copy()
    squeeze[0] += [0.0, 0.0, 1.0]
    squeeze[1] -= [0.0, 0.0, 1.0]
    e = est.estimate(squeeze, R, tips)
    np.testing.assert_allclose(e.force_B_N, 0.0, atol=1e-12)
    assert np.trace(e.force_cov_B_N2) == pytest.approx(3 * 2 * 0.2**2)


def test_bad_shapes_and_values_are_refused() -> None:
    rest, tips = _grasp(np.random.default_rng(6))
    with pytest.raises(ValueError):
        PullEstimator(rest[:2], tips)
    with pytest.raises(ValueError):
        PullEstimator(rest * np.nan, tips)
    with pytest.raises(ValueError):
        PullEstimator(rest, tips, force_sigma_normal_N=-1.0)
    with pytest.raises(ValueError):
        PullEstimator(rest, tips, change_sigma_fraction=np.nan)
    with pytest.raises(ValueError):
        PullEstimator(rest, tips).estimate(rest, np.eye(3), tips)
    with pytest.raises(ValueError):  # a frame with other fingers than the rest
        PullEstimator(rest, tips).estimate(rest[:2], np.tile(np.eye(3), (2, 1, 1)), tips[:2])


def test_in_the_simulator_the_true_forces_balance_the_receivers_pull() -> None:
    """The physics the estimate rests on: with the simulator's true contact forces, the
    change of their sum is the receiver's force (a strong backward pull on the cylinder)."""
    from letgo.sim.pull_check import CHI2_3_95, fit_sigmas, fitted_pulls, score, trial_pulls
    from letgo.sim.scenario import parse_scenario

    trial = parse_scenario({"seed": 0, "trials": [{
        "name": "pull", "label": "back", "object": {"shape": "cylinder", "mass": 0.1},
        "perturbations": [{"kind": "pull", "direction": "back", "magnitude": 3.0,
                           "onset": 0.5, "duration": 1.2, "rise": 0.3}],
    }]}).trials[0]  # fmt: skip
    from letgo.sim.biotac_emulator import SIMULATED_FORCE_MODELS

    got = trial_pulls(trial, 0, 7, str(SIMULATED_FORCE_MODELS))
    assert got is not None
    s = score([got])
    assert s["truth"]["all"]["frames"] > 50
    assert s["truth"]["all"]["median_angle_deg"] < 2.0
    assert s["truth"]["all"]["median_magnitude_ratio"] == pytest.approx(1.0, abs=0.05)
    # The estimators the core has are scored on the same frames (what limits the pull): the
    # simulated sensors' own force models read the pull far better than Eq. 5 does.
    assert s["eq5"]["all"]["frames"] == s["fitted"]["all"]["frames"] == s["truth"]["all"]["frames"]
    assert s["fitted"]["all"]["median_angle_deg"] < 0.5 * s["eq5"]["all"]["median_angle_deg"]
    # Their uncertainty, fitted by maximum likelihood, covers the truth as a 95 % ellipsoid
    # should, where the real-data defaults claim too little.
    sig = fit_sigmas([got])
    assert all(np.isfinite(v) and v > 0 for v in sig)
    est, cov = fitted_pulls(got, sig)
    err = est - got["receiver_B"][np.linalg.norm(got["receiver_B"], axis=1) >= 1.0]
    inside = np.mean(np.einsum("ti,tij,tj->t", err, np.linalg.inv(cov), err) <= CHI2_3_95)
    assert 0.85 <= inside <= 1.0
