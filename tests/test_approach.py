"""The approach: the object carried to the person, the handover armed at the stop."""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import RESULTS_MODEL
from letgo.sim.approach import PEAK_ACCELERATION_FACTOR, ApproachPath
from letgo.sim.scenario import Approach, ScenarioError, parse_scenario

G = np.array([0.0, 0.0, -9.81])


def test_the_path_accelerates_stops_and_leaves_the_weight_turned() -> None:
    path = ApproachPath(Approach(duration=1.0, displacement=[0.5, 0, 0], turn_deg=[0, 30, 0]), G)
    peak = max(np.linalg.norm(path.acceleration_mps2(t)) for t in np.linspace(0, 1, 1001))
    assert peak == pytest.approx(PEAK_ACCELERATION_FACTOR * 0.5, rel=1e-3)  # 2.9 m/s^2
    assert path.gravity(-1.0) == pytest.approx(G)  # before: the calibration's gravity
    end = path.gravity(5.0)
    assert np.linalg.norm(end) == pytest.approx(9.81)
    assert math.degrees(math.acos(end @ G / 9.81**2)) == pytest.approx(30.0)  # turned in hand
    assert np.linalg.norm(path.gravity(0.2) - G) > 1.0  # the robot's own acceleration


def test_the_receiver_waits_for_the_stop() -> None:
    pull = {"kind": "pull", "direction": "back", "magnitude": 3.0, "onset": 0.5, "duration": 1}
    with pytest.raises(ScenarioError, match="approach has stopped"):
        parse_scenario({"seed": 0, "trials": [{"object": {"shape": "cube", "mass": 0.05},
                        "approach": {"duration": 1.0}, "perturbations": [pull]}]})  # fmt: skip


def test_nothing_releases_before_the_stop_and_the_pull_after_it_is_handed_over() -> None:
    from letgo.core.classifier import GaussianDirectionClassifier
    from letgo.core.controller import ControllerConfig
    from letgo.sim.handover import run_trial

    pull = {"kind": "pull", "direction": "back", "magnitude": 3.0, "onset": 2.0,
            "duration": 1.5, "rise": 0.3}  # fmt: skip
    # A sharp 0.5 m move forward and a 20 degree tilt: up to 3.6 m/s^2, the weight turned.
    approach = {"duration": 0.9, "displacement": [0.5, 0.0, 0.0], "turn_deg": [20.0, 0, 0]}
    sc = parse_scenario({"seed": 4, "trials": [{
        "label": "approach", "object": {"shape": "cube", "mass": 0.06}, "grasp_force": 2.0,
        "approach": approach, "perturbations": [{**pull, "direction": "back"}]}]})  # fmt: skip
    model = GaussianDirectionClassifier.load(RESULTS_MODEL)
    # A controller that would release on any back pull at once: still nothing before the stop.
    eager = ControllerConfig(t_th_s=0.0).for_model(model)
    early = run_trial(sc.trials[0], 0, 4, model, eager)
    assert early.release_time is None or early.release_time >= 0.9
    r = run_trial(sc.trials[0], 0, 4, model, ControllerConfig().for_model(model))
    assert not r.dropped and r.taken and r.release_time > 2.0


def test_the_handover_takes_its_rest_where_the_arm_stopped() -> None:
    """A 30 degree turn moves a 0.2 kg cube's weight by ``2 W sin(15 deg)``, 1.0 N, in the
    base frame. Against the calibration's rest the features read that offset; from where
    the arm stopped (HandoverController.arm) they do not, and the backward pull after it is
    handed over."""
    from letgo.core.classifier import GaussianDirectionClassifier
    from letgo.core.controller import ControllerConfig
    from letgo.sim.handover import run_trial

    mass_kg, turn_deg = 0.2, 30.0
    approach = {"duration": 1.0, "displacement": [0.2, 0.0, 0.0], "turn_deg": [0, turn_deg, 0]}
    pull = {"kind": "pull", "direction": "back", "magnitude": 3.0, "onset": 2.2,
            "duration": 1.5, "rise": 0.4}  # fmt: skip
    sc = parse_scenario({"seed": 7, "trials": [{
        "label": "approach", "object": {"shape": "cube", "mass": mass_kg},
        "approach": approach, "perturbations": [pull]}]})  # fmt: skip
    model = GaussianDirectionClassifier.load(RESULTS_MODEL)
    offsets = {}
    for rest in (0.1, None):
        cfg = ControllerConfig(arm_rest_s=rest).for_model(model)
        steps: list = []
        r = run_trial(sc.trials[0], 0, 7, model, cfg, on_frame=steps.append)
        before = [s for s in steps if 1.6 <= s.timestamp_s < 2.2]
        offsets[rest] = max(float(np.linalg.norm(s.features[:3])) for s in before)
        if rest is not None:
            assert not r.dropped and r.taken and r.release_time > 2.2
            armed = [s for s in steps if 1.0 <= s.timestamp_s < 1.1]
            assert not any(s.classified for s in armed)  # nothing decided before the rest
    turned_N = 2 * mass_kg * 9.81 * math.sin(math.radians(turn_deg) / 2)
    assert offsets[None] == pytest.approx(turned_N, rel=0.3)
    assert offsets[0.1] < 0.2 * offsets[None]
