"""Eq. 6: load-force change detection."""

import numpy as np
import pytest

from letgo.core.events import (
    LoadForceChangeDetector,
    LoadRampDetector,
    half_window_differences,
    steady_state_covariance,
)
from letgo.core.window import TimeWindow


def test_window_is_time_based_and_splits_in_equal_halves() -> None:
    w = TimeWindow(0.05, (1,))
    for k in range(10):
        w.push(k * 0.01, np.array([float(k)]))
    # 0.05 s at 100 Hz: samples 4..9 (t - t_i <= 0.05), two equal halves of 3.
    np.testing.assert_array_equal(w.values()[:, 0], [4, 5, 6, 7, 8, 9])
    old, new = w.half_means()
    assert old[0] == pytest.approx(5.0) and new[0] == pytest.approx(8.0)
    w.push(0.095, np.array([9.5]))  # an odd count: the middle sample belongs to neither half
    np.testing.assert_array_equal(w.values()[:, 0], [5, 6, 7, 8, 9, 9.5])
    # A gap empties the window instead of stretching it.
    w.push(1.0, np.array([42.0]))
    assert len(w) == 1


def test_window_wraps_its_ring_buffer() -> None:
    w = TimeWindow(0.05, (2,), capacity=8)
    for k in range(100):
        w.push(k * 0.01, np.array([k, -k], dtype=float))
    np.testing.assert_array_equal(w.values()[:, 0], [94, 95, 96, 97, 98, 99])


def test_change_is_mahalanobis_of_half_means() -> None:
    cov = np.diag([0.01, 0.04, 0.09])
    det = LoadForceChangeDetector(cov, threshold=10.0, window_s=0.04)
    # Step of (0.1, 0.2, 0.3) N between halves: distance 1 + 1 + 1 = 3 per axis-scaled unit.
    for k, f in enumerate([0.0, 0.0, 1.0, 1.0]):
        change = det.update(k * 0.01, np.array([0.1, 0.2, 0.3]) * f)
    assert change == pytest.approx(3.0)
    assert not det.is_event(change)
    assert not det.is_event(float("nan"))
    assert det.is_event(10.0001)


def test_steady_state_noise_gives_chi_square_three_and_a_step_fires() -> None:
    rng = np.random.default_rng(1)
    t = np.arange(0, 5.0, 0.01)
    f = rng.normal(0.0, 0.02, (len(t), 3)) + np.array([0.0, 0.0, -1.0])
    d = half_window_differences(t, f, 0.05)
    cov = steady_state_covariance(d, min_std_N=1e-4)
    det = LoadForceChangeDetector(cov, threshold=16.0)
    changes = np.array([det.update(ti, fi) for ti, fi in zip(t, f, strict=True)])
    changes = changes[np.isfinite(changes)]
    assert 2.0 < changes.mean() < 4.0  # chi-square(3) has mean 3
    assert (changes > 16.0).mean() < 0.01
    # A 1 N pull ramping in 0.2 s (5 N/s, about 7 sigma between the half means) is an event.
    fired = False
    for k in range(20):
        fired |= det.is_event(det.update(5.0 + 0.01 * k, np.array([0.05 * k, 0.0, -1.0])))
    assert fired


def test_covariance_validation() -> None:
    with pytest.raises(ValueError):
        LoadForceChangeDetector(np.zeros((3, 3)), 1.0)
    with pytest.raises(ValueError):
        steady_state_covariance(np.zeros((3, 3)))
    cov = steady_state_covariance(np.zeros((50, 3)), min_std_N=0.01)
    np.testing.assert_allclose(cov, np.eye(3) * 1e-4)


@pytest.mark.parametrize("base_s", [0.0, 1_797_198_439.123457])
def test_window_size_does_not_jitter_with_epoch_timestamps(base_s: float) -> None:
    """A float of seconds since 1970 resolves ~0.2 us; a 100 Hz stream must still keep exactly
    5 samples in a 50 ms window (with a 1 ns tolerance it held 5 or 6 by rounding)."""
    w = TimeWindow(0.05, (1,))
    sizes = set()
    for k in range(2000):
        w.push(base_s + (-6.1 + k * 0.01), np.zeros(1))
        if k >= 5:
            sizes.add(len(w))
    assert sizes == {6}


def test_a_slow_ramp_that_eq6_misses_is_a_ramp_and_rest_noise_is_not() -> None:
    rng = np.random.default_rng(3)
    t = np.arange(0, 5.0, 0.01)
    noise_N = 0.02  # white, per axis
    rest = rng.normal(0.0, noise_N, (len(t), 3)) + np.array([0.0, 0.0, -1.0])
    cov = steady_state_covariance(half_window_differences(t, rest, 0.05), min_std_N=1e-4)
    eq6 = LoadForceChangeDetector(cov, threshold=30.0)
    ramp = LoadRampDetector()
    assert (ramp.window.duration_s, ramp.threshold_N) == (0.2, 0.1)
    assert not any(ramp.update(ti, fi) for ti, fi in zip(t, rest, strict=True))
    # A pull rising at 1.5 N/s: 0.045 N between Eq. 6's half means (2.8 sigma of its rest
    # noise), 0.15 N between the ramp's.
    t_ramp = 5.0 + np.arange(1, 101) * 0.01
    pull = np.outer(1.5 * (t_ramp - 5.0), [0.0, 0.0, 1.0]) + np.array([0.0, 0.0, -1.0])
    pull += rng.normal(0.0, noise_N, pull.shape)
    for ti, fi in zip(t[-30:], rest[-30:], strict=True):
        eq6.update(ti, fi)
    eq6_events = [eq6.is_event(eq6.update(ti, fi)) for ti, fi in zip(t_ramp, pull, strict=True)]
    ramps = [ramp.update(ti, fi) for ti, fi in zip(t_ramp, pull, strict=True)]
    assert sum(eq6_events) < 10 and sum(ramps[20:]) == 80  # every frame once the window fills
    # It ends with the ramp: a held load is no change.
    held = [ramp.update(6.0 + 0.01 * k, pull[-1]) for k in range(1, 31)]
    assert not any(held[20:])
    assert not ramp.update(6.4, np.full(3, np.nan))
    with pytest.raises(ValueError, match="positive"):
        LoadRampDetector(0.2, 0.0)
