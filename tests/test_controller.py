"""The streaming controller: calibration, the whole of Algorithm 1, and every fault case.

These run the paper's method (``ControllerConfig.paper()``); ``test_beyond_paper.py`` runs
the defaults (per-finger force features, classification over the episode)."""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
import pytest

from conftest import (
    GRASP_FORCE_E,
    Q_PINCH,
    grasp_frames,
    make_frame,
    perturbation_frames,
    rest_frames,
)
from letgo.core.calibration import CalibrationError
from letgo.core.classifier import DEFAULT_CLASSES, GaussianDirectionClassifier
from letgo.core.controller import ControllerConfig, HandoverController, NotCalibratedError
from letgo.core.faults import FaultKind
from letgo.core.frames import JOINT_NAMES, FrameError, SensorFrame

DT = 0.01
perturbation = perturbation_frames


def calibrated(model: GaussianDirectionClassifier | None = None, **config) -> HandoverController:
    rng = np.random.default_rng(7)
    ctl = HandoverController(model=model, config=ControllerConfig.paper(**config))
    ctl.tare(rest_frames(0.0, 1.0, rng))
    ctl.calibrate(grasp_frames(1.0, 5.0, rng))
    return ctl


@pytest.fixture(scope="module")
def model() -> GaussianDirectionClassifier:
    """Trained as the paper did: event frames of each push, fixed-rate joint grasp."""
    rng = np.random.default_rng(11)
    X, y = [], []
    for trial in range(6):
        for kind in DEFAULT_CLASSES:
            ctl = calibrated()
            t0 = 6.0 + DT
            for r in (ctl.step(f) for f in perturbation(t0, kind, rng, rise_s=0.3 + 0.05 * trial)):
                if kind == "joint_grasp" or r.event:
                    X.append(r.features)
                    y.append(kind)
    return GaussianDirectionClassifier().fit(np.array(X), y)


def run(ctl: HandoverController, frames: list[SensorFrame]):
    return [ctl.step(f) for f in frames]


def test_step_before_calibrate_raises() -> None:
    ctl = HandoverController()
    frame = make_frame(0.0, GRASP_FORCE_E)
    with pytest.raises(NotCalibratedError):
        ctl.step(frame)
    with pytest.raises(NotCalibratedError):
        ctl.calibrate(grasp_frames(0.0, 5.0, np.random.default_rng(0)))


def test_calibration_needs_five_seconds_of_contact() -> None:
    rng = np.random.default_rng(0)
    ctl = HandoverController()
    ctl.tare(rest_frames(0.0, 1.0, rng))
    with pytest.raises(CalibrationError, match=r"at least 5\.0 s"):
        ctl.calibrate(grasp_frames(1.0, 4.0, rng))
    with pytest.raises(CalibrationError, match="no steady contact"):
        ctl.calibrate(rest_frames(1.0, 5.0, rng))
    bad = grasp_frames(1.0, 5.0, rng)
    bad[100] = dataclasses.replace(bad[100], pdc_counts=np.array([np.nan, 1.0, 1.0]))
    with pytest.raises(CalibrationError, match="non-finite"):
        ctl.calibrate(bad)


def test_calibration_measures_rest_forces_and_noise() -> None:
    ctl = calibrated()
    cal = ctl.calibration
    assert cal is not None
    # The estimated resting forces point where the fixture put them.
    for j in range(3):
        cos = cal.rest_force_E_N[j] @ GRASP_FORCE_E[j]
        cos /= np.linalg.norm(cal.rest_force_E_N[j]) * np.linalg.norm(GRASP_FORCE_E[j])
        assert cos > 0.95
    assert np.all(np.linalg.eigvalsh(cal.load_change_cov_N2) > 0)
    assert np.all(np.diag(cal.feature_noise_cov_rad2) > 0)
    # Steady grasp: no events, efforts at the feed-forward squeeze, within limits.
    results = run(ctl, grasp_frames(6.0 + DT, 2.0, np.random.default_rng(3)))
    assert sum(r.event for r in results) <= 2
    assert all(np.all(np.abs(r.efforts_Nm) <= ctl.effort_controller.limits_Nm) for r in results)


def test_back_pull_releases_and_push_does_not(model: GaussianDirectionClassifier) -> None:
    rng = np.random.default_rng(21)
    for kind in ("front", "up", "down", "joint_grasp"):
        ctl = calibrated(model)
        results = run(ctl, perturbation(6.0 + DT, kind, rng))
        assert not any(r.released for r in results), kind
    ctl = calibrated(model)
    results = run(ctl, perturbation(6.0 + DT, "back", rng))
    released = [r for r in results if r.released]
    assert released, "a back pull must release"
    first = released[0]
    assert first.release_time_s == first.timestamp_s
    # Never before t_th after the first event frame of the episode.
    first_event = next(r.timestamp_s for r in results if r.event)
    assert first.release_time_s - first_event >= 0.25 - 1e-9
    # Released efforts open the hand: opposite to the squeeze.
    hold = ctl.effort_controller.efforts(
        ctl._p.hold_jacobians, ctl.calibration.reference_force_B_N, None
    )
    assert np.sign(first.efforts_Nm[hold != 0] @ hold[hold != 0]) < 0


def test_stays_released_until_reset(model: GaussianDirectionClassifier) -> None:
    rng = np.random.default_rng(22)
    ctl = calibrated(model)
    results = run(ctl, perturbation(6.0 + DT, "back", rng))
    assert results[-1].released
    later = run(ctl, grasp_frames(results[-1].timestamp_s + DT, 1.0, rng))
    assert all(r.released for r in later)
    ctl.reset()
    assert not ctl.released


def faulty(kind: str, frame: SensorFrame, prev_t: float) -> SensorFrame:
    el = frame.electrodes_counts.copy()
    pdc = frame.pdc_counts.copy()
    q = frame.joint_positions_rad.copy()
    t = frame.timestamp_s
    if kind == "nan_electrode":
        el[1, 4] = np.nan
    elif kind == "inf_joint":
        q[3] = np.inf
    elif kind == "nan_time":
        t = math.nan
    elif kind == "saturated_high":
        el[0, 0] = 4095
    elif kind == "saturated_low":
        pdc[2] = 0
    elif kind == "time_back":
        t = prev_t - 0.005
    elif kind == "time_repeat":
        t = prev_t
    elif kind == "gap":
        t = prev_t + 0.2
    elif kind == "joint_50_rad_off":
        q[3] += 50.0
    elif kind == "joint_jump":  # FFJ3 0.3 rad in 10 ms: in range, 0.3 rad from the grasp
        q[3] += 0.3
    elif kind == "joints_all_zero":  # inside every range, far from the grasp
        q[:] = 0.0
    elif kind == "joints_stale":
        return SensorFrame(t, pdc, el, q, joint_timestamp_s=t - 0.2)
    return SensorFrame(t, pdc, el, q)


def expected_hold(
    ctl: HandoverController,
    frame: SensorFrame,
    bad_joints: tuple[str, ...],
    no_feedback: tuple[int, ...],
) -> np.ndarray:
    """docs/faults.md's fault hold, written out: Eq. 2 at ``frame``'s joints with
    ``bad_joints`` at their calibrated angles, without feedback on the ``no_feedback``
    fingers."""
    cal, ec = ctl.calibration, ctl.effort_controller
    q = frame.joint_positions_rad.copy()
    for name in bad_joints:
        k = JOINT_NAMES.index(name)
        q[k] = ctl.validator.grasp_joints_rad[k]
    kin = ctl.kinematics.fingertips(q)
    with np.errstate(invalid="ignore"):
        f_B = np.matvec(kin.base_R_tip, ctl._tip_force_E(frame))
    f_B[list(no_feedback)] = cal.estimated_force_B_N[list(no_feedback)]
    return ec.efforts(
        kin.jacobians, cal.reference_force_B_N, f_B, cal.estimated_force_B_N, cal.force_scale,
        cal.hold_residual_Nm,
    )  # fmt: skip


@pytest.mark.parametrize(
    ("kind", "fault"),
    [
        ("nan_electrode", FaultKind.NONFINITE),
        ("inf_joint", FaultKind.NONFINITE),
        ("nan_time", FaultKind.NONFINITE),
        ("saturated_high", FaultKind.SATURATED),
        ("saturated_low", FaultKind.SATURATED),
        ("time_back", FaultKind.TIME_NOT_INCREASING),
        ("time_repeat", FaultKind.TIME_NOT_INCREASING),
        ("gap", FaultKind.GAP),
        ("joint_50_rad_off", FaultKind.JOINT_RANGE),
        ("joint_jump", FaultKind.JOINT_JUMP),
        ("joints_all_zero", FaultKind.GRASP_CHANGED),
        ("joints_stale", FaultKind.JOINTS_STALE),
    ],
)
def test_bad_input_faults_holds_and_never_releases(
    model: GaussianDirectionClassifier, kind: str, fault: FaultKind
) -> None:
    """A fault in the middle of a back pull: the controller holds instead of releasing."""
    rng = np.random.default_rng(23)
    ctl = calibrated(model)
    frames = perturbation(6.0 + DT, "back", rng)
    results = run(ctl, frames[:10])
    assert not results[-1].released
    bad = ctl.step(faulty(kind, frames[10], frames[9].timestamp_s))
    assert bad.fault is not None and bad.fault.kind is fault
    rest = run(ctl, frames[11:])
    assert all(r.fault is not None and not r.released for r in [bad, *rest])
    named = {"inf_joint": ("FFJ3",), "joint_50_rad_off": ("FFJ3",), "joint_jump": ("FFJ3",)}
    assert bad.fault.joints == named.get(kind, bad.fault.joints)
    if kind == "joints_all_zero":
        assert set(bad.fault.joints) >= {"FFJ3", "MFJ3", "THJ4"}
    elif kind not in named:
        assert bad.fault.joints == ()
    # The hold is Eq. 2 at the frame's joints, with the named ones at their calibrated
    # angles; the finger whose channels were bad gets the feed-forward alone, for good.
    sick = {"nan_electrode": 1, "saturated_high": 0, "saturated_low": 2}.get(kind)
    for frame, r in zip(frames[11:], rest, strict=True):
        want = expected_hold(ctl, frame, bad.fault.joints, () if sick is None else (sick,))
        np.testing.assert_allclose(r.efforts_Nm, want, atol=1e-12)
        if sick is not None:
            ff = expected_hold(ctl, frame, bad.fault.joints, (0, 1, 2))
            joints = ctl.effort_controller.finger_joints[sick]
            np.testing.assert_allclose(r.efforts_Nm[joints], ff[joints], atol=1e-12)
    feed_forward = expected_hold(ctl, frames[-1], bad.fault.joints, (0, 1, 2))
    assert not np.allclose(rest[-1].efforts_Nm, feed_forward)  # the feedback acts
    ctl.clear_fault()
    assert ctl.fault is None


@pytest.mark.parametrize("push", ["front", "down"])
@pytest.mark.parametrize("bad", ["joint_50_rad_off", "joints_all_zero"])
def test_bad_joints_through_a_push_never_release(
    model: GaussianDirectionClassifier, push: str, bad: str
) -> None:
    """The issue's case: with every frame's joints 50 rad off (or all zero) the base-frame
    forces of a push read as anything; the first such frame faults and the hand holds."""
    ctl = calibrated(model)
    frames = perturbation(6.0 + DT, push, np.random.default_rng(24))
    results = [ctl.step(faulty(bad, f, 0.0)) for f in frames]
    assert results[0].fault is not None and not any(r.released for r in results)


def test_joint_checks_pass_clean_motion_and_judge_the_joint_states_own_time() -> None:
    """A grasp that moves 2 rad/s (the fastest seen in simulated bumps) and joint states
    40 ms old or 40 ms ahead raise nothing; a slow drift trips the grasp check, not the jump."""
    ctl = calibrated()
    rng = np.random.default_rng(25)
    frames = grasp_frames(6.0 + DT, 1.0, rng)
    for k, f in enumerate(frames[:40]):
        q = f.joint_positions_rad.copy()
        q[3] += 0.02 * min(k % 20, 20 - k % 20)  # FFJ3 2 rad/s up and down, up to 0.2 rad
        age = 0.04 if k % 2 else -0.04
        r = ctl.step(SensorFrame(f.timestamp_s, f.pdc_counts, f.electrodes_counts, q,
                                 joint_timestamp_s=f.timestamp_s - age))  # fmt: skip
        assert r.fault is None, (k, r.fault)
    drift = []
    for k, f in enumerate(frames[40:]):
        q = f.joint_positions_rad.copy()
        q[11] -= 0.02 * k + 0.01  # THJ4, 2 rad/s away from the grasp (inside its range)
        drift.append(ctl.step(SensorFrame(f.timestamp_s, f.pdc_counts, f.electrodes_counts, q)))
    first = next(r for r in drift if r.fault is not None)
    assert first.fault.kind is FaultKind.GRASP_CHANGED and "THJ4" in first.fault.message
    assert drift.index(first) == 25  # 0.51 rad: the first frame beyond 0.5 rad


def test_no_release_while_a_frozen_sensor_is_being_confirmed(
    model: GaussianDirectionClassifier,
) -> None:
    """A finger that repeats its channels is frozen only after 0.2 s; until then its frames
    count towards no release (the same back pull releases when the finger is live)."""
    frames = perturbation(6.0 + DT, "back", np.random.default_rng(23), 0.3, 0.6)
    live = run(calibrated(model), frames)
    assert any(r.released for r in live)
    ctl = calibrated(model, frozen_after_s=10.0)  # confirmation never comes: only the hold-off
    stuck = frames[5]
    frozen = [
        SensorFrame(f.timestamp_s, f.pdc_counts.copy(), f.electrodes_counts.copy(),
                    f.joint_positions_rad) for f in frames
    ]  # fmt: skip
    for f in frozen[6:]:
        f.electrodes_counts[1], f.pdc_counts[1] = stuck.electrodes_counts[1], stuck.pdc_counts[1]
    results = run(ctl, frozen)
    assert not any(r.released for r in results) and all(r.fault is None for r in results)


def test_frozen_sensor_faults() -> None:
    ctl = calibrated(frozen_after_s=0.1)
    frame = make_frame(6.0 + DT, GRASP_FORCE_E, rng=np.random.default_rng(1))
    results = [
        ctl.step(dataclasses.replace(frame, timestamp_s=6.0 + DT * (k + 1))) for k in range(15)
    ]
    faults = [r.fault for r in results]
    assert faults[5] is None
    assert faults[-1] is not None and faults[-1].kind is FaultKind.FROZEN


def test_the_fault_hold_takes_no_feedback_from_a_frozen_finger() -> None:
    """Frozen FF: once the fault latches, FF's joints get the feed-forward squeeze alone while
    the thumb and MF, still live, keep their feedback; a press on the thumb moves only the
    thumb's efforts."""
    ctl = calibrated(frozen_after_s=0.1)
    rng = np.random.default_rng(2)
    frames = [make_frame(6.0 + DT * (k + 1), GRASP_FORCE_E, rng=rng) for k in range(30)]
    for f in frames[1:]:
        f.electrodes_counts[1], f.pdc_counts[1] = (
            frames[0].electrodes_counts[1],
            frames[0].pdc_counts[1],
        )
    results = run(ctl, frames)
    held = [r for r in results if r.fault is not None]
    assert held and held[0].fault.kind is FaultKind.FROZEN and not any(r.released for r in results)
    cal, ec = ctl.calibration, ctl.effort_controller
    hold = ec.efforts(ctl._p.hold_jacobians, cal.reference_force_B_N, None, None, None,
                      cal.hold_residual_Nm)  # fmt: skip
    ff, th = ec.finger_joints[1], ec.finger_joints[0]
    for r in held:
        np.testing.assert_allclose(r.efforts_Nm[ff], hold[ff], atol=1e-12)
    harder = GRASP_FORCE_E.copy()
    harder[0] *= 2.0  # the thumb pressed twice as hard
    f = make_frame(frames[-1].timestamp_s + DT, harder, rng=rng)
    f.electrodes_counts[1], f.pdc_counts[1] = (
        frames[0].electrodes_counts[1],
        frames[0].pdc_counts[1],
    )
    pressed = ctl.step(f)
    assert pressed.fault is not None and not pressed.released
    np.testing.assert_allclose(pressed.efforts_Nm[ff], hold[ff], atol=1e-12)
    assert np.abs(pressed.efforts_Nm[th] - held[-1].efforts_Nm[th]).max() > 1e-4


def test_the_fault_hold_follows_the_joints_when_they_did_not_fault(
    model: GaussianDirectionClassifier,
) -> None:
    """A NaN on FF's BioTAC: as FF moves on (FFJ3 0.1 rad over 0.2 s), the hold turns the
    forces and the feed-forward by the current joints, not those of the faulty frame; FF
    itself, its sensor untrusted, gets no feedback."""
    rng = np.random.default_rng(5)
    ctl = calibrated(model)
    frames = perturbation(6.0 + DT, "back", rng)
    run(ctl, frames[:10])
    bad = ctl.step(faulty("nan_electrode", frames[10], frames[9].timestamp_s))
    assert bad.fault is not None and bad.fault.kind is FaultKind.NONFINITE
    held_at_fault = ctl._p.hold_jacobians
    moved = []
    for k, f in enumerate(frames[11:31]):
        q = f.joint_positions_rad.copy()
        q[JOINT_NAMES.index("FFJ3")] += 0.005 * (k + 1)
        moved.append(dataclasses.replace(f, joint_positions_rad=q))
    rest = run(ctl, moved)
    assert all(r.fault is not None and not r.released for r in rest)
    for f, r in zip(moved, rest, strict=True):
        np.testing.assert_allclose(r.efforts_Nm, expected_hold(ctl, f, (), (1,)), atol=1e-12)
    assert not np.allclose(ctl._p.hold_jacobians[1], held_at_fault[1])


def test_a_stepped_joint_is_set_aside_for_the_rest_of_the_fault(
    model: GaussianDirectionClassifier,
) -> None:
    """An encoder offset on FFJ3 (a step, judged a sample later) names FFJ3; the hold then
    uses its calibrated angle, so the efforts do not depend on the offset's size."""
    held = []
    for offset in (0.08, 0.12):
        rng = np.random.default_rng(9)
        ctl = calibrated(model)
        frames = grasp_frames(6.0 + DT, 0.6, rng)
        stepped = []
        for k, f in enumerate(frames):
            q = f.joint_positions_rad.copy()
            if k >= 20:
                q[JOINT_NAMES.index("FFJ3")] += offset
            stepped.append(dataclasses.replace(f, joint_positions_rad=q))
        results = run(ctl, stepped)
        first = next(r for r in results if r.fault is not None)
        assert first.fault.kind is FaultKind.JOINT_STEP and first.fault.joints == ("FFJ3",)
        assert not any(r.released for r in results)
        after = results[results.index(first) + 1 :]
        for f, r in zip(stepped[results.index(first) + 1 :], after, strict=True):
            np.testing.assert_allclose(
                r.efforts_Nm, expected_hold(ctl, f, ("FFJ3",), ()), atol=1e-12
            )
        held.append(after[-1].efforts_Nm)
    # Same frames but for the offset: the same hold.
    np.testing.assert_allclose(held[0], held[1], atol=1e-12)


def test_stale_joints_hold_feed_forward_until_they_are_fresh_again(
    model: GaussianDirectionClassifier,
) -> None:
    """While the joint state is too old the hold is the feed-forward at the last trusted
    configuration; once it is fresh again the hold takes Eq. 2's feedback (still a fault, no
    release)."""
    rng = np.random.default_rng(13)
    ctl = calibrated(model)
    frames = perturbation(6.0 + DT, "back", rng)
    run(ctl, frames[:10])
    stale = [dataclasses.replace(f, joint_timestamp_s=frames[9].timestamp_s) for f in frames[10:25]]
    fresh = frames[25:40]
    results = run(ctl, stale + fresh)
    assert all(not r.released for r in results)
    faulted = [r for r in results if r.fault is not None]
    assert faulted and faulted[0].fault.kind is FaultKind.JOINTS_STALE
    cal, ec = ctl.calibration, ctl.effort_controller
    start = results.index(faulted[0])
    feed_forward = ec.efforts(
        ctl.kinematics.fingertips(frames[9].joint_positions_rad).jacobians,
        cal.reference_force_B_N, None, None, None, cal.hold_residual_Nm,
    )  # fmt: skip
    for f, r in zip(stale[start:], results[start : len(stale)], strict=True):
        if f.timestamp_s - f.joint_timestamp_s > ctl.validator.max_joint_age_s:
            np.testing.assert_allclose(r.efforts_Nm, feed_forward, atol=1e-12)
    for f, r in zip(fresh, results[len(stale) :], strict=True):
        assert r.fault is not None
        np.testing.assert_allclose(r.efforts_Nm, expected_hold(ctl, f, (), ()), atol=1e-12)
    assert not np.allclose(results[-1].efforts_Nm, feed_forward)


def test_wrong_shapes_raise() -> None:
    ctl = calibrated()
    good = make_frame(6.0 + DT, GRASP_FORCE_E)
    with pytest.raises(FrameError, match=r"\(3, 19\)"):
        ctl.step(
            SensorFrame(
                good.timestamp_s,
                good.pdc_counts,
                good.electrodes_counts[:, :18],
                good.joint_positions_rad,
            )
        )
    with pytest.raises(FrameError):
        SensorFrame.from_arrays(0.0, [1, 2], np.zeros((3, 19)), np.zeros(15))
    with pytest.raises(FrameError):
        ctl.step("not a frame")  # type: ignore[arg-type]


def test_model_must_match_config(model: GaussianDirectionClassifier) -> None:
    with pytest.raises(ValueError, match="release direction"):
        HandoverController(model=model, config=ControllerConfig.paper(release_direction="sideways"))


def test_non_finite_posterior_faults_instead_of_deciding(
    model: GaussianDirectionClassifier,
) -> None:
    """A NaN posterior would make the argmax pick class 0 (``back``): it must hold instead."""
    import copy

    broken = copy.deepcopy(model)
    broken.means_ = broken.means_ * np.nan
    broken._prepare()
    ctl = calibrated(broken)
    results = run(ctl, perturbation(6.0 + DT, "back", np.random.default_rng(30)))
    assert any(r.fault is not None for r in results)
    assert not any(r.released for r in results)


@pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning")
def test_huge_joint_values_fault_with_a_clear_message() -> None:
    ctl = calibrated()
    good = make_frame(6.0 + DT, GRASP_FORCE_E)
    q = good.joint_positions_rad.copy()
    q[:] = 1e308
    r = ctl.step(SensorFrame(good.timestamp_s, good.pdc_counts, good.electrodes_counts, q))
    assert r.fault is not None and "joint" in r.fault.message


def test_epoch_timestamps_decide_as_small_ones(model: GaussianDirectionClassifier) -> None:
    """ROS stamps as float seconds since 1970 resolve only ~0.2 us: the windows and the release
    clock must not hinge on that (a 1 ns tolerance let frames jitter in and out of a window)."""
    epoch = 1_797_198_439.123457  # a ROS time in 2026

    def shifted(frames: list[SensorFrame], dt: float) -> list[SensorFrame]:
        return [dataclasses.replace(f, timestamp_s=f.timestamp_s + dt) for f in frames]

    runs = []
    for offset in (0.0, epoch):
        rng = np.random.default_rng(7)
        ctl = HandoverController(model=model, config=ControllerConfig.paper())
        ctl.tare(shifted(rest_frames(0.0, 1.0, rng), offset))
        ctl.calibrate(shifted(grasp_frames(1.0, 5.0, rng), offset))
        frames = shifted(perturbation(6.0 + DT, "back", rng), offset)
        steps = [ctl.step(f) for f in frames]
        runs.append(steps)
    small, big = runs
    assert [r.event for r in small] == [r.event for r in big]
    assert [r.direction for r in small] == [r.direction for r in big]
    assert small[-1].released and big[-1].released
    assert big[-1].release_time_s - epoch == pytest.approx(small[-1].release_time_s, abs=1e-5)


def with_joint_time(frames: list[SensorFrame]) -> list[SensorFrame]:
    """The frames with joint states measured with them (as the simulated hand gives them)."""
    return [dataclasses.replace(f, joint_timestamp_s=f.timestamp_s) for f in frames]


def first_release(results) -> int:
    return next(i for i, r in enumerate(results) if r.released)


def test_no_release_on_the_frames_a_joint_stall_begins(model: GaussianDirectionClassifier) -> None:
    """The fault campaign's case: the joints stop updating on the very frame the release would
    come. Their state is then 10 and 20 ms old, below every threshold, but it has not advanced:
    those frames complete no release, the 25 ms hold-off and the 50 ms fault follow, and
    nothing is released."""
    frames = with_joint_time(perturbation(6.0 + DT, "back", np.random.default_rng(23)))
    k = first_release(run(calibrated(model), frames))
    last = frames[k - 1]
    stale = frames[:k] + [
        dataclasses.replace(f, joint_positions_rad=last.joint_positions_rad,
                            joint_timestamp_s=last.joint_timestamp_s) for f in frames[k:]
    ]  # fmt: skip
    ctl = calibrated(model)
    results = run(ctl, stale)
    assert not any(r.released for r in results)
    assert results[k].fault is None and results[k].release_input is None  # waited, no fault
    first = next(r for r in results if r.fault is not None)
    assert first.fault.kind is FaultKind.JOINTS_STALE


def test_a_joint_stream_beside_the_tactile_one_still_releases(
    model: GaussianDirectionClassifier,
) -> None:
    """As the ROS node pairs them: joint states at the tactile rate, half a period out of
    phase with 1 ms of jitter, each frame taking the nearest one, so that some frames get the
    joint state of the frame before. Those wait; the release still comes, a frame or two
    later at most."""
    frames = perturbation(6.0 + DT, "back", np.random.default_rng(23), 0.3, 0.6)
    k = first_release(run(calibrated(model), with_joint_time(frames)))
    rng = np.random.default_rng(4)
    t = np.array([f.timestamp_s for f in frames])
    joint_t = t + 0.5 * DT + rng.normal(0.0, 0.001, len(t))
    paired = [
        dataclasses.replace(f, joint_timestamp_s=float(joint_t[np.abs(joint_t - ti).argmin()]))
        for f, ti in zip(frames, t, strict=True)
    ]
    ages = [f.timestamp_s - f.joint_timestamp_s for f in paired]
    repeats = sum(a.joint_timestamp_s == b.joint_timestamp_s for a, b in itertools.pairwise(paired))
    assert repeats >= 10 and max(map(abs, ages)) < 0.01
    results = run(calibrated(model), paired)
    assert all(r.fault is None for r in results)
    assert 0 <= first_release(results) - k <= 2


def noisy_joints(frames: list[SensorFrame], seed: int) -> list[SensorFrame]:
    """The frames read through encoders with the simulated hand's white noise (0.1 deg)."""
    rng = np.random.default_rng(seed)
    return [
        dataclasses.replace(f, joint_positions_rad=f.joint_positions_rad
                            + rng.normal(0.0, math.radians(0.1), 15)) for f in frames
    ]  # fmt: skip


@pytest.mark.parametrize(
    ("joint", "offset"), [("THJ4", -0.125), ("FFJ3", 0.05), ("MFJ1", -0.08), ("WRJ1", 0.14)]
)
@pytest.mark.parametrize("before", [0, 1, 3])
def test_a_small_joint_offset_mid_pull_faults_and_never_releases(
    model: GaussianDirectionClassifier, joint: str, offset: float, before: int
) -> None:
    """An encoder offset below the jump check's 0.15 rad per frame (the campaign's missed
    0.05-0.15 rad, one of which was released 40 ms later), beginning ``before`` frames ahead
    of the clean release: the step check raises it on the next frame, the step's own frame
    completes no release, and the hand holds."""
    frames = with_joint_time(noisy_joints(perturbation(6.0 + DT, "back",
                                                       np.random.default_rng(23)), 8))  # fmt: skip
    k = first_release(run(calibrated(model), frames))
    j = JOINT_NAMES.index(joint)
    onset = k - before
    bad = frames[:onset]
    for f in frames[onset:]:
        q = f.joint_positions_rad.copy()
        q[j] += offset
        bad.append(dataclasses.replace(f, joint_positions_rad=q))
    results = run(calibrated(model), bad)
    assert not any(r.released for r in results)
    fault = results[onset + 1].fault
    assert fault is not None and fault.kind is FaultKind.JOINT_STEP and joint in fault.message
    assert results[onset].fault is None and results[onset].release_input is None


def test_encoder_noise_and_smooth_motion_raise_no_step(model: GaussianDirectionClassifier) -> None:
    """Clean joints through the simulated encoders' noise, moving as fast as a held finger did
    in simulated bumps (2 rad/s, up and down), raise no fault, and the back pull releases on
    the same frame as with exact joints."""
    frames = with_joint_time(perturbation(6.0 + DT, "back", np.random.default_rng(23)))
    k = first_release(run(calibrated(model), frames))
    moving = []
    for i, f in enumerate(noisy_joints(frames, 9)):
        q = f.joint_positions_rad.copy()
        q[[3, 11]] += 0.02 * min(i % 10, 10 - i % 10)  # FFJ3, THJ4: 2 rad/s up and down
        moving.append(dataclasses.replace(f, joint_positions_rad=q))
    results = run(calibrated(model), moving)
    assert all(r.fault is None for r in results)
    assert first_release(results) == k


def test_the_reference_squeeze_follows_the_fingertips() -> None:
    """letgo's Eq. 2 reference re-aims its squeeze at the centre of the present fingertips
    (letgo.core.grip.FollowingSqueeze); the paper's method keeps it fixed."""
    from letgo.core.grip import FollowingSqueeze

    follow, fixed = calibrated(squeeze_follows_tips=True), calibrated()
    rng = np.random.default_rng(5)
    q = Q_PINCH.copy()
    moved = [JOINT_NAMES.index(n) for n in ("FFJ3", "MFJ3", "THJ4")]
    frames = []
    for i in range(20):  # the fingers close by 0.04 rad over 0.2 s, the forces unchanged
        q[moved] += 0.002
        frames.append(make_frame(6.0 + DT * (i + 1), GRASP_FORCE_E, q.copy(), rng))
    r_follow, r_fixed = run(follow, frames)[-1], run(fixed, frames)[-1]
    assert r_follow.fault is None and r_fixed.fault is None
    cal, ec = follow.calibration, follow.effort_controller
    kin = follow.kinematics.fingertips(frames[-1].joint_positions_rad)
    f_B = np.matvec(kin.base_R_tip, follow._tip_force_E(frames[-1]))
    tips0 = follow.kinematics.fingertips(follow.validator.grasp_joints_rad).base_p_tip_m
    ref = FollowingSqueeze.from_reference(cal.reference_force_B_N, tips0).reference(
        kin.base_p_tip_m
    )
    m_ref = cal.estimated_force_B_N + (ref - cal.reference_force_B_N) / cal.force_scale[:, None]
    expected = ec.efforts(kin.jacobians, ref, f_B, m_ref, cal.force_scale, cal.hold_residual_Nm)
    assert np.allclose(r_follow.efforts_Nm, expected, atol=1e-9)
    as_fixed = ec.efforts(
        kin.jacobians, cal.reference_force_B_N, f_B, cal.estimated_force_B_N, cal.force_scale,
        cal.hold_residual_Nm,
    )  # fmt: skip
    assert np.allclose(r_fixed.efforts_Nm, as_fixed, atol=1e-9)
    assert np.abs(r_follow.efforts_Nm - r_fixed.efforts_Nm).max() > 1e-4  # it did re-aim
    assert np.allclose(ref.sum(axis=0), cal.reference_force_B_N.sum(axis=0))  # same net force
