"""Offline replay: real Shadow hand bags through the estimator, letgo recordings through the
core. Tests on real bags skip when ``../shared/data/real/shadow_biotac_bags`` is absent."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from conftest import REAL_DATA, RESULTS_MODEL, record_pull
from letgo.analysis.replay import ReplayError, read_tactile_bag, replay_bag, replay_recording
from letgo.sim.biotac_emulator import SIMULATED_FORCE_MODELS

SHADOW_BAGS = REAL_DATA / "shadow_biotac_bags"


def _bags() -> list[Path]:
    if not SHADOW_BAGS.is_dir():
        pytest.skip(f"Shadow hand bags not found at {SHADOW_BAGS}")
    bags = sorted(SHADOW_BAGS.glob("*.bag"))
    if not bags:
        pytest.skip(f"no .bag files in {SHADOW_BAGS}")
    return bags


def _topic_count(bag: Path, topic: str) -> int:
    from rosbags.rosbag1 import Reader

    with Reader(bag) as reader:
        return sum(c.msgcount for c in reader.connections if c.topic == topic)


def test_every_shadow_bag_reads_and_sees_contact(tmp_path: Path) -> None:
    strong_total, zero_total = 0, 0
    for bag in _bags():
        log = read_tactile_bag(bag)
        assert log.topic == "obs_tactile"
        assert not log.truncated
        assert len(log) == _topic_count(bag, "obs_tactile") > 0
        assert log.pdc.shape == (len(log), 5) and log.electrodes.shape == (len(log), 5, 19)
        assert log.finger_pdc.shape == (len(log), 3)
        np.testing.assert_array_equal(log.finger_pdc[:, 0], log.pdc[:, 4])  # TH is slot 4
        summary = replay_bag(bag, tmp_path / bag.stem)
        assert summary["messages"] == len(log)
        rows = [json.loads(x) for x in (tmp_path / bag.stem / "forces.jsonl").open()]
        assert len(rows) == len(log)
        forces = np.array([[r["force_E_N"][s] for s in log.slots] for r in rows])
        rises = np.array([[r["pdc_rise"][s] for s in log.slots] for r in rows])
        assert np.isfinite(forces).all()
        strong = rises > 100
        strong_total += int(strong.sum())
        zero_total += int((np.linalg.norm(forces, axis=-1)[strong] == 0).sum())
        assert summary["contact_messages"] == int((rises > 30).any(axis=1).sum())
    # Eq. 4 weighs only electrodes that drop below rest: in a few snapshots (2 of ~420 with
    # the lowest-PDC message as rest) every electrode of the pressed sensor reads above that
    # rest, and the estimate is, correctly for Eq. 3-5, zero. Contact is seen in the rest.
    assert strong_total > 300
    assert zero_total <= 0.02 * strong_total, (zero_total, strong_total)


def test_bag_without_tactile_topic_is_refused(tmp_path: Path) -> None:
    from rosbags.rosbag1 import Writer
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS1_NOETIC)
    String = store.types["std_msgs/msg/String"]
    bag = tmp_path / "chatter.bag"
    with Writer(bag) as writer:
        conn = writer.add_connection("/chatter", String.__msgtype__, typestore=store)
        for k in range(3):
            writer.write(
                conn,
                1_000_000_000 * (k + 1),
                store.serialize_ros1(String("hi"), String.__msgtype__),
            )
    with pytest.raises(ReplayError, match=r"no sr_robot_msgs/msg/BiotacAll topic.*/chatter"):
        read_tactile_bag(bag)
    with pytest.raises(ReplayError, match="no topic 'obs_tactile'"):
        read_tactile_bag(bag, topic="obs_tactile")


def test_truncated_bag_reads_partially(tmp_path: Path) -> None:
    bag = _bags()[0]
    full = read_tactile_bag(bag)
    data = bag.read_bytes()
    cut = tmp_path / "cut.bag"
    cut.write_bytes(data[: len(data) // 2])
    log = read_tactile_bag(cut)
    assert log.truncated and log.truncation_reason
    assert 0 < len(log) < len(full)
    np.testing.assert_array_equal(log.pdc, full.pdc[: len(log)])
    np.testing.assert_array_equal(log.electrodes, full.electrodes[: len(log)])
    assert replay_bag(cut, tmp_path / "out")["truncated"] is True
    # Cut before any tactile message: refused, saying so.
    early = tmp_path / "early.bag"
    early.write_bytes(data[:5000])
    with pytest.raises(ReplayError, match="before the cut"):
        read_tactile_bag(early)


def test_replay_of_a_letgo_recording(tmp_path: Path) -> None:
    path = record_pull(tmp_path / "trial.mcap", "front", 2.0)
    from letgo.io.recording import read_recording

    n_handover = sum(f.timestamp_s >= 0.0 for f in read_recording(path).frames)
    out = tmp_path / "out"
    summary = replay_recording(path, None, out)
    rows = [json.loads(x) for x in (out / "decisions.jsonl").open()]
    assert summary["frames"] == len(rows) == n_handover > 0
    assert set(rows[0]) == {
        "t", "forces_E_N", "load_change", "event", "posterior", "direction", "released"
    }  # fmt: skip
    assert set(rows[0]["forces_E_N"]) == {"TH", "FF", "MF"}
    assert summary["events"] == sum(r["event"] for r in rows)
    assert (out / "forces.png").stat().st_size > 0
    assert (out / "posteriors.png").stat().st_size > 0
    assert summary["truncated"] is False


BIOTAC_ROS1 = "int16 pac0\nint16 pac1\nint16 pdc\nint16 tac\nint16 tdc\nint16[] electrodes\n"
EPOCH_NS = 1_797_198_439_123_456_789  # a ROS time in 2026: float seconds resolve ~0.2 us


def _bag_from_recording(mcap: Path, bag: Path) -> None:
    """What `rosbag record /rh/tactile /joint_states` would hold had the simulated hand been
    real: BiotacAll (the current driver's definition) and JointState with the hold efforts as
    the measured efforts, stamped in epoch time."""
    from rosbags.rosbag1 import Writer
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    from letgo.core.frames import JOINT_NAMES
    from letgo.io.recording import read_recording

    rec = read_recording(mcap)
    store = get_typestore(Stores.ROS1_NOETIC)
    store.register(get_types_from_msg(BIOTAC_ROS1, "sr_robot_msgs/msg/Biotac"))
    store.register(
        get_types_from_msg(
            "std_msgs/Header header\nsr_robot_msgs/Biotac[5] tactiles\n",
            "sr_robot_msgs/msg/BiotacAll",
        )
    )
    T = store.types
    hold = np.asarray(rec.metadata["hold_efforts_Nm"], dtype=np.float64)
    names = ["rh_" + j for j in JOINT_NAMES]
    with Writer(bag) as w:
        tac = w.add_connection("/rh/tactile", "sr_robot_msgs/msg/BiotacAll", typestore=store)
        js = w.add_connection("/joint_states", "sensor_msgs/msg/JointState", typestore=store)
        for seq, f in enumerate(rec.frames):
            ns = EPOCH_NS + round(f.timestamp_s * 1e9)
            stamp = T["builtin_interfaces/msg/Time"](sec=ns // 10**9, nanosec=ns % 10**9)
            header = T["std_msgs/msg/Header"](seq=seq, stamp=stamp, frame_id="")
            joints = T["sensor_msgs/msg/JointState"](
                header=header, name=names, position=f.joint_positions_rad,
                velocity=np.zeros(0), effort=hold,
            )  # fmt: skip
            w.write(js, ns, store.serialize_ros1(joints, "sensor_msgs/msg/JointState"))
            sensors = []
            for slot in ("FF", "MF", "RF", "LF", "TH"):
                j = {"TH": 0, "FF": 1, "MF": 2}.get(slot)
                el = f.electrodes_counts[j] if j is not None else np.zeros(19)
                pdc = int(f.pdc_counts[j]) if j is not None else 0
                sensors.append(T["sr_robot_msgs/msg/Biotac"](
                    pac0=0, pac1=0, pdc=pdc, tac=0, tdc=0, electrodes=el.astype(np.int16),
                ))  # fmt: skip
            msg = T["sr_robot_msgs/msg/BiotacAll"](header=header, tactiles=sensors)
            w.write(tac, ns, store.serialize_ros1(msg, "sr_robot_msgs/msg/BiotacAll"))


def test_a_stream_bag_runs_the_whole_core_as_its_mcap_does(tmp_path: Path) -> None:
    from letgo.analysis.replay import replay_bag_stream
    from letgo.core.classifier import GaussianDirectionClassifier

    mcap = record_pull(tmp_path / "trial.mcap", "back", 4.0)
    bag = tmp_path / "trial.bag"
    _bag_from_recording(mcap, bag)
    model = GaussianDirectionClassifier.load(RESULTS_MODEL)
    want = replay_recording(mcap, model, tmp_path / "from_mcap")
    # The recording's tare is t < -5.5 s and its calibration -5 to 0 s; it starts at -6.1 s.
    # A bag carries no sensor calibration: the simulated hand's, as the recording has it.
    got = replay_bag_stream(
        bag, model, tmp_path / "from_bag", (0.0, 0.6), (1.1, 6.1),
        force_models_path=SIMULATED_FORCE_MODELS,
    )  # fmt: skip
    assert got["tactile_topic"] == "/rh/tactile" and got["joints_topic"] == "/joint_states"
    assert got["hold_efforts"] is True
    assert got["frames"] == want["frames"] > 250
    assert got["events"] == want["events"] and got["released"] == want["released"]
    assert got["release_time"] == pytest.approx(want["release_time"], abs=1e-6)
    rows = [json.loads(x) for x in (tmp_path / "from_bag" / "decisions.jsonl").open()]
    ref = [json.loads(x) for x in (tmp_path / "from_mcap" / "decisions.jsonl").open()]
    assert [r["direction"] for r in rows] == [r["direction"] for r in ref]
    np.testing.assert_allclose(
        [r["forces_E_N"]["TH"] for r in rows], [r["forces_E_N"]["TH"] for r in ref], atol=1e-9
    )
    # The same through the command line, topics given by flags.
    from letgo.cli import main

    out = tmp_path / "cli"
    argv = [
        "replay", str(bag), "--model", str(RESULTS_MODEL), "--out", str(out),
        "--tactile-topic", "/rh/tactile", "--joints-topic", "/joint_states",
        "--tare", "0:0.6", "--calibrate", "1.1:6.1", "--force-models", str(SIMULATED_FORCE_MODELS),
    ]  # fmt: skip
    assert main(argv) == 0
    assert (out / "decisions.jsonl").read_text() == (
        tmp_path / "from_bag" / "decisions.jsonl"
    ).read_text()
    assert main([*argv[:-6], "--calibrate", "6:1"]) == 2  # an empty span is refused


def test_a_replay_computes_the_forces_of_the_hand_the_recording_carries(tmp_path: Path) -> None:
    """A simulated recording stores its hand's force models (metadata ``force_models``); the
    replay runs on them, not on the real-BioTAC models letgo ships, unless told otherwise."""
    from letgo.core.force_model import SHIPPED_MODEL

    mcap = record_pull(tmp_path / "trial.mcap", "back", 4.0)
    own = replay_recording(mcap, None, tmp_path / "own")
    named = replay_recording(
        mcap, None, tmp_path / "named", force_models_path=SIMULATED_FORCE_MODELS
    )
    shipped = replay_recording(mcap, None, tmp_path / "shipped", force_models_path=SHIPPED_MODEL)

    def forces(summary: dict) -> np.ndarray:
        rows = [json.loads(x) for x in Path(summary["out"]).read_text().splitlines()]
        return np.array([[r["forces_E_N"][f] for f in ("TH", "FF", "MF")] for r in rows])

    np.testing.assert_array_equal(forces(own), forces(named))
    assert np.abs(forces(own) - forces(shipped)).max() > 0.1  # another sensor's calibration
    with pytest.raises(ReplayError, match="force model"):
        replay_recording(mcap, None, tmp_path / "bad", force_models_path=tmp_path / "none.json")
