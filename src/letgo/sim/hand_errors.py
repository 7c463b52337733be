"""A hand with real errors: what a real Shadow hand's sensors add to the simulator's truth
before the core sees a frame (``Trial.hand_errors``, :class:`letgo.sim.scenario.HandErrors`).

* Joint encoders (all 15 joints, the wrist's too: the base frame hangs on them): a bias per
  joint for the whole trial (a calibration error), white noise per frame, and backlash, a dead
  band the reported angle must be pushed through before it follows (tendon slack).
* BioTACs: per sensor and channel (19 electrodes and PDC) a gain on the change from the
  sensor's no-contact level and an offset of that level, as two real sensors differ.
* Frame time: the driver stamps each frame as it arrives, a delay of ``|N(0, sd)|`` (at most
  4 ms, under half a period: stamps never go back and never cross a phase boundary).

Drawn per trial from its own seed, so a trial is reproducible and a scenario with
``hand_errors: off`` gives exactly the frames it gave before these errors existed.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from letgo.core.frames import ADC_MAX_COUNTS, N_JOINTS
from letgo.sim.scenario import HandErrors

_MAX_DELAY_S = 0.004  # under half a 10 ms period: stamps stay in order


class HandErrorModel:
    """The errors of one trial's hand (see the module docstring)."""

    def __init__(self, spec: HandErrors, n_sensors: int, seed: int) -> None:
        self.spec = spec
        rng = np.random.default_rng(seed)
        self._rng = rng
        self.bias_rad = rng.normal(0.0, math.radians(spec.encoder_bias_deg), N_JOINTS)
        self.half_band_rad = 0.5 * math.radians(spec.encoder_backlash_deg)
        self._reported: NDArray[np.float64] | None = None
        self.gain = np.exp(rng.normal(0.0, spec.biotac_gain_spread, (n_sensors, 20)))
        self.offset_counts = rng.normal(0.0, spec.biotac_offset_counts, (n_sensors, 20))
        self._rest: NDArray[np.float64] | None = None  # each channel's no-contact level

    def joints(self, q_rad: NDArray[np.float64]) -> NDArray[np.float64]:
        """The encoders' reading of the true angles ``q_rad``."""
        q = np.asarray(q_rad, dtype=np.float64)
        if self._reported is None:  # somewhere inside the dead band at the start
            self._reported = q + self._rng.uniform(-1.0, 1.0, q.shape) * self.half_band_rad
        lag = q - self._reported  # backlash: follow only once pushed through the band
        self._reported = self._reported + np.sign(lag) * np.maximum(
            np.abs(lag) - self.half_band_rad, 0.0
        )
        noise = self._rng.normal(0.0, math.radians(self.spec.encoder_noise_deg), q.shape)
        return self._reported + self.bias_rad + noise

    def counts(
        self, electrodes: NDArray[np.int64], pdc: NDArray[np.int64]
    ) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        """Per-sensor gain and offset on raw counts; the first frame (the tare, no contact)
        sets the no-contact levels the gain is applied around."""
        c = np.concatenate([electrodes, pdc[:, None]], axis=1).astype(np.float64)
        if self._rest is None:
            self._rest = c.copy()
        out = self._rest + self.gain * (c - self._rest) + self.offset_counts
        out = np.clip(np.rint(out), 0, ADC_MAX_COUNTS).astype(np.int64)
        return out[:, :-1], out[:, -1]

    def stamp(self, t_s: float) -> float:
        """The driver's timestamp of a frame sampled at ``t_s``: a little late, never early."""
        sd = self.spec.frame_jitter_s
        if sd == 0.0:
            return t_s
        # Whole nanoseconds, as ROS stamps are: a recording then gives back the same stamps.
        return round(t_s + min(abs(float(self._rng.normal(0.0, sd))), _MAX_DELAY_S), 9)
