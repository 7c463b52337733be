"""Reader for the Robotic-Finger BioTAC logs (``../shared/data/real/robotic_finger``).

Test support only, not part of ``letgo``. Each sample is a ``rospy.loginfo`` block written by
the recorder's synchronised callback (BioTAC + two motion-capture poses)::

    [rosout][INFO] 2019-10-16 18:16:04,218:
    pdc:
    2412
    electrode:
    (2987, 3450, ..., 3108)
    z_dir:
    [[-0.00424279]
     [ 0.0304494 ]
     [ 0.99953348]]

``z_dir`` is numpy's ``str()`` of a 3x1 array, so numbers are padded to a common width
(``[ 0.0304494 ]``). A parser that expects ``[number]`` silently drops every block in which
one component has a trailing zero, about 27 % of them: that is where the data README's
5,185 / 4,697 samples come from; the files hold 7,107 / 6,470 complete, distinct blocks.
The reader is defensive anyway: blocks cut short or interleaved with other log lines are
dropped and counted, exact repeats (same time stamp and values) are kept once, and samples
are returned in time order.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

N_ELECTRODES = 19

# Any rospy log header starts a new record; only ``[rosout][INFO]`` records carry samples.
_HEADER = re.compile(
    r"^\[(?P<logger>[\w.]+)\]\[(?P<level>[A-Z]+)\] (?P<stamp>\d{4}-\d\d-\d\d [\d:,]+):", re.M
)
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?nan|[-+]?inf"
_BODY = re.compile(
    r"\s*pdc:\s*(?P<pdc>[-+]?\d+)"
    r"\s*electrode:\s*\((?P<electrodes>[^()]*)\)"
    r"\s*z_dir:\s*\[(?P<z>(?:\s*\[\s*(?:" + _NUMBER + r")\s*\]){3})\s*\]\s*",
)


@dataclass(frozen=True)
class FingerLog:
    """One log file as arrays, in time order."""

    t_s: NDArray[np.float64]  # (n,) seconds since the first sample (logging wall time)
    pdc: NDArray[np.float64]  # (n,) raw counts
    electrodes: NDArray[np.float64]  # (n, 19) raw counts, E1..E19
    z_dir: NDArray[np.float64]  # (n, 3) unit surface normal, motion-capture hand frame
    n_records: int  # ``[rosout][INFO]`` records seen
    n_partial: int  # of which incomplete, malformed or non-finite, dropped
    n_repeats: int  # exact repeats dropped

    def __len__(self) -> int:
        return len(self.t_s)


def _parse_stamp(stamp: str) -> float:
    return datetime.fromisoformat(stamp).timestamp()  # ISO 8601, comma before milliseconds


def _sample_values(body: str) -> list[float] | None:
    """``[pdc, E1..E19, zx, zy, zz]`` of one record body, or None if it is not a whole sample."""
    m = _BODY.fullmatch(body)
    if m is None:
        return None  # cut short, or interleaved with another record
    electrodes = m["electrodes"].split(",")
    z = re.findall(_NUMBER, m["z"])
    if len(electrodes) != N_ELECTRODES or len(z) != 3:
        return None
    try:
        values = [float(v) for v in (m["pdc"], *electrodes, *z)]
    except ValueError:
        return None
    return values if all(map(math.isfinite, values)) else None  # nan: a lost pose


def parse_text(text: str) -> FingerLog:
    """Parse the contents of one ``biochip_listener_*.log``."""
    headers = list(_HEADER.finditer(text))
    ends = [h.start() for h in headers[1:]] + [len(text)]
    seen: set[tuple[str, tuple[float, ...]]] = set()
    rows: list[tuple[float, list[float]]] = []
    n_records = n_partial = n_repeats = 0
    for header, end in zip(headers, ends, strict=True):
        if (header["logger"], header["level"]) != ("rosout", "INFO"):
            continue
        n_records += 1
        stamp = header["stamp"]
        values = _sample_values(text[header.end() : end])
        if values is None:
            n_partial += 1
            continue
        key = (stamp, tuple(values))
        if key in seen:
            n_repeats += 1
            continue
        seen.add(key)
        rows.append((_parse_stamp(stamp), values))

    rows.sort(key=lambda r: r[0])  # stable: equal stamps keep file order
    t = np.array([r[0] for r in rows], dtype=np.float64)
    v = np.array([r[1] for r in rows], dtype=np.float64).reshape(-1, 1 + N_ELECTRODES + 3)
    return FingerLog(
        t_s=t - t[0] if len(t) else t,
        pdc=v[:, 0],
        electrodes=v[:, 1 : 1 + N_ELECTRODES],
        z_dir=v[:, 1 + N_ELECTRODES :],
        n_records=n_records,
        n_partial=n_partial,
        n_repeats=n_repeats,
    )


def load_log(path: Path) -> FingerLog:
    return parse_text(path.read_text(encoding="utf-8", errors="replace"))
