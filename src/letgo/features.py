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

import numpy as np
from numpy.typing import NDArray

from letgo.frames import FINGERS

TIP_R_FEATURE = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
"""Rotation tip<-feature frame: columns are ``x_S = -z_E``, ``y_S = y_E``, ``z_S = x_E``."""

FEATURE_NAMES: tuple[str, ...] = tuple(
    [f"{a}_{f}" for f in FINGERS for a in ("theta", "phi")]
    + [f"d{a}_{f}" for f in FINGERS for a in ("theta", "phi")]
)
"""Layout of the 12-dimensional feature vector ``X`` (angles in rad, rates in rad/s)."""

N_ANGLES = 6


def wrap_angle(a: NDArray[np.float64] | float) -> NDArray[np.float64]:
    """Wrap to ``[-pi, pi)``."""
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi


def spherical_angles(tip_force_N: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(..., 2)`` azimuth and elevation (rad) of ``(..., 3)`` fingertip-frame forces,
    measured in the feature frame ``S``."""
    f_S = tip_force_N @ TIP_R_FEATURE  # row vectors: f_S = R^T f_E
    x, y, z = f_S[..., 0], f_S[..., 1], f_S[..., 2]
    return np.stack([np.arctan2(y, x), np.arctan2(z, np.hypot(x, y))], axis=-1)


def angle_deviation(
    tip_force_N: NDArray[np.float64], rest_angles_rad: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Algorithm 1, lines 8-10: ``vartheta`` (6,) from the ``(3, 3)`` window-mean fingertip
    forces and the ``(3, 2)`` resting angles. Both differences are wrapped, so a force
    crossing the azimuth branch cut does not jump by ``2 pi``."""
    return wrap_angle(spherical_angles(tip_force_N) - rest_angles_rad).reshape(N_ANGLES)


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

    Args:
        measurement_cov: ``(n, n)`` ``R`` (rad^2).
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
        if R.shape != (n, n):
            raise ValueError("measurement covariance must be square")
        self.n = n
        self.R = R
        self.q = np.broadcast_to(np.asarray(process_psd, dtype=np.float64), (n,)).copy()
        self._initial_rate_var = initial_rate_std**2
        self.x = np.zeros(2 * n)
        self.P = np.zeros((2 * n, 2 * n))
        self._cached_dt = float("nan")
        self._F = self._Q = self.P
        self.reset()

    def reset(self, angles: NDArray[np.float64] | None = None) -> None:
        """Start at ``angles`` (default zero, the resting direction) with zero rate."""
        n = self.n
        self.x = np.zeros(2 * n)
        if angles is not None:
            self.x[:n] = angles
        self.P = np.zeros((2 * n, 2 * n))
        self.P[:n, :n] = self.R
        self.P[n:, n:] = np.eye(n) * self._initial_rate_var

    def _transition(self, dt_s: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        # Timestamps on a nominal grid differ by float rounding: reuse within 1 us.
        if not abs(dt_s - self._cached_dt) < 1e-6:
            n = self.n
            eye, qI = np.eye(n), np.diag(self.q)
            self._F = np.block([[eye, dt_s * eye], [np.zeros((n, n)), eye]])
            self._Q = np.block(
                [[qI * dt_s**3 / 3.0, qI * dt_s**2 / 2.0], [qI * dt_s**2 / 2.0, qI * dt_s]]
            )
            self._cached_dt = dt_s
        return self._F, self._Q

    def predict(self, dt_s: float) -> None:
        """``X_{k|k-1} = F X``, ``P_{k|k-1} = F P F^T + Q`` (line 12). ``F`` and ``Q`` are
        rebuilt only when ``dt`` changes by more than 1 us (a steady stream reuses them)."""
        F, Q = self._transition(dt_s)
        self.x = F @ self.x
        self.P = F @ self.P @ F.T + Q

    def update(self, z: NDArray[np.float64], angular: bool = True) -> None:
        """Measurement update with ``z`` (line 13). With ``angular`` the innovation is
        wrapped to ``[-pi, pi)``."""
        n = self.n
        innovation = z - self.x[:n]
        if angular:
            innovation = wrap_angle(innovation)
        S = self.P[:n, :n] + self.R
        # K = P H^T S^{-1}; S is symmetric so solve S K^T = H P.
        K = np.linalg.solve(S, self.P[:n, :]).T
        self.x = self.x + K @ innovation
        self.P = self.P - K @ self.P[:n, :]
        self.P = 0.5 * (self.P + self.P.T)
