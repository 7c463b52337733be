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
