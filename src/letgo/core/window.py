"""A time-based sliding window over vector samples (Sect. 2.3-2.4, ``Delta t``).

The paper's windows hold "the latest forces measured during the last Delta t seconds": the
window is defined in time, not in frames, so a dropped frame shortens it instead of
stretching it.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

_EPS_S = 1e-6
"""Timestamps closer than this are equal: float seconds since 1970 resolve about 0.2 us."""

_add = np.add.reduce
"""``x.sum(axis=0)`` is ``np.add.reduce(x, 0)`` behind a Python wrapper; in the loop, directly."""


class TimeWindow:
    """Samples ``x(t_i)`` with ``t_now - t_i <= duration_s``, oldest first.

    Inclusive, so that a window of ``Delta t = 0.05 s`` over a 100 Hz stream holds 6 samples
    and splits into "two equal sized sequences" of 3 (Sect. 2.3); with ``<`` it held 5, and the
    halves compared 2 samples each with the middle one left out.

    Storage is a ring buffer written twice (at ``i`` and ``i + capacity``), so the window is
    always one contiguous slice: a step costs a few array operations at any time, with no
    copies or fancy indexing.
    """

    def __init__(self, duration_s: float, shape: tuple[int, ...], capacity: int = 256) -> None:
        if duration_s <= 0:
            raise ValueError("window duration must be positive")
        self.duration_s = float(duration_s)
        # Timestamps in a Python list: they are only ever read one at a time, where a list is
        # several times cheaper than numpy scalar indexing.
        self._t = [0.0] * capacity
        self._x = np.empty((2 * capacity, *shape))
        self._cap = capacity
        self._start = 0  # index of the oldest sample, in [0, capacity)
        self._n = 0

    def clear(self) -> None:
        self._start = 0
        self._n = 0

    def __len__(self) -> int:
        return self._n

    def push(self, t_s: float, x: NDArray[np.float64]) -> None:
        """Append a sample and drop those older than ``duration_s`` before ``t_s``."""
        cap = self._cap
        if self._n == cap:  # full: overwrite the oldest (only for absurd rates)
            self._start = (self._start + 1) % cap
            self._n -= 1
        end = (self._start + self._n) % cap
        self._t[end] = t_s
        self._x[end] = self._x[end + cap] = x
        self._n += 1
        horizon = t_s - self.duration_s - _EPS_S
        t = self._t
        while self._n and t[self._start] < horizon:
            self._start = (self._start + 1) % cap
            self._n -= 1

    def values(self) -> NDArray[np.float64]:
        """``(n, *shape)`` samples in the window, oldest first (a view: do not keep it)."""
        return self._x[self._start : self._start + self._n]

    def span_s(self) -> float:
        """Time between the oldest and newest sample."""
        if self._n == 0:
            return 0.0
        return float(self._t[(self._start + self._n - 1) % self._cap] - self._t[self._start])

    def mean(self) -> NDArray[np.float64]:
        return _add(self._x[self._start : self._start + self._n], 0) * (1.0 / self._n)

    def half_sums(self) -> tuple[NDArray[np.float64], NDArray[np.float64], int]:
        """Sums of the older and the newer half (see :meth:`half_means`) and their size."""
        h = self._n // 2
        if h == 0:
            raise ValueError("a window needs at least two samples to split")
        s, n, x = self._start, self._n, self._x
        return _add(x[s : s + h], 0), _add(x[s + n - h : s + n], 0), h

    def half_means(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Means of the older and the newer half (``W^1``, ``W^2`` of Sect. 2.3).

        The halves are equal in size: ``floor(n/2)`` samples each; with ``n`` odd the middle
        sample belongs to neither. Needs ``n >= 2``.
        """
        older, newer, h = self.half_sums()
        inv = 1.0 / h
        return older * inv, newer * inv
