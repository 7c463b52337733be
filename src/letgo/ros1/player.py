"""Drive the node through a handover from a letgo recording, over real ROS topics.

``letgo ros1 play RECORDING`` publishes the recording's frames as the hand would
(``/rh/tactile`` as ``sr_robot_msgs/BiotacAll``, ``/joint_states`` with the recorded hold
efforts as the measured efforts), paced by their timestamps, and plays the operator: it calls
``/letgo/tare`` before the tare frames, ``/letgo/calibrate`` before the calibration frames,
sends a handover goal at time 0, and waits for the result. Meanwhile it listens to everything
the node publishes and writes a JSON summary: the states, the effort commands per controller,
the contact forces, the decisions, the release and the action's result.

Use it to dry-run the node on a desk, and (with ``--stop-after``) to see the node hold when the
tactile stream stops. Header stamps run at the recording's spacing from the player's start,
so ``--speed 2`` halves the wall time without changing what the core sees.
"""

from __future__ import annotations

import dataclasses
import json
import math
import threading
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from letgo.core.frames import JOINT_NAMES, SensorFrame
from letgo.io.messages import (
    BIOTAC_ALL_SLOTS,
    CONTACT_FORCE_TOPIC_PREFIX,
    DECISION_TOPIC,
    JOINT_STATES_TOPIC,
    POSTERIOR_TOPIC,
    SLOT_OF_FINGER,
    TACTILE_TOPIC,
)
from letgo.io.recording import read_recording
from letgo.ros1.bridge import DEFAULT_EFFORT_TOPIC, EFFORT_CONTROLLERS


class _Listener:
    """Everything the node publishes, as plain numbers (callbacks run on rospy threads)."""

    def __init__(self, base_s: float, effort_topic: str) -> None:
        import rospy
        from geometry_msgs.msg import WrenchStamped
        from std_msgs.msg import Float64, String
        from std_msgs.msg import Time as TimeMsg

        from letgo.ros1.messages import letgo_msgs

        self.base_s = base_s
        self.lock = threading.Lock()
        self.states: list[tuple[float, str]] = []
        self.faults: list[str] = []
        self.efforts: dict[str, list[tuple[float, float]]] = {n: [] for n in EFFORT_CONTROLLERS}
        self.forces: dict[str, list[list[float]]] = {f: [] for f in ("TH", "FF", "MF")}
        self.decisions: list[dict[str, Any]] = []
        self.posteriors: dict[float, list[float]] = {}  # by stamp
        self.release_s: float | None = None
        self.t0 = time.monotonic()
        sub = rospy.Subscriber
        sub("/letgo/state", String, lambda m: self._add(self.states, m.data))
        sub("/letgo/fault", String, lambda m: m.data and self._add(self.faults, m.data))
        sub("/letgo/release", TimeMsg, self._on_release)
        sub(DECISION_TOPIC, letgo_msgs()["Decision"], self._on_decision, queue_size=1000)
        sub(POSTERIOR_TOPIC, letgo_msgs()["Posterior"], self._on_posterior, queue_size=1000)
        for name in EFFORT_CONTROLLERS:
            sub(effort_topic.format(joint=name), Float64, self._effort(name), queue_size=1000)
        for f in self.forces:
            sub(CONTACT_FORCE_TOPIC_PREFIX + f, WrenchStamped, self._force(f), queue_size=1000)

    def now(self) -> float:
        return time.monotonic() - self.t0

    def _add(self, where: list, value: Any) -> None:
        with self.lock:
            where.append((self.now(), value) if where is self.states else value)

    def _on_release(self, m) -> None:
        with self.lock:
            self.release_s = m.data.to_sec() - self.base_s

    def _on_decision(self, m) -> None:
        arrived = time.monotonic()
        row = {
            "arrived": arrived,
            "t": m.header.stamp.to_sec() - self.base_s,
            "stamp_ns": m.header.stamp.to_nsec(),
            "direction": m.direction,
            "event": m.event,
            "released": m.released,
            "fault": m.fault,
        }
        with self.lock:
            self.decisions.append(row)

    def _on_posterior(self, m) -> None:
        with self.lock:
            self.posteriors[m.header.stamp.to_nsec()] = list(m.probabilities)

    def _effort(self, name: str):
        def cb(m) -> None:
            with self.lock:
                self.efforts[name].append((self.now(), m.data))

        return cb

    def _force(self, finger: str):
        def cb(m) -> None:
            f = m.wrench.force
            with self.lock:
                self.forces[finger].append([f.x, f.y, f.z])

        return cb


def _biotac_all(cls: dict[str, Any], frame: SensorFrame, stamp) -> Any:
    msg = cls["BiotacAll"]()
    msg.header.stamp = stamp
    tactiles = [cls["Biotac"]() for _ in BIOTAC_ALL_SLOTS]
    for j, slot in enumerate(SLOT_OF_FINGER):
        tactiles[slot].pdc = int(frame.pdc_counts[j])
        tactiles[slot].electrodes = [int(x) for x in frame.electrodes_counts[j]]
    for t in tactiles:
        if not t.electrodes:  # RF, LF: no sensor on these fingers in the handover
            t.electrodes = [0] * 19
    msg.tactiles = tactiles
    return msg


def _soak_frames(
    frames: list[SensorFrame], calibration_start_s: float, soak_s: float
) -> list[SensorFrame]:
    """The frames up to the end of calibration, then the calibration's frames forwards and
    backwards (no jump in any signal) for ``soak_s``, stamped on at the recording's spacing."""
    head = [f for f in frames if f.timestamp_s < 0.0]
    calib = [f for f in head if f.timestamp_s >= calibration_start_s]
    cycle = calib + calib[-2:0:-1]  # the turning frames once: never two identical in a row
    dt = float(np.median(np.diff([f.timestamp_s for f in calib])))
    n = round(soak_s / dt)
    return head + [
        dataclasses.replace(cycle[k % len(cycle)], timestamp_s=round(k * dt, 9)) for k in range(n)
    ]


def play(
    recording: str | Path,
    speed: float = 1.0,
    stop_after_s: float | None = None,
    direction: str = "",
    t_th_s: float = 0.0,
    effort_topic: str = DEFAULT_EFFORT_TOPIC,
    wait_s: float = 10.0,
    cancel_after_s: float | None = None,
    stop_joints_after_s: float | None = None,
    pause: tuple[str, float, float] | None = None,
    clear_fault_at_s: float | None = None,
    soak_s: float | None = None,
) -> dict[str, Any]:
    """Play one recording into a running node (see the module docstring); returns the summary.

    Args:
        recording: a letgo MCAP recording (tare, calibration and handover frames, with the
            ``tare_end_s``, ``calibration_start_s`` and ``hold_efforts_Nm`` metadata).
        speed: wall-clock speed-up of the publishing.
        stop_after_s: stop publishing at this handover time (a sensor-loss test).
        cancel_after_s: cancel the goal at this handover time (and play on).
        stop_joints_after_s: stop publishing ``/joint_states`` at this handover time while the
            tactile stream goes on (a stalled joint driver).
        pause: ``(topic, at_s, for_s)``: do not publish ``tactile`` or ``joints`` from handover
            time ``at_s`` for ``for_s`` seconds, then go on (a topic that stops and comes back).
        clear_fault_at_s: call ``/letgo/clear_fault`` at this handover time.
        soak_s: a soak test: after the calibration, play its frames back and forth (continuous
            signals, fresh stamps at the recording's spacing) for this long instead of the
            handover, and send no goal: the node holds throughout.
        direction, t_th_s: the goal (empty / 0: the node's defaults).
        wait_s: how long to wait for the node to come up, and for the result after the last
            frame.
    """
    import actionlib
    import rospy
    from actionlib.action_client import get_name_of_constant
    from actionlib_msgs.msg import GoalStatus
    from sensor_msgs.msg import JointState
    from std_srvs.srv import Trigger

    from letgo.ros1.messages import letgo_msgs, sr_robot_msgs

    if pause is not None and pause[0] not in ("tactile", "joints"):
        raise ValueError(f"pause: topic must be tactile or joints, got {pause[0]!r}")
    rec = read_recording(recording)
    meta = rec.metadata
    hold_list = [float(x) for x in meta["hold_efforts_Nm"]]
    sr, lg = sr_robot_msgs(), letgo_msgs()
    frames = [f for f in rec.frames if stop_after_s is None or f.timestamp_s < stop_after_s]
    if soak_s is not None:
        frames = _soak_frames(frames, meta["calibration_start_s"], soak_s)
    start = time.monotonic()
    base_s = rospy.get_time() - frames[0].timestamp_s + 0.5
    listener = _Listener(base_s, effort_topic)
    tactile = rospy.Publisher(TACTILE_TOPIC, sr["BiotacAll"], queue_size=100)
    joints = rospy.Publisher(JOINT_STATES_TOPIC, JointState, queue_size=100)
    services = {
        n: rospy.ServiceProxy(f"/letgo/{n}", Trigger) for n in ("tare", "calibrate", "clear_fault")
    }
    client = actionlib.SimpleActionClient("/letgo/handover", lg["HandoverAction"])
    for n in services:
        rospy.wait_for_service(f"/letgo/{n}", timeout=wait_s)
    if not client.wait_for_server(rospy.Duration(wait_s)):
        raise TimeoutError("the node's handover action server did not come up")
    deadline = time.monotonic() + wait_s
    while tactile.get_num_connections() == 0 or joints.get_num_connections() == 0:
        if time.monotonic() > deadline:
            raise TimeoutError("the node did not subscribe to the tactile and joint topics")
        time.sleep(0.02)
    while not listener.states:  # the latched state: the node's topics reach the listener
        if time.monotonic() > deadline:
            raise TimeoutError("no /letgo/state from the node")
        time.sleep(0.02)
    time.sleep(0.3)  # let the node's own subscriptions settle

    calls: dict[str, Any] = {}
    joint_names = ["rh_" + j for j in JOINT_NAMES]
    t_first = frames[0].timestamp_s
    wall0 = time.monotonic()
    goal_sent = cancelled = False
    sent: dict[int, float] = {}  # publish time of each tactile frame, by stamp
    for f in frames:
        if "tare" not in calls:
            calls["tare"] = services["tare"]().message
        if "calibrate" not in calls and f.timestamp_s >= meta["calibration_start_s"]:
            calls["calibrate"] = services["calibrate"]().message
        if "clear_fault" not in calls and f.timestamp_s >= (clear_fault_at_s or math.inf):
            calls["clear_fault"] = services["clear_fault"]().message
        if not goal_sent and soak_s is None and f.timestamp_s >= 0.0:
            goal = lg["HandoverGoal"](direction=direction, t_th=t_th_s)
            client.send_goal(goal)
            goal_sent = True
        if goal_sent and not cancelled and f.timestamp_s >= (cancel_after_s or math.inf):
            client.cancel_goal()
            cancelled = True
        delay = wall0 + (f.timestamp_s - t_first) / speed - time.monotonic()
        if delay > 0:
            time.sleep(delay)
        stamp = rospy.Time.from_sec(base_s + f.timestamp_s)
        js = JointState(name=joint_names, position=f.joint_positions_rad.tolist(), effort=hold_list)
        js.header.stamp = stamp
        paused = pause[0] if pause and pause[1] <= f.timestamp_s < pause[1] + pause[2] else None
        if paused != "joints" and f.timestamp_s < (stop_joints_after_s or math.inf):
            joints.publish(js)
        if paused != "tactile":
            sent[stamp.to_nsec()] = time.monotonic()
            tactile.publish(_biotac_all(sr, f, stamp))
    last_frame_wall = listener.now()
    result: dict[str, Any] = {"status": None}
    if goal_sent and client.wait_for_result(rospy.Duration(wait_s)):
        # (after a cancel the result came long before the last frame)
        r = client.get_result()
        result = {
            "status": get_name_of_constant(GoalStatus, client.get_state()).lower(),
            "released": bool(r.released) if r is not None else None,
            "release_time_s": (r.release_time.to_sec() - base_s)
            if r is not None and r.released
            else None,
            "message": r.message if r is not None else "",
        }
    time.sleep(0.3)  # the watchdog's holding efforts after a sensor loss, and late messages
    with listener.lock:
        timed = [d for d in listener.decisions if d["stamp_ns"] in sent]
        latency = [d["arrived"] - sent[d["stamp_ns"]] for d in timed]
        summary = {
            "decision_latency_ms": {
                "n": len(latency),
                "p50": 1e3 * float(np.percentile(latency, 50)) if latency else None,
                "p99": 1e3 * float(np.percentile(latency, 99)) if latency else None,
                "max": 1e3 * max(latency, default=math.nan),
                "slow_frames_t_s": [
                    d["t"] for d, x in zip(timed, latency, strict=True) if x > 0.01
                ],
            },
            "recording": str(recording),
            "frames_published": len(frames),
            "last_frame_s": frames[-1].timestamp_s,
            "last_frame_wall_s": last_frame_wall,
            "wall_s": time.monotonic() - start,
            "calls": calls,
            "states": listener.states,
            "faults": listener.faults,
            "release_s": listener.release_s,
            "action": result,
            "efforts": {
                n: {
                    "n": len(v),
                    "n_after_last_frame": sum(t > last_frame_wall + 0.05 for t, _ in v),
                    "last": v[-1][1] if v else None,
                    "finite": all(math.isfinite(x) for _, x in v),
                    "max_abs": max((abs(x) for _, x in v), default=None),
                    "values": [x for _, x in v],
                }
                for n, v in listener.efforts.items()
            },
            "forces": {
                f: {"n": len(v), "finite": bool(np.isfinite(v).all()) if v else False}
                for f, v in listener.forces.items()
            },
            "decisions": [
                {**d, "posterior": listener.posteriors.get(d["stamp_ns"]), "arrived": None}
                for d in listener.decisions
            ],
        }
    return summary


def main(argv: Sequence[str] | None = None) -> int:
    """``letgo ros1 play RECORDING [--out SUMMARY.json]``."""
    import argparse
    import sys

    import rospy

    argv = rospy.myargv(list(sys.argv[1:] if argv is None else argv))
    parser = argparse.ArgumentParser(prog="letgo ros1 play", description=__doc__.split("\n")[0])
    parser.add_argument("recording", help="a letgo .mcap recording")
    parser.add_argument("--speed", type=float, default=1.0, help="wall-clock speed-up")
    parser.add_argument("--stop-after", type=float, default=None, help="stop at this time (s)")
    parser.add_argument("--cancel-after", type=float, default=None, help="cancel at this time")
    parser.add_argument(
        "--stop-joints-after", type=float, default=None, help="stop /joint_states at this time"
    )
    parser.add_argument(
        "--pause", nargs=3, metavar=("TOPIC", "AT", "FOR"), default=None,
        help="stop publishing TOPIC (tactile or joints) at AT s for FOR s, then go on",
    )  # fmt: skip
    parser.add_argument("--clear-fault-at", type=float, default=None, help="clear a fault then")
    parser.add_argument(
        "--soak", type=float, default=None, metavar="S",
        help="hold for S s on the calibration's frames played back and forth (no goal)",
    )  # fmt: skip
    parser.add_argument("--direction", default="", help="goal direction (default: the node's)")
    parser.add_argument("--t-th", type=float, default=0.0, help="goal t_th (default: node's)")
    parser.add_argument("--out", help="write the summary JSON here (default: stdout)")
    args = parser.parse_args(argv)
    rospy.init_node("letgo_player", anonymous=True, disable_signals=True)
    summary = play(
        args.recording, args.speed, args.stop_after, args.direction, args.t_th,
        cancel_after_s=args.cancel_after, stop_joints_after_s=args.stop_joints_after,
        pause=None if args.pause is None else (args.pause[0], float(args.pause[1]),
                                               float(args.pause[2])),
        clear_fault_at_s=args.clear_fault_at, soak_s=args.soak,
    )  # fmt: skip
    text = json.dumps(summary)
    if args.out:
        Path(args.out).write_text(text)
    else:
        print(text)
    released = summary["action"].get("released")
    print(f"letgo ros1 play: {summary['action'].get('status')}, released {released}",
          file=sys.stderr)  # fmt: skip
    rospy.signal_shutdown("done")
    return 0
