"""Stored three-finger grasps (keyframes), found offline by ``tools/make_grasps.py``.

``data/grasps.json`` holds values only: per object the hand's joint angles, the object's world
pose, the finger torques of the hold controller at rest, the wrist servo set-points, the object
parameters and hold gains they were found with, and the stability figures of the offline check.
At run time nothing is searched: :func:`letgo.sim.scene.build_scene` turns a grasp into the
model's keyframe.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any, Final

import numpy as np
from numpy.typing import NDArray

from letgo.core.frames import JOINT_NAMES
from letgo.sim.hold import HoldParams

GRASPS_PATH: Final = Path(__file__).parent / "data" / "grasps.json"
FORMAT: Final = "letgo-grasps/1"


@dataclass(frozen=True, slots=True)
class Grasp:
    """One stored grasp.

    Attributes:
        object_name: key of :data:`letgo.sim.objects.OBJECTS`.
        joint_positions_rad: ``(15,)`` hand joints, :data:`letgo.core.frames.JOINT_NAMES` order.
        joint_torques_Nm: ``(15,)`` hold-controller torques at rest (wrist entries 0).
        wrist_setpoint_rad: ``(2,)`` WRJ2, WRJ1 servo set-points.
        object_pos_m: ``(3,)`` object origin in the world.
        object_quat_wxyz: ``(4,)`` object orientation in the world.
        object_mass_kg, object_friction: the object parameters the grasp was checked with.
        hold: hold-controller gains it was checked with.
        check: figures of the offline stability check (for the record).
    """

    object_name: str
    joint_positions_rad: NDArray[np.float64]
    joint_torques_Nm: NDArray[np.float64]
    wrist_setpoint_rad: NDArray[np.float64]
    object_pos_m: NDArray[np.float64]
    object_quat_wxyz: NDArray[np.float64]
    object_mass_kg: float
    object_friction: float
    hold: HoldParams = field(default_factory=HoldParams)
    check: dict[str, Any] = field(default_factory=dict)

    @property
    def qpos(self) -> NDArray[np.float64]:
        """``(22,)`` model ``qpos``: the hand's 15 joints, then the object's free joint."""
        return np.concatenate([self.joint_positions_rad, self.object_pos_m, self.object_quat_wxyz])

    def to_json(self) -> dict[str, Any]:
        def r(x: NDArray[np.float64], n: int = 6) -> list[float]:
            return [round(float(v), n) for v in x]

        return {
            "joint_positions_rad": dict(zip(JOINT_NAMES, r(self.joint_positions_rad), strict=True)),
            "joint_torques_Nm": dict(zip(JOINT_NAMES, r(self.joint_torques_Nm), strict=True)),
            "wrist_setpoint_rad": dict(
                zip(JOINT_NAMES[:2], r(self.wrist_setpoint_rad), strict=True)
            ),
            "object_pos_m": r(self.object_pos_m, 7),
            "object_quat_wxyz": r(self.object_quat_wxyz, 7),
            "object_mass_kg": self.object_mass_kg,
            "object_friction": self.object_friction,
            "hold": self.hold.to_dict(),
            "check": self.check,
        }

    @classmethod
    def from_json(cls, name: str, d: dict[str, Any]) -> Grasp:
        q = d["joint_positions_rad"]
        tau = d["joint_torques_Nm"]
        wrist = d["wrist_setpoint_rad"]
        return cls(
            object_name=name,
            joint_positions_rad=np.array([q[n] for n in JOINT_NAMES], dtype=np.float64),
            joint_torques_Nm=np.array([tau[n] for n in JOINT_NAMES], dtype=np.float64),
            wrist_setpoint_rad=np.array([wrist[n] for n in JOINT_NAMES[:2]], dtype=np.float64),
            object_pos_m=np.array(d["object_pos_m"], dtype=np.float64),
            object_quat_wxyz=np.array(d["object_quat_wxyz"], dtype=np.float64),
            object_mass_kg=float(d["object_mass_kg"]),
            object_friction=float(d["object_friction"]),
            hold=HoldParams.from_dict(d["hold"]),
            check=dict(d.get("check", {})),
        )


def load_grasps(path: Path = GRASPS_PATH) -> dict[str, Grasp]:
    """All stored grasps, by object name."""
    raw = json.loads(path.read_text())
    if raw.get("format") != FORMAT:
        raise ValueError(f"{path}: not a {FORMAT} file")
    return {name: Grasp.from_json(name, d) for name, d in raw["grasps"].items()}


@cache
def _cached(path: Path) -> dict[str, Grasp]:
    return load_grasps(path)


def get_grasp(object_name: str, path: Path = GRASPS_PATH) -> Grasp:
    """The stored grasp of one object (file read once)."""
    grasps = _cached(path)
    if object_name not in grasps:
        raise KeyError(f"no stored grasp for {object_name!r}; stored: {sorted(grasps)}")
    return grasps[object_name]


def save_grasps(grasps: dict[str, Grasp], meta: dict[str, Any], path: Path = GRASPS_PATH) -> None:
    """Write ``grasps`` (offline tool only)."""
    payload = {
        "format": FORMAT,
        **meta,
        "grasps": {name: g.to_json() for name, g in sorted(grasps.items())},
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    text = json.dumps(payload, indent=1)
    # Lists of numbers on one line each: small and readable.
    text = re.sub(
        r"\[\s+([-0-9.,e\s]+?)\s+\]", lambda m: "[" + " ".join(m.group(1).split()) + "]", text
    )
    path.write_text(text + "\n")
