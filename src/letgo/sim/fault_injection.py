"""Faults a real hand has, injected between the simulated hand and the core.

A trial's ``faults`` (:class:`letgo.sim.scenario.Fault`, schema in ``docs/scenarios.md``)
change the frames the core is given, never the simulation: the hand, the object and the
receiver go on as they would, and the core has to notice from the frames alone.

* ``nan``: the finger's electrodes and PDC read NaN;
* ``frozen``: the finger's 20 channels repeat their last values from before the onset;
* ``saturated``: the finger's electrodes read 4095;
* ``electrode_zero``: one electrode of the finger, E10 (:data:`ZERO_ELECTRODE`), reads 0: a
  dead electrode, or a press held at the rail, which the core takes for an overload until
  ``ControllerConfig.max_overload_s`` and for a fault after it;
* ``dropout``: no frames at all (the hand's last efforts stay applied, as on a real hand
  whose driver stops streaming, until the driver's watchdog latches ``SENSOR_LOST`` after
  ``SimConfig.sensor_timeout_s`` and commands the fault hold, as the ROS node does:
  :func:`letgo.sim.handover.run_trial`);
* ``clock_jump``: every timestamp (the frame's and its joint state's) shifted by ``value`` s;
* ``joints_stale``: the joint angles, and their time, stop updating;
* ``joint_offset``: one joint reads ``value`` rad off.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np

from letgo.core.frames import ADC_MAX_COUNTS, FINGERS, JOINT_NAMES, SensorFrame
from letgo.sim.scenario import SENSOR_FAULTS, Fault

ZERO_ELECTRODE = 9
"""The electrode an ``electrode_zero`` fault puts at 0 (E10, index 9): a pad electrode that the
simulated thumb's bumps drove to the rail."""


class FaultInjector:
    """Applies a trial's faults to each frame of its handover phase, in time order."""

    def __init__(self, faults: Sequence[Fault]) -> None:
        self.faults = tuple(faults)
        self._held: dict[int, SensorFrame] = {}  # per fault: the frame from before its onset
        self._last: SensorFrame | None = None

    def apply(self, t_s: float, frame: SensorFrame) -> SensorFrame | None:
        """The frame the core gets at trial time ``t_s`` (None: a dropout, no frame)."""
        clean = frame
        out = frame
        for k, f in enumerate(self.faults):
            if not f.active(t_s):
                continue
            if f.kind == "dropout":
                out = None
                break
            if f.kind in ("frozen", "joints_stale") and k not in self._held:
                self._held[k] = self._last if self._last is not None else clean
            out = _apply(f, out, self._held.get(k))
        self._last = clean
        return out


def _apply(f: Fault, frame: SensorFrame, held: SensorFrame | None) -> SensorFrame:
    el, pdc = frame.electrodes_counts, frame.pdc_counts
    if f.kind in SENSOR_FAULTS:
        j = FINGERS.index(f.finger)  # type: ignore[arg-type]
        el, pdc = el.copy(), pdc.copy()
        if f.kind == "nan":
            el[j], pdc[j] = math.nan, math.nan
        elif f.kind == "saturated":
            el[j] = ADC_MAX_COUNTS
        elif f.kind == "electrode_zero":
            el[j, ZERO_ELECTRODE] = 0.0
        else:
            assert held is not None
            el[j], pdc[j] = held.electrodes_counts[j], held.pdc_counts[j]
        return dataclasses.replace(frame, electrodes_counts=el, pdc_counts=pdc)
    if f.kind == "clock_jump":
        assert f.value is not None
        tj = frame.joint_timestamp_s
        return dataclasses.replace(
            frame,
            timestamp_s=frame.timestamp_s + f.value,
            joint_timestamp_s=None if tj is None else tj + f.value,
        )
    if f.kind == "joints_stale":
        assert held is not None
        return dataclasses.replace(
            frame,
            joint_positions_rad=held.joint_positions_rad.copy(),
            joint_timestamp_s=held.joint_timestamp_s,
        )
    assert f.kind == "joint_offset" and f.value is not None
    q = np.array(frame.joint_positions_rad)
    q[JOINT_NAMES.index(f.joint)] += f.value  # type: ignore[arg-type]
    return dataclasses.replace(frame, joint_positions_rad=q)
