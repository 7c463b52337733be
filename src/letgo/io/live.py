"""The live view: letgo's messages streamed to Foxglove as they are made.

:class:`LiveView` starts a Foxglove websocket server (``foxglove-sdk``; clients speak the
``foxglove.sdk.v1`` subprotocol) on 127.0.0.1 and streams the channels of a recording, with the
same ROS 2 schemas (``ros2msg``) and CDR bytes (``cdr``): it is a
:class:`letgo.io.sinks.Sink` over the same :class:`letgo.io.messages.MessageEncoder` as
:class:`letgo.io.recording.RecordingWriter`, so a loop that records can stream too
(:class:`letgo.io.sinks.Tee`). Each message's log time is its ROS stamp. It knows nothing of
the simulator: ``letgo simulate``, ``letgo replay`` and a ROS node feed it alike.

The server listens on the loopback interface only; view it from another machine through an SSH
tunnel (``ssh -L 8765:127.0.0.1:8765 host``) rather than by opening the port.

Layer: above the core. Imports :mod:`letgo.io.messages` and :mod:`letgo.io.sinks`.
"""

from __future__ import annotations

import time
from collections.abc import Iterable, Mapping
from typing import Any, Final

import foxglove

from letgo.io.messages import DEFAULT_TIME_BASE_NS, TOPICS, Encoded, schema_text
from letgo.io.sinks import EncodingSink

HOST: Final = "127.0.0.1"
"""The only interface the server listens on."""
DEFAULT_PORT: Final = 8765
"""Foxglove's default websocket port."""


class LiveView(EncodingSink):
    """A Foxglove websocket server streaming letgo's channels (a context manager; :meth:`close`
    stops it).

    Args:
        port: TCP port on 127.0.0.1; 0 takes a free one (:attr:`port` says which).
        time_base_ns: ROS time of ``timestamp_s = 0`` (as for a recording; a ROS node passes 0
            and stamps with the ROS clock).
        name: the server's name, shown by Foxglove.

    Every topic of :data:`letgo.io.messages.TOPICS` is advertised from the start, so a viewer
    sees them all before the first message; ``write_wrench`` on another topic advertises it
    on first use. Metadata (:meth:`update_metadata`) is kept in :attr:`metadata`, not streamed:
    the live protocol has no place for it.
    """

    def __init__(
        self,
        port: int = DEFAULT_PORT,
        *,
        time_base_ns: int = DEFAULT_TIME_BASE_NS,
        name: str = "letgo",
    ) -> None:
        super().__init__(time_base_ns)
        # A context of its own: the channels reach this server only, not the SDK's global sinks.
        self._context = foxglove.Context()
        self._server = foxglove.start_server(name=name, host=HOST, port=port, context=self._context)
        self._channels: dict[str, tuple[foxglove.Channel, str]] = {}
        self._closed = False
        self.metadata: dict[str, Any] = {}
        self.messages_logged = 0
        """Messages handed to the server so far (whether or not a client subscribed)."""
        for topic, msgtype in TOPICS.items():
            self._channel(topic, msgtype)

    @property
    def port(self) -> int:
        """The port the server listens on (the one taken when asked for 0)."""
        return self._server.port

    @property
    def url(self) -> str:
        """What to give Foxglove's *Open connection → Foxglove WebSocket*."""
        return f"ws://{HOST}:{self.port}"

    def _channel(self, topic: str, msgtype: str) -> foxglove.Channel:
        known = self._channels.get(topic)
        if known is not None:
            if known[1] != msgtype:
                raise ValueError(f"{topic} already carries {known[1]}, not {msgtype}")
            return known[0]
        schema = foxglove.Schema(
            name=msgtype, encoding="ros2msg", data=schema_text(msgtype).encode()
        )
        channel = foxglove.Channel(
            topic, schema=schema, message_encoding="cdr", context=self._context
        )
        self._channels[topic] = (channel, msgtype)
        return channel

    def _emit(self, messages: Iterable[Encoded]) -> None:
        for m in messages:
            self._channel(m.topic, m.msgtype).log(m.data, log_time=m.stamp_ns)
            self.messages_logged += 1

    def _check_open(self) -> None:
        if self._closed:
            raise RuntimeError("the live view is closed")

    def update_metadata(self, metadata: Mapping[str, Any]) -> None:
        """Keep ``metadata`` (entries added or replaced) in :attr:`metadata`."""
        self.metadata.update(metadata)

    def subscribed(self) -> bool:
        """Whether some client subscribes to some channel now."""
        return any(channel.has_sinks() for channel, _ in self._channels.values())

    def wait_for_subscriber(
        self, timeout_s: float, poll_s: float = 0.05, settle_s: float = 0.25
    ) -> bool:
        """Wait up to ``timeout_s`` for a client to subscribe (so that a stream about to start
        is seen from its first message); return whether one did. Then wait ``settle_s`` more:
        a client subscribes to several channels at once, and the server registers them one by
        one (a stream started on the first lost the first message of another channel)."""
        deadline = time.monotonic() + timeout_s
        while not self.subscribed():
            if time.monotonic() >= deadline:
                return False
            time.sleep(poll_s)
        time.sleep(settle_s)
        return True

    def new_session(self) -> None:
        """Tell the clients that a new stream begins (Foxglove drops what it has shown): for a
        new trial whose clock starts over."""
        self._check_open()
        self._server.clear_session()

    def close(self) -> None:
        """Stop the server (clients are disconnected)."""
        if self._closed:
            return
        self._closed = True
        if self.subscribed():  # the server sends asynchronously: let the last messages go out
            time.sleep(0.25)
        for channel, _ in self._channels.values():
            channel.close()
        self._server.stop()
