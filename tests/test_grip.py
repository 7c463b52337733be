"""The squeeze from the load (letgo.core.grip) and the simulated robot's grasp that uses it."""

from __future__ import annotations

import pytest

from letgo.core.grip import STANDARD_GRAVITY_M_PER_S2, FrictionGrip


def test_the_squeeze_carries_the_load_with_the_margin() -> None:
    grip = FrictionGrip(friction_coefficient=0.5, margin=1.5, min_squeeze_N=1.0)
    weight = 0.5 * STANDARD_GRAVITY_M_PER_S2
    s = grip.squeeze_N(weight)
    assert grip.capacity_N(s) == pytest.approx(1.5 * weight)
    assert s == pytest.approx(1.5 * weight / (3 * 0.5))
    assert grip.squeeze_N(0.0) == 1.0  # never below the least squeeze
    assert grip.squeeze_N(2 * weight) > s  # more load, more squeeze


@pytest.mark.parametrize(
    "kwargs",
    [{"friction_coefficient": 0.0}, {"margin": 0.9}, {"min_squeeze_N": float("nan")},
     {"n_contacts": 1}],
)  # fmt: skip
def test_a_grip_that_cannot_hold_is_refused(kwargs: dict) -> None:
    with pytest.raises(ValueError):
        FrictionGrip(**kwargs)


def test_a_bad_load_is_refused() -> None:
    for bad in (float("nan"), -1.0, float("inf")):
        with pytest.raises(ValueError):
            FrictionGrip().squeeze_N(bad)


def test_the_simulated_grasp_squeezes_for_the_weight_unless_told() -> None:
    from letgo.sim.handover import SimConfig, grasp_force_N
    from letgo.sim.scenario import parse_scenario

    def trial(mass: float, grasp_force: float | None = None):
        t = {"name": "t", "object": {"shape": "cube", "mass": mass},
             "perturbations": [{"kind": "hold", "magnitude": 0.3, "onset": 0.5,
                               "duration": 1.0}]}  # fmt: skip
        if grasp_force is not None:
            t["grasp_force"] = grasp_force
        return parse_scenario({"seed": 0, "trials": [t]}).trials[0]

    grip = SimConfig().grip
    heavy, light = grasp_force_N(trial(0.5)), grasp_force_N(trial(0.05))
    assert heavy == pytest.approx(grip.squeeze_N(0.5 * STANDARD_GRAVITY_M_PER_S2))
    assert light == grip.min_squeeze_N < heavy
    assert grip == FrictionGrip()  # the robot's grasp is the documented default: 3 N at least
    assert (grip.margin, grip.min_squeeze_N, grip.friction_coefficient) == (1.5, 3.0, 0.5)
    assert grasp_force_N(trial(0.5, grasp_force=2.0)) == 2.0  # an explicit override


def test_opposition_is_the_thumbs_angle_from_opposing_the_fingers() -> None:
    import math

    from letgo.core.grip import opposition_deg

    fingers = [[0.0, 0.0, 1.0], [0.1, 0.0, 1.0]]
    assert opposition_deg([[0.0, 0.0, -2.0], *fingers]) == pytest.approx(2.86, abs=0.01)
    assert opposition_deg([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]]) == 90.0
    assert opposition_deg([[0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]]) == 180.0
    assert math.isnan(opposition_deg([[0.0, 0.0, 0.0], *fingers]))  # no thumb normal
    with pytest.raises(ValueError, match="3, 3"):
        opposition_deg([[0.0, 0.0, 1.0]])


TIPS_B_M = [[0.0, 0.0, -0.025], [0.011, 0.0, 0.025], [-0.011, 0.0, 0.025]]
"""A pinch's fingertips (m): the thumb under a 50 mm wide object, the fingers above it."""


def _torque(tips, forces):
    import numpy as np

    tips = np.asarray(tips)
    return np.cross(tips - tips.mean(axis=0), forces).sum(axis=0)


def test_squeeze_directions_only_squeeze() -> None:
    import numpy as np

    from letgo.core.grip import squeeze_directions

    D = squeeze_directions(TIPS_B_M)
    assert np.allclose(D.sum(axis=0), 0.0)  # no net force
    assert np.allclose(_torque(TIPS_B_M, D), 0.0)  # no net torque
    assert np.linalg.norm(D, axis=1).mean() == pytest.approx(1.0)
    assert D[0, 2] > 0 and D[1, 2] < 0  # the thumb pushes up into the object, a finger down
    for bad in ([[0.0, 0.0, 0.0]] * 3, [[np.nan, 0.0, 0.0], *TIPS_B_M[1:]]):
        with pytest.raises(ValueError, match="fingertip"):
            squeeze_directions(bad)


def test_the_following_squeeze_keeps_its_size_and_the_net_force() -> None:
    import numpy as np

    from letgo.core.grip import FollowingSqueeze, squeeze_directions

    weight_support = np.array([[0.0, 0.4, 0.0]] * 3)  # fixed in the base frame, like gravity
    F = 2.0 * squeeze_directions(TIPS_B_M) + weight_support
    follow = FollowingSqueeze.from_reference(F, TIPS_B_M)
    assert follow.squeeze_N == pytest.approx(2.0)  # the support projects to nothing
    assert np.allclose(follow.reference(np.asarray(TIPS_B_M)), F)  # seamless at calibration
    # The object turned 20 degrees in the pinch about the y axis.
    c, s = np.cos(0.35), np.sin(0.35)
    turned = np.asarray(TIPS_B_M) @ np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]])
    ref = follow.reference(turned)
    assert np.allclose(ref.sum(axis=0), F.sum(axis=0))  # the same net force on the object
    assert np.allclose(_torque(turned, ref - weight_support), 0.0)  # the squeeze turns nothing
    fixed_torque = _torque(turned, F - weight_support)  # what the fixed reference does
    assert np.linalg.norm(fixed_torque) > 0.01
    with pytest.raises(ValueError, match="finite"):
        FollowingSqueeze.from_reference(np.full((3, 3), np.nan), TIPS_B_M)


@pytest.mark.parametrize(
    ("shape", "mass_kg", "friction"),
    [("cube", 0.5, 0.6), ("cylinder", 0.35, 1.2), ("triangular_prism", 0.5, 0.6)],
)
def test_the_simulated_grasp_holds_heavy_objects_through_calibration(
    shape: str, mass_kg: float, friction: float
) -> None:
    """The robot's grasp before the handover (settling and 5 s of calibration) holds objects
    that fell out of it while it held fixed efforts: its squeeze follows the fingertips."""
    from letgo.sim.handover import HandoverSim
    from letgo.sim.scenario import parse_scenario

    t = {
        "name": "t",
        "object": {"shape": shape, "mass": mass_kg, "friction": friction},
        "perturbations": [{"kind": "hold", "magnitude": 0.3, "onset": 0.5, "duration": 1.0}],
    }
    trial = parse_scenario({"seed": 0, "trials": [t]}).trials[0]
    sim = HandoverSim(trial, 3)
    for _ in sim.hold_grasp():
        pass
    assert sim.object_height_drop_m() < 0.005  # m: it sank at most 5 mm
