"""What a real hand delivers, one frame at a time.

A :class:`SensorFrame` is the only input of the core: a timestamp, the raw BioTAC channels of the
three grasping fingers, and the hand's joint angles. Nothing in it is simulator ground truth.

Finger order everywhere in the core is the paper's, ``j = 1, 2, 3``: thumb, first finger, middle
finger (index 0, 1, 2 here).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

FINGERS: tuple[str, ...] = ("TH", "FF", "MF")
"""The grasping fingers, in the paper's order j = 1 (thumb), 2 (first), 3 (middle)."""

N_FINGERS = len(FINGERS)
N_ELECTRODES = 19
ADC_MAX_COUNTS = 4095
"""BioTAC channels are 12-bit: 0..4095 counts."""

JOINT_NAMES: tuple[str, ...] = (
    "WRJ2", "WRJ1",
    "FFJ4", "FFJ3", "FFJ2", "FFJ1",
    "MFJ4", "MFJ3", "MFJ2", "MFJ1",
    "THJ5", "THJ4", "THJ3", "THJ2", "THJ1",
)  # fmt: skip
"""Joint order of :attr:`SensorFrame.joint_positions_rad` (Shadow hand names, without ``rh_``)."""

N_JOINTS = len(JOINT_NAMES)


class FrameError(ValueError):
    """A frame that cannot be a real sensor frame (wrong shape or type)."""


@dataclass(frozen=True, slots=True)
class SensorFrame:
    """One synchronised reading of the hand.

    Attributes:
        timestamp_s: acquisition time in seconds (any monotonic clock).
        pdc_counts: ``(3,)`` static pressure per finger (TH, FF, MF), raw 12-bit counts.
        electrodes_counts: ``(3, 19)`` electrode impedances E1..E19 per finger, raw counts.
        joint_positions_rad: ``(15,)`` joint angles in the order of :data:`JOINT_NAMES`.
        joint_timestamp_s: when the joint angles were measured, on the clock of
            ``timestamp_s`` (a driver pairs each tactile reading with the latest joint state,
            which may be old: a stalled joint driver). None when the source does not say (a
            recording); then the core cannot judge their age.
    """

    timestamp_s: float
    pdc_counts: NDArray[np.float64]
    electrodes_counts: NDArray[np.float64]
    joint_positions_rad: NDArray[np.float64]
    joint_timestamp_s: float | None = None

    @classmethod
    def from_arrays(
        cls,
        timestamp_s: float,
        pdc_counts: ArrayLike,
        electrodes_counts: ArrayLike,
        joint_positions_rad: ArrayLike,
        joint_timestamp_s: float | None = None,
    ) -> SensorFrame:
        """Build a frame, checking shapes (raises :class:`FrameError`). Values are not judged
        here: NaN or saturated channels are the controller's fault checks' business."""
        pdc = np.asarray(pdc_counts, dtype=np.float64)
        el = np.asarray(electrodes_counts, dtype=np.float64)
        q = np.asarray(joint_positions_rad, dtype=np.float64)
        if pdc.shape != (N_FINGERS,):
            raise FrameError(f"pdc_counts must have shape (3,), got {pdc.shape}")
        if el.shape != (N_FINGERS, N_ELECTRODES):
            raise FrameError(f"electrodes_counts must have shape (3, 19), got {el.shape}")
        if q.shape != (N_JOINTS,):
            raise FrameError(f"joint_positions_rad must have shape ({N_JOINTS},), got {q.shape}")
        try:
            t = float(timestamp_s)
        except (TypeError, ValueError) as exc:
            raise FrameError(f"timestamp_s must be a number, got {timestamp_s!r}") from exc
        try:
            tj = None if joint_timestamp_s is None else float(joint_timestamp_s)
        except (TypeError, ValueError) as exc:
            msg = f"joint_timestamp_s must be a number, got {joint_timestamp_s!r}"
            raise FrameError(msg) from exc
        return cls(t, pdc, el, q, tj)


def check_frame_shapes(frame: SensorFrame) -> None:
    """Raise :class:`FrameError` if a frame built without :meth:`SensorFrame.from_arrays` has
    the wrong shapes."""
    if not isinstance(frame, SensorFrame):
        raise FrameError(f"expected a SensorFrame, got {type(frame).__name__}")
    for name, arr, shape in (
        ("pdc_counts", frame.pdc_counts, (N_FINGERS,)),
        ("electrodes_counts", frame.electrodes_counts, (N_FINGERS, N_ELECTRODES)),
        ("joint_positions_rad", frame.joint_positions_rad, (N_JOINTS,)),
    ):
        if not isinstance(arr, np.ndarray) or arr.shape != shape:
            got = getattr(arr, "shape", type(arr).__name__)
            raise FrameError(f"{name} must be an array of shape {shape}, got {got}")
