r"""Load-force change detection (paper Sect. 2.3, Eq. 6; Algorithm 1, lines 4-5 and 14).

The load force is the sum of the fingertip forces in the base frame,
``^B f_L = sum_j ^B f_j``. A window of ``Delta t`` seconds of it is split into an older half
``W^1`` and a newer half ``W^2``, and the change is the Mahalanobis form of Eq. 6:

.. math::  \Delta {}^B f_L = \langle W^* \rangle^T \Sigma^{-1} \langle W^* \rangle,
           \qquad \langle W^* \rangle = \langle W^1 \rangle - \langle W^2 \rangle .

An external force acts on the object when ``Delta f_L > f_th``.

Choice (the paper is loose here, see ``docs/design.md``): ``Sigma`` is the covariance of the
statistic ``<W*>`` itself over the steady-state calibration data, not of the raw load force.
The two differ by a factor that depends on the window length, the sampling rate and the noise
colour; with ``Sigma`` of ``<W*>``, ``Delta f_L`` is about chi-square with 3 degrees of freedom
at rest whatever those are, so ``f_th`` keeps its meaning when the rate or window changes.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from letgo.core.window import TimeWindow

DEFAULT_WINDOW_S = 0.05
"""``Delta t`` of the paper."""


def half_window_differences(
    timestamps_s: NDArray[np.float64], load_force_N: NDArray[np.float64], window_s: float
) -> NDArray[np.float64]:
    """``<W^1> - <W^2>`` at every sample of a sequence once the window has filled, ``(m, 3)``."""
    win = TimeWindow(window_s, (3,))
    out = []
    for t, f in zip(timestamps_s, load_force_N, strict=True):
        win.push(float(t), f)
        if len(win) >= 2 and win.span_s() >= 0.5 * window_s:
            w1, w2 = win.half_means()
            out.append(w1 - w2)
    return np.array(out).reshape(-1, 3)


def steady_state_covariance(
    differences_N: NDArray[np.float64], min_std_N: float = 0.0005
) -> NDArray[np.float64]:
    """Covariance of ``<W*>`` at rest (second moment about zero: at rest its mean is zero, and
    a slow drift then counts as noise, which is the conservative side), with a floor of
    ``min_std_N`` per axis so a very quiet or quantised sensor does not make the detector
    fire on a one-count change."""
    d = np.asarray(differences_N, dtype=np.float64)
    if d.ndim != 2 or d.shape[1] != 3 or len(d) < 10:
        raise ValueError(f"need at least 10 difference samples of shape (m, 3), got {d.shape}")
    cov = d.T @ d / len(d)
    return cov + np.eye(3) * min_std_N**2


class LoadForceChangeDetector:
    """Streaming Eq. 6 over the base-frame load force.

    Args:
        covariance_N2: ``(3, 3)`` steady-state covariance of ``<W*>`` (see
            :func:`steady_state_covariance`).
        threshold: ``f_th``, dimensionless (a squared Mahalanobis distance).
        window_s: ``Delta t``.
    """

    def __init__(
        self,
        covariance_N2: NDArray[np.float64],
        threshold: float,
        window_s: float = DEFAULT_WINDOW_S,
    ) -> None:
        cov = np.asarray(covariance_N2, dtype=np.float64)
        if cov.shape != (3, 3) or not np.all(np.isfinite(cov)):
            raise ValueError("covariance must be a finite (3, 3) matrix")
        try:
            np.linalg.cholesky(cov)
        except np.linalg.LinAlgError as exc:
            raise ValueError("covariance must be positive definite") from exc
        self.precision = np.linalg.inv(cov)
        self.threshold = float(threshold)
        self.window = TimeWindow(window_s, (3,))
        self._half_span_s = 0.5 * self.window.duration_s
        self._older_sum = self._newer_sum = [0.0, 0.0, 0.0]
        self._half_size = 1

    @property
    def older_mean(self) -> NDArray[np.float64]:
        """``<W^1>`` at the last update that gave a change (zeros before)."""
        return np.array(self._older_sum) * (1.0 / self._half_size)

    @property
    def newer_mean(self) -> NDArray[np.float64]:
        """``<W^2>`` at the last update that gave a change (zeros before)."""
        return np.array(self._newer_sum) * (1.0 / self._half_size)

    def reset(self) -> None:
        self.window.clear()

    def update(self, t_s: float, load_force_B_N: NDArray[np.float64]) -> float:
        """Push one load-force sample; return ``Delta f_L``, or NaN until the window holds
        two samples spanning at least half of ``Delta t``."""
        window = self.window
        window.push(t_s, load_force_B_N)
        if len(window) < 2 or window.span_s() < self._half_span_s:
            return float("nan")
        older, newer, h = window.half_sums()
        # The rest on Python floats: for 3-vectors each numpy call costs more than the dozen
        # float operations it would do. The same operations as ``d @ precision @ d`` with
        # ``d = older * (1/h) - newer * (1/h)``.
        self._older_sum, self._newer_sum, self._half_size = older.tolist(), newer.tolist(), h
        (o0, o1, o2), (n0, n1, n2), inv = self._older_sum, self._newer_sum, 1.0 / h
        d0, d1, d2 = o0 * inv - n0 * inv, o1 * inv - n1 * inv, o2 * inv - n2 * inv
        (p00, p01, p02), (p10, p11, p12), (p20, p21, p22) = self.precision.tolist()
        return (
            (d0 * p00 + d1 * p10 + d2 * p20) * d0
            + (d0 * p01 + d1 * p11 + d2 * p21) * d1
            + (d0 * p02 + d1 * p12 + d2 * p22) * d2
        )

    def is_event(self, change: float) -> bool:
        """Algorithm 1, line 14 (NaN, a window not yet full, is never an event)."""
        return change > self.threshold


DEFAULT_RAMP_WINDOW_S = 0.2
DEFAULT_RAMP_THRESHOLD_N = 0.1


class LoadRampDetector:
    r"""Beyond the paper: a slow load change, which Eq. 6's 50 ms window misses.

    The same half-window difference as Eq. 6, over a longer window of the load force in
    newtons, against a threshold in newtons:

    .. math::  \| \langle W^1 \rangle - \langle W^2 \rangle \| > f_{ramp}.

    A load rising steadily at ``r`` N/s moves the half means by ``r * window_s / 2``: at the
    default 0.2 s and 0.1 N, 1 N/s. Eq. 6 at 50 ms sees such a ramp as the halves' distance
    of ``r * 0.03 s`` against the rest noise, and in simulation a 2.4 N pull rising over
    0.6 s gave it three event frames, at the start; the episode then ended 0.3 s later, with
    the pull still rising (docs/design.md, "A slow pull").

    Args:
        window_s: the window (s).
        threshold_N: ``f_ramp``, the distance of the half means (N).
    """

    def __init__(
        self,
        window_s: float = DEFAULT_RAMP_WINDOW_S,
        threshold_N: float = DEFAULT_RAMP_THRESHOLD_N,
    ) -> None:
        if not threshold_N > 0.0:
            raise ValueError("the ramp threshold must be positive")
        self.threshold_N = float(threshold_N)
        self.window = TimeWindow(window_s, (3,))
        self._half_span_s = 0.5 * self.window.duration_s

    def reset(self) -> None:
        self.window.clear()

    def update(self, t_s: float, load_N: NDArray[np.float64]) -> bool:
        """Push one load sample (newtons); whether the load is ramping. False until the
        window spans half its length, and on a NaN."""
        window = self.window
        window.push(t_s, load_N)
        if len(window) < 2 or window.span_s() < self._half_span_s:
            return False
        older, newer, h = window.half_sums()
        # On Python floats, as in LoadForceChangeDetector.update: |d| / h > f_ramp, unscaled.
        (o0, o1, o2), (n0, n1, n2) = older.tolist(), newer.tolist()
        d0, d1, d2 = o0 - n0, o1 - n1, o2 - n2
        return math.sqrt(d0 * d0 + d1 * d1 + d2 * d2) > self.threshold_N * h
