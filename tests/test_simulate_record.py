"""letgo simulate --record: one MCAP per trial, read by two independent ROS 2 readers (rosbags,
mcap-ros2-support) with every channel the issue asks for, and contents that agree with the
simulation's own results."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader

from letgo.cli import main
from letgo.io import messages as msgs
from letgo.io.recording import read_recording

MODEL = Path(__file__).resolve().parents[1] / "docs" / "results" / "model.json"
"""The campaign's model (docs/results): trained on simulated cube trials."""

SCENARIO = """\
seed: 4
trials:
  - name: pull back
    object: {shape: cube, mass: 0.05}
    perturbations:
      - {kind: pull, direction: back, magnitude: 3.0, onset: 0.4, duration: 1.5, rise: 0.5}
  - name: twist, kept
    object: {shape: cube, mass: 0.05}
    perturbations:
      - {kind: torque, axis: pitch, magnitude: 0.02, onset: 0.3, duration: 0.8}
"""

CHANNELS = {
    "/rh/tactile": "sr_robot_msgs/msg/BiotacAll",
    "/joint_states": "sensor_msgs/msg/JointState",
    "/letgo/decision": "letgo/msg/Decision",
    "/letgo/posterior": "letgo/msg/Posterior",
    "/letgo/contact_force/TH": "geometry_msgs/msg/WrenchStamped",
    "/letgo/contact_force/FF": "geometry_msgs/msg/WrenchStamped",
    "/letgo/contact_force/MF": "geometry_msgs/msg/WrenchStamped",
    "/receiver/wrench": "geometry_msgs/msg/WrenchStamped",
}


@pytest.fixture(scope="module")
def simulated(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list[dict], tuple]:
    tmp = tmp_path_factory.mktemp("sim")
    (tmp / "s.yaml").write_text(SCENARIO)
    rec_dir = tmp / "rec"
    argv = ["simulate", str(tmp / "s.yaml"), "--model", str(MODEL)]
    argv += ["--out", str(tmp / "out"), "--record", str(rec_dir), "--workers", "2"]
    assert main(argv) == 0
    rows = [json.loads(x) for x in (tmp / "out" / "results.jsonl").read_text().splitlines()]
    return rec_dir, rows, tuple(json.loads(MODEL.read_text())["classes"])


def test_one_recording_per_trial_in_letgos_format(simulated: tuple) -> None:
    rec_dir, rows, classes = simulated
    files = sorted(rec_dir.glob("*.mcap"))
    assert [f.name for f in files] == ["trial-00000.mcap", "trial-00001.mcap"]
    assert rows[0]["released"] and not rows[1]["released"]  # the scenario does what it says
    for path, row in zip(files, rows, strict=True):
        r = read_recording(path)
        assert not r.truncated and r.format_version == 2
        assert r.metadata["trial_index"] == row["trial"]
        assert r.metadata["released"] is row["released"]
        handover = [f for f in r.frames if f.timestamp_s >= 0]
        assert len(r.decisions) == len(handover) > 100
        # The posterior exists from the first load-force event on, on its own channel.
        first = next(k for k, d in enumerate(r.decisions) if d.event)
        assert all(d.posterior is None for d in r.decisions[:first])
        assert all(d.classes == classes and d.posterior for d in r.decisions[first:])
        released = [d.t_s for d in r.decisions if d.released]
        if row["released"]:
            assert released[0] == pytest.approx(row["release_time"], abs=1e-9)
        else:
            assert released == []


def test_rosbags_anyreader_reads_every_channel(simulated: tuple) -> None:
    highlevel = pytest.importorskip("rosbags.highlevel")
    rec_dir, _rows, classes = simulated
    path = rec_dir / "trial-00000.mcap"
    with highlevel.AnyReader([path]) as reader:
        assert {c.topic: c.msgtype for c in reader.connections} == CHANNELS
        by_topic: dict[str, list] = {t: [] for t in CHANNELS}
        for c, _, raw in reader.messages():
            by_topic[c.topic].append(reader.deserialize(raw, c.msgtype))
    n = len(by_topic["/letgo/decision"])
    assert len(by_topic["/rh/tactile"]) == len(by_topic["/joint_states"]) > n > 100
    for topic in CHANNELS:
        if topic.startswith(("/letgo/contact", "/receiver")):
            assert len(by_topic[topic]) == n, topic
    stamps = {(d.header.stamp.sec, d.header.stamp.nanosec) for d in by_topic["/letgo/decision"]}
    assert 0 < len(by_topic["/letgo/posterior"]) < n
    for p in by_topic["/letgo/posterior"]:
        assert tuple(p.classes) == classes and math.isclose(p.probabilities.sum(), 1.0)
        assert (p.header.stamp.sec, p.header.stamp.nanosec) in stamps
    assert by_topic["/letgo/posterior"][-1].probabilities[classes.index("back")] > 0.5
    # Each fingertip presses on the object while it holds it (a clear normal, z_E, component
    # in its BioTAC frame) and touches nothing once the hand has opened after the release.
    for j, finger in enumerate(("TH", "FF", "MF")):
        wrenches = by_topic[f"/letgo/contact_force/{finger}"]
        assert {w.header.frame_id for w in wrenches} == {msgs.FINGERTIP_FRAME_IDS[j]}
        fz = np.array([w.wrench.force.z for w in wrenches])
        assert abs(fz[0]) > 0.05 and abs(fz[-1]) < 0.01, finger
    decisions = by_topic["/letgo/decision"]
    assert decisions[-1].released and not decisions[0].released
    assert any(d.event for d in decisions) and decisions[-1].direction == "back"
    # The receiver pulls backwards (+x, towards the receiver) on the object.
    fx = [w.wrench.force.x for w in by_topic["/receiver/wrench"]]
    assert max(fx) > 2.0 and by_topic["/receiver/wrench"][0].header.frame_id == "world"


def test_mcap_ros2_decoder_reads_every_channel(simulated: tuple) -> None:
    decoder = pytest.importorskip("mcap_ros2.decoder")
    rec_dir, rows, _classes = simulated
    counts: dict[str, int] = {}
    first_release = None
    with (rec_dir / "trial-00000.mcap").open("rb") as f:
        reader = make_reader(f, decoder_factories=[decoder.DecoderFactory()])
        for schema, channel, message, msg in reader.iter_decoded_messages():
            assert (schema.encoding, channel.message_encoding) == ("ros2msg", "cdr")
            assert CHANNELS[channel.topic] == schema.name
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            stamp = msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
            assert stamp == message.log_time == message.publish_time
            if channel.topic == "/letgo/decision" and msg.released and first_release is None:
                first_release = (stamp - msgs.DEFAULT_TIME_BASE_NS) / 1e9
    assert set(counts) == set(CHANNELS)
    assert first_release == pytest.approx(rows[0]["release_time"], abs=1e-9)
