"""Input checks: which frames the core refuses to act on.

A bad frame puts the controller in a fault state, in which it holds the object (Eq. 2 on what it
still trusts: :class:`FingerScreen`, :meth:`FrameValidator.joints_plausible`, ``Fault.joints``;
docs/faults.md) and never releases. Shapes are checked first and
raise (:class:`letgo.core.frames.FrameError`): a wrongly shaped frame is a programming error, not a
sensor condition.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from letgo.core.frames import (
    ADC_MAX_COUNTS,
    FINGERS,
    JOINT_NAMES,
    N_FINGERS,
    SensorFrame,
    check_frame_shapes,
)

_NONE_SAME = (False,) * N_FINGERS

_add = np.add.reduce
"""``x.sum(axis)`` without its Python wrapper (the per-frame checks)."""


def electrodes_at_rail(electrodes_counts: NDArray[np.float64]) -> NDArray[np.int64]:
    """``(3,)`` per finger, how many electrodes read 0 counts: the rail a hard press drives
    them to (an *overload*, :attr:`FrameValidator.overloaded`). The one definition the
    validator's overload check and the controller's grip reflex share (a finger whose count
    changed between frames steps its force with the clipped channel, not with the object)."""
    return (electrodes_counts == 0.0).sum(axis=1)


class FaultKind(enum.Enum):
    NONFINITE = "non-finite value"
    SATURATED = "saturated channel"
    FROZEN = "frozen sensor"
    TIME_NOT_INCREASING = "timestamp did not increase"
    GAP = "gap in time"
    SENSOR_LOST = "sensor stream lost"  # raised by a driver (the ROS node), not by the validator
    JOINT_RANGE = "joint angle out of range"
    JOINT_JUMP = "joint angle jumped"
    JOINT_STEP = "joint angle stepped"
    GRASP_CHANGED = "grasp configuration far from the calibrated one"
    JOINTS_STALE = "joint state too old"


@dataclass(frozen=True, slots=True)
class Fault:
    """A latched fault: its kind, what was wrong, and the frame time it was seen at.

    ``joints`` names the joints whose angles are what faulted (out of range, jumped, stepped,
    far from the grasp, non-finite), empty when the fault is not one joint's reading: the
    fault hold keeps using the other joints (docs/faults.md).
    """

    kind: FaultKind
    message: str
    timestamp_s: float
    joints: tuple[str, ...] = ()


class FrameValidator:
    """Stateful per-frame checks.

    * NaN or inf anywhere (timestamp, channels, joints);
    * a BioTAC channel at the ADC rails (0 or 4095 counts): saturated or disconnected; with
      ``max_overload_s`` set, electrodes at 0 on a finger whose PDC and other channels read
      are an *overload* for up to that long (:attr:`overloaded`), not a fault;
    * a finger whose 20 channels are bit-identical for ``frozen_after_s`` (a live BioTAC always
      shows a count or two of noise; a frozen driver repeats the last frame);
    * a timestamp that does not increase;
    * a gap of more than ``max_gap_s`` between frames;
    * joint angles (every base-frame force depends on them, so a bad encoder or a stalled
      driver is a path to a false release): outside ``joint_ranges_rad`` widened by
      ``joint_range_margin_rad``; a change between two frames beyond
      ``max_joint_speed_rad_per_s * dt + joint_jump_allowance_rad`` (faster than the hand
      moves); any joint further than ``max_grasp_deviation_rad`` from
      :attr:`grasp_joints_rad` (the calibrated grasp, set by the controller; not checked while
      ``grasp=False``, e.g. once released and opening); a joint state whose own time
      (``SensorFrame.joint_timestamp_s``) is more than ``max_joint_age_s`` from the frame's;
      while the hand holds (``grasp=True``), a step: one joint sample that changed by more
      than ``max_joint_step_rad`` beyond both the change before it and the change after it
      (an encoder offset that appears in one sample, judged one sample later; a held
      finger's real motion is spread over several samples).

    Args:
        max_gap_s: largest accepted time between consecutive frames.
        frozen_after_s: how long identical channels are tolerated.
        joint_ranges_rad: ``(15, 2)`` lower and upper limit per joint, or None (no range check).
        joint_range_margin_rad, max_joint_speed_rad_per_s, joint_jump_allowance_rad,
        max_grasp_deviation_rad, max_joint_age_s, max_joint_step_rad: the joint thresholds
            above (the values and their reasons: :class:`letgo.core.controller.ControllerConfig`).
        max_overload_s: how long electrodes may sit at 0 counts as an overload (a press hard
            enough to drive them to the rail) before it is a ``SATURATED`` fault; None: at
            once. An overload has at most ``max_overload_electrodes`` electrodes of a finger
            at 0, none at 4095, and every PDC strictly inside the rails: a disconnected or
            dead BioTAC puts many channels at a rail, and a stuck electrode stays there.
            The time runs from the overload's first frame; a frame without one ends it. An
            electrode that flickers on and off the rail therefore never latches, but none of
            its frames at 0 counts towards a release.
    """

    def __init__(
        self,
        max_gap_s: float = 0.05,
        frozen_after_s: float = 0.2,
        joint_ranges_rad: NDArray[np.float64] | None = None,
        joint_range_margin_rad: float = 0.1,
        max_joint_speed_rad_per_s: float = 10.0,
        joint_jump_allowance_rad: float = 0.05,
        max_grasp_deviation_rad: float = 0.5,
        max_joint_age_s: float = 0.05,
        max_joint_step_rad: float = 0.03,
        max_overload_s: float | None = None,
        max_overload_electrodes: int = 6,
    ) -> None:
        self.max_gap_s = max_gap_s
        self.frozen_after_s = frozen_after_s
        self._lo = np.full(len(JOINT_NAMES), -math.inf)
        self._hi = np.full(len(JOINT_NAMES), math.inf)
        if joint_ranges_rad is not None:
            r = np.asarray(joint_ranges_rad, dtype=np.float64)
            self._lo, self._hi = r[:, 0] - joint_range_margin_rad, r[:, 1] + joint_range_margin_rad
        self.max_joint_speed_rad_per_s = max_joint_speed_rad_per_s
        self.joint_jump_allowance_rad = joint_jump_allowance_rad
        self.max_grasp_deviation_rad = max_grasp_deviation_rad
        self.max_joint_age_s = max_joint_age_s
        self.max_joint_step_rad = max_joint_step_rad
        self.max_overload_s = max_overload_s
        self.max_overload_electrodes = max_overload_electrodes
        self.grasp_joints_rad = None
        self.reset()

    @property
    def grasp_joints_rad(self) -> NDArray[np.float64] | None:
        """The calibrated grasp's joint angles (kept across :meth:`reset`), or None."""
        return self._grasp

    @grasp_joints_rad.setter
    def grasp_joints_rad(self, q: NDArray[np.float64] | None) -> None:
        self._grasp = None if q is None else np.array(q, dtype=np.float64)
        # Per joint, as Python floats (a loop over 15 is cheaper than numpy's calls): the
        # accepted interval, without and with the grasp's.
        self._bounds = list(zip(self._lo.tolist(), self._hi.tolist(), strict=True))
        self._grasp_bounds = self._bounds
        if self._grasp is not None:
            d = self.max_grasp_deviation_rad
            lo, hi = np.maximum(self._lo, self._grasp - d), np.minimum(self._hi, self._grasp + d)
            self._grasp_bounds = list(zip(lo.tolist(), hi.tolist(), strict=True))

    def reset(self) -> None:
        self._last_t: float | None = None
        self._last_el: np.ndarray | None = None
        self._last_pdc: np.ndarray | None = None
        self._last_q: list[float] | None = None
        self._q: list[float] = []
        self.suspect = False
        """Whether the last accepted frame looked like the start of a fault that its check
        confirms only later: a finger's channels identical to the previous frame's (frozen
        after ``frozen_after_s``), or a joint state older than half ``max_joint_age_s``. The
        controller lets no such frame count towards a release, so that nothing releases
        while a fault is still being confirmed."""
        self._joint_suspect = False
        self.overloaded = False
        """Whether the last accepted frame had electrodes at 0 counts that are an overload
        (``max_overload_s``), not a fault: its forces under-read the press, so the
        controller lets it count towards no release (docs/faults.md)."""
        self._overload_since: float | None = None
        self.defer_release = False
        """Whether the last accepted frame's joint readings cannot be judged yet, so that no
        release may complete on it (the controller does not update its release rule on such a
        frame; the release waits for the next frame, it is not restarted):

        * its joint state did not advance since the previous frame's
          (``SensorFrame.joint_timestamp_s`` not later): a joint driver that stalls keeps
          pairing new tactile frames with the joint state it already gave, whose age stays
          below every threshold for a frame or two. Not judged when the source gives no joint
          time (a recording);
        * while holding, a joint changed by more than ``max_joint_step_rad`` beyond its change
          into the previous sample: the start of a step, confirmed or not by the next
          sample."""
        self._last_joint_t: float | None = None
        # The step check's joint samples (a frame whose joint state did not advance is none):
        # the last one, and the changes into it and into the one before.
        self._sample_q: list[float] | None = None
        self._step_d: list[float] | None = None
        self._step_d_before: list[float] | None = None
        # Per finger, as Python floats (three of them: cheaper than numpy at this size): the
        # channel sum of the last frame and the time since which its channels are unchanged.
        self._last_sums = [math.nan] * N_FINGERS
        self._unchanged_since = [0.0] * N_FINGERS

    def check(self, frame: SensorFrame, grasp: bool = True) -> Fault | None:
        check_frame_shapes(frame)
        t = frame.timestamp_s
        el, pdc, q = frame.electrodes_counts, frame.pdc_counts, frame.joint_positions_rad
        p0, p1, p2 = pdc.tolist()
        # Fast path. One sort of a copy gives the smallest and the largest electrode count
        # (cheaper than min and max); it puts NaN last, and any comparison with NaN is false
        # (so are the chained comparisons of the three PDC values with a NaN or an inf).
        # (Python's builtin min/max must not be used here: they may skip a NaN.)
        el_sorted = el.flatten()  # a copy: the frame's own array is never reordered
        el_sorted.sort()
        if not (
            el_sorted[0] > 0.0
            and el_sorted[-1] < ADC_MAX_COUNTS
            and 0.0 < p0 < ADC_MAX_COUNTS
            and 0.0 < p1 < ADC_MAX_COUNTS
            and 0.0 < p2 < ADC_MAX_COUNTS
            and math.isfinite(t)
            and math.isfinite(_add(q))
        ):
            fault = self._overload(frame)
            if fault is not None:
                return fault
        elif self.overloaded:
            self.overloaded, self._overload_since = False, None
        e0, e1, e2 = _add(el, 1).tolist()
        sums = [e0 + p0, e1 + p1, e2 + p2]  # per finger, for the frozen-channel screen below
        if self._last_t is not None:
            dt = t - self._last_t
            if dt <= 0:
                return Fault(
                    FaultKind.TIME_NOT_INCREASING, f"timestamp {t} after {self._last_t}", t
                )
            if dt > self.max_gap_s:
                return Fault(
                    FaultKind.GAP,
                    f"{dt * 1e3:.1f} ms between frames (max {self.max_gap_s * 1e3:.1f} ms)",
                    t,
                )
            assert self._last_el is not None and self._last_pdc is not None
            fault = self._joint_fault(t, q, frame.joint_timestamp_s, dt, grasp)
            if fault is not None:
                return fault
            # Cheap screen: a frozen finger repeats its channel sum exactly; only then compare
            # every channel.
            last = self._last_sums
            if sums[0] == last[0] or sums[1] == last[1] or sums[2] == last[2]:
                same = ((el == self._last_el).all(axis=1) & (pdc == self._last_pdc)).tolist()
            else:
                same = _NONE_SAME
            if True in same:  # rare: only then the per-finger bookkeeping
                since = self._unchanged_since
                frozen = [
                    j for j in range(N_FINGERS) if same[j] and t - since[j] >= self.frozen_after_s
                ]
                if frozen:
                    names = [FINGERS[j] for j in frozen]
                    return Fault(
                        FaultKind.FROZEN,
                        f"BioTAC(s) {names} unchanged for {self.frozen_after_s * 1e3:.0f} ms",
                        t,
                    )
                self._unchanged_since = [since[j] if same[j] else t for j in range(N_FINGERS)]
                self.suspect = True
            else:
                self._unchanged_since = [t] * N_FINGERS
                self.suspect = self._joint_suspect
        else:
            fault = self._joint_fault(t, q, frame.joint_timestamp_s, None, grasp)
            if fault is not None:
                return fault
            self._unchanged_since = [t] * N_FINGERS
            self.suspect = self._joint_suspect
        self._last_sums = sums
        self._last_t = t
        self._last_el = el
        self._last_pdc = pdc
        self._last_q = self._q
        return None

    def _overload(self, frame: SensorFrame) -> Fault | None:
        """On a frame that failed the fast check: None if it is an overload within
        ``max_overload_s`` (:attr:`overloaded` set; the other checks still run), else its
        fault."""
        t = frame.timestamp_s
        el, pdc = frame.electrodes_counts, frame.pdc_counts
        if self.max_overload_s is None or not (
            math.isfinite(t)
            and math.isfinite(_add(frame.joint_positions_rad))
            and np.isfinite(el).all()
            and (el >= 0.0).all()  # the rail at 0, nothing below it
            and (el < ADC_MAX_COUNTS).all()
            and ((pdc > 0.0) & (pdc < ADC_MAX_COUNTS)).all()
            and int(electrodes_at_rail(el).max()) <= self.max_overload_electrodes
        ):
            self.overloaded, self._overload_since = False, None
            return self._classify_bad(frame)
        if self._overload_since is None:
            self._overload_since = t
        elif not t - self._overload_since <= self.max_overload_s:
            names = [FINGERS[j] for j in np.flatnonzero((el == 0.0).any(axis=1))]
            return Fault(
                FaultKind.SATURATED,
                f"BioTAC electrodes at 0 counts on {names} for more than "
                f"{self.max_overload_s * 1e3:.0f} ms",
                t,
            )
        self.overloaded = True
        return None

    def joints_plausible(
        self, frame: SensorFrame, joint_positions_rad: NDArray[np.float64] | None = None
    ) -> bool:
        """Whether ``frame``'s joint angles pass the checks that need no history: finite,
        within the grasp's bounds (range and calibrated grasp), and a joint state no older
        than ``max_joint_age_s``; the fault hold's test for using them (docs/faults.md).
        ``joint_positions_rad`` replaces the frame's angles (the hold's, with a faulted
        joint's set aside)."""
        q = frame.joint_positions_rad if joint_positions_rad is None else joint_positions_rad
        for x, (lo, hi) in zip(q.tolist(), self._grasp_bounds, strict=True):
            if not lo <= x <= hi:  # NaN: not within
                return False
        jt = frame.joint_timestamp_s
        return jt is None or abs(frame.timestamp_s - jt) <= self.max_joint_age_s

    @property
    def last_channels(self) -> NDArray[np.float64] | None:
        """``(3, 20)`` the last accepted frame's electrodes and PDC, or None (for
        :meth:`FingerScreen.start`)."""
        if self._last_el is None or self._last_pdc is None:
            return None
        return _channels(self._last_el, self._last_pdc)

    def _joint_fault(
        self, t: float, q: NDArray[np.float64], joint_t: float | None, dt: float | None, grasp: bool
    ) -> Fault | None:
        """The joint checks (class docstring); ``dt`` since the last frame, None on the first."""
        if joint_t is not None:
            age = t - joint_t
            if not -self.max_joint_age_s <= age <= self.max_joint_age_s:  # NaN: not within
                return Fault(
                    FaultKind.JOINTS_STALE,
                    f"joint state {age * 1e3:.0f} ms from the frame's time "
                    f"(max {self.max_joint_age_s * 1e3:.0f} ms)",
                    t,
                )
            self._joint_suspect = age > 0.5 * self.max_joint_age_s
            last_t = self._last_joint_t
            advanced = last_t is None or joint_t > last_t
            self._last_joint_t = joint_t
        else:
            advanced = True
        ql = self._q = q.tolist()
        last = self._last_q
        thr = math.inf
        if dt is not None and last is not None:
            thr = self.max_joint_speed_rad_per_s * dt + self.joint_jump_allowance_rad
        else:
            last = ql
        bounds = self._grasp_bounds if grasp else self._bounds
        for x, (lo, hi), x0 in zip(ql, bounds, last, strict=True):
            if not (lo <= x <= hi and -thr <= x - x0 <= thr):
                return self._classify_joints(t, q, dt, grasp)
        self.defer_release = not advanced
        if advanced:
            return self._step_fault(t, ql, grasp)
        return None

    def _step_fault(self, t: float, ql: list[float], grasp: bool) -> Fault | None:
        """The step check (class docstring) on a new joint sample ``ql``."""
        s0 = self._sample_q
        self._sample_q = ql
        if s0 is None:
            return None
        d_now = [x - x0 for x, x0 in zip(ql, s0, strict=True)]
        d, d_before = self._step_d, self._step_d_before
        self._step_d, self._step_d_before = d_now, d
        if not grasp or d is None:
            return None
        thr = self.max_joint_step_rad
        for a, b in zip(d_now, d, strict=True):  # the start of a step: judged next sample
            if abs(a) - abs(b) > thr:
                self.defer_release = True
                break
        if d_before is None:
            return None
        for k, (a, b, c) in enumerate(zip(d_before, d, d_now, strict=True)):
            if abs(b) - max(abs(a), abs(c)) > thr:
                return Fault(
                    FaultKind.JOINT_STEP,
                    f"{JOINT_NAMES[k]} stepped {b:+.3f} rad in one sample (the samples before "
                    f"and after changed {a:+.3f} and {c:+.3f} rad; max {thr} rad beyond them)",
                    t,
                    (JOINT_NAMES[k],),
                )
        return None

    def _classify_joints(
        self, t: float, q: NDArray[np.float64], dt: float | None, grasp: bool
    ) -> Fault:
        """Which joint check failed (the fast loop only knows that one did)."""
        out = (q < self._lo) | (q > self._hi)
        if out.any():
            return Fault(
                FaultKind.JOINT_RANGE,
                f"{_named(q, out)} beyond the joints' ranges by more than the margin",
                t,
                _names(out),
            )
        ref = self._grasp
        if grasp and ref is not None:
            far = np.abs(q - ref) > self.max_grasp_deviation_rad
            if far.any():
                return Fault(
                    FaultKind.GRASP_CHANGED,
                    f"{_named(q - ref, far)} from the calibrated grasp "
                    f"(max {self.max_grasp_deviation_rad} rad)",
                    t,
                    _names(far),
                )
        assert dt is not None and self._last_q is not None
        d = q - np.array(self._last_q)
        jump = np.abs(d) > self.max_joint_speed_rad_per_s * dt + self.joint_jump_allowance_rad
        return Fault(
            FaultKind.JOINT_JUMP,
            f"{_named(d, jump)} changed in {dt * 1e3:.0f} ms, faster than "
            f"{self.max_joint_speed_rad_per_s} rad/s",
            t,
            _names(jump),
        )

    @staticmethod
    def _classify_bad(frame: SensorFrame) -> Fault:
        t = frame.timestamp_s
        el, pdc, q = frame.electrodes_counts, frame.pdc_counts, frame.joint_positions_rad
        bad = [
            name
            for name, arr in (("timestamp", t), ("electrodes", el), ("pdc", pdc), ("joints", q))
            if not np.isfinite(arr).all()
        ]
        if bad:
            joints = _names(~np.isfinite(q))
            return Fault(FaultKind.NONFINITE, f"non-finite values in {', '.join(bad)}", t, joints)
        if not math.isfinite(float(np.abs(q).sum())):  # finite but huge: the sum overflowed
            return Fault(
                FaultKind.NONFINITE,
                "joint angles out of any range (overflow)",
                t,
                _names(np.abs(q) > 1e150),
            )
        rails = (el <= 0).any(axis=1) | (el >= ADC_MAX_COUNTS).any(axis=1)
        rails |= (pdc <= 0) | (pdc >= ADC_MAX_COUNTS)
        names = [FINGERS[j] for j in np.flatnonzero(rails)]
        return Fault(FaultKind.SATURATED, f"BioTAC channel at 0 or 4095 counts on {names}", t)


class FingerScreen:
    """Which fingers' BioTACs the fault hold still takes its force feedback from (Eq. 2 on
    the healthy fingers, docs/faults.md).

    A fault names a frame the release must not rest on; it need not mean that every sensor
    is wrong. A finger is dropped for good (until :meth:`start` again) on its first frame with
    a non-finite channel, a channel at the ADC rails, or all 20 channels bit-identical to its
    previous frame's (a live BioTAC always shows a count or two of noise; a frozen driver
    repeats its frame). This is stricter than :class:`FrameValidator`, which waits
    ``frozen_after_s`` before it calls a finger frozen: a false alarm here only costs that
    finger's feedback, never a release.
    """

    def __init__(self) -> None:
        self.trusted = [True] * N_FINGERS
        self._last: NDArray[np.float64] | None = None

    def start(self, last_channels: NDArray[np.float64] | None) -> None:
        """A fault latched: every finger trusted, compared next with ``last_channels``
        (``(3, 20)``: electrodes then PDC, of the last frame the validator accepted; None if
        none)."""
        self.trusted = [True] * N_FINGERS
        self._last = last_channels

    def update(self, frame: SensorFrame) -> list[bool]:
        """Screen one frame (shapes already checked); returns :attr:`trusted`."""
        ch = _channels(frame.electrodes_counts, frame.pdc_counts)
        good = (np.isfinite(ch) & (ch > 0.0) & (ch < ADC_MAX_COUNTS)).all(axis=1)
        if self._last is not None:
            good &= ~(ch == self._last).all(axis=1)
        self.trusted = [t and bool(g) for t, g in zip(self.trusted, good, strict=True)]
        self._last = ch
        return self.trusted


def _channels(electrodes: NDArray[np.float64], pdc: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(3, 20)`` a frame's channels per finger, electrodes then PDC: what
    :class:`FingerScreen` compares frame to frame."""
    return np.concatenate([electrodes, pdc[:, None]], axis=1)


def _names(which: NDArray[np.bool_]) -> tuple[str, ...]:
    """The names of the flagged joints."""
    return tuple(JOINT_NAMES[k] for k in np.flatnonzero(which))


def _named(values: NDArray[np.float64], which: NDArray[np.bool_]) -> str:
    """``FFJ3 1.253 rad, ...`` for the flagged joints."""
    return ", ".join(f"{JOINT_NAMES[k]} {values[k]:+.3f} rad" for k in np.flatnonzero(which))
