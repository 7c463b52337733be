r"""The receiver's pull on the object, from the fingertip forces (beyond the paper).

The paper classifies the directions of each finger's force separately (Sect. 2.4), so what a
pull looks like depends on where the fingers touch the object, that is on its shape. The
object itself balances the forces on it. Quasi-statically, with ``f_j`` the force fingertip
``j`` exerts on the object (letgo's sign, :func:`letgo.core.biotac.estimate_force`,
:class:`letgo.core.force_model.ForceModel`), ``m g`` its weight and ``r`` the receiver's force,

.. math::
    \sum_j {}^B f_j + m\,{}^B g + {}^B r = 0 .

At calibration nobody touches the object (``r = 0``), so ``\sum_j {}^B \bar f_j = -m {}^B g``
and, as long as the base frame ``B`` does not turn relative to gravity,

.. math::
    {}^B r = -\sum_j \big({}^B f_j - {}^B \bar f_j\big) ,
    \qquad
    {}^B \tau_r = -\sum_j \big( (p_j - c) \times {}^B f_j - (\bar p_j - \bar c) \times
    {}^B \bar f_j \big) ,

in newtons and newton-metres, whatever the object's shape: a change of the squeeze is
internal (it sums to zero) and cancels. ``p_j`` are the fingertip frames' origins (the
contact points are within a fingertip's radius of them), ``c`` their mean; the torque is the
receiver's about the grasp centre, up to the moment of ``r`` about the point where the
receiver holds the object, which the hand cannot see. In the simulator, with the true contact
forces, ``r`` agrees with the receiver's applied force to within a degree
(``docs/results/pull/``): the physics holds; what limits the estimate is the force sensing.

Uncertainty (a first-order covariance, base frame): each finger's force error, with standard
deviations ``sigma_n`` along the pad normal (``z`` of the fingertip frame ``E``) and
``sigma_t`` in the pad's plane, turned into ``B``,
``R_j \operatorname{diag}(\sigma_t^2, \sigma_t^2, \sigma_n^2) R_j^T``; and the fingertip
frame's orientation error from the joint angles, a small rotation ``\delta\theta`` (standard
deviation ``sigma_theta`` per axis) that turns ``f_j`` by ``\delta\theta \times f_j``:
``\sigma_\theta^2 (|f_j|^2 I - f_j f_j^T)``; and an error in proportion to each finger's
force change, ``\kappa^2 |f_j - \bar f_j|^2 I`` (a learnt force is right at the contacts it
was fitted on and drifts off its slope elsewhere: ``docs/results/pull/``, where ``kappa`` and
the sigmas of the simulated sensors' models are fitted by maximum likelihood). Fingers are
independent; the resting terms are means over the calibration and their error is left out.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

DEFAULT_FORCE_SIGMA_NORMAL_N = 0.47
"""``sigma_n``: the learnt force's normal error on a sensor it was not fitted on (the worse of
the two real sensors, ``docs/force/README.md``)."""
DEFAULT_FORCE_SIGMA_SHEAR_N = 0.69
"""``sigma_t``: the same for the shear."""
DEFAULT_FRAME_SIGMA_RAD = 0.035
"""``sigma_theta``: a fingertip frame's orientation error per axis (2 degrees): encoder
backlash of 1 degree and noise of 0.1 degree over a chain of four joints (the simulated
hand's errors, ``docs/scenarios.md``); a constant bias is calibrated away with the rest."""
DEFAULT_CHANGE_SIGMA_FRACTION = 0.0
"""``kappa``: not measured for the real-data model on a hand, so none by default."""


@dataclass(frozen=True, slots=True)
class PullEstimate:
    """The receiver's wrench on the object (module docstring), base frame.

    Attributes:
        force_B_N: ``(3,)`` ``r`` (N).
        torque_B_Nm: ``(3,)`` ``tau_r`` about the grasp centre (N m).
        force_cov_B_N2: ``(3, 3)`` covariance of ``force_B_N`` (N^2).
    """

    force_B_N: NDArray[np.float64]
    torque_B_Nm: NDArray[np.float64]
    force_cov_B_N2: NDArray[np.float64]

    @property
    def magnitude_N(self) -> float:
        return float(np.linalg.norm(self.force_B_N))

    def along(self, direction_B: ArrayLike) -> tuple[float, float]:
        """The pull's component along a unit direction (N) and its standard deviation (N)."""
        u = np.asarray(direction_B, dtype=np.float64)
        u = u / np.linalg.norm(u)
        return float(self.force_B_N @ u), float(np.sqrt(max(u @ self.force_cov_B_N2 @ u, 0.0)))


def _moment_about_centre(p: NDArray[np.float64], f: NDArray[np.float64]) -> NDArray[np.float64]:
    """``sum_j (p_j - c) x f_j`` with ``c`` the mean of the ``p_j``."""
    r = p - p.mean(axis=0)
    # r x f by components: np.cross costs tens of microseconds on three rows.
    return np.stack([r[:, 1] * f[:, 2] - r[:, 2] * f[:, 1],
                     r[:, 2] * f[:, 0] - r[:, 0] * f[:, 2],
                     r[:, 0] * f[:, 1] - r[:, 1] * f[:, 0]], axis=1).sum(axis=0)  # fmt: skip


class PullEstimator:
    """``r`` and ``tau_r`` from the fingertip forces and frames (module docstring).

    Args:
        rest_force_B_N: ``(n, 3)`` the resting forces ``\\bar f_j`` (N, base frame).
        rest_tip_position_B_m: ``(n, 3)`` the fingertip frames' origins at rest (m).
        force_sigma_normal_N, force_sigma_shear_N: ``sigma_n``, ``sigma_t``.
        frame_sigma_rad: ``sigma_theta``.
        change_sigma_fraction: ``kappa``.
    """

    def __init__(
        self,
        rest_force_B_N: ArrayLike,
        rest_tip_position_B_m: ArrayLike,
        force_sigma_normal_N: float = DEFAULT_FORCE_SIGMA_NORMAL_N,
        force_sigma_shear_N: float = DEFAULT_FORCE_SIGMA_SHEAR_N,
        frame_sigma_rad: float = DEFAULT_FRAME_SIGMA_RAD,
        change_sigma_fraction: float = DEFAULT_CHANGE_SIGMA_FRACTION,
    ) -> None:
        f = np.asarray(rest_force_B_N, dtype=np.float64)
        p = np.asarray(rest_tip_position_B_m, dtype=np.float64)
        if f.ndim != 2 or f.shape[1] != 3 or p.shape != f.shape:
            raise ValueError("rest forces and tip positions must both have shape (n, 3)")
        if not (np.isfinite(f).all() and np.isfinite(p).all()):
            raise ValueError("rest forces and tip positions must be finite")
        sig = (force_sigma_normal_N, force_sigma_shear_N, frame_sigma_rad, change_sigma_fraction)
        if not all(np.isfinite(s) and s >= 0 for s in sig):
            raise ValueError("standard deviations must be finite and non-negative")
        self.rest_force_B_N = f.copy()
        self.rest_load_B_N = f.sum(axis=0)
        self.rest_moment_B_Nm = _moment_about_centre(p, f)
        self._sensor_var = np.array([force_sigma_shear_N**2, force_sigma_shear_N**2,
                                     force_sigma_normal_N**2])  # fmt: skip
        self._frame_var = frame_sigma_rad**2
        self._change_var = change_sigma_fraction**2

    def estimate(
        self,
        tip_force_B_N: ArrayLike,
        base_R_tip: ArrayLike,
        base_p_tip_m: ArrayLike,
    ) -> PullEstimate:
        """The pull from one frame's ``(n, 3)`` forces, ``(n, 3, 3)`` fingertip rotations and
        ``(n, 3)`` fingertip origins, all in the base frame."""
        f = np.asarray(tip_force_B_N, dtype=np.float64)
        R = np.asarray(base_R_tip, dtype=np.float64)
        p = np.asarray(base_p_tip_m, dtype=np.float64)
        if f.shape != p.shape or R.shape != (*f.shape, 3) or f.shape != self.rest_force_B_N.shape:
            raise ValueError("forces (n, 3), rotations (n, 3, 3), origins (n, 3) expected")
        force = self.rest_load_B_N - f.sum(axis=0)
        torque = self.rest_moment_B_Nm - _moment_about_centre(p, f)
        # sum_j R_j diag(var) R_j^T + var_theta (|f_j|^2 I - f_j f_j^T) + kappa^2 |df_j|^2 I
        cov = (R * self._sensor_var) @ R.transpose(0, 2, 1)
        change = f - self.rest_force_B_N
        isotropic = self._frame_var * float((f * f).sum()) + self._change_var * float(
            (change * change).sum()
        )
        cov = cov.sum(axis=0) + isotropic * np.eye(3) - self._frame_var * (f.T @ f)
        return PullEstimate(force, torque, cov)
