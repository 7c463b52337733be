"""A synthetic tactile stream with known fingertip forces, for benchmarks and unit tests.

:func:`counts_for_force` inverts the estimator's geometry roughly (electrodes whose normals
face the force drop, PDC carries the magnitude), so that a chosen fingertip force comes out of
:func:`letgo.core.biotac.estimate_force` with the right magnitude and about the right direction.
It is **not a sensor model** — the simulator's BioTAC emulator (``letgo.sim``) is — and it
never feeds an evaluation: it exists so that the core can be driven and timed without a
simulator. Its electrodes say only where a force points, its PDC how strong it is, as Eq. 5
reads them; a learnt force model reads electrodes alone and finds no magnitude there, so the
core runs on this stream with Eq. 5's forces (:func:`synthetic_config`), every other choice
letgo's default. ``letgo bench`` times the default's learnt forces on it all the same: the
time of a step does not depend on what the counts mean.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from letgo.core import biotac
from letgo.core.classifier import DEFAULT_CLASSES, GaussianDirectionClassifier
from letgo.core.frames import SensorFrame

if TYPE_CHECKING:
    from letgo.core.controller import ControllerConfig

REST_E = np.tile(np.linspace(2600.0, 3300.0, 19), (3, 1))
"""No-contact electrode levels of the synthetic sensors (counts)."""
REST_PDC = np.array([1200.0, 1700.0, 2400.0])
"""No-contact PDC levels of the synthetic sensors (counts)."""
Q_PINCH = np.array(
    [0.0, -0.5242, 0.2658, 0.7023, 0.5099, 0.405, 0.1926, 0.8617, 0.5483, 0.1972,
     0.7098, 1.1095, 0.0205, -0.0582, -0.1367]
)  # fmt: skip
"""The joints of the synthetic grasp (rad, :data:`letgo.core.frames.JOINT_NAMES` order): the
simulator's stored cube pinch (``letgo.sim.grasps``, rounded), whose thumb opposes the fingers
(:attr:`letgo.core.calibration.Calibration.contact_opposition_deg` about 21 degrees here);
:data:`letgo.core.kinematics.PINCH_POSE_RAD`, a starting point for the model's pinch, reads 72
and would never be handed over (``ControllerConfig.max_contact_opposition_deg``)."""
GRASP_FORCE_E = np.array([[0.3, 0.0, -1.5], [0.2, 0.1, -1.2], [0.2, -0.1, -1.2]])
"""Resting grasp forces per finger, fingertip frames (N): out of the pad, a little along x."""
PUSH_E = {
    "back": np.array([0.8, 0.0, 0.0]),
    "front": np.array([-0.8, 0.0, 0.0]),
    "up": np.array([0.0, 0.8, 0.0]),
    "down": np.array([0.0, -0.8, 0.0]),
}
"""Synthetic per-class change of every fingertip force at the end of a perturbation (N)."""
DT_S = 0.01


def counts_for_force(force_E_N: NDArray[np.float64], finger: int) -> tuple[NDArray, float]:
    """Electrode and PDC counts whose estimate has magnitude ``|force_E_N|`` and points
    roughly along it."""
    mag = float(np.linalg.norm(force_E_N))
    el = REST_E[finger].copy()
    if mag < 1e-9:
        return el, float(REST_PDC[finger])
    align = biotac.ELECTRODE_NORMALS @ (force_E_N / mag)
    el = el - 400.0 * np.clip((align - 0.5) / 0.5, 0.0, 1.0) ** 2
    area = biotac.contact_area_m2(biotac.contact_weights(el, REST_E[finger]))
    return el, float(REST_PDC[finger] + mag / (area * biotac.PASCAL_PER_PDC_COUNT))


def make_frame(
    t_s: float,
    force_E_N: NDArray[np.float64],
    q: NDArray[np.float64] = Q_PINCH,
    rng: np.random.Generator | None = None,
    noise_counts: float = 2.0,
) -> SensorFrame:
    """One frame with fingertip forces ``force_E_N (3, 3)``, plus Gaussian count noise."""
    el = np.empty((3, 19))
    pdc = np.empty(3)
    for j in range(3):
        el[j], pdc[j] = counts_for_force(force_E_N[j], j)
    if rng is not None:
        el = el + rng.normal(0, noise_counts, el.shape)
        pdc = pdc + rng.normal(0, noise_counts, 3)
    return SensorFrame.from_arrays(t_s, pdc, el, q)


def rest_frames(t0: float, duration_s: float, rng: np.random.Generator) -> list[SensorFrame]:
    """The open hand: no contact."""
    n = round(duration_s / DT_S)
    return [make_frame(t0 + i * DT_S, np.zeros((3, 3)), rng=rng) for i in range(n)]


def grasp_frames(t0: float, duration_s: float, rng: np.random.Generator) -> list[SensorFrame]:
    """A steady grasp."""
    n = round(duration_s / DT_S)
    return [make_frame(t0 + i * DT_S, GRASP_FORCE_E, rng=rng) for i in range(n)]


def perturbation_frames(
    t0: float, kind: str, rng: np.random.Generator, rise_s: float = 0.4, hold_s: float = 0.4
) -> list[SensorFrame]:
    """A perturbation of class ``kind``: a ramp of :data:`PUSH_E` then a hold, or small random
    forces for ``joint_grasp``."""
    frames = []
    for k in range(round((rise_s + hold_s) / DT_S)):
        s = min(1.0, k * DT_S / rise_s)
        delta = rng.normal(0, 0.03, 3) if kind == "joint_grasp" else PUSH_E[kind] * s
        frames.append(make_frame(t0 + k * DT_S, GRASP_FORCE_E + delta, rng=rng))
    return frames


def synthetic_config(**changes: Any) -> ControllerConfig:
    """letgo's default configuration with the estimator this stream is built for, Eq. 5
    (module docstring), and ``changes``."""
    from letgo.core.controller import ControllerConfig  # above the core

    return ControllerConfig(**{"force_estimator": "eq5", **changes})


def train_synthetic_model(
    seed: int = 0, trials_per_class: int = 6, config: ControllerConfig | None = None
) -> tuple[GaussianDirectionClassifier, list[SensorFrame], list[SensorFrame]]:
    """Fit a direction model on synthetic perturbations the way the paper trained (the
    classified frames of each push, joint grasp at a fixed rate), for the feature set and
    fitting choices of ``config`` (default: :func:`synthetic_config`). Returns the model and
    the tare and calibration frames used."""
    from letgo.core.controller import HandoverController  # above the core
    from letgo.core.features import FEATURE_SETS

    cfg = config or synthetic_config()
    rng = np.random.default_rng(seed)
    tare, calib = rest_frames(0.0, 1.0, rng), grasp_frames(1.0, 5.0, rng)
    ctl = HandoverController(config=cfg)
    ctl.tare(tare)
    ctl.calibrate(calib)
    X, y = [], []
    for trial in range(trials_per_class):
        for kind in DEFAULT_CLASSES:
            ctl.reset()
            t0 = 6.0 + DT_S
            frames = perturbation_frames(t0, kind, rng, rise_s=0.3 + 0.05 * trial)
            for r in map(ctl.step, frames):
                if kind == "joint_grasp" or r.classified:
                    X.append(r.features)
                    y.append(kind)
    model = GaussianDirectionClassifier(
        DEFAULT_CLASSES,
        cfg.covariance_regularization,
        feature_names=FEATURE_SETS[cfg.feature_set],
        pooling=cfg.covariance_pooling,
    )
    return model.fit(np.array(X), y), tare, calib
