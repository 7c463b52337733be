"""Scenario files: validation with errors that name the field, and the direction names."""

from pathlib import Path

import numpy as np
import pytest

from letgo.sim.scenario import (
    DIRECTIONS,
    ScenarioError,
    load_scenario,
    parse_scenario,
    resolve,
)

GOOD = {
    "seed": 3,
    "trials": [
        {
            "object": {"shape": "cube", "mass": 0.1},
            "perturbations": [
                {
                    "kind": "pull",
                    "direction": "back",
                    "magnitude": 2.0,
                    "onset": 1.0,
                    "duration": 1.0,
                },
                {
                    "kind": "torque",
                    "axis": "-yaw",
                    "magnitude": 0.02,
                    "onset": 2.5,
                    "duration": 0.5,
                },
                {
                    "kind": "impulse",
                    "direction": [0, 1, 1],
                    "magnitude": 8.0,
                    "onset": 3.5,
                    "duration": 0.02,
                    "rise": 0.0,
                },
            ],
        }
    ],
}


def test_valid_scenario_parses() -> None:
    sc = parse_scenario(GOOD)
    assert sc.seed == 3 and len(sc.trials[0].perturbations) == 3
    np.testing.assert_allclose(resolve("back", DIRECTIONS), [1, 0, 0])
    np.testing.assert_allclose(resolve("-up", DIRECTIONS), [0, 0, -1])
    np.testing.assert_allclose(resolve([0, 3, 4], DIRECTIONS), [0, 0.6, 0.8])


def mutated(path: list, value) -> dict:
    import copy

    d = copy.deepcopy(GOOD)
    node = d
    for key in path[:-1]:
        node = node[key]
    if value is KeyError:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return d


@pytest.mark.parametrize(
    ("path", "value", "message"),
    [
        (
            ["trials", 0, "perturbations", 0, "magnitud"],
            2.0,
            r"perturbations\.0\.magnitud: unknown field",
        ),
        (["colour"], "red", r"colour: unknown field"),
        (["trials", 0, "object", "shape"], "torus", r"object\.shape"),
        (["trials", 0, "object", "mass"], -1.0, r"object\.mass"),
        (
            ["trials", 0, "perturbations", 0, "direction"],
            "sideways",
            r"unknown direction 'sideways'",
        ),
        (["trials", 0, "perturbations", 0, "direction"], KeyError, r"needs a direction"),
        (["trials", 0, "perturbations", 1, "axis"], [0, 0, 0], r"non-zero 3-vector"),
        (["trials", 0, "perturbations", 0, "duration"], 0.0, r"perturbations\.0\.duration"),
        (["trials", 0, "perturbations", 0, "rise"], 5.0, r"rise must not exceed duration"),
        (["trials", 0, "perturbations", 2, "rise"], 0.01, r"an impulse has no rise"),
        (["seed"], KeyError, r"seed: Field required"),
        (["trials"], [], r"trials"),
    ],
)
def test_bad_scenarios_are_refused_naming_the_field(path: list, value, message: str) -> None:
    with pytest.raises(ScenarioError, match=message):
        parse_scenario(mutated(path, value))


def test_an_impulse_needs_no_rise() -> None:
    """docs/scenarios.md writes a bump as ``duration: 0.02`` alone; ``rise: 0.0`` (what
    ``letgo protocol`` writes) is the same pulse."""
    without = parse_scenario(mutated(["trials", 0, "perturbations", 2, "rise"], KeyError))
    assert without == parse_scenario(GOOD)
    assert without.trials[0].perturbations[2].rise == 0.0
    assert without.trials[0].perturbations[0].rise == 0.2  # a pull keeps its default ramp


def test_load_from_yaml(tmp_path: Path) -> None:
    p = tmp_path / "s.yaml"
    p.write_text(
        "seed: 1\ntrials:\n  - object: {shape: cylinder, mass: 0.05}\n"
        "    perturbations:\n      - {kind: hold, magnitude: 0.3, onset: 0.5, duration: 2}\n"
    )
    assert load_scenario(p).trials[0].object.shape == "cylinder"
    p.write_text("seed: [unclosed")
    with pytest.raises(ScenarioError, match="cannot read"):
        load_scenario(p)


def test_example_scenarios_in_the_repo_are_valid() -> None:
    root = Path(__file__).resolve().parents[1] / "scenarios"
    files = sorted(root.glob("*.yaml"))
    assert files, "the repo ships example scenarios"
    for f in files:
        load_scenario(f)


def test_the_grasps_friction_limit_is_three_mu_times_the_squeeze() -> None:
    from letgo.core.grip import FrictionGrip
    from letgo.sim.handover import SimConfig, grasp_force_N, grasp_friction_limit_N

    trial = parse_scenario(GOOD).trials[0]
    default = grasp_force_N(trial)
    assert grasp_friction_limit_N(trial) == pytest.approx(3.0 * 1.0 * default)
    firm = trial.model_copy(
        update={"grasp_force": 2.0, "object": trial.object.model_copy(update={"friction": 0.8})}
    )
    assert grasp_friction_limit_N(firm) == pytest.approx(4.8)
    light = SimConfig(grip=FrictionGrip(margin=1.0, min_squeeze_N=1.0, friction_coefficient=50))
    assert grasp_friction_limit_N(trial, light) == 3.0


def test_the_protocol_covers_five_shapes_masses_friction_and_insisting_receivers() -> None:
    from letgo.sim.protocol import FRICTION_RANGE, MASS_RANGE_KG, protocol_scenario
    from letgo.sim.scenario import SHAPES

    sc = protocol_scenario(1, SHAPES, 4)
    assert {t.object.shape for t in sc.trials} == set(SHAPES)
    masses = [t.object.mass for t in sc.trials]
    friction = [t.object.friction for t in sc.trials]
    assert MASS_RANGE_KG[0] <= min(masses) < 0.1 and 0.45 < max(masses) <= MASS_RANGE_KG[1]
    assert FRICTION_RANGE[0] <= min(friction) < 0.6 and 1.4 < max(friction) <= FRICTION_RANGE[1]
    insist = [t for t in sc.trials if t.perturbations[0].kind == "insist"]
    assert len(insist) == 4 * len(SHAPES) and all(t.label == "back" for t in insist)
    assert len(sc.trials) == len(SHAPES) * (9 * 4 + 20)  # approaches too
