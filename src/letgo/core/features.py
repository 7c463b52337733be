r"""Force-direction features (paper Sect. 2.4; Algorithm 1, lines 3 and 6-13).

Per finger ``j``, the window-averaged fingertip force ``^E f_j`` (mean over the last
``Delta t``) is compared with the resting force ``^E \bar f_j`` by its spherical angles:

.. math::
    \theta_j = \operatorname{wrap}\big(\operatorname{atan2}(f_y, f_x)
               - \operatorname{atan2}(\bar f_y, \bar f_x)\big), \qquad
    \phi_j = \operatorname{atan2}\big(f_z, \sqrt{f_x^2 + f_y^2}\big)
             - \operatorname{atan2}\big(\bar f_z, \sqrt{\bar f_x^2 + \bar f_y^2}\big),

giving ``vartheta = (theta_1, phi_1, theta_2, phi_2, theta_3, phi_3)`` (lines 8-10). A
constant-velocity Kalman filter over ``vartheta`` gives the 12-dimensional state
``X = (vartheta, d vartheta / dt)`` used as the classifier's feature vector (lines 12-13).

Choice (see ``docs/design.md``): the angles are taken in a *feature frame* ``S`` that is the
fingertip frame with its axes relabelled, ``x_S = -z_E`` (out of the pad), ``y_S = y_E``,
``z_S = x_E`` (towards the tip). A fingertip presses with its pad, so its force lies near
``-z_E``: in ``E`` itself that is the pole of the spherical coordinates, where the azimuth is
undefined and its noise unbounded. In ``S`` the resting force lies near the equator at azimuth
zero; a lateral tilt shows as azimuth and a tilt along the finger as elevation.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from letgo.core.frames import FINGERS

TIP_R_FEATURE = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
"""Rotation tip<-feature frame: columns are ``x_S = -z_E``, ``y_S = y_E``, ``z_S = x_E``."""

FEATURE_NAMES: tuple[str, ...] = tuple(
    [f"{a}_{f}" for f in FINGERS for a in ("theta", "phi")]
    + [f"d{a}_{f}" for f in FINGERS for a in ("theta", "phi")]
)
"""Layout of the 12-dimensional feature vector ``X`` (angles in rad, rates in rad/s)."""

N_ANGLES = 6

LOAD_FEATURE_NAMES: tuple[str, ...] = (
    "load_x", "load_y", "load_z", "dload_x", "dload_y", "dload_z"
)  # fmt: skip
"""Layout of the 6-dimensional *load* feature vector (beyond the paper, see
:data:`FEATURE_SETS`): the Kalman state of the window-mean load force in the base frame
(newtons, each finger's estimate scaled by ``Calibration.force_scale``) minus its calibrated
resting value, and its rate (N/s)."""

LOAD_GRASP_FEATURE_NAMES: tuple[str, ...] = (
    "load_x", "load_y", "load_z", "grasp_x", "grasp_y", "grasp_z",
    "dload_x", "dload_y", "dload_z",
)  # fmt: skip
"""Layout of the 9-dimensional *load_grasp* feature vector (beyond the paper, see
:data:`FEATURE_SETS`): the ``load`` set's load force (N) and its rate (N/s), and the grasp
centre's displacement from its calibrated position (the mean of the three fingertip origins,
base frame, mm). The Kalman filter tracks load and centre together, 12 numbers (the six, then
their rates); the classifier sees the first nine, not the centre's rate."""

FEATURE_SETS: dict[str, tuple[str, ...]] = {
    "angles": FEATURE_NAMES,
    "load": LOAD_FEATURE_NAMES,
    "load_grasp": LOAD_GRASP_FEATURE_NAMES,
}
"""The feature sets a controller can compute (``ControllerConfig.feature_set``).

* ``angles`` — the paper's (Sect. 2.4, Algorithm 1 lines 6-13): per finger the azimuth and
  elevation deviations of the fingertip force from rest, in the fingertip frame, and their
  rates.
* ``load`` — beyond the paper: the base-frame load force ``sum_j s_j ^B f_j`` (the same sum as
  Eq. 6, in newtons) minus its resting value, and its rate. Why: quasi-statically the fingers'
  forces on the object balance the receiver's, so the change of their sum points against the
  receiver's pull whatever the object's shape, while the per-finger angle deviations depend on
  the contact geometry. Trained on the cube, the angle features classified most pulls on the
  simulated cylinder and octagonal prism as ``relax`` or not at all (docs/design.md), while
  the mean direction of the load change during a back or front pull's rise differed between
  the three objects by at most about 15 degrees.
* ``load_grasp`` — beyond the paper, the default: the ``load`` set with the grasp centre's
  displacement from its calibrated position (the mean of the three fingertip origins from the
  joint angles, base frame, mm), without its rate. Why the displacement: the fingers are
  effort-controlled, so they yield to a pull and move with the object, and that motion does
  not depend on the force sensing. The learnt forces miss most of a heavy object's shear,
  which made down pulls on heavy objects read as backward; the fingertips move the other way
  in a down pull (about ``(+5, +1, -3)`` mm for a 1.5 N one on a 0.26 kg cube, ``+x_B`` down)
  than in a back pull (``(-3, 0, +2)`` mm for 2.7 N, ``+z_B`` back). The motion is the hand's
  compliance, not a force: it is read together with the load, never instead of it. Why not
  its rate: how fast the fingers give way depends on the grasp far more than where they go
  (a sphere's fingers moved at 10 mm/s under a back pull that moves the cube's at 1), so on
  objects other than the cube the rate read backward pulls as ``up``; without it, retrained,
  219 of 280 backward pulls released instead of 203 on exploration draw 120, with 1 false
  release instead of 2, and on fresh seed 121 77.9 % of the must-release trials were handed
  over instead of 75.4 %, with 1 false release of 1,500 instead of 4 (docs/design.md, "The
  grasp's motion, without its rate"). The 12-dimensional set with the rate, ``load_motion``,
  was removed for it.
A third set, ``fingers`` (each finger's base-frame force change over its resting length, with
training augmented by random contact rotations), was letgo's default on Eq. 5's forces until
the learnt forces' ``load`` set handed over 2.4 times as many pulls at the same false releases
(fresh seed 103); it was removed (docs/design.md).
"""

LOAD_FEATURE_SETS: tuple[str, ...] = ("load", "load_grasp")
"""The feature sets read from the load in newtons, against a rest load (and grasp centre)
that :meth:`letgo.core.controller.HandoverController.arm` can measure again."""


def wrap_angle(a: NDArray[np.float64] | float) -> NDArray[np.float64]:
    """Wrap to ``[-pi, pi)``."""
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi


def spherical_angles(tip_force_N: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(..., 2)`` azimuth and elevation (rad) of ``(..., 3)`` fingertip-frame forces,
    measured in the feature frame ``S`` (``x_S = -z_E, y_S = y_E, z_S = x_E``)."""
    x, y, z = -tip_force_N[..., 2], tip_force_N[..., 1], tip_force_N[..., 0]
    return np.stack([np.arctan2(y, x), np.arctan2(z, np.hypot(x, y))], axis=-1)


def angle_deviation(
    tip_force_N: NDArray[np.float64], rest_angles_rad: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Algorithm 1, lines 8-10: ``vartheta`` (6,) from the ``(3, 3)`` window-mean fingertip
    forces and the ``(3, 2)`` resting angles. Both differences are wrapped, so a force
    crossing the azimuth branch cut does not jump by ``2 pi``."""
    return np.array(
        _angle_deviation(np.asarray(tip_force_N).tolist(), np.asarray(rest_angles_rad).tolist())
    )


_TWO_PI = 2.0 * math.pi


def _angle_deviation(
    tip_force_N: Sequence[Sequence[float]], rest_angles_rad: Sequence[Sequence[float]]
) -> list[float]:
    """:func:`angle_deviation` on Python floats (rows ``(f_x, f_y, f_z)`` and
    ``(azimuth, elevation)``): six angles are far cheaper with :mod:`math` than with a dozen
    numpy calls. Same operations as :func:`spherical_angles` and :func:`wrap_angle`."""
    out = []
    for (fx, fy, fz), (az0, el0) in zip(tip_force_N, rest_angles_rad, strict=True):
        x, y, z = -fz, fy, fx  # the feature frame S
        out.append((math.atan2(y, x) - az0 + math.pi) % _TWO_PI - math.pi)
        out.append((math.atan2(z, math.hypot(x, y)) - el0 + math.pi) % _TWO_PI - math.pi)
    return out


class ConstantVelocityKalmanFilter:
    r"""Kalman filter of ``n`` angles under a constant-velocity model.

    State ``X = (vartheta, \dot vartheta)`` of size ``2n``. For a step ``dt``:

    .. math::
        F = \begin{pmatrix} I & dt\,I \\ 0 & I \end{pmatrix}, \quad
        Q = q \begin{pmatrix} dt^3/3\,I & dt^2/2\,I \\ dt^2/2\,I & dt\,I \end{pmatrix}, \quad
        H = \begin{pmatrix} I & 0 \end{pmatrix},

    the discretised white-noise-acceleration model with spectral density ``q``
    (rad^2/s^3), and the measurement noise ``R`` from calibration. Timestamps give ``dt``, so
    an irregular stream is filtered correctly.

    Choice: ``F``, ``Q`` and ``H`` act on each angle separately, so with the diagonal of ``R``
    the filter splits exactly into ``n`` independent two-state filters (``P`` is
    block-diagonal: per angle ``[[p_aa, p_ar], [p_ar, p_rr]]``). The off-diagonal terms of the
    calibration covariance (a common-mode wobble of the grasp) are left out of the filter; the
    classifier's full-covariance Gaussians see them in the filtered features. This costs a few
    float operations per angle and step instead of 12x12 products and a 6x6 solve, which the
    1 kHz budget needs. The per-angle state is kept in Python lists of floats (``angle``,
    ``rate``, ``p_aa``, ``p_ar``, ``p_rr``): for six angles each numpy call would cost more
    than the six float operations it does.

    Args:
        measurement_cov: ``(n, n)`` ``R`` (rad^2); its diagonal is used.
        process_psd: ``q`` (rad^2/s^3), a scalar or ``(n,)``.
        initial_rate_std: prior standard deviation of the rates (rad/s).
    """

    def __init__(
        self,
        measurement_cov: NDArray[np.float64],
        process_psd: float | NDArray[np.float64] = 50.0,
        initial_rate_std: float = 0.5,
    ) -> None:
        R = np.asarray(measurement_cov, dtype=np.float64)
        n = R.shape[0]
        if R.shape != (n, n) or not np.all(np.diag(R) > 0):
            raise ValueError("measurement covariance must be square with a positive diagonal")
        self.n = n
        self.r = np.diag(R).copy()
        self.q = np.broadcast_to(np.asarray(process_psd, dtype=np.float64), (n,)).copy()
        self._initial_rate_var = initial_rate_std**2
        self.reset()

    def reset(self, angles: NDArray[np.float64] | None = None) -> None:
        """Start at ``angles`` (default zero, the resting direction) with zero rate."""
        n = self.n
        self.angle: list[float] = (
            [0.0] * n if angles is None else np.asarray(angles, dtype=np.float64).tolist()
        )
        self.rate: list[float] = [0.0] * n
        self.p_aa: list[float] = self.r.tolist()
        self.p_ar: list[float] = [0.0] * n
        self.p_rr: list[float] = [self._initial_rate_var] * n
        self._steady_dt = float("nan")  # dt at which P has converged (NaN: not converged)
        self._gains: tuple[list[float], list[float]] | None = None
        self._predicted_dt = float("nan")
        self._skipped = False
        self._last_p_aa = [0.0] * n

    @property
    def x(self) -> NDArray[np.float64]:
        """The state ``X = (vartheta, d vartheta/dt)``, ``(2n,)`` (a new array)."""
        return np.array(self.angle + self.rate)

    @property
    def P(self) -> NDArray[np.float64]:
        """The full ``(2n, 2n)`` covariance (block-diagonal per angle)."""
        n = self.n
        d = np.arange(n)
        P = np.zeros((2 * n, 2 * n))
        P[d, d], P[n + d, n + d] = self.p_aa, self.p_rr
        P[d, n + d] = P[n + d, d] = self.p_ar
        return P

    def predict(self, dt_s: float) -> None:
        """``X_{k|k-1} = F X``, ``P_{k|k-1} = F P F^T + Q`` (line 12).

        With a constant ``dt`` and a measurement every step, ``P`` converges to the steady
        state of the Riccati recursion within a few hundred steps; from then on (same ``dt``
        within 1 us, a measurement after every prediction) the covariance recursion is skipped
        and the converged gains are used, which is exact to rounding. Any other ``dt``, or a
        step without a measurement, runs the full recursion again."""
        if self._predicted_dt == self._predicted_dt:  # the last prediction got no measurement
            if self._skipped:
                self._propagate(self._predicted_dt)  # catch up on the skipped covariance step
            self._steady_dt = float("nan")
        self.angle = [a + dt_s * r for a, r in zip(self.angle, self.rate, strict=True)]
        self._predicted_dt = dt_s
        self._skipped = abs(dt_s - self._steady_dt) < 1e-6
        if not self._skipped:
            self._steady_dt = float("nan")
            self._propagate(dt_s)

    def _propagate(self, dt_s: float) -> None:
        q3, q2 = dt_s**3 / 3.0, dt_s**2 / 2.0
        p_aa, p_ar, p_rr = [], [], []
        for aa, ar, rr, q in zip(self.p_aa, self.p_ar, self.p_rr, self.q.tolist(), strict=True):
            ar_dt = ar + dt_s * rr
            p_aa.append(aa + dt_s * (ar + ar_dt) + q * q3)
            p_ar.append(ar_dt + q * q2)
            p_rr.append(rr + q * dt_s)
        self.p_aa, self.p_ar, self.p_rr = p_aa, p_ar, p_rr

    def update(self, z: NDArray[np.float64] | Sequence[float], angular: bool = True) -> None:
        """Measurement update with ``z`` (line 13). With ``angular`` the innovation is
        wrapped to ``[-pi, pi)``."""
        zs = z.tolist() if isinstance(z, np.ndarray) else z
        dt = self._predicted_dt
        self._predicted_dt = float("nan")
        if self._skipped and self._gains is not None:
            k_a, k_r = self._gains
        else:
            k_a, k_r = self._update_covariance(dt)
        angle: list[float] = []
        rate: list[float] = []
        for a, r, z_i, ka, kr in zip(self.angle, self.rate, zs, k_a, k_r, strict=True):
            v = z_i - a  # the innovation
            if angular:
                v = (v + math.pi) % _TWO_PI - math.pi
            angle.append(a + ka * v)
            rate.append(r + kr * v)
        self.angle, self.rate = angle, rate

    def _update_covariance(self, dt_s: float) -> tuple[list[float], list[float]]:
        """The gains ``K = P H^T (H P H^T + R)^{-1}`` and ``P <- (I - K H) P``, per angle; notes
        convergence at this ``dt`` (NaN: the prediction's ``dt`` is unknown)."""
        k_a, k_r, p_aa, p_ar, p_rr = [], [], [], [], []
        for aa, ar, rr, r in zip(self.p_aa, self.p_ar, self.p_rr, self.r.tolist(), strict=True):
            s = aa + r
            ka, kr = aa / s, ar / s
            k_a.append(ka)
            k_r.append(kr)
            p_rr.append(rr - kr * ar)
            p_ar.append((1.0 - ka) * ar)
            p_aa.append((1.0 - ka) * aa)
        self.p_aa, self.p_ar, self.p_rr = p_aa, p_ar, p_rr
        previous, self._last_p_aa = self._last_p_aa, p_aa
        change = max([abs(a - b) for a, b in zip(p_aa, previous, strict=True)])
        if dt_s == dt_s and change <= 1e-12 * max(p_aa):
            self._steady_dt, self._gains = dt_s, (k_a, k_r)  # converged at this dt
        return k_a, k_r
