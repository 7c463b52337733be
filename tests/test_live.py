"""The live view for real: a Foxglove websocket server on a free loopback port, a websocket
client speaking ``foxglove.sdk.v1`` (the `websockets` library, not the SDK), the advertised
channels and schemas, and subscribed messages decoded (CDR, by mcap-ros2-support from the
advertised schema) back to the values logged. Bounded in time; the server is stopped at the
end."""

from __future__ import annotations

import asyncio
import json
import struct
import time
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from typing import Any

import numpy as np
import pytest
from mcap.records import Schema

from letgo.core.frames import SensorFrame
from letgo.io import messages as msgs
from letgo.io.live import LiveView
from letgo.io.sinks import Tee

websockets = pytest.importorskip("websockets")
decoder = pytest.importorskip("mcap_ros2.decoder")

CLASSES = ("back", "front", "up", "down", "joint_grasp", "relax")
TIMEOUT_S = 5.0
_MESSAGE_HEAD = struct.Struct("<BIQ")  # opcode 1, subscription id, log time (ns)


def frame(k: int) -> SensorFrame:
    pdc = 1000.0 + np.array([k % 97, k % 89, k % 83])
    el = 2500.0 + (np.arange(57).reshape(3, 19) * 7 + k) % 600
    return SensorFrame.from_arrays(round(k * 0.01 - 6.1, 9), pdc, el, np.full(15, k * 1e-3))


class Client:
    """A minimal Foxglove websocket client: server info, advertisements, subscriptions."""

    def __init__(self, ws: Any) -> None:
        self.ws = ws
        self.channels: dict[str, dict] = {}  # by topic
        self.server_info: dict = {}

    async def handshake(self, n_topics: int) -> None:
        while len(self.channels) < n_topics:
            message = json.loads(await asyncio.wait_for(self.ws.recv(), TIMEOUT_S))
            if message["op"] == "serverInfo":
                self.server_info = message
            elif message["op"] == "advertise":
                self.channels.update({c["topic"]: c for c in message["channels"]})

    async def subscribe(self, topics: list[str]) -> dict[int, str]:
        subs = {k + 1: t for k, t in enumerate(topics)}
        request = [{"id": k, "channelId": self.channels[t]["id"]} for k, t in subs.items()]
        await self.ws.send(json.dumps({"op": "subscribe", "subscriptions": request}))
        return subs

    def decode(self, topic: str, data: bytes) -> Any:
        c = self.channels[topic]
        schema = Schema(id=c["id"], name=c["schemaName"], encoding=c["schemaEncoding"],
                        data=c["schema"].encode())  # fmt: skip
        return decoder.DecoderFactory().decoder_for(c["encoding"], schema)(data)

    async def binary(self) -> tuple[int, int, bytes]:
        """The next message: subscription id, log time, payload (control messages skipped)."""
        while True:
            message = await asyncio.wait_for(self.ws.recv(), TIMEOUT_S)
            if isinstance(message, bytes) and message[0] == 1:
                _, sub, log_time = _MESSAGE_HEAD.unpack_from(message)
                return sub, log_time, message[_MESSAGE_HEAD.size :]


async def connect_when_up(port: int, until: float, what: str = "the live view") -> Any:
    """A ``foxglove.sdk.v1`` websocket to 127.0.0.1:``port``, retried while a server starts
    (``until``: a ``time.monotonic()`` deadline)."""
    while True:
        try:
            return await websockets.connect(
                f"ws://127.0.0.1:{port}", subprotocols=["foxglove.sdk.v1"]
            )
        except OSError:
            assert time.monotonic() < until, f"{what} never came up"
            await asyncio.sleep(0.05)


@asynccontextmanager
async def connect(view: LiveView) -> AsyncIterator[Client]:
    async with websockets.connect(view.url, subprotocols=["foxglove.sdk.v1"]) as ws:
        assert ws.subprotocol == "foxglove.sdk.v1"
        client = Client(ws)
        await client.handshake(len(msgs.TOPICS))
        yield client


async def until_subscribed(view: LiveView) -> None:
    deadline = time.monotonic() + TIMEOUT_S
    while not view.subscribed():
        assert time.monotonic() < deadline, "the subscription never reached the server"
        await asyncio.sleep(0.01)


@pytest.fixture
def view() -> Any:
    with LiveView(port=0, name="letgo test") as v:
        yield v


def test_server_listens_on_loopback_and_advertises_the_recordings_channels(view: LiveView) -> None:
    assert view.port > 0 and view.url == f"ws://127.0.0.1:{view.port}"

    async def run() -> Client:
        async with connect(view) as client:
            return client

    client = asyncio.run(run())
    assert client.server_info["name"] == "letgo test"
    assert set(client.channels) == set(msgs.TOPICS)
    for topic, msgtype in msgs.TOPICS.items():
        c = client.channels[topic]
        assert (c["schemaName"], c["schemaEncoding"], c["encoding"]) == (msgtype, "ros2msg", "cdr")
        assert c["schema"] == msgs.schema_text(msgtype)  # the recording's schema, to the byte


def test_subscribed_messages_arrive_and_decode(view: LiveView) -> None:
    f = frame(7)
    post = [0.05, 0.6, 0.1, 0.1, 0.1, 0.05]

    async def run() -> list[tuple[str, int, Any]]:
        async with connect(view) as client:
            subs = await client.subscribe(["/rh/tactile", "/letgo/posterior", "/letgo/decision"])
            await until_subscribed(view)
            view.write_frame(f)  # also /joint_states, which this client did not ask for
            view.write_decision(f.timestamp_s, post, CLASSES, "front", True, False, 0.42)
            got = []
            for _ in range(3):
                sub, log_time, data = await client.binary()
                got.append((subs[sub], log_time, client.decode(subs[sub], data)))
            return got

    got = asyncio.run(run())
    assert [topic for topic, _, _ in got] == ["/rh/tactile", "/letgo/decision", "/letgo/posterior"]
    stamp = msgs.DEFAULT_TIME_BASE_NS + round(f.timestamp_s * 1e9)
    for _, log_time, msg in got:
        assert log_time == stamp == msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
    tactile, decision, posterior = (m for _, _, m in got)
    assert tactile.tactiles[4].pdc == f.pdc_counts[0]  # TH in the Shadow driver's slot 4
    assert list(tactile.tactiles[1].electrodes) == f.electrodes_counts[2].tolist()  # MF
    assert decision.direction == "front" and decision.event and not decision.released
    assert decision.load_change == 0.42 and decision.fault == ""
    assert list(posterior.classes) == list(CLASSES) and list(posterior.probabilities) == post


def test_the_live_view_sends_the_recordings_bytes(view: LiveView, tmp_path: Any) -> None:
    """A tee feeds a recording and the live view: the same messages, byte for byte."""
    from mcap.reader import make_reader

    from letgo.io.recording import RecordingWriter

    path = tmp_path / "tee.mcap"
    topics = ["/rh/tactile", "/joint_states", "/receiver/wrench"]

    async def run() -> list[tuple[str, int, bytes]]:
        async with connect(view) as client:
            subs = await client.subscribe(topics)
            await until_subscribed(view)
            with RecordingWriter(path) as writer:
                tee = Tee(writer, view)
                for k in range(5):
                    tee.write_frame(frame(k))
                    tee.write_wrench("/receiver/wrench", frame(k).timestamp_s, (k, 0, 1),
                                     (0, 0, 0), "world")  # fmt: skip
            out = []
            for _ in range(15):
                sub, log_time, data = await client.binary()
                out.append((subs[sub], log_time, data))
            return out

    streamed = asyncio.run(run())
    with path.open("rb") as fh:
        recorded = [(c.topic, m.log_time, m.data) for _, c, m in make_reader(fh).iter_messages()]
    assert streamed == recorded


def test_new_session_and_close(view: LiveView) -> None:
    async def run() -> tuple[str, str]:
        async with connect(view) as client:
            first = client.server_info["sessionId"]
            view.new_session()
            while True:
                message = await asyncio.wait_for(client.ws.recv(), TIMEOUT_S)
                if isinstance(message, str) and json.loads(message)["op"] == "serverInfo":
                    return first, json.loads(message)["sessionId"]

    first, second = asyncio.run(run())
    assert first != second
    view.close()
    with pytest.raises(RuntimeError, match="closed"):
        view.write_frame(frame(0))


def test_streaming_rate(view: LiveView) -> None:
    """Frames with a full core step's messages, logged as fast as they come, to one
    subscribed client: the rate must leave a wide margin over real time (100 Hz frames,
    8 messages each)."""
    n_frames = 400
    decision_args = ([0.2] * 6, CLASSES, "back", False, False, 1.0)

    async def run() -> tuple[float, float, int]:
        async with connect(view) as client:
            await client.subscribe(list(msgs.TOPICS))
            await until_subscribed(view)
            t0 = time.perf_counter()
            for k in range(n_frames):
                f = frame(k)
                view.write_frame(f)
                view.write_decision(f.timestamp_s, *decision_args)
                for finger in ("TH", "FF", "MF"):
                    view.write_wrench(msgs.contact_force_topic(finger), f.timestamp_s,
                                      (0.1, 0, -1), (0, 0, 0), "x")  # fmt: skip
                view.write_wrench("/receiver/wrench", f.timestamp_s, (1, 2, 3), (0, 0, 0), "w")
                if k % 20 == 0:
                    await asyncio.sleep(0)  # let the client read as a viewer would
            logging = time.perf_counter() - t0
            received = 0
            while received < 8 * n_frames:
                try:
                    await asyncio.wait_for(client.binary(), 1.0)
                except TimeoutError:
                    break  # the server drops the oldest messages of a client that lags
                received += 1
            return logging, time.perf_counter() - t0, received

    logging, wall, received = asyncio.run(run())
    sent = 8 * n_frames
    assert view.messages_logged == sent
    rate = received / wall
    print(f"\nlive view: {sent} messages logged in {logging:.3f} s, {received} received by "
          f"{wall:.3f} s ({rate:.0f} messages/s received)")  # fmt: skip
    # Real time is 800 messages/s (100 Hz, 8 each); measured 5,000-10,000 (less on a busy
    # machine). Only falling behind real time fails: a 10x regression, never machine load.
    assert received >= 0.9 * sent and rate > 800
