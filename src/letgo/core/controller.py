"""The handover controller: Algorithm 1 of the paper, one sensor frame at a time.

::

    frame --biotac--> ^E f_j --kinematics--> ^B f_j --+--> events (Eq. 6) --+
                        |                             |                     |
                        +--> features + Kalman (X) ---+--> classifier (Eq. 7-8) --> release (t_th)
                                                      +--> control (Eq. 2) --> efforts

Usage::

    ctl = HandoverController(model=GaussianDirectionClassifier.load("model.json"))
    ctl.tare(open_hand_frames)        # no-contact sensor levels (>= 0.5 s)
    ctl.calibrate(grasp_frames)       # steady grasp (>= 5 s)
    for frame in stream:
        result = ctl.step(frame)      # efforts to send, released or not, fault or not

Safety: every frame goes through :class:`letgo.core.faults.FrameValidator` first. A fault latches:
from then on the controller holds (Eq. 2 on what it still trusts: the joints the fault did not
name, the BioTACs that still read; docs/faults.md) and never releases, until
:meth:`HandoverController.clear_fault`. Once released it stays released until
:meth:`HandoverController.reset`.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from letgo.core import biotac
from letgo.core.calibration import Calibration, CalibrationError, SensorRest
from letgo.core.classifier import GaussianDirectionClassifier, RecursiveBayes
from letgo.core.control import EffortController, effort_limits_vector, grasp_wrench
from letgo.core.events import (
    DEFAULT_RAMP_THRESHOLD_N,
    DEFAULT_RAMP_WINDOW_S,
    DEFAULT_WINDOW_S,
    LoadForceChangeDetector,
    LoadRampDetector,
    half_window_differences,
    steady_state_covariance,
)
from letgo.core.faults import (
    Fault,
    FaultKind,
    FingerScreen,
    FrameValidator,
    electrodes_at_rail,
)
from letgo.core.features import (
    FEATURE_SETS,
    LOAD_FEATURE_SETS,
    ConstantVelocityKalmanFilter,
    _angle_deviation,
    angle_deviation,
    spherical_angles,
)
from letgo.core.force_model import (
    SHIPPED_MODEL,
    FingertipForceModels,
    ForceModel,
    load_force_models,
)
from letgo.core.frames import FINGERS, JOINT_NAMES, N_JOINTS, SensorFrame
from letgo.core.grip import FollowingSqueeze, opposition_deg
from letgo.core.kinematics import FingertipKinematics, HandKinematics
from letgo.core.kinematics_mj import MujocoHandKinematics
from letgo.core.release import STRUCK, ReleaseRule, SequentialReleaseRule
from letgo.core.window import TimeWindow

PULL_DIRECTION_KEY = "pull_direction_B"
"""Model metadata: unit vector (base frame) of the load change of training pulls of ``h*``."""

RETURNING = "<returning>"
"""What the release rule sees on a frame a gate holds back (a pull too weak or off its
direction, a lost contact, a fault not yet confirmed): not a direction, so the release clock
restarts. (The name is that of the gate it first served, kept so recordings still read.)"""


def covered_s(timestamps_s: Sequence[float]) -> float:
    """Seconds of signal that frames at these times cover: N frames at period T cover N T
    (the period is the median spacing). Needs at least two frames."""
    times = np.asarray(timestamps_s, dtype=np.float64)
    return float(times[-1] - times[0] + np.median(np.diff(times)))


def release_rule(
    config: ControllerConfig, classes: Sequence[str] | None
) -> ReleaseRule | SequentialReleaseRule:
    """The release rule ``config`` runs over a model of ``classes`` (None: no model), the one
    the controller and the offline evaluation both build."""
    lock = config.locked_directions()
    if config.release_rule == "sequential":
        if classes is None:  # no posterior: it never releases, like the t_th rule
            return ReleaseRule(config.release_direction, config.t_th_s)
        return SequentialReleaseRule(
            config.release_direction, tuple(classes), config.sequential_alpha,
            config.sequential_dependence_frames, lock, config.t_th_s, config.release_lock_after_s,
        )  # fmt: skip
    return ReleaseRule(
        config.release_direction, config.t_th_s, config.release_min_event_frames, lock,
        config.release_lock_after_s,
    )  # fmt: skip


class NotCalibratedError(RuntimeError):
    """``step`` called before ``tare`` and ``calibrate``."""


@dataclass(frozen=True)
class ControllerConfig:
    """Every tunable of the controller, with the paper's values where it gives them.

    Attributes:
        window_s: ``Delta t`` of the event and feature windows (paper: 0.05 s).
        load_change_threshold: ``f_th`` on Eq. 6 (dimensionless; chi-square(3) scale, see
            :mod:`letgo.core.events`).
        quiet_reset_s: a load-force change after this long without one starts a new episode:
            uniform priors (Sect. 2.5) and a fresh release clock.
        release_direction: ``h*``.
        t_th_s: ``t_th`` (paper: 0.25 s).
        saturation_drop_counts: ``e_m`` of Eq. 4, counts below rest.
        kalman_process_psd: ``q`` of the constant-velocity model (rad^2/s^3).
        feature_noise_floor_rad: floor on the standard deviation of ``R``.
        load_change_min_std_N: floor on the standard deviation of the Eq. 6 covariance.
        posterior_forgetting: ``alpha`` of :class:`letgo.core.classifier.RecursiveBayes`.
        posterior_floor: ``p_min`` of :class:`letgo.core.classifier.RecursiveBayes`.
        force_gain: ``K`` of Eq. 2 (scalar on the force error, in newtons). 0.1: with 0.5 the
            fingers gave way so readily that 10 N, 20 ms bumps knocked objects out; the
            feed-forward holds the grasp, the feedback only restores it slowly.
        effort_limits_Nm: per-joint limits (names of ``letgo.core.frames.JOINT_NAMES``), or None for
            :data:`letgo.core.control.SHADOW_EFFORT_LIMITS_NM`.
        release_opening_scale: on release, efforts ``-s J^T f_ref`` pull the tips off the object.
        min_tare_s, min_calibration_s: shortest accepted rest data (paper: 5 s of grasp).
        min_contact_force_N: a finger whose window-mean force is weaker has no usable direction;
            its angles are not measured (the filter only predicts).
        max_gap_s, frozen_after_s: see :class:`letgo.core.faults.FrameValidator`.
        joint_range_margin_rad, max_joint_speed_rad_per_s, joint_jump_allowance_rad,
            max_grasp_deviation_rad, max_joint_age_s: the joint-angle faults
            (:class:`letgo.core.faults.FrameValidator`). Measured on 70 clean simulated trials (the
            protocol's pulls, twists, bumps and holds on the five shapes, seed 5) until release:
            joints at most 0.015 rad beyond their published ranges (the pinch pose has FFJ1 at
            -0.001), at most 2.3 rad/s (a 10 N bump on the octagonal prism; 0.023 rad between
            frames), at most 0.15 rad from the calibrated grasp (a dropped object: 0.31-0.35
            rad). The limits, 0.1 rad beyond range, 10 rad/s plus 0.05 rad of encoder noise per
            frame, 0.5 rad from the grasp (an all-zero joint vector is 1.2 rad off on FFJ3),
            leave room for real encoders' noise, bias and backlash (hundredths of a radian).
            A joint state more than 50 ms (``max_gap_s``, five frames) from its frame's time is
            stale: at 2 rad/s that is 0.1 rad of configuration the base frame would miss.
        max_joint_step_rad: while the hand holds, a joint sample that changed by more than
            this beyond both the change before it and the change after it is an encoder step
            (``FaultKind.JOINT_STEP``, raised one sample after the step; the step's own frame
            completes no release, ``FrameValidator.defer_release``). The jump check above lets
            through anything under 0.15 rad a frame, and in the full fault campaign 47 of 300
            encoder offsets of 0.05-0.15 rad went undetected, one -0.125 rad THJ4 offset
            released 40 ms later. A held finger's real motion is spread over several frames, an
            offset appears in one: on the readings the core got (issue 13's hand errors on:
            noise 0.1 deg, bias 2 deg, backlash 1 deg), up to release, the step statistic
            reached 0.016 rad on the fault campaign's 100 fault-free base trials (a 10 N bump
            on the octagonal prism, THJ2; 26,546 frames) and 0.010 rad on 90 protocol trials
            (seed 5, 2 per class, approaches and insisting receivers included), while the
            largest change between frames was 0.035 rad (THJ4, a bump). At 0.03 rad (1.8
            times the largest clean value) none of these frames faults, and of 3,000 offsets
            of 0.05-0.15 rad injected into those readings at random held frames and joints
            none was missed (``tools/joint_fault_margins.py --campaign --offsets 3000``).
            Checking the distances between the three fingertips instead (the object is rigid)
            does worse: through encoder noise they change by 0.3 mm a frame (median) and up to
            1.9 mm in a bump, while a 0.05 rad step changes them by at most 0.7-1.0 mm for
            a distal joint (J1) and not at all for a wrist joint (a rigid motion of all three
            tips).
        release_max_angle_deg: beyond the paper, a frame counts towards ``t_th`` of ``h*``
            only while the load force's change since the episode began (the ``min_pull_N``
            vector) lies within this angle of the direction in which ``h*`` pulls moved it in
            training (the model's ``metadata["pull_direction_B"]``, a unit vector in the base
            frame). The summed load is the one quantity whose change does not depend on the
            object's shape (docs/design.md); in simulation, strong up and down pulls on the
            cylinder and octagonal prism left per-finger forces the classifier had never seen
            and took for ``back``, while their load moved 45-75 degrees away from where back
            pulls move it. None disables. With a model that lacks the direction, ``h*`` never
            counts (``for_model`` disables the gate for such models). Like ``min_pull_N``, it
            needs a calibration with hold efforts; without them both are off.
        release_needs_contact: beyond the paper, a frame counts towards ``t_th`` of ``h*``
            only while every fingertip's estimated force is at least ``min_contact_force_N``.
            In simulation, strong down pulls tore the cylinder out of the thumb's contact and
            the two remaining fingers' forces were then taken for ``back``; a hand that has
            lost a contact is no longer holding the object the way the model knows.
        max_contact_opposition_deg: beyond the paper, ``h*`` counts towards ``t_th`` only in
            a grasp whose thumb opposes the fingers: the angle between the thumb's contact
            normal and the opposite of the fingers' (``Calibration.contact_opposition_deg``,
            from Eq. 5's directions at calibration) at most this. A pinch reads a pull as its
            contacts' force changes; a grasp whose contacts do not oppose holds by friction
            across them, rolls under a pull, and its forces' change then points anywhere. In
            simulation a sphere tripod (thumb 69 degrees off the fingers) read 55-69 degrees
            and the opposed pinches of every shape 5-42 (exploration draw 70); the learnt
            forces took the tripod's forward pulls for backward ones (docs/design.md, "A
            pinch that opposes"). Such a grasp holds, and is never handed over: regrasp. None
            disables; a calibration that did not measure it (NaN, an older record) passes.
        feature_set: which features the classifier sees (:data:`letgo.core.features.FEATURE_SETS`):
            ``"load_grasp"`` (the default), beyond the paper, the ``load`` set with the grasp
            centre's displacement from its calibrated position (mm, from the joint angles),
            without its rate; ``"load"``, the base-frame load force in newtons relative to rest
            and its rate, which does not depend on the object's shape (the receiver's pull,
            with the learnt forces); ``"angles"``, the paper's (per-finger force-direction
            deviations, Sect. 2.4). A model must have been trained with the same set. Why the
            motion: the effort law yields to a pull, so the fingertips move with the object,
            and how they move does not depend on the force sensing, which misses most of a
            heavy object's shear (a down pull read as backward). On exploration draw 70:
            107 of 160 backward pulls released and 2 false releases with ``load``, 108 and 0
            with the motion and its rate (then ``load_motion``; docs/design.md, "The grasp's
            motion"). Without the rate, retrained, on exploration draw 120: 219 of 280 against
            203, 1 false release against 2 ("The grasp's motion, without its rate").
        load_kalman_process_psd: ``q`` of the constant-velocity filter of the ``load`` and
            ``load_grasp`` sets (N^2/s^3; mm^2/s^3 for the motion).
        load_feature_noise_floor_N: floor on the standard deviation of that filter's ``R``
            for the load.
        grasp_motion_noise_floor_mm: the same floor for the grasp centre (``load_grasp``).
        classify_on: when the posterior is updated (Eq. 7-8) and the release rule runs.
            ``"events"``: the paper's, only on frames whose load-force change exceeds ``f_th``
            (Algorithm 1, line 14). ``"episode"``, beyond the paper: on every frame of an
            episode, i.e. while the last load-force change is less than ``quiet_reset_s`` old.
            A pull changes the load only while it rises, and the Eq. 6 statistic falls below
            ``f_th`` on many frames of a slow or noisy rise, so on event frames only a pull
            was often never identified before its episode ended. Episodes still begin only on
            a load-force change, so a resting or steadily held object is never classified.
        release_min_event_frames: a release needs at least this many frames with a
            load-force change among those on which ``h*`` has held for ``t_th``
            (:class:`letgo.core.release.ReleaseRule`). With ``classify_on="events"`` every counted
            frame is one, so 1 is the paper's rule. letgo's default asks for none: its
            episodes classify between events, and a pull's events come while it rises, often
            before a gate lets ``back`` through, so 2 (once set against a 10 N bump's settled
            offset, which the grip reflex's lock now holds) stopped held pulls from releasing
            (docs/design.md, "A release without event frames").
        covariance_pooling, covariance_regularization: how a model is fitted for this
            configuration (:class:`letgo.core.classifier.GaussianDirectionClassifier`
            ``pooling`` and ``regularization``; used by :func:`letgo.sim.training.train_model`).
            The paper fits one Gaussian per class (pooling 0).
        min_pull_N: beyond the paper, a frame counts towards ``t_th`` of ``h*`` only once the
            load force has changed by at least this much since its episode began (newtons:
            each finger's estimate scaled by ``Calibration.force_scale``; 0 disables). The
            small random forces of a joint grasp were classified ``back`` for longer than
            ``t_th`` in 11 % of simulated holds; a receiver who means it pulls harder. The
            change is measured from the frame before the episode's first event, so the slow
            offsets a grasp takes after earlier perturbations do not count. With the load
            feature sets the gate reads the Kalman-filtered load (the features' load plus
            its rest), not one frame's: on the frame's, a pull whose load moved 0.7 N read
            ``back`` throughout while its angle flickered across ``release_max_angle_deg``
            from frame to frame and restarted ``t_th`` (docs/design.md, "The pull gate on
            the filtered load"). Needs a calibration with hold efforts (estimates in
            newtons); without them it is off.
        release_lock_directions: beyond the paper, once one of these directions has been the
            MAP class for ``t_th``, the episode is no handover and cannot release until a new
            episode begins (:class:`letgo.core.release.ReleaseRule` ``lock_on``): the pulls that
            must not release, and ``relax``: the end of a forward pull on the cube, read as a
            backward pull as the push ramped down, was the learnt-force pipeline's recurring
            false release (exploration draw 70; fresh seed 105: one false release fewer, for
            one handover fewer). ``release_direction`` itself is never locked; with another
            ``release_direction``, list the other pulls. Empty disables.
        release_lock_after_s: how long one of ``release_lock_directions`` must have been the
            MAP class to lock the episode (s); None: ``t_th_s``. 0.15 s: in the held-out
            simulated campaign two strong up pulls on the cube were identified as ``up`` for
            0.18 and 0.24 s, just under ``t_th``, before they drew the cube through the
            fingers and the direction swung to ``back``; both were released. A lock at
            ``t_th`` let them through; at 0.15 s it held them, for 3 of 204 pulls and 2 of 60
            Sect. 3.3 sequences no longer released on the tuning protocol (docs/design.md).
        release_unlock_from_rest: beyond the paper, the lock directions whose lock a
            backward pull measured from the rest lifts. A frame that passes ``back`` through
            every gate, in an episode last locked by one of these, restarts the release rule
            (``new_episode``, with the posterior kept) when the load has also moved from the
            rest (:meth:`HandoverController.arm`'s, else the calibration's) by ``min_pull_N``
            within ``release_max_angle_deg`` of the pull direction. ``relax`` locks the end
            of a push, whose load goes back *to* the rest; a backward pull's first frames read
            ``relax`` too, but its load goes back *beyond* the rest. Needs the load features;
            empty disables (docs/design.md, "A pull that begins as a relax").
        release_unlock_min_rate_N_per_s: beyond the paper, the lift from the rest
            (``release_unlock_from_rest``) also needs the filtered load to be moving towards
            the pull: its Kalman rate (the load features' ``dL``, N/s) along the model's pull
            direction at least this. A pull is still rising when it crosses the rest; an
            object that settles a little beyond its rest after a push has stopped. 3 N/s: on
            seed 125 a 0.41 kg cube settled 0.5 N beyond its rest after a front push and was
            released; with the rate it is held. Exploration draws 122 and 123 lost no pull at
            the 2 N least squeeze, and one sequence of 560 pulls at 3 N (docs/design.md, "A
            bump that shifts the object", its last paragraphs). A return that moves, as the
            hand lifting an object back after a down pull, still lifts it (fresh seed 126).
            None: no rate needed.
        ramp_event_window_s, ramp_event_N: beyond the paper, a slow load change is a
            load-force change too (:class:`letgo.core.events.LoadRampDetector`): the load in
            newtons whose half-window means over ``ramp_event_window_s`` lie more than
            ``ramp_event_N`` apart (at 0.2 s and 0.1 N a steady 1 N/s). It opens and extends
            episodes as an Eq. 6 event does, so a pull that keeps rising slowly is classified
            until it stops, not only for ``quiet_reset_s`` after its first, fast frames. On
            exploration draw 70 (model retrained): 107 of 160 backward pulls released instead
            of 98, the same 2 false releases, offline accuracy 86.7 % instead of 72.5 %
            (docs/design.md, "A slow pull"). None disables (the paper's method). Needs a
            calibration with hold efforts; without them it is off.
        arm_rest_s: beyond the paper, :meth:`HandoverController.arm` measures the rest of the
            ``load`` and ``load_grasp`` features again, over the first this long (s) without
            a load-force change, where the handover begins: a robot that carried the object
            there has turned its weight in the base frame (docs/design.md, "The rest where the
            handover begins"). 0.1 s: ten frames at 100 Hz (the load's noise is a few mN), and the
            protocol's receivers take hold at least 0.5 s after the arm stops. None keeps the
            calibration's rest (the paper's method).
        training_relax_class: beyond the paper, train a sixth class ``relax`` on the frames
            of a pull's ramp-down (:data:`letgo.sim.training.RELAX`); the paper's five events
            have none (:meth:`paper`).
        impact_rate_N_per_s: beyond the paper, a grip reflex: when the load force (newtons,
            as for ``min_pull_N``) changes faster than this between two consecutive frames,
            the object has been struck: the reference forces of Eq. 2 (feed-forward and
            feedback) are raised by the factor ``1 + impact_grip_gain``, which fades linearly
            back to 1 over ``impact_hold_s`` (an abrupt return changed the load enough to open
            an episode, into which a later pull fell), and the episode is locked against a
            release until a new one begins (the changing squeeze moves the forces like a
            pull, and a bump can leave the object settled at an offset that reads as one; a
            struck object is no handover; ``letgo.core.release.STRUCK``), or until a pull
            from where the object settled lifts it (``impact_unlock_settle_s``). A person
            squeezes harder when a held object is knocked (grip-load coupling); the paper's
            controller only restores the resting forces. While the reflex is active it is
            not triggered again: its own squeeze moves the learnt load by up to several
            newtons within a few frames, which extended a 20 ms bump's reflex to 0.6 s. A
            finger whose count of electrodes at 0 changed between the frames is left out of
            the rate: its force steps with the clipped channel (an overload's start and end,
            ``max_overload_s``), not with the object. 80
            N/s (0.8 N between frames at 100 Hz): at 200 N/s, bumps that moved the load 0.5 N
            in one frame left a cube shifted at an offset that read as a backward pull, and
            it was released (6 false releases of fresh seed 124); measured on exploration
            draws 122 and 123 (docs/design.md, "A bump that shifts the object"). None
            disables. Needs a calibration with hold efforts; without them it is off.
        impact_unlock_settle_s: beyond the paper, the grip reflex's lock is lifted by a
            frame that passes ``h*`` through every gate while the load has moved
            ``min_pull_N`` within ``release_max_angle_deg`` of the pull direction from where
            the struck object settled: the gate's load this long (s) after the reflex ended.
            A bump's aftermath goes back to that load; a receiver's pull after the bump goes
            beyond it, and was locked out while the bump's episode went on (its load still
            settling). None: the lock holds until a new episode (the paper's method has no
            reflex).
        max_overload_s: beyond the paper, electrodes driven to 0 counts by a hard press are
            an *overload* for up to this long (s), not a fault
            (:class:`letgo.core.faults.FrameValidator`): the controller holds as on any
            frame, and the frame counts towards no release (its clipped channels under-read
            the press), so a release clock running restarts. At most 6 electrodes of a finger
            at 0, none at 4095 and every PDC inside the rails; longer, it is a ``SATURATED``
            fault (latched). In simulation the protocol's bumps (and an insisting receiver
            letting go) drove 1-4 thumb electrodes to 0 in 109 of seed 117's 1,900 trials;
            the fault then held 11 must-release trials of seed 118 for good, and its hold
            lacks the grip reflex. A real Shadow hand's BioTACs read electrodes as low as 18
            counts in contact. 0.5 s: on seed 117's 109 trials live, a 0.1 s limit still
            latched 17 of them, 0.2 s none (docs/design.md, "An electrode at the rail").
            None: any rail is a fault at once (the paper's method).
        impact_grip_gain, impact_hold_s: see ``impact_rate_N_per_s``. The raise is steep and
            short (2.5 times the squeeze, back to it within 0.15 s): the protocol's drops are
            down bumps beyond the grasp's friction, lost within 20 ms, and a longer fade kept
            the episode of a bump open into the pull after it (docs/design.md, fourth round).
        release_rule: ``"t_th"``, the paper's dwell-time rule (:class:`letgo.core.release.
            ReleaseRule`), or beyond the paper ``"sequential"``: release on the accumulated
            posterior evidence for ``h*`` (:class:`letgo.core.release.SequentialReleaseRule`,
            ``sequential_alpha``, ``sequential_dependence_frames``), with the same gates and
            lock; ``t_th_s`` is then the identification time of the locking directions.
        sequential_alpha, sequential_dependence_frames: see ``release_rule``.
        force_estimator: ``"learnt"``, beyond the paper: a 3-D force with shear, learnt from
            real BioTACs paired with a force sensor (:class:`letgo.core.force_model.ForceModel`,
            ``docs/force/README.md``), so that the load force's change is the receiver's pull
            in newtons whatever the object's shape; or ``"eq5"``, the paper's contact force
            (Eq. 3-5: a magnitude from PDC along the weighted electrode normals). With the
            ``load`` features the learnt forces handed over 2.4 times as many pulls as Eq. 5
            with the per-finger features that were letgo's default before, at the same false
            releases (fresh seed 103, ``docs/results/opposition/``).
        force_model_path: the ``"learnt"`` model's file, one model for all fingers or one per
            finger (:func:`letgo.core.force_model.load_force_models`): the hand's sensor
            calibration. ``None`` is the one letgo ships (fitted on two real BioTACs,
            :data:`letgo.core.force_model.SHIPPED_MODEL`), unless the controller is given
            the hand's models directly (``HandoverController(force_models=...)``, as the
            simulator does for its emulated BioTACs).
        squeeze_follows_tips: beyond the paper, the effort law's reference keeps its squeeze
            aimed at the centre of the current fingertips instead of fixed in the base frame
            (:class:`letgo.core.grip.FollowingSqueeze`): fixed forces at contacts that moved
            turn the object further. The paper's method holds the fixed reference.
    """

    window_s: float = DEFAULT_WINDOW_S
    load_change_threshold: float = 30.0
    quiet_reset_s: float = 0.3
    release_direction: str = "back"
    t_th_s: float = 0.25
    saturation_drop_counts: float = biotac.DEFAULT_SATURATION_DROP_COUNTS
    kalman_process_psd: float = 50.0
    feature_noise_floor_rad: float = 0.005
    load_change_min_std_N: float = 0.0005
    posterior_forgetting: float = 0.9
    posterior_floor: float = 1e-3
    force_gain: float = 0.1
    effort_limits_Nm: dict[str, float] | None = None
    release_opening_scale: float = 0.5
    min_tare_s: float = 0.5
    min_calibration_s: float = 5.0
    min_contact_force_N: float = 0.02
    max_gap_s: float = 0.05
    frozen_after_s: float = 0.2
    joint_range_margin_rad: float = 0.1
    max_joint_speed_rad_per_s: float = 10.0
    joint_jump_allowance_rad: float = 0.05
    max_grasp_deviation_rad: float = 0.5
    max_joint_age_s: float = 0.05
    max_joint_step_rad: float = 0.03
    min_pull_N: float = 0.5
    release_max_angle_deg: float | None = 40.0
    release_needs_contact: bool = True
    max_contact_opposition_deg: float | None = 50.0
    feature_set: str = "load_grasp"
    load_kalman_process_psd: float = 200.0
    load_feature_noise_floor_N: float = 0.005
    grasp_motion_noise_floor_mm: float = 0.01
    classify_on: str = "episode"
    release_min_event_frames: int = 0
    covariance_pooling: float = 1.0
    covariance_regularization: float = 0.1
    release_lock_directions: tuple[str, ...] = ("front", "up", "down", "relax")
    release_lock_after_s: float | None = 0.15
    release_unlock_from_rest: tuple[str, ...] = ("relax",)
    release_unlock_min_rate_N_per_s: float | None = 3.0
    ramp_event_window_s: float | None = DEFAULT_RAMP_WINDOW_S
    ramp_event_N: float = DEFAULT_RAMP_THRESHOLD_N
    arm_rest_s: float | None = 0.1
    training_relax_class: bool = True
    impact_rate_N_per_s: float | None = 80.0
    impact_grip_gain: float = 1.5
    impact_hold_s: float = 0.15
    impact_unlock_settle_s: float | None = 0.1
    max_overload_s: float | None = 0.5
    release_rule: str = "t_th"
    sequential_alpha: float = 1e-3
    sequential_dependence_frames: float = 5.0
    force_estimator: str = "learnt"
    force_model_path: str | None = None
    squeeze_follows_tips: bool = True

    @classmethod
    def paper(cls, **changes: Any) -> ControllerConfig:
        """The paper's method, as close as the paper states it: the contact force of Eq. 3-5,
        the angle features (Sect. 2.4), classification on load-force-change frames only
        (Algorithm 1, line 14), its five events without letgo's ``relax`` class, Eq. 7-8 as
        a plain recursion (no forgetting, no floor), one Gaussian per class with its own
        covariance (Sect. 2.5), and the plain ``t_th`` rule with none of letgo's gates, lock
        or grip reflex (Sect. 2.6). What it cannot take from the paper stays letgo's:
        ``f_th`` on letgo's scale, the episode reset after ``quiet_reset_s``, the
        covariance's small regularisation, the effort law's gain (docs/design.md)."""
        return cls.paper_like(
            **{"posterior_forgetting": 1.0, "posterior_floor": 0.0, "min_pull_N": 0.0,
               "training_relax_class": False, **changes}
        )  # fmt: skip

    @classmethod
    def paper_like(cls, **changes: Any) -> ControllerConfig:
        """The paper's pipeline with letgo's classifier details kept (posterior forgetting
        and floor, the ``relax`` class, the ``min_pull_N`` gate): Eq. 5's forces, the angle
        features, event frames, the plain ``t_th`` rule and one Gaussian per class. Beside
        :meth:`paper` it shows which of those details matter."""
        base: dict[str, Any] = {
            "force_estimator": "eq5",
            "feature_set": "angles",
            "classify_on": "events",
            "release_min_event_frames": 1,
            "covariance_pooling": 0.0,
            "covariance_regularization": 0.01,
            "release_max_angle_deg": None,
            "release_needs_contact": False,
            "max_contact_opposition_deg": None,
            "release_lock_directions": (),
            "release_unlock_from_rest": (),
            "release_unlock_min_rate_N_per_s": None,
            "impact_rate_N_per_s": None,
            "impact_unlock_settle_s": None,
            "squeeze_follows_tips": False,
            "ramp_event_window_s": None,
            "arm_rest_s": None,
            "max_overload_s": None,
        }
        return cls(**{**base, **changes})

    def with_overrides(self, overrides: Mapping[str, Any] | None) -> ControllerConfig:
        """This configuration with some fields replaced, from a mapping of field names to
        values (the ROS node's ``~controller`` parameter, ``letgo ... --set NAME=VALUE``);
        lists become tuples. An unknown name is refused, never ignored, and the result is
        checked as the constructor checks it."""
        overrides = dict(overrides or {})
        fields = {f.name for f in dataclasses.fields(ControllerConfig)}
        unknown = sorted(set(overrides) - fields)
        if unknown:
            raise ValueError(f"unknown ControllerConfig fields {unknown}")
        values = {k: tuple(v) if isinstance(v, list) else v for k, v in overrides.items()}
        return dataclasses.replace(self, **values)

    def grasp_opposes(self, contact_opposition_deg: float) -> bool:
        """Whether a grasp whose thumb is ``contact_opposition_deg`` from opposing the
        fingers may be handed over (``max_contact_opposition_deg``). A NaN (not measured: an
        older calibration record) may: "not >"."""
        limit = self.max_contact_opposition_deg
        return limit is None or not contact_opposition_deg > limit

    def locked_directions(self) -> tuple[str, ...]:
        """``release_lock_directions`` without ``release_direction``, which never locks."""
        return tuple(d for d in self.release_lock_directions if d != self.release_direction)

    def for_model(self, model: GaussianDirectionClassifier) -> ControllerConfig:
        """This configuration with the feature pipeline ``model`` was trained with (its
        feature set, its force estimator, and when the model records them, when it was
        classified and what opened its episodes): a model's features mean nothing under
        another pipeline. Everything else is kept, the hand's force models
        (``force_model_path``) too."""
        names = tuple(model.feature_names)
        feature_set = next((k for k, v in FEATURE_SETS.items() if v == names), None)
        if feature_set is None:
            raise ValueError(f"the model's feature layout {list(names)} is not a known set")
        trained = dict(model.metadata.get("controller_config") or {})
        # Models from before these switches were trained on event frames only.
        classify_on = str(trained.get("classify_on", "events"))
        changes: dict[str, Any] = {"feature_set": feature_set, "classify_on": classify_on}
        # Models from before the learnt estimator were trained on Eq. 5's forces.
        changes["force_estimator"] = str(trained.get("force_estimator", "eq5"))
        # A model's episodes, whose frames it was trained on: from before the ramp event,
        # Eq. 6's alone.
        changes["ramp_event_window_s"] = trained.get("ramp_event_window_s")
        if "ramp_event_N" in trained:
            changes["ramp_event_N"] = float(trained["ramp_event_N"])
        if classify_on == "events" and "release_min_event_frames" not in trained:
            changes["release_min_event_frames"] = 1
        if PULL_DIRECTION_KEY not in model.metadata:
            changes["release_max_angle_deg"] = None
        if "classify_on" not in trained:  # from before these switches: run it as it ran then
            changes["release_needs_contact"] = False
        return dataclasses.replace(self, **changes)

    def __post_init__(self) -> None:
        if self.feature_set not in FEATURE_SETS:
            raise ValueError(
                f"feature_set {self.feature_set!r} is not one of {sorted(FEATURE_SETS)}"
            )
        if self.classify_on not in ("events", "episode"):
            raise ValueError(f"classify_on {self.classify_on!r} is not 'events' or 'episode'")
        if self.force_estimator not in ("eq5", "learnt"):
            raise ValueError(f"force_estimator {self.force_estimator!r} is not 'eq5' or 'learnt'")
        if self.release_rule not in ("t_th", "sequential"):
            raise ValueError(f"release_rule {self.release_rule!r} is not 't_th' or 'sequential'")
        if self.max_contact_opposition_deg is not None and not (
            0.0 <= self.max_contact_opposition_deg <= 180.0
        ):
            raise ValueError("max_contact_opposition_deg must be None or within 0-180 degrees")
        if self.arm_rest_s is not None and not self.arm_rest_s > 0.0:
            raise ValueError("arm_rest_s must be positive or None")
        if self.max_overload_s is not None and not self.max_overload_s > 0.0:
            raise ValueError("max_overload_s must be positive or None")
        if STRUCK in self.release_unlock_from_rest:
            raise ValueError(
                "the grip reflex's lock is lifted only from where the struck object settled "
                "(impact_unlock_settle_s), never from the rest (release_unlock_from_rest)"
            )
        if self.impact_unlock_settle_s is not None and not self.impact_unlock_settle_s >= 0.0:
            raise ValueError("impact_unlock_settle_s must be non-negative or None")
        rate = self.release_unlock_min_rate_N_per_s
        if rate is not None and not (rate >= 0.0 and math.isfinite(rate)):
            raise ValueError("release_unlock_min_rate_N_per_s must be non-negative or None")


@dataclass(slots=True)  # not frozen: a frozen __init__ costs microseconds the loop lacks
class StepResult:
    """What one step computed and decided.

    Attributes:
        timestamp_s: the frame's time.
        tip_force_E_N: ``(3, 3)`` force per finger in its fingertip frame (Eq. 5).
        tip_force_B_N: ``(3, 3)`` the same in the base frame (Alg. 1, line 2).
        load_force_B_N: ``(3,)`` ``sum_j ^B f_j``.
        load_change: ``Delta f_L`` of Eq. 6 (NaN while the window fills).
        event: ``load_change > f_th`` (line 14), or beyond the paper a slow load change
            (``ControllerConfig.ramp_event_window_s``): the frames that open and extend an
            episode.
        features: the Kalman state ``X``: ``(12,)`` for the ``angles`` feature set (layout
            :data:`letgo.core.features.FEATURE_NAMES`), ``(6,)`` for ``load``, ``(9,)`` for
            ``load_grasp`` (the filter's first 9 of 12 numbers).
        posterior: ``(n_classes,)`` ``p(h | X)``, or None without a model.
        direction: the MAP class of the current episode, or None.
        efforts_Nm: ``(15,)`` joint efforts to command.
        released: whether the object is (now or already) released.
        pull_N: how far the load force (newtons) has moved since the episode began.
        pull_B_N: ``(3,)`` that change itself (base frame, newtons), or None.
        pull_cos: cosine of its angle to the model's pull direction of ``h*`` (1 when there
            is no such direction or no change).
        in_contact: whether every fingertip's estimated force is at least
            ``min_contact_force_N`` on this frame.
        struck: whether the grip reflex is active (an impact less than ``impact_hold_s``
            ago, ``ControllerConfig.impact_rate_N_per_s``); it locks the episode against a
            release (``letgo.core.release.STRUCK``).
        release_input, release_event, new_episode: what this frame did to the release rule:
            whether it started a new episode (``new_episode()``), and the direction and event
            flag ``update()`` was called with (None: not called). The offline evaluation feeds
            exactly these to a rule from :func:`release_rule` (``letgo.analysis.evaluation``), so
            live and offline share every gate, lock and rule.
        release_time_s: timestamp of the release, or None.
        fault: the latched fault, or None.
        classified: whether this frame updated the posterior and the release rule (an event
            frame, or with ``classify_on="episode"`` any frame of an episode); without a
            model, whether it would have.
    """

    timestamp_s: float
    tip_force_E_N: NDArray[np.float64]
    tip_force_B_N: NDArray[np.float64]
    load_force_B_N: NDArray[np.float64]
    load_change: float
    event: bool
    features: NDArray[np.float64]
    posterior: NDArray[np.float64] | None
    direction: str | None
    efforts_Nm: NDArray[np.float64]
    released: bool
    release_time_s: float | None
    fault: Fault | None
    pull_N: float = 0.0
    classified: bool = False
    pull_B_N: NDArray[np.float64] | None = None
    pull_cos: float = 1.0
    in_contact: bool = True
    struck: bool = False
    release_input: str | None = None
    release_event: bool = False
    new_episode: bool = False


def _inverse_scale(force_scale: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(3, 1)`` estimate units per newton, per finger (0 where the scale is 0): turns a
    change of the reference force into the change of the estimate it should read."""
    s = np.asarray(force_scale, dtype=np.float64).reshape(3, 1)
    out = np.zeros_like(s)
    np.divide(1.0, s, out=out, where=s > 0.0)
    return out


@dataclass
class _RestMeasure:
    """The mean of the load features' samples over ``duration_s`` from the first one
    (:meth:`HandoverController.arm`)."""

    duration_s: float
    t0_s: float | None = None
    total: NDArray[np.float64] | None = None
    n: int = 0

    def add(self, t_s: float, sample: NDArray[np.float64]) -> NDArray[np.float64] | None:
        """Add one sample; the mean once ``duration_s`` has passed since the first, else
        None."""
        if self.t0_s is None:
            self.t0_s = t_s
        self.total = sample.copy() if self.total is None else self.total + sample
        self.n += 1
        if t_s - self.t0_s < self.duration_s - 1e-9:
            return None
        return self.total / self.n


@dataclass
class _Pipeline:
    """Per-handover state, rebuilt by ``reset``."""

    detector: LoadForceChangeDetector
    feature_window: TimeWindow
    kalman: ConstantVelocityKalmanFilter
    bayes: RecursiveBayes | None
    release: ReleaseRule | SequentialReleaseRule
    last_t: float | None = None
    last_event_t: float = -math.inf
    posterior: NDArray[np.float64] | None = None
    direction: str | None = None
    hold_jacobians: tuple[NDArray[np.float64], ...] = field(default_factory=tuple)
    # The rest of the load features: the scaled load (N), with load_grasp also the grasp
    # centre (mm).
    rest_scaled_load: NDArray[np.float64] = field(default_factory=lambda: np.zeros(3))
    resting: _RestMeasure | None = None  # arm(): the rest being measured again at the pose
    load_N: NDArray[np.float64] | None = None  # load force in newtons, this frame
    episode_load_N: NDArray[np.float64] | None = None  # gate load just before the episode
    gate_load_N: NDArray[np.float64] | None = None  # the load the pull gates read (N)
    prev_gate_load_N: NDArray[np.float64] | None = None
    pull_N: float = 0.0
    pull_B_N: NDArray[np.float64] | None = None
    pull_cos: float = 1.0
    load_feature_window: TimeWindow | None = None  # newtons, for the "load" feature set
    ramp: LoadRampDetector | None = None  # the slow load change (ControllerConfig.ramp_event_N)
    impact_until_t: float = -math.inf  # the grip reflex holds its raised forces until then
    impact_base_N: NDArray[np.float64] | None = None  # the gate load where a struck object settled
    prev_tips_N: NDArray[np.float64] | None = None  # (3, 3) the last frame's forces (newtons)
    prev_railed: NDArray[np.int64] | None = None  # its electrodes at 0 counts, per finger
    # The fault hold's reference (feed-forward, feedback's rest) at the last configuration it
    # used; None: the calibrated one.
    hold_reference: tuple[NDArray[np.float64], NDArray[np.float64]] | None = None


class HandoverController:
    """Algorithm 1 as a streaming controller.

    Args:
        model: a fitted direction classifier; without one the controller holds, detects
            events and computes features (as needed to collect training data) but never
            releases.
        config: tunables.
        kinematics: the hand's geometry (default: the numpy Shadow hand).
        force_models: the hand's fingertip force models (its sensor calibration) for the
            ``"learnt"`` estimator; default: loaded from ``config.force_model_path``, or the
            ones letgo ships. Ignored by ``"eq5"``.
    """

    def __init__(
        self,
        model: GaussianDirectionClassifier | None = None,
        config: ControllerConfig | None = None,
        kinematics: HandKinematics | None = None,
        force_models: ForceModel | FingertipForceModels | None = None,
    ) -> None:
        self.config = config or ControllerConfig()
        self._force_model: ForceModel | FingertipForceModels | None = None
        if self.config.force_estimator == "learnt":
            self._force_model = force_models or load_force_models(
                self.config.force_model_path or SHIPPED_MODEL
            )
        self.kinematics = kinematics or MujocoHandKinematics()
        self.model = model
        if model is not None:
            if not model.is_fitted:
                raise ValueError("the direction model is not fitted")
            if tuple(model.feature_names) != FEATURE_SETS[self.config.feature_set]:
                raise ValueError(
                    f"the model's feature layout does not match this controller's feature set "
                    f"{self.config.feature_set!r}"
                )
            if self.config.release_direction not in model.classes:
                raise ValueError(
                    f"release direction {self.config.release_direction!r} is not a model class "
                    f"{model.classes}"
                )
        self._sequential = self.config.release_rule == "sequential" and self.model is not None
        names = FEATURE_SETS[self.config.feature_set]
        self._n_features = len(names)
        # Where the load's rate (N/s) sits in the Kalman state, from the feature layout.
        self._load_rate_at = names.index("dload_x") if "dload_x" in names else None
        self._pull_dir: NDArray[np.float64] | None = None
        self._min_pull_cos = -math.inf
        if self.config.release_max_angle_deg is not None:
            u = None if self.model is None else self.model.metadata.get(PULL_DIRECTION_KEY)
            if u is not None:
                u = np.asarray(u, dtype=np.float64)
                if u.shape != (3,) or not np.isfinite(u).all() or np.linalg.norm(u) == 0:
                    raise ValueError(f"model metadata {PULL_DIRECTION_KEY!r} is not a 3-vector")
                self._pull_dir = u / np.linalg.norm(u)
            self._min_pull_cos = math.cos(math.radians(self.config.release_max_angle_deg))
        self.effort_controller = EffortController(
            self.kinematics.finger_joints,
            self.config.force_gain,
            effort_limits_vector(self.config.effort_limits_Nm),
        )
        self.validator = self._validator(self.config.frozen_after_s, self.config.max_overload_s)
        self.sensor_rest: SensorRest | None = None
        self.calibration: Calibration | None = None
        self.fault: Fault | None = None
        self._p: _Pipeline | None = None
        self._hold_jacobians: tuple[NDArray[np.float64], ...] = ()
        self._squeeze: FollowingSqueeze | None = None
        self._inv_scale = np.ones((3, 1))
        self._screen = FingerScreen()  # the healthy fingers of a fault hold
        self._hold_bad_joints: list[int] = []  # the joints the latched fault names

    def _validator(
        self, frozen_after_s: float, max_overload_s: float | None = None
    ) -> FrameValidator:
        c = self.config
        return FrameValidator(
            c.max_gap_s, frozen_after_s, self.kinematics.joint_ranges_rad,
            c.joint_range_margin_rad, c.max_joint_speed_rad_per_s, c.joint_jump_allowance_rad,
            c.max_grasp_deviation_rad, c.max_joint_age_s, c.max_joint_step_rad, max_overload_s,
        )  # fmt: skip

    # -- rest and calibration ----------------------------------------------------------------
    def _checked(self, frames: Sequence[SensorFrame], min_s: float, what: str) -> None:
        if len(frames) < 2:
            raise CalibrationError(f"{what} needs frames, got {len(frames)}")
        validator = self._validator(math.inf)  # no grasp to compare with yet, no overload
        for fr in frames:
            fault = validator.check(fr)
            if fault is not None:
                raise CalibrationError(
                    f"{what} data rejected: {fault.message} at t={fault.timestamp_s}"
                )
        span = covered_s([f.timestamp_s for f in frames])
        if span < min_s - 1e-9:
            raise CalibrationError(f"{what} needs at least {min_s} s of frames, got {span:.3f} s")

    def tare(self, frames: Sequence[SensorFrame]) -> SensorRest:
        """Measure the no-contact sensor levels (median per channel) from frames in which no
        fingertip touches anything."""
        self._checked(frames, self.config.min_tare_s, "tare")
        el = np.median([f.electrodes_counts for f in frames], axis=0)
        pdc = np.median([f.pdc_counts for f in frames], axis=0)
        self.sensor_rest = SensorRest(el, pdc)
        return self.sensor_rest

    def _eq5_E(self, frame: SensorFrame) -> NDArray[np.float64]:
        """Eq. 3-5 per finger, fingertip frames: ``(3, 3)``."""
        rest = self.sensor_rest
        assert rest is not None
        return biotac._estimate_frame_force(
            frame.electrodes_counts,
            frame.pdc_counts,
            rest.electrodes_counts,
            rest.pdc_counts,
            1.0 / self.config.saturation_drop_counts,
        )

    def _tip_force_E(self, frame: SensorFrame) -> NDArray[np.float64]:
        """``(3, 3)`` each fingertip's force in its own frame: the learnt model, or Eq. 3-5."""
        rest = self.sensor_rest
        assert rest is not None
        if self._force_model is not None:
            return self._force_model.frame_force_E(frame.electrodes_counts, rest.electrodes_counts)
        return self._eq5_E(frame)

    def _forces(
        self, frame: SensorFrame
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], FingertipKinematics]:
        """The loop's fingertip forces (fingertip and base frames) and the kinematics they
        were turned with."""
        f_E = self._tip_force_E(frame)
        kin = self.kinematics.fingertips(frame.joint_positions_rad)
        f_B = np.matvec(kin.base_R_tip, f_E)  # ^B f_j = ^B R_E f_j, all fingers in one call
        return f_E, f_B, kin

    def calibrate(
        self,
        frames: Sequence[SensorFrame],
        sensor_rest: SensorRest | None = None,
        hold_efforts_Nm: NDArray[np.float64] | None = None,
    ) -> Calibration:
        """Calibrate on at least ``min_calibration_s`` of a steady grasp (no perturbation).

        Args:
            frames: the steady grasp.
            sensor_rest: no-contact levels; default: the result of :meth:`tare`.
            hold_efforts_Nm: ``(15,)`` the efforts (beyond gravity compensation) that held the
                grasp during these frames, if known — the robot's own grasp controller knows
                what it commanded. Then the reference wrench is Eq. 1,
                ``^B F_j = (J_j^T)^+ Gamma_j``, in newtons, and the estimates (Eq. 5, whose
                scale is not calibrated) are scaled to it per finger for the feedback.
                Without them the estimated forces are the reference (scale 1).
        """
        if sensor_rest is not None:
            self.sensor_rest = sensor_rest
        if self.sensor_rest is None:
            raise NotCalibratedError("tare() the sensors (or pass sensor_rest) before calibrate()")
        cfg = self.config
        self._checked(frames, cfg.min_calibration_s, "calibration")
        t = np.array([f.timestamp_s for f in frames])
        forces = [self._forces(f) for f in frames]
        f_E = np.array([x[0] for x in forces])
        f_B = np.array([x[1] for x in forces])
        rest_E = f_E.mean(axis=0)
        weak = [FINGERS[j] for j in range(3) if np.linalg.norm(rest_E[j]) < cfg.min_contact_force_N]
        if weak:
            raise CalibrationError(f"no steady contact on finger(s) {weak} during calibration")
        rest_angles = spherical_angles(rest_E)
        diffs = half_window_differences(t, f_B.sum(axis=1), cfg.window_s)
        load_cov = steady_state_covariance(diffs, cfg.load_change_min_std_N)
        win = TimeWindow(cfg.window_s, (3, 3))
        thetas = []
        for ti, fi in zip(t, f_E, strict=True):
            win.push(float(ti), fi)
            thetas.append(angle_deviation(win.mean(), rest_angles))
        thetas_arr = np.array(thetas)
        R = np.cov(thetas_arr, rowvar=False) + np.eye(6) * cfg.feature_noise_floor_rad**2
        est_B = f_B.mean(axis=0)
        residual = np.zeros(N_JOINTS)
        grasp_q = np.mean([f.joint_positions_rad for f in frames], axis=0)
        kin0 = self.kinematics.fingertips(grasp_q)
        if hold_efforts_Nm is None:
            ref_B, scale = est_B, np.ones(3)
        else:
            tau = np.asarray(hold_efforts_Nm, dtype=np.float64)
            if tau.shape != (N_JOINTS,) or not np.isfinite(tau).all():
                raise CalibrationError("hold_efforts_Nm must be a finite (15,) vector")
            # Eq. 1. The residual (posture, a thumb's fifth joint) is kept as a constant, so
            # that at the calibrated configuration the feed-forward equals the efforts that
            # held the grasp and taking over is seamless.
            ref_B, residual = grasp_wrench(kin0.jacobians, self.kinematics.finger_joints, tau)
            scale = np.linalg.norm(ref_B, axis=1) / np.linalg.norm(est_B, axis=1)
        # R of the "load" feature set: the window-mean scaled load at rest.
        lwin = TimeWindow(cfg.window_s, (3,))
        cwin = TimeWindow(cfg.window_s, (3,))
        loads, centres = [], []
        for ti, fi, (_, _, kin_i) in zip(t, f_B, forces, strict=True):
            lwin.push(float(ti), scale @ fi)
            loads.append(lwin.mean())
            cwin.push(float(ti), 1000.0 * kin_i.base_p_tip_m.mean(axis=0))
            centres.append(cwin.mean())
        R_load = np.cov(np.array(loads), rowvar=False) + np.eye(3) * (
            cfg.load_feature_noise_floor_N**2
        )
        centres_mm = np.array(centres)
        R_motion = np.cov(np.hstack([np.array(loads), centres_mm]), rowvar=False) + np.diag(
            [cfg.load_feature_noise_floor_N**2] * 3 + [cfg.grasp_motion_noise_floor_mm**2] * 3
        )
        self.calibration = Calibration(
            contact_opposition_deg=self._opposition_deg(frames, forces),
            sensor_rest=self.sensor_rest,
            reference_force_B_N=ref_B,
            estimated_force_B_N=est_B,
            force_scale=scale,
            hold_residual_Nm=residual,
            load_force_cov_N2=np.cov(f_B.sum(axis=1), rowvar=False)
            + np.eye(3) * cfg.load_change_min_std_N**2,
            rest_force_E_N=rest_E,
            rest_angles_rad=rest_angles,
            load_change_cov_N2=load_cov,
            feature_noise_cov_rad2=R,
            duration_s=float(t[-1] - t[0]),
            n_frames=len(frames),
            scaled_to_newtons=hold_efforts_Nm is not None,
            feature_noise_covs={"load": R_load, "load_grasp": R_motion},
            grasp_centre_B_m=centres_mm.mean(axis=0) / 1000.0,
        )
        self._hold_jacobians = forces[-1][2].jacobians
        self._squeeze = FollowingSqueeze.from_reference(ref_B, kin0.base_p_tip_m)
        self._inv_scale = _inverse_scale(scale)
        self.validator.grasp_joints_rad = grasp_q
        self.reset()
        return self.calibration

    def _opposition_deg(
        self,
        frames: Sequence[SensorFrame],
        forces: Sequence[tuple[NDArray[np.float64], NDArray[np.float64], FingertipKinematics]],
    ) -> float:
        """``Calibration.contact_opposition_deg``: from Eq. 5's directions (the contact
        normals the electrodes see), whichever force estimator runs the loop. ``forces``:
        :meth:`_forces` of ``frames``, whose kinematics (and, with Eq. 5, forces) it reuses."""
        normals = np.zeros((3, 3))
        for f, (_, f_B, kin) in zip(frames, forces, strict=True):
            if self._force_model is not None:  # the loop's forces are learnt: Eq. 5's own
                f_B = np.matvec(kin.base_R_tip, self._eq5_E(f))
            normals += f_B / np.maximum(np.linalg.norm(f_B, axis=1, keepdims=True), 1e-12)
        return opposition_deg(normals)

    def load_calibration(
        self, calibration: Calibration, hold_joint_positions_rad: NDArray[np.float64]
    ) -> None:
        """Use a stored calibration (for example the one a model was trained with)."""
        self.sensor_rest = calibration.sensor_rest
        self.calibration = calibration
        kin0 = self.kinematics.fingertips(hold_joint_positions_rad)
        self._hold_jacobians = kin0.jacobians
        self._squeeze = FollowingSqueeze.from_reference(
            calibration.reference_force_B_N, kin0.base_p_tip_m
        )
        self._inv_scale = _inverse_scale(calibration.force_scale)
        self.validator.grasp_joints_rad = np.array(hold_joint_positions_rad, dtype=np.float64)
        self.reset()

    # -- running -----------------------------------------------------------------------------
    def reset(self) -> None:
        """Start a new handover with the current calibration: empty windows, filter at rest,
        uniform priors, not released, no fault."""
        if self.calibration is None:
            raise NotCalibratedError("calibrate() before reset()")
        cfg, cal = self.config, self.calibration
        motion = cfg.feature_set == "load_grasp"
        rest_load_N = cal.force_scale @ cal.estimated_force_B_N
        if motion and not (
            np.isfinite(cal.grasp_centre_B_m).all() and "load_grasp" in cal.feature_noise_covs
        ):
            raise CalibrationError(
                "this calibration record predates the load_grasp feature set (no grasp "
                "centre): calibrate() again"
            )
        self._p = _Pipeline(
            detector=LoadForceChangeDetector(
                cal.load_change_cov_N2, cfg.load_change_threshold, cfg.window_s
            ),
            feature_window=TimeWindow(cfg.window_s, (3, 3)),
            kalman=self._make_filter(),
            bayes=(
                RecursiveBayes(
                    len(self.model.classes), cfg.posterior_forgetting, cfg.posterior_floor
                )
                if self.model is not None
                else None
            ),
            release=release_rule(self.config, None if self.model is None else self.model.classes),
            hold_jacobians=self._hold_jacobians,
            rest_scaled_load=(
                np.concatenate([rest_load_N, 1000.0 * cal.grasp_centre_B_m])
                if motion
                else rest_load_N
            ),
            load_feature_window=TimeWindow(cfg.window_s, (6,) if motion else (3,)),
            ramp=(
                LoadRampDetector(cfg.ramp_event_window_s, cfg.ramp_event_N)
                if cfg.ramp_event_window_s is not None and cal.scaled_to_newtons
                else None
            ),
        )
        self.fault = None
        self.validator.reset()

    def _make_filter(self) -> ConstantVelocityKalmanFilter:
        cfg, cal = self.config, self.calibration
        assert cal is not None
        if cfg.feature_set == "angles":
            return ConstantVelocityKalmanFilter(cal.feature_noise_cov_rad2, cfg.kalman_process_psd)
        R = cal.feature_noise_covs.get(cfg.feature_set)
        if R is None:  # a calibration record from before this feature set
            R = np.eye(3) * cfg.load_feature_noise_floor_N**2
        return ConstantVelocityKalmanFilter(R, cfg.load_kalman_process_psd)

    def arm(self) -> None:
        """A handover begins here, at the pose where the person takes the object:
        :meth:`reset`, and beyond the paper, with the ``load`` and ``load_grasp`` features,
        their rest is measured again as the mean over the first ``ControllerConfig.
        arm_rest_s`` of frames without a load-force change (an event, Eq. 6 or a slow
        change, starts the measure again: the grasp still settles after the arm stops), and
        until then nothing is classified and nothing released.

        The calibration's rest is the load (and grasp centre) where the hand calibrated. A
        robot that carries the object to the person turns the hand on the way, and with it
        the object's weight in the base frame: a turn by ``phi`` moves a weight ``W`` by
        ``2 W sin(phi / 2)``, 2.5 N for 0.3 kg turned by 50 degrees, more than a 2 N pull,
        and the features would read that offset as a pull. The pull is what changes after
        the arm stops. A receiver already pulling as the handover arms has part of the pull
        taken into the rest: it then takes more pulling, never less. With ``arm_rest_s =
        None``, or the paper's angle features, this is :meth:`reset`."""
        self.reset()
        assert self._p is not None
        cfg = self.config
        if cfg.arm_rest_s is not None and cfg.feature_set in LOAD_FEATURE_SETS:
            self._p.resting = _RestMeasure(cfg.arm_rest_s)

    def clear_fault(self) -> None:
        """Re-arm after a fault: windows and filter restart (their data may be stale); the
        posterior and the release clock restart too. Calibration is kept, and so is the rest
        :meth:`arm` measured (one still being measured starts again)."""
        released = self._p.release.released if self._p else False
        release_time = self._p.release.release_time_s if self._p else None
        before = self._p
        self.reset()
        assert self._p is not None
        if before is not None and before.resting is not None:
            self._p.resting = _RestMeasure(before.resting.duration_s)
        elif before is not None:
            self._p.rest_scaled_load = before.rest_scaled_load
        if released:  # a release is never undone by clearing a fault
            self._p.release.released = True
            self._p.release.release_time_s = release_time

    @property
    def released(self) -> bool:
        return self._p is not None and self._p.release.released

    @property
    def force_models(self) -> ForceModel | FingertipForceModels | None:
        """The hand's force models the learnt estimator runs on (None with Eq. 5): what a
        recording stores so that a replay computes the same forces."""
        return self._force_model

    def latch_fault(self, fault: Fault) -> StepResult:
        """Latch a fault seen outside the frames (a driver whose sensor stream stopped, say)
        and return the holding step at ``fault.timestamp_s``: the feed-forward at the last
        trusted configuration, never a release. Cleared by :meth:`clear_fault` like any other.
        """
        if self._p is None or self.calibration is None:
            raise NotCalibratedError("tare() and calibrate() before latch_fault()")
        self._latch(fault)
        return self._hold_result(fault.timestamp_s)

    def _latch(self, fault: Fault) -> None:
        """Latch ``fault`` (the first one stays): set aside the joints it names, for the
        rest of the fault, and start screening the fingers the hold takes feedback from."""
        if self.fault is None:
            self.fault = fault
            self._hold_bad_joints = sorted(JOINT_NAMES.index(n) for n in fault.joints)
            self._screen.start(self.validator.last_channels)

    def _unlocks(self) -> bool:
        """Whether a frame that passed ``h*`` through every gate lifts the episode's lock:
        one by a ``release_unlock_from_rest`` direction once the load has moved from the
        rest, the grip reflex's (``STRUCK``) once it has moved from where the struck object
        settled (``ControllerConfig.impact_unlock_settle_s``). A pull goes beyond where the
        load rested; the end of a push, or the object settling after a bump, goes back to
        it. The lift from the rest also needs the pull still rising
        (``release_unlock_min_rate_N_per_s``)."""
        p, cfg = self._p, self.config
        by = p.release.locked_by
        if by in cfg.release_unlock_from_rest:
            return self._pulled_from(p.rest_scaled_load[:3]) and self._pull_rising()
        if by == STRUCK and p.impact_base_N is not None:
            return self._pulled_from(p.impact_base_N)
        return False

    def _pulled_from(self, base_N: NDArray[np.float64]) -> bool:
        """Whether the gate's load (newtons) has moved from ``base_N`` by at least
        ``min_pull_N``, within ``release_max_angle_deg`` of the model's pull direction.
        False without load features."""
        p, cfg = self._p, self.config
        if cfg.feature_set not in LOAD_FEATURE_SETS or p.gate_load_N is None:
            return False
        d = p.gate_load_N - base_N
        size = math.sqrt(float(d @ d))
        if not size >= cfg.min_pull_N or size == 0.0:  # "not >=": a NaN never lifts a lock
            return False
        return self._pull_dir is None or float(d @ self._pull_dir) >= self._min_pull_cos * size

    def _pull_rising(self) -> bool:
        """Whether the filtered load moves towards the model's pull direction at least at
        ``release_unlock_min_rate_N_per_s`` (the Kalman state's rate, N/s; the load
        features' ``dL``). True without a minimum; False while the filter does not run
        (``arm()`` measuring the rest), without a pull direction to compare with, or without
        load features."""
        p, cfg = self._p, self.config
        if cfg.release_unlock_min_rate_N_per_s is None:
            return True
        i = self._load_rate_at
        if p.resting is not None or self._pull_dir is None or i is None:
            return False
        rate = float(p.kalman.x[i : i + 3] @ self._pull_dir)
        return rate >= cfg.release_unlock_min_rate_N_per_s  # a NaN never lifts a lock

    def _grip_reference(
        self, kin: FingertipKinematics
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Eq. 2's reference at configuration ``kin``: the feed-forward force (N) and the
        resting estimate the feedback compares with (estimate units). With
        ``squeeze_follows_tips`` the squeeze follows the fingertips
        (:class:`letgo.core.grip.FollowingSqueeze`) and the resting estimate moves with it,
        so that re-aiming the squeeze is not read as a force error."""
        cal = self.calibration
        assert cal is not None
        if not self.config.squeeze_follows_tips or self._squeeze is None:
            return cal.reference_force_B_N, cal.estimated_force_B_N
        f_ref = self._squeeze.reference(kin.base_p_tip_m)
        return f_ref, cal.estimated_force_B_N + (f_ref - cal.reference_force_B_N) * self._inv_scale

    def _hold_result(self, t_s: float, frame: SensorFrame | None = None) -> StepResult:
        r"""The fault hold (docs/faults.md): the normal grip on what can still be trusted.

        The joints a fault names are set aside for the rest of it, at their calibrated
        angles (a held grasp stays within about 0.16 rad of them). On a ``frame`` whose
        joint angles so completed pass
        :meth:`letgo.core.faults.FrameValidator.joints_plausible`, the hold is Eq. 2 as in
        :meth:`step` at that configuration, with feedback from the fingers whose BioTACs
        still read (:class:`letgo.core.faults.FingerScreen`); a finger whose BioTAC does not
        gets its feed-forward ``J_j^T \bar F_j`` alone. No grip reflex: its load needs all
        three fingers. On any other frame (stale or implausible joints), and for a fault
        latched from outside without one, the hold is the feed-forward alone at the last
        configuration so used (at first, the last frame before the fault). Once released,
        the hand stays open.
        """
        p, cal = self._p, self.calibration
        assert p is not None and cal is not None
        z3 = np.zeros((3, 3))
        f_B = None
        if frame is not None and not p.release.released:
            q = frame.joint_positions_rad
            if self._hold_bad_joints:
                grasp = self.validator.grasp_joints_rad
                assert grasp is not None  # set by calibration
                q = q.copy()
                q[self._hold_bad_joints] = grasp[self._hold_bad_joints]
            if self.validator.joints_plausible(frame, q):
                kin = self.kinematics.fingertips(q)
                p.hold_jacobians = kin.jacobians  # the last trusted configuration from now on
                p.hold_reference = self._grip_reference(kin)
                trusted = self._screen.update(frame)
                if any(trusted):
                    with np.errstate(invalid="ignore", over="ignore"):  # a faulty finger's NaN
                        f = np.matvec(kin.base_R_tip, self._tip_force_E(frame))
                    use = np.array(trusted) & np.isfinite(f).all(axis=1)
                    f_B = f
        f_ref, m_ref = (
            (cal.reference_force_B_N, cal.estimated_force_B_N)
            if p.hold_reference is None
            else p.hold_reference
        )
        if f_B is not None:  # a finger without feedback reads its resting force
            f_B = np.where(use[:, None], f_B, m_ref)
        eff = self.effort_controller.efforts(
            p.hold_jacobians,
            f_ref,
            f_B,
            m_ref,
            cal.force_scale,
            joint_feedforward_Nm=cal.hold_residual_Nm,
        )
        if p.release.released:  # stays open: a fault after the release does not re-grasp
            eff = -self.config.release_opening_scale * eff
        return StepResult(
            t_s, z3, z3, np.zeros(3), math.nan, False, p.kalman.x.copy(),
            p.posterior, p.direction, eff, p.release.released, p.release.release_time_s, self.fault,
        )  # fmt: skip

    def step(self, frame: SensorFrame) -> StepResult:
        """Run Algorithm 1 on one frame."""
        if self._p is None or self.calibration is None:
            raise NotCalibratedError("tare() and calibrate() before step()")
        p, cfg, cal = self._p, self.config, self.calibration
        # Raises FrameError on wrong shapes. Once released the hand opens: the grasp is gone.
        fault = self.validator.check(frame, grasp=not p.release.released)
        if fault is not None:
            self._latch(fault)
        if p.release.released or self.fault is not None:
            return self._hold_result(frame.timestamp_s, frame)

        t = frame.timestamp_s
        f_E, f_B, kin = self._forces(frame)  # Eq. 3-5, line 2
        jacobians = kin.jacobians
        load = f_B.sum(axis=0)
        change = p.detector.update(t, load)  # lines 4-5

        load_features = cfg.feature_set in LOAD_FEATURE_SETS
        gate = cfg.min_pull_N > 0.0 and cal.scaled_to_newtons
        reflex = cfg.impact_rate_N_per_s is not None and cal.scaled_to_newtons
        if gate or reflex or load_features or p.ramp is not None:
            p.load_N = cal.force_scale @ f_B  # load force in newtons (per-finger scaled)
        # The impact reflex's rate: p.last_t is still the previous frame's time here.
        if reflex:
            tips_N = cal.force_scale[:, None] * f_B  # per finger, newtons
            railed = electrodes_at_rail(frame.electrodes_counts)
            if (
                p.prev_tips_N is not None
                and p.last_t is not None
                and t > p.last_t
                and t >= p.impact_until_t  # the reflex's own squeeze is no impact
            ):
                # A finger whose electrodes step onto or off the rail steps its force with
                # them (a clipped channel under-reads): the rate is the other fingers'.
                d = (tips_N - p.prev_tips_N)[railed == p.prev_railed].sum(axis=0)
                if math.sqrt(float(d @ d)) > cfg.impact_rate_N_per_s * (t - p.last_t):
                    p.impact_until_t = t + cfg.impact_hold_s  # struck
                    p.impact_base_N = None
            p.prev_tips_N, p.prev_railed = tips_N, railed
        struck = t < p.impact_until_t
        if p.last_t is not None:
            p.kalman.predict(t - p.last_t)  # line 12
        sample = None  # this frame's load features before their rest (load feature sets)
        if load_features:  # beyond the paper: ControllerConfig.feature_set
            assert p.load_feature_window is not None and p.load_N is not None
            if cfg.feature_set == "load_grasp":
                centre_mm = 1000.0 * kin.base_p_tip_m.mean(axis=0)
                sample = np.concatenate([p.load_N, centre_mm])
            else:
                sample = p.load_N
            p.load_feature_window.push(t, sample)
            if p.resting is None:  # arm(): no features before the rest at this pose is known
                p.kalman.update((p.load_feature_window.mean() - p.rest_scaled_load).tolist(), False)
        else:
            p.feature_window.push(t, f_E)  # line 3
            # Per-finger quantities on Python floats from here: for 3 fingers and 6 angles,
            # math is several times cheaper than numpy's per-call cost.
            mean_E = p.feature_window.mean().tolist()
            min_sq, in_contact = cfg.min_contact_force_N**2, True
            for fx, fy, fz in mean_E:  # a loop: a third of the cost of all() over a generator
                if not fx * fx + fy * fy + fz * fz >= min_sq:  # "not >=": a NaN is no contact
                    in_contact = False
                    break
            if in_contact:
                theta = _angle_deviation(mean_E, cal.rest_angles_rad.tolist())  # lines 6-11
                p.kalman.update(theta)  # line 13
        p.last_t = t
        # A new array each step; with load_grasp the Kalman state's first 9 of 12 (the grasp
        # centre's rate is filtered but not classified, letgo.core.features.FEATURE_SETS).
        X = p.kalman.x[: self._n_features]
        # The load the pull gates read: with the load features, the filtered one (X's first
        # three are the window-mean load minus its rest), which does not flicker across the
        # angle gate as one frame's does; else, and while arm() measures the rest (the
        # filter is not updated, and the rest is the calibration's), the frame's.
        filtered = load_features and p.resting is None
        p.gate_load_N = X[:3] + p.rest_scaled_load[:3] if filtered else p.load_N
        if (
            cfg.impact_unlock_settle_s is not None
            and p.impact_base_N is None
            and math.isfinite(p.impact_until_t)
            and t >= p.impact_until_t + cfg.impact_unlock_settle_s
        ):  # where the struck object settled, once the reflex is over
            p.impact_base_N = np.array(p.gate_load_N)

        event = p.detector.is_event(change)  # line 14
        if p.ramp is not None:  # beyond the paper: a slow change is a load change too
            ramping = p.ramp.update(t, p.load_N)  # type: ignore[arg-type]
            event = event or ramping
        if p.resting is not None:  # arm(): the rest is the mean of a quiet spell: an event
            # (the grasp still settling, or a pull already) starts the measure again.
            assert sample is not None  # arm() measures a rest only for load features
            if event:
                p.resting = _RestMeasure(p.resting.duration_s)
            elif (rest := p.resting.add(t, sample)) is not None:
                p.rest_scaled_load, p.resting = rest, None
        new_episode, rule_in, rule_event = False, None, False  # what the release rule got
        if event:
            if t - p.last_event_t >= cfg.quiet_reset_s:  # a new episode: uniform priors
                if p.bayes is not None:
                    p.bayes.reset()
                p.release.new_episode()
                new_episode = True
                p.episode_load_N = (
                    p.prev_gate_load_N if p.prev_gate_load_N is not None else p.gate_load_N
                )
            p.last_event_t = t
        # Line 14, or beyond the paper every frame of an episode (ControllerConfig.classify_on).
        classify = (
            event
            or (cfg.classify_on == "episode" and t - p.last_event_t < cfg.quiet_reset_s - 1e-9)
        ) and p.resting is None  # no decision before the rest is known
        touching = True
        min_sq = cfg.min_contact_force_N**2
        for fx, fy, fz in f_E.tolist():
            if not fx * fx + fy * fy + fz * fz >= min_sq:  # "not >=": a NaN is no contact
                touching = False
                break
        if classify:
            if gate:  # the pull on every classified frame: the evaluation and training read it
                base = p.episode_load_N if p.episode_load_N is not None else p.gate_load_N
                d = p.gate_load_N - base  # type: ignore[operator]
                p.pull_B_N = d
                p.pull_N = math.sqrt(float(d @ d))
                if self._pull_dir is not None and p.pull_N > 0.0:
                    p.pull_cos = float(d @ self._pull_dir) / p.pull_N
                elif self._pull_dir is None and cfg.release_max_angle_deg is not None:
                    p.pull_cos = -1.0  # no direction to compare with: h* never counts
            if p.bayes is not None and self.model is not None:
                posterior = p.bayes.update(self.model.log_likelihood(X))  # line 15, Eq. 7-8
                post = posterior.tolist()
                if not math.isfinite(math.fsum(post)):
                    # A NaN posterior would make the argmax pick class 0 (by default the
                    # release direction): never decide on it, hold instead.
                    self._latch(
                        Fault(FaultKind.NONFINITE, "non-finite posterior (features or model)", t)
                    )
                    return self._hold_result(frame.timestamp_s, frame)
                p.posterior = posterior
                p.direction = self.model.classes[post.index(max(post))]  # line 16 (argmax)
                weak = (
                    (
                        gate
                        and p.direction == cfg.release_direction
                        and (p.pull_N < cfg.min_pull_N or p.pull_cos < self._min_pull_cos)
                    )
                    or (cfg.release_needs_contact and not touching)
                    or not cfg.grasp_opposes(cal.contact_opposition_deg)
                    or self.validator.suspect  # a fault not confirmed yet (frozen, stale)
                    or self.validator.overloaded  # a channel at the rail under-reads
                )
                held_back = struck or weak
                # A frame whose joint readings cannot be judged yet (a joint state that did not
                # advance, the start of a step: FrameValidator.defer_release) could complete a
                # release on joint angles that are already wrong: the rule is not updated, the
                # release waits for the next frame. (A gate's RETURNING or STRUCK still goes
                # in: they only restart or lock.)
                if held_back or not self.validator.defer_release:
                    rule_in = STRUCK if struck else RETURNING if held_back else p.direction
                    if (
                        rule_in == cfg.release_direction and p.release.locked and self._unlocks()
                    ):  # a pull that began as a relax, or came after a bump had settled
                        p.release.new_episode()
                        new_episode = True
                    rule_event = event
                    p.release.update(  # lines 17-21
                        t, rule_in, event, p.bayes.log_posterior if self._sequential else None
                    )
        if p.release.released:
            efforts = -cfg.release_opening_scale * self.effort_controller.efforts(
                jacobians, cal.reference_force_B_N, None, joint_feedforward_Nm=cal.hold_residual_Nm
            )
        else:
            f_ref, m_ref = self._grip_reference(kin)
            p.hold_reference = (f_ref, m_ref)  # where a fault hold would start from
            if struck:  # squeeze harder, fading out linearly: a step down is a load change
                left = (p.impact_until_t - t) / cfg.impact_hold_s
                gain = 1.0 + cfg.impact_grip_gain * min(left, 1.0)
                f_ref, m_ref = gain * f_ref, gain * m_ref
            efforts = self.effort_controller.efforts(  # line 23
                jacobians, f_ref, f_B, m_ref, cal.force_scale, cal.hold_residual_Nm
            )
        p.hold_jacobians = jacobians
        p.prev_gate_load_N = p.gate_load_N
        return StepResult(
            t, f_E, f_B, load, change, event, X, p.posterior, p.direction, efforts,
            p.release.released, p.release.release_time_s, None, p.pull_N, classify, p.pull_B_N,
            p.pull_cos, touching, struck, rule_in, rule_event, new_episode,
        )  # fmt: skip
