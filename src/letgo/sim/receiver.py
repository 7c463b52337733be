r"""The scripted receiver: a human hand coupled to the object by a spring-damper.

The receiver never applies a force from nowhere. While a ``pull`` (or ``hold``) acts it grips
the object at the pose the object had at the perturbation's onset (the anchor) and moves a
target away from it; the object feels

.. math::  F = k\,(x^* (t) - x) - c\,\dot x,
           \qquad x^*(t) = x_0 + \frac{M}{k}\, s(t)\, \hat d,

so ``M`` (the scenario's ``magnitude``) is the force while the hand holds the object still,
and less once the object gives way — as with a person's arm. An ``insist`` moves the target
the same way with ``M(t) = min(rate (t - onset), magnitude)``: a receiver who pulls harder
until the object comes, and lets go of it at the end (``duration``: when it gives up).
``s(t)`` ramps up over ``rise``, holds, and ramps down over ``rise`` at the end. A
``torque`` is the rotational analogue, ``tau = k_r * rotvec(R* R^T) - c_r omega``. An
``impulse`` is a collision: a half-sine force pulse of peak ``M`` over ``duration`` (e.g. 20
ms). ``hold`` ("joint grasp") moves the target by small smooth random offsets of magnitude
``M/k``. ``tremor`` adds a smooth random force (6-11 Hz, rms about ``tremor`` N) to any of
them. ``off_axis_deg`` tilts the direction by that angle about a random perpendicular axis
(seeded per trial).

When the hand releases, the receiver takes the object if it is pulling towards itself at that
moment (a ``pull`` within 45 degrees of ``back``, at least half way up its ramp, or an
``insist`` within 45 degrees of ``back`` that has not given up): it grips it
stiffly and carries it away. Otherwise nobody holds the object, and a released object falls.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from letgo.sim.scenario import DIRECTIONS, TORQUE_AXES, Perturbation, resolve

K_N_PER_M = 300.0
"""Receiver arm stiffness (N/m): the order of a relaxed human arm."""
K_ROT_NM_PER_RAD = 0.5
"""Receiver wrist stiffness (N m/rad)."""
TAKE_K_N_PER_M = 800.0
"""Stiffness of the receiver's grip once it has taken the object (N/m)."""
DAMPING_RATIO = 0.7
TAKE_ANGLE_DEG = 45.0
_EXPLICIT_MARGIN = 0.4
"""The coupling is integrated explicitly (a force per physics step), so each damping is capped
at ``0.4 m / dt`` (``0.4 I / dt`` for rotation): beyond about 1 an explicit damper diverges."""
_BACK = np.array(DIRECTIONS["back"])


def ramp(t: float, p: Perturbation) -> float:
    """``s(t)``: 0 before onset, up over ``rise``, 1, down over ``rise``, 0 after the end."""
    if t < p.onset or t >= p.end:
        return 0.0
    if p.rise <= 0.0:
        return 1.0
    up = (t - p.onset) / p.rise
    down = (p.end - t) / p.rise
    s = min(1.0, up, down)
    return 0.5 - 0.5 * math.cos(math.pi * s)  # smooth at both ends


def _tilt(
    d: NDArray[np.float64], angle_deg: float, rng: np.random.Generator
) -> NDArray[np.float64]:
    if angle_deg == 0.0:
        return d
    a = rng.normal(size=3)
    a -= (a @ d) * d
    a /= np.linalg.norm(a)
    th = math.radians(angle_deg)
    return math.cos(th) * d + math.sin(th) * np.cross(a, d)


@dataclass
class _Active:
    p: Perturbation
    vector: NDArray[np.float64]  # direction or axis (world, unit)
    tremor_freq: NDArray[np.float64]
    tremor_phase: NDArray[np.float64]
    wander_freq: NDArray[np.float64]
    wander_phase: NDArray[np.float64]
    anchor_pos: NDArray[np.float64] | None = None
    anchor_quat: NDArray[np.float64] | None = None


def _smooth_noise(
    t: float, freq: NDArray[np.float64], phase: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Three independent smooth signals of unit rms: sums of three sinusoids each."""
    return np.sin(2 * math.pi * freq * t + phase).sum(axis=1) * math.sqrt(2.0 / freq.shape[1])


def _quat_to_rotvec_err(
    q_target: NDArray[np.float64], q: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Rotation vector of ``q_target * conj(q)`` (world frame), wxyz quaternions."""
    w1, x1, y1, z1 = q_target
    w2, x2, y2, z2 = q[0], -q[1], -q[2], -q[3]
    w = w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2
    v = np.array(
        [w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2, w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
         w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2]
    )  # fmt: skip
    if w < 0:
        w, v = -w, -v
    n = float(np.linalg.norm(v))
    if n < 1e-12:
        return np.zeros(3)
    return 2.0 * math.atan2(n, w) * v / n


def _rotate_quat(
    axis: NDArray[np.float64], angle: float, q: NDArray[np.float64]
) -> NDArray[np.float64]:
    """``exp(angle axis) * q``."""
    h = 0.5 * angle
    w1, (x1, y1, z1) = math.cos(h), math.sin(h) * axis
    w2, x2, y2, z2 = q
    return np.array(
        [w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
         w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2]
    )  # fmt: skip


@dataclass
class Receiver:
    """The receiver of one trial. Call :meth:`wrench` every physics step."""

    perturbations: list[Perturbation]
    rng: np.random.Generator
    object_mass_kg: float
    object_inertia_kgm2: float
    dt_s: float
    gravity_mps2: float = 9.81
    taken: bool = False
    _active: list[_Active] = field(default_factory=list)
    _take_target: NDArray[np.float64] | None = None
    _take_dir: NDArray[np.float64] | None = None

    def __post_init__(self) -> None:
        m, inertia, dt = self.object_mass_kg, self.object_inertia_kgm2, self.dt_s

        def damping(k: float, mass: float) -> float:
            return min(2.0 * DAMPING_RATIO * math.sqrt(k * mass), _EXPLICIT_MARGIN * mass / dt)

        self.c = damping(K_N_PER_M, m)
        self.c_rot = damping(K_ROT_NM_PER_RAD, inertia)
        self.c_take = damping(TAKE_K_N_PER_M, m)
        for p in self.perturbations:
            if p.kind == "torque":
                assert p.axis is not None
                vec = resolve(p.axis, TORQUE_AXES)
            elif p.kind == "hold":
                vec = np.zeros(3)
            else:
                assert p.direction is not None
                vec = resolve(p.direction, DIRECTIONS)
            vec = _tilt(vec, p.off_axis_deg, self.rng) if p.kind != "hold" else vec
            self._active.append(
                _Active(
                    p,
                    vec,
                    self.rng.uniform(6.0, 11.0, (3, 3)),
                    self.rng.uniform(0, 2 * math.pi, (3, 3)),
                    self.rng.uniform(0.3, 1.5, (3, 3)),
                    self.rng.uniform(0, 2 * math.pi, (3, 3)),
                )
            )

    def acting(self, t: float, released: bool) -> bool:
        """Whether :meth:`wrench` can be non-zero at ``t`` (a cheap test; the campaigns spend
        most physics steps with nobody touching the object)."""
        if released:
            return self.taken
        return any(a.p.onset <= t < a.p.end for a in self._active)

    def pulling_back(self, t: float) -> bool:
        """Ground truth: is the receiver pulling the object towards itself right now? A
        ``pull`` from half way up its ramp, an ``insist`` for as long as it lasts."""
        cos_max = math.cos(math.radians(TAKE_ANGLE_DEG))
        return any(
            a.vector @ _BACK >= cos_max
            and (
                (a.p.kind == "pull" and ramp(t, a.p) >= 0.5)
                or (a.p.kind == "insist" and a.p.onset <= t < a.p.end)
            )
            for a in self._active
        )

    def on_release(self, t: float, pos: NDArray[np.float64]) -> None:
        """The hand let go at ``t``: take the object if pulling towards oneself."""
        if self.pulling_back(t):
            self.taken = True
            self._take_target = pos.copy()
            self._take_dir = _BACK.copy()

    def wrench(
        self,
        t: float,
        pos: NDArray[np.float64],
        quat: NDArray[np.float64],
        vel: NDArray[np.float64],
        omega: NDArray[np.float64],
        released: bool,
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Force (N) and torque (N m) on the object, world frame, at its centre of mass."""
        if released:
            if not self.taken or self._take_target is None or self._take_dir is None:
                return np.zeros(3), np.zeros(3)
            # Carry it away at 0.2 m/s, supporting its weight.
            self._take_target = self._take_target + 0.2 * self.dt_s * self._take_dir
            f = TAKE_K_N_PER_M * (self._take_target - pos) - self.c_take * vel
            f[2] += self.object_mass_kg * self.gravity_mps2
            return f, -self.c_rot * omega
        force = np.zeros(3)
        torque = np.zeros(3)
        for a in self._active:
            p = a.p
            if t < p.onset or t >= p.end:
                a.anchor_pos = a.anchor_quat = None
                continue
            if a.anchor_pos is None:
                a.anchor_pos, a.anchor_quat = pos.copy(), quat.copy()
            s = ramp(t, p)
            if p.kind == "impulse":
                force += p.magnitude * math.sin(math.pi * (t - p.onset) / p.duration) * a.vector
            elif p.kind == "pull":
                target = a.anchor_pos + (p.magnitude / K_N_PER_M) * s * a.vector
                force += K_N_PER_M * (target - pos) - self.c * vel
            elif p.kind == "insist":  # harder and harder, up to its limit, until it gives up
                assert p.rate is not None
                f_N = min(p.rate * (t - p.onset), p.magnitude)
                target = a.anchor_pos + (f_N / K_N_PER_M) * a.vector
                force += K_N_PER_M * (target - pos) - self.c * vel
            elif p.kind == "hold":
                wander = _smooth_noise(t, a.wander_freq, a.wander_phase) / math.sqrt(3.0)
                target = a.anchor_pos + (p.magnitude / K_N_PER_M) * s * wander
                force += K_N_PER_M * (target - pos) - self.c * vel
            else:  # torque
                assert a.anchor_quat is not None
                angle = (p.magnitude / K_ROT_NM_PER_RAD) * s
                target_q = _rotate_quat(a.vector, angle, a.anchor_quat)
                torque += K_ROT_NM_PER_RAD * _quat_to_rotvec_err(target_q, quat)
                torque -= self.c_rot * omega
            if p.tremor > 0.0:
                force += (
                    p.tremor * s * _smooth_noise(t, a.tremor_freq, a.tremor_phase) / math.sqrt(3.0)
                )
        return force, torque
