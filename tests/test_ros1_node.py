"""The ROS 1 node for real: a roscore on loopback, the node and a player in subprocesses.

The player publishes a simulated trial's recording as the hand would (``BiotacAll``,
``JointState``), calls the node's services, sends the handover goal and records what the node
publishes. Needs Debian's ROS 1 (``scripts/setup-ros1.sh`` makes ``.venv-ros``); skips with
the reason otherwise. Every process started here is stopped by its PID.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import signal
import socket
import subprocess
import time
import xmlrpc.client
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from conftest import REPO, RESULTS_MODEL, record_pull
from letgo.analysis.replay import replay_recording
from letgo.core.classifier import GaussianDirectionClassifier
from letgo.io.recording import read_recording
from letgo.sim.biotac_emulator import SIMULATED_FORCE_MODELS

MODEL = RESULTS_MODEL
PULL_ONSET_S = 0.5
SENSOR_TIMEOUT_S = 1.0
"""The node's wall-clock watchdog here (its default is 0.1 s): a player stalled on a busy
machine for longer than 0.1 s is a sensor loss the node rightly faults on, but not what
these tests are about; 1 s is far beyond any stall seen, and still ends the loss test fast."""


def _ros_python() -> str | None:
    py = os.environ.get("LETGO_ROS_PYTHON") or str(REPO / ".venv-ros" / "bin" / "python")
    if not Path(py).exists() or shutil.which("roscore") is None:
        return None
    probe = "import rospy, actionlib, std_srvs.srv, genpy"  # ROS only: letgo's errors must fail
    ok = subprocess.run([py, "-c", probe], capture_output=True, timeout=60).returncode == 0
    return py if ok else None


ROS_PY = _ros_python()
pytestmark = pytest.mark.skipif(
    ROS_PY is None and os.environ.get("CI") != "true",  # in CI a missing ROS fails the tests
    reason="no ROS 1: run scripts/setup-ros1.sh (Debian's ros-core, rospy, actionlib) first",
)


def _stop(proc: subprocess.Popen, sig: int = signal.SIGINT) -> None:
    """Stop a process started in a session of its own, by its PID (its group)."""
    if proc.poll() is None:
        os.killpg(proc.pid, sig)
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(5)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def ros_env(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, str]]:
    port = _free_port()
    home = tmp_path_factory.mktemp("ros_home")
    env = {k: v for k, v in os.environ.items() if not k.startswith(("ROS_", "PYTHON"))}
    env |= {"ROS_MASTER_URI": f"http://127.0.0.1:{port}", "ROS_IP": "127.0.0.1"}
    env |= {"ROS_HOME": str(home), "ROS_LOG_DIR": str(home / "log")}
    log = (home / "roscore.log").open("w")
    core = subprocess.Popen(
        ["roscore", "-p", str(port)], env=env, stdout=log, stderr=subprocess.STDOUT,
        start_new_session=True,
    )  # fmt: skip
    master = xmlrpc.client.ServerProxy(env["ROS_MASTER_URI"])
    deadline = time.monotonic() + 30
    try:
        while True:
            try:
                _, _, state = master.getSystemState("/test")
                if any("/rosout" in nodes for _, nodes in state[0]):  # rosout is up
                    break
            except OSError:
                pass
            if core.poll() is not None or time.monotonic() > deadline:
                text = (home / "roscore.log").read_text()
                raise RuntimeError(f"roscore did not come up:\n{text}")
            time.sleep(0.1)
        yield env
    finally:
        _stop(core)
        log.close()


@pytest.fixture(scope="module")
def recording(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A simulated 4 N backward pull on the cube, recorded as ``letgo collect`` does."""
    return record_pull(tmp_path_factory.mktemp("stream") / "back_pull.mcap", "back", 4.0)


@pytest.fixture(scope="module")
def recording_release_s(recording: Path) -> float | None:
    """When the core, run offline on ``recording``, releases (s)."""
    return _offline_release(recording)


def _handover(
    env: dict[str, str],
    recording: Path,
    out: Path,
    *player_args: str,
    foxglove_port: int | None = None,
    node_args: Sequence[str] = (),
    during: Callable[[subprocess.Popen, subprocess.Popen], Any] | None = None,
) -> tuple[dict, Path, Any]:
    """Start the node, play the recording into it (running ``during(node, player)``
    meanwhile), stop the node; the player's summary, the node's recording folder and what
    ``during`` returned."""
    assert ROS_PY is not None
    out.mkdir()
    record = out / "node-recording"
    node_log = (out / "node.log").open("w")
    live = [] if foxglove_port is None else ["--foxglove", "--foxglove-port", str(foxglove_port)]
    node = subprocess.Popen(
        [ROS_PY, "-m", "letgo", "ros1", "node", "--model", str(MODEL), "--record", str(record),
         "--force-models", str(SIMULATED_FORCE_MODELS), *live,
         f"_sensor_timeout_s:={SENSOR_TIMEOUT_S}", *node_args],
        env=env, stdout=node_log, stderr=subprocess.STDOUT, start_new_session=True,
    )  # fmt: skip
    summary_path = out / "summary.json"
    seen = None
    try:
        player = subprocess.Popen(
            [ROS_PY, "-m", "letgo", "ros1", "play", str(recording), "--speed", "2",
             "--out", str(summary_path), *player_args],
            env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
            start_new_session=True,
        )  # fmt: skip
        try:
            seen = during(node, player) if during is not None else None
            _, player_err = player.communicate(timeout=120)
        finally:
            _stop(player, signal.SIGTERM)
    finally:
        _stop(node)
        node_log.close()
    log = (out / "node.log").read_text()
    assert player.returncode == 0, f"player failed:\n{player_err}\nnode:\n{log}"
    assert node.returncode == 0, f"node exited {node.returncode}:\n{log}"
    return json.loads(summary_path.read_text()), record, seen


def _first_live_decision(port: int) -> Any:
    """Connect to the node's Foxglove live view as a viewer would (it starts with the first
    tactile message) and decode the first ``/letgo/decision`` it streams."""
    import asyncio

    pytest.importorskip("websockets")
    from test_live import Client, connect_when_up

    async def run() -> Any:
        ws = await connect_when_up(port, time.monotonic() + 30, "the node's live view")
        async with ws:
            client = Client(ws)
            await client.handshake(1)
            while "/letgo/decision" not in client.channels:
                await client.handshake(len(client.channels) + 1)
            (sub,) = await client.subscribe(["/letgo/decision"])
            while True:
                got, _, data = await asyncio.wait_for(client.binary(), 30)
                if got == sub:
                    return client.decode("/letgo/decision", data)

    return asyncio.run(run())


def _offline_release(path: Path) -> float | None:
    model = GaussianDirectionClassifier.load(MODEL)
    return replay_recording(path, model, path.parent / "replay")["release_time"]


def test_biotac_all_md5_is_the_real_packages() -> None:
    assert ROS_PY is not None
    code = (
        "from letgo.ros1.messages import sr_robot_msgs, letgo_msgs;"
        "print(sr_robot_msgs()['BiotacAll']._md5sum);"
        "print(sorted(letgo_msgs()))"
    )
    out = subprocess.run([ROS_PY, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    md5, types = out.stdout.splitlines()
    assert md5 == "e27dd065f854b80a2d092dd322ddfd40"
    assert {"HandoverAction", "HandoverActionGoal", "Decision", "Posterior"} <= set(eval(types))


def test_handover_through_real_ros_topics_and_the_action(
    ros_env: dict[str, str], recording: Path, recording_release_s: float | None, tmp_path: Path
) -> None:
    port = _free_port()
    summary, record, live = _handover(
        ros_env, recording, tmp_path / "run", foxglove_port=port,
        during=lambda _node, _player: _first_live_decision(port),
    )  # fmt: skip
    states = [s for _, s in summary["states"]]
    want = ["idle", "taring", "tared", "calibrating", "holding", "handover", "released"]
    assert [s for s in states if s in want][: len(want)] == want, states

    # The action's result, the release topic, and the core run offline on the same file agree.
    action = summary["action"]
    assert action["status"] == "succeeded" and action["released"] is True
    offline = recording_release_s
    assert offline is not None
    assert action["release_time_s"] == pytest.approx(summary["release_s"], abs=1e-6)
    assert action["release_time_s"] == pytest.approx(offline, abs=0.021)
    assert PULL_ONSET_S < action["release_time_s"] < PULL_ONSET_S + 1.0

    # Every handover frame was stepped: forces and decisions came back for each.
    n_handover = sum(f.timestamp_s >= 0.0 for f in read_recording(recording).frames)
    for finger, f in summary["forces"].items():
        assert f["n"] >= n_handover - 1 and f["finite"], finger
    decisions = summary["decisions"]
    assert len(decisions) >= n_handover - 1
    posts = [d["posterior"] for d in decisions if d["posterior"]]
    assert posts and np.allclose(np.sum(posts, axis=1), 1.0)
    assert not any(d["released"] for d in decisions if d["t"] < PULL_ONSET_S)
    # Efforts too, but their publishers keep only the newest command (queue 1: a controller
    # needs the latest), so on a busy machine some are superseded before they are sent.
    for name, e in summary["efforts"].items():
        assert e["n"] > 0 and e["finite"] and e["max_abs"] <= 2.0, name
    # Flexing FFJ3 holds; after the release it is driven the other way: the hand opens.
    holding = np.array(summary["efforts"]["ffj3"]["values"]) > 0
    opened_at = int(np.argmin(holding))  # the first opening command
    assert opened_at > 0 and holding[:opened_at].all() and not holding[opened_at:].any()

    # The node recorded what it saw and decided; offline replay of that file agrees exactly.
    files = sorted(record.glob("*.mcap"))
    assert len(files) == 1
    rec = read_recording(files[0])
    assert not rec.truncated and rec.metadata["released"] is True
    assert len(rec.decisions) == len(decisions)
    replayed = _offline_release(files[0])
    assert replayed == pytest.approx(action["release_time_s"], abs=1e-6)

    # Through ROS and back (tactile published -> decision received) for every frame. How
    # fast is `letgo ros1 play --out` 's business (docs/ros1.md): 1-2 ms p50 idle, 144 ms
    # with both cores busy, so no bound here could catch a 10x regression and survive load.
    lat = summary["decision_latency_ms"]
    print(f"decision latency through ROS: {lat}")
    assert lat["n"] >= n_handover - 1 and math.isfinite(lat["p50"])

    # The Foxglove live view streamed the decisions (CDR, decoded as a viewer would).
    assert live.released is False and live.fault == ""


def test_a_grasp_whose_thumb_does_not_oppose_warns_at_calibration_and_never_releases(
    ros_env: dict[str, str], recording: Path, recording_release_s: float | None, tmp_path: Path
) -> None:
    """A grasp read beyond ``ControllerConfig.max_contact_opposition_deg``, set here through
    the node's ``~controller`` parameter below what the cube pinch reads (5-25 degrees): the
    node says so when it calibrates, holds, and the recording's 4 N backward pull, which it
    otherwise hands over, does not release it."""
    assert recording_release_s is not None  # released with the default limit
    tight = "_controller:={max_contact_opposition_deg: 1.0}"
    summary, _, _ = _handover(ros_env, recording, tmp_path / "run", node_args=[tight])
    log = (tmp_path / "run" / "node.log").read_text()
    assert "from opposing the fingers" in log and "regrasp" in log, log
    assert "holding" in [s for _, s in summary["states"]]
    assert summary["release_s"] is None and summary["action"]["released"] is False
    assert summary["decisions"] and not any(d["released"] for d in summary["decisions"])


def test_sensor_loss_mid_pull_holds_and_never_releases(
    ros_env: dict[str, str], recording: Path, recording_release_s: float | None, tmp_path: Path
) -> None:
    offline = recording_release_s
    assert offline is not None and offline > 0.7  # the cut below is before the release
    stop_at = PULL_ONSET_S + 0.15
    summary, _, _ = _handover(ros_env, recording, tmp_path / "run", "--stop-after", str(stop_at))
    states = [s for _, s in summary["states"]]
    assert "handover" in states and states[-1] == "fault", states
    assert "released" not in states and summary["release_s"] is None
    assert summary["faults"] and summary["faults"][0].startswith("sensor stream lost")
    action = summary["action"]
    assert action["status"] == "aborted" and action["released"] is False
    # The player stops both topics at once: whichever watchdog sees it first (on a busy
    # machine the joint states' can) names it; both are the lost sensor stream.
    assert "no tactile data" in action["message"] or "no joint states" in action["message"]
    # Still holding: the watchdog keeps commanding the (flexing) holding efforts.
    ffj3 = summary["efforts"]["ffj3"]
    assert ffj3["n_after_last_frame"] >= 5
    assert all(v > 0 for v in ffj3["values"])
    assert not any(d["released"] for d in summary["decisions"])


def test_joint_states_stopping_mid_pull_holds_and_never_releases(
    ros_env: dict[str, str], recording: Path, tmp_path: Path
) -> None:
    """The joint driver stalls while the tactile stream goes on: the frames wait for joint
    states of their time, and the watchdog declares the joint topic lost."""
    stop_at = PULL_ONSET_S + 0.15  # before the offline release (> 0.7 s, the test above)
    summary, _, _ = _handover(
        ros_env, recording, tmp_path / "run", "--stop-joints-after", str(stop_at)
    )
    states = [s for _, s in summary["states"]]
    assert "handover" in states and "fault" in states and "released" not in states, states
    assert summary["faults"][0].startswith("sensor stream lost: no joint states for")
    assert summary["action"]["status"] == "aborted" and summary["release_s"] is None
    assert not any(d["released"] for d in summary["decisions"])
    assert all(v > 0 for v in summary["efforts"]["ffj3"]["values"])  # flexing: holding


def test_cancelled_handover_keeps_holding_through_the_pull(
    ros_env: dict[str, str], recording: Path, tmp_path: Path
) -> None:
    cancel_at = PULL_ONSET_S + 0.05  # the pull goes on for 2 s after this: it must not release
    summary, _, _ = _handover(
        ros_env, recording, tmp_path / "run", "--cancel-after", str(cancel_at)
    )
    # (the stream's end is a sensor loss: a fault after the last frame, not before)
    states = [s for t, s in summary["states"] if t <= summary["last_frame_wall_s"]]
    assert states[-2:] == ["handover", "holding"] and "released" not in states, states
    action = summary["action"]
    assert action["status"] == "preempted" and action["released"] is False
    assert summary["release_s"] is None
    assert not any(d["released"] for d in summary["decisions"])
    assert all(v > 0 for v in summary["efforts"]["ffj3"]["values"])  # flexing: holding


SOAK_S = float(os.environ.get("LETGO_SOAK_S", "120"))
"""The soak's length in the suite; ``LETGO_SOAK_S=1800 pytest tests/test_ros1_node.py -k soak``
runs it longer (docs/ros1.md)."""


def _rss_kB(pid: int) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    raise RuntimeError(f"no VmRSS for {pid}")


def test_soak_at_100_hz_every_frame_in_order_and_flat_memory(
    ros_env: dict[str, str], recording: Path, tmp_path: Path
) -> None:
    """The player drives the node at the hand's 100 Hz for SOAK_S s of holding (the
    calibration's frames back and forth): the node's own recording holds every frame, in
    order, at the recording's spacing, no fault comes, and the node's memory stays flat."""

    def sample(node: subprocess.Popen, player: subprocess.Popen) -> list[tuple[float, int]]:
        got, t0 = [], time.monotonic()
        while player.poll() is None and node.poll() is None:
            got.append((time.monotonic() - t0, _rss_kB(node.pid)))
            time.sleep(1.0)
        return got

    summary, record, rss = _handover(
        ros_env, recording, tmp_path / "run", "--speed", "1", "--soak", str(SOAK_S),
        during=sample,
    )  # fmt: skip
    states = [s for t, s in summary["states"] if t <= summary["last_frame_wall_s"]]
    assert states[-1] == "holding" and "fault" not in states, states
    (rec_file,) = sorted(record.glob("*.mcap"))
    held = [f.timestamp_s for f in read_recording(rec_file).frames if f.timestamp_s >= -1e-6]
    n = round(SOAK_S / 0.01)
    # Stepped frames, 10 ms apart (none dropped, none reordered), up to the player's last:
    # all n of the soak (and the calibration's last few, if the node finished calibrating
    # a frame or two before the player's last calibration frame).
    np.testing.assert_allclose(np.diff(held), 0.01, atol=1e-6)
    assert n <= len(held) <= n + 10, (len(held), n)
    last = max(d["t"] for d in summary["decisions"])
    assert last == pytest.approx((n - 1) * 0.01, abs=1e-6)
    # Memory after the first quarter (imports, buffers, the recorder's first chunks) is flat.
    late = [kb for t, kb in rss if t >= 0.25 * SOAK_S]
    growth_MB = (max(late) - late[0]) / 1024
    print(f"soak {SOAK_S:.0f} s: {n} frames, node RSS {late[0] / 1024:.1f} MB, "
          f"growth {growth_MB:.2f} MB after the first quarter")  # fmt: skip
    assert growth_MB < 8.0


@pytest.mark.parametrize("topic", ["tactile", "joints"])
def test_a_topic_that_stops_and_comes_back_holds_until_the_fault_is_cleared(
    ros_env: dict[str, str], recording: Path, tmp_path: Path, topic: str
) -> None:
    """A topic stops for 2.5 s of recording time (1.25 s at speed 2, beyond the watchdog's
    1 s) during the pull and comes back: the node faults, holds and does not re-arm when the
    data return; once the fault is cleared it holds again, with no handover armed."""
    summary, _, _ = _handover(
        ros_env, recording, tmp_path / "run", "--pause", topic, "0.1", "2.5",
        "--clear-fault-at", "2.75",
    )  # fmt: skip
    what = "tactile data" if topic == "tactile" else "joint states"
    assert summary["faults"][0].startswith(f"sensor stream lost: no {what}"), summary["faults"]
    assert summary["calls"]["clear_fault"].startswith("fault cleared")
    states = [s for t, s in summary["states"] if t <= summary["last_frame_wall_s"]]
    assert states[-3:] == ["handover", "fault", "holding"] and "released" not in states, states
    assert summary["action"]["status"] == "aborted" and summary["release_s"] is None
    # After the clear the frames are stepped without a fault again.
    late = [d for d in summary["decisions"] if d["t"] > 2.8]
    assert late and not any(d["fault"] or d["released"] for d in late)
    assert all(v > 0 for v in summary["efforts"]["ffj3"]["values"])  # flexing: holding
