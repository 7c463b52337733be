"""Training a direction model from simulated trials, the way the paper trained on the real hand
(Sect. 3): the cube only, 5 to 10 trials per class; for the directional classes the feature
vectors of the frames the classifier would update on while the receiver acts (those where
the load-force change exceeds the threshold, and by default every frame of their episode:
``ControllerConfig.classify_on``), for the joint grasp every frame of the steady hold (sampled
at a fixed rate, not by the event detector). The model is fitted with the configuration's
``covariance_pooling`` and ``covariance_regularization`` and records the mean direction of
the back pulls' load change (:func:`pull_direction`) for ``release_max_angle_deg``.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

import letgo
from letgo.core.classifier import DEFAULT_CLASSES, GaussianDirectionClassifier
from letgo.core.controller import (
    PULL_DIRECTION_KEY,
    ControllerConfig,
    StepResult,
)
from letgo.core.features import FEATURE_SETS
from letgo.execution import Executor, Progress, map_trials
from letgo.sim.handover import Arming, SimConfig, TrialResult, run_trial, simulated_controller
from letgo.sim.scenario import Scenario, Trial, parse_scenario

DIRECTIONAL = ("back", "front", "up", "down")
TRAINING_SET_VERSION = 4
"""Bumped whenever :func:`training_scenario` or the labelling changes (the cache key)."""
RELAX = "relax"
"""Beyond the paper's five events: the receiver letting go of a pull. While the forces swing
back towards rest they pass through the opposite direction (the end of a forward push looks
like the start of a backward pull), so these frames get a class of their own."""
TRAINING_CLASSES = (*DEFAULT_CLASSES, RELAX)


def training_scenario(seed: int = 0, trials_per_class: int = 8, shape: str = "cube") -> Scenario:
    """Labelled training trials: pulls of 1-5 N in each direction with varied rise, length
    and off-axis angle (up to 20 degrees), and steady joint grasps with small random forces,
    each with its own grasp force (1.7-2.3 N) and sensor noise (0.5-2x): the paper's grasps,
    too, "had slightly different configurations of grasp forces" (Sect. 3)."""
    rng = np.random.default_rng(seed)
    trials: list[dict[str, Any]] = []
    for k in range(trials_per_class):
        for cls in DEFAULT_CLASSES:
            obj = {"shape": shape, "mass": float(rng.uniform(0.04, 0.1))}
            if cls == "joint_grasp":
                p = {
                    "kind": "hold",
                    "magnitude": float(rng.uniform(0.2, 0.5)),
                    "onset": 0.5,
                    "duration": 3.0,
                    "rise": 0.3,
                    "tremor": float(rng.uniform(0.02, 0.08)),
                }
            else:
                rise = float(rng.uniform(0.2, 0.8))
                p = {"kind": "pull", "direction": cls, "magnitude": float(rng.uniform(1.0, 5.0)),
                     "onset": 0.5, "duration": rise + float(rng.uniform(0.8, 1.5)), "rise": rise,
                     "off_axis_deg": float(rng.uniform(0.0, 20.0)),
                     "tremor": float(rng.uniform(0.0, 0.08))}  # fmt: skip
            trials.append({"name": f"train-{cls}-{k}", "label": cls, "object": obj,
                           "grasp_force": float(rng.uniform(1.7, 2.3)),
                           "sensor_noise": float(rng.uniform(0.5, 2.0)),
                           "perturbations": [p]})  # fmt: skip
    return parse_scenario({"seed": seed, "trials": trials})


RELAX_TAIL_S = 0.3
"""After a pull's ramp-down ends, the grasp keeps settling for about this long."""


def training_samples(
    trial: Trial, result: TrialResult | Sequence[StepResult], relax: bool = True
) -> tuple[NDArray[np.float64], list[str]]:
    """Feature vectors of one training trial and their labels (see the module docstring).

    A pull's frames count from its onset until its ramp-down begins: while the receiver lets
    go, the forces still lean the pull's way but move back, and labelling those frames as the
    pull would teach the model to release as the receiver stops pulling (found in simulation:
    a back pull's release phase was classified ``back`` and the object dropped)."""
    label = trial.label
    if label is None:
        raise ValueError(f"training trial {trial.name!r} has no label")
    steps = result.steps if isinstance(result, TrialResult) else result
    X, y = [], []
    for p in trial.perturbations:
        for r in steps:
            t = r.timestamp_s
            if label == "joint_grasp":
                if p.onset + p.rise <= t < p.end - p.rise:
                    X.append(r.features)
                    y.append(label)
            elif r.classified and p.onset <= t < p.end - p.rise:
                X.append(r.features)
                y.append(label)
            elif relax and r.classified and p.end - p.rise <= t < p.end + RELAX_TAIL_S:
                X.append(r.features)
                y.append(RELAX)
    if not X:  # no samples (e.g. a grasp that lost the object at calibration: no steps)
        return np.empty((0, len(steps[0].features) if steps else 0)), y
    return np.array(X), y


def fit_model(
    ccfg: ControllerConfig, X: NDArray[np.float64], y: Sequence[str]
) -> GaussianDirectionClassifier:
    """Fit the classifier of ``ccfg`` on training samples."""
    return _classifier(ccfg).fit(X, y)


def _classifier(ccfg: ControllerConfig) -> GaussianDirectionClassifier:
    """An unfitted classifier for the features and fitting choices of ``ccfg``."""
    return GaussianDirectionClassifier(
        TRAINING_CLASSES if ccfg.training_relax_class else DEFAULT_CLASSES,
        regularization=ccfg.covariance_regularization,
        feature_names=FEATURE_SETS[ccfg.feature_set],
        pooling=ccfg.covariance_pooling,
    )


def pull_vectors(
    trial: Trial, steps: Sequence[StepResult], ccfg: ControllerConfig
) -> list[NDArray[np.float64]]:
    """The load-force changes since their episode began (``StepResult.pull_B_N``, newtons) on
    the frames of a pull of the release direction that :func:`training_samples` labels with
    it and that pass the ``min_pull_N`` gate: what :func:`pull_direction` averages."""
    if trial.label != ccfg.release_direction:
        return []
    out = []
    for p in trial.perturbations:
        for r in steps:
            if (
                r.classified
                and p.onset <= r.timestamp_s < p.end - p.rise
                and r.pull_B_N is not None
                and r.pull_N >= max(ccfg.min_pull_N, 1e-9)
            ):
                out.append(r.pull_B_N / r.pull_N)
    return out


def pull_direction(vectors: Sequence[NDArray[np.float64]]) -> list[float] | None:
    """Beyond the paper: the mean direction (unit, base frame) in which the release
    direction's training pulls moved the load force: ``ControllerConfig.release_max_angle_deg``
    gates releases on it. None without any such frame."""
    if not len(vectors):
        return None
    m = np.mean(vectors, axis=0)
    n = float(np.linalg.norm(m))
    return None if n == 0.0 else (m / n).tolist()


def _run_one(
    args: tuple[Trial, int, int, ControllerConfig, SimConfig],
) -> tuple[NDArray, list[str], list[NDArray]]:
    trial, index, seed, ccfg, scfg = args
    result = run_trial(trial, index, seed, None, ccfg, scfg)
    samples = training_samples(trial, result, ccfg.training_relax_class)
    return (*samples, pull_vectors(trial, result.steps, ccfg))


def train_model(
    scenario: Scenario,
    controller_config: ControllerConfig | None = None,
    sim_config: SimConfig | None = None,
    executor: Executor | None = None,
    progress: Progress | None = None,
) -> GaussianDirectionClassifier:
    """Simulate the labelled trials with the core in the loop (no model: it holds and never
    releases) and fit the Gaussians."""
    ccfg = controller_config or ControllerConfig()
    scfg = sim_config or SimConfig()
    seeds = np.random.SeedSequence(scenario.seed).generate_state(len(scenario.trials))
    jobs = [
        (t, i, int(s), ccfg, scfg)
        for i, (t, s) in enumerate(zip(scenario.trials, seeds, strict=True))
    ]
    parts = map_trials(_run_one, jobs, executor, progress)
    # Trials without samples (their grasp lost the object before calibration ended) add none.
    y = [label for p in parts for label in p[1]]
    if not y:
        raise ValueError("no training samples: no trial's grasp held its object and was pulled")
    X = np.concatenate([p[0] for p in parts if p[1]])
    model = fit_model(ccfg, X, y)
    direction = pull_direction([v for p in parts for v in p[2]])
    model.metadata = {
        "letgo_version": letgo.__version__,
        "trained_on": sorted({t.object.shape for t in scenario.trials}),
        "training_seed": scenario.seed,
        "n_trials": len(scenario.trials),
        "n_samples_per_class": dict(zip(model.classes, model.n_samples_.tolist(), strict=True)),  # type: ignore[union-attr]
        "controller_config": asdict(ccfg),
        "sim_config": asdict(scfg),
    }
    if direction is not None:
        model.metadata[PULL_DIRECTION_KEY] = direction
    return model


def cache_dir() -> Path:
    base = os.environ.get("LETGO_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME", os.path.expanduser("~/.cache")), "letgo"
    )
    return Path(base)


def _code_digest() -> str:
    """Hash of letgo's own source and data: a change to the pipeline retrains the cached model
    (a version number alone missed a change of the window's semantics)."""
    root = Path(letgo.__file__).parent
    h = hashlib.sha256()
    for path in sorted([*root.rglob("*.py"), *root.rglob("*.json")]):
        h.update(path.relative_to(root).as_posix().encode())
        h.update(path.read_bytes())
    return h.hexdigest()[:16]


def default_model_path(trials_per_class: int, seed: int, ccfg: ControllerConfig) -> Path:
    """Cache path keyed by everything the model depends on: settings and code."""
    key = json.dumps(
        {
            "v": letgo.__version__,
            "code": _code_digest(),
            "set": TRAINING_SET_VERSION,
            "n": trials_per_class,
            "seed": seed,
            "cfg": asdict(ccfg),
        },
        sort_keys=True,
    )
    digest = hashlib.sha256(key.encode()).hexdigest()[:12]
    return cache_dir() / f"default-model-{digest}.json"


# -- datasets of recordings ------------------------------------------------------------------
DATASET_INDEX = "dataset.json"


def recording_name(index: int) -> str:
    """The file of trial ``index`` in a folder of recordings (``letgo collect``, ``simulate``)."""
    return f"trial-{index:05d}.mcap"


def _collect_one(args: tuple[Trial, int, int, str, ControllerConfig, SimConfig]) -> dict[str, Any]:
    from letgo.io.recording import RecordingWriter

    trial, index, seed, path, ccfg, scfg = args
    row = {"file": Path(path).name, "trial": index, "name": trial.name, "label": trial.label,
           "object": trial.object.shape}  # fmt: skip
    try:
        with RecordingWriter(path, {"dataset": "letgo collect"}) as rec:
            result = run_trial(trial, index, seed, None, ccfg, scfg, recorder=rec)
    except Exception:  # written down, and the campaign goes on (letgo collect exits 1)
        import traceback

        return {**row, "dropped": False, "held_at_calibration": False,
                "error": traceback.format_exc()}  # fmt: skip
    return {**row, "dropped": result.dropped, "held_at_calibration": result.held_at_calibration}


def collect_dataset(
    scenario: Scenario,
    out_dir: Path,
    controller_config: ControllerConfig | None = None,
    sim_config: SimConfig | None = None,
    executor: Executor | None = None,
    progress: Progress | None = None,
) -> Path:
    """Simulate every trial with the core in the loop and no model (as the paper collected
    training data: effort controller on, no classifier) and record each to one MCAP file;
    ``dataset.json`` indexes them with their labels and records the controller settings
    they were collected with (the efforts, and so the physics, depend on some of them)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    ccfg = controller_config or ControllerConfig()
    scfg = sim_config or SimConfig()
    seeds = np.random.SeedSequence(scenario.seed).generate_state(len(scenario.trials))
    target = out_dir.resolve()  # the jobs may run in processes with another working directory
    jobs = [
        (t, i, int(s), str(target / recording_name(i)), ccfg, scfg)
        for i, (t, s) in enumerate(zip(scenario.trials, seeds, strict=True))
    ]
    rows = map_trials(_collect_one, jobs, executor, progress)
    index = out_dir / DATASET_INDEX
    index.write_text(
        json.dumps(
            {"seed": scenario.seed, "controller_config": asdict(ccfg), "trials": rows}, indent=1
        )
    )
    return index


def replay_steps(
    path: Path,
    controller_config: ControllerConfig | None = None,
    model: GaussianDirectionClassifier | None = None,
) -> tuple[Trial, list[StepResult]]:
    """Replay a recording through the core as it ran: tare on its tare frames, calibrate on
    its calibration frames with the recorded hold efforts, then step on every handover frame
    (with ``model``, or none as the training data were collected)."""
    from letgo.io.recording import phases, read_recording

    rec = read_recording(path)
    meta = rec.metadata
    trial = Trial.model_validate(meta["trial"])
    arming = Arming(trial, controller_config)  # armed when its approach stops, as it ran
    ctl = simulated_controller(model, arming.initial())
    tare, calib, handover = phases(rec.frames, meta["tare_end_s"], meta["calibration_start_s"])
    ctl.tare(tare)
    ctl.calibrate(calib, hold_efforts_Nm=np.asarray(meta["hold_efforts_Nm"]))
    steps = []
    for f in handover:
        arming.before_step(ctl, f.timestamp_s)
        steps.append(ctl.step(f))
    return trial, steps


def _samples_from(
    args: tuple[Path, ControllerConfig],
) -> tuple[NDArray, list[str], list[NDArray]]:
    trial, steps = replay_steps(*args)
    samples = training_samples(trial, steps, args[1].training_relax_class)
    return (*samples, pull_vectors(trial, steps, args[1]))


def train_from_dataset(
    dataset: Path,
    controller_config: ControllerConfig | None = None,
    executor: Executor | None = None,
    progress: Progress | None = None,
) -> GaussianDirectionClassifier:
    """Fit the model from a collected dataset (replaying each recording through the core)."""
    ccfg = controller_config or ControllerConfig()
    index = json.loads((dataset / DATASET_INDEX).read_text())
    files = [dataset.resolve() / row["file"] for row in index["trials"]]  # see collect_dataset
    parts = map_trials(_samples_from, [(f, ccfg) for f in files], executor, progress)
    # Trials without samples (their grasp lost the object before calibration ended) add none.
    y = [label for p in parts for label in p[1]]
    if not y:
        raise ValueError("no training samples: no trial's grasp held its object and was pulled")
    X = np.concatenate([p[0] for p in parts if p[1]])
    model = fit_model(ccfg, X, y)
    direction = pull_direction([v for p in parts for v in p[2]])
    model.metadata = {
        "letgo_version": letgo.__version__,
        "dataset": str(dataset),
        "trained_on": sorted({row["object"] for row in index["trials"]}),
        "n_trials": len(files),
        "n_samples_per_class": dict(zip(model.classes, model.n_samples_.tolist(), strict=True)),  # type: ignore[union-attr]
        "controller_config": asdict(ccfg),
    }
    if direction is not None:
        model.metadata[PULL_DIRECTION_KEY] = direction
    return model
