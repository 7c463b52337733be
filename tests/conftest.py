"""Test helpers: frames with known contact forces.

``frames_for_forces`` inverts the estimator's geometry roughly (electrodes under the force
direction drop, PDC carries the magnitude) so that core tests can drive the controller with
chosen fingertip forces. It is a test fixture, not a sensor model: the simulator's BioTAC
emulator is the sensor model.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest
from numpy.typing import NDArray

from letgo import biotac
from letgo.frames import SensorFrame
from letgo.kinematics import PINCH_POSE_RAD, joint_vector

REST_E = np.tile(np.linspace(2600.0, 3300.0, 19), (3, 1))
REST_PDC = np.array([1200.0, 1700.0, 2400.0])
Q_PINCH = joint_vector(PINCH_POSE_RAD)

# Resting grasp forces (fingertip frames): mostly out of the pad (-z), a little along x.
GRASP_FORCE_E = np.array([[0.3, 0.0, -1.5], [0.2, 0.1, -1.2], [0.2, -0.1, -1.2]])


def counts_for_force(force_E_N: NDArray[np.float64], finger: int) -> tuple[NDArray, float]:
    """Electrode and PDC counts whose estimate points along ``force_E_N`` (roughly) with
    magnitude ``|force_E_N|`` (exactly, before noise)."""
    mag = float(np.linalg.norm(force_E_N))
    el = REST_E[finger].copy()
    if mag < 1e-9:
        return el, float(REST_PDC[finger])
    u = force_E_N / mag
    align = biotac.ELECTRODE_NORMALS @ u
    drop = 400.0 * np.clip((align - 0.5) / 0.5, 0.0, 1.0) ** 2
    el = el - drop
    lam = biotac.contact_weights(el, REST_E[finger])
    area = biotac.contact_area_m2(lam)
    pdc = REST_PDC[finger] + mag / (area * biotac.PASCAL_PER_PDC_COUNT)
    return el, pdc


def make_frame(
    t_s: float,
    force_E_N: NDArray[np.float64],
    q: NDArray[np.float64] = Q_PINCH,
    rng: np.random.Generator | None = None,
    noise_counts: float = 2.0,
) -> SensorFrame:
    el = np.empty((3, 19))
    pdc = np.empty(3)
    for j in range(3):
        el[j], pdc[j] = counts_for_force(force_E_N[j], j)
    if rng is not None:
        el = el + rng.normal(0, noise_counts, el.shape)
        pdc = pdc + rng.normal(0, noise_counts, 3)
    return SensorFrame.from_arrays(t_s, pdc, el, q)


@pytest.fixture
def frame_maker() -> Callable[..., SensorFrame]:
    return make_frame


def rest_frames(
    t0: float, duration_s: float, rng: np.random.Generator, dt: float = 0.01
) -> list[SensorFrame]:
    n = round(duration_s / dt)
    return [make_frame(t0 + i * dt, np.zeros((3, 3)), rng=rng) for i in range(n)]


def grasp_frames(
    t0: float, duration_s: float, rng: np.random.Generator, dt: float = 0.01
) -> list[SensorFrame]:
    n = round(duration_s / dt)
    return [make_frame(t0 + i * dt, GRASP_FORCE_E, rng=rng) for i in range(n)]
