"""Forward kinematics and positional Jacobians of the fingertip (BioTAC) frames.

Frames (see ``docs/frames.md``):

* ``B`` (base): the forearm body frame of the Shadow hand model. The paper's base frame.
* ``E_j`` (fingertip, "tip"): the BioTAC frame of finger ``j`` — ``x`` along the finger towards
  the tip, ``y`` lateral, ``z`` normal to the pad, the pad facing ``-z`` (the frame of the
  electrode table in ``docs/biotac.md``). Its origin is the centre of the sensor core's
  hemispherical end. In the distal phalanx body frame (finger along ``+z``, flexing towards
  ``-y``) it sits at :data:`DISTAL_P_TIP_M` with rotation :data:`DISTAL_R_TIP`.

The chain is the public MuJoCo model of the Shadow Hand E3M5 (``docs/shadow_hand.md``): every
hinge sits at its body's origin. The wrist joints are part of the chain (they move the
fingertips) but not of the per-finger Jacobians used by the effort controller (Eq. 1-2), which
act on the finger's own joints only.

Anything that can give poses and Jacobians — this numpy model, a simulator, a real robot's
URDF — implements :class:`HandKinematics`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from letgo.core.frames import FINGERS, JOINT_NAMES, N_JOINTS

DISTAL_P_TIP_M = np.array([0.0, 0.0, 0.020])
"""Origin of the BioTAC frame in the distal phalanx body frame (m)."""

DISTAL_R_TIP = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])
"""Rotation distal<-tip: columns are the tip axes in distal coordinates
(x_tip = z_distal, y_tip = x_distal, z_tip = y_distal, so the pad -z_tip faces -y_distal)."""


@dataclass(frozen=True, slots=True)
class FingertipKinematics:
    """Poses and Jacobians of the three fingertip frames at one joint configuration.

    Attributes:
        base_R_tip: ``(3, 3, 3)`` rotation of each fingertip frame in the base frame.
        base_p_tip_m: ``(3, 3)`` fingertip frame origins in the base frame (m).
        jacobians: per finger, the ``(3, n_j)`` positional Jacobian d p_tip / d q_j in the base
            frame (m/rad), columns in the order of :attr:`HandKinematics.finger_joints`.
    """

    base_R_tip: NDArray[np.float64]
    base_p_tip_m: NDArray[np.float64]
    jacobians: tuple[NDArray[np.float64], ...]


@runtime_checkable
class HandKinematics(Protocol):
    """What the core needs to know about a hand's geometry."""

    finger_joints: tuple[tuple[int, ...], ...]
    """Per finger (TH, FF, MF), the indices into the joint vector of its controlled joints."""

    joint_ranges_rad: NDArray[np.float64]
    """``(15, 2)`` each joint's lower and upper limit (``letgo.core.frames.JOINT_NAMES``
    order)."""

    def fingertips(self, joint_positions_rad: NDArray[np.float64]) -> FingertipKinematics:
        """Fingertip poses and Jacobians for a ``(15,)`` joint vector (order of
        :data:`letgo.core.frames.JOINT_NAMES`)."""
        ...


def _quat_to_matrix(w: float, x: float, y: float, z: float) -> NDArray[np.float64]:
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def _axis_rotation(axis: NDArray[np.float64], angle: float) -> NDArray[np.float64]:
    """Rodrigues' rotation about a unit axis."""
    c, s = math.cos(angle), math.sin(angle)
    x, y, z = axis
    C = 1.0 - c
    return np.array(
        [
            [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
        ]
    )


@dataclass(frozen=True, slots=True)
class Link:
    """A body of the chain: fixed placement in its parent, then a hinge at its origin."""

    body: str
    parent: str
    pos_m: tuple[float, float, float]
    quat_wxyz: tuple[float, float, float, float]
    joint: str
    axis: tuple[float, float, float]
    range_rad: tuple[float, float]


SHADOW_LINKS: tuple[Link, ...] = (
    Link("wrist", "forearm", (0.01, 0, 0.21301), (1, 0, 0, 1), "WRJ2", (0, 1, 0), (-0.5236, 0.1745)),  # noqa: E501
    Link("palm", "wrist", (0, 0, 0.034), (1, 0, 0, 0), "WRJ1", (1, 0, 0), (-0.6981, 0.4887)),
    Link("ffknuckle", "palm", (0.033, 0, 0.095), (1, 0, 0, 0), "FFJ4", (0, -1, 0), (-0.3491, 0.3491)),  # noqa: E501
    Link("ffproximal", "ffknuckle", (0, 0, 0), (1, 0, 0, 0), "FFJ3", (1, 0, 0), (-0.2618, 1.5708)),
    Link("ffmiddle", "ffproximal", (0, 0, 0.045), (1, 0, 0, 0), "FFJ2", (1, 0, 0), (0, 1.5708)),
    Link("ffdistal", "ffmiddle", (0, 0, 0.025), (1, 0, 0, 0), "FFJ1", (1, 0, 0), (0, 1.5708)),
    Link("mfknuckle", "palm", (0.011, 0, 0.099), (1, 0, 0, 0), "MFJ4", (0, -1, 0), (-0.3491, 0.3491)),  # noqa: E501
    Link("mfproximal", "mfknuckle", (0, 0, 0), (1, 0, 0, 0), "MFJ3", (1, 0, 0), (-0.2618, 1.5708)),
    Link("mfmiddle", "mfproximal", (0, 0, 0.045), (1, 0, 0, 0), "MFJ2", (1, 0, 0), (0, 1.5708)),
    Link("mfdistal", "mfmiddle", (0, 0, 0.025), (1, 0, 0, 0), "MFJ1", (1, 0, 0), (0, 1.5708)),
    Link("thbase", "palm", (0.034, -0.00858, 0.029), (0.92388, 0, 0.382683, 0), "THJ5", (0, 0, -1),
         (-1.0472, 1.0472)),
    Link("thproximal", "thbase", (0, 0, 0), (1, 0, 0, 0), "THJ4", (1, 0, 0), (0, 1.2217)),
    Link("thhub", "thproximal", (0, 0, 0.038), (1, 0, 0, 0), "THJ3", (1, 0, 0), (-0.2094, 0.2094)),
    Link("thmiddle", "thhub", (0, 0, 0), (1, 0, 0, 0), "THJ2", (0, -1, 0), (-0.6981, 0.6981)),
    Link("thdistal", "thmiddle", (0, 0, 0.032), (1, 0, 0, -1), "THJ1", (1, 0, 0), (-0.2618, 1.5708)),  # noqa: E501
)  # fmt: skip
"""The Shadow Hand E3M5 chain of ``docs/shadow_hand.md`` (forearm is the base)."""

FINGER_DISTAL_BODY: dict[str, str] = {"TH": "thdistal", "FF": "ffdistal", "MF": "mfdistal"}

PINCH_POSE_RAD: dict[str, float] = {
    "WRJ2": -0.0198, "WRJ1": -0.5255,
    "FFJ4": -0.3464, "FFJ3": 1.253, "FFJ2": 0.7836, "FFJ1": -0.0011,
    "MFJ4": 0.0110, "MFJ3": 1.475, "MFJ2": 0.6181, "MFJ1": 0.0155,
    "THJ5": 0.0771, "THJ4": 1.21, "THJ3": 0.2023, "THJ2": 0.6614, "THJ1": 0.0102,
}  # fmt: skip
"""A three-finger pinch of the model (a starting point, not a tuned grasp)."""


def joint_vector(angles_rad: dict[str, float]) -> NDArray[np.float64]:
    """A ``(15,)`` joint vector from a name -> angle mapping (missing joints are 0)."""
    unknown = set(angles_rad) - set(JOINT_NAMES)
    if unknown:
        raise KeyError(f"unknown joints: {sorted(unknown)}")
    return np.array([angles_rad.get(n, 0.0) for n in JOINT_NAMES], dtype=np.float64)


def _skew(v: NDArray[np.float64]) -> NDArray[np.float64]:
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


_Vec = tuple[float, float, float]
_Cols = tuple[_Vec, _Vec, _Vec]  # a rotation matrix by its columns


def _combine(cols: _Cols, v: _Vec) -> _Vec:
    """``R v`` for ``R`` given by its columns."""
    (a, b, c), (d, e, f), (g, h, i) = cols
    x, y, z = v
    return (a * x + d * y + g * z, b * x + e * y + h * z, c * x + f * y + i * z)


def _rotate_columns(cols: _Cols, axis: int, angle: float) -> _Cols:
    """``R Rot(e_axis, angle)``: a hinge about a coordinate axis mixes two columns only."""
    c, s = math.cos(angle), math.sin(angle)
    i, j = _OTHER_AXES[axis]
    (u0, u1, u2), (w0, w1, w2) = cols[i], cols[j]
    new_i = (c * u0 + s * w0, c * u1 + s * w1, c * u2 + s * w2)
    new_j = (c * w0 - s * u0, c * w1 - s * u1, c * w2 - s * u2)
    if axis == 0:
        return (cols[0], new_i, new_j)
    if axis == 1:  # Rot_y mixes z into x with the opposite sign: (z, x) is the cyclic pair
        return (new_j, cols[1], new_i)
    return (new_i, new_j, cols[2])


_OTHER_AXES = {0: (1, 2), 1: (2, 0), 2: (0, 1)}


@dataclass(frozen=True, slots=True)
class _CompiledLink:
    pos: _Vec | None  # None when the body sits at its parent's origin
    R_fix_cols: _Cols | None  # None when the fixed rotation is the identity
    axis: int  # the hinge is about +-e_axis
    sign: float
    joint: int


def _compile(link: Link, joint: int) -> _CompiledLink:
    axis = np.asarray(link.axis, dtype=np.float64)
    k = int(np.argmax(np.abs(axis)))
    if not np.allclose(np.abs(axis) / np.linalg.norm(axis), np.eye(3)[k]):
        raise ValueError(f"{link.joint}: only hinges about a coordinate axis are supported")
    R = _quat_to_matrix(*link.quat_wxyz)
    return _CompiledLink(
        pos=None if not any(link.pos_m) else tuple(float(x) for x in link.pos_m),  # type: ignore[arg-type]
        R_fix_cols=None if np.allclose(R, np.eye(3)) else tuple(tuple(col) for col in R.T.tolist()),  # type: ignore[arg-type]
        axis=k,
        sign=float(np.sign(axis[k])),
        joint=joint,
    )


class ShadowHandKinematics:
    """Forward kinematics of the Shadow hand's TH, FF and MF fingertip frames.

    For a chain of hinges with unit axes ``a_i`` (base frame) through points ``o_i``, the
    positional Jacobian column of joint ``i`` is ``a_i x (p_tip - o_i)``.

    The chain is walked in plain Python floats, rotations kept as columns, and only the results
    become numpy arrays: at 3x3 size numpy's per-call overhead costs more than the arithmetic,
    and a hinge about a coordinate axis changes two columns only. A 1 kHz loop needs that
    (see ``letgo bench``).
    """

    def __init__(self, links: tuple[Link, ...] = SHADOW_LINKS) -> None:
        by_body = {link.body: link for link in links}
        index = {name: i for i, name in enumerate(JOINT_NAMES)}
        chains: list[list[Link]] = []
        for finger in FINGERS:
            body, chain = FINGER_DISTAL_BODY[finger], []
            while body in by_body:
                chain.append(by_body[body])
                body = by_body[body].parent
            chains.append(chain[::-1])
        if any(c[:2] != chains[0][:2] for c in chains):
            raise ValueError("all fingers must share the two wrist links")
        self._wrist = [_compile(link, index[link.joint]) for link in chains[0][:2]]
        self._fingers = [[_compile(link, index[link.joint]) for link in c[2:]] for c in chains]
        self.finger_joints: tuple[tuple[int, ...], ...] = tuple(
            tuple(link.joint for link in chain) for chain in self._fingers
        )
        self._tip_p: _Vec = tuple(DISTAL_P_TIP_M.tolist())  # type: ignore[assignment]
        self._tip_R_cols: _Cols = tuple(tuple(c) for c in DISTAL_R_TIP.T.tolist())  # type: ignore[assignment]
        self.joint_ranges_rad = np.array(
            [next(link.range_rad for link in links if link.joint == n) for n in JOINT_NAMES]
        )

    @staticmethod
    def _walk(
        cols: _Cols, p: _Vec, link: _CompiledLink, q: list[float]
    ) -> tuple[_Cols, _Vec, _Vec]:
        """Through one link: returns the rotation after its hinge, its origin and its axis."""
        if link.pos is not None:
            d = _combine(cols, link.pos)
            p = (p[0] + d[0], p[1] + d[1], p[2] + d[2])
        if link.R_fix_cols is not None:
            f0, f1, f2 = link.R_fix_cols
            cols = (_combine(cols, f0), _combine(cols, f1), _combine(cols, f2))
        a = cols[link.axis]
        axis_world = (link.sign * a[0], link.sign * a[1], link.sign * a[2])
        return _rotate_columns(cols, link.axis, link.sign * q[link.joint]), p, axis_world

    def fingertips(self, joint_positions_rad: NDArray[np.float64]) -> FingertipKinematics:
        if joint_positions_rad.shape != (N_JOINTS,):
            raise ValueError(
                f"joint vector must have shape ({N_JOINTS},), got {joint_positions_rad.shape}"
            )
        q = joint_positions_rad.tolist()
        cols: _Cols = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
        p: _Vec = (0.0, 0.0, 0.0)
        for link in self._wrist:  # shared by all fingers
            cols, p, _ = self._walk(cols, p, link, q)
        R_tips, p_tips, jacs = [], [], []
        for chain in self._fingers:
            cf, pf = cols, p
            joints = []
            for link in chain:
                cf, pf, axis = self._walk(cf, pf, link, q)
                joints.append((axis, pf))
            d = _combine(cf, self._tip_p)
            tx, ty, tz = pf[0] + d[0], pf[1] + d[1], pf[2] + d[2]
            jac_cols = []
            for (ax, ay, az), (ox, oy, oz) in joints:
                rx, ry, rz = tx - ox, ty - oy, tz - oz
                jac_cols.append((ay * rz - az * ry, az * rx - ax * rz, ax * ry - ay * rx))
            R_tips.append([_combine(cf, c) for c in self._tip_R_cols])  # columns of base_R_tip
            p_tips.append((tx, ty, tz))
            jacs.append(np.array(jac_cols).T)
        return FingertipKinematics(
            np.array(R_tips).transpose(0, 2, 1), np.array(p_tips), tuple(jacs)
        )
