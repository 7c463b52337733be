"""Running a scenario's trials (in parallel) and writing ``results.jsonl``."""

from __future__ import annotations

import json
import math
from contextlib import ExitStack
from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from letgo.classifier import GaussianDirectionClassifier
from letgo.controller import ControllerConfig
from letgo.execution import Executor, ProcessExecutor, Progress, map_trials
from letgo.sim.handover import SimConfig, TrialResult, decision_fields, run_trial
from letgo.sim.scenario import Scenario, Trial
from letgo.sim.training import recording_name
from letgo.sinks import Sink, Tee

if TYPE_CHECKING:
    from letgo.live import LiveView


def trial_seeds(scenario: Scenario) -> list[int]:
    """One independent seed per trial, from the scenario's seed (identical runs, any order)."""
    return [
        int(s) for s in np.random.SeedSequence(scenario.seed).generate_state(len(scenario.trials))
    ]


def _run(args: tuple, live: LiveView | None = None) -> TrialResult:
    trial, index, seed, model_dict, ccfg, scfg, record_dir = args
    model = None if model_dict is None else GaussianDirectionClassifier.from_dict(model_dict)
    with ExitStack() as stack:
        sinks: list[Sink] = []
        if record_dir is not None:
            from letgo.recording import RecordingWriter

            path = Path(record_dir) / recording_name(index)
            sinks.append(stack.enter_context(RecordingWriter(path, {"run": "letgo simulate"})))
        if live is not None:
            live.new_session()  # each trial's clock starts again at the tare
            sinks.append(live)
        recorder = sinks[0] if len(sinks) == 1 else Tee(*sinks) if sinks else None
        result = run_trial(trial, index, seed, model, ccfg, scfg, recorder=recorder)
    result.steps = []  # not sent back between processes: the series carry what is needed
    return result


def _jobs(
    scenario: Scenario,
    model_dict: dict | None,
    controller_config: ControllerConfig | None,
    sim_config: SimConfig | None,
    record_dir: str | None = None,
) -> list[tuple]:
    return [
        (t, i, s, model_dict, controller_config, sim_config, record_dir)
        for i, (t, s) in enumerate(zip(scenario.trials, trial_seeds(scenario), strict=True))
    ]


def run_scenario(
    scenario: Scenario,
    model: GaussianDirectionClassifier | None,
    controller_config: ControllerConfig | None = None,
    sim_config: SimConfig | None = None,
    executor: Executor | None = None,
    progress: Progress | None = None,
    record_dir: Path | None = None,
    live: LiveView | None = None,
) -> list[TrialResult]:
    """Every trial with the core in the loop; results in trial order.

    With ``record_dir``, each trial is recorded to ``record_dir/trial-NNNNN.mcap`` (the format
    of ``letgo collect``). With ``live``, every trial streams to that live view as it runs, in
    this process, one trial at a time (``executor`` is then ignored)."""
    md = None if model is None else model.to_dict()
    if model is not None:  # the feature pipeline the model was trained with
        controller_config = (controller_config or ControllerConfig()).for_model(model)
    record = None
    if record_dir is not None:
        record_dir.mkdir(parents=True, exist_ok=True)
        record = str(record_dir.resolve())  # jobs may run in another working directory
    jobs = _jobs(scenario, md, controller_config, sim_config, record)
    if live is not None:  # streamed from this process: one trial at a time, here
        return map_trials(partial(_run, live=live), jobs, ProcessExecutor(1), progress)
    return map_trials(_run, jobs, executor, progress)


def write_results(results: list[TrialResult], out_dir: Path) -> Path:
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / "results.jsonl"
    with path.open("w") as fh:
        for r in results:
            fh.write(json.dumps(r.to_json()) + "\n")
    return path


def evaluate_scenarios(
    scenarios: list[Scenario],
    model: GaussianDirectionClassifier,
    controller_config: ControllerConfig,
    executor: Executor | None = None,
    progress: Progress | None = None,
) -> tuple[list, int]:
    """Simulate every trial once with releasing disabled and return its decision sequences
    (for the offline sweep of release rules) and the number of drops in trials that must not
    release (with releasing disabled, a strong backward pull may take the object out of the
    hand: that is a handover, not a drop)."""
    from dataclasses import replace

    never = replace(controller_config.for_model(model), t_th_s=1e9, release_rule="t_th")
    md = model.to_dict()
    # One map over all scenarios' trials: no pool drained (or Ray instance started) per file.
    jobs = [job for sc in scenarios for job in _jobs(sc, md, never, None)]
    results = map_trials(_run, jobs, executor, progress)
    return _sequences([(job[0], r) for job, r in zip(jobs, results, strict=True)], model, never)


def _sequences(
    pairs: list[tuple[Trial, TrialResult]],
    model: GaussianDirectionClassifier,
    never: ControllerConfig,
) -> tuple[list, int]:
    """The trials' decision sequences and the drops among those that must not release."""
    from letgo.sim.protocol import decision_sequence

    sequences, drops = [], 0
    for trial, r in pairs:
        seq = decision_sequence(
            trial, r, model.classes, never.release_direction, never.min_pull_N,
            never.release_min_event_frames, never.release_max_angle_deg,
            never.release_needs_contact, never.locked_directions(), never.release_lock_after_s,
        )  # fmt: skip
        sequences.append(seq)
        drops += r.dropped and not seq.must_release
    return sequences, drops


def _replayed(args: tuple[str, dict, ControllerConfig, bool]) -> tuple[Trial, TrialResult]:
    from letgo.sim.training import replay_steps

    path, model_dict, config, dropped = args
    model = GaussianDirectionClassifier.from_dict(model_dict)
    trial, steps = replay_steps(Path(path), config, model)
    if not steps:
        raise ValueError(f"{path}: the recording has no handover frames to evaluate")
    rows = [decision_fields(r) for r in steps]
    series: dict[str, list] = {k: [row[k] for row in rows] for k in rows[0]}
    released = any(r.released for r in steps)
    result = TrialResult(
        trial=-1, name=trial.name, label=trial.label, object=trial.object.shape,
        released=released, release_time=None, dropped=dropped, taken=False,
        false_release=False, peak_contact_force_N=math.nan, peak_joint_effort_Nm=math.nan,
        fault=None, series=series,
    )  # fmt: skip
    return trial, result


EFFORT_SETTINGS = (
    "force_gain", "effort_limits_Nm", "impact_rate_N_per_s", "impact_grip_gain", "impact_hold_s",
)  # fmt: skip
"""The ``ControllerConfig`` fields the efforts depend on while nothing is released: a dataset
replayed under other values would not hold the frames a simulation would give."""


def check_effort_settings(
    recorded: dict | None, config: ControllerConfig, dataset: Path | str = "the dataset"
) -> None:
    """Raise ``ValueError`` when ``config`` differs from the settings a dataset was collected
    with in a field the physics depends on (:data:`EFFORT_SETTINGS`); warn when the dataset
    does not record them (collected before letgo recorded them)."""
    import warnings
    from dataclasses import asdict

    if recorded is None:
        warnings.warn(
            f"{dataset} does not record the controller settings it was collected with; "
            "the report assumes they match the evaluation's",
            stacklevel=3,
        )
        return
    now = json.loads(json.dumps(asdict(config)))  # tuples as lists, as the file has them
    differ = [k for k in EFFORT_SETTINGS if k in recorded and recorded[k] != now[k]]
    if differ:
        detail = ", ".join(f"{k}: collected {recorded[k]!r}, now {now[k]!r}" for k in differ)
        raise ValueError(
            f"{dataset} was collected with other effort settings ({detail}): its physics is "
            "not what this configuration would give; collect again or evaluate with "
            "--scenarios"
        )


def evaluate_dataset(
    dataset: Path,
    model: GaussianDirectionClassifier,
    controller_config: ControllerConfig,
    executor: Executor | None = None,
    progress: Progress | None = None,
) -> tuple[list, int]:
    """:func:`evaluate_scenarios` on a collected dataset (``letgo collect``) instead of new
    simulations: each recording is replayed through the core with ``model`` and releasing
    disabled.

    The same numbers for a fraction of the time: with releasing disabled the efforts do not
    depend on the model (Eq. 2 and the grip reflex read the forces only), so a recording made
    without a model holds exactly the frames a simulation with it would produce, and one
    recorded dataset serves any number of models and release settings. Drops are the ones
    recorded (``dataset.json``). The recordings must have been collected with the same
    effort-side settings (``force_gain``, the grip reflex) as ``controller_config``."""
    from dataclasses import replace

    from letgo.sim.training import DATASET_INDEX

    never = replace(controller_config.for_model(model), t_th_s=1e9, release_rule="t_th")
    index = json.loads((dataset / DATASET_INDEX).read_text())
    check_effort_settings(index.get("controller_config"), never, dataset)
    md = model.to_dict()
    jobs = [
        (str(dataset.resolve() / row["file"]), md, never, bool(row["dropped"]))
        for row in index["trials"]
    ]
    return _sequences(map_trials(_replayed, jobs, executor, progress), model, never)
