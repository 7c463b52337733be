"""Offline replay: letgo's own MCAP recordings through the core, real Shadow hand bags through
the force estimator.

* :func:`replay_recording` replays a letgo recording (``letgo.io.recording``) through
  :class:`~letgo.core.controller.HandoverController` exactly as it ran (tare, calibration with the
  recorded hold efforts, one step per handover frame), optionally with a direction model, and
  writes the decisions (``decisions.jsonl``) and the Fig. 10/11-like plots; optionally it
  streams the replay to a live view (:func:`stream_replay`, ``letgo replay --foxglove``).
* :func:`replay_bag_stream` runs the whole core over a ROS 1 bag recorded from a hand at its
  sensor rate (``BiotacAll`` and ``JointState``, topics by type or by name), with the tare and
  calibration spans given in seconds.
* :func:`read_tactile_bag` reads the ``sr_robot_msgs/BiotacAll`` messages of a ROS 1 bag (the
  type is registered from the definition stored in the bag itself, since ``sr_robot_msgs`` is
  installed nowhere), and :func:`replay_bag` runs them through the force estimator (Eq. 3-5)
  and writes ``forces.jsonl``.

Layer: above the core (imports the controller, the estimator, the recording reader and the
plots); never the simulator. ``rosbags`` is imported only by the bag functions.
"""

from __future__ import annotations

import bz2
import dataclasses
import json
import math
import struct
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Final

import numpy as np
from numpy.typing import NDArray

from letgo.core.frames import FINGERS, JOINT_NAMES, N_ELECTRODES, SensorFrame
from letgo.io.messages import BIOTAC_ALL_SLOTS, SLOT_OF_FINGER, contact_force_topic

if TYPE_CHECKING:
    from letgo.core.controller import StepResult
    from letgo.io.recording import Recording
    from letgo.io.sinks import Sink

BIOTAC_ALL_TYPE: Final = "sr_robot_msgs/msg/BiotacAll"
CONTACT_PDC_RISE_COUNTS: Final = 30.0
"""A message is a contact message when some sensor's PDC is this far above its rest."""


class ReplayError(ValueError):
    """A file that cannot be replayed as asked (the message says why)."""


# --------------------------------------------------------------------------------------------
# ROS 1 bags
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class TactileLog:
    """The ``BiotacAll`` messages of one bag, in file order.

    Attributes:
        path: the bag.
        topic: the tactile topic.
        timestamp_s: ``(n,)`` header stamps (s), or the bag's receive time where the header
            stamp is zero.
        pdc: ``(n, 5)`` raw PDC counts, slots in ``BiotacAll`` order (FF, MF, RF, LF, TH).
        electrodes: ``(n, 5, 19)`` raw electrode counts, same slot order.
        truncated: the bag stops before its end (no index); the messages before the cut were
            read by scanning the records.
        truncation_reason: why the bag's own index could not be used, if truncated.
        slots: :data:`BIOTAC_ALL_SLOTS`.
        finger_slots: :data:`SLOT_OF_FINGER`, the slots of the paper's TH, FF, MF.
    """

    path: Path
    topic: str
    timestamp_s: NDArray[np.float64]
    pdc: NDArray[np.float64]
    electrodes: NDArray[np.float64]
    truncated: bool = False
    truncation_reason: str | None = None
    slots: tuple[str, ...] = BIOTAC_ALL_SLOTS
    finger_slots: tuple[int, ...] = SLOT_OF_FINGER

    def __len__(self) -> int:
        return len(self.timestamp_s)

    @property
    def finger_pdc(self) -> NDArray[np.float64]:
        """``(n, 3)`` PDC of the paper's fingers (TH, FF, MF)."""
        return self.pdc[:, list(self.finger_slots)]

    @property
    def finger_electrodes(self) -> NDArray[np.float64]:
        """``(n, 3, 19)`` electrodes of the paper's fingers (TH, FF, MF)."""
        return self.electrodes[:, list(self.finger_slots)]


@dataclass(frozen=True)
class _Conn:
    topic: str
    msgtype: str
    msgdef: str


def _fields(buf: bytes) -> dict[str, bytes]:
    """A ROS 1 bag record header: ``len name=value`` fields."""
    out: dict[str, bytes] = {}
    pos = 0
    while pos + 4 <= len(buf):
        (n,) = struct.unpack_from("<I", buf, pos)
        pos += 4
        name, _, value = buf[pos : pos + n].partition(b"=")
        out[name.decode()] = value
        pos += n
    return out


def _records(buf: bytes) -> Iterator[tuple[dict[str, bytes], bytes]]:
    """The complete records of ``buf``; stops at the first incomplete one."""
    pos = 0
    while pos + 4 <= len(buf):
        (hlen,) = struct.unpack_from("<I", buf, pos)
        if pos + 4 + hlen + 4 > len(buf):
            return
        header = _fields(buf[pos + 4 : pos + 4 + hlen])
        pos += 4 + hlen
        (dlen,) = struct.unpack_from("<I", buf, pos)
        pos += 4
        data = buf[pos : pos + dlen]
        pos += dlen
        yield header, data
        if len(data) < dlen:
            return


def _scan_bag(path: Path) -> tuple[dict[int, _Conn], list[tuple[int, int, bytes]]]:
    """Connections and messages of a bag read record by record, without its index (the index
    sits at the end, so a cut bag has none). Chunks cut short are read up to the cut when
    uncompressed or bz2-compressed (bz2 decompresses a prefix)."""
    raw = path.read_bytes()
    magic = b"#ROSBAG V2.0\n"
    if not raw.startswith(magic):
        raise ReplayError(f"{path}: not a ROS 1 bag (no {magic!r} line)")
    conns: dict[int, _Conn] = {}
    msgs: list[tuple[int, int, bytes]] = []

    def visit(buf: bytes, depth: int) -> None:
        for header, data in _records(buf):
            op = header.get("op", b"\x00")[0]
            if op == 0x05 and depth == 0:  # chunk
                comp = header.get("compression", b"none").decode()
                if comp == "none":
                    visit(data, 1)
                elif comp == "bz2":
                    dec = bz2.BZ2Decompressor()
                    try:
                        visit(dec.decompress(data), 1)
                    except (OSError, EOFError):
                        return
                else:  # lz4 prefixes are not read here
                    return
            elif op == 0x07:  # connection
                cid = struct.unpack("<I", header["conn"])[0]
                info = _fields(data)
                if "type" in info:
                    conns[cid] = _Conn(
                        header["topic"].decode(),
                        info["type"].decode(),
                        info.get("message_definition", b"").decode(),
                    )
            elif op == 0x02:  # message data
                cid = struct.unpack("<I", header["conn"])[0]
                sec, nsec = struct.unpack("<II", header["time"])
                msgs.append((cid, sec * 1_000_000_000 + nsec, data))

    visit(raw[len(magic) :], 0)
    return conns, msgs


def _ros2_name(msgtype: str) -> str:
    pkg, _, name = msgtype.rpartition("/")
    pkg = pkg.removesuffix("/msg")
    return f"{pkg}/msg/{name}"


def _typestore(msgtype: str, msgdef: str) -> Any:
    """A ROS 1 typestore with ``msgtype`` and its dependencies registered from the definition
    stored in the bag (types the store already knows are kept)."""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    store = get_typestore(Stores.ROS1_NOETIC)
    try:
        types = get_types_from_msg(msgdef, msgtype)
    except Exception as exc:  # the definition text itself is broken
        raise ReplayError(f"cannot parse the stored definition of {msgtype}: {exc}") from exc
    store.register({k: v for k, v in types.items() if k not in store.fielddefs})
    return store


def _field_names(obj: object) -> list[str]:
    if dataclasses.is_dataclass(obj):
        return [f.name for f in dataclasses.fields(obj)]
    return sorted(k for k in vars(obj) if not k.startswith("_"))


def read_tactile_bag(path: str | Path, topic: str | None = None) -> TactileLog:
    """Read the ``sr_robot_msgs/BiotacAll`` messages of a ROS 1 bag.

    The topic is found by type unless ``topic`` is given. The type (and its ``Biotac``
    dependency) is registered from the message definition stored in the bag, so both the
    layout of ``docs/biotac.md`` and the real bags' one (with an ``int16[] pac`` field) read.
    A bag whose index cannot be read (cut short) is scanned record by record: what precedes
    the cut is returned with ``truncated=True``.

    Raises:
        ReplayError: no ``BiotacAll`` topic (the topics found are listed), ``topic`` absent,
            a layout without ``pdc``/``electrodes`` (the fields found are named), or a cut bag
            with no tactile message before the cut.
    """
    from rosbags.rosbag1 import Reader, ReaderError

    path = Path(path)
    if not path.is_file():
        raise ReplayError(f"{path}: no such file")
    truncated, reason = False, None
    conns: dict[int, _Conn] = {}
    msgs: list[tuple[int, int, bytes]] = []
    try:
        with Reader(path) as reader:
            conns = {c.id: _Conn(c.topic, c.msgtype, c.msgdef.data) for c in reader.connections}
            want = [c for c in reader.connections if _wanted(c.topic, c.msgtype, topic)]
            if want:
                msgs = [(c.id, stamp, data) for c, stamp, data in reader.messages(want)]
    except ReaderError as exc:
        truncated, reason = True, f"{exc}"
        conns, msgs = _scan_bag(path)
        conns = {k: _Conn(c.topic, _ros2_name(c.msgtype), c.msgdef) for k, c in conns.items()}
    topics = sorted({f"{c.topic} ({c.msgtype})" for c in conns.values()})
    chosen = {k: c for k, c in conns.items() if _wanted(c.topic, c.msgtype, topic)}
    if not chosen:
        what = f"no topic {topic!r}" if topic else f"no {BIOTAC_ALL_TYPE} topic"
        cut = " before the cut" if truncated else ""
        raise ReplayError(f"{path}: {what}{cut}; topics: {', '.join(topics) or 'none'}")
    first = next(iter(chosen.values()))
    store = _typestore(first.msgtype, first.msgdef)
    rows = [(stamp, data) for cid, stamp, data in msgs if cid in chosen]
    if not rows:
        cut = " before the cut" if truncated else ""
        raise ReplayError(f"{path}: topic {first.topic} has no messages{cut}")
    t, pdc, el = [], [], []
    for stamp, data in rows:
        msg = store.deserialize_ros1(data, first.msgtype)
        tactiles = getattr(msg, "tactiles", None)
        if tactiles is None or len(tactiles) != len(BIOTAC_ALL_SLOTS):
            raise ReplayError(
                f"{path}: {first.msgtype} has fields {_field_names(msg)}, not 'tactiles' with "
                f"{len(BIOTAC_ALL_SLOTS)} sensors"
            )
        s0 = tactiles[0]
        if not (hasattr(s0, "pdc") and hasattr(s0, "electrodes")):
            raise ReplayError(
                f"{path}: unknown BioTAC layout: fields {_field_names(s0)}, "
                "need 'pdc' and 'electrodes'"
            )
        e = np.array([np.asarray(s.electrodes, dtype=float) for s in tactiles])
        if e.shape != (len(BIOTAC_ALL_SLOTS), N_ELECTRODES):
            raise ReplayError(f"{path}: electrodes of shape {e.shape}, expected (5, 19)")
        hs = getattr(getattr(msg, "header", None), "stamp", None)
        head_ns = 0 if hs is None else hs.sec * 1_000_000_000 + hs.nanosec
        t.append((head_ns or stamp) * 1e-9)
        pdc.append([float(s.pdc) for s in tactiles])
        el.append(e)
    return TactileLog(
        path=path,
        topic=first.topic,
        timestamp_s=np.array(t),
        pdc=np.array(pdc),
        electrodes=np.array(el),
        truncated=truncated,
        truncation_reason=reason,
    )


JOINT_STATE_TYPE: Final = "sensor_msgs/msg/JointState"


@dataclass(frozen=True)
class JointLog:
    """The ``sensor_msgs/JointState`` messages of one bag: times (s), the core's 15 joint
    angles (rad) and, if the messages carry them, efforts (N m), in
    :data:`letgo.core.frames.JOINT_NAMES` order."""

    topic: str
    timestamp_s: NDArray[np.float64]
    positions_rad: NDArray[np.float64]
    efforts_Nm: NDArray[np.float64] | None


def read_joint_bag(path: str | Path, topic: str | None = None, prefix: str = "rh_") -> JointLog:
    """Read a bag's joint states: ``topic``, or the one ``JointState`` topic naming all of the
    core's joints (``prefix`` + ``FFJ1`` ...).

    Raises:
        ReplayError: no such topic, several candidates (named, pick one with a flag), or
            messages that lack some of the joints.
    """
    from rosbags.rosbag1 import Reader
    from rosbags.typesys import Stores, get_typestore

    from letgo.ros1.bridge import BridgeError, JointStateMap

    store = get_typestore(Stores.ROS1_NOETIC)
    want = [prefix + j for j in JOINT_NAMES]
    with Reader(Path(path)) as reader:
        conns = [
            c for c in reader.connections
            if (c.topic == topic if topic else _ros2_name(c.msgtype) == JOINT_STATE_TYPE)
        ]  # fmt: skip
        if not conns:
            what = f"no topic {topic!r}" if topic else f"no {JOINT_STATE_TYPE} topic"
            raise ReplayError(f"{path}: {what}: the core needs joint angles")
        by_topic: dict[str, list] = {}
        for c, stamp, data in reader.messages(conns):
            by_topic.setdefault(c.topic, []).append(
                (stamp, store.deserialize_ros1(data, c.msgtype))
            )
    complete = {t: m for t, m in by_topic.items() if m and set(want) <= set(m[0][1].name)}
    if not complete:
        raise ReplayError(f"{path}: no JointState topic names all of {want}")
    if len(complete) > 1:
        raise ReplayError(f"{path}: several JointState topics {sorted(complete)}: choose one")
    chosen, msgs = next(iter(complete.items()))
    pick = JointStateMap(prefix)
    t, q, tau = [], [], []
    for stamp, m in msgs:
        try:
            q.append(pick.positions_rad(m.name, m.position))
            tau.append(pick.efforts_Nm(m.name, m.effort))
        except BridgeError as exc:
            raise ReplayError(f"{path}: a {chosen} message: {exc}") from exc
        hs = m.header.stamp
        t.append((hs.sec * 1_000_000_000 + hs.nanosec or stamp) * 1e-9)
    efforts = None if any(x is None for x in tau) else np.array(tau)
    return JointLog(chosen, np.array(t), np.array(q), efforts)


def replay_bag_stream(
    path: str | Path,
    model: Any,
    out_dir: str | Path,
    tare_s: tuple[float, float],
    calibration_s: tuple[float, float],
    tactile_topic: str | None = None,
    joints_topic: str | None = None,
    force_models_path: str | Path | None = None,
) -> dict[str, Any]:
    """Run the whole core over a ROS 1 bag recorded from a hand at its sensor rate (e.g.
    ``rosbag record /rh/tactile /joint_states``), as :func:`replay_recording` does for a
    letgo recording. A bag carries no sensor calibration: the learnt forces come from
    ``force_models_path`` (the hand's force model file), else from the models letgo ships.

    Each tactile message becomes a frame with the latest joint state at or before it. Times
    are seconds from the first tactile message: tare on ``tare_s = (start, end)``, calibrate
    on ``calibration_s``, with the mean measured ``JointState.effort`` over it as the hold
    efforts (none if the messages carry no efforts), and step on every frame after it.
    Writes ``decisions.jsonl`` and the plots like :func:`replay_recording`.
    """
    tactile = read_tactile_bag(path, tactile_topic)
    joints = read_joint_bag(path, joints_topic)
    (a, b), (c, d) = tare_s, calibration_s
    if not (a < b <= c < d):
        raise ReplayError(f"need tare start < end <= calibration start < end, got {tare_s}, "
                          f"{calibration_s}")  # fmt: skip
    t0 = float(tactile.timestamp_s[0])
    k = np.searchsorted(joints.timestamp_s, tactile.timestamp_s, side="right") - 1
    frames = [
        SensorFrame.from_arrays(
            t - t0 - d, tactile.finger_pdc[i], tactile.finger_electrodes[i], joints.positions_rad[j]
        )
        for i, (t, j) in enumerate(zip(tactile.timestamp_s, k, strict=True))
        if j >= 0 and t - t0 >= a
    ]
    hold = None
    if joints.efforts_Nm is not None:
        rel = joints.timestamp_s - t0
        in_calibration = (rel >= c) & (rel < d)
        if in_calibration.any():
            hold = joints.efforts_Nm[in_calibration].mean(axis=0)
    hand = _hand_models(path, force_models_path)  # a bag carries none
    steps = _run_core(frames, b - d, c - d, hold, model, path, hand)
    summary = _write_outputs(steps, model, Path(out_dir))
    return {
        "file": str(path), "tactile_topic": tactile.topic, "joints_topic": joints.topic,
        "hold_efforts": hold is not None, **summary, "truncated": tactile.truncated,
    }  # fmt: skip


def _wanted(conn_topic: str, msgtype: str, topic: str | None) -> bool:
    if topic is not None:
        return conn_topic == topic
    return _ros2_name(msgtype) == BIOTAC_ALL_TYPE


def replay_bag(path: str | Path, out_dir: str | Path, topic: str | None = None) -> dict[str, Any]:
    """Estimated contact force of every tactile message of a ROS 1 bag (Eq. 3-5).

    Rest levels per sensor are those of the bag's message with that sensor's lowest PDC: the
    bags hold snapshots 1 to 2 s apart taken while the hand closes, with no contact-free
    stretch at the start to tare on as the core does on a stream, and the lowest PDC is the
    message closest to no contact. No streaming controller runs: the core expects frames at
    its 100 Hz period and its gap check refuses (faults on) snapshots 1 to 2 s apart by
    design, so only the estimator is applied.

    Writes ``out_dir/forces.jsonl`` (per message: ``t``, and per slot FF, MF, RF, LF, TH its
    PDC rise over rest and force ``[x, y, z]`` N in the fingertip frame) and returns a summary:
    messages, contact messages (some sensor's PDC more than
    :data:`CONTACT_PDC_RISE_COUNTS` over rest), contact messages per slot, truncated.
    """
    from letgo.core.biotac import estimate_force

    log = read_tactile_bag(path, topic)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    rest_idx = np.argmin(log.pdc, axis=0)  # (5,)
    slots = np.arange(len(log.slots))
    rest_pdc = log.pdc[rest_idx, slots]
    rest_el = log.electrodes[rest_idx, slots]
    forces = estimate_force(log.electrodes, log.pdc, rest_el[None], rest_pdc[None])  # (n,5,3)
    rise = log.pdc - rest_pdc[None]
    contact = rise > CONTACT_PDC_RISE_COUNTS
    with (out / "forces.jsonl").open("w") as fh:
        for k in range(len(log)):
            row = {
                "t": float(log.timestamp_s[k]),
                "pdc_rise": {s: float(rise[k, i]) for i, s in enumerate(log.slots)},
                "force_E_N": {s: forces[k, i].tolist() for i, s in enumerate(log.slots)},
            }
            fh.write(json.dumps(row) + "\n")
    return {
        "file": str(log.path),
        "topic": log.topic,
        "messages": len(log),
        "contact_messages": int(contact.any(axis=1).sum()),
        "contact_messages_per_slot": {s: int(contact[:, i].sum()) for i, s in enumerate(log.slots)},
        "rest_pdc": {s: float(rest_pdc[i]) for i, s in enumerate(log.slots)},
        "max_force_N": float(np.linalg.norm(forces, axis=-1).max()),
        "truncated": log.truncated,
        "out": str(out / "forces.jsonl"),
    }


# --------------------------------------------------------------------------------------------
# letgo recordings
# --------------------------------------------------------------------------------------------


def _num(x: float) -> float | None:
    return None if math.isnan(x) else float(x)


def stream_replay(
    rec: Recording, steps: Sequence[StepResult], classes: Sequence[str], sink: Sink
) -> None:
    """Write a replayed recording to ``sink`` in recorded order: every frame, the replayed
    step of each handover frame (``steps``, one per frame from ``t = 0``; they replace the
    recorded decisions and contact forces), and the recorded wrenches of other topics (e.g.
    the receiver's), each after the frame it came with. Wrap ``sink`` in
    :class:`letgo.io.sinks.Paced` to stream at the recorded timing."""
    replayed = {contact_force_topic(f) for f in FINGERS}
    rows = sorted(
        (float(w.t_s[k]), topic, k)
        for topic, w in rec.wrenches.items()
        if topic not in replayed
        for k in range(len(w.t_s))
    )
    step_of = iter(steps)
    i = 0

    def wrenches_until(t_s: float) -> None:
        nonlocal i
        while i < len(rows) and rows[i][0] <= t_s:
            t, topic, k = rows[i]
            w = rec.wrenches[topic]
            sink.write_wrench(topic, t, w.force_N[k], w.torque_Nm[k], w.frame_id)
            i += 1

    for f in rec.frames:
        sink.write_frame(f)
        if f.timestamp_s >= 0.0:
            sink.write_step(next(step_of), classes)
        wrenches_until(f.timestamp_s)
    wrenches_until(math.inf)


def replay_recording(
    path: str | Path,
    model: Any = None,
    out_dir: str | Path = "letgo-replay",
    live: Sink | None = None,
    force_models_path: str | Path | None = None,
) -> dict[str, Any]:
    """Replay a letgo MCAP recording through the core as it ran: tare on its tare frames,
    calibrate on its calibration frames with the recorded hold efforts, step on every
    handover frame (``timestamp_s >= 0``), with ``model`` (a direction model) if given.
    With ``live`` (e.g. a paced :class:`letgo.io.live.LiveView`), the replay is also written to
    it (:func:`stream_replay`) once the outputs are written. The learnt forces come from the
    hand's force models the recording carries (metadata ``force_models``, written by the
    simulator and the ROS node), or from ``force_models_path`` if given, else from the models
    letgo ships.

    Writes ``out_dir/decisions.jsonl`` (per handover frame: ``t``, ``forces_E_N`` per finger,
    ``load_change`` (null while the window fills), ``event``, ``posterior``, ``direction``,
    ``released``), ``forces.png`` (Fig. 10) and ``posteriors.png`` (Fig. 11); returns a
    summary (frames, events, released, release_time, truncated, fault).

    Raises:
        ReplayError: the recording lacks the metadata needed to tare and calibrate.
    """
    from letgo.io.recording import read_recording

    rec = read_recording(path)
    meta = rec.metadata
    missing = [k for k in ("tare_end_s", "calibration_start_s", "hold_efforts_Nm") if k not in meta]
    if missing:
        raise ReplayError(f"{path}: recording metadata lacks {', '.join(missing)}")
    hand = _hand_models(path, force_models_path, meta.get("force_models"))
    steps = _run_core(
        rec.frames, meta["tare_end_s"], meta["calibration_start_s"],
        np.asarray(meta["hold_efforts_Nm"]), model, path, hand,
    )  # fmt: skip
    summary = _write_outputs(steps, model, Path(out_dir))
    if live is not None:
        stream_replay(rec, steps, tuple(model.classes) if model is not None else (), live)
    return {"file": str(rec.path), **summary, "truncated": rec.truncated} | (
        {} if live is None else {"streamed": True}
    )


def _run_core(
    frames: Sequence[SensorFrame],
    tare_end_s: float,
    calibration_start_s: float,
    hold_efforts_Nm: NDArray[np.float64] | None,
    model: Any,
    path: str | Path,
    force_models: Any = None,
) -> list[StepResult]:
    """Tare on the frames before ``tare_end_s``, calibrate on those from
    ``calibration_start_s`` to 0, step on every frame from 0 on. ``force_models``: the
    recorded hand's force models, else the ones letgo ships for real BioTACs."""
    from letgo.core.controller import ControllerConfig, HandoverController
    from letgo.io.recording import phases

    config = ControllerConfig()
    if model is not None:  # the feature pipeline the model was trained with
        config = config.for_model(model)
    ctl = HandoverController(model=model, config=config, force_models=force_models)
    tare, calib, handover = phases(frames, tare_end_s, calibration_start_s)
    if not tare or not calib:
        raise ReplayError(f"{path}: no tare or calibration frames (cut too early?)")
    ctl.tare(tare)
    ctl.calibrate(calib, hold_efforts_Nm=hold_efforts_Nm)
    return [ctl.step(f) for f in handover]


def _hand_models(
    path: str | Path, force_models_path: str | Path | None, recorded: Any = None
) -> Any:
    """The replayed hand's force models: the file named, else those the recording carries
    (its metadata's ``force_models``), else None (the controller's default, the shipped
    ones). A model that does not read is a :class:`ReplayError`."""
    from letgo.core.force_model import ForceModelError, force_models_from_json, load_force_models

    try:
        if force_models_path is not None:
            return load_force_models(force_models_path)
        if recorded is not None:
            return force_models_from_json(recorded, f"{path}: metadata force_models")
    except ForceModelError as exc:
        raise ReplayError(str(exc)) from None
    return None


def _write_outputs(steps: Sequence[StepResult], model: Any, out: Path) -> dict[str, Any]:
    """``decisions.jsonl`` and the Fig. 10/11 plots; the summary of the steps."""
    from letgo.analysis.plots import plot_forces, plot_posteriors

    out.mkdir(parents=True, exist_ok=True)
    with (out / "decisions.jsonl").open("w") as fh:
        for r in steps:
            row = {
                "t": r.timestamp_s,
                "forces_E_N": {f: r.tip_force_E_N[j].tolist() for j, f in enumerate(FINGERS)},
                "load_change": _num(r.load_change),
                "event": bool(r.event),
                "posterior": None if r.posterior is None else r.posterior.tolist(),
                "direction": r.direction,
                "released": bool(r.released),
            }
            fh.write(json.dumps(row) + "\n")
    plots = [out / "forces.png", out / "posteriors.png"]
    if steps:
        plot_forces(steps, plots[0])
        plot_posteriors(steps, tuple(model.classes) if model is not None else (), plots[1])
    release = next((r.release_time_s for r in steps if r.release_time_s is not None), None)
    fault = next((r.fault for r in steps if r.fault is not None), None)
    return {
        "frames": len(steps),
        "events": int(sum(r.event for r in steps)),
        "released": bool(steps and steps[-1].released),
        "release_time": release,
        "fault": None if fault is None else str(fault),
        "out": str(out / "decisions.jsonl"),
        "plots": [str(p) for p in plots if p.exists()],
    }
