"""letgo's ROS 2 messages: topics, definitions and their CDR encoding.

One encoding path for everything that publishes what letgo saw and decided: the recording
writer (:mod:`letgo.io.recording`, MCAP files) and the live view (:mod:`letgo.io.live`, a Foxglove
websocket server) both turn frames and core steps into the same messages here, through
:class:`MessageEncoder`. ``docs/recordings.md`` documents the topics and definitions.

Messages are little-endian plain CDR, byte for byte what rosbags and the ROS 2 middleware
produce, built from per-type templates in which only the stamp and the values change: a
general serialiser (rosbags, mcap-ros2-support) costs 3 to 10 times more per message, which
matters at seven or more messages per 10 ms frame. The tests check every type against
rosbags' serialiser and mcap-ros2-support's decoder.

Layer: above the core. Imports :mod:`letgo.core.frames` (and :mod:`letgo.core.controller`'s
``StepResult`` for type checking), never the simulator.
"""

from __future__ import annotations

import math
import struct
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Final

import numpy as np
from numpy.typing import NDArray

from letgo.core.frames import (
    FINGERS,
    JOINT_NAMES,
    N_ELECTRODES,
    N_JOINTS,
    SensorFrame,
    check_frame_shapes,
)

if TYPE_CHECKING:
    from letgo.core.controller import StepResult

# --------------------------------------------------------------------------------------------
# Topics and frames
# --------------------------------------------------------------------------------------------

TACTILE_TOPIC: Final = "/rh/tactile"
JOINT_STATES_TOPIC: Final = "/joint_states"
DECISION_TOPIC: Final = "/letgo/decision"
POSTERIOR_TOPIC: Final = "/letgo/posterior"
RECEIVER_WRENCH_TOPIC: Final = "/receiver/wrench"
"""The receiver's ground-truth wrench on the object (simulator truth, scoring only)."""
CONTACT_FORCE_TOPIC_PREFIX: Final = "/letgo/contact_force/"
"""Followed by the finger (``TH``, ``FF``, ``MF``): the core's per-finger force estimate."""

BIOTAC_ALL_SLOTS: Final[tuple[str, ...]] = ("FF", "MF", "RF", "LF", "TH")
"""Finger of each ``BiotacAll.tactiles`` slot, the Shadow driver's order."""
SLOT_OF_FINGER: Final[tuple[int, ...]] = tuple(BIOTAC_ALL_SLOTS.index(f) for f in FINGERS)
"""``BiotacAll`` slot of each letgo finger (TH, FF, MF): 4, 0, 1."""
JOINT_STATE_NAMES: Final[tuple[str, ...]] = tuple(f"rh_{j}" for j in JOINT_NAMES)
"""``JointState.name`` as the Shadow driver spells it, in
:data:`letgo.core.frames.JOINT_NAMES` order."""

TACTILE_FRAME_ID: Final = "rh_distal"
"""``header.frame_id`` of ``/rh/tactile`` (as in the public Shadow hand recordings)."""
FINGERTIP_FRAME_IDS: Final[tuple[str, ...]] = tuple(f"rh_{f.lower()}_biotac" for f in FINGERS)
"""``frame_id`` of the per-finger contact forces: the BioTAC frames E_j of ``docs/frames.md``."""

DEFAULT_TIME_BASE_NS: Final = 1_000_000_000 * 1_000_000_000
"""ROS time (ns) of trial time 0: 1e9 s, 2001-09-09T01:46:40Z."""

# --------------------------------------------------------------------------------------------
# Message definitions (ROS 2 .msg text)
# --------------------------------------------------------------------------------------------

BIOTAC_MSG: Final = """\
int16 pac0
int16 pac1
int16[] pac
int16 pdc
int16 tac
int16 tdc
int16[] electrodes
"""
"""``sr_robot_msgs/msg/Biotac`` as in the Shadow hand's recorded bags (ROS 1 md5 of this
definition: ``5c3a5147c01f3b197dcc35a05634125f``)."""

BIOTAC_ALL_MSG: Final = """\
std_msgs/Header header
sr_robot_msgs/Biotac[5] tactiles
"""
"""``sr_robot_msgs/msg/BiotacAll``: the ROS 2 form of the real ROS 1 type (``Header`` without
``seq``, as ``rosbags-convert`` maps it)."""

DECISION_MSG: Final = """\
std_msgs/Header header
string direction
bool event
bool released
float64 load_change
string fault
"""
"""``letgo/msg/Decision``: what one core step decided. ``direction`` (the MAP class of the
current episode) and ``fault`` are empty for none, ``load_change`` (Eq. 6) is NaN while the
window fills. (Format version 1 also carried the posterior; it has its own type now.)"""

POSTERIOR_MSG: Final = """\
std_msgs/Header header
string[] classes
float64[] probabilities
"""
"""``letgo/msg/Posterior``: the direction model's ``p(h | X)`` at one core step, one value per
``classes`` entry; none is published without a model."""

_STD_MSGS: Final[dict[str, str]] = {
    "builtin_interfaces/msg/Time": "int32 sec\nuint32 nanosec\n",
    "std_msgs/msg/Header": "builtin_interfaces/Time stamp\nstring frame_id\n",
    "sensor_msgs/msg/JointState": (
        "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\n"
        "float64[] effort\n"
    ),
    "geometry_msgs/msg/Vector3": "float64 x\nfloat64 y\nfloat64 z\n",
    "geometry_msgs/msg/Wrench": "geometry_msgs/Vector3 force\ngeometry_msgs/Vector3 torque\n",
    "geometry_msgs/msg/WrenchStamped": "std_msgs/Header header\ngeometry_msgs/Wrench wrench\n",
}

MSG_DEFINITIONS: Final[dict[str, str]] = {
    **_STD_MSGS,
    "sr_robot_msgs/msg/Biotac": BIOTAC_MSG,
    "sr_robot_msgs/msg/BiotacAll": BIOTAC_ALL_MSG,
    "letgo/msg/Decision": DECISION_MSG,
    "letgo/msg/Posterior": POSTERIOR_MSG,
}
"""Every type a recording uses, by full name."""

BIOTAC_ALL: Final = "sr_robot_msgs/msg/BiotacAll"
JOINT_STATE: Final = "sensor_msgs/msg/JointState"
WRENCH_STAMPED: Final = "geometry_msgs/msg/WrenchStamped"
DECISION: Final = "letgo/msg/Decision"
POSTERIOR: Final = "letgo/msg/Posterior"

TOPICS: Final[dict[str, str]] = {
    TACTILE_TOPIC: BIOTAC_ALL,
    JOINT_STATES_TOPIC: JOINT_STATE,
    DECISION_TOPIC: DECISION,
    POSTERIOR_TOPIC: POSTERIOR,
    **{CONTACT_FORCE_TOPIC_PREFIX + f: WRENCH_STAMPED for f in FINGERS},
    RECEIVER_WRENCH_TOPIC: WRENCH_STAMPED,
}
"""Every topic letgo publishes, with its type (``write_wrench`` may add other topics)."""

_DEPENDENCIES: Final[dict[str, tuple[str, ...]]] = {
    BIOTAC_ALL: ("std_msgs/msg/Header", "builtin_interfaces/msg/Time", "sr_robot_msgs/msg/Biotac"),
    JOINT_STATE: ("std_msgs/msg/Header", "builtin_interfaces/msg/Time"),
    WRENCH_STAMPED: (
        "std_msgs/msg/Header",
        "builtin_interfaces/msg/Time",
        "geometry_msgs/msg/Wrench",
        "geometry_msgs/msg/Vector3",
    ),
    DECISION: ("std_msgs/msg/Header", "builtin_interfaces/msg/Time"),
    POSTERIOR: ("std_msgs/msg/Header", "builtin_interfaces/msg/Time"),
}
"""The dependency blocks of each recorded type, in the order ROS 2 tools write them."""

_SEPARATOR: Final = "=" * 80 + "\n"


def dependencies(msgtype: str) -> tuple[str, ...]:
    """The types ``msgtype``'s definition uses, directly or not, in the order ROS 2 tools
    write their blocks."""
    return _DEPENDENCIES[msgtype]


def schema_text(msgtype: str) -> str:
    """The MCAP ``ros2msg`` schema of a recorded type: its definition, then one
    ``MSG: pkg/Type`` block per dependency (the concatenated form ROS 2 and Foxglove use)."""
    blocks = [MSG_DEFINITIONS[msgtype]]
    for dep in _DEPENDENCIES[msgtype]:
        blocks.append(f"{_SEPARATOR}MSG: {dep.replace('/msg/', '/')}\n{MSG_DEFINITIONS[dep]}")
    return "".join(blocks)


# --------------------------------------------------------------------------------------------
# CDR encoding
# --------------------------------------------------------------------------------------------


class MessageError(ValueError):
    """Values that cannot be encoded as asked (the message says why)."""


_CDR_LE_HEADER: Final = b"\x00\x01\x00\x00"
"""Encapsulation header: plain CDR, little endian (what ROS 2 middleware writes)."""
_NS_PER_S: Final = 1_000_000_000
_STAMP: Final = struct.Struct("<iI")
_F64: Final = struct.Struct("<d")
_F64X6: Final = struct.Struct("<6d")
_BOOL2: Final = struct.Struct("<??")


class _CdrEncoder:
    """Appends CDR fields to a buffer. Alignment is relative to the end of the 4-byte
    encapsulation header; a sequence with no elements is not aligned (as Fast-CDR does).
    Used to build the message templates, not per message."""

    __slots__ = ("buf",)

    def __init__(self) -> None:
        self.buf = bytearray(_CDR_LE_HEADER)

    def align(self, size: int) -> None:
        self.buf += bytes(-(len(self.buf) - 4) % size)

    def pack(self, fmt: str, value: float | bool) -> int:
        """Append one primitive (``struct`` format character); return its byte offset."""
        size = struct.calcsize(fmt)
        self.align(size)
        offset = len(self.buf)
        self.buf += struct.pack("<" + fmt, value)
        return offset

    def stamp(self) -> int:
        """A zero ``builtin_interfaces/Time``; return its offset."""
        self.align(4)
        offset = len(self.buf)
        self.buf += bytes(8)
        return offset

    def string(self, text: str) -> None:
        data = text.encode()
        self.pack("I", len(data) + 1)
        self.buf += data + b"\x00"

    def strings(self, texts: Sequence[str]) -> None:
        self.pack("I", len(texts))
        for text in texts:
            self.string(text)

    def sequence(self, n: int, itemsize: int) -> int:
        """A sequence of ``n`` zero primitives; return the offset of its first element."""
        self.pack("I", n)
        if n:
            self.align(itemsize)
        offset = len(self.buf)
        self.buf += bytes(n * itemsize)
        return offset


class _BiotacAllTemplate:
    """``BiotacAll`` with a fixed layout (``frame_id``, empty ``pac``, 19 electrodes per
    slot); per frame only the stamp, PDC and electrodes change."""

    def __init__(self, frame_id: str) -> None:
        enc = _CdrEncoder()
        self.stamp_offset = enc.stamp()
        enc.string(frame_id)
        pdc_offsets, el_offsets = [], []
        for _slot in BIOTAC_ALL_SLOTS:
            enc.pack("h", 0)  # pac0
            enc.pack("h", 0)  # pac1
            enc.sequence(0, 2)  # pac
            pdc_offsets.append(enc.pack("h", 0))
            enc.pack("h", 0)  # tac
            enc.pack("h", 0)  # tdc
            el_offsets.append(enc.sequence(N_ELECTRODES, 2))
        self.template = bytes(enc.buf)
        # Every int16 sits at an even byte offset (the header is 4 bytes): index an int16 view.
        self.pdc_index = np.array([pdc_offsets[s] // 2 for s in SLOT_OF_FINGER])
        self.el_index = np.array([el_offsets[s] // 2 for s in SLOT_OF_FINGER])[:, None] + np.arange(
            N_ELECTRODES
        )

    def encode(self, stamp_ns: int, pdc: NDArray[np.int16], el: NDArray[np.int16]) -> bytes:
        buf = bytearray(self.template)
        _STAMP.pack_into(buf, self.stamp_offset, *divmod(stamp_ns, _NS_PER_S))
        words = np.frombuffer(buf, dtype="<i2", count=len(buf) // 2)
        words[self.pdc_index] = pdc
        words[self.el_index] = el
        del words  # release the buffer export before copying
        return bytes(buf)


class _JointStateTemplate:
    """``JointState`` with :data:`JOINT_STATE_NAMES`, positions only."""

    def __init__(self) -> None:
        enc = _CdrEncoder()
        self.stamp_offset = enc.stamp()
        enc.string("")
        enc.strings(JOINT_STATE_NAMES)
        self.position_offset = enc.sequence(N_JOINTS, 8)
        enc.sequence(0, 8)  # velocity
        enc.sequence(0, 8)  # effort
        self.template = bytes(enc.buf)

    def encode(self, stamp_ns: int, q_rad: NDArray[np.float64]) -> bytes:
        buf = bytearray(self.template)
        _STAMP.pack_into(buf, self.stamp_offset, *divmod(stamp_ns, _NS_PER_S))
        off = self.position_offset
        buf[off : off + 8 * N_JOINTS] = np.ascontiguousarray(q_rad, dtype="<f8").tobytes()
        return bytes(buf)


class _WrenchTemplate:
    """``WrenchStamped`` with a fixed ``frame_id``."""

    def __init__(self, frame_id: str) -> None:
        enc = _CdrEncoder()
        self.stamp_offset = enc.stamp()
        enc.string(frame_id)
        self.wrench_offset = enc.pack("d", 0.0)
        enc.buf += bytes(5 * 8)
        self.template = bytes(enc.buf)

    def encode(self, stamp_ns: int, values: Sequence[float]) -> bytes:
        buf = bytearray(self.template)
        _STAMP.pack_into(buf, self.stamp_offset, *divmod(stamp_ns, _NS_PER_S))
        _F64X6.pack_into(buf, self.wrench_offset, *values)
        return bytes(buf)


class _DecisionTemplate:
    """``letgo/msg/Decision`` for a given direction and fault."""

    def __init__(self, direction: str, fault: str) -> None:
        enc = _CdrEncoder()
        self.stamp_offset = enc.stamp()
        enc.string("")
        enc.string(direction)
        self.flags_offset = enc.pack("?", False)
        enc.pack("?", False)
        self.load_change_offset = enc.pack("d", 0.0)
        enc.string(fault)
        self.template = bytes(enc.buf)

    def encode(self, stamp_ns: int, event: bool, released: bool, load_change: float) -> bytes:
        buf = bytearray(self.template)
        _STAMP.pack_into(buf, self.stamp_offset, *divmod(stamp_ns, _NS_PER_S))
        _BOOL2.pack_into(buf, self.flags_offset, event, released)
        _F64.pack_into(buf, self.load_change_offset, load_change)
        return bytes(buf)


class _PosteriorTemplate:
    """``letgo/msg/Posterior`` for given classes."""

    def __init__(self, classes: Sequence[str]) -> None:
        enc = _CdrEncoder()
        self.stamp_offset = enc.stamp()
        enc.string("")
        enc.strings(classes)
        self.offset = enc.sequence(len(classes), 8)
        self.values = struct.Struct(f"<{len(classes)}d")
        self.template = bytes(enc.buf)

    def encode(self, stamp_ns: int, probabilities: Sequence[float]) -> bytes:
        buf = bytearray(self.template)
        _STAMP.pack_into(buf, self.stamp_offset, *divmod(stamp_ns, _NS_PER_S))
        self.values.pack_into(buf, self.offset, *probabilities)
        return bytes(buf)


def _int16_counts(counts: NDArray[np.float64], name: str, t_s: float) -> NDArray[np.int16]:
    """``counts`` as int16, or :class:`MessageError` if that would change a value."""
    with np.errstate(invalid="ignore"):
        out = counts.astype(np.int16)
    if out.astype(np.float64).tobytes() != counts.tobytes() and not np.array_equal(out, counts):
        bad = counts[out != counts]
        raise MessageError(
            f"frame at t = {t_s} s: {name} must be integers in -32768..32767 "
            f"(sr_robot_msgs/Biotac stores int16), got {bad[:3].tolist()}"
        )
    return out


def _three(values: Sequence[float] | NDArray[np.float64], what: str) -> tuple[float, float, float]:
    try:
        x, y, z = values
        return float(x), float(y), float(z)
    except (TypeError, ValueError) as exc:
        raise MessageError(f"{what} must have 3 components, got {values!r}") from exc


def contact_force_topic(finger: str) -> str:
    """The topic of one finger's estimated contact force, e.g. ``/letgo/contact_force/TH``."""
    if finger not in FINGERS:
        raise ValueError(f"finger must be one of {FINGERS}, got {finger!r}")
    return CONTACT_FORCE_TOPIC_PREFIX + finger


# --------------------------------------------------------------------------------------------
# The encoder
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Encoded:
    """One encoded message: its topic and type, its stamp (ROS time, ns) and its CDR bytes."""

    topic: str
    msgtype: str
    stamp_ns: int
    data: bytes


def _check_stamp(stamp_ns: int) -> None:
    if not 0 <= stamp_ns // _NS_PER_S < 2**31:
        raise MessageError(
            f"ROS time {stamp_ns} ns is outside builtin_interfaces/Time (0 .. 2^31 s): "
            "choose another time_base_ns"
        )


class MessageEncoder:
    """Turns frames, core steps, wrenches and decisions into letgo's messages.

    Args:
        time_base_ns: ROS time of ``timestamp_s = 0``: a message's stamp is
            ``time_base_ns + round(timestamp_s * 1e9)`` ns (``docs/recordings.md``, time base).

    BioTAC counts are encoded as ``int16`` as on the real hand: a frame whose counts are not
    integers in ``-32768 .. 32767`` (NaN included) is refused with :class:`MessageError`
    rather than rounded.
    """

    def __init__(self, time_base_ns: int = DEFAULT_TIME_BASE_NS) -> None:
        _check_stamp(time_base_ns)
        self.time_base_ns = int(time_base_ns)
        self._tactile = _BiotacAllTemplate(TACTILE_FRAME_ID)
        self._joints = _JointStateTemplate()
        self._wrench_templates: dict[str, _WrenchTemplate] = {}
        self._decision_templates: dict[tuple[str, str], _DecisionTemplate] = {}
        self._posterior_templates: dict[tuple[str, ...], _PosteriorTemplate] = {}

    def stamp_ns(self, t_s: float) -> int:
        """The ROS time (ns) of ``t_s``; :class:`MessageError` if it has none."""
        if not math.isfinite(t_s):
            raise MessageError(f"time {t_s!r} s cannot be encoded")
        stamp_ns = self.time_base_ns + round(t_s * 1e9)
        _check_stamp(stamp_ns)
        return stamp_ns

    def frame(self, frame: SensorFrame) -> tuple[Encoded, Encoded]:
        """``/rh/tactile`` and ``/joint_states`` for one frame, both stamped with its time."""
        check_frame_shapes(frame)
        t_s = frame.timestamp_s
        pdc = _int16_counts(frame.pdc_counts, "pdc_counts", t_s)
        el = _int16_counts(frame.electrodes_counts, "electrodes_counts", t_s)
        stamp_ns = self.stamp_ns(t_s)
        return (
            Encoded(TACTILE_TOPIC, BIOTAC_ALL, stamp_ns, self._tactile.encode(stamp_ns, pdc, el)),
            Encoded(
                JOINT_STATES_TOPIC,
                JOINT_STATE,
                stamp_ns,
                self._joints.encode(stamp_ns, frame.joint_positions_rad),
            ),
        )

    def wrench(
        self,
        topic: str,
        t_s: float,
        force_N: Sequence[float] | NDArray[np.float64],
        torque_Nm: Sequence[float] | NDArray[np.float64],
        frame_id: str,
    ) -> Encoded:
        """A ``geometry_msgs/msg/WrenchStamped``; ``force_N`` and ``torque_Nm`` have 3
        components."""
        values = (*_three(force_N, "force_N"), *_three(torque_Nm, "torque_Nm"))
        template = self._wrench_templates.get(frame_id)
        if template is None:
            template = self._wrench_templates[frame_id] = _WrenchTemplate(frame_id)
        stamp_ns = self.stamp_ns(t_s)
        return Encoded(topic, WRENCH_STAMPED, stamp_ns, template.encode(stamp_ns, values))

    def decision(
        self,
        t_s: float,
        posterior: Sequence[float] | NDArray[np.float64] | None,
        classes: Sequence[str],
        direction: str | None,
        event: bool,
        released: bool,
        load_change: float,
        fault: str | None = None,
    ) -> list[Encoded]:
        """A ``letgo/msg/Decision`` on :data:`DECISION_TOPIC`, and with a ``posterior`` (None
        without a model; one value per class) a ``letgo/msg/Posterior`` on
        :data:`POSTERIOR_TOPIC`, both with the same stamp."""
        stamp_ns = self.stamp_ns(t_s)
        key = (direction or "", fault or "")
        template = self._decision_templates.get(key)
        if template is None:
            if len(self._decision_templates) > 256:  # fault texts may vary without bound
                self._decision_templates.clear()
            template = self._decision_templates[key] = _DecisionTemplate(*key)
        data = template.encode(stamp_ns, bool(event), bool(released), float(load_change))
        out = [Encoded(DECISION_TOPIC, DECISION, stamp_ns, data)]
        if posterior is not None:
            post = [float(p) for p in posterior]
            if len(post) != len(classes):
                raise MessageError(f"posterior has {len(post)} values for {len(classes)} classes")
            names = tuple(classes)
            ptemplate = self._posterior_templates.get(names)
            if ptemplate is None:
                ptemplate = self._posterior_templates[names] = _PosteriorTemplate(names)
            out.append(
                Encoded(POSTERIOR_TOPIC, POSTERIOR, stamp_ns, ptemplate.encode(stamp_ns, post))
            )
        return out

    def step(self, result: StepResult, classes: Sequence[str]) -> list[Encoded]:
        """One core step: its decision, and each finger's estimated force (in its fingertip
        frame, ``StepResult.tip_force_E_N``) on ``/letgo/contact_force/<finger>``."""
        out = self.decision(
            result.timestamp_s,
            result.posterior,
            classes if result.posterior is not None else (),
            result.direction,
            result.event,
            result.released,
            result.load_change,
            None if result.fault is None else result.fault.message,
        )
        for j, finger in enumerate(FINGERS):
            out.append(
                self.wrench(
                    contact_force_topic(finger),
                    result.timestamp_s,
                    result.tip_force_E_N[j],
                    (0.0, 0.0, 0.0),
                    FINGERTIP_FRAME_IDS[j],
                )
            )
        return out
