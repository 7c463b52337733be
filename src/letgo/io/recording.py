"""letgo's recording format: one MCAP file per trial, ROS 2 messages in CDR.

A recording holds what the core saw (the raw :class:`~letgo.core.frames.SensorFrame` stream, as the
Shadow hand's driver publishes it), what it decided, and the trial's labels, in a form that
Foxglove, ``ros2 bag``, rosbags and mcap-ros2-support open as they are, and that
:func:`read_recording` turns back into the exact frames for replay through the core.
``docs/recordings.md`` is the format's reference (topics, message definitions, time base,
metadata); the essentials:

* ``/rh/tactile``, ``sr_robot_msgs/msg/BiotacAll`` (slots FF, MF, RF, LF, TH; letgo fills
  TH, FF, MF and leaves RF and LF at zero), and ``/joint_states``, ``sensor_msgs/msg/JointState``
  (``rh_WRJ2`` ... ``rh_THJ1``): one of each per frame, with the same stamp.
* ``/letgo/decision``, ``letgo/msg/Decision``: one per core step; ``/letgo/posterior``,
  ``letgo/msg/Posterior``: one per core step with a direction model.
* ``geometry_msgs/msg/WrenchStamped`` on any topic, e.g. ``/receiver/wrench`` (simulator truth)
  and ``/letgo/contact_force/TH`` (the core's fingertip force estimates).
* Time: ROS time = ``time_base_ns + round(timestamp_s * 1e9)`` ns, ``time_base_ns`` = 1e18
  (1e9 s) unless chosen otherwise, so that negative trial times (tare and calibration come
  before t = 0) are valid ROS times. Timestamps are therefore kept to the nanosecond.
* The trial's metadata: MCAP metadata records ``letgo.format`` and ``letgo`` (written first,
  so a file cut short still says what it is), ``letgo.final`` (written on close) and a
  ``letgo.json`` attachment with everything, for readers without ROS support.
* Chunks are closed every ``frames_per_chunk`` frames (25 = 0.25 s at 100 Hz) and flushed to
  the operating system, so a writer killed mid-trial loses at most that much.

The container is written and parsed with the ``mcap`` package. The messages are encoded by
:mod:`letgo.io.messages` (the one encoding path, shared with the live view) and decoded here by
small readers that are general in string and sequence lengths, so that messages from other
writers (a ROS 2 node with PAC samples, another ``frame_id``, another joint order) read too.

Layer: above the core. Imports :mod:`letgo.core.frames`, :mod:`letgo.io.messages` and
:mod:`letgo.io.sinks`, never the simulator.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import struct
import warnings
import zlib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from io import BytesIO
from pathlib import Path
from types import TracebackType
from typing import IO, Any, Final

import lz4.frame
import numpy as np
import zstandard
from mcap.data_stream import ReadDataStream
from mcap.opcode import Opcode
from mcap.records import Attachment, Channel, Chunk, Message, Metadata, Schema
from mcap.stream_reader import StreamReader
from mcap.writer import CompressionType, Writer
from numpy.typing import NDArray

from letgo import __version__
from letgo.core.frames import N_ELECTRODES, N_FINGERS, SensorFrame
from letgo.io.messages import (
    BIOTAC_ALL,
    BIOTAC_ALL_SLOTS,
    DECISION,
    DECISION_TOPIC,
    DEFAULT_TIME_BASE_NS,
    JOINT_STATE,
    JOINT_STATE_NAMES,
    JOINT_STATES_TOPIC,
    MSG_DEFINITIONS,
    POSTERIOR,
    POSTERIOR_TOPIC,
    SLOT_OF_FINGER,
    TACTILE_TOPIC,
    WRENCH_STAMPED,
    Encoded,
    dependencies,
    schema_text,
)
from letgo.io.sinks import EncodingSink

# --------------------------------------------------------------------------------------------
# Format constants
# --------------------------------------------------------------------------------------------

FORMAT_NAME: Final = "letgo.recording"
FORMAT_VERSION: Final = 2
"""Version of the layout below; :func:`read_recording` refuses newer ones. 2: the posterior on
its own channel (``/letgo/posterior``), out of ``letgo/msg/Decision``. Version 1 files read
as before."""

DECISION_V1_MSG: Final = """\
std_msgs/Header header
string[] classes
float64[] posterior
string direction
bool event
bool released
float64 load_change
string fault
"""
"""``letgo/msg/Decision`` of format version 1 (posterior inside), for reading old files."""

DEFAULT_FRAMES_PER_CHUNK: Final = 25
"""Frames per MCAP chunk: 0.25 s at 100 Hz, the most a killed writer loses."""
_CHUNK_SIZE_LIMIT_BYTES: Final = 4 * 1024 * 1024
"""Byte limit of a chunk, a backstop only: chunks are closed by frame count."""

METADATA_FORMAT_RECORD: Final = "letgo.format"
METADATA_RECORD: Final = "letgo"
METADATA_FINAL_RECORD: Final = "letgo.final"
METADATA_ATTACHMENT: Final = "letgo.json"

_OFFERED_QOS: Final = "[]"
"""``offered_qos_profiles`` of every channel (required by the MCAP ros2 profile): none
recorded, so ``ros2 bag play`` uses its defaults."""

# --------------------------------------------------------------------------------------------
# Errors and results
# --------------------------------------------------------------------------------------------


class RecordingError(ValueError):
    """A recording that cannot be written or read as asked (the message says why)."""


class TruncatedRecordingWarning(UserWarning):
    """The file stops before its proper end; only its complete chunks were read."""


@dataclass(frozen=True)
class WrenchSeries:
    """The messages of one ``WrenchStamped`` topic, in file order.

    Attributes:
        t_s: ``(n,)`` times in the recording's time base (s).
        force_N: ``(n, 3)`` forces.
        torque_Nm: ``(n, 3)`` torques.
        frame_id: the ``header.frame_id`` of the first message.
    """

    t_s: NDArray[np.float64]
    force_N: NDArray[np.float64]
    torque_Nm: NDArray[np.float64]
    frame_id: str


@dataclass(frozen=True)
class Decision:
    """One ``/letgo/decision`` message, with the ``/letgo/posterior`` of the same stamp (format
    version 1 carried both in one message).

    Attributes:
        t_s: time of the step's frame (s).
        classes: the direction model's classes (empty without a model).
        posterior: ``p(h | X)`` per class, or None without a model.
        direction: the MAP class of the current episode, or None.
        event: whether the load-force change exceeded its threshold.
        released: whether the object is (now or already) released.
        load_change: ``Delta f_L`` of Eq. 6, NaN while the window fills.
        fault: the core's latched fault message, or None.
    """

    t_s: float
    classes: tuple[str, ...]
    posterior: tuple[float, ...] | None
    direction: str | None
    event: bool
    released: bool
    load_change: float
    fault: str | None = None


@dataclass
class Recording:
    """A recording read back by :func:`read_recording`.

    Attributes:
        path: the file.
        frames: the sensor frames, in the order written.
        metadata: the trial's metadata (the writer's dict, updated by ``update_metadata``).
        wrenches: every ``WrenchStamped`` topic.
        decisions: the ``/letgo/decision`` messages, in order.
        time_base_ns: ROS time of ``t_s = 0``.
        truncated: the file stops before its proper end (a killed writer, a cut copy); only
            its complete chunks were read.
        truncation_reason: what was found where the readable data stops, if truncated.
        aborted: the exception that closed the writer, if one did (the file itself is whole).
        format_version: :data:`FORMAT_VERSION` of the writer.
    """

    path: Path
    frames: list[SensorFrame]
    metadata: dict[str, Any]
    wrenches: dict[str, WrenchSeries] = field(default_factory=dict)
    decisions: list[Decision] = field(default_factory=list)
    time_base_ns: int = DEFAULT_TIME_BASE_NS
    truncated: bool = False
    truncation_reason: str | None = None
    aborted: str | None = None
    format_version: int = FORMAT_VERSION


# --------------------------------------------------------------------------------------------
# Metadata
# --------------------------------------------------------------------------------------------


def phases(
    frames: Iterable[SensorFrame], tare_end_s: float, calibration_start_s: float
) -> tuple[list[SensorFrame], list[SensorFrame], list[SensorFrame]]:
    """A trial's frames by phase, from its metadata's ``tare_end_s`` and
    ``calibration_start_s``: the tare (before ``tare_end_s``), the calibration (from
    ``calibration_start_s`` to 0) and the handover (from 0 on)."""
    frames = list(frames)
    tare = [f for f in frames if f.timestamp_s < tare_end_s]
    calibration = [f for f in frames if calibration_start_s <= f.timestamp_s < 0.0]
    handover = [f for f in frames if f.timestamp_s >= 0.0]
    return tare, calibration, handover


def _json_default(value: object) -> object:
    """numpy scalars and arrays as plain JSON values."""
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"{type(value).__name__} is not JSON serialisable")


def _encode_metadata(metadata: Mapping[str, Any]) -> dict[str, str]:
    """Each value as strict JSON text (no NaN): MCAP metadata maps strings to strings."""
    out: dict[str, str] = {}
    for key, value in metadata.items():
        if not isinstance(key, str) or key.startswith("letgo."):
            raise RecordingError(f"metadata keys must be strings not starting 'letgo.': {key!r}")
        try:
            out[key] = json.dumps(value, allow_nan=False, default=_json_default)
        except (TypeError, ValueError) as exc:
            raise RecordingError(f"metadata[{key!r}] is not JSON-able: {exc}") from exc
    return out


# --------------------------------------------------------------------------------------------
# Writer
# --------------------------------------------------------------------------------------------


_COMPRESSIONS: Final = {
    "zstd": CompressionType.ZSTD,
    "lz4": CompressionType.LZ4,
    "none": CompressionType.NONE,
}


class RecordingWriter(EncodingSink):
    """Writes one trial to one MCAP file (a context manager; :meth:`close` finishes it).

    A :class:`letgo.io.sinks.Sink`: ``write_frame``, ``write_step``, ``write_wrench``,
    ``write_decision`` and ``update_metadata``, shared with the live view.

    Args:
        path: the ``.mcap`` file (replaced if it exists).
        metadata: the trial's labels and settings (JSON-able values; numpy scalars and arrays
            become numbers and lists), written at the start of the file; :meth:`update_metadata`
            adds what is only known at the end.
        time_base_ns: ROS time of ``timestamp_s = 0``.
        frames_per_chunk: frames per MCAP chunk (the most a killed writer loses).
        compression: ``"zstd"``, ``"lz4"`` or ``"none"``, per chunk.

    BioTAC counts are stored as ``int16`` as on the real hand: a frame whose counts are not
    integers in ``-32768 .. 32767`` (NaN included) is refused with
    :class:`~letgo.io.messages.MessageError` rather than rounded. Timestamps are kept to the
    nanosecond. Leaving the ``with`` block by an exception still finishes the file, and
    records the exception (``Recording.aborted``).
    """

    def __init__(
        self,
        path: str | Path,
        metadata: Mapping[str, Any] | None = None,
        *,
        time_base_ns: int = DEFAULT_TIME_BASE_NS,
        frames_per_chunk: int = DEFAULT_FRAMES_PER_CHUNK,
        compression: str = "zstd",
    ) -> None:
        if compression not in _COMPRESSIONS:
            raise RecordingError(f"compression must be one of {sorted(_COMPRESSIONS)}")
        if frames_per_chunk < 1:
            raise RecordingError("frames_per_chunk must be at least 1")
        super().__init__(time_base_ns)
        initial = _encode_metadata(metadata or {})
        self.path = Path(path)
        self.frames_per_chunk = int(frames_per_chunk)
        self._metadata: dict[str, Any] = {k: json.loads(v) for k, v in initial.items()}
        self._final: dict[str, str] = {}
        self._frames = 0
        self._last_stamp_ns = self.time_base_ns
        self._closed = False
        self._aborted: str | None = None
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, tuple[int, str]] = {}
        self._sequence: dict[int, int] = {}

        self._file: IO[bytes] = self.path.open("wb")
        self._mcap = Writer(
            self._file, chunk_size=_CHUNK_SIZE_LIMIT_BYTES, compression=_COMPRESSIONS[compression]
        )
        self._mcap.start(profile="ros2", library=f"letgo {__version__} (letgo.io.recording)")
        # Identity and labels first, outside any chunk: a file cut short still carries them.
        self._mcap.add_metadata(
            METADATA_FORMAT_RECORD,
            {
                "format": FORMAT_NAME,
                "format_version": str(FORMAT_VERSION),
                "time_base_ns": str(self.time_base_ns),
                "writer": f"letgo {__version__}",
            },
        )
        self._mcap.add_metadata(METADATA_RECORD, initial)
        self._file.flush()
        for topic, msgtype in (
            (TACTILE_TOPIC, BIOTAC_ALL),
            (JOINT_STATES_TOPIC, JOINT_STATE),
            (DECISION_TOPIC, DECISION),
        ):
            self._channel(topic, msgtype)  # always there, even in a file cut short

    # -- bookkeeping -------------------------------------------------------------------------
    def _channel(self, topic: str, msgtype: str) -> int:
        """The channel of ``topic``, registered on first use; a topic keeps its type."""
        known = self._channels.get(topic)
        if known is not None:
            if known[1] != msgtype:
                raise RecordingError(f"{topic} already carries {known[1]}, not {msgtype}")
            return known[0]
        if msgtype not in self._schemas:
            self._schemas[msgtype] = self._mcap.register_schema(
                msgtype, "ros2msg", schema_text(msgtype).encode()
            )
        cid = self._mcap.register_channel(
            topic, "cdr", self._schemas[msgtype], {"offered_qos_profiles": _OFFERED_QOS}
        )
        self._channels[topic] = (cid, msgtype)
        self._sequence[cid] = 0
        return cid

    def _emit(self, messages: Iterable[Encoded]) -> None:
        for m in messages:
            cid = self._channel(m.topic, m.msgtype)
            seq = self._sequence[cid]
            self._sequence[cid] = seq + 1
            self._mcap.add_message(cid, m.stamp_ns, m.data, m.stamp_ns, seq)
            if m.stamp_ns > self._last_stamp_ns:
                self._last_stamp_ns = m.stamp_ns

    def _check_open(self) -> None:
        if self._closed:
            raise RecordingError(f"{self.path} is closed")

    def _on_frame(self) -> None:
        if self._frames and self._frames % self.frames_per_chunk == 0:
            self._mcap.flush()  # close the chunk and hand it to the operating system
        self._frames += 1

    @property
    def frames_written(self) -> int:
        """Frames written so far."""
        return self._frames

    # -- metadata and closing ----------------------------------------------------------------
    def update_metadata(self, metadata: Mapping[str, Any]) -> None:
        """Add or replace metadata entries (e.g. the trial's outcome); written on close."""
        self._check_open()
        encoded = _encode_metadata(metadata)
        self._final.update(encoded)
        self._metadata.update({k: json.loads(v) for k, v in encoded.items()})

    def close(self) -> None:
        """Finish the file: the last chunk, ``letgo.final``, ``letgo.json``, the summary."""
        if self._closed:
            return
        self._closed = True
        try:
            self._mcap.flush()
            final = dict(self._final)
            final["letgo.core.frames"] = str(self._frames)
            if self._aborted is not None:
                final["letgo.aborted"] = self._aborted
            self._mcap.add_metadata(METADATA_FINAL_RECORD, final)
            summary = {
                "format": FORMAT_NAME,
                "format_version": FORMAT_VERSION,
                "time_base_ns": self.time_base_ns,
                "frames": self._frames,
                "aborted": self._aborted,
                "metadata": self._metadata,
            }
            self._mcap.add_attachment(
                create_time=0,
                log_time=self._last_stamp_ns,
                name=METADATA_ATTACHMENT,
                media_type="application/json",
                data=json.dumps(summary, indent=1, sort_keys=True).encode(),
            )
            self._mcap.finish()
        finally:
            self._file.close()

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if exc is not None:
            self._aborted = f"{type(exc).__name__}: {exc}"
        super().__exit__(exc_type, exc, tb)


# --------------------------------------------------------------------------------------------
# Message definitions: parsing (to check a file's layouts)
# --------------------------------------------------------------------------------------------

_PRIMITIVES: Final = frozenset(
    [
        "bool",
        "byte",
        "char",
        "int8",
        "uint8",
        "int16",
        "uint16",
        "int32",
        "uint32",
        "int64",
        "uint64",
        "float32",
        "float64",
        "string",
        "wstring",
        "time",
        "duration",
    ]
)


def _normalise_type(token: str, package: str) -> str:
    """A field type as ``pkg/msg/Type`` (or a primitive), array suffix kept."""
    base, bracket, suffix = token.partition("[")
    if base in _PRIMITIVES or base.startswith(("string<=", "wstring<=")):
        pass
    elif "/" in base:
        pkg, _, name = base.rpartition("/")
        base = f"{pkg.removesuffix('/msg')}/msg/{name}"
    elif base == "Header":  # ROS 1 shorthand
        base = "std_msgs/msg/Header"
    else:
        base = f"{package}/msg/{base}"
    return base + bracket + suffix


def _parse_fields(text: str, package: str) -> list[tuple[str, str]]:
    """``(name, type)`` of each field of one ``.msg`` definition (constants are skipped)."""
    fields = []
    for raw in text.splitlines():
        line = raw.split("#", 1)[0].strip()
        tokens = line.split()
        if len(tokens) < 2:
            continue
        if "=" in tokens[1] or (len(tokens) > 2 and tokens[2].startswith("=")):
            continue  # a constant: not on the wire
        fields.append((tokens[1], _normalise_type(tokens[0], package)))
    return fields


def _parse_schema(text: str, msgtype: str) -> dict[str, list[tuple[str, str]]]:
    """The fields of each type of a concatenated ``ros2msg`` schema, by ``pkg/msg/Type``."""
    blocks = _split_schema(text)
    out = {msgtype: _parse_fields(blocks[0], msgtype.split("/", 1)[0])}
    for block in blocks[1:]:
        head, _, body = block.partition("\n")
        name = head.strip().removeprefix("MSG:").strip()
        full = _normalise_type(name, "")
        out[full] = _parse_fields(body, full.split("/", 1)[0])
    return out


def _split_schema(text: str) -> list[str]:
    """The blocks of a concatenated definition, split at lines of ``=`` only."""
    blocks: list[str] = []
    block: list[str] = []
    for line in text.splitlines(keepends=True):
        stripped = line.strip()
        if stripped and set(stripped) == {"="}:
            blocks.append("".join(block))
            block = []
        else:
            block.append(line)
    blocks.append("".join(block))
    return blocks


@functools.cache
def _expected_fields() -> dict[str, list[tuple[str, str]]]:
    return {
        name: _parse_fields(text, name.split("/", 1)[0]) for name, text in MSG_DEFINITIONS.items()
    }


def _describe(fields: list[tuple[str, str]]) -> str:
    return ", ".join(f"{typ} {name}" for name, typ in fields)


def _layout_problem(
    topic: str,
    channel: Channel,
    schema: Schema | None,
    msgtype: str,
    fields: list[tuple[str, str]] | None = None,
) -> str | None:
    """Why ``channel`` does not carry ``msgtype`` as recorded here (with ``fields``, if given,
    instead of the current definition of ``msgtype`` itself), or None."""
    if schema is None:
        return f"{topic} has no schema (expected {msgtype})"
    if schema.name != msgtype or schema.encoding != "ros2msg":
        return (
            f"unknown {topic} schema {schema.name!r} ({schema.encoding or 'no encoding'}); "
            f"expected {msgtype} (ros2msg)"
        )
    if channel.message_encoding != "cdr":
        return f"{topic} is encoded as {channel.message_encoding!r}, expected 'cdr'"
    try:
        found = _parse_schema(schema.data.decode(), msgtype)
    except (UnicodeDecodeError, ValueError) as exc:
        return f"the {msgtype} definition of {topic} does not parse: {exc}"
    expected = _expected_fields()
    if fields is not None:
        expected = {**expected, msgtype: fields}
    for name in (msgtype, *dependencies(msgtype)):
        got = found.get(name)
        if got is None:
            return f"unknown {topic} layout: its definition lacks {name}"
        if got != expected[name]:
            return (
                f"unknown {topic} layout: {name} is ({_describe(got)}), "
                f"expected ({_describe(expected[name])})"
            )
    return None


# --------------------------------------------------------------------------------------------
# CDR decoding
# --------------------------------------------------------------------------------------------
# Straight-line readers of the recorded types (general in string and sequence lengths, so
# messages from other writers decode too). Offsets are absolute; CDR aligns relative to the end
# of the 4-byte encapsulation header, which for 2- and 4-byte fields is the same as absolute
# alignment and for 8-byte fields is ``(4 - pos) % 8``. Out-of-range reads raise
# ``struct.error`` or ``ValueError``, which :func:`read_recording` reports.

_NS_PER_S: Final = 1_000_000_000
_STAMP: Final = struct.Struct("<iI")
_U32: Final = struct.Struct("<I")
_I16: Final = struct.Struct("<h")
_F64: Final = struct.Struct("<d")
_F64X6: Final = struct.Struct("<6d")
_BOOL2: Final = struct.Struct("<??")


def _check_cdr(data: bytes) -> None:
    if data[:2] != b"\x00\x01":
        raise RecordingError(f"unsupported CDR encapsulation {data[:4].hex()} (need CDR_LE)")


def _string_at(data: bytes, pos: int) -> tuple[str, int]:
    """The CDR string at ``pos`` (4-aligned), and the offset after it."""
    pos += -pos % 4
    (n,) = _U32.unpack_from(data, pos)
    pos += 4
    if n < 1 or pos + n > len(data):
        raise RecordingError(f"bad CDR string length {n}")
    return data[pos : pos + n - 1].decode(), pos + n


def _strings_at(data: bytes, pos: int) -> tuple[list[str], int]:
    pos += -pos % 4
    (n,) = _U32.unpack_from(data, pos)
    pos += 4
    out = []
    for _ in range(n):
        text, pos = _string_at(data, pos)
        out.append(text)
    return out, pos


def _f64_array_at(data: bytes, pos: int) -> tuple[NDArray[np.float64], int]:
    pos += -pos % 4
    (n,) = _U32.unpack_from(data, pos)
    pos += 4
    if n:
        pos += (4 - pos) % 8
    return np.frombuffer(data, dtype="<f8", count=n, offset=pos), pos + 8 * n


def _header_at(data: bytes) -> tuple[int, str, int]:
    """Stamp (ns) and frame_id of a message's ``std_msgs/Header``, and the offset after it."""
    _check_cdr(data)
    sec, nanosec = _STAMP.unpack_from(data, 4)
    frame_id, pos = _string_at(data, 12)
    return sec * _NS_PER_S + nanosec, frame_id, pos


def _decode_biotac_all(data: bytes) -> tuple[int, list[tuple[int, NDArray[np.int16]]]]:
    """Stamp and ``(pdc, electrodes)`` of the five slots."""
    stamp, _, pos = _header_at(data)
    slots = []
    for _ in BIOTAC_ALL_SLOTS:
        pos += pos & 1
        pos += 4  # pac0, pac1
        pos += -pos % 4
        (n_pac,) = _U32.unpack_from(data, pos)
        pos += 4 + 2 * n_pac
        (pdc,) = _I16.unpack_from(data, pos)
        pos += 6  # pdc, tac, tdc
        pos += -pos % 4
        (n_el,) = _U32.unpack_from(data, pos)
        pos += 4
        slots.append((pdc, np.frombuffer(data, dtype="<i2", count=n_el, offset=pos)))
        pos += 2 * n_el
    return stamp, slots


class _NamesCache:
    """The last ``JointState.name`` block and its parse: the names rarely change."""

    __slots__ = ("blob", "names")

    def __init__(self) -> None:
        self.blob = b""
        self.names: list[str] = []


def _decode_joint_state(
    data: bytes, cache: _NamesCache
) -> tuple[int, list[str], NDArray[np.float64]]:
    stamp, _, pos = _header_at(data)
    pos += -pos % 4
    if cache.blob and data.startswith(cache.blob, pos):
        names = cache.names
        pos += len(cache.blob)
    else:
        start = pos
        names, pos = _strings_at(data, pos)
        cache.blob, cache.names = data[start:pos], names
    position, _ = _f64_array_at(data, pos)
    return stamp, names, position


def _decode_wrench(data: bytes) -> tuple[int, str, tuple[float, ...]]:
    stamp, frame_id, pos = _header_at(data)
    pos += (4 - pos) % 8
    return stamp, frame_id, _F64X6.unpack_from(data, pos)


def _decode_posterior(data: bytes) -> tuple[int, tuple[str, ...], tuple[float, ...]]:
    """Stamp, classes and probabilities of a ``letgo/msg/Posterior``."""
    stamp, _, pos = _header_at(data)
    classes, pos = _strings_at(data, pos)
    probabilities, _ = _f64_array_at(data, pos)
    return stamp, tuple(classes), tuple(probabilities.tolist())


def _decode_decision(data: bytes, v1: bool) -> tuple[int, Decision]:
    """Stamp and content of a ``letgo/msg/Decision`` (``t_s`` still 0; with ``v1``, the format
    version 1 layout, which carries the posterior)."""
    stamp, _, pos = _header_at(data)
    classes: list[str] = []
    posterior: tuple[float, ...] = ()
    if v1:
        classes, pos = _strings_at(data, pos)
        values, pos = _f64_array_at(data, pos)
        posterior = tuple(values.tolist())
    direction, pos = _string_at(data, pos)
    event, released = _BOOL2.unpack_from(data, pos)
    pos += 2
    pos += (4 - pos) % 8
    (load_change,) = _F64.unpack_from(data, pos)
    fault, _ = _string_at(data, pos + 8)
    return stamp, Decision(
        t_s=0.0,
        classes=tuple(classes),
        posterior=posterior or None,
        direction=direction or None,
        event=bool(event),
        released=bool(released),
        load_change=float(load_change),
        fault=fault or None,
    )


# --------------------------------------------------------------------------------------------
# Reader
# --------------------------------------------------------------------------------------------

_MCAP_MAGIC: Final = b"\x89MCAP0\r\n"
_RECORD_HEAD: Final = struct.Struct("<BQ")
_MESSAGE_HEAD: Final = struct.Struct("<HIQQ")


@dataclass
class _Scan:
    """The container-level content of an MCAP file, in file order."""

    schemas: dict[int, Schema] = field(default_factory=dict)
    channels: dict[int, Channel] = field(default_factory=dict)
    messages: list[tuple[int, bytes]] = field(default_factory=list)
    metadata: list[Metadata] = field(default_factory=list)
    attachments: list[Attachment] = field(default_factory=list)
    truncated: bool = False
    reason: str | None = None


def _decompress(chunk: Chunk) -> bytes:
    """A chunk's records, checked against its CRC."""
    if chunk.compression == "zstd":
        data = zstandard.decompress(chunk.data, max_output_size=chunk.uncompressed_size)
    elif chunk.compression == "lz4":
        data = lz4.frame.decompress(chunk.data)
    elif chunk.compression == "":
        data = chunk.data
    else:
        raise RecordingError(f"unsupported chunk compression {chunk.compression!r}")
    if len(data) != chunk.uncompressed_size:
        raise RecordingError(
            f"chunk decompresses to {len(data)} bytes, not {chunk.uncompressed_size}"
        )
    if chunk.uncompressed_crc and zlib.crc32(data) != chunk.uncompressed_crc:
        raise RecordingError("chunk CRC mismatch")
    return data


def _split_chunk(data: bytes, scan: _Scan) -> None:
    """Add the schema, channel and message records of one decompressed chunk to ``scan``,
    all or nothing."""
    messages: list[tuple[int, bytes]] = []
    schemas: list[Schema] = []
    channels: list[Channel] = []
    pos, end = 0, len(data)
    while pos < end:
        opcode, length = _RECORD_HEAD.unpack_from(data, pos)
        pos += 9
        if pos + length > end:
            raise RecordingError("a chunk record overruns its chunk")
        if opcode == Opcode.MESSAGE:
            channel_id = _MESSAGE_HEAD.unpack_from(data, pos)[0]
            messages.append((channel_id, data[pos + _MESSAGE_HEAD.size : pos + length]))
        elif opcode == Opcode.SCHEMA:
            schemas.append(Schema.read(ReadDataStream(BytesIO(data[pos : pos + length]))))
        elif opcode == Opcode.CHANNEL:
            channels.append(Channel.read(ReadDataStream(BytesIO(data[pos : pos + length]))))
        pos += length
    scan.messages.extend(messages)
    scan.schemas.update((s.id, s) for s in schemas)
    scan.channels.update((c.id, c) for c in channels)


def _scan(path: Path) -> _Scan:
    """Read every record up to the footer, or up to where the file stops making sense.

    A chunk's messages are taken only once the whole chunk has been read, decompressed and
    its CRC checked, so a cut file gives exactly its complete chunks."""
    scan = _Scan()
    size = path.stat().st_size
    with path.open("rb") as f:
        magic = f.read(len(_MCAP_MAGIC))
        if magic != _MCAP_MAGIC:
            raise RecordingError(f"{path} is not an MCAP file (it starts with {magic!r})")
        f.seek(0)
        records = StreamReader(f, emit_chunks=True).records
        good_until = len(_MCAP_MAGIC)
        while True:
            try:
                record = next(records)
                if isinstance(record, Chunk):
                    _split_chunk(_decompress(record), scan)
            except StopIteration:
                break
            except Exception as exc:
                # Cut or damaged bytes can fail anywhere in the record parser or a
                # decompressor; everything before ``good_until`` was whole.
                scan.truncated = True
                where = "ends" if f.tell() >= size else "is damaged"
                scan.reason = (
                    f"the file {where} after byte {good_until} of {size} "
                    f"({type(exc).__name__}: {exc})"
                )
                break
            if isinstance(record, Message):
                scan.messages.append((record.channel_id, record.data))
            elif isinstance(record, Schema):
                scan.schemas[record.id] = record
            elif isinstance(record, Channel):
                scan.channels[record.id] = record
            elif isinstance(record, Metadata):
                scan.metadata.append(record)
            elif isinstance(record, Attachment):
                scan.attachments.append(record)
            good_until = min(f.tell(), size)
    return scan


def _schema_name(scan: _Scan, channel: Channel) -> str:
    schema = scan.schemas.get(channel.schema_id)
    return "no schema" if schema is None else schema.name


def _decode_metadata(record: Metadata, out: dict[str, Any]) -> None:
    for key, text in record.metadata.items():
        if key.startswith("letgo."):
            continue
        try:
            out[key] = json.loads(text)
        except json.JSONDecodeError as exc:
            raise RecordingError(f"metadata {record.name}[{key!r}] is not JSON: {exc}") from exc


def _joint_index(names: tuple[str, ...]) -> NDArray[np.intp] | None:
    """Positions of :data:`JOINT_STATE_NAMES` in ``names`` (None when they are in order)."""
    if names == JOINT_STATE_NAMES:
        return None
    missing = [n for n in JOINT_STATE_NAMES if n not in names]
    if missing:
        raise RecordingError(f"{JOINT_STATES_TOPIC} lacks the joints {missing}")
    return np.array([names.index(n) for n in JOINT_STATE_NAMES], dtype=np.intp)


def read_recording(path: str | Path) -> Recording:
    """Read a letgo recording back (see the module docstring).

    A file that stops early (a killed writer, a cut copy) is read up to its last complete
    chunk, with ``truncated`` set and a :class:`TruncatedRecordingWarning`. A file that is not
    a letgo recording (no ``letgo.format`` record, no ``/rh/tactile`` channel, another tactile
    type or layout, no ``/joint_states``) raises :class:`RecordingError` naming each problem.
    """
    path = Path(path)
    scan = _scan(path)
    try:
        return _interpret(path, scan)
    except (struct.error, UnicodeDecodeError, ValueError) as exc:
        if isinstance(exc, RecordingError):
            raise
        raise RecordingError(f"{path}: a message does not decode ({exc})") from exc


def _interpret(path: Path, scan: _Scan) -> Recording:
    problems: list[str] = []
    fmt = next((m.metadata for m in scan.metadata if m.name == METADATA_FORMAT_RECORD), None)
    version = FORMAT_VERSION
    time_base_ns = DEFAULT_TIME_BASE_NS
    if fmt is None or fmt.get("format") != FORMAT_NAME:
        problems.append(f"no {METADATA_FORMAT_RECORD!r} metadata record naming {FORMAT_NAME!r}")
    else:
        try:
            version = int(fmt["format_version"])
            time_base_ns = int(fmt["time_base_ns"])
        except (KeyError, ValueError) as exc:
            problems.append(f"bad {METADATA_FORMAT_RECORD!r} record ({exc!r})")
        if version > FORMAT_VERSION:
            problems.append(f"format version {version} is newer than this reader's")

    by_topic: dict[str, list[int]] = {}
    for cid, ch in scan.channels.items():
        by_topic.setdefault(ch.topic, []).append(cid)

    legacy: set[int] = set()

    def channel_for(
        topic: str, msgtype: str, required: bool, old_fields: list | None = None
    ) -> int | None:
        """The channel of ``topic``, checked; with ``old_fields`` an older layout of
        ``msgtype`` is accepted too (its channel is put in ``legacy``)."""
        ids = by_topic.get(topic, [])
        if not ids:
            if required:
                listing = ", ".join(
                    f"{ch.topic} [{_schema_name(scan, ch)}]" for ch in scan.channels.values()
                )
                problems.append(f"no {topic} channel (channels: {listing or 'none'})")
            return None
        if len(ids) > 1:
            problems.append(f"{len(ids)} channels on {topic}")
            return None
        ch = scan.channels[ids[0]]
        schema = scan.schemas.get(ch.schema_id)
        problem = _layout_problem(topic, ch, schema, msgtype)
        old_ok = old_fields is not None and problem is not None
        if old_ok and _layout_problem(topic, ch, schema, msgtype, old_fields) is None:
            legacy.add(ids[0])
            return ids[0]
        if problem:
            problems.append(problem)
            return None
        return ids[0]

    # A letgo file cut before its first chunk holds no channel: empty, not foreign.
    cut_early = scan.truncated and not scan.channels and not problems
    tactile_id = channel_for(TACTILE_TOPIC, BIOTAC_ALL, required=not cut_early)
    joint_id = channel_for(JOINT_STATES_TOPIC, JOINT_STATE, required=not cut_early)
    decision_id = channel_for(
        DECISION_TOPIC, DECISION, required=False, old_fields=_parse_fields(DECISION_V1_MSG, "")
    )
    posterior_id = channel_for(POSTERIOR_TOPIC, POSTERIOR, required=False)
    wrench_topics: dict[int, str] = {}
    for topic, ids in by_topic.items():
        if _schema_name(scan, scan.channels[ids[0]]) == WRENCH_STAMPED:
            wrench_id = channel_for(topic, WRENCH_STAMPED, required=False)
            if wrench_id is not None:
                wrench_topics[wrench_id] = topic
    if problems:
        if scan.truncated:
            problems.append(f"and it is truncated: {scan.reason}")
        raise RecordingError(f"{path} is not a readable letgo recording: " + "; ".join(problems))

    metadata: dict[str, Any] = {}
    aborted: str | None = None
    for record in scan.metadata:
        if record.name in (METADATA_RECORD, METADATA_FINAL_RECORD):
            _decode_metadata(record, metadata)
        if record.name == METADATA_FINAL_RECORD:
            aborted = record.metadata.get("letgo.aborted", aborted)

    def seconds(stamp_ns: int) -> float:
        return (stamp_ns - time_base_ns) / 1e9

    frames: list[SensorFrame] = []
    decision_rows: list[tuple[int, Decision]] = []
    posteriors: dict[int, tuple[tuple[str, ...], tuple[float, ...]]] = {}
    wrench_rows: dict[int, list[tuple[int, str, tuple[float, ...]]]] = {
        c: [] for c in wrench_topics
    }
    pending: tuple[int, NDArray[np.float64], NDArray[np.float64]] | None = None
    names_cache = _NamesCache()
    names_seen: tuple[str, ...] | None = None
    index: NDArray[np.intp] | None = None
    for cid, data in scan.messages:
        if cid == tactile_id:
            if pending is not None:
                raise RecordingError(
                    f"{path}: two {TACTILE_TOPIC} messages without a {JOINT_STATES_TOPIC} "
                    f"message between them (at {seconds(pending[0])} s)"
                )
            stamp, slots = _decode_biotac_all(data)
            el = np.empty((N_FINGERS, N_ELECTRODES))
            pdc = np.empty(N_FINGERS)
            for j, s in enumerate(SLOT_OF_FINGER):
                if len(slots[s][1]) != N_ELECTRODES:
                    raise RecordingError(
                        f"{path}: {TACTILE_TOPIC} slot {BIOTAC_ALL_SLOTS[s]} has "
                        f"{len(slots[s][1])} electrodes at {seconds(stamp)} s, expected 19"
                    )
                pdc[j] = slots[s][0]
                el[j] = slots[s][1]
            pending = (stamp, pdc, el)
        elif cid == joint_id:
            stamp, names, position = _decode_joint_state(data, names_cache)
            if pending is None or pending[0] != stamp:
                raise RecordingError(
                    f"{path}: the {JOINT_STATES_TOPIC} message at {seconds(stamp)} s does not "
                    f"follow a {TACTILE_TOPIC} message with the same stamp"
                )
            if len(position) != len(names):
                raise RecordingError(
                    f"{path}: {JOINT_STATES_TOPIC} at {seconds(stamp)} s has {len(names)} "
                    f"names and {len(position)} positions"
                )
            key = tuple(names)
            if key != names_seen:
                names_seen, index = key, _joint_index(key)
            q = position.astype(np.float64) if index is None else position[index]
            frames.append(SensorFrame(seconds(stamp), pending[1], pending[2], q))
            pending = None
        elif cid == decision_id:
            decision_rows.append(_decode_decision(data, cid in legacy))
        elif cid == posterior_id:
            stamp, classes, probabilities = _decode_posterior(data)
            posteriors[stamp] = (classes, probabilities)
        elif cid in wrench_rows:
            wrench_rows[cid].append(_decode_wrench(data))

    reason = scan.reason
    if pending is not None:
        if not scan.truncated:
            raise RecordingError(
                f"{path}: the last {TACTILE_TOPIC} message has no {JOINT_STATES_TOPIC} message"
            )
        reason = f"{reason}; dropped a last frame without its joint state"

    decisions = []
    for stamp, d in decision_rows:
        classes, posterior = posteriors.get(stamp, (d.classes, d.posterior))
        decisions.append(
            dataclasses.replace(d, t_s=seconds(stamp), classes=classes, posterior=posterior)
        )

    wrenches: dict[str, WrenchSeries] = {}
    for cid, rows in wrench_rows.items():
        values = np.array([r[2] for r in rows], dtype=np.float64).reshape(-1, 6)
        wrenches[wrench_topics[cid]] = WrenchSeries(
            t_s=np.array([seconds(r[0]) for r in rows], dtype=np.float64),
            force_N=values[:, :3].copy(),
            torque_Nm=values[:, 3:].copy(),
            frame_id=rows[0][1] if rows else "",
        )

    if scan.truncated:
        warnings.warn(
            f"{path} is truncated: {reason}; read {len(frames)} frames from its complete chunks",
            TruncatedRecordingWarning,
            stacklevel=3,
        )
    return Recording(
        path=path,
        frames=frames,
        metadata=metadata,
        wrenches=wrenches,
        decisions=decisions,
        time_base_ns=time_base_ns,
        truncated=scan.truncated,
        truncation_reason=reason,
        aborted=aborted,
        format_version=version,
    )
