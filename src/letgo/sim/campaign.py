"""Running a scenario's trials (in parallel) and writing ``results.jsonl``."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from letgo.classifier import GaussianDirectionClassifier
from letgo.controller import ControllerConfig
from letgo.execution import Executor, Progress, map_trials
from letgo.sim.handover import SimConfig, TrialResult, run_trial
from letgo.sim.scenario import Scenario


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


def _jobs(
    scenario: Scenario,
    model_dict: dict | None,
    controller_config: ControllerConfig | None,
    sim_config: SimConfig | None,
) -> list[tuple]:
    return [
        (t, i, s, model_dict, controller_config, sim_config)
        for i, (t, s) in enumerate(zip(scenario.trials, trial_seeds(scenario), strict=True))
    ]


def run_scenario(
    scenario: Scenario,
    model: GaussianDirectionClassifier | None,
    controller_config: ControllerConfig | None = None,
    sim_config: SimConfig | None = None,
    executor: Executor | None = None,
    progress: Progress | None = None,
) -> list[TrialResult]:
    """Every trial with the core in the loop; results in trial order."""
    md = None if model is None else model.to_dict()
    return map_trials(_run, _jobs(scenario, md, controller_config, sim_config), executor, progress)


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

    from letgo.sim.protocol import decision_sequence

    never = replace(controller_config, t_th_s=1e9)
    md = model.to_dict()
    # One map over all scenarios' trials: no pool drained (or Ray instance started) per file.
    jobs = [job for sc in scenarios for job in _jobs(sc, md, never, None)]
    results = map_trials(_run, jobs, executor, progress)
    sequences, drops = [], 0
    for (trial, *_), r in zip(jobs, results, strict=True):
        seq = decision_sequence(trial, r, model.classes, never.release_direction, never.min_pull_N)
        sequences.append(seq)
        drops += r.dropped and not seq.must_release
    return sequences, drops
