"""The grip reflex (ControllerConfig.impact_rate_N_per_s), in the simulator with real physics:
a bump raises the squeeze for impact_hold_s, a receiver's pull never does."""

from __future__ import annotations

import numpy as np

from letgo.core.controller import ControllerConfig
from letgo.sim.handover import run_trial
from letgo.sim.scenario import parse_scenario


def _trial(perturbation: dict):
    sc = parse_scenario(
        {
            "seed": 3,
            "trials": [
                {"object": {"shape": "cube", "mass": 0.06}, "perturbations": [perturbation]}
            ],
        }
    )
    return sc.trials[0]


def _efforts(trial, **changes) -> tuple[np.ndarray, np.ndarray]:
    r = run_trial(trial, 0, 7, None, ControllerConfig(**changes))
    _efforts.struck = np.asarray(r.series["struck"])  # type: ignore[attr-defined]
    return np.asarray(r.series["t"]), np.abs(np.asarray(r.series["efforts_Nm"])).sum(axis=1)


def test_a_bump_raises_the_squeeze_for_the_hold_time_and_a_pull_does_not() -> None:
    bump = _trial({"kind": "impulse", "direction": "back", "magnitude": 6.0, "onset": 0.5,
                   "duration": 0.02, "rise": 0.0})  # fmt: skip
    t, off = _efforts(bump, impact_rate_N_per_s=None)
    assert not _efforts.struck.any()  # type: ignore[attr-defined]
    _, on = _efforts(bump, impact_grip_gain=0.5, impact_hold_s=0.3)  # the default rate: 80 N/s
    struck = _efforts.struck  # type: ignore[attr-defined]
    assert struck.any() and not struck[t < 0.5].any() and not struck[t > 1.0].any()
    # One reflex, never triggered again by its own squeeze: a single run of at most the hold.
    starts, ends = np.flatnonzero(np.diff(np.r_[0, struck.astype(int), 0])).reshape(-1, 2).T
    assert len(starts) == 1 and t[ends[0] - 1] - t[starts[0]] <= 0.3 + 1e-9
    before = t < 0.5
    np.testing.assert_array_equal(on[before], off[before])  # identical until the bump
    ratio = on / off
    early, late = (t > 0.52) & (t < 0.6), (t > 0.7) & (t < 0.8)
    assert np.median(ratio[early]) > 1.25  # close to 1 + gain at first ...
    assert 1.0 < np.median(ratio[late]) < np.median(ratio[early])  # ... then fading out
    after = t > 1.2  # the reflex has let go again: the squeeze is back to the calibrated one
    assert abs(np.median(on[after] / off[after]) - 1.0) < 0.05

    pull = _trial({"kind": "pull", "direction": "back", "magnitude": 3.0, "onset": 0.5,
                   "duration": 1.6, "rise": 0.3})  # fmt: skip
    _, off = _efforts(pull, impact_rate_N_per_s=None)
    _, on = _efforts(pull)
    np.testing.assert_array_equal(on, off)  # never triggered: bit-identical efforts
    assert not _efforts.struck.any()  # type: ignore[attr-defined]
    assert ControllerConfig().impact_rate_N_per_s == 80.0
    assert ControllerConfig.paper().impact_rate_N_per_s is None


def test_the_reflex_holds_a_down_bump_beyond_the_grasps_friction() -> None:
    """A 7.5 N, 20 ms bump downwards on the cylinder squeezed with 1.9 N per finger: 1.3 times
    what friction holds (3 mu s = 5.7 N), the kind of bump behind every drop of the campaigns
    (docs/design.md). Without the reflex the cylinder falls; the default reflex (2.5 times
    the squeeze on the first frame of the impact, fading out over 0.15 s) keeps it. On an
    exact hand: with the default sensor errors (hand_errors) it fell on both seeds."""
    down = {"kind": "impulse", "direction": "down", "magnitude": 7.5, "onset": 0.5,
            "duration": 0.02, "rise": 0.0}  # fmt: skip
    cylinder = {"shape": "cylinder", "mass": 0.078}
    trial = {"object": cylinder, "grasp_force": 1.9, "perturbations": [down], "hand_errors": False}
    bump = parse_scenario({"seed": 5, "trials": [trial]}).trials[0]
    for seed in (0, 1):
        assert run_trial(bump, 0, seed, None, ControllerConfig(impact_rate_N_per_s=None)).dropped
        assert not run_trial(bump, 0, seed, None, ControllerConfig()).dropped
