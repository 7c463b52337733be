"""The letgo ROS 1 node: the handover controller on a Shadow hand's own topics.

::

    /rh/tactile (BiotacAll) --+
    /joint_states ------------+--> HandoverController.step --> /sh_rh_<joint>_effort_controller/...
                                                           +-> /letgo/contact_force/{TH,FF,MF}
                                                           +-> /letgo/decision, posterior, release
    services /letgo/tare, /letgo/calibrate, /letgo/reset, /letgo/clear_fault (std_srvs/Trigger)
    action   /letgo/handover (letgo/HandoverAction: goal direction + t_th; feedback posterior;
                             result released + release time; cancel)
    state    /letgo/state, /letgo/fault (std_msgs/String, latched)

A handover, as the node sees it (state on ``/letgo/state``)::

    idle --tare--> taring --(tare_s of frames)--> tared --calibrate--> calibrating
         --(calibration_s of frames)--> holding --goal--> handover --pull--> released
                                             ^--cancel--'
    any running state --bad frame or no tactile data for sensor_timeout_s--> fault

Safety: the node releases only while a handover goal is active (otherwise the release rule runs
with ``t_th = inf``), and a fault -- a bad frame (the core's checks), tactile data that stop
arriving, a message of the wrong layout -- latches: the node keeps publishing the holding
efforts, aborts the goal and never releases, until ``clear_fault``. Time for the core is the
messages' header stamps; the sensor watchdog uses the node's monotonic clock.

Calibration takes the hold efforts from the measured ``JointState.effort`` over the calibration
window (or the ``hold_efforts_Nm`` parameter): on the real hand the grasp is closed by
whatever held it before (its position or effort controllers), and the node takes over when the
calibration completes. Switch the hand to its effort controllers first (README).

Needs Debian's ROS 1 Python packages (``rospy``, ``actionlib``, ``std_srvs``...): run it with
``/usr/bin/python3`` or a venv made with ``--system-site-packages`` (``scripts/setup-ros1.sh``).
"""

from __future__ import annotations

import dataclasses
import enum
import math
import threading
import time
from collections import deque
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from letgo.core.calibration import CalibrationError
from letgo.core.classifier import GaussianDirectionClassifier
from letgo.core.controller import ControllerConfig, HandoverController, StepResult, covered_s
from letgo.core.faults import Fault, FaultKind
from letgo.core.frames import FINGERS, JOINT_NAMES, FrameError, SensorFrame
from letgo.io.messages import (
    CONTACT_FORCE_TOPIC_PREFIX,
    DECISION_TOPIC,
    FINGERTIP_FRAME_IDS,
    JOINT_STATES_TOPIC,
    POSTERIOR_TOPIC,
    TACTILE_TOPIC,
)
from letgo.io.recording import RecordingWriter
from letgo.ros1.bridge import (
    DEFAULT_EFFORT_TOPIC,
    EFFORT_CONTROLLERS,
    BridgeError,
    JointStateMap,
    biotac_arrays,
    effort_commands,
)


class State(enum.Enum):
    IDLE = "idle"
    TARING = "taring"
    TARED = "tared"
    CALIBRATING = "calibrating"
    HOLDING = "holding"
    HANDOVER = "handover"
    RELEASED = "released"
    FAULT = "fault"


RUNNING = (State.HOLDING, State.HANDOVER, State.RELEASED, State.FAULT)
"""States in which the node steps the controller and commands efforts."""


@dataclass(frozen=True)
class NodeParams:
    """The node's parameters (ROS private parameters ``~name`` override these defaults).

    Attributes:
        tactile_topic, joint_states_topic: the hand's topics.
        joint_prefix: prefix of the joint names in ``JointState`` (``rh_`` for a right hand).
        effort_topic: effort command topic per controller, ``{joint}`` replaced by ``ffj0``...
        effort_controllers: the effort controllers and the joints each drives (their efforts
            are averaged: a coupled tendon); default the Shadow hand's
            (:data:`letgo.ros1.bridge.EFFORT_CONTROLLERS`).
        effort_units_per_Nm: driver effort units per newton metre (1: the driver takes N m).
        tare_s: no-contact data for ``tare`` (the core needs at least 0.5 s).
        calibration_s: steady-grasp data for ``calibrate`` (the core needs at least 5 s).
        sensor_timeout_s: no tactile or no joint-state message for this long while running is
            a fault (``SENSOR_LOST``).
        watchdog_hz: how often the watchdog looks, and republishes holding efforts in a fault.
        feedback_hz: action feedback rate.
        direction, t_th_s: defaults for a goal that leaves them empty.
        hold_efforts_Nm: 15 efforts to calibrate with instead of the measured ones.
        base_frame: frame id of the base-frame quantities.
    """

    tactile_topic: str = TACTILE_TOPIC
    joint_states_topic: str = JOINT_STATES_TOPIC
    joint_prefix: str = "rh_"
    effort_topic: str = DEFAULT_EFFORT_TOPIC
    effort_controllers: dict[str, tuple[str, ...]] = dataclasses.field(
        default_factory=lambda: dict(EFFORT_CONTROLLERS)
    )
    effort_units_per_Nm: float = 1.0
    tare_s: float = 0.5
    calibration_s: float = 5.0
    sensor_timeout_s: float = 0.1
    watchdog_hz: float = 50.0
    feedback_hz: float = 20.0
    direction: str = "back"
    t_th_s: float = 0.25
    hold_efforts_Nm: tuple[float, ...] | None = None
    base_frame: str = "rh_forearm"

    def __post_init__(self) -> None:
        positive = ("effort_units_per_Nm", "tare_s", "calibration_s", "sensor_timeout_s")
        for name in (*positive, "watchdog_hz", "feedback_hz"):
            if not getattr(self, name) > 0:
                raise ValueError(f"parameter {name} must be positive, got {getattr(self, name)}")
        if "{joint}" not in self.effort_topic:
            raise ValueError("parameter effort_topic must contain '{joint}'")
        unknown = {j for js in self.effort_controllers.values() for j in js} - set(JOINT_NAMES)
        if unknown or not self.effort_controllers:
            raise ValueError(f"parameter effort_controllers names unknown joints {unknown}")
        if self.hold_efforts_Nm is not None and len(self.hold_efforts_Nm) != 15:
            raise ValueError("parameter hold_efforts_Nm must have 15 values")

    @classmethod
    def from_ros(cls, defaults: NodeParams | None = None) -> NodeParams:
        import rospy

        base = defaults or cls()
        values: dict[str, Any] = {}
        for f in dataclasses.fields(cls):
            value = rospy.get_param("~" + f.name, getattr(base, f.name))
            if isinstance(value, list):
                value = tuple(value)
            elif isinstance(value, dict):
                value = {str(k): tuple(v) for k, v in value.items()}
            values[f.name] = value
        return cls(**values)


def controller_config_from(overrides: Mapping[str, Any] | None) -> ControllerConfig:
    """letgo's ``ControllerConfig`` with the ``~controller`` parameter's overrides, a mapping
    of field names to values (``_controller:="{release_rule: sequential}"``, or a dict in a
    launch file); lists become tuples. An unknown name is refused, never ignored."""
    try:
        return ControllerConfig().with_overrides(overrides)
    except ValueError as exc:
        raise ValueError(f"parameter controller: {exc}") from exc


class HandoverNode:
    """The ROS plumbing around one :class:`HandoverController` (see the module docstring).

    Args:
        params: topics, durations and defaults.
        model: the direction model; without one the node holds but refuses handover goals.
        config: the controller's tunables (``release_direction`` and ``t_th_s`` are set per
            goal).
        record_dir: if given, one MCAP recording per calibrated grasp is written there, in the
            format of ``letgo collect`` (``letgo replay`` replays it).
        foxglove_port: if given, a Foxglove live view (:class:`letgo.io.live.LiveView`, on
            127.0.0.1, 0 for a free port) streams every frame and step with the recordings'
            channels; it starts with the first tactile message (its time base).
    """

    def __init__(
        self,
        params: NodeParams,
        model: GaussianDirectionClassifier | None,
        config: ControllerConfig | None = None,
        record_dir: str | Path | None = None,
        foxglove_port: int | None = None,
    ) -> None:
        import actionlib
        import rospy
        from geometry_msgs.msg import WrenchStamped
        from sensor_msgs.msg import JointState
        from std_msgs.msg import Float64, String
        from std_msgs.msg import Time as TimeMsg
        from std_srvs.srv import Trigger

        from letgo.ros1.messages import letgo_msgs, sr_robot_msgs

        self._rospy = rospy
        self.params = params
        self.model = model
        self.msgs = letgo_msgs()
        self._Float64, self._String, self._Wrench = Float64, String, WrenchStamped
        self._TimeMsg = TimeMsg
        self.record_dir = None if record_dir is None else Path(record_dir)
        base_config = config or ControllerConfig()
        if model is not None:  # the feature pipeline the model was trained with
            base_config = base_config.for_model(model)
        self._idle_config = dataclasses.replace(base_config, t_th_s=math.inf)
        self.ctl = HandoverController(model=model, config=self._idle_config)
        self.joints = JointStateMap(params.joint_prefix)

        self._lock = threading.RLock()  # always through _locked()
        self.state = State.IDLE
        self._q: np.ndarray | None = None
        # The recent joint states (header stamp, angles), and the tactile messages (with their
        # stamps) waiting for a joint state of their time: the two topics arrive on two
        # threads, and after a stall (the end of a calibration takes ~40 ms) one lags the
        # other. Each tactile frame is stepped, in order, once a joint state at or after its
        # stamp has come, with the joint state nearest to it in time; if none comes within
        # sensor_timeout_s the joint topic is lost (a fault) and the waiting frames are dropped.
        self._joint_history: deque[tuple[int, np.ndarray]] = deque(maxlen=512)  # stamps in ns
        self._waiting: deque[tuple[Any, Any]] = deque()
        self._last_joints = time.monotonic()
        self._effort: np.ndarray | None = None
        self._last_tactile = time.monotonic()
        self._buffer: list[SensorFrame] = []
        self._buffer_efforts: list[np.ndarray] = []
        self._tare_frames: list[SensorFrame] = []
        self._calib_frames: list[SensorFrame] = []
        self._hold_efforts: np.ndarray | None = None
        self._recorder: RecordingWriter | None = None
        self._backlog: deque[tuple[SensorFrame, StepResult | None]] = deque()
        self._t0 = 0.0
        self._origin = None  # rospy.Time of the first tactile message
        self._foxglove_port = foxglove_port
        self.live = None  # the LiveView, once the first message set the time base
        self._last_feedback = -math.inf
        self._pending: tuple[str, float] | None = None  # a goal waiting for calibration

        latched = {"queue_size": 10, "latch": True}  # 10: transitions microseconds apart
        self._pub_state = rospy.Publisher("/letgo/state", String, **latched)
        self._pub_fault = rospy.Publisher("/letgo/fault", String, **latched)
        self._pub_release = rospy.Publisher("/letgo/release", TimeMsg, **latched)
        self._pub_decision = rospy.Publisher(DECISION_TOPIC, self.msgs["Decision"], queue_size=100)
        self._pub_posterior = rospy.Publisher(
            POSTERIOR_TOPIC, self.msgs["Posterior"], queue_size=100
        )
        self._pub_forces = [
            rospy.Publisher(CONTACT_FORCE_TOPIC_PREFIX + f, WrenchStamped, queue_size=100)
            for f in FINGERS
        ]
        self._pub_efforts = {
            name: rospy.Publisher(params.effort_topic.format(joint=name), Float64, queue_size=1)
            for name in params.effort_controllers
        }
        self._server = actionlib.SimpleActionServer(
            "/letgo/handover", self.msgs["HandoverAction"], auto_start=False
        )
        self._server.register_goal_callback(self._on_goal)
        self._server.register_preempt_callback(self._on_preempt)
        for name, fn in (
            ("tare", self._srv_tare),
            ("calibrate", self._srv_calibrate),
            ("reset", self._srv_reset),
            ("clear_fault", self._srv_clear_fault),
        ):
            rospy.Service(f"/letgo/{name}", Trigger, self._trigger(fn))
        rospy.Subscriber(  # 100, as the tactile: a dropped joint state leaves a frame unpaired
            params.joint_states_topic, JointState, self._on_joints, queue_size=100,
            tcp_nodelay=True,
        )  # fmt: skip
        rospy.Subscriber(
            params.tactile_topic,
            sr_robot_msgs()["BiotacAll"],
            self._on_tactile,
            queue_size=100,
            tcp_nodelay=True,  # every frame, in order: a dropped one is a gap
        )
        self._server.start()
        self._set_state(State.IDLE)
        self._timer = rospy.Timer(rospy.Duration(1.0 / params.watchdog_hz), self._watchdog)

    # -- state -------------------------------------------------------------------------------
    @contextmanager
    def _locked(self) -> Iterator[None]:
        """The node's lock, taken after the action server's: actionlib calls the goal and
        preempt callbacks holding its own lock, and the frame thread calls actionlib (result,
        feedback) holding the node's, so taking them in one order everywhere rules out a
        deadlock (actionlib's own rule for its locks)."""
        with self._server.action_server.lock, self._lock:
            yield

    def _set_state(self, state: State) -> None:
        self.state = state
        self._pub_state.publish(self._String(state.value))

    def _trigger(self, fn):
        from std_srvs.srv import TriggerResponse

        def handle(_req):
            with self._locked():
                ok, message = fn()
            self._rospy.loginfo("letgo: %s", message)
            return TriggerResponse(success=ok, message=message)

        return handle

    def _srv_tare(self) -> tuple[bool, str]:
        if self.state not in (State.IDLE, State.TARED, State.RELEASED):
            return False, f"tare needs an empty hand (state {self.state.value}); reset first"
        self._close_recording()
        self._buffer = []
        self._set_state(State.TARING)
        return True, f"taring on {self.params.tare_s} s of frames: the hand must touch nothing"

    def _srv_calibrate(self) -> tuple[bool, str]:
        if self.state is not State.TARED:
            return False, f"calibrate needs a tared hand (state {self.state.value})"
        self._buffer, self._buffer_efforts = [], []
        self._set_state(State.CALIBRATING)
        return True, f"calibrating on {self.params.calibration_s} s of a steady grasp"

    def _srv_reset(self) -> tuple[bool, str]:
        """Stop commanding (the effort controllers keep the last command: still holding)."""
        self._end_goal(False, "reset")
        self._close_recording()
        self._set_state(State.TARED if self.ctl.sensor_rest is not None else State.IDLE)
        return True, "reset: no longer commanding efforts; calibrate for the next grasp"

    def _srv_clear_fault(self) -> tuple[bool, str]:
        if self.state is not State.FAULT:
            return False, f"no fault to clear (state {self.state.value})"
        self.ctl.config = self._idle_config  # re-armed holding: a handover needs a new goal
        self.ctl.clear_fault()  # keeps a release that happened before the fault
        self._set_state(State.RELEASED if self.ctl.released else State.HOLDING)
        self._pub_fault.publish(self._String(""))
        self._last_tactile = self._last_joints = time.monotonic()  # both must come (again)
        return True, "fault cleared: holding, no handover armed"

    # -- action ------------------------------------------------------------------------------
    def _result(self, released: bool, message: str, stamp=None):
        r = self.msgs["HandoverResult"]()
        r.released, r.message = released, message
        if stamp is not None:
            r.release_time = stamp
        return r

    def _on_goal(self) -> None:
        with self._locked():
            goal = self._server.accept_new_goal()
            direction = goal.direction or self.params.direction
            t_th = goal.t_th if goal.t_th > 0 else self.params.t_th_s
            problem = None
            if self.state not in (State.HOLDING, State.CALIBRATING):
                problem = f"cannot hand over in state {self.state.value}"
            elif self.model is None:
                problem = "no direction model: the node holds but never releases"
            elif direction not in self.model.classes:
                problem = f"direction {direction!r} is not a model class {self.model.classes}"
            elif not math.isfinite(t_th):
                problem = f"t_th must be finite, got {t_th}"
            if problem is not None:
                self._rospy.logwarn("letgo: goal refused: %s", problem)
                self._server.set_aborted(self._result(False, problem), problem)
                return
            self._pending = (direction, t_th)
            if self.state is State.HOLDING:
                self._arm()
            else:
                self._rospy.loginfo("letgo: handover goal waits for the calibration to finish")

    def _arm(self) -> None:
        assert self._pending is not None
        direction, t_th = self._pending
        self._pending = None
        self.ctl.config = dataclasses.replace(
            self._idle_config, release_direction=direction, t_th_s=t_th
        )
        self.ctl.arm()  # a new handover here: fresh windows, priors, clock; the rest at this pose
        self._set_state(State.HANDOVER)
        self._rospy.loginfo("letgo: handover armed: %s after %.3f s", direction, t_th)

    def _on_preempt(self) -> None:
        with self._locked():
            self._pending = None
            if self.state is State.HANDOVER:
                self._disarm()
                self._set_state(State.HOLDING)
            if self._server.is_active():
                self._server.set_preempted(self._result(False, "cancelled"), "cancelled")

    def _disarm(self) -> None:
        self.ctl.config = self._idle_config
        self.ctl.reset()

    def _end_goal(self, released: bool, message: str, stamp=None) -> None:
        self._pending = None
        if not self._server.is_active():
            return
        if released:
            self._server.set_succeeded(self._result(True, message, stamp), message)
        else:
            self._server.set_aborted(self._result(False, message), message)

    # -- data --------------------------------------------------------------------------------
    def _on_joints(self, msg) -> None:
        try:
            q = self.joints.positions_rad(msg.name, msg.position)
            tau = self.joints.efforts_Nm(msg.name, msg.effort, self.params.effort_units_per_Nm)
        except BridgeError as exc:
            self._rospy.logerr_throttle(1.0, f"letgo: {exc}")
            return
        stamp = msg.header.stamp if not msg.header.stamp.is_zero() else self._rospy.Time.now()
        with self._locked():
            self._q, self._effort = q, tau
            self._joint_history.append((stamp.to_nsec(), q))  # ints: cheap to compare
            self._last_joints = time.monotonic()
            self._drain()

    def _frame(self, msg, stamp) -> SensorFrame:
        """A core frame, its time in seconds since the node's first tactile message.

        Relative, because a float of seconds since 1970 resolves only about 0.2 us, which is
        enough to move a frame in or out of a 50 ms window; the difference of two ROS times is
        exact to the nanosecond.
        """
        pdc, el = biotac_arrays(msg)
        if self._origin is None:
            self._origin = stamp
            if self._foxglove_port is not None:
                from letgo.io.live import LiveView

                self.live = LiveView(self._foxglove_port, time_base_ns=stamp.to_nsec())
                self._rospy.loginfo(f"letgo: Foxglove live view on {self.live.url}")
        # The joint state nearest in time, with its own time: the core refuses joint angles too
        # far from the frame's time (a driver that stalls, or stamps old data).
        t_ns = stamp.to_nsec()
        q_ns, q = self._joint_history[-1]
        for js in reversed(self._joint_history):  # newest first: stop at the first not after
            if abs(js[0] - t_ns) < abs(q_ns - t_ns):
                q_ns, q = js
            if js[0] <= t_ns:
                break
        t_s = (stamp - self._origin).to_sec()
        joints_t_s = t_s + (q_ns - t_ns) * 1e-9
        return SensorFrame.from_arrays(t_s, pdc, el, q, joints_t_s)

    def _on_tactile(self, msg) -> None:
        stamp = msg.header.stamp if not msg.header.stamp.is_zero() else self._rospy.Time.now()
        with self._locked():
            self._last_tactile = time.monotonic()
            if not self._joint_history:
                self._rospy.logwarn_throttle(1.0, "letgo: tactile data but no joint states yet")
                return
            self._waiting.append((msg, stamp))
            self._drain()

    def _drain(self) -> None:
        """Step the waiting tactile messages whose joint state has come (all in a fault, where
        the core holds whatever the frames say)."""
        newest = self._joint_history[-1][0] if self._joint_history else None
        while self._waiting:
            msg, stamp = self._waiting[0]
            late = newest is None or newest < stamp.to_nsec()
            if self.state is not State.FAULT and late:
                return  # the joint topic's silence is the watchdog's business
            self._waiting.popleft()
            self._take(msg, stamp)

    def _take(self, msg, stamp) -> None:
        """One tactile message with the joint state of its time."""
        try:
            frame = self._frame(msg, stamp)
        except (BridgeError, FrameError) as exc:
            self._problem(f"bad tactile message: {exc}", FaultKind.NONFINITE)
            return
        if self.live is not None:
            self.live.write_frame(frame)
        if self.state is State.TARING:
            self._collect(frame, self.params.tare_s, self._finish_tare)
        elif self.state is State.CALIBRATING:
            if self._effort is not None:
                self._buffer_efforts.append(self._effort)
            self._collect(frame, self.params.calibration_s, self._finish_calibration)
        elif self.state in RUNNING:
            self._run(frame, msg.header.stamp)

    def _collect(self, frame: SensorFrame, duration_s: float, finish) -> None:
        self._buffer.append(frame)
        # the controller's own measure, so that what completes here is never refused there
        if len(self._buffer) > 1 and covered_s([f.timestamp_s for f in self._buffer]) >= (
            duration_s - 1e-9
        ):
            frames, self._buffer = self._buffer, []
            finish(frames)

    def _finish_tare(self, frames: list[SensorFrame]) -> None:
        try:
            self.ctl.tare(frames)
        except CalibrationError as exc:
            self._rospy.logerr(f"letgo: tare failed: {exc}")
            self._set_state(State.IDLE)
            return
        self._tare_frames = frames
        self._set_state(State.TARED)

    def _finish_calibration(self, frames: list[SensorFrame]) -> None:
        p = self.params
        if p.hold_efforts_Nm is not None:
            hold = np.asarray(p.hold_efforts_Nm, dtype=np.float64)
        elif self._buffer_efforts:
            hold = np.mean(self._buffer_efforts, axis=0)
        else:
            hold = None
            self._rospy.logwarn("letgo: no measured efforts: calibrating without hold efforts")
        self.ctl.config = self._idle_config
        try:
            self.ctl.calibrate(frames, hold_efforts_Nm=hold)
        except CalibrationError as exc:
            self._rospy.logerr(f"letgo: calibration failed: {exc}")
            self._set_state(State.TARED)
            self._end_goal(False, f"calibration failed: {exc}")
            return
        opposition = self.ctl.calibration.contact_opposition_deg  # type: ignore[union-attr]
        if not self._idle_config.grasp_opposes(opposition):
            self._rospy.logwarn(
                f"letgo: the thumb is {opposition:.0f} deg from opposing the fingers (limit "
                f"{self._idle_config.max_contact_opposition_deg:.0f}): this grasp will hold "
                "but never be handed over; regrasp"
            )
        self._hold_efforts = hold
        self._calib_frames = frames
        self._last_tactile = self._last_joints = time.monotonic()
        self._set_state(State.HOLDING)
        self._open_recording()
        if self._pending is not None and self._server.is_active():
            self._arm()

    def _run(self, frame: SensorFrame, stamp) -> None:
        r = self.ctl.step(frame)
        self._publish(r, stamp)
        if self.live is not None:
            self.live.write_step(r, self.model.classes if self.model is not None else ())
        if self._recorder is not None:
            self._record(frame, r)
        if r.fault is not None and self.state is not State.FAULT:
            self._fault(r.fault)
        elif r.released and self.state is State.HANDOVER:
            self._set_state(State.RELEASED)
            self._pub_release.publish(self._TimeMsg(stamp))
            self._end_goal(True, f"released on {r.direction}", stamp)
        elif self.state is State.HANDOVER:
            now = time.monotonic()
            if now - self._last_feedback >= 1.0 / self.params.feedback_hz:
                self._last_feedback = now
                fb = self.msgs["HandoverFeedback"]()
                if r.posterior is not None and self.model is not None:
                    fb.classes, fb.posterior = list(self.model.classes), r.posterior.tolist()
                fb.direction = r.direction or ""
                self._server.publish_feedback(fb)

    def _problem(self, message: str, kind: FaultKind) -> None:
        """Bad or missing data: a fault while running; a restart of a tare or calibration."""
        if self.state in RUNNING:
            self._fault(Fault(kind, message, self._rospy.get_time()))
        elif self.state in (State.TARING, State.CALIBRATING):
            self._rospy.logerr(f"letgo: {self.state.value} abandoned: {message}")
            self._buffer = []
            self._set_state(State.IDLE if self.state is State.TARING else State.TARED)
            self._end_goal(False, message)
        else:
            self._rospy.logerr_throttle(1.0, f"letgo: {message}")

    def _fault(self, fault: Fault) -> None:
        """Latch a fault: hold, say so, end the goal unreleased."""
        r = self.ctl.latch_fault(fault)
        self._publish_efforts(r)
        self._rospy.logerr(f"letgo: fault, holding: {fault.message}")
        self._set_state(State.FAULT)
        self._pub_fault.publish(self._String(f"{fault.kind.value}: {fault.message}"))
        self._end_goal(False, f"fault: {fault.message}")

    def _watchdog(self, _event) -> None:
        with self._locked():
            now, timeout = time.monotonic(), self.params.sensor_timeout_s
            # Either stream: without joint states the frames would carry stale angles.
            what, silent = "tactile data", now - self._last_tactile
            if silent <= timeout:
                what, silent = "joint states", now - self._last_joints
                if silent <= timeout:
                    return
            if self.state is State.FAULT:  # keep holding while nothing else commands
                assert self.ctl.fault is not None
                self._publish_efforts(self.ctl.latch_fault(self.ctl.fault))
            elif self.state in RUNNING or self._buffer or self._waiting:
                self._problem(f"no {what} for {silent:.3f} s", FaultKind.SENSOR_LOST)
            if self._waiting:  # frames whose joint states never came: nothing to step them on
                self._rospy.logwarn(f"letgo: {len(self._waiting)} frames had no joint state")
                self._waiting.clear()

    # -- output ------------------------------------------------------------------------------
    def _publish_efforts(self, r: StepResult) -> None:
        p = self.params
        commands = effort_commands(r.efforts_Nm, p.effort_units_per_Nm, p.effort_controllers)
        for name, value in commands.items():
            self._pub_efforts[name].publish(self._Float64(value))

    def _publish(self, r: StepResult, stamp) -> None:
        self._publish_efforts(r)
        for j, pub in enumerate(self._pub_forces):
            w = self._Wrench()
            w.header.stamp, w.header.frame_id = stamp, FINGERTIP_FRAME_IDS[j]
            w.wrench.force.x, w.wrench.force.y, w.wrench.force.z = r.tip_force_E_N[j].tolist()
            pub.publish(w)
        if r.posterior is not None and self.model is not None:
            p = self.msgs["Posterior"]()
            p.header.stamp, p.header.frame_id = stamp, self.params.base_frame
            p.classes, p.probabilities = list(self.model.classes), r.posterior.tolist()
            self._pub_posterior.publish(p)
        d = self.msgs["Decision"]()
        d.header.stamp, d.header.frame_id = stamp, self.params.base_frame
        d.direction = r.direction or ""
        d.event, d.released, d.load_change = bool(r.event), bool(r.released), float(r.load_change)
        d.fault = "" if r.fault is None else r.fault.message
        self._pub_decision.publish(d)

    # -- recording ---------------------------------------------------------------------------
    def _open_recording(self) -> None:
        """One file per calibrated grasp, laid out like a simulated trial: handover time 0 is
        the first controlled frame, tare and calibration frames before it."""
        if self.record_dir is None:
            return
        self.record_dir.mkdir(parents=True, exist_ok=True)
        self._t0 = self._calib_frames[-1].timestamp_s + float(
            np.median(np.diff([f.timestamp_s for f in self._calib_frames]))
        )
        assert self._origin is not None
        base_ns = self._origin.to_nsec() + round(self._t0 * 1e9)
        path = self.record_dir / f"handover-{base_ns}.mcap"
        meta: dict[str, Any] = {
            "source": "letgo ros1 node",
            "tare_end_s": self._tare_frames[-1].timestamp_s - self._t0 + 1e-6,
            "calibration_start_s": self._calib_frames[0].timestamp_s - self._t0 - 1e-6,
            "classes": list(self.model.classes) if self.model is not None else [],
        }
        if self._hold_efforts is not None:
            meta["hold_efforts_Nm"] = self._hold_efforts.tolist()
        if self.ctl.force_models is not None:  # the hand's calibration: `letgo replay` uses it
            meta["force_models"] = self.ctl.force_models.to_json()
        self._recorder = RecordingWriter(path, meta, time_base_ns=base_ns)
        # The tare and calibration frames (several hundred) are written a few per frame from
        # here on, not all at once: at once they stalled the loop for about 60 ms.
        self._backlog.extend((f, None) for f in (*self._tare_frames, *self._calib_frames))
        self._rospy.loginfo(f"letgo: recording to {path}")

    def _record(self, frame: SensorFrame | None, r: StepResult | None, n: int = 8) -> None:
        """Queue this frame and step; write the oldest ``n`` queued (all when ``n`` is 0)."""
        assert self._recorder is not None
        if frame is not None:
            self._backlog.append((frame, r))
        classes = self.model.classes if self.model is not None else ()
        for _ in range(min(n, len(self._backlog)) if n else len(self._backlog)):
            f, step = self._backlog.popleft()
            self._recorder.write_frame(dataclasses.replace(f, timestamp_s=f.timestamp_s - self._t0))
            if step is not None:
                step = dataclasses.replace(step, timestamp_s=step.timestamp_s - self._t0)
                self._recorder.write_step(step, classes)

    def _close_recording(self) -> None:
        if self._recorder is not None:
            self._record(None, None, n=0)
            self._recorder.update_metadata(
                {"released": self.ctl.released, "state": self.state.value}
            )
            self._recorder.close()
            self._recorder = None

    def shutdown(self) -> None:
        with self._locked():
            self._timer.shutdown()
            self._close_recording()
            if self.live is not None:
                self.live.close()


def main(argv: Sequence[str] | None = None) -> int:
    """``letgo ros1 node``: start the node and spin until shut down (SIGINT)."""
    import argparse
    import sys

    import rospy

    argv = rospy.myargv(list(sys.argv[1:] if argv is None else argv))
    parser = argparse.ArgumentParser(prog="letgo ros1 node", description=__doc__.split("\n")[0])
    parser.add_argument("--model", help="direction model JSON (without: hold only)")
    parser.add_argument("--record", help="folder for one MCAP recording per grasp")
    parser.add_argument("--foxglove", action="store_true", help="stream to Foxglove (127.0.0.1)")
    parser.add_argument("--foxglove-port", type=int, default=8765, help="its port (0: free)")
    parser.add_argument(
        "--force-models",
        help="this hand's fingertip force models (a letgo force model file; default: the "
        "models letgo ships, fitted on real BioTACs); ControllerConfig.force_model_path",
    )
    args = parser.parse_args(argv)
    model = None
    if args.model:
        model = GaussianDirectionClassifier.load(args.model)
    rospy.init_node("letgo")
    port = args.foxglove_port if args.foxglove else None
    config = controller_config_from(rospy.get_param("~controller", {}))
    if args.force_models:
        config = dataclasses.replace(config, force_model_path=args.force_models)
    node = HandoverNode(
        NodeParams.from_ros(), model, config, record_dir=args.record, foxglove_port=port
    )
    rospy.on_shutdown(node.shutdown)
    rospy.loginfo("letgo: node up (%s)", "model loaded" if model else "no model: hold only")
    rospy.spin()
    return 0
