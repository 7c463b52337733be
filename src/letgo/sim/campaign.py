"""Running a scenario's trials (in parallel) and writing ``results.jsonl``."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

import numpy as np

from letgo.classifier import GaussianDirectionClassifier
from letgo.controller import ControllerConfig
from letgo.sim.handover import SimConfig, TrialResult, run_trial
from letgo.sim.scenario import Scenario
from letgo.sim.training import map_trials


def trial_seeds(scenario: Scenario) -> list[int]:
    """One independent seed per trial, from the scenario's seed (identical runs, any order)."""
    return [
        int(s) for s in np.random.SeedSequence(scenario.seed).generate_state(len(scenario.trials))
    ]


def _run(args: tuple) -> TrialResult:
    trial, index, seed, model_dict, ccfg, scfg = args
    model = None if model_dict is None else GaussianDirectionClassifier.from_dict(model_dict)
    result = run_trial(trial, index, seed, model, ccfg, scfg)
    result.steps = []  # not sent back between processes: the series carry what is needed
    return result


def run_scenario(
    scenario: Scenario,
    model: GaussianDirectionClassifier | None,
    controller_config: ControllerConfig | None = None,
    sim_config: SimConfig | None = None,
    workers: int | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> list[TrialResult]:
    """Every trial with the core in the loop; results in trial order."""
    md = None if model is None else model.to_dict()
    if model is not None:  # the feature pipeline the model was trained with
        controller_config = (controller_config or ControllerConfig()).for_model(model)
    jobs = [
        (t, i, s, md, controller_config, sim_config)
        for i, (t, s) in enumerate(zip(scenario.trials, trial_seeds(scenario), strict=True))
    ]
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

    never = replace(controller_config.for_model(model), t_th_s=1e9)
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
                trial,
                r,
                model.classes,
                never.release_direction,
                never.min_pull_N,
                never.release_min_event_frames,
                never.release_max_angle_deg,
                never.release_needs_contact,
            )
            sequences.append(seq)
            drops += r.dropped and not seq.must_release
    return sequences, drops
