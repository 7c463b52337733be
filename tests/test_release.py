"""Algorithm 1, lines 16-21: the t_th rule, exact in time."""

import numpy as np
import pytest

from letgo.core.release import ReleaseRule


def test_fires_at_t_star_plus_t_th_and_not_one_frame_before() -> None:
    rule = ReleaseRule("back", 0.25)
    t_star = 1.2345
    times = t_star + np.arange(0, 40) * 0.01  # 100 Hz grid with float rounding
    fired_at = None
    for t in times:
        if rule.update(float(t), "back"):
            fired_at = float(t)
            break
    assert fired_at == pytest.approx(t_star + 0.25, abs=1e-9)
    assert rule.release_time_s == fired_at


def test_uses_timestamps_not_frame_counts() -> None:
    rule = ReleaseRule("back", 0.25)
    assert not rule.update(0.0, "back")
    assert not rule.update(0.2, "back")  # two frames, 0.2 s apart
    assert rule.update(0.25, "back")  # third frame: 0.25 s after t*


def test_a_change_of_direction_restarts_the_clock() -> None:
    rule = ReleaseRule("back", 0.25)
    rule.update(0.0, "back")
    rule.update(0.2, "up")
    assert not rule.update(0.3, "back")  # t* = 0.3 now
    assert not rule.update(0.54, "back")
    assert rule.update(0.55, "back")


def test_only_the_target_direction_releases_and_release_latches() -> None:
    rule = ReleaseRule("back", 0.1)
    for k in range(100):
        assert not rule.update(k * 0.01, "front")
    rule.reset()
    rule.update(0.0, "back")
    assert rule.update(0.1, "back")
    assert rule.update(0.2, "front")  # still released
    rule.reset()
    assert not rule.released


def test_new_episode_restarts_the_clock() -> None:
    """Read literally, Algorithm 1 would keep t* from an earlier episode."""
    rule = ReleaseRule("back", 0.25)
    rule.update(0.0, "back")
    rule.new_episode()
    assert not rule.update(5.0, "back")  # not 5 s of 'back': a fresh start
    assert rule.update(5.25, "back")


def test_t_th_zero_is_a_single_estimate() -> None:
    assert ReleaseRule("back", 0.0).update(3.0, "back")
    with pytest.raises(ValueError):
        ReleaseRule("back", -0.1)
