"""letgo's default pipeline in simulation: each simulated BioTAC's own learnt 3-D force and the
load-force features, trained on the cube, handing over a cylinder."""

from __future__ import annotations

from pathlib import Path

from letgo.cli import _config, build_parser, main
from letgo.core.classifier import GaussianDirectionClassifier
from letgo.core.force_model import FingertipForceModels, load_force_models
from letgo.sim.biotac_emulator import SIMULATED_FORCE_MODELS
from letgo.sim.handover import run_trial
from letgo.sim.scenario import parse_scenario


def test_the_shipped_simulated_sensor_models_are_one_per_finger() -> None:
    models = load_force_models(SIMULATED_FORCE_MODELS)
    assert isinstance(models, FingertipForceModels)
    assert all("simulated" in m.meta["fitted_on"] for m in models.models)


def test_train_then_hand_over_a_cylinder_and_hold_a_push(tmp_path: Path) -> None:
    model_path = tmp_path / "model.json"
    args = ["train", "--per-class", "3", "--seed", "4", "--workers", "2"]
    assert main([*args, "--out", str(model_path)]) == 0
    model = GaussianDirectionClassifier.load(model_path)
    config = _config(build_parser().parse_args([*args, "--out", "x"])).for_model(model)
    assert config.feature_set == "load_grasp" and config.force_estimator == "learnt"
    assert config.force_model_path is None  # the simulator gives its own sensors' models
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


def test_a_simulated_controller_runs_on_its_sensors_models_and_records_them(
    tmp_path: Path,
) -> None:
    from letgo.core.controller import ControllerConfig
    from letgo.core.force_model import SHIPPED_MODEL, force_models_from_json
    from letgo.io.recording import read_recording
    from letgo.sim.biotac_emulator import simulated_force_models
    from letgo.sim.handover import simulated_controller

    assert simulated_controller().force_models is simulated_force_models()
    assert simulated_controller(config=ControllerConfig(force_estimator="eq5")).force_models is None
    named = simulated_controller(config=ControllerConfig(force_model_path=str(SHIPPED_MODEL)))
    assert named.force_models is not None and not isinstance(
        named.force_models, FingertipForceModels
    )  # a file the configuration names wins: the shipped one is a single model
    from conftest import record_pull

    meta = read_recording(record_pull(tmp_path / "pull.mcap", "back", 3.0)).metadata
    again = force_models_from_json(meta["force_models"])
    assert again.to_json() == simulated_force_models().to_json()
