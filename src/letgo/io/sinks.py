"""Where letgo's messages go: one writing interface for every destination.

:class:`Sink` is the interface a loop feeds (the simulator, a replay, a ROS node): raw frames,
core steps, wrenches, decisions, metadata. :class:`EncodingSink` implements it once over
:class:`letgo.io.messages.MessageEncoder`, so that the recording writer
(:class:`letgo.io.recording.RecordingWriter`) and the live view (:class:`letgo.io.live.LiveView`)
publish byte-identical messages and differ only in where the bytes go. :class:`Tee` feeds
several sinks from one loop; :class:`Paced` holds a sink's frames back to their timestamps.

Layer: above the core. Imports :mod:`letgo.io.messages` and :mod:`letgo.core.frames`.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from types import TracebackType
from typing import TYPE_CHECKING, Any, Protocol, Self

import numpy as np
from numpy.typing import NDArray

from letgo.io.messages import DEFAULT_TIME_BASE_NS, Encoded, MessageEncoder

if TYPE_CHECKING:
    from letgo.core.controller import StepResult
    from letgo.core.frames import SensorFrame

Vector = Sequence[float] | NDArray[np.float64]


class Sink(Protocol):
    """What a loop writes to: a recording, a live view, both (:class:`Tee`)."""

    def write_frame(self, frame: SensorFrame) -> None:
        """One raw frame: ``/rh/tactile`` and ``/joint_states``."""
        ...

    def write_step(self, result: StepResult, classes: Sequence[str]) -> None:
        """One core step: its decision, posterior and per-finger contact forces."""
        ...

    def write_wrench(
        self, topic: str, t_s: float, force_N: Vector, torque_Nm: Vector, frame_id: str
    ) -> None:
        """A ``geometry_msgs/msg/WrenchStamped`` on ``topic``."""
        ...

    def write_decision(
        self,
        t_s: float,
        posterior: Vector | None,
        classes: Sequence[str],
        direction: str | None,
        event: bool,
        released: bool,
        load_change: float,
        fault: str | None = None,
    ) -> None:
        """A decision (and its posterior, if any) without a :class:`StepResult`."""
        ...

    def update_metadata(self, metadata: Mapping[str, Any]) -> None:
        """Labels and settings of the trial (JSON-able values)."""
        ...


class EncodingSink:
    """:class:`Sink` over one :class:`~letgo.io.messages.MessageEncoder`; a subclass delivers the
    encoded messages (:meth:`_emit`), keeps the metadata and closes (a context manager).

    Args:
        time_base_ns: ROS time of ``timestamp_s = 0`` (``docs/recordings.md``, time base).
    """

    def __init__(self, time_base_ns: int = DEFAULT_TIME_BASE_NS) -> None:
        self._encoder = MessageEncoder(time_base_ns)

    @property
    def time_base_ns(self) -> int:
        """ROS time (ns) of ``timestamp_s = 0``."""
        return self._encoder.time_base_ns

    def _emit(self, messages: Iterable[Encoded]) -> None:
        """Deliver encoded messages, in order."""
        raise NotImplementedError

    def _check_open(self) -> None:
        """Raise if the sink can take no more messages."""

    def _on_frame(self) -> None:
        """Called before each frame's messages are delivered (the recording closes chunks)."""

    def write_frame(self, frame: SensorFrame) -> None:
        """``/rh/tactile`` and ``/joint_states`` for one frame, both stamped with its time."""
        self._check_open()
        messages = self._encoder.frame(frame)
        self._on_frame()
        self._emit(messages)

    def write_wrench(
        self, topic: str, t_s: float, force_N: Vector, torque_Nm: Vector, frame_id: str
    ) -> None:
        """A ``geometry_msgs/msg/WrenchStamped`` on ``topic`` (e.g.
        :data:`~letgo.io.messages.RECEIVER_WRENCH_TOPIC`); ``force_N`` and ``torque_Nm`` have 3
        components."""
        self._check_open()
        self._emit((self._encoder.wrench(topic, t_s, force_N, torque_Nm, frame_id),))

    def write_decision(
        self,
        t_s: float,
        posterior: Vector | None,
        classes: Sequence[str],
        direction: str | None,
        event: bool,
        released: bool,
        load_change: float,
        fault: str | None = None,
    ) -> None:
        """``/letgo/decision``; ``posterior`` (None without a model) has one value per class."""
        self._check_open()
        self._emit(
            self._encoder.decision(
                t_s, posterior, classes, direction, event, released, load_change, fault
            )
        )

    def write_step(self, result: StepResult, classes: Sequence[str]) -> None:
        """One core step: its decision, and each finger's estimated force (in its fingertip
        frame, ``StepResult.tip_force_E_N``) on ``/letgo/contact_force/<finger>``."""
        self._check_open()
        self._emit(self._encoder.step(result, classes))

    def update_metadata(self, metadata: Mapping[str, Any]) -> None:
        """Add or replace metadata entries."""
        raise NotImplementedError

    def close(self) -> None:
        """Deliver what is pending and release the destination; idempotent."""
        raise NotImplementedError

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()


class Tee:
    """One :class:`Sink` that writes everything to each of ``sinks`` in turn (e.g. a
    recording and a live view). It owns none of them: close them yourself."""

    def __init__(self, *sinks: Sink) -> None:
        self.sinks = sinks

    def write_frame(self, frame: SensorFrame) -> None:
        for s in self.sinks:
            s.write_frame(frame)

    def write_step(self, result: StepResult, classes: Sequence[str]) -> None:
        for s in self.sinks:
            s.write_step(result, classes)

    def write_wrench(
        self, topic: str, t_s: float, force_N: Vector, torque_Nm: Vector, frame_id: str
    ) -> None:
        for s in self.sinks:
            s.write_wrench(topic, t_s, force_N, torque_Nm, frame_id)

    def write_decision(
        self,
        t_s: float,
        posterior: Vector | None,
        classes: Sequence[str],
        direction: str | None,
        event: bool,
        released: bool,
        load_change: float,
        fault: str | None = None,
    ) -> None:
        args = (t_s, posterior, classes, direction, event, released, load_change, fault)
        for s in self.sinks:
            s.write_decision(*args)

    def update_metadata(self, metadata: Mapping[str, Any]) -> None:
        for s in self.sinks:
            s.update_metadata(metadata)


class Paced(Tee):
    """A :class:`Sink` that holds each frame back until its timestamp, at ``speed`` times real
    time, counted from the first frame; everything else passes at once (write it after its
    frame). For streaming a recording as it was recorded.

    Args:
        sink: where the messages go.
        speed: playback speed (2 = twice as fast); must be positive.
        clock: monotonic seconds; sleep: waits that many seconds (both replaceable for tests).
    """

    def __init__(
        self,
        sink: Sink,
        speed: float = 1.0,
        clock: Callable[[], float] = time.monotonic,
        sleep: Callable[[float], None] = time.sleep,
    ) -> None:
        if not speed > 0:
            raise ValueError(f"speed must be positive, got {speed}")
        super().__init__(sink)
        self.speed = float(speed)
        self._clock = clock
        self._sleep = sleep
        self._start: tuple[float, float] | None = None  # (first frame's t_s, its clock time)

    def write_frame(self, frame: SensorFrame) -> None:
        if self._start is None:
            self._start = (frame.timestamp_s, self._clock())
        else:
            due = self._start[1] + (frame.timestamp_s - self._start[0]) / self.speed
            wait = due - self._clock()
            if wait > 0:
                self._sleep(wait)
        super().write_frame(frame)
