"""Outcomes as the receiver sees them (live), and trials that cannot run: an object the grasp
cannot hold is an outcome; an error is written down and makes the command fail at the end."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
import yaml

from conftest import RESULTS_MODEL
from letgo.cli import main
from letgo.sim.handover import TrialResult
from letgo.sim.outcomes import live_report
from letgo.sim.scenario import parse_scenario

PULL = {"kind": "pull", "direction": "back", "magnitude": 3.0, "onset": 0.5, "duration": 1.5,
        "rise": 0.3}  # fmt: skip
FRONT = {"kind": "pull", "direction": "front", "magnitude": 2.0, "onset": 0.5, "duration": 1.0}


def _result(label: str, released: bool, taken: bool, at_s: float | None, dropped=False):
    series = {"t": [0.5, 0.6, 0.7], "event": [False, True, True]}
    return TrialResult(
        trial=0, name=label, label=label, object="cube", released=released,
        release_time=at_s, dropped=dropped, taken=taken, false_release=released and not taken,
        peak_contact_force_N=1.0, peak_joint_effort_Nm=0.1, fault=None, series=series,
    )  # fmt: skip


def test_success_is_taken_and_a_sequence_that_releases_before_its_pull_fails() -> None:
    sc = parse_scenario({"seed": 0, "trials": [
        {"label": "back", "object": {"shape": "cube", "mass": 0.05}, "perturbations": [PULL]},
        {"label": "back", "object": {"shape": "sphere", "mass": 0.05}, "perturbations": [PULL]},
        {"label": "front", "object": {"shape": "cube", "mass": 0.05}, "perturbations": [FRONT]},
        {"label": "sequence", "object": {"shape": "cube", "mass": 0.05},
         "perturbations": [FRONT, {**PULL, "onset": 3.0}]},
    ]})  # fmt: skip
    t = sc.trials
    live = [
        (None, t[0], _result("back", True, True, 0.9)),  # taken: 0.4 s after onset
        (None, t[1], _result("back", True, False, 0.9, dropped=True)),  # released, not taken
        (None, t[2], _result("front", False, False, None)),
        (None, t[3], _result("sequence", True, False, 1.0, dropped=True)),  # before its pull
    ]
    r = live_report(live, [])
    assert r["handover_success_rate"] == pytest.approx(1 / 3)
    # must-not-release: the front pull, and the sequence's phases before its pull
    assert r["n_must_not_release_phases"] == 2 and r["false_release_rate"] == 0.5
    assert r["drop_rate"] == 0.5
    assert r["release_time_after_onset_s"]["mean"] == pytest.approx(0.4)
    assert r["release_time_after_detection_s"]["mean"] == pytest.approx(0.3)  # event at 0.6 s
    assert r["by_shape"]["sphere"]["handover_success_rate"] == 0.0
    assert r["by_shape"]["cube"]["handover_success_rate"] == 0.5
    assert math.isnan(r["live_offline_agreement"])  # nothing to compare
    # Not held at calibration: fallen, or still held but refused by the calibration.
    fell, refused = (
        TrialResult(**{**_result("back", False, False, None, dropped=d).__dict__,
                       "held_at_calibration": False})
        for d in (True, False)
    )  # fmt: skip
    r = live_report([*live, (None, t[0], fell), (None, t[0], refused)], [])
    assert r["n_not_held_at_calibration"] == 2 and r["n_calibration_refused"] == 1
    assert r["by_shape"]["cube"]["n_calibration_refused"] == 1


def test_simulate_writes_every_trial_then_fails_on_errors(tmp_path: Path, capsys) -> None:
    trials = [
        # squeezed far below what its weight needs (an explicit grasp_force): it slips out
        {"name": "heavy", "label": "back", "object": {"shape": "cube", "mass": 0.5},
         "grasp_force": 1.0, "perturbations": [PULL]},
        # a size the stored grasp was not found for: the trial fails with an error
        {"name": "broken", "label": "back",
         "object": {"shape": "cube", "mass": 0.05, "size": [0.05, 0.05, 0.05]},
         "perturbations": [PULL]},
        {"name": "light", "label": "back", "object": {"shape": "cube", "mass": 0.05},
         "perturbations": [PULL]},
    ]  # fmt: skip
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump({"seed": 3, "trials": trials}))
    out = tmp_path / "out"
    args = ["simulate", str(path), "--model", str(RESULTS_MODEL), "--workers", "1"]
    assert main([*args, "--out", str(out)]) == 1
    rows = [json.loads(x) for x in (out / "results.jsonl").read_text().splitlines()]
    assert [r["name"] for r in rows] == ["heavy", "broken", "light"]
    assert rows[0]["held_at_calibration"] is False and rows[0]["error"] is None
    assert rows[0]["dropped"]  # it fell: not a grasp the calibration refused
    assert "object.size" in rows[1]["error"]
    assert rows[2]["taken"] and rows[2]["error"] is None
    assert "1 trial(s) failed" in capsys.readouterr().out


def test_a_receiver_who_insists_is_handed_the_object_and_the_force_is_recorded() -> None:
    from letgo.core.classifier import GaussianDirectionClassifier
    from letgo.core.controller import ControllerConfig
    from letgo.sim.handover import run_trial
    from letgo.sim.outcomes import insist_measures

    insist = {"kind": "insist", "direction": "back", "rate": 4.0, "magnitude": 6.0,
              "onset": 0.5, "duration": 3.0}  # fmt: skip
    sc = parse_scenario({"seed": 2, "trials": [
        {"label": "back", "object": {"shape": "cube", "mass": 0.08}, "grasp_force": 2.0,
         "perturbations": [insist]},
    ]})  # fmt: skip
    model = GaussianDirectionClassifier.load(RESULTS_MODEL)
    r = run_trial(sc.trials[0], 0, 2, model, ControllerConfig().for_model(model))
    assert r.taken and r.release_time is not None
    # it pulled harder for as long as the hand held: the force rose at 4 N/s from the onset
    assert r.release_force_N is not None
    assert 0.5 < r.release_force_N <= 4.0 * (r.release_time - 0.5) + 0.5
    m = insist_measures([(sc.trials[0], r)])
    assert m["n_trials"] == 1 and m["handover_success_rate"] == 1.0
    assert m["release_force_N"]["max"] == pytest.approx(r.release_force_N)
    with pytest.raises(ValueError, match="rate"):
        parse_scenario({"seed": 0, "trials": [{"object": {"shape": "cube", "mass": 0.05},
                        "perturbations": [{**insist, "rate": None}]}]})  # fmt: skip


def test_drops_are_split_by_what_the_hand_could_hold_at_its_effort_limits() -> None:
    from letgo.sim.handover import SimConfig, grasp_friction_limit_N, run_trial

    down = {"kind": "pull", "direction": "down", "magnitude": 4.0, "onset": 0.5,
            "duration": 1.5, "rise": 0.3}  # fmt: skip
    sc = parse_scenario({"seed": 3, "trials": [
        {"label": "down", "object": {"shape": "cube", "mass": 0.1, "friction": 0.5},
         "grasp_force": 1.7, "perturbations": [down]},
    ]})  # fmt: skip
    trial = sc.trials[0]
    r = run_trial(trial, 0, 3, None, None, SimConfig(tail_s=0.3))
    # the load it carried: more than the weight (1 N), at most the 4 N pull and the weight
    # (the receiver's arm is a spring: the pull eases as the object gives way)
    assert 0.1 * 9.81 < r.peak_load_N < 5.1
    # at the effort limits a pinch holds far more than its squeeze does (3 mu s = 2.6 N)
    assert r.hold_limit_N > 5 * grasp_friction_limit_N(trial)
    lost = _result("down", False, False, None, dropped=True)
    lost.peak_load_N, lost.hold_limit_N = 4.0, 40.0
    beyond = _result("down", False, False, None, dropped=True)
    beyond.peak_load_N, beyond.hold_limit_N = 12.0, 10.0
    let_go = _result("down", True, False, 0.9, dropped=True)  # released: not lost from the grasp
    m = live_report([(None, trial, lost), (None, trial, beyond), (None, trial, let_go)], [])
    assert m["drops"] == 3 and m["drops_from_the_grasp"] == 2
    assert m["drops_within_effort_limits"] == 1
    assert m["drop_load_to_limit_max"] == pytest.approx(1.2)


def test_each_missed_handover_is_placed_where_the_pipeline_stopped() -> None:
    from letgo.sim.outcomes import HANDOVER_STAGES, handover_stage, handover_stages

    trial = parse_scenario({"seed": 0, "trials": [
        {"label": "back", "object": {"shape": "cube", "mass": 0.05}, "perturbations": [PULL]},
    ]}).trials[0]  # fmt: skip

    def ran(classified, direction, release_input, dropped=False, released=False, taken=False):
        r = _result("back", released, taken, 0.9 if released else None, dropped)
        t = [0.4, 0.6, 0.8, 1.0]  # the pull: 0.5 to 2.0 s; 0.4 s is before it
        r.series = {"t": t, "event": classified, "classified": classified,
                    "direction": direction, "release_input": release_input}  # fmt: skip
        return r

    no, before_only = [False] * 4, [True, False, False, False]
    back = ["back"] * 4
    gated = ["up", "<returning>", "<struck>", "up"]
    cases = {
        "taken": ran(before_only, back, back, released=True, taken=True),
        "released_not_taken": ran(before_only, back, back, released=True, dropped=True),
        "lost_before_the_pull": ran(before_only, back, back, dropped=True),
        "never_detected": ran(no, [None] * 4, [None] * 4),
        "never_back": ran([True] * 4, ["back", "up", "up", "down"], [None] * 4),
        "back_gated": ran([True] * 4, ["up", "back", "back", "up"], gated),
        "back_not_long_enough": ran([True] * 4, back, ["back", "<returning>", "back", "up"]),
    }
    assert set(cases) == set(HANDOVER_STAGES)
    for stage, r in cases.items():
        assert handover_stage(trial, r) == stage
    counts = handover_stages([(trial, r) for r in cases.values()])
    assert counts == dict.fromkeys(HANDOVER_STAGES, 1)
