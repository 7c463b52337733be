"""Between the Shadow hand's ROS 1 messages and the core's arrays (no ROS import here).

* ``sr_robot_msgs/BiotacAll`` -> PDC ``(3,)`` and electrodes ``(3, 19)`` of the paper's fingers
  TH, FF, MF (slots 4, 0, 1 of FF, MF, RF, LF, TH).
* ``sensor_msgs/JointState`` (names ``rh_FFJ1`` ...) -> joint angles in the order of
  :data:`letgo.core.frames.JOINT_NAMES`.
* The core's 15 joint efforts -> one command per Shadow effort controller
  (``/sh_rh_<joint>_effort_controller/command``). The hand drives FFJ1 and FFJ2 (MFJ1, MFJ2) by
  one tendon, the controller ``ffj0`` (``mfj0``): an ideal coupled tendon puts the same torque
  on both joints, so the command is the least-squares fit ``(tau_1 + tau_2) / 2``. The wrist is
  not commanded: it holds the hand in place under its position controllers.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Final

import numpy as np
from numpy.typing import NDArray

from letgo.core.frames import JOINT_NAMES, N_ELECTRODES, N_JOINTS
from letgo.io.messages import BIOTAC_ALL_SLOTS, SLOT_OF_FINGER

EFFORT_CONTROLLERS: Final[dict[str, tuple[str, ...]]] = {
    "ffj0": ("FFJ1", "FFJ2"),
    "ffj3": ("FFJ3",),
    "ffj4": ("FFJ4",),
    "mfj0": ("MFJ1", "MFJ2"),
    "mfj3": ("MFJ3",),
    "mfj4": ("MFJ4",),
    "thj1": ("THJ1",),
    "thj2": ("THJ2",),
    "thj3": ("THJ3",),
    "thj4": ("THJ4",),
    "thj5": ("THJ5",),
}
"""The Shadow driver's effort controllers the handover uses, and the joints each one drives."""

DEFAULT_EFFORT_TOPIC: Final = "/sh_rh_{joint}_effort_controller/command"


class BridgeError(ValueError):
    """A message that does not fit the layout the node expects (the text says how)."""


def biotac_arrays(msg: Any) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """PDC ``(3,)`` and electrodes ``(3, 19)`` (TH, FF, MF) of a ``BiotacAll`` message."""
    tactiles = msg.tactiles
    if len(tactiles) != len(BIOTAC_ALL_SLOTS):
        raise BridgeError(f"BiotacAll has {len(tactiles)} tactiles, expected 5")
    pdc = np.empty(3)
    el = np.empty((3, N_ELECTRODES))
    for j, slot in enumerate(SLOT_OF_FINGER):
        t = tactiles[slot]
        if len(t.electrodes) != N_ELECTRODES:
            finger = BIOTAC_ALL_SLOTS[slot]
            raise BridgeError(
                f"BiotacAll slot {slot} ({finger}) has {len(t.electrodes)} electrodes, expected 19"
            )
        pdc[j] = t.pdc
        el[j] = t.electrodes
    return pdc, el


@dataclass
class JointStateMap:
    """Picks the core's 15 joints out of ``sensor_msgs/JointState`` messages by name.

    The index is cached per name list (drivers publish the same list every time).
    """

    prefix: str = "rh_"

    def __post_init__(self) -> None:
        self._names: tuple[str, ...] | None = None
        self._index: NDArray[np.intp] | None = None

    def _lookup(self, names: Sequence[str]) -> NDArray[np.intp]:
        key = tuple(names)
        if key != self._names:
            where = {n: i for i, n in enumerate(key)}
            missing = [self.prefix + j for j in JOINT_NAMES if self.prefix + j not in where]
            if missing:
                raise BridgeError(f"JointState lacks joints {missing}")
            self._index = np.array([where[self.prefix + j] for j in JOINT_NAMES], dtype=np.intp)
            self._names = key
        assert self._index is not None
        return self._index

    def positions_rad(self, names: Sequence[str], position: Sequence[float]) -> NDArray[np.float64]:
        """Joint angles ``(15,)`` in :data:`letgo.core.frames.JOINT_NAMES` order."""
        idx = self._lookup(names)
        if len(position) != len(names):
            raise BridgeError(f"JointState has {len(names)} names but {len(position)} positions")
        return np.asarray(position, dtype=np.float64)[idx]

    def efforts_Nm(
        self, names: Sequence[str], effort: Sequence[float], units_per_Nm: float = 1.0
    ) -> NDArray[np.float64] | None:
        """Measured joint efforts ``(15,)`` in newton metres, or None if the message has none."""
        if len(effort) == 0:
            return None
        idx = self._lookup(names)
        if len(effort) != len(names):
            raise BridgeError(f"JointState has {len(names)} names but {len(effort)} efforts")
        return np.asarray(effort, dtype=np.float64)[idx] / units_per_Nm


_INDEX: Final[dict[str, int]] = {name: i for i, name in enumerate(JOINT_NAMES)}


def effort_commands(
    efforts_Nm: NDArray[np.float64],
    units_per_Nm: float = 1.0,
    controllers: Mapping[str, tuple[str, ...]] = EFFORT_CONTROLLERS,
) -> dict[str, float]:
    """One command per effort controller (driver units: newton metres times ``units_per_Nm``).

    Raises:
        BridgeError: ``efforts_Nm`` is not a finite ``(15,)`` vector (never command NaN).
    """
    tau = np.asarray(efforts_Nm, dtype=np.float64)
    if tau.shape != (N_JOINTS,) or not np.isfinite(tau).all():
        raise BridgeError(f"efforts must be a finite ({N_JOINTS},) vector, got {tau!r}")
    return {
        name: units_per_Nm * float(np.mean([tau[_INDEX[j]] for j in joints]))
        for name, joints in controllers.items()
    }
