"""Running a scenario's trials (in parallel) and writing ``results.jsonl``."""

from __future__ import annotations

import json
import math
import traceback
from contextlib import ExitStack
from dataclasses import dataclass, field, replace
from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from letgo.analysis.evaluation import DecisionSequence
from letgo.core.classifier import GaussianDirectionClassifier
from letgo.core.controller import ControllerConfig
from letgo.execution import Executor, ProcessExecutor, Progress, map_trials
from letgo.io.sinks import Sink, Tee
from letgo.sim.handover import SimConfig, TrialResult, decision_fields, run_trial
from letgo.sim.scenario import Scenario, Trial
from letgo.sim.training import recording_name

if TYPE_CHECKING:
    from letgo.io.live import LiveView


def trial_seeds(scenario: Scenario) -> list[int]:
    """One independent seed per trial, from the scenario's seed (identical runs, any order)."""
    return [
        int(s) for s in np.random.SeedSequence(scenario.seed).generate_state(len(scenario.trials))
    ]


def _run(args: tuple, live: LiveView | None = None) -> TrialResult:
    """One trial; an exception becomes the trial's ``error`` (with its traceback), so a
    campaign writes every other trial before it reports the failures."""
    try:
        return _run_trial(args, live)
    except Exception:
        trial, index = args[0], args[1]
        return failed_result(trial, index, traceback.format_exc())


def failed_result(trial: Trial, index: int, error: str) -> TrialResult:
    """The result of a trial that ended in ``error``: nothing measured."""
    return TrialResult(
        trial=index, name=trial.name, label=trial.label, object=trial.object.shape,
        released=False, release_time=None, dropped=False, taken=False, false_release=False,
        peak_contact_force_N=math.nan, peak_joint_effort_Nm=math.nan, fault=None, error=error,
    )  # fmt: skip


def _run_trial(args: tuple, live: LiveView | None) -> TrialResult:
    trial, index, seed, model_dict, ccfg, scfg, record_dir = args
    model = None if model_dict is None else GaussianDirectionClassifier.from_dict(model_dict)
    with ExitStack() as stack:
        sinks: list[Sink] = []
        if record_dir is not None:
            from letgo.io.recording import RecordingWriter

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


LIVE_EVERY_MAX = 10
"""``letgo evaluate`` runs at least every tenth trial live (releasing on)."""


@dataclass
class Evaluation:
    """What ``letgo evaluate`` measured.

    Attributes:
        sequences: every trial's decision sequence, recorded with releasing disabled (or by a
            live run that did not release, whose frames are the same), for the offline sweep.
        drops: drops among the trials that must not release, in those recordings.
        live: the trials run live (releasing on, the configuration's own rule):
            ``(index into sequences or None, trial, result)``; None where the trial has no
            sequence (not held at calibration, or an error).
        failed: the results of trials that ended in an error (never in ``sequences``).
        not_held: ``(scenario file index, result)`` of the trials whose grasp did not hold
            the object at calibration.
    """

    sequences: list[DecisionSequence]
    drops: int
    live: list[tuple[int | None, Trial, TrialResult]] = field(default_factory=list)
    failed: list[TrialResult] = field(default_factory=list)
    not_held: list[tuple[int, TrialResult]] = field(default_factory=list)


def _check_live_every(live_every: int) -> None:
    if not 1 <= live_every <= LIVE_EVERY_MAX:
        raise ValueError(f"live_every must be 1 to {LIVE_EVERY_MAX}, got {live_every}")


def evaluate_scenarios(
    scenarios: list[Scenario],
    model: GaussianDirectionClassifier,
    controller_config: ControllerConfig,
    executor: Executor | None = None,
    progress: Progress | None = None,
    live_every: int = 1,
) -> Evaluation:
    """Run every ``live_every``-th trial of each scenario live (releasing on) and the others
    with releasing disabled; a live trial that released runs again with releasing disabled.
    A live trial that did not release serves as its own recording: until a release the
    efforts, and so the physics, do not depend on the release rule."""
    _check_live_every(live_every)
    config = controller_config.for_model(model)
    never = replace(config, t_th_s=1e9, release_rule="t_th")
    md = model.to_dict()
    rows = [
        (trial, index, seed)
        for sc in scenarios
        for index, (trial, seed) in enumerate(zip(sc.trials, trial_seeds(sc), strict=True))
    ]
    files = [f for f, sc in enumerate(scenarios) for _ in sc.trials]
    live = [k % live_every == 0 for _, k, _ in rows]  # every live_every-th of each file
    first = map_trials(
        _run, [(t, i, s, md, config if go else never, None, None) for (t, i, s), go
               in zip(rows, live, strict=True)], executor, progress,
    )  # fmt: skip
    again = [k for k, r in enumerate(first) if live[k] and r.released]
    rerun = map_trials(_run, [(*rows[k], md, never, None, None) for k in again], executor, progress)
    recorded = list(first)
    for k, r in zip(again, rerun, strict=True):
        recorded[k] = r
    out = _evaluation([(rows[k][0], r) for k, r in enumerate(recorded)], model, config, files)
    position = _positions(recorded)
    for k, at in enumerate(position):
        if at is not None:  # which scenario file (--scenarios A B: 0, 1), for trials.jsonl
            out.sequences[at].meta["scenario"] = files[k]
    out.live = [(position[k], rows[k][0], first[k]) for k in range(len(rows)) if live[k]]
    return out


def _positions(results: list[TrialResult]) -> list[int | None]:
    """Each result's index among the sequences :func:`_evaluation` makes (None: it has none)."""
    out: list[int | None] = []
    n = 0
    for r in results:
        usable = r.error is None and r.held_at_calibration
        out.append(n if usable else None)
        n += usable
    return out


def _evaluation(
    pairs: list[tuple[Trial, TrialResult]],
    model: GaussianDirectionClassifier,
    config: ControllerConfig,
    sources: list[int] | None = None,
) -> Evaluation:
    """The trials' decision sequences, the drops among those that must not release (with
    releasing disabled, a strong backward pull may take the object out of the hand: that is
    a handover, not a drop), the failed trials and those not held at calibration."""
    from letgo.sim.protocol import decision_sequence

    out = Evaluation([], 0)
    for k, (trial, r) in enumerate(pairs):
        if r.error is not None:
            out.failed.append(r)
        elif not r.held_at_calibration:
            out.not_held.append((0 if sources is None else sources[k], r))
        else:
            seq = decision_sequence(trial, r, model.classes, config)
            out.sequences.append(seq)
            out.drops += r.dropped and not seq.must_release
    return out


def _skipped_result(row: dict) -> TrialResult:
    """A dataset row that has no handover to replay, as a result."""
    return TrialResult(
        trial=int(row["trial"]), name=row.get("name"), label=row.get("label"),
        object=row["object"], released=False, release_time=None, dropped=bool(row["dropped"]),
        taken=False, false_release=False, peak_contact_force_N=math.nan,
        peak_joint_effort_Nm=math.nan, fault=None,
        held_at_calibration=bool(row.get("held_at_calibration", True)), error=row.get("error"),
    )  # fmt: skip


def _replayed(
    args: tuple[str, dict, ControllerConfig, bool, int],
) -> tuple[Trial, TrialResult]:
    from letgo.sim.training import replay_steps

    path, model_dict, config, dropped, index = args
    model = GaussianDirectionClassifier.from_dict(model_dict)
    trial, steps = replay_steps(Path(path), config, model)
    if not steps:
        raise ValueError(f"{path}: the recording has no handover frames to evaluate")
    rows = [decision_fields(r) for r in steps]
    series: dict[str, list] = {k: [row[k] for row in rows] for k in rows[0]}
    released = any(r.released for r in steps)
    result = TrialResult(
        trial=index, name=trial.name, label=trial.label, object=trial.object.shape,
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
    live_every: int = LIVE_EVERY_MAX,
) -> Evaluation:
    """:func:`evaluate_scenarios` on a collected dataset (``letgo collect``) instead of new
    simulations: each recording is replayed through the core with ``model`` and releasing
    disabled, and every ``live_every``-th trial is simulated again live (its seed from the
    dataset's scenario seed, as ``letgo simulate`` draws it).

    The same numbers for a fraction of the time: with releasing disabled the efforts do not
    depend on the model (Eq. 2 and the grip reflex read the forces only), so a recording made
    without a model holds exactly the frames a simulation with it would produce, and one
    recorded dataset serves any number of models and release settings. Drops are the ones
    recorded (``dataset.json``). The recordings must have been collected with the same
    effort-side settings (``force_gain``, the grip reflex) as ``controller_config``."""
    from letgo.sim.training import DATASET_INDEX

    _check_live_every(live_every)
    config = controller_config.for_model(model)
    never = replace(config, t_th_s=1e9, release_rule="t_th")
    index = json.loads((dataset / DATASET_INDEX).read_text())
    check_effort_settings(index.get("controller_config"), never, dataset)
    md = model.to_dict()
    everything = index["trials"]
    skipped = [r for r in everything if r.get("error") or not r.get("held_at_calibration", True)]
    rows = [r for r in everything if r not in skipped]
    jobs = [
        (str(dataset.resolve() / row["file"]), md, never, bool(row["dropped"]), int(row["trial"]))
        for row in rows
    ]
    pairs = map_trials(_replayed, jobs, executor, progress)
    out = _evaluation(pairs, model, config)
    for r in skipped:  # recorded at collection: failed, or the grasp did not hold the object
        if r.get("error"):
            out.failed.append(_skipped_result(r))
        else:
            out.not_held.append((0, _skipped_result(r)))
    # Live: every live_every-th trial that ran (those not held at calibration too, as with
    # --scenarios), in trial order; seeds as letgo simulate draws them.
    seeds = np.random.SeedSequence(index["seed"]).generate_state(len(everything))
    position = dict(
        zip((int(r["trial"]) for r in rows), _positions([r for _, r in pairs]), strict=True)
    )
    trials = {int(r["trial"]): t for r, (t, _) in zip(rows, pairs, strict=True)}
    for r in skipped:
        if not r.get("error"):
            trials[int(r["trial"])] = _recorded_trial(dataset / r["file"])
    chosen = sorted(i for i in trials if i % live_every == 0)
    live = map_trials(
        _run, [(trials[i], i, int(seeds[i]), md, config, None, None) for i in chosen],
        executor, progress,
    )  # fmt: skip
    out.live = [(position.get(i), trials[i], r) for i, r in zip(chosen, live, strict=True)]
    return out


def _recorded_trial(path: Path) -> Trial:
    """The trial a recording was made of (its metadata)."""
    from letgo.io.recording import read_recording

    return Trial.model_validate(read_recording(path).metadata["trial"])
