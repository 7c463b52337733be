"""The simulator with the full core in the loop: releases, non-releases, drops, outputs.

A small model is trained once from simulated cube trials (as ``letgo demo`` does, with fewer
trials) and used throughout.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from letgo.core.classifier import GaussianDirectionClassifier
from letgo.core.controller import ControllerConfig
from letgo.execution import ProcessExecutor
from letgo.sim.campaign import run_scenario, trial_seeds, write_results
from letgo.sim.demo import run_demo
from letgo.sim.handover import run_trial
from letgo.sim.scenario import load_scenario, parse_scenario
from letgo.sim.training import TRAINING_CLASSES, train_model, training_scenario

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def model() -> GaussianDirectionClassifier:
    """The shipped model's training set (``docs/results/model.json``). With 5 trials per
    class the 3 N pull below read `relax` for its first 0.15 s and locked."""
    return train_model(training_scenario(seed=0, trials_per_class=8))


def scenario(trials: list[dict], seed: int = 5):
    return parse_scenario({"seed": seed, "trials": trials})


def trial(shape: str, *perturbations: dict, mass: float = 0.06) -> dict:
    return {"object": {"shape": shape, "mass": mass}, "perturbations": list(perturbations)}


def pull(direction: str, magnitude: float, rise: float = 0.6, onset: float = 0.8) -> dict:
    return {
        "kind": "pull",
        "direction": direction,
        "magnitude": magnitude,
        "onset": onset,
        "duration": rise + 1.4,
        "rise": rise,
        "tremor": 0.03,
    }


def test_model_has_the_training_classes(model: GaussianDirectionClassifier) -> None:
    assert model.classes == TRAINING_CLASSES
    assert model.metadata["trained_on"] == ["cube"]
    assert all(n > 20 for n in model.n_samples_)


def test_backward_pulls_release_and_the_receiver_takes_the_object(model) -> None:
    sc = scenario(
        [trial("cube", pull("back", f, rise)) for f, rise in ((2.0, 0.6), (3.0, 0.7), (4.0, 0.8))]
    )
    for r in run_scenario(sc, model, executor=ProcessExecutor(2)):
        assert r.released, f"trial {r.trial}: a backward pull must release"
        assert r.release_time is not None and r.release_time > 0.8
        assert r.taken and not r.dropped and not r.false_release
        print(f"back pull trial {r.trial}: released {r.release_time - 0.8:.2f} s after onset")


def test_nothing_but_a_backward_pull_releases(model) -> None:
    sc = scenario(
        [
            trial("cube", pull("front", 3.0)),
            trial("cube", pull("up", 2.0)),
            trial("cube", pull("down", 2.0)),
            trial("cube", pull("left", 2.0)),
            trial(
                "cube",
                {
                    "kind": "torque",
                    "axis": "roll",
                    "magnitude": 0.03,
                    "onset": 0.8,
                    "duration": 1.5,
                    "rise": 0.4,
                },
            ),
            trial(
                "cube",
                {
                    "kind": "torque",
                    "axis": "-yaw",
                    "magnitude": 0.03,
                    "onset": 0.8,
                    "duration": 1.5,
                    "rise": 0.4,
                },
            ),
            trial(
                "cube",
                {
                    "kind": "impulse",
                    "direction": "back",
                    "magnitude": 10.0,
                    "onset": 0.8,
                    "duration": 0.02,
                    "rise": 0.0,
                },
            ),
            trial(
                "cube",
                {
                    "kind": "hold",
                    "magnitude": 0.4,
                    "onset": 0.5,
                    "duration": 2.5,
                    "rise": 0.3,
                    "tremor": 0.05,
                },
            ),
        ]
    )
    for r in run_scenario(sc, model, executor=ProcessExecutor(2)):
        assert not r.released, (
            f"trial {r.trial} ({sc.trials[r.trial].perturbations[0].kind}) released"
        )
        assert not r.dropped


KNOWN_DROPS: set[tuple[str, str]] = set()
"""None now. A 10 N, 20 ms bump knocks objects out of the fingers within 20 ms, faster than any
reaction at 100 Hz, so what holds is the margin the squeeze already has and the grip reflex's
first frames. These 60 g objects get the grip's least squeeze, 2 N
(``letgo.core.grip.FrictionGrip``). With the reflex at 200 N/s the cylinder and the octagonal
prism dropped the down bump (at the former fixed 2.5 N squeeze they held it); with the reflex
at 80 N/s, not retriggered by its own squeeze (docs/design.md, "A bump that shifts the
object"), both hold. The 2 N floor was chosen on exploration draw 70, where 2.5 N handed over
fewer (15 of 94 against 22) with no fewer drops (docs/design.md, the squeeze from the
weight)."""


@pytest.mark.parametrize("shape", ["cube", "cylinder", "octagonal_prism"])
def test_no_drop_under_4N_pulls_and_10N_bumps(shape: str) -> None:
    """Without a model the core only holds: it must keep the object, except for the one
    documented case."""
    kinds, trials = [], []
    for d in ("back", "front", "up", "down"):
        kinds.append(f"pull {d}")
        trials.append(trial(shape, pull(d, 4.0, rise=0.3)))
        kinds.append(f"impulse {d}")
        bump = {"kind": "impulse", "direction": d, "magnitude": 10.0, "onset": 0.8,
                "duration": 0.02, "rise": 0.0}  # fmt: skip
        trials.append(trial(shape, bump))
    for t in trials:  # the documented drops were measured on an exact hand
        t["hand_errors"] = False
    dropped = set()
    for kind, r in zip(
        kinds, run_scenario(scenario(trials), None, executor=ProcessExecutor(2)), strict=True
    ):
        assert not r.released
        assert r.peak_joint_effort_Nm <= 2.0 + 1e-9  # within the core's limits
        if r.dropped:
            dropped.add((shape, kind))
    assert dropped == {k for k in KNOWN_DROPS if k[0] == shape}


def test_demo_hands_over(model, tmp_path: Path) -> None:
    outcome = run_demo(model, tmp_path, ControllerConfig())
    assert outcome.ok, "\n".join(outcome.lines)
    for p in outcome.plots:
        assert p.exists() and p.stat().st_size > 10_000


def test_results_jsonl(model, tmp_path: Path) -> None:
    sc = load_scenario(ROOT / "scenarios" / "example.yaml")
    results = run_scenario(sc, model, executor=ProcessExecutor(2))
    path = write_results(results, tmp_path)
    rows = [json.loads(line) for line in path.read_text().splitlines()]
    assert len(rows) == len(sc.trials)
    for row in rows:
        for key in (
            "trial",
            "released",
            "release_time",
            "dropped",
            "peak_contact_force_N",
            "peak_joint_effort_Nm",
        ):
            assert key in row
        assert len(row["series"]["t"]) == len(row["series"]["force_E_N"]) > 100
    assert rows[0]["released"] and not rows[1]["released"]


def test_identical_seeds_give_identical_results(model) -> None:
    sc = scenario([trial("cube", pull("back", 2.5))], seed=9)
    a = run_scenario(sc, model, executor=ProcessExecutor(1))[0]
    b = run_scenario(sc, model, executor=ProcessExecutor(1))[0]
    assert a.release_time == b.release_time
    assert a.series["force_E_N"] == b.series["force_E_N"]


def test_a_training_trial_whose_grasp_did_not_hold_adds_no_samples() -> None:
    from letgo.sim.handover import TrialResult
    from letgo.sim.training import training_samples

    t = scenario([{**trial("cube", pull("back", 2.0)), "label": "back"}]).trials[0]
    lost = TrialResult(
        trial=0, name=None, label="back", object="cube", released=False, release_time=None,
        dropped=False, taken=False, false_release=False, peak_contact_force_N=0.0,
        peak_joint_effort_Nm=0.0, fault=None, held_at_calibration=False,
    )  # fmt: skip
    X, y = training_samples(t, lost)
    assert X.shape[0] == 0 and y == []


def test_a_slow_pull_is_classified_until_it_stops_rising() -> None:
    """The ramp event (``ControllerConfig.ramp_event_window_s``): a 2 N pull rising over 1 s
    on a cylinder gives Eq. 6 a few event frames; with them alone the episode ended 0.3 s
    after the last, with the pull still rising. No model is needed: the episode's frames
    are classified (``StepResult.classified``) whether or not a model reads them."""
    sc = scenario([trial("cylinder", pull("back", 2.0, rise=1.0), mass=0.26)])
    (seed,) = trial_seeds(sc)
    rising = (1.1, 1.8)  # s: from 0.3 s after the onset (0.6 N) to the top of the rise
    covered = {}
    for name, cfg in (
        ("ramp", ControllerConfig()),
        ("eq6", ControllerConfig(ramp_event_window_s=None)),
    ):
        s = run_trial(sc.trials[0], 0, seed, None, cfg).series
        frames = [
            c for x, c in zip(s["t"], s["classified"], strict=True) if rising[0] <= x <= rising[1]
        ]
        covered[name] = sum(frames) / len(frames)
        print(f"{name}: {covered[name]:.0%} of the rising frames classified")
    assert covered["ramp"] > 0.95 and covered["eq6"] < 0.6


def test_the_grasp_moves_with_the_pull_whatever_the_force_sensing() -> None:
    """The ``load_grasp`` features' grasp motion (``ControllerConfig.feature_set``): the
    effort law yields to a pull, so the grasp centre (from the joint angles) moves one way
    under a back pull and another under a down pull on a heavy cube, whose down pull the
    learnt forces read partly as backward (docs/design.md, "The grasp's motion")."""
    moved = {}
    for direction in ("back", "down"):
        sc = scenario([trial("cube", pull(direction, 3.0, rise=0.5), mass=0.3)])
        (seed,) = trial_seeds(sc)
        r = run_trial(sc.trials[0], 0, seed, None, ControllerConfig())
        top = [s.features[3:6] for s in r.steps if 1.5 <= s.timestamp_s <= 1.7]
        moved[direction] = sum(top) / len(top)  # mm, base frame
        print(direction, "grasp centre moved", moved[direction].round(2), "mm")
    back, down = moved["back"], moved["down"]
    # +z_B is back, +x_B down (docs/frames.md): a back pull moves the grasp back and up,
    # a down pull down and forward (the fingers' arcs); 0.3 and 3.7 mm along those axes.
    assert back[2] > 0.15 and back[0] < 0.0 and down[0] > 1.0 and down[2] < 0.0
    cos = float(back @ down) / float((back @ back) ** 0.5 * (down @ down) ** 0.5)
    assert cos < 0.0  # the two pulls move the grasp apart, not alike
