"""The approach: the robot carries the object to the person before the handover
(``Trial.approach``, :class:`letgo.sim.scenario.Approach`).

The simulated forearm stays where it is; its motion enters as the apparent gravity in the
forearm's frame, ``g' = R(t)^T (g - a(t))``, on the hand and the object alike, so the hand's
low level (its gravity compensation) knows the robot's own motion, as a real robot does. The
path is a minimum-jerk profile (peak acceleration ``5.77 |d| / T^2``); the angular terms of a
turn (centrifugal, Euler) are left out: at the protocol's turn rates they are below 2 % of g.
After the stop the weight points where the turn left it.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from letgo.sim.scenario import Approach

PEAK_ACCELERATION_FACTOR = 10.0 / math.sqrt(3.0)
"""Minimum jerk: the peak of ``s''`` (``5.77``), the peak acceleration in ``|d| / T^2``."""


def _rotation(rotvec: NDArray[np.float64]) -> NDArray[np.float64]:
    angle = float(np.linalg.norm(rotvec))
    if angle < 1e-12:
        return np.eye(3)
    k = rotvec / angle
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(angle) * K + (1.0 - math.cos(angle)) * (K @ K)


class ApproachPath:
    """The forearm's path of one trial: the apparent gravity at any time."""

    def __init__(self, approach: Approach, gravity_mps2: NDArray[np.float64]) -> None:
        self.duration_s = approach.duration
        self.d_m = np.asarray(approach.displacement, dtype=np.float64)
        self.turn_rad = np.radians(np.asarray(approach.turn_deg, dtype=np.float64))
        self.g = np.array(gravity_mps2, dtype=np.float64)  # a copy: the model's is rewritten

    def acceleration_mps2(self, t_s: float) -> NDArray[np.float64]:
        """The forearm's acceleration (starting frame) at ``t_s`` from the end of calibration."""
        tau = t_s / self.duration_s
        if not 0.0 < tau < 1.0:
            return np.zeros(3)
        return self.d_m * (60.0 * tau - 180.0 * tau**2 + 120.0 * tau**3) / self.duration_s**2

    def gravity(self, t_s: float) -> NDArray[np.float64]:
        """The apparent gravity in the forearm's frame at ``t_s``."""
        tau = min(max(t_s / self.duration_s, 0.0), 1.0)
        s = 10.0 * tau**3 - 15.0 * tau**4 + 6.0 * tau**5
        return _rotation(s * self.turn_rad).T @ (self.g - self.acceleration_mps2(t_s))
