"""Actuator limits and servo gains of the simulated hand: the one table to change them.

The real Shadow hand drives each finger joint through a tendon pair; pulling harder than about
1 Nm per finger joint risks the tendons (``docs/shadow_hand.md``). The thumb's two proximal
joints are stronger (THJ5 about 3 Nm, THJ4 about 2 Nm, as in the public E3M5 MuJoCo model).
The simulator clips every commanded torque to these limits, whatever the controller asks for.

FFJ1/FFJ2 (and MFJ1/MFJ2) share one actuator (J0) on the real hand; here every joint has its
own motor with the per-joint limit, which lets a controller use the full Jacobian ``J^T f``.

Position servos (the comparison mode and the wrist) apply ``tau = kp (q_ref - q) - kv q_dot``,
clipped to the same limits.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType
from typing import Final


@dataclass(frozen=True, slots=True)
class JointActuation:
    """Limits and gains of one joint's actuator.

    Attributes:
        effort_limit_Nm: symmetric torque limit, ``|tau| <= effort_limit_Nm``.
        servo_kp_Nm_per_rad: stiffness of the position servo.
        servo_kv_Nms_per_rad: damping of the position servo.
    """

    effort_limit_Nm: float
    servo_kp_Nm_per_rad: float
    servo_kv_Nms_per_rad: float


_FINGER = JointActuation(1.0, 5.0, 0.02)
_WRIST_Y = JointActuation(10.0, 300.0, 3.0)
_WRIST_X = JointActuation(10.0, 300.0, 3.0)

ACTUATION: Final[MappingProxyType[str, JointActuation]] = MappingProxyType(
    {
        # The paper keeps the arm and wrist fixed: stiff servos, never switched to effort.
        "WRJ2": _WRIST_Y,
        "WRJ1": _WRIST_X,
        "FFJ4": _FINGER,
        "FFJ3": _FINGER,
        "FFJ2": _FINGER,
        "FFJ1": _FINGER,
        "MFJ4": _FINGER,
        "MFJ3": _FINGER,
        "MFJ2": _FINGER,
        "MFJ1": _FINGER,
        "THJ5": JointActuation(3.0, 10.0, 0.05),
        "THJ4": JointActuation(2.0, 10.0, 0.05),
        "THJ3": _FINGER,
        "THJ2": _FINGER,
        "THJ1": _FINGER,
    }
)
"""Per joint (names of :data:`letgo.core.frames.JOINT_NAMES`): torque limit and servo gains."""

WRIST_JOINTS: Final[tuple[str, ...]] = ("WRJ2", "WRJ1")
"""Joints always held by position servos."""
