"""The pull pipeline in simulation (letgo ... --pull): each simulated BioTAC's own learnt 3-D
force and the load-force features, trained on the cube, handing over a cylinder."""

from __future__ import annotations

from pathlib import Path

from letgo.cli import _config, build_parser, main
from letgo.core.classifier import GaussianDirectionClassifier
from letgo.core.force_model import FingertipForceModels, load_force_models
from letgo.sim.handover import run_trial
from letgo.sim.scenario import parse_scenario
from letgo.sim.sensor_fit import SIMULATED_FORCE_MODELS


def test_the_shipped_simulated_sensor_models_are_one_per_finger() -> None:
    models = load_force_models(SIMULATED_FORCE_MODELS)
    assert isinstance(models, FingertipForceModels)
    assert all("simulated" in m.meta["fitted_on"] for m in models.models)


def test_train_with_pull_then_hand_over_a_cylinder_and_hold_a_push(tmp_path: Path) -> None:
    model_path = tmp_path / "model.json"
    args = ["train", "--pull", "--per-class", "3", "--seed", "4", "--workers", "2"]
    assert main([*args, "--out", str(model_path)]) == 0
    model = GaussianDirectionClassifier.load(model_path)
    config = _config(build_parser().parse_args([*args, "--out", "x"])).for_model(model)
    assert config.feature_set == "load" and config.force_estimator == "learnt"
    assert "relax" in config.locked_directions()  # the end of a push locks its episode
    # At 2.5 N (grasp_force): the grip's 2 N floor leaves this cylinder's 4 N pull held.
    sc = parse_scenario({"seed": 5, "trials": [
        {"name": "pull", "label": "back", "object": {"shape": "cylinder", "mass": 0.1},
         "grasp_force": 2.5,
         "perturbations": [{"kind": "pull", "direction": "back", "magnitude": 4.0,
                            "onset": 0.5, "duration": 1.5, "rise": 0.3}]},
        {"name": "push", "label": "front", "object": {"shape": "cylinder", "mass": 0.1},
         "grasp_force": 2.5,
         "perturbations": [{"kind": "pull", "direction": "front", "magnitude": 4.0,
                            "onset": 0.5, "duration": 1.5, "rise": 0.3}]},
    ]})  # fmt: skip
    pull = run_trial(sc.trials[0], 0, 11, model, config)
    assert pull.released and pull.taken and not pull.dropped
    push = run_trial(sc.trials[1], 1, 12, model, config)
    assert not push.released and not push.dropped
