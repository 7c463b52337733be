"""Input checks: which frames the core refuses to act on.

A bad frame puts the controller in a fault state, in which it holds the object (feed-forward
efforts from the last trusted configuration) and never releases. Shapes are checked first and
raise (:class:`letgo.frames.FrameError`): a wrongly shaped frame is a programming error, not a
sensor condition.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from letgo.frames import ADC_MAX_COUNTS, FINGERS, N_FINGERS, SensorFrame, check_frame_shapes

_NONE_SAME = (False,) * N_FINGERS

_add = np.add.reduce
"""``x.sum(axis)`` without its Python wrapper (the per-frame checks)."""


class FaultKind(enum.Enum):
    NONFINITE = "non-finite value"
    SATURATED = "saturated channel"
    FROZEN = "frozen sensor"
    TIME_NOT_INCREASING = "timestamp did not increase"
    GAP = "gap in time"
    SENSOR_LOST = "sensor stream lost"  # raised by a driver (the ROS node), not by the validator


@dataclass(frozen=True, slots=True)
class Fault:
    kind: FaultKind
    message: str
    timestamp_s: float


class FrameValidator:
    """Stateful per-frame checks.

    * NaN or inf anywhere (timestamp, channels, joints);
    * a BioTAC channel at the ADC rails (0 or 4095 counts): saturated or disconnected;
    * a finger whose 20 channels are bit-identical for ``frozen_after_s`` (a live BioTAC always
      shows a count or two of noise; a frozen driver repeats the last frame);
    * a timestamp that does not increase;
    * a gap of more than ``max_gap_s`` between frames.

    Args:
        max_gap_s: largest accepted time between consecutive frames.
        frozen_after_s: how long identical channels are tolerated.
    """

    def __init__(self, max_gap_s: float = 0.05, frozen_after_s: float = 0.2) -> None:
        self.max_gap_s = max_gap_s
        self.frozen_after_s = frozen_after_s
        self.reset()

    def reset(self) -> None:
        self._last_t: float | None = None
        self._last_el: np.ndarray | None = None
        self._last_pdc: np.ndarray | None = None
        # Per finger, as Python floats (three of them: cheaper than numpy at this size): the
        # channel sum of the last frame and the time since which its channels are unchanged.
        self._last_sums = [math.nan] * N_FINGERS
        self._unchanged_since = [0.0] * N_FINGERS

    def check(self, frame: SensorFrame) -> Fault | None:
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
            return self._classify_bad(frame)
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
            else:
                self._unchanged_since = [t] * N_FINGERS
        else:
            self._unchanged_since = [t] * N_FINGERS
        self._last_sums = sums
        self._last_t = t
        self._last_el = el
        self._last_pdc = pdc
        return None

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
            return Fault(FaultKind.NONFINITE, f"non-finite values in {', '.join(bad)}", t)
        if not math.isfinite(float(np.abs(q).sum())):  # finite but huge: the sum overflowed
            return Fault(FaultKind.NONFINITE, "joint angles out of any range (overflow)", t)
        rails = (el <= 0).any(axis=1) | (el >= ADC_MAX_COUNTS).any(axis=1)
        rails |= (pdc <= 0) | (pdc >= ADC_MAX_COUNTS)
        names = [FINGERS[j] for j in np.flatnonzero(rails)]
        return Fault(FaultKind.SATURATED, f"BioTAC channel at 0 or 4095 counts on {names}", t)
