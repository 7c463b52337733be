"""``--foxglove`` on ``letgo replay`` and ``letgo simulate``: a client on a loopback port sees
the replay at the recorded timing (sped up) and the simulation as it runs. Bounded in time;
each command stops its server when it ends."""

from __future__ import annotations

import asyncio
import json
import socket
import struct
import threading
import time
from pathlib import Path

import pytest

from letgo.cli import main
from letgo.io.recording import read_recording
from test_live import connect_when_up

websockets = pytest.importorskip("websockets")

MODEL = Path(__file__).resolve().parents[1] / "docs" / "results" / "model.json"
SCENARIO = """\
seed: 5
trials:
  - object: {shape: cube, mass: 0.05}
    perturbations:
      - {kind: pull, direction: back, magnitude: 3.0, onset: 0.4, duration: 1.5, rise: 0.5}
"""
_HEAD = struct.Struct("<BIQ")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def watch(port: int, topics: list[str], until: float) -> dict[str, list[tuple[float, int]]]:
    """Connect (retrying while the command starts its server), subscribe to ``topics`` and
    collect (arrival time, log time) per topic until the server closes or ``until`` passes."""

    async def run() -> dict[str, list[tuple[float, int]]]:
        ws = await connect_when_up(port, until)
        got: dict[str, list[tuple[float, int]]] = {t: [] for t in topics}
        subs: dict[int, str] = {}
        async with ws:
            try:
                while time.monotonic() < until:
                    m = await asyncio.wait_for(ws.recv(), until - time.monotonic())
                    if isinstance(m, str):
                        m = json.loads(m)
                        if m["op"] == "advertise" and not subs:
                            ids = {c["topic"]: c["id"] for c in m["channels"]}
                            subs = {k: t for k, t in enumerate(topics, 1)}
                            request = [{"id": k, "channelId": ids[t]} for k, t in subs.items()]
                            await ws.send(json.dumps({"op": "subscribe", "subscriptions": request}))
                    elif m[0] == 1:
                        _, sub, log_time = _HEAD.unpack_from(m)
                        got[subs[sub]].append((time.monotonic(), log_time))
            except (websockets.ConnectionClosed, TimeoutError):
                pass
        return got

    return asyncio.run(run())


def in_thread(argv: list[str]) -> tuple[threading.Thread, list[int]]:
    code: list[int] = []
    thread = threading.Thread(target=lambda: code.append(main(argv)), daemon=True)
    thread.start()
    return thread, code


@pytest.fixture(scope="module")
def recording(tmp_path_factory: pytest.TempPathFactory) -> Path:
    tmp = tmp_path_factory.mktemp("rec")
    (tmp / "s.yaml").write_text(SCENARIO)
    argv = ["simulate", str(tmp / "s.yaml"), "--model", str(MODEL), "--out", str(tmp / "out")]
    assert main([*argv, "--record", str(tmp)]) == 0
    return tmp / "trial-00000.mcap"


def test_replay_streams_at_the_recorded_timing(recording: Path, tmp_path: Path) -> None:
    port, speed = free_port(), 8.0
    argv = ["replay", str(recording), "--model", str(MODEL), "--out", str(tmp_path)]
    argv += ["--foxglove", "--foxglove-port", str(port), "--speed", str(speed)]
    thread, code = in_thread([*argv, "--foxglove-wait", "20"])
    got = watch(port, ["/letgo/decision", "/rh/tactile", "/receiver/wrench"], time.monotonic() + 30)
    thread.join(10)
    assert code == [0]
    rec = read_recording(recording)
    handover = [f for f in rec.frames if f.timestamp_s >= 0]
    # Everything, from the first frame on (the command waited for this subscriber).
    assert len(got["/rh/tactile"]) == len(rec.frames)
    assert len(got["/letgo/decision"]) == len(handover)
    assert len(got["/receiver/wrench"]) == len(rec.wrenches["/receiver/wrench"].t_s)
    # Paced: arrivals span the recording's duration divided by the speed.
    arrivals = [a for a, _ in got["/rh/tactile"]]
    recorded_s = rec.frames[-1].timestamp_s - rec.frames[0].timestamp_s
    span = arrivals[-1] - arrivals[0]
    # never early; late when the machine is busy (seen: over 2 s late with other jobs running)
    assert 0.9 * recorded_s / speed < span < 3 * recorded_s / speed + 5.0
    stamps = [s for _, s in got["/rh/tactile"]]
    assert stamps == sorted(stamps)  # the first: -6.1 s, stamped up to 4 ms late (hand_errors)
    assert 0 <= stamps[0] - (rec.time_base_ns + round(-6.1 * 1e9)) <= 4_000_000
    replayed = [json.loads(x) for x in (tmp_path / "decisions.jsonl").read_text().splitlines()]
    assert len(replayed) == len(handover)


def test_simulate_streams_as_it_runs(tmp_path: Path) -> None:
    port = free_port()
    (tmp_path / "s.yaml").write_text(SCENARIO)
    argv = ["simulate", str(tmp_path / "s.yaml"), "--model", str(MODEL), "--out", str(tmp_path)]
    argv += ["--foxglove", "--foxglove-port", str(port), "--foxglove-wait", "20"]
    thread, code = in_thread([*argv, "--workers", "2"])
    got = watch(port, ["/letgo/decision", "/letgo/posterior"], time.monotonic() + 60)
    thread.join(10)
    assert code == [0]
    row = json.loads((tmp_path / "results.jsonl").read_text())
    assert row["released"]
    assert len(got["/letgo/decision"]) == len(row["series"]["t"]) > 100
    assert 0 < len(got["/letgo/posterior"]) < len(got["/letgo/decision"])
    assert not any(Path(tmp_path).glob("*.mcap"))  # streaming records nothing by itself
