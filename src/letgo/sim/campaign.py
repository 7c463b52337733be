"""Running a scenario's trials (in parallel) and writing ``results.jsonl``."""

from __future__ import annotations

import json
from collections.abc import Callable
from contextlib import ExitStack
from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from letgo.classifier import GaussianDirectionClassifier
from letgo.controller import ControllerConfig
from letgo.sim.handover import SimConfig, TrialResult, run_trial
from letgo.sim.scenario import Scenario
from letgo.sim.training import map_trials, recording_name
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


def run_scenario(
    scenario: Scenario,
    model: GaussianDirectionClassifier | None,
    controller_config: ControllerConfig | None = None,
    sim_config: SimConfig | None = None,
    workers: int | None = None,
    progress: Callable[[int, int], None] | None = None,
    record_dir: Path | None = None,
    live: LiveView | None = None,
) -> list[TrialResult]:
    """Every trial with the core in the loop; results in trial order.

    With ``record_dir``, each trial is recorded to ``record_dir/trial-NNNNN.mcap`` (the format
    of ``letgo collect``). With ``live``, every trial streams to that live view as it runs, in
    this process, one trial at a time (``workers`` is then 1)."""
    md = None if model is None else model.to_dict()
    record = None
    if record_dir is not None:
        record_dir.mkdir(parents=True, exist_ok=True)
        record = str(record_dir)
    jobs = [
        (t, i, s, md, controller_config, sim_config, record)
        for i, (t, s) in enumerate(zip(scenario.trials, trial_seeds(scenario), strict=True))
    ]
    if live is not None:
        return map_trials(partial(_run, live=live), jobs, 1, progress)
    return map_trials(_run, jobs, workers, progress)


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
    workers: int | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> tuple[list, int]:
    """Simulate every trial once with releasing disabled and return its decision sequences
    (for the offline sweep of release rules) and the number of drops in trials that must not
    release (with releasing disabled, a strong backward pull may take the object out of the
    hand: that is a handover, not a drop)."""
    from dataclasses import replace

    from letgo.sim.protocol import decision_sequence

    never = replace(controller_config, t_th_s=1e9)
    sequences, drops = [], 0
    trials = [(sc, t) for sc in scenarios for t in sc.trials]
    done = 0
    for sc in scenarios:
        offset = done

        def report(i: int, n: int, offset: int = offset) -> None:
            if progress is not None:
                progress(offset + i, len(trials))

        results = run_scenario(sc, model, never, workers=workers, progress=report)
        done += len(results)
        for trial, r in zip(sc.trials, results, strict=True):
            seq = decision_sequence(
                trial, r, model.classes, never.release_direction, never.min_pull_N
            )
            sequences.append(seq)
            drops += r.dropped and not seq.must_release
    return sequences, drops
