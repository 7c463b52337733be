"""letgo's recording format (one MCAP per trial, ROS 2 CDR): round trips, independent readers,
the real Shadow hand's BioTAC layout, truncation and crash recovery, refusals."""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import textwrap
import time
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap.writer import Writer

from conftest import REAL_DATA, grasp_frames, perturbation_frames, rest_frames
from letgo.core.frames import SensorFrame
from letgo.io import messages as msgs
from letgo.io import recording as rec
from letgo.io.messages import MessageError
from letgo.io.recording import (
    RecordingError,
    RecordingWriter,
    TruncatedRecordingWarning,
    read_recording,
)

SHADOW_BAGS = REAL_DATA / "shadow_biotac_bags"
CLASSES = ("back", "front", "up", "down", "joint_grasp")

BIOTAC_ROS1_MD5 = "5c3a5147c01f3b197dcc35a05634125f"
"""md5 of ``sr_robot_msgs/Biotac`` in the public Shadow hand bags (rosbags, ROS 1)."""
BIOTAC_ALL_ROS1_MD5 = "0022d8afb0897596a0c41f523836ee37"
"""md5 of ``sr_robot_msgs/BiotacAll`` (with the ROS 1 Header) in the same bags."""


def adc(frames: list[SensorFrame]) -> list[SensorFrame]:
    """Synthetic frames as a 12-bit ADC and a ROS clock deliver them: integer counts,
    nanosecond timestamps (the simulator does the same)."""
    return [
        SensorFrame.from_arrays(
            round(f.timestamp_s, 9),
            np.rint(f.pdc_counts),
            np.rint(f.electrodes_counts),
            f.joint_positions_rad,
        )
        for f in frames
    ]


def trial_frames(seed: int = 0) -> list[SensorFrame]:
    """Tare, grasp and a backward push: 360 frames from t = -1.5 s."""
    rng = np.random.default_rng(seed)
    frames = rest_frames(-1.5, 0.5, rng) + grasp_frames(-1.0, 1.0, rng)
    frames += perturbation_frames(0.0, "back", rng, 0.6, 0.6) + grasp_frames(1.2, 0.9, rng)
    return adc(frames)


def assert_frames_equal(got: list[SensorFrame], want: list[SensorFrame]) -> None:
    assert len(got) == len(want)
    for a, b in zip(got, want, strict=True):
        assert a.timestamp_s == b.timestamp_s
        np.testing.assert_array_equal(a.pdc_counts, b.pdc_counts)
        np.testing.assert_array_equal(a.electrodes_counts, b.electrodes_counts)
        np.testing.assert_array_equal(a.joint_positions_rad, b.joint_positions_rad)
        assert a.pdc_counts.dtype == a.electrodes_counts.dtype == np.float64


def write(path: Path, frames: list[SensorFrame], metadata: dict | None = None, **kw) -> Path:
    with RecordingWriter(path, metadata or {"label": "back"}, **kw) as w:
        for f in frames:
            w.write_frame(f)
    return path


@pytest.fixture(scope="module")
def frames() -> list[SensorFrame]:
    return trial_frames()


@pytest.fixture(scope="module")
def full_recording(tmp_path_factory: pytest.TempPathFactory, frames: list[SensorFrame]) -> Path:
    """Frames, decisions (with and without a posterior), contact forces, receiver wrench."""
    path = tmp_path_factory.mktemp("rec") / "trial.mcap"
    with RecordingWriter(path, {"label": "back", "seed": 3}) as w:
        for k, f in enumerate(frames):
            w.write_frame(f)
            t = f.timestamp_s
            if k % 2:
                w.write_decision(
                    t, [0.1, 0.2, 0.3, 0.25, 0.15], CLASSES, "back", k % 3 == 0, k > 300, 0.5 * k
                )
            else:
                w.write_decision(t, None, (), None, False, False, math.nan, "frozen TH")
            w.write_wrench(msgs.RECEIVER_WRENCH_TOPIC, t, [k, 2.0, 3.0], [0.1, 0.2, k], "world")
    return path


# -- round trips ---------------------------------------------------------------------------------


def test_frames_round_trip_exactly(tmp_path: Path, frames: list[SensorFrame]) -> None:
    assert len(frames) == 360 and frames[0].timestamp_s < 0
    r = read_recording(write(tmp_path / "a.mcap", frames))
    assert_frames_equal(r.frames, frames)
    assert not r.truncated and r.truncation_reason is None and r.aborted is None
    assert r.time_base_ns == msgs.DEFAULT_TIME_BASE_NS


def test_timestamps_are_kept_to_the_nanosecond(tmp_path: Path, frames: list[SensorFrame]) -> None:
    odd = [
        SensorFrame(
            f.timestamp_s + 1e-12 * k, f.pdc_counts, f.electrodes_counts, f.joint_positions_rad
        )
        for k, f in enumerate(frames[:50])
    ]
    r = read_recording(write(tmp_path / "a.mcap", odd))
    for a, b in zip(r.frames, odd, strict=True):
        assert abs(a.timestamp_s - b.timestamp_s) <= 0.5e-9
        assert a.timestamp_s == round(b.timestamp_s, 9)


@pytest.mark.parametrize("compression", ["lz4", "none"])
def test_other_compressions(tmp_path: Path, frames: list[SensorFrame], compression: str) -> None:
    path = write(tmp_path / "a.mcap", frames[:60], compression=compression)
    assert_frames_equal(read_recording(path).frames, frames[:60])


def test_metadata_round_trip_and_readers_without_ros(tmp_path: Path, frames: list) -> None:
    meta = {
        "label": "back",
        "seed": np.int64(7),
        "object": {"shape": "cube", "mass": 0.06},
        "perturbations": [[0.0, 1.2]],
        "note": None,
        "ok": True,
    }
    path = tmp_path / "a.mcap"
    with RecordingWriter(path, meta) as w:
        for f in frames[:30]:
            w.write_frame(f)
        w.update_metadata({"released": True, "release_time": 1.23, "label": "back"})
    r = read_recording(path)
    want = {**meta, "seed": 7, "released": True, "release_time": 1.23}
    assert r.metadata == want
    # Plain MCAP, no ROS: the metadata records and the letgo.json attachment.
    with path.open("rb") as f:
        reader = make_reader(f)
        records = {m.name: m.metadata for m in reader.iter_metadata()}
        attachments = {a.name: a for a in reader.iter_attachments()}
    assert records["letgo.format"]["format"] == "letgo.recording"
    assert json.loads(records["letgo"]["object"]) == meta["object"]
    assert json.loads(records["letgo.final"]["released"]) is True
    summary = json.loads(attachments["letgo.json"].data)
    assert attachments["letgo.json"].media_type == "application/json"
    assert summary["metadata"] == want and summary["frames"] == 30
    assert summary["time_base_ns"] == msgs.DEFAULT_TIME_BASE_NS


def test_empty_recording(tmp_path: Path) -> None:
    path = tmp_path / "empty.mcap"
    with RecordingWriter(path, {"label": "none"}):
        pass
    r = read_recording(path)
    assert r.frames == [] and r.decisions == [] and r.metadata == {"label": "none"}
    assert not r.truncated


def test_metadata_must_be_json(tmp_path: Path) -> None:
    with pytest.raises(RecordingError, match=r"metadata\['bad'\] is not JSON-able"):
        RecordingWriter(tmp_path / "a.mcap", {"bad": object()})
    with pytest.raises(RecordingError, match="not JSON-able"):
        RecordingWriter(tmp_path / "b.mcap", {"nan": math.nan})


def test_decisions_and_wrenches_round_trip(full_recording: Path, frames: list) -> None:
    r = read_recording(full_recording)
    assert len(r.decisions) == len(frames)
    d1, d0 = r.decisions[1], r.decisions[0]
    assert d1.t_s == frames[1].timestamp_s and d1.classes == CLASSES
    assert d1.posterior == (0.1, 0.2, 0.3, 0.25, 0.15) and d1.direction == "back"
    assert d1.load_change == 0.5 and not d1.released and d1.fault is None
    assert d0.posterior is None and d0.classes == () and d0.direction is None
    assert math.isnan(d0.load_change) and d0.fault == "frozen TH"
    assert r.decisions[303].event and r.decisions[303].released
    w = r.wrenches[msgs.RECEIVER_WRENCH_TOPIC]
    assert w.frame_id == "world" and w.force_N.shape == (len(frames), 3)
    np.testing.assert_array_equal(w.t_s, [f.timestamp_s for f in frames])
    np.testing.assert_array_equal(w.force_N[:, 0], np.arange(len(frames)))
    np.testing.assert_array_equal(w.torque_Nm[5], [0.1, 0.2, 5.0])


def test_write_step_records_the_core_output(tmp_path: Path) -> None:
    from letgo.analysis.synthetic import train_synthetic_model
    from letgo.core.controller import HandoverController

    model, tare, calib = train_synthetic_model(seed=0, trials_per_class=2)
    ctl = HandoverController(model=model)
    ctl.tare(tare)
    ctl.calibrate(calib)
    rng = np.random.default_rng(5)
    stream = adc(perturbation_frames(6.01, "back", rng) + grasp_frames(6.81, 0.5, rng))
    path = tmp_path / "a.mcap"
    with RecordingWriter(path, {"label": "back"}) as w:
        steps = []
        for f in stream:
            steps.append(ctl.step(f))
            w.write_frame(f)
            w.write_step(steps[-1], model.classes)
    r = read_recording(path)
    assert_frames_equal(r.frames, stream)
    for d, s in zip(r.decisions, steps, strict=True):
        assert d.t_s == s.timestamp_s and d.direction == s.direction
        assert d.released == s.released and d.event == s.event
        assert d.posterior == (None if s.posterior is None else tuple(s.posterior))
        assert d.load_change == s.load_change or (
            math.isnan(d.load_change) and math.isnan(s.load_change)
        )
    assert any(s.posterior is not None for s in steps)
    for j, finger in enumerate(("TH", "FF", "MF")):
        w = r.wrenches[f"/letgo/contact_force/{finger}"]
        np.testing.assert_array_equal(w.force_N, [s.tip_force_E_N[j] for s in steps])
        assert w.frame_id == msgs.FINGERTIP_FRAME_IDS[j]


def test_counts_must_be_int16(tmp_path: Path, frames: list[SensorFrame]) -> None:
    raw = grasp_frames(0.0, 0.01, np.random.default_rng(0))[0]  # unrounded synthetic noise
    f = frames[0]
    bad = [
        (raw, "_counts must be integers"),
        (
            SensorFrame(
                0.0, np.array([1.0, math.nan, 2.0]), f.electrodes_counts, f.joint_positions_rad
            ),
            "pdc_counts must be integers",
        ),
        (
            SensorFrame(0.0, f.pdc_counts, f.electrodes_counts + 40000, f.joint_positions_rad),
            "electrodes_counts must be integers",
        ),
    ]
    with RecordingWriter(tmp_path / "a.mcap", {}) as w:
        for frame, message in bad:
            with pytest.raises(MessageError, match=message):
                w.write_frame(frame)
        with pytest.raises(MessageError, match="cannot be encoded"):
            w.write_frame(
                SensorFrame(math.inf, f.pdc_counts, f.electrodes_counts, f.joint_positions_rad)
            )


def test_exception_in_the_with_block_still_finishes_the_file(tmp_path: Path, frames: list) -> None:
    path = tmp_path / "a.mcap"
    with pytest.raises(RuntimeError), RecordingWriter(path, {"label": "x"}) as w:
        for f in frames[:40]:
            w.write_frame(f)
        raise RuntimeError("simulator blew up")
    r = read_recording(path)
    assert not r.truncated and len(r.frames) == 40
    assert r.aborted == "RuntimeError: simulator blew up"


def test_write_and_read_speed(tmp_path: Path) -> None:
    """A full trial (1,300 frames, each with a decision, a posterior and four wrenches: 10,400
    messages)."""
    base = trial_frames(1)
    stream = [
        SensorFrame(
            round(-6.1 + 0.01 * k, 9), f.pdc_counts, f.electrodes_counts, f.joint_positions_rad
        )
        for k, f in enumerate(base * 4)
    ][:1300]
    path = tmp_path / "speed.mcap"
    t0 = time.perf_counter()
    with RecordingWriter(path, {"label": "back"}) as w:
        for f in stream:
            t = f.timestamp_s
            w.write_frame(f)
            w.write_decision(t, [0.2] * 5, CLASSES, "back", False, False, 1.0)
            for j, finger in enumerate(("TH", "FF", "MF")):
                w.write_wrench(
                    msgs.contact_force_topic(finger),
                    t,
                    (0.1, 0.0, -1.0),
                    (0, 0, 0),
                    msgs.FINGERTIP_FRAME_IDS[j],
                )
            w.write_wrench(msgs.RECEIVER_WRENCH_TOPIC, t, (1, 2, 3), (0, 0, 0), "world")
    t_write = time.perf_counter() - t0
    t0 = time.perf_counter()
    r = read_recording(path)
    t_read = time.perf_counter() - t0
    assert len(r.frames) == 1300 and len(r.decisions) == 1300
    print(
        f"\n1300-frame trial: write {t_write:.3f} s, read {t_read:.3f} s, "
        f"{path.stat().st_size / 1e3:.0f} kB"
    )
    # Measured ~0.15 s and ~0.17 s idle, ~0.45 s with both cores busy: only a 10x regression
    # fails here, never machine load.
    assert t_write < 1.5 and t_read < 1.7


# -- other readers -------------------------------------------------------------------------------


def test_bytes_match_the_rosbags_serialiser(full_recording: Path) -> None:
    """Every message is byte-identical to what rosbags serialises from its own decoding."""
    store = rosbags_store(msgs.MSG_DEFINITIONS)
    seen: dict[str, int] = {}
    with full_recording.open("rb") as f:
        for schema, channel, message in make_reader(f).iter_messages():
            if seen.get(channel.topic, 0) >= 40:
                continue
            seen[channel.topic] = seen.get(channel.topic, 0) + 1
            msg = store.deserialize_cdr(message.data, schema.name)
            assert bytes(store.serialize_cdr(msg, schema.name)) == message.data, channel.topic
    assert set(seen) == {
        "/rh/tactile",
        "/joint_states",
        "/letgo/decision",
        "/letgo/posterior",
        "/receiver/wrench",
    }


def test_rosbags_anyreader_reads_the_file(full_recording: Path, frames: list) -> None:
    highlevel = pytest.importorskip("rosbags.highlevel")
    with highlevel.AnyReader([full_recording]) as reader:
        types = {c.topic: c.msgtype for c in reader.connections}
        assert types == {
            "/rh/tactile": "sr_robot_msgs/msg/BiotacAll",
            "/joint_states": "sensor_msgs/msg/JointState",
            "/letgo/decision": "letgo/msg/Decision",
            "/letgo/posterior": "letgo/msg/Posterior",
            "/receiver/wrench": "geometry_msgs/msg/WrenchStamped",
        }
        conns = [c for c in reader.connections if c.topic == "/rh/tactile"]
        got = [reader.deserialize(raw, c.msgtype) for c, _, raw in reader.messages(conns)]
    assert len(got) == len(frames)
    for msg, f in zip(got, frames, strict=True):
        stamp = msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
        assert stamp == msgs.DEFAULT_TIME_BASE_NS + round(f.timestamp_s * 1e9)
        th, ff, mf, rf = msg.tactiles[4], msg.tactiles[0], msg.tactiles[1], msg.tactiles[2]
        np.testing.assert_array_equal([th.pdc, ff.pdc, mf.pdc], f.pdc_counts)
        np.testing.assert_array_equal(mf.electrodes, f.electrodes_counts[2])
        assert rf.pdc == 0 and not rf.electrodes.any() and len(th.pac) == 0


def test_mcap_ros2_decoder_reads_the_file(full_recording: Path, frames: list) -> None:
    """mcap-ros2-support has its own CDR decoder and .msg parser (no rosbags code)."""
    decoder = pytest.importorskip("mcap_ros2.decoder")
    counts: dict[str, int] = {}
    with full_recording.open("rb") as f:
        reader = make_reader(f, decoder_factories=[decoder.DecoderFactory()])
        for _, channel, _, msg in reader.iter_decoded_messages():
            k = counts.get(channel.topic, 0)
            counts[channel.topic] = k + 1
            if channel.topic == "/rh/tactile":
                assert list(msg.tactiles[0].electrodes) == frames[k].electrodes_counts[1].tolist()
                assert msg.tactiles[4].pdc == frames[k].pdc_counts[0]
                assert msg.header.frame_id == "rh_distal"
            elif channel.topic == "/joint_states":
                assert list(msg.position) == frames[k].joint_positions_rad.tolist()
                assert msg.name[0] == "rh_WRJ2" and msg.name[-1] == "rh_THJ1"
            elif channel.topic == "/letgo/decision" and k % 2:
                assert msg.direction == "back" and msg.load_change == 0.5 * k
                assert msg.released == (k > 300) and msg.fault == ""
            elif channel.topic == "/letgo/decision":
                assert msg.direction == "" and msg.fault == "frozen TH"
            elif channel.topic == "/letgo/posterior":  # only the steps with a model: odd frames
                assert list(msg.classes) == list(CLASSES)
                assert list(msg.probabilities) == [0.1, 0.2, 0.3, 0.25, 0.15]
                stamp = msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
                t_s = frames[2 * k + 1].timestamp_s
                assert stamp == msgs.DEFAULT_TIME_BASE_NS + round(t_s * 1e9)
            elif channel.topic == "/receiver/wrench":
                assert msg.wrench.force.x == k and msg.wrench.torque.z == k
    assert counts.pop("/letgo/posterior") == len(frames) // 2
    assert set(counts.values()) == {len(frames)}


def test_biotac_definition_is_the_real_hands(full_recording: Path) -> None:
    """The recorded sr_robot_msgs definitions are the Shadow hand's: the Biotac md5 of the
    real bags, and BiotacAll's too once ROS 2's Header is swapped for ROS 1's."""
    typesys = pytest.importorskip("rosbags.typesys")
    highlevel = pytest.importorskip("rosbags.highlevel")
    with highlevel.AnyReader([full_recording]) as reader:
        conn = next(c for c in reader.connections if c.topic == "/rh/tactile")
        ours = conn.msgdef.data
    assert ours == msgs.schema_text("sr_robot_msgs/msg/BiotacAll")
    blocks = ours.split("=" * 80 + "\n")
    ros1 = typesys.get_typestore(typesys.Stores.ROS1_NOETIC)
    types = typesys.get_types_from_msg(blocks[0], "sr_robot_msgs/msg/BiotacAll")
    for block in blocks[1:]:
        head, _, body = block.partition("\n")
        if head == "MSG: sr_robot_msgs/Biotac":
            types.update(typesys.get_types_from_msg(body, "sr_robot_msgs/msg/Biotac"))
    ros1.register(types)
    assert ros1.generate_msgdef("sr_robot_msgs/msg/Biotac")[1] == BIOTAC_ROS1_MD5
    assert ros1.generate_msgdef("sr_robot_msgs/msg/BiotacAll")[1] == BIOTAC_ALL_ROS1_MD5

    bags = sorted(SHADOW_BAGS.glob("*.bag")) if SHADOW_BAGS.is_dir() else []
    if not bags:
        pytest.skip(f"Shadow hand bags not found at {SHADOW_BAGS}")
    with highlevel.AnyReader(bags[:1]) as reader:
        real = next(c for c in reader.connections if c.msgtype == "sr_robot_msgs/msg/BiotacAll")
        assert real.digest == BIOTAC_ALL_ROS1_MD5
        assert reader.typestore.generate_msgdef("sr_robot_msgs/msg/Biotac")[1] == BIOTAC_ROS1_MD5
        real_text = real.msgdef.data
    # The real ROS 1 definition, converted to ROS 2 the way rosbags does it, is ours.
    ros2 = typesys.get_typestore(typesys.Stores.ROS2_HUMBLE)
    real_blocks = real_text.split("=" * 80 + "\n")
    types = typesys.get_types_from_msg(real_blocks[0], "sr_robot_msgs/msg/BiotacAll")
    for block in real_blocks[1:]:
        head, _, body = block.partition("\n")
        if head == "MSG: sr_robot_msgs/Biotac":
            types.update(typesys.get_types_from_msg(body, "sr_robot_msgs/msg/Biotac"))
    ros2.register(types)
    assert ros2.generate_msgdef("sr_robot_msgs/msg/BiotacAll", ros_version=2)[0] == ours


def test_schema_texts_are_what_rosbags_generates() -> None:
    typesys = pytest.importorskip("rosbags.typesys")
    store = typesys.get_typestore(typesys.Stores.ROS2_HUMBLE)
    custom = (msgs.BIOTAC_ALL, "sr_robot_msgs/msg/Biotac", msgs.DECISION, msgs.POSTERIOR)
    for name in custom:
        store.register(typesys.get_types_from_msg(msgs.MSG_DEFINITIONS[name], name))
    for msgtype in (*custom[:1], msgs.JOINT_STATE, msgs.WRENCH_STAMPED, *custom[2:]):
        assert msgs.schema_text(msgtype) == store.generate_msgdef(msgtype, ros_version=2)[0]


# -- truncation and crash recovery ---------------------------------------------------------------


def test_truncated_copy_reads_its_complete_chunks(tmp_path: Path, frames: list) -> None:
    path = write(tmp_path / "a.mcap", frames)
    data = path.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: int(0.6 * len(data))])
    with pytest.warns(TruncatedRecordingWarning, match="truncated"):
        r = read_recording(cut)
    assert r.truncated and "ends after byte" in (r.truncation_reason or "")
    n = len(r.frames)
    assert 0 < n < len(frames) and n % rec.DEFAULT_FRAMES_PER_CHUNK == 0
    assert n >= 0.6 * len(frames) - 2 * rec.DEFAULT_FRAMES_PER_CHUNK
    assert_frames_equal(r.frames, frames[:n])
    assert r.metadata == {"label": "back"}  # written before the first chunk


def test_every_cut_point_reads_or_refuses_cleanly(tmp_path: Path, frames: list) -> None:
    data = write(tmp_path / "a.mcap", frames[:80]).read_bytes()
    cut = tmp_path / "cut.mcap"
    counts, refused = [], []
    for size in range(9, len(data), 97):
        cut.write_bytes(data[:size])
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", TruncatedRecordingWarning)
                r = read_recording(cut)
        except RecordingError as exc:  # cut before its identity (the first records) is whole
            assert "no 'letgo.format' metadata record" in str(exc)
            assert "the file ends after byte" in str(exc)
            refused.append(size)
            continue
        assert r.truncated and len(r.frames) in (0, 25, 50, 75, 80)  # whole chunks only
        assert_frames_equal(r.frames, frames[: len(r.frames)])
        counts.append(len(r.frames))
    assert refused == [9 + 97 * k for k in range(len(refused))] and len(refused) <= 3
    assert counts == sorted(counts) and counts[0] == 0 and counts[-1] == 80
    cut.write_bytes(data[:5])
    with pytest.raises(RecordingError, match="not an MCAP file"):
        read_recording(cut)


_CHILD = textwrap.dedent(
    """
    import sys, time
    import numpy as np
    from letgo.core.frames import SensorFrame
    from letgo.io.recording import RecordingWriter

    def frame(k):
        pdc = 1000.0 + np.array([k % 97, k % 89, k % 83])
        el = 2500.0 + (np.arange(57).reshape(3, 19) * 7 + k) % 600
        return SensorFrame.from_arrays(round(k * 0.01 - 6.1, 9), pdc, el, np.full(15, k * 1e-3))

    if __name__ == "__main__":
        with RecordingWriter(sys.argv[1], {"label": "killed"}) as w:
            print("ready", flush=True)
            k = 0
            while True:
                w.write_frame(frame(k))
                k += 1
                print(k, flush=True)
                time.sleep(0.001)
    """
)


def test_killed_writer_leaves_a_readable_file(tmp_path: Path) -> None:
    script = tmp_path / "child.py"
    script.write_text(_CHILD)
    path = tmp_path / "killed.mcap"
    proc = subprocess.Popen(
        [sys.executable, str(script), str(path)], stdout=subprocess.PIPE, text=True
    )
    try:
        assert proc.stdout is not None
        assert proc.stdout.readline().strip() == "ready"
        time.sleep(1.0)
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate(timeout=10)
    assert proc.returncode == -signal.SIGKILL
    written = int(out.split()[-1])
    with pytest.warns(TruncatedRecordingWarning):
        r = read_recording(path)
    assert r.truncated and r.metadata == {"label": "killed"}
    n = len(r.frames)
    assert written > 2 * rec.DEFAULT_FRAMES_PER_CHUNK
    assert n % rec.DEFAULT_FRAMES_PER_CHUNK == 0
    assert 0 <= written - n <= rec.DEFAULT_FRAMES_PER_CHUNK  # lost at most one chunk: 0.25 s
    namespace: dict = {}
    exec(_CHILD, namespace)  # the child's frame generator
    assert_frames_equal(r.frames, [namespace["frame"](k) for k in range(n)])


# -- refusals ------------------------------------------------------------------------------------


def start_mcap(f: Any, library: str, version: str | None, time_base_ns: int = 10**18) -> Writer:
    """An MCAP writer of the ros2 profile, started; with ``version``, the file says it is a
    letgo recording of that format version."""
    w = Writer(f)
    w.start("ros2", library)
    if version is not None:
        w.add_metadata(
            "letgo.format",
            {"format": "letgo.recording", "format_version": version,
             "time_base_ns": str(time_base_ns)},
        )  # fmt: skip
    return w


def rosbags_store(definitions: dict[str, str]) -> Any:
    """A rosbags typestore with exactly ``definitions`` (no ROS distribution's types)."""
    typesys = pytest.importorskip("rosbags.typesys")
    store = typesys.get_typestore(typesys.Stores.EMPTY)
    for name, text in definitions.items():
        store.register(typesys.get_types_from_msg(text, name))
    return store


def foreign_mcap(path: Path, topic: str, name: str, text: str, letgo: bool = False) -> Path:
    with path.open("wb") as f:
        w = start_mcap(f, "test", "1" if letgo else None)
        sid = w.register_schema(name, "ros2msg", text.encode())
        cid = w.register_channel(topic, "cdr", sid)
        w.add_message(cid, 1, b"\x00\x01\x00\x00\x03\x00\x00\x00hi\x00", 1)
        w.finish()
    return path


def test_refuses_a_non_letgo_mcap(tmp_path: Path) -> None:
    path = foreign_mcap(
        tmp_path / "chatter.mcap", "/chatter", "std_msgs/msg/String", "string data\n"
    )
    with pytest.raises(RecordingError) as err:
        read_recording(path)
    message = str(err.value)
    assert "not a readable letgo recording" in message
    assert "no 'letgo.format' metadata record" in message
    assert "no /rh/tactile channel (channels: /chatter [std_msgs/msg/String])" in message


def test_refuses_a_file_without_tactile_channel(tmp_path: Path) -> None:
    path = foreign_mcap(
        tmp_path / "a.mcap", "/chatter", "std_msgs/msg/String", "string data\n", letgo=True
    )
    with pytest.raises(RecordingError, match="no /rh/tactile channel") as err:
        read_recording(path)
    assert "letgo.format" not in str(err.value)


def test_refuses_an_unknown_tactile_type(tmp_path: Path) -> None:
    path = foreign_mcap(
        tmp_path / "a.mcap",
        "/rh/tactile",
        "biotac_sensors/msg/BioTacHand",
        "string hand_id\n",
        letgo=True,
    )
    with pytest.raises(
        RecordingError, match="unknown /rh/tactile schema 'biotac_sensors/msg/BioTac"
    ):
        read_recording(path)


def test_refuses_the_old_biotac_layout(tmp_path: Path) -> None:
    old = msgs.schema_text(msgs.BIOTAC_ALL).replace(
        msgs.BIOTAC_MSG,
        textwrap.dedent("""\
        int16 pac0
        int16 pac1
        int16 pdc
        int16 tac
        int16 tdc
        int16[19] electrodes
        """),
    )
    path = foreign_mcap(tmp_path / "a.mcap", "/rh/tactile", msgs.BIOTAC_ALL, old, letgo=True)
    with pytest.raises(
        RecordingError, match=r"unknown /rh/tactile layout: sr_robot_msgs/msg/Biotac is"
    ) as err:
        read_recording(path)
    assert "int16[19] electrodes" in str(err.value)


def test_refuses_a_ros1_header(tmp_path: Path) -> None:
    ros1ish = msgs.schema_text(msgs.BIOTAC_ALL).replace(
        "MSG: std_msgs/Header\n", "MSG: std_msgs/Header\nuint32 seq\n"
    )
    path = foreign_mcap(tmp_path / "a.mcap", "/rh/tactile", msgs.BIOTAC_ALL, ros1ish, letgo=True)
    with pytest.raises(RecordingError, match="std_msgs/msg/Header is"):
        read_recording(path)


def test_refuses_a_file_that_is_not_mcap(tmp_path: Path) -> None:
    path = tmp_path / "a.mcap"
    path.write_bytes(b"#ROSBAG V2.0\n" + bytes(100))
    with pytest.raises(RecordingError, match="not an MCAP file"):
        read_recording(path)


def test_message_definitions_parse_with_comments_and_constants() -> None:
    text = "# comment\nint8 KIND=3\nint16 a  # trailing\nstring<=5 b\nfloat64[3] c 0\nHeader h\n"
    fields = rec._parse_fields(text, "pkg")
    assert fields == [
        ("a", "int16"),
        ("b", "string<=5"),
        ("c", "float64[3]"),
        ("h", "std_msgs/msg/Header"),
    ]


def test_reads_messages_from_another_writer(tmp_path: Path, frames: list[SensorFrame]) -> None:
    """A ROS 2 node's messages: PAC samples, another frame_id, joints in another order with
    velocities and efforts, serialised by rosbags."""
    store = rosbags_store(msgs.MSG_DEFINITIONS)
    T = store.types
    order = np.random.default_rng(1).permutation(15)
    names = [msgs.JOINT_STATE_NAMES[i] for i in order]
    path = tmp_path / "node.mcap"
    with path.open("wb") as f:
        w = start_mcap(f, "a ROS 2 node", "1", time_base_ns=0)
        ids = {}
        for topic, msgtype in (
            ("/rh/tactile", msgs.BIOTAC_ALL),
            ("/joint_states", msgs.JOINT_STATE),
        ):
            sid = w.register_schema(msgtype, "ros2msg", msgs.schema_text(msgtype).encode())
            ids[topic] = w.register_channel(topic, "cdr", sid, {"offered_qos_profiles": ""})
        for k, fr in enumerate(frames[:40]):
            stamp_ns = 1_700_000_000_000_000_000 + 10_000_000 * k
            header = T["std_msgs/msg/Header"](
                T["builtin_interfaces/msg/Time"](*divmod(stamp_ns, 10**9)), "rh_palm" + "x" * k
            )
            tactiles = []
            for slot in msgs.BIOTAC_ALL_SLOTS:
                j = ("TH", "FF", "MF").index(slot) if slot in ("TH", "FF", "MF") else None
                el = np.zeros(19) if j is None else fr.electrodes_counts[j]
                pdc = 0 if j is None else int(fr.pdc_counts[j])
                pac = np.arange(k % 23, dtype=np.int16)
                tactiles.append(
                    T["sr_robot_msgs/msg/Biotac"](
                        2000, 2001, pac, pdc, 2050, 2300, el.astype(np.int16)
                    )
                )
            tactile = T[msgs.BIOTAC_ALL](header, tactiles)
            joints = T[msgs.JOINT_STATE](
                header, names, fr.joint_positions_rad[order], np.ones(15), np.full(15, 0.5)
            )
            for topic, msg, msgtype in (
                ("/rh/tactile", tactile, msgs.BIOTAC_ALL),
                ("/joint_states", joints, msgs.JOINT_STATE),
            ):
                data = bytes(store.serialize_cdr(msg, msgtype))
                w.add_message(ids[topic], stamp_ns, data, stamp_ns)
        w.finish()
    r = read_recording(path)
    want = [
        SensorFrame(1.7e9 + 0.01 * k, f.pdc_counts, f.electrodes_counts, f.joint_positions_rad)
        for k, f in enumerate(frames[:40])
    ]
    assert len(r.frames) == 40
    for a, b in zip(r.frames, want, strict=True):
        assert a.timestamp_s == pytest.approx(b.timestamp_s, abs=1e-6)
        np.testing.assert_array_equal(a.electrodes_counts, b.electrodes_counts)
        np.testing.assert_array_equal(a.pdc_counts, b.pdc_counts)
        np.testing.assert_array_equal(a.joint_positions_rad, b.joint_positions_rad)


def test_reads_format_version_1(tmp_path: Path, frames: list[SensorFrame]) -> None:
    """Version 1 files (the posterior inside letgo/msg/Decision) read as before."""
    store = rosbags_store({**msgs.MSG_DEFINITIONS, msgs.DECISION: rec.DECISION_V1_MSG})
    T = store.types
    v1_schema = msgs.schema_text(msgs.DECISION).replace(msgs.DECISION_MSG, rec.DECISION_V1_MSG)
    encoder = msgs.MessageEncoder()
    path = tmp_path / "v1.mcap"
    with path.open("wb") as f:
        w = start_mcap(f, "letgo 0.1.0 (letgo.io.recording)", "1")
        ids = {}
        for topic, msgtype, text in (
            ("/rh/tactile", msgs.BIOTAC_ALL, msgs.schema_text(msgs.BIOTAC_ALL)),
            ("/joint_states", msgs.JOINT_STATE, msgs.schema_text(msgs.JOINT_STATE)),
            ("/letgo/decision", msgs.DECISION, v1_schema),
        ):
            sid = w.register_schema(msgtype, "ros2msg", text.encode())
            ids[topic] = w.register_channel(topic, "cdr", sid, {"offered_qos_profiles": "[]"})
        for k, fr in enumerate(frames[:30]):
            for m in encoder.frame(fr):
                w.add_message(ids[m.topic], m.stamp_ns, m.data, m.stamp_ns)
            stamp_ns = encoder.stamp_ns(fr.timestamp_s)
            header = T["std_msgs/msg/Header"](
                T["builtin_interfaces/msg/Time"](*divmod(stamp_ns, 10**9)), ""
            )
            post = np.full(5, 0.2) if k % 2 else np.zeros(0)
            decision = T[msgs.DECISION](
                header, list(CLASSES) if k % 2 else [], post, "up", k > 20, False, 0.1 * k, ""
            )
            data = bytes(store.serialize_cdr(decision, msgs.DECISION))
            w.add_message(ids["/letgo/decision"], stamp_ns, data, stamp_ns)
        w.finish()
    r = read_recording(path)
    assert r.format_version == 1
    assert_frames_equal(r.frames, frames[:30])
    assert len(r.decisions) == 30
    d0, d1 = r.decisions[0], r.decisions[1]
    assert d0.posterior is None and d0.classes == () and d0.direction == "up"
    assert d1.posterior == (0.2,) * 5 and d1.classes == CLASSES and d1.load_change == 0.1
    assert d1.t_s == frames[1].timestamp_s and r.decisions[21].event


def test_decision_layout_other_than_both_versions_is_refused(tmp_path: Path) -> None:
    wrong = msgs.schema_text(msgs.DECISION).replace("bool event\n", "int8 event\n")
    path = foreign_mcap(tmp_path / "a.mcap", "/letgo/decision", msgs.DECISION, wrong, letgo=True)
    with pytest.raises(RecordingError, match=r"unknown /letgo/decision layout"):
        read_recording(path)
