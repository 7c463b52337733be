"""The writing interface: a tee feeds every sink the same calls; pacing holds frames back to
their timestamps (on a fake clock, so the waits are exact)."""

from __future__ import annotations

import numpy as np
import pytest

from letgo.core.frames import SensorFrame
from letgo.io.sinks import Paced, Tee


class Calls:
    """A sink that notes what it is given."""

    def __init__(self) -> None:
        self.calls: list[tuple] = []

    def write_frame(self, frame: SensorFrame) -> None:
        self.calls.append(("frame", frame.timestamp_s))

    def write_step(self, result, classes) -> None:
        self.calls.append(("step", result, tuple(classes)))

    def write_wrench(self, topic, t_s, force_N, torque_Nm, frame_id) -> None:
        self.calls.append(("wrench", topic, t_s, tuple(force_N), tuple(torque_Nm), frame_id))

    def write_decision(self, t_s, posterior, classes, direction, event, released, load, fault=None):
        self.calls.append(("decision", t_s, posterior, direction, event, released, load, fault))

    def update_metadata(self, metadata) -> None:
        self.calls.append(("metadata", dict(metadata)))


def frame(t_s: float) -> SensorFrame:
    return SensorFrame.from_arrays(t_s, np.zeros(3), np.zeros((3, 19)), np.zeros(15))


def test_tee_gives_every_sink_every_call() -> None:
    a, b = Calls(), Calls()
    tee = Tee(a, b)
    tee.write_frame(frame(0.5))
    tee.write_step("r", ["back"])
    tee.write_wrench("/w", 0.5, (1, 2, 3), (4, 5, 6), "world")
    tee.write_decision(0.5, [1.0], ["back"], "back", True, False, 0.2, "x")
    tee.update_metadata({"label": "back"})
    assert a.calls == b.calls and len(a.calls) == 5
    assert a.calls[3] == ("decision", 0.5, [1.0], "back", True, False, 0.2, "x")


def test_paced_waits_for_each_frames_time() -> None:
    now = [100.0]
    waits: list[float] = []

    def sleep(s: float) -> None:
        waits.append(s)
        now[0] += s

    sink = Calls()
    paced = Paced(sink, speed=2.0, clock=lambda: now[0], sleep=sleep)
    paced.write_frame(frame(-6.0))  # the first frame starts the clock: no wait
    paced.write_wrench("/w", -6.0, (0, 0, 0), (0, 0, 0), "w")  # passes at once
    paced.write_frame(frame(-5.0))  # 1 s later at twice real time: 0.5 s
    now[0] += 0.2  # the loop spent 0.2 s elsewhere: 0.3 s left of the next 0.5 s
    paced.write_frame(frame(-4.0))
    now[0] += 2.0  # late: no wait at all
    paced.write_frame(frame(-3.0))
    assert waits == pytest.approx([0.5, 0.3])
    assert [c[0] for c in sink.calls] == ["frame", "wrench", "frame", "frame", "frame"]
    with pytest.raises(ValueError, match="positive"):
        Paced(sink, speed=0.0)
