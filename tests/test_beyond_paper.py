"""The defaults that go beyond the paper (docs/design.md, "Accuracy on unseen objects"):
per-finger force features, classification over the whole episode, a release that needs
event frames, pooled covariances, and the switch back to the paper's method."""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import GRASP_FORCE_E, grasp_frames, perturbation_frames
from letgo.analysis.evaluation import DecisionSequence, first_consistent, release_time
from letgo.analysis.synthetic import synthetic_config, train_synthetic_model
from letgo.core.calibration import Calibration, CalibrationError
from letgo.core.classifier import DEFAULT_CLASSES, GaussianDirectionClassifier
from letgo.core.controller import ControllerConfig, HandoverController, release_rule
from letgo.core.features import (
    FEATURE_NAMES,
    FEATURE_SETS,
    LOAD_FEATURE_NAMES,
    LOAD_GRASP_FEATURE_NAMES,
)
from letgo.core.release import ReleaseRule
from letgo.sim.training import pull_direction

DT = 0.01


@pytest.fixture(scope="module")
def trained() -> tuple[GaussianDirectionClassifier, list, list]:
    return train_synthetic_model(3)


def stream_sequence(
    stream: list[tuple[float, str]], config: ControllerConfig, label: str = "up"
) -> DecisionSequence:
    """A recorded sequence of one episode whose every frame is an event that passed
    ``stream``'s directions to the release rule (as the controller records them)."""
    t = np.array([x[0] for x in stream])
    n = len(t)
    return DecisionSequence(
        label, 0.0, False, t, np.ones(n, bool), [x[1] for x in stream], np.zeros((n, 2)),
        ("back", "up"), config=config, release_input=[x[1] for x in stream],
        release_event=np.ones(n, bool), new_episode=np.arange(n) == 0,
    )  # fmt: skip


def controller(model, tare, calib, **changes) -> HandoverController:
    ctl = HandoverController(model=model, config=synthetic_config(**changes))
    ctl.tare(tare)
    ctl.calibrate(calib)
    return ctl


def scaled_controller(model, tare, calib, **changes) -> HandoverController:
    """letgo's default (``min_pull_N`` 0.01 N unless changed) calibrated with hold efforts,
    so that its estimates are scaled to newtons (the gates, the lift, the reflex)."""
    config = ControllerConfig(**{"min_pull_N": 0.01, **changes})
    ctl = HandoverController(model=model, config=config)
    ctl.tare(tare)
    ctl.calibrate(calib, hold_efforts_Nm=np.full(15, 0.05))  # any hold efforts
    return ctl


def probed_back_pull(model, tare, calib):
    """A synthetic backward pull (6 s on, 0.4 s rise, 0.6 s hold) run once without release:
    its frames (a function: a fresh copy each call), the steps, where its gate load ends
    (newtons), ``model`` with the pull direction it measured, and its episode's first step."""
    import copy

    def frames() -> list:
        return perturbation_frames(6.0 + DT, "back", np.random.default_rng(12), 0.4, 0.6)

    probe_ctl = scaled_controller(model, tare, calib, t_th_s=10.0, release_max_angle_deg=None)
    probe = [probe_ctl.step(f) for f in frames()]
    end_load_N = np.array(probe_ctl._p.gate_load_N)
    u = np.asarray(pull_direction([r.pull_B_N / r.pull_N for r in probe if r.pull_N > 0.01]))
    m = copy.deepcopy(model)
    m.metadata["pull_direction_B"] = u.tolist()
    return frames, probe, end_load_N, m, [r.new_episode for r in probe].index(True)


def test_defaults_are_the_documented_choices_and_paper_restores_the_paper() -> None:
    cfg, paper = ControllerConfig(), ControllerConfig.paper()
    got = (cfg.force_estimator, cfg.feature_set, cfg.classify_on, cfg.release_min_event_frames)
    assert got == ("learnt", "load_grasp", "episode", 0) and cfg.force_model_path is None
    paper_got = (paper.force_estimator, paper.feature_set, paper.classify_on)
    assert paper_got == ("eq5", "angles", "events") and paper.release_min_event_frames == 1
    assert ControllerConfig.paper_like().force_estimator == "eq5"
    assert (cfg.ramp_event_window_s, cfg.ramp_event_N) == (0.2, 0.1)
    assert (
        paper.ramp_event_window_s is None
        and ControllerConfig.paper_like().ramp_event_window_s is None
    )
    assert paper.covariance_pooling == 0.0
    assert cfg.arm_rest_s == 0.1 and paper.arm_rest_s is None
    assert cfg.release_unlock_min_rate_N_per_s == 3.0
    with pytest.raises(ValueError, match="arm_rest_s"):
        ControllerConfig(arm_rest_s=0.0)
    assert ControllerConfig.paper(t_th_s=0.15).t_th_s == 0.15
    with pytest.raises(ValueError, match="feature_set"):
        ControllerConfig(feature_set="colour")
    with pytest.raises(ValueError, match="classify_on"):
        ControllerConfig(classify_on="always")


def test_load_features_are_the_base_frame_load_change_and_its_rate(trained) -> None:
    model, tare, calib = trained
    assert model.feature_names == LOAD_GRASP_FEATURE_NAMES
    assert model.feature_names[:3] + model.feature_names[6:9] == LOAD_FEATURE_NAMES
    ctl = controller(model, tare, calib, t_th_s=10.0)  # never releases: forces stay visible
    cal = ctl.calibration
    assert cal is not None and cal.feature_noise_covs["load"].shape == (3, 3)
    assert cal.feature_noise_covs["load_grasp"].shape == (6, 6)
    # At rest the features are near zero; in a back pull the state's position part is the
    # window-mean change of the scaled load force sum_j s_j ^B f_j from rest.
    rest = [ctl.step(f) for f in grasp_frames(6.0 + DT, 1.0, np.random.default_rng(4))]
    assert np.abs(rest[-1].features[:3]).max() < 0.05
    pull = [ctl.step(f) for f in perturbation_frames(7.0 + DT, "back", np.random.default_rng(5))]
    expected = (
        np.mean([cal.force_scale @ r.tip_force_B_N for r in pull[-5:]], axis=0)
        - cal.force_scale @ cal.estimated_force_B_N
    )
    np.testing.assert_allclose(pull[-1].features[:3], expected, atol=0.05)
    assert np.abs(expected).max() > 0.5  # the pull is well above that tolerance
    assert np.abs(pull[-1].features[6:9]).max() < 0.5  # held: the rate has settled
    # The synthetic hand does not move: its grasp centre stays where it was calibrated. The
    # classifier sees the centre's displacement, not its rate (9 of the filter's 12 numbers).
    assert pull[-1].features.shape == (9,)
    assert np.abs(pull[-1].features[3:6]).max() < 0.05


def test_back_pull_releases_others_do_not(trained) -> None:
    model, tare, calib = trained
    rng = np.random.default_rng(21)
    for kind in ("front", "up", "down", "joint_grasp"):
        ctl = controller(model, tare, calib)
        results = [ctl.step(f) for f in perturbation_frames(6.0 + DT, kind, rng)]
        assert not any(r.released for r in results), kind
    ctl = controller(model, tare, calib)
    results = [ctl.step(f) for f in perturbation_frames(6.0 + DT, "back", rng)]
    first = next(r for r in results if r.released)
    first_event = next(r.timestamp_s for r in results if r.event)
    assert first.release_time_s - first_event >= 0.25 - 1e-9


def test_a_grasp_whose_thumb_does_not_oppose_the_fingers_is_never_handed_over(trained) -> None:
    """``max_contact_opposition_deg``: the calibration measures how far the thumb is from
    opposing the fingers (Eq. 5's directions); beyond the limit a back pull never releases,
    the grasp holds; the measure survives a calibration record; the paper's method has no
    such gate."""
    from letgo.core.frames import SensorFrame
    from letgo.core.kinematics import PINCH_POSE_RAD, joint_vector

    model, tare, calib = trained
    ctl = controller(model, tare, calib)
    opposition = ctl.calibration.contact_opposition_deg
    assert 10.0 < opposition < 40.0  # the synthetic pinch (the simulator's cube grasp)
    again = Calibration.from_dict(ctl.calibration.to_dict())
    assert again.contact_opposition_deg == pytest.approx(opposition)

    def back(**changes) -> list:
        c = controller(model, tare, calib, **changes)
        return [c.step(f) for f in perturbation_frames(6.0 + DT, "back", np.random.default_rng(21))]

    assert any(r.released for r in back(max_contact_opposition_deg=opposition + 1.0))
    held = back(max_contact_opposition_deg=opposition - 1.0)
    assert not any(r.released for r in held)
    assert any(r.direction == "back" for r in held)  # it read the pull, and held
    assert any(r.released for r in back(max_contact_opposition_deg=None))
    assert ControllerConfig.paper().max_contact_opposition_deg is None
    assert ControllerConfig.paper_like().max_contact_opposition_deg is None
    with pytest.raises(ValueError, match="opposition"):
        ControllerConfig(max_contact_opposition_deg=-1.0)
    # The model's own starting pinch: the thumb presses across the fingers, not against them.
    q = joint_vector(PINCH_POSE_RAD)
    at = [SensorFrame(f.timestamp_s, f.pdc_counts, f.electrodes_counts, q) for f in calib]
    c = HandoverController(model=model)
    c.tare(tare)
    assert c.calibrate(at).contact_opposition_deg > ControllerConfig().max_contact_opposition_deg


def test_episode_frames_are_classified_between_events_but_not_at_rest(trained) -> None:
    model, tare, calib = trained
    ctl = controller(model, tare, calib, t_th_s=10.0)
    rest = [ctl.step(f) for f in grasp_frames(6.0 + DT, 1.0, np.random.default_rng(6))]
    assert not any(r.classified for r in rest if not r.event)
    frames = perturbation_frames(7.0 + DT, "back", np.random.default_rng(7), 0.4, 1.0)
    results = [ctl.step(f) for f in frames]
    between = [r for r in results if r.classified and not r.event]
    assert between, "episode mode classifies frames without a load-force change"
    events = [r.timestamp_s for r in results if r.event]
    for r in between:  # only within quiet_reset_s of an earlier event
        assert any(0 < r.timestamp_s - t < 0.3 for t in events)
    assert not results[-1].classified  # long after the ramp: the episode is over
    paper = controller(None, tare, calib, classify_on="events")
    assert all(r.classified == r.event for r in map(paper.step, frames))


def test_release_needs_event_frames_in_the_run() -> None:
    rule = ReleaseRule("back", 0.05, min_event_frames=2)
    assert not rule.update(0.00, "back", event=True)
    for k in range(1, 10):  # a dwell on frames without a change: no release
        assert not rule.update(k * DT, "back", event=False)
    assert rule.update(0.10, "back", event=True)
    rule = ReleaseRule("back", 0.05, min_event_frames=2)
    rule.update(0.0, "back", True)
    rule.update(0.01, "front", True)  # a change of direction restarts the count too
    assert not rule.update(0.07, "back", True)
    assert rule.update(0.12, "back", True)
    # letgo's default asks for none: a gated pull's events are over before back counts.
    rule = release_rule(ControllerConfig(t_th_s=0.05), ("back", "up"))
    assert not any(rule.update(k * DT, "back", event=False) for k in range(5))
    assert rule.update(0.05, "back", event=False)


def test_evaluation_replays_the_same_rule() -> None:
    n = 40
    t = np.arange(n) * DT
    event = np.zeros(n, bool)
    event[[0, 30]] = True
    directions = ["back"] * n
    seq = DecisionSequence(
        "back", 0.0, True, t, event, directions, np.zeros((n, 2)), ("back", "front"),
        classified=np.ones(n, bool), config=ControllerConfig.paper(release_min_event_frames=2),
    )  # fmt: skip
    d, when = first_consistent(seq, 0.25, 0.5, "back")
    assert d == "back" and when == pytest.approx(0.30)  # the first event after t_th
    seq.config = ControllerConfig.paper()
    assert first_consistent(seq, 0.25, 0.5, "back")[1] == pytest.approx(0.25)
    seq.classified = None  # the paper's: event frames only
    assert first_consistent(seq, 0.25, 0.5, "back")[1] == pytest.approx(0.30)
    assert first_consistent(seq, 0.25, 0.3, "back") is None  # 0.3 s quiet: a new episode


def test_pooled_covariances_are_shared() -> None:
    rng = np.random.default_rng(0)
    X = np.vstack([rng.normal(0, 1, (200, 12)), rng.normal(3, 5, (200, 12))])
    y = ["back"] * 200 + ["front"] * 200
    own = GaussianDirectionClassifier(("back", "front")).fit(X, y)
    shared = GaussianDirectionClassifier(("back", "front"), pooling=1.0).fit(X, y)
    assert not np.allclose(own.covariances_[0], own.covariances_[1])
    np.testing.assert_allclose(shared.covariances_[0], shared.covariances_[1])
    np.testing.assert_allclose(shared.means_, own.means_)
    back = GaussianDirectionClassifier.from_dict(shared.to_dict())
    assert back.pooling == 1.0
    # A point far outside both classes: with its own broad covariance ``front`` takes it
    # whatever the side; with a shared one the nearer mean wins.
    far = np.full(12, -8.0)
    assert own.predict(far[None])[0] == "front"
    assert shared.predict(far[None])[0] == "back"
    with pytest.raises(ValueError, match="pooling"):
        GaussianDirectionClassifier(pooling=1.5)


def test_config_follows_the_model(trained) -> None:
    model, _, _ = trained
    assert ControllerConfig.paper().for_model(model).feature_set == "load_grasp"
    paper_model = GaussianDirectionClassifier(DEFAULT_CLASSES).fit(
        np.random.default_rng(1).normal(size=(60, 12)), [c for c in DEFAULT_CLASSES] * 12
    )
    cfg = ControllerConfig(t_th_s=0.15).for_model(paper_model)  # a model from before
    assert (cfg.feature_set, cfg.classify_on, cfg.release_min_event_frames) == (
        "angles",
        "events",
        1,
    )
    assert cfg.t_th_s == 0.15 and cfg.force_estimator == "eq5"  # from before the learnt one
    learnt = GaussianDirectionClassifier(DEFAULT_CLASSES, feature_names=FEATURE_SETS["load"])
    learnt.fit(np.random.default_rng(2).normal(size=(60, 6)), [c for c in DEFAULT_CLASSES] * 12)
    learnt.metadata = {"controller_config": {"force_estimator": "learnt", "classify_on": "episode"}}
    assert ControllerConfig.paper().for_model(learnt).force_estimator == "learnt"
    paper_trained = dict(learnt.metadata["controller_config"], force_estimator="eq5")
    learnt.metadata = {"controller_config": paper_trained}
    assert ControllerConfig().for_model(learnt).force_estimator == "eq5"
    # Its episodes: Eq. 6's alone for a model from before the ramp event, else as trained.
    assert ControllerConfig().for_model(learnt).ramp_event_window_s is None
    learnt.metadata = {
        "controller_config": dict(paper_trained, ramp_event_window_s=0.3, ramp_event_N=0.2)
    }
    cfg = ControllerConfig(ramp_event_window_s=None).for_model(learnt)
    assert (cfg.ramp_event_window_s, cfg.ramp_event_N) == (0.3, 0.2)
    assert set(FEATURE_SETS) == {"angles", "load", "load_grasp"}
    assert FEATURE_SETS["angles"] == FEATURE_NAMES
    with pytest.raises(ValueError, match="feature set"):
        HandoverController(model=paper_model)  # default load config, angle model


def test_load_features_hold_on_faults_and_roundtrip() -> None:
    cfg = synthetic_config()
    model, tare, calib = train_synthetic_model(2, 3, cfg)
    ctl = HandoverController(model=model, config=cfg)
    ctl.tare(tare)
    cal = ctl.calibrate(calib)
    again = Calibration.from_dict(cal.to_dict())
    for feature_set in ("load", "load_grasp"):
        np.testing.assert_allclose(
            again.feature_noise_covs[feature_set], cal.feature_noise_covs[feature_set]
        )
    np.testing.assert_allclose(again.grasp_centre_B_m, cal.grasp_centre_B_m)
    assert np.isfinite(cal.grasp_centre_B_m).all()
    # A record from when load_grasp was load_motion (with the centre's rate): the same
    # load-and-centre noise under the old name, read as load_grasp's.
    renamed = cal.to_dict()
    renamed["feature_noise_covs"]["load_motion"] = renamed["feature_noise_covs"].pop("load_grasp")
    np.testing.assert_allclose(
        Calibration.from_dict(renamed).feature_noise_covs["load_grasp"],
        cal.feature_noise_covs["load_grasp"],
    )
    # A record from before the grasp motion: refused by load_grasp, clearly, not NaN features.
    old = cal.to_dict()
    old.pop("grasp_centre_B_m")
    older = Calibration.from_dict(old)
    assert np.isnan(older.grasp_centre_B_m).all()
    with pytest.raises(CalibrationError, match="load_grasp"):
        ctl.load_calibration(older, calib[-1].joint_positions_rad)
    ctl.load_calibration(cal, calib[-1].joint_positions_rad)
    frames = perturbation_frames(6.0 + DT, "back", np.random.default_rng(9))
    for f in frames[:10]:
        ctl.step(f)
    bad = frames[10]
    el = bad.electrodes_counts.copy()
    el[0, 0] = math.nan
    r = ctl.step(type(bad)(bad.timestamp_s, bad.pdc_counts, el, bad.joint_positions_rad))
    assert r.fault is not None
    assert not any(ctl.step(f).released for f in frames[11:])


def test_release_needs_the_load_to_move_the_trained_way(trained) -> None:
    """``release_max_angle_deg``: h* counts only while the load change since the episode
    began lies near the model's pull direction (needs a calibration in newtons)."""
    import copy

    model, tare, calib = trained

    def run(direction: np.ndarray | None, **changes) -> list:
        m = copy.deepcopy(model)
        m.metadata.pop("pull_direction_B", None)
        if direction is not None:
            m.metadata["pull_direction_B"] = direction.tolist()
        ctl = scaled_controller(m, tare, calib, **changes)
        assert ctl.calibration is not None and ctl.calibration.scaled_to_newtons
        frames = perturbation_frames(6.0 + DT, "back", np.random.default_rng(12), 0.4, 0.6)
        return [ctl.step(f) for f in frames]

    probe = run(None, t_th_s=10.0, release_max_angle_deg=None)
    pulled = probe[-1].pull_B_N
    assert pulled is not None and np.linalg.norm(pulled) > 0.01
    assert all(r.pull_cos == 1.0 for r in probe)  # no gate: nothing to compare with
    # As training does: the mean direction of the pull's counted frames.
    u = np.asarray(pull_direction([r.pull_B_N / r.pull_N for r in probe if r.pull_N > 0.01]))
    assert any(r.released for r in run(u))
    assert not any(r.released for r in run(-u))  # the load moved the other way: hold
    assert not any(r.released for r in run(None))  # no trained direction: hold
    assert any(r.released for r in run(None, release_max_angle_deg=None))
    cfg = ControllerConfig().for_model(model)  # the synthetic model records no direction
    assert cfg.release_max_angle_deg is None


def test_no_release_once_a_finger_has_lost_contact(trained) -> None:
    from conftest import GRASP_FORCE_E, PUSH_E, make_frame

    model, tare, calib = trained
    rng = np.random.default_rng(13)

    def frames(lose_thumb: bool) -> list:
        out = []
        for k in range(80):
            f = GRASP_FORCE_E + PUSH_E["back"] * min(1.0, k * DT / 0.4)
            if lose_thumb and k >= 15:
                f = f.copy()
                f[0] = 0.0
            out.append(make_frame(6.0 + DT * (k + 1), f, rng=rng))
        return out

    ctl = controller(model, tare, calib)
    assert any(ctl.step(f).released for f in frames(False))
    ctl = controller(model, tare, calib)
    results = [ctl.step(f) for f in frames(True)]
    assert not any(r.released for r in results)
    assert not results[-1].in_contact and results[0].in_contact
    ctl = controller(model, tare, calib, release_needs_contact=False)
    assert ControllerConfig.paper().release_needs_contact is False
    ungated = [ctl.step(f) for f in frames(True)]
    assert any(not r.in_contact for r in ungated)  # still measured, no longer a gate:
    assert any(r.released for r in ungated)  # the two fingers left read as the pull


def test_an_episode_identified_as_another_pull_never_releases_until_a_new_one() -> None:
    """``lock_on``: up held for t_th, then back for far longer than t_th: no release; after a
    new episode back releases. The offline rule must agree frame for frame."""
    stream = [(k * DT, "up") for k in range(30)] + [(0.30 + k * DT, "back") for k in range(40)]
    rule = ReleaseRule("back", 0.25, lock_on=("front", "up", "down"))
    assert not any(rule.update(t, d) for t, d in stream)
    assert rule.locked
    rule.new_episode()
    assert not rule.locked
    assert any(rule.update(1.0 + k * DT, "back") for k in range(30))
    # Up for less than t_th does not lock: the paper's rule, a restart of the clock.
    short = [(k * DT, "up") for k in range(20)] + [(0.20 + k * DT, "back") for k in range(30)]
    rule = ReleaseRule("back", 0.25, lock_on=("up",))
    assert any(rule.update(t, d) for t, d in short)
    assert rule.release_time_s == pytest.approx(0.45)
    assert not ReleaseRule("back", 0.25).lock_on  # the paper's rule by default

    seq = stream_sequence(stream, ControllerConfig.paper(release_lock_directions=("up",)))
    assert release_time(seq) is None
    assert first_consistent(seq, 0.25, 0.5, "back") is not None  # identification: unaffected
    assert release_time(seq, release_lock_directions=()) == pytest.approx(0.55)


def test_a_shorter_lock_dwell_locks_an_up_pull_held_for_less_than_t_th() -> None:
    """``lock_after_s``: up held 0.19 s, less than t_th, then back: the paper's dwell releases
    (above), a 0.15 s lock dwell holds, in the rule, the sequential rule and offline alike."""
    from letgo.core.release import SequentialReleaseRule

    short = [(k * DT, "up") for k in range(20)] + [(0.20 + k * DT, "back") for k in range(40)]
    rule = ReleaseRule("back", 0.25, lock_on=("up",), lock_after_s=0.15)
    assert not any(rule.update(t, d) for t, d in short)
    assert rule.locked
    lax = ReleaseRule("back", 0.25, lock_on=("up",), lock_after_s=0.2)
    assert any(lax.update(t, d) for t, d in short)  # 0.19 s < 0.2 s: no lock
    strong = [-0.1, -10.0]  # log posterior (back, up) on the back frames
    seq_rule = SequentialReleaseRule("back", ("back", "up"), 1e-3, 5.0, ("up",), 0.25, 0.15)
    assert not any(
        seq_rule.update(t, d, True, strong if d == "back" else strong[::-1]) for t, d in short
    )
    locked = ControllerConfig.paper(release_lock_directions=("up",), release_lock_after_s=0.15)
    seq = stream_sequence(short, locked)
    assert release_time(seq) is None
    # t_th: up never held long enough to lock
    assert release_time(seq, release_lock_after_s=None) == pytest.approx(0.45)
    for bad in (-0.1, math.nan):
        with pytest.raises(ValueError, match="lock_after_s"):
            ReleaseRule("back", 0.25, lock_on=("up",), lock_after_s=bad)
        with pytest.raises(ValueError, match="lock_after_s"):
            SequentialReleaseRule("back", ("back", "up"), lock_on=("up",), lock_after_s=bad)


def test_a_struck_frame_locks_the_episode_until_a_new_one() -> None:
    """While the grip reflex is active the controller passes ``STRUCK``: the episode can no
    longer release, even once the reflex has ended and ``back`` holds for far longer than
    t_th (a bump can leave the object settled at an offset that reads as a pull); a new
    episode can. The same in the rule, the sequential rule and offline."""
    from letgo.core.release import STRUCK, SequentialReleaseRule

    stream = (
        [(k * DT, "back") for k in range(5)]
        + [(0.05 + k * DT, STRUCK) for k in range(3)]
        + [(0.08 + k * DT, "back") for k in range(60)]
    )
    rule = ReleaseRule("back", 0.25)
    assert not any(rule.update(t, d) for t, d in stream)
    rule.new_episode()
    assert any(rule.update(1.0 + k * DT, "back") for k in range(30))
    evidence = [-0.5, -3.0]  # 0.5 per frame: 14 frames reach log(1000)
    seq_rule = SequentialReleaseRule("back", ("back", "up"), 1e-3, 5.0)
    assert not any(seq_rule.update(t, d, True, evidence) for t, d in stream)
    seq_rule.new_episode()
    assert any(seq_rule.update(1.0 + k * DT, "back", True, evidence) for k in range(20))
    seq = stream_sequence(stream, ControllerConfig.paper(), "bump")
    assert release_time(seq) is None
    seq.release_input = ["back"] * len(stream)  # without the reflex's frames: released
    assert release_time(seq) is not None


def test_the_controller_locks_the_release_on_other_pulls_except_its_own(trained) -> None:
    assert ControllerConfig().release_lock_directions == ("front", "up", "down", "relax")
    assert ControllerConfig.paper().release_lock_directions == ()
    model, tare, calib = trained
    ctl = controller(model, tare, calib, release_direction="up")
    assert ctl._p.release.lock_on == ("front", "down", "relax")  # h* itself never locks
    assert ctl._p.release.lock_after_s == ControllerConfig().release_lock_after_s
    ctl = controller(model, tare, calib, release_rule="sequential", release_lock_after_s=0.1)
    assert ctl._p.release.lock_after_s == 0.1


def test_sequential_rule_accumulates_evidence_restarts_and_locks() -> None:
    from letgo.core.release import SequentialReleaseRule

    classes = ("back", "up", "joint_grasp")
    strong = [0.0, -10.0, -10.0]  # 10 nats for back per frame: 2 nats per frame with m = 5
    rule = SequentialReleaseRule("back", classes, alpha=1e-3, dependence_frames=5.0)
    times = [k * DT for k in range(10)]
    fired = [rule.update(t, "back", True, strong) for t in times]
    assert fired.index(True) == 3  # log(1000) = 6.9 nats: the fourth frame
    rule.reset()
    rule.update(0.0, "back", True, strong)
    rule.update(0.01, "<weak>", True, strong)  # a gate stops h*: the evidence starts again
    assert rule.evidence == 0.0
    assert not any(rule.update(0.02 + k * DT, "back", True, strong) for k in range(3))
    locked = SequentialReleaseRule("back", classes, 1e-3, 5.0, lock_on=("up",), t_th_s=0.1)
    for k in range(11):  # up identified for t_th
        locked.update(k * DT, "up", True, [-10.0, 0.0, -10.0])
    assert locked.locked
    assert not any(locked.update(0.2 + k * DT, "back", True, strong) for k in range(20))
    locked.new_episode()
    assert any(locked.update(1.0 + k * DT, "back", True, strong) for k in range(5))
    with pytest.raises(ValueError, match="alpha"):
        SequentialReleaseRule("back", classes, alpha=0.0)
    with pytest.raises(ValueError, match="release_rule"):
        ControllerConfig(release_rule="coin")


def test_the_controller_runs_the_sequential_rule_the_evaluation_replays(trained) -> None:
    """With ``release_rule="sequential"`` a back pull releases, others do not, and the offline
    rule over the frames of a never-releasing run releases on the same frame."""
    from letgo.analysis.evaluation import sprt_release

    model, tare, calib = trained
    rng = np.random.default_rng(22)
    for kind in ("front", "up", "down", "joint_grasp"):
        ctl = controller(model, tare, calib, release_rule="sequential")
        assert not any(ctl.step(f).released for f in perturbation_frames(6.0 + DT, kind, rng))
    frames = perturbation_frames(6.0 + DT, "back", rng)
    ctl = controller(model, tare, calib, release_rule="sequential")
    online = next(r.release_time_s for r in map(ctl.step, frames) if r.released)
    never = controller(model, tare, calib, t_th_s=1e9)
    steps = [never.step(f) for f in frames]
    logp = np.array(
        [np.log(r.posterior) if r.classified else np.full(len(model.classes), np.nan)
         for r in steps]
    )  # fmt: skip
    directions = [r.direction if r.classified else None for r in steps]
    seq = DecisionSequence(
        "back", frames[0].timestamp_s, True, np.array([r.timestamp_s for r in steps]),
        np.array([r.event for r in steps]), directions, logp, tuple(model.classes),
        classified=np.array([r.classified for r in steps]), config=ControllerConfig(),
        release_input=[r.release_input for r in steps],
        release_event=np.array([r.release_event for r in steps]),
        new_episode=np.array([r.new_episode for r in steps]),
    )  # fmt: skip
    offline = sprt_release(seq, 1e-3, 5.0)
    assert offline == pytest.approx(online, abs=1e-9)
    # t_th = inf holds whatever the rule (the ROS node's state while no goal is active).
    idle = controller(model, tare, calib, release_rule="sequential", t_th_s=math.inf)
    assert not any(idle.step(f).released for f in frames)


def test_the_papers_method_as_the_paper_states_it_beside_the_paper_like_baseline() -> None:
    """``paper()``: five events, Eq. 7-8 without forgetting or floor, no letgo gate;
    ``paper_like()`` keeps letgo's classifier details on the paper's pipeline."""
    from letgo.sim.training import RELAX, _classifier

    strict, like = ControllerConfig.paper(), ControllerConfig.paper_like()
    assert (strict.posterior_forgetting, strict.posterior_floor, strict.min_pull_N) == (1.0, 0, 0)
    assert not strict.training_relax_class and like.training_relax_class
    assert like.posterior_forgetting < 1.0 and like.min_pull_N > 0
    for cfg in (strict, like):  # the rest of the paper's pipeline is shared
        assert (cfg.feature_set, cfg.classify_on, cfg.release_lock_directions) == (
            "angles", "events", ()
        )  # fmt: skip
        assert cfg.impact_rate_N_per_s is None and not cfg.release_needs_contact
    assert tuple(_classifier(strict).classes) == DEFAULT_CLASSES
    assert RELAX in _classifier(like).classes
    model, tare, calib = train_synthetic_model(3)
    ctl = HandoverController(model=model, config=ControllerConfig.paper().for_model(model))
    ctl.tare(tare)
    ctl.calibrate(calib)
    assert (ctl._p.bayes.forgetting, ctl._p.bayes.floor) == (1.0, 0.0)


def test_arm_measures_the_rest_again_from_a_quiet_spell(trained) -> None:
    """A weight turned since calibration (a steady offset of the fingertip forces) is no
    pull once the handover is armed there: HandoverController.arm()."""
    from letgo.analysis.synthetic import PUSH_E, make_frame

    model, tare, calib = trained
    rng = np.random.default_rng(5)
    t0 = calib[-1].timestamp_s + DT
    offset = GRASP_FORCE_E + 0.8 * PUSH_E["back"]  # the grasp's forces, turned

    def run(arm: bool, **changes) -> tuple[HandoverController, list]:
        ctl = controller(model, tare, calib, t_th_s=10.0, **changes)
        ctl.arm() if arm else ctl.reset()
        out = [ctl.step(make_frame(t0 + k * DT, offset, rng=rng)) for k in range(60)]
        return ctl, out

    _, calibrated = run(arm=False)
    ctl, armed = run(arm=True)
    load_N = [np.linalg.norm(s.features[:3]) for s in (calibrated[-1], armed[-1])]
    assert load_N[0] > 0.3 and load_N[1] < 0.05 * load_N[0]  # the offset read, then not
    assert not any(s.classified for s in armed[:10])  # nothing decided before the rest
    # A fault cleared keeps the rest arm() measured.
    ctl.clear_fault()
    later = [ctl.step(make_frame(t0 + (60 + k) * DT, offset, rng=rng)) for k in range(10)]
    assert np.linalg.norm(later[-1].features[:3]) < 0.05 * load_N[0]
    # Without arm_rest_s (the paper's way) arm() is reset().
    _, kept = run(arm=True, arm_rest_s=None)
    assert np.linalg.norm(kept[-1].features[:3]) == pytest.approx(load_N[0], rel=0.2)


def test_arm_waits_for_the_load_to_settle_before_it_takes_the_rest(trained) -> None:
    """An event while the rest is measured (the grasp still settling, or a pull already)
    starts the measure again: nothing is classified meanwhile, and the rest is where the
    load settled, not where it was when the handover armed."""
    from letgo.analysis.synthetic import PUSH_E, make_frame

    model, tare, calib = trained
    rng = np.random.default_rng(6)
    t0 = calib[-1].timestamp_s + DT
    ctl = controller(model, tare, calib, t_th_s=10.0)
    ctl.arm()
    settling = perturbation_frames(t0, "back", rng, rise_s=0.4, hold_s=0.0)
    out = [ctl.step(f) for f in settling]
    assert any(s.event for s in out) and not any(s.classified for s in out)
    settled = GRASP_FORCE_E + PUSH_E["back"]
    t1 = settling[-1].timestamp_s + DT
    out = [ctl.step(make_frame(t1 + k * DT, settled, rng=rng)) for k in range(40)]
    assert np.linalg.norm(out[-1].features[:3]) < 0.05


def _with_zeros(frame, finger: int, electrodes: list[int], high: bool = False):
    """``frame`` with ``electrodes`` of ``finger`` at 0 counts (and its first at 4095)."""
    el = frame.electrodes_counts.copy()
    el[finger, electrodes] = 0.0
    if high:
        el[finger, 0] = 4095.0
    return type(frame)(frame.timestamp_s, frame.pdc_counts, el, frame.joint_positions_rad)


def test_an_overload_is_held_through_and_counts_towards_no_release(trained) -> None:
    """``max_overload_s``: electrodes driven to 0 counts for a while (a hard press, as bumps
    give the simulated thumb) raise no fault; the controller holds as on any frame, and the
    frames count towards no release: a back pull whose dwell they fall into releases only
    ``t_th`` after the last of them."""
    model, tare, calib = trained
    frames = perturbation_frames(6.0 + DT, "back", np.random.default_rng(31))
    ref = controller(model, tare, calib)
    clean = [ref.step(f) for f in frames]
    k_rel = next(k for k, r in enumerate(clean) if r.released)
    ctl = controller(model, tare, calib)
    hit = range(k_rel - 3, k_rel + 1)  # the last frames of the dwell, the release's own too
    results = []
    for k, f in enumerate(frames):
        results.append(ctl.step(_with_zeros(f, 0, [7, 9]) if k in hit else f))
        assert ctl.validator.overloaded == (k in hit)
    assert all(r.fault is None for r in results)
    assert all(results[k].release_input == "<returning>" for k in hit if results[k].classified)
    first = next(k for k, r in enumerate(results) if r.released)
    t_last = frames[hit[-1]].timestamp_s
    assert results[first].timestamp_s - t_last > 0.25 - 1e-9
    # The efforts on an overloaded frame are Eq. 2's, as on any frame: the hand holds.
    assert all(np.abs(results[k].efforts_Nm).sum() > 0 for k in hit)


def test_an_electrode_stuck_at_the_rail_or_a_wider_saturation_is_a_fault(trained) -> None:
    """An overload lasts at most ``max_overload_s``: an electrode that stays at 0 latches
    ``SATURATED`` on the first frame beyond 0.5 s. Too many electrodes of a finger at 0, one
    at 4095, or a PDC at a rail latch at once; so does any rail with the paper's method or in
    the calibration's frames."""
    from letgo.core.calibration import CalibrationError
    from letgo.core.faults import FaultKind

    model, tare, calib = trained
    frames = perturbation_frames(6.0 + DT, "back", np.random.default_rng(31))
    ctl = controller(model, tare, calib)
    results = [ctl.step(_with_zeros(f, 1, [4])) for f in frames]
    faulted = [k for k, r in enumerate(results) if r.fault is not None]
    assert faulted and results[faulted[0]].fault.kind is FaultKind.SATURATED
    span = results[faulted[0]].timestamp_s - results[0].timestamp_s
    assert 0.5 < span <= 0.5 + 1.5 * DT and "500 ms" in results[faulted[0]].fault.message
    assert not any(r.released for r in results)
    for bad in (
        _with_zeros(frames[8], 0, list(range(7))),  # 7 of 19: not a press
        _with_zeros(frames[8], 0, [7], high=True),  # a channel at the top rail
    ):
        ctl = controller(model, tare, calib)
        for f in frames[:8]:
            ctl.step(f)
        assert ctl.step(bad).fault.kind is FaultKind.SATURATED
    ctl = controller(model, tare, calib)
    for f in frames[:8]:
        ctl.step(f)
    pdc = frames[8].pdc_counts.copy()
    pdc[2] = 0.0
    f8 = _with_zeros(frames[8], 0, [7])
    f8 = type(f8)(f8.timestamp_s, pdc, f8.electrodes_counts, f8.joint_positions_rad)
    assert ctl.step(f8).fault.kind is FaultKind.SATURATED
    paper = controller(model, tare, calib, max_overload_s=None)
    for f in frames[:8]:
        paper.step(f)
    assert paper.step(_with_zeros(frames[8], 0, [7])).fault.kind is FaultKind.SATURATED
    assert ControllerConfig.paper().max_overload_s is None
    assert ControllerConfig().max_overload_s == 0.5
    with pytest.raises(ValueError, match="max_overload_s"):
        ControllerConfig(max_overload_s=0.0)
    fresh = HandoverController(model=model, config=synthetic_config())
    fresh.tare(tare)
    bad_calib = list(calib)
    bad_calib[100] = _with_zeros(calib[100], 0, [7])
    with pytest.raises(CalibrationError, match="0 or 4095"):
        fresh.calibrate(bad_calib)


def test_a_relax_lock_is_lifted_by_a_pull_from_the_rest_only(trained) -> None:
    """``release_unlock_from_rest``: a backward pull whose first frames read ``relax`` (the
    lock of a push's end) releases once its load has moved from the rest the trained way, while
    it still rises (``release_unlock_min_rate_N_per_s``); the same pull measured as going back
    only *to* the rest, a lock by another direction, or the switch emptied keeps the lock.
    The rule names what locked it (``locked_by``)."""
    model, tare, calib = trained
    frames, probe, end_load_N, m, start = probed_back_pull(model, tare, calib)
    assert not any(r.new_episode for r in probe[start + 1 :])

    def run(locked_by: str, to_rest: bool = False, **changes) -> list:
        ctl = scaled_controller(m, tare, calib, **changes)
        if to_rest:  # the rest lies where the pull ends: its load only returns to the rest
            ctl._p.rest_scaled_load[:3] = end_load_N
        out = []
        for k, f in enumerate(frames()):
            if k == start + 1:  # the pull's first frames were identified as a lock direction
                ctl._p.release.locked, ctl._p.release.locked_by = True, locked_by
            out.append(ctl.step(f))
        return out

    lifted = run("relax")
    assert any(r.released for r in lifted)
    assert any(r.new_episode for r in lifted[start + 1 :])  # the lift restarts the rule
    assert not any(r.released for r in run("front"))
    assert not any(r.released for r in run("relax", release_unlock_from_rest=()))
    assert not any(r.released for r in run("relax", to_rest=True))
    # The lift needs the load still moving towards the pull: at a rate no pull reaches, none.
    assert not any(r.released for r in run("relax", release_unlock_min_rate_N_per_s=1e3))
    assert any(r.released for r in run("relax", release_unlock_min_rate_N_per_s=None))
    assert ControllerConfig.paper().release_unlock_from_rest == ()
    assert ControllerConfig.paper().release_unlock_min_rate_N_per_s is None
    with pytest.raises(ValueError, match="release_unlock_min_rate_N_per_s"):
        ControllerConfig(release_unlock_min_rate_N_per_s=-1.0)
    with pytest.raises(ValueError, match="grip reflex"):
        ControllerConfig(release_unlock_from_rest=("<struck>",))
    rule = ReleaseRule("back", 0.25, lock_on=("up", "relax"), lock_after_s=0.1)
    for k in range(12):
        rule.update(k * DT, "up")
    for k in range(12):
        rule.update(0.12 + k * DT, "relax")
    assert rule.locked and rule.locked_by == "relax"  # the latest lock names it
    rule.new_episode()
    assert not rule.locked and rule.locked_by is None


def test_a_struck_lock_is_lifted_by_a_pull_from_where_the_object_settled(trained) -> None:
    """``impact_unlock_settle_s``: the grip reflex's lock (``STRUCK``) is lifted by a backward
    pull measured from where the struck object settled, not by one that only goes back to it,
    nor before the object has settled; and the controller takes that load
    ``impact_unlock_settle_s`` after its reflex has ended, once per reflex."""
    from letgo.analysis.synthetic import PUSH_E, make_frame
    from letgo.core.release import STRUCK

    model, tare, calib = trained
    frames, probe, end_load_N, m, start = probed_back_pull(model, tare, calib)
    assert not any(r.struck for r in probe)  # the pull itself is no impact

    def run(settled: str | None) -> list:
        # 0.3 N: the filtered load overshoots the end of the 2.6 N ramp by a little.
        ctl = scaled_controller(m, tare, calib, min_pull_N=0.3)
        out = []
        for k, f in enumerate(frames()):
            if k == start + 1:  # a bump's reflex locked the episode the pull falls in
                ctl._p.release.locked, ctl._p.release.locked_by = True, STRUCK
                ctl._p.impact_base_N = {
                    "at rest": ctl._p.rest_scaled_load[:3].copy(),  # settled where it rested
                    "where the pull ends": end_load_N,  # the pull only goes back to it
                    None: None,  # not settled yet
                }[settled]
            out.append(ctl.step(f))
        return out

    lifted = run("at rest")
    assert any(r.released for r in lifted)
    assert any(r.new_episode for r in lifted[start + 1 :])
    assert not any(r.released for r in run("where the pull ends"))
    assert not any(r.released for r in run(None))

    # The controller's own base: a one-frame jump of the load is an impact.
    rng = np.random.default_rng(3)
    t0 = calib[-1].timestamp_s + DT
    bump = [1.0 if 20 <= k < 22 else 0.0 for k in range(80)]
    stream = [
        make_frame(t0 + k * DT, GRASP_FORCE_E + b * 2.0 * PUSH_E["up"], rng=rng, noise_counts=0.5)
        for k, b in enumerate(bump)
    ]
    for settle_s in (0.1, None):
        ctl = scaled_controller(m, tare, calib, t_th_s=10.0, impact_unlock_settle_s=settle_s)
        bases, struck = [], []
        for f in stream:
            struck.append(ctl.step(f).struck)
            bases.append(None if ctl._p.impact_base_N is None else ctl._p.impact_base_N.copy())
        assert any(struck)
        if settle_s is None:
            assert all(b is None for b in bases)
            continue
        hit = struck.index(True)  # the impact's frame: the reflex ends impact_hold_s later
        taken = stream[hit].timestamp_s + ControllerConfig().impact_hold_s + settle_s
        first = next(k for k, b in enumerate(bases) if b is not None)
        assert stream[first - 1].timestamp_s < taken - 1e-9 <= stream[first].timestamp_s
        assert all(np.array_equal(b, bases[first]) for b in bases[first:])  # taken once
    with pytest.raises(ValueError, match="impact_unlock_settle_s"):
        ControllerConfig(impact_unlock_settle_s=-0.1)
    assert ControllerConfig.paper().impact_unlock_settle_s is None


def test_the_pull_gate_reads_the_filtered_load_not_one_frame(trained) -> None:
    """``release_max_angle_deg`` with the load features: the angle gate reads the Kalman-
    filtered load, so a pull whose single frames' load flickers across the gate (never clear
    of it for ``t_th``) is released; the gate's load is the filter's state plus the rest."""
    import copy

    from letgo.analysis.synthetic import GRASP_FORCE_E as GRASP_E
    from letgo.analysis.synthetic import PUSH_E, make_frame

    model, tare, calib = trained
    rng = np.random.default_rng(12)
    frames = [
        make_frame(6.0 + DT + k * DT, GRASP_E + 0.7 * PUSH_E["back"] * min(1.0, k * DT / 0.4),
                   rng=rng, noise_counts=4.0)
        for k in range(120)
    ]  # fmt: skip

    def run(m, **changes) -> tuple[HandoverController, list, list]:
        # The stream's 4-count noise moves one frame's load by up to a newton, which the grip
        # reflex (0.8 N between frames) would take for impacts: off, it is not what is tested.
        ctl = scaled_controller(m, tare, calib, impact_rate_N_per_s=None, **changes)
        out, raw = [], []
        for f in frames:
            out.append(ctl.step(f))
            raw.append(np.array(ctl._p.load_N))  # the frame's own load (newtons)
            np.testing.assert_allclose(
                ctl._p.gate_load_N, ctl._p.kalman.x[:3] + ctl._p.rest_scaled_load[:3]
            )
        return ctl, out, raw

    _, probe, raw = run(model, t_th_s=10.0, release_max_angle_deg=None)
    u = np.asarray(pull_direction([r.pull_B_N / r.pull_N for r in probe if r.pull_N > 0.01]))
    m = copy.deepcopy(model)
    m.metadata["pull_direction_B"] = u.tolist()
    start = [r.new_episode for r in probe].index(True)
    # One frame's load against the frame before the episode, as the gate read it before:
    # beyond 15 degrees often enough that no 0.25 s run of frames is ever clear of it.
    d = np.array(raw[start:]) - raw[start - 1]
    beyond = np.degrees(np.arccos(np.clip(d @ u / np.linalg.norm(d, axis=1), -1, 1))) > 15.0
    clear = max(len(run_) for run_ in "".join("x" if b else "." for b in beyond).split("x"))
    assert beyond.sum() > 20 and clear < round(0.25 / DT)
    _, gated, _ = run(m, release_max_angle_deg=15.0)
    assert any(r.released for r in gated)


def test_an_episode_open_while_the_rest_is_measured_takes_its_base_from_the_frames(
    trained,
) -> None:
    """While :meth:`~HandoverController.arm` measures the rest the filter is not updated, so
    the pull gates read the frame's load: an episode that opens then, as the grasp settles
    at a turned weight, and is still classified once the rest is known, measures its pull
    from the load where it began, not from the calibration's rest (the turned weight, read
    as a pull)."""
    from letgo.analysis.synthetic import PUSH_E, make_frame

    model, tare, calib = trained
    rng = np.random.default_rng(7)
    # A rest over 0.2 s: the load-change detector, which needs 0.1 s of frames after arm(),
    # can fire while it is measured (at the default 0.1 s it cannot yet), and an episode
    # (0.3 s without an event ends one) can outlast it.
    ctl = scaled_controller(model, tare, calib, t_th_s=10.0, arm_rest_s=0.2)
    ctl.arm()
    calibration_rest_N = ctl._p.rest_scaled_load[:3].copy()
    turned = GRASP_FORCE_E + 0.8 * PUSH_E["back"]  # the weight turned by the approach
    settled = turned + 0.3 * PUSH_E["up"]  # where the grasp settles
    out, frame_load_N, base_N, opened = [], [], None, None
    t = calib[-1].timestamp_s + DT

    def step(force) -> None:
        nonlocal t, base_N, opened
        resting = ctl._p.resting is not None
        out.append(ctl.step(make_frame(t, force, rng=rng, noise_counts=0.5)))
        frame_load_N.append(np.array(ctl._p.load_N))
        t += DT
        if resting:
            np.testing.assert_array_equal(ctl._p.gate_load_N, ctl._p.load_N)
            if out[-1].new_episode:
                base_N, opened = np.array(ctl._p.episode_load_N), len(out) - 1

    for k in range(40):  # the grasp settles while the rest is measured
        step(turned + (settled - turned) * k / 40)
    while ctl._p.resting is not None and len(out) < 200:
        step(settled)
    for _ in range(10):  # the episode's frames go on being classified once the rest is known
        step(settled)
    assert base_N is not None and opened is not None and ctl._p.resting is None
    episode = out[opened:]
    assert not any(s.new_episode for s in episode[1:])  # the episode outlasted the rest
    # The turned weight is far from the calibration's rest; the base is the frame before.
    turn_N = float(np.linalg.norm(frame_load_N[opened - 1] - calibration_rest_N))
    assert turn_N > 0.3
    np.testing.assert_allclose(base_N, frame_load_N[opened - 1])
    pulls = [s.pull_N for s in episode if s.classified]
    assert pulls and max(pulls) < 0.5 * turn_N
