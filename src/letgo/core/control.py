r"""Grasping effort controller (paper Sect. 2.1, Eq. 1-2; Algorithm 1, line 23).

Per finger ``j`` with positional Jacobian ``J_j`` (base frame, finger joints only), reference
contact force ``^B \bar f_j`` (the stable grasp, from calibration) and measured force
``^B f_j``:

.. math::
    \Gamma_j = \operatorname{clip}\Big( J_j^T \big( {}^B \bar f_j
               + K_j ( {}^B \bar f_j - {}^B f_j ) \big),\ \pm \Gamma_{\max} \Big).

The paper's Eq. 2 is the feedback term ``K_j J_j^T (\bar f - f)`` alone. Choice (see
``docs/design.md`` and the simulation notes): on its own it holds nothing — with ``f = \bar f``
it commands zero effort, so the squeeze that holds the object must come from somewhere. The
feed-forward ``J^T \bar f`` is that squeeze (a static finger exerts ``f`` on the object when its
joints apply ``J^T f``); the feedback then restores the reference forces after a perturbation
as in the paper. Feedback gains above about 1 were found to eject objects in simulation, and
with 0.5 the fingers yielded so readily that bumps knocked objects out: the controller's
default is 0.1 (``letgo.core.controller.ControllerConfig.force_gain``). ``K_j`` here is a scalar
gain on the force error; a matrix acting in joint space as in Eq. 2 can be given instead
(``joint_gain``).

Efforts are in newton-metres, one per entry of the 15-joint vector (wrist entries zero: the
arm and wrist are held by their own position controllers, as in the paper). Every entry is
clipped to its limit: the limits are never exceeded, whatever the forces.

Gravity compensation of the fingers, joint damping and couplings (FFJ1/FFJ2 share one tendon
on the real hand) are properties of a particular hand and belong to its adapter.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from letgo.core.frames import JOINT_NAMES, N_JOINTS

SHADOW_EFFORT_LIMITS_NM: dict[str, float] = {
    **{j: 1.0 for j in ("FFJ4", "FFJ3", "FFJ2", "FFJ1", "MFJ4", "MFJ3", "MFJ2", "MFJ1")},
    "THJ5": 2.0,
    "THJ4": 2.0,
    "THJ3": 1.0,
    "THJ2": 1.0,
    "THJ1": 1.0,
    "WRJ2": 0.0,
    "WRJ1": 0.0,
}
"""Conservative per-joint effort limits (N m): about 1 N m per finger joint and 2 N m on the
two strongest thumb joints (``docs/shadow_hand.md``); the wrist is not driven by the core."""


def grasp_wrench(
    jacobians: Sequence[NDArray[np.float64]],
    finger_joints: Sequence[Sequence[int]],
    hold_efforts_Nm: NDArray[np.float64],
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    r"""Eq. 1: the fingertip forces that efforts ``\Gamma`` hold, ``F_j = (J_j^T)^+ \Gamma_j``.

    Returns ``(forces (n_fingers, 3), residual (15,))``: per finger the least-squares force
    (N, in the Jacobians' frame), and the part of ``\Gamma`` no fingertip force explains
    (posture, a thumb's fifth joint; zero outside the fingers' joints), so that
    ``J_j^T F_j`` plus the residual gives back ``\Gamma`` on every finger joint.
    """
    tau = np.asarray(hold_efforts_Nm, dtype=np.float64)
    forces = np.zeros((len(jacobians), 3))
    residual = np.zeros(N_JOINTS)
    for f, (J, joints) in enumerate(zip(jacobians, finger_joints, strict=True)):
        j = list(joints)
        forces[f] = np.linalg.lstsq(J.T, tau[j], rcond=None)[0]
        residual[j] = tau[j] - forces[f] @ J
    return forces, residual


def effort_limits_vector(limits_Nm: dict[str, float] | None = None) -> NDArray[np.float64]:
    limits = SHADOW_EFFORT_LIMITS_NM if limits_Nm is None else limits_Nm
    missing = set(JOINT_NAMES) - set(limits)
    if missing:
        raise KeyError(f"effort limits missing for joints {sorted(missing)}")
    v = np.array([limits[n] for n in JOINT_NAMES], dtype=np.float64)
    if np.any(v < 0) or not np.all(np.isfinite(v)):
        raise ValueError("effort limits must be finite and non-negative")
    return v


class EffortController:
    """Eq. 2 with feed-forward, per finger, with hard per-joint limits.

    Args:
        finger_joints: per finger, indices of its joints in the joint vector.
        force_gain: ``K`` on the force error (dimensionless), a scalar or one per finger.
        limits_Nm: ``(15,)`` absolute effort limits.
        joint_gain: optional per-finger ``(n_j, n_j)`` matrices replacing ``force_gain`` by
            Eq. 2's joint-space ``K_j``: ``Gamma = J^T f_ref + K_j J^T (f_ref - f)``.
    """

    def __init__(
        self,
        finger_joints: Sequence[Sequence[int]],
        force_gain: float | Sequence[float] = 0.5,
        limits_Nm: NDArray[np.float64] | None = None,
        joint_gain: Sequence[NDArray[np.float64]] | None = None,
    ) -> None:
        # Slices where a finger's joints are contiguous (the Shadow hand's are): cheaper.
        self.finger_joints = [
            slice(j[0], j[-1] + 1) if list(j) == list(range(j[0], j[-1] + 1)) else np.asarray(j)
            for j in finger_joints
        ]
        self._finger_index = [
            list(range(N_JOINTS))[j] if isinstance(j, slice) else j.tolist()
            for j in self.finger_joints
        ]
        gains = np.broadcast_to(
            np.asarray(force_gain, dtype=np.float64), (len(self.finger_joints),)
        )
        self.force_gain = gains.copy()
        self.limits_Nm = effort_limits_vector() if limits_Nm is None else np.asarray(limits_Nm)
        if self.limits_Nm.shape != (N_JOINTS,):
            raise ValueError(f"limits must have shape ({N_JOINTS},)")
        if joint_gain is not None:
            for K, j in zip(joint_gain, finger_joints, strict=True):
                if np.shape(K) != (len(j), len(j)):
                    raise ValueError("each joint gain must be (n_j, n_j)")
        self.joint_gain = joint_gain

    def efforts(
        self,
        jacobians: Sequence[NDArray[np.float64]],
        reference_force_B_N: NDArray[np.float64],
        force_B_N: NDArray[np.float64] | None,
        measured_reference_B_N: NDArray[np.float64] | None = None,
        measured_scale: NDArray[np.float64] | None = None,
        joint_feedforward_Nm: NDArray[np.float64] | None = None,
    ) -> NDArray[np.float64]:
        """Joint efforts ``(15,)`` in N m.

        ``Gamma_j = J_j^T (f_ref_j + K_j s_j (m_ref_j - f_j))``: the feed-forward holds the
        grasp wrench ``f_ref`` (N); the feedback acts on the measured forces ``f`` against
        their own resting value ``m_ref`` (default ``f_ref``), scaled by ``s`` (default 1) into
        newtons. With the defaults this is Eq. 2 plus feed-forward. ``force_B_N=None`` gives
        the feed-forward hold only (in a fault, while no frame can be trusted; a finger without
        feedback takes ``f_j = m_ref_j``).
        ``joint_feedforward_Nm`` (15,) is added in joint space before the limits.
        """
        if self.joint_gain is None:
            return self._efforts_scalar_gain(
                jacobians,
                reference_force_B_N,
                force_B_N,
                measured_reference_B_N,
                measured_scale,
                joint_feedforward_Nm,
            )
        tau = np.zeros(N_JOINTS)
        error = None
        if force_B_N is not None:
            m_ref = (
                reference_force_B_N if measured_reference_B_N is None else measured_reference_B_N
            )
            error = m_ref - force_B_N
            if measured_scale is not None:
                error = error * measured_scale[:, None]
        for f, (J, idx) in enumerate(zip(jacobians, self.finger_joints, strict=True)):
            tau[idx] = reference_force_B_N[f] @ J  # J^T f_ref
            if error is not None:
                tau[idx] += self.joint_gain[f] @ (error[f] @ J)
        if joint_feedforward_Nm is not None:
            tau += joint_feedforward_Nm
        # Never beyond the limits (np.minimum/np.maximum: cheaper than np.clip per call).
        return np.maximum(np.minimum(tau, self.limits_Nm), -self.limits_Nm)

    def _efforts_scalar_gain(
        self,
        jacobians: Sequence[NDArray[np.float64]],
        reference_force_B_N: NDArray[np.float64],
        force_B_N: NDArray[np.float64] | None,
        measured_reference_B_N: NDArray[np.float64] | None,
        measured_scale: NDArray[np.float64] | None,
        joint_feedforward_Nm: NDArray[np.float64] | None,
    ) -> NDArray[np.float64]:
        """:meth:`efforts` without ``joint_gain``, on Python floats: the same operations, but
        for three 3-vectors and 3x4 Jacobians numpy's per-call cost is several times the
        arithmetic (the 1 kHz loop)."""
        ref = np.asarray(reference_force_B_N).tolist()
        wrench = ref
        if force_B_N is not None:
            m_ref = (
                ref
                if measured_reference_B_N is None
                else np.asarray(measured_reference_B_N).tolist()
            )
            # A scale of exactly 1.0 leaves the error bit-identical: no separate branch needed.
            scale = (
                [1.0] * len(ref) if measured_scale is None else np.asarray(measured_scale).tolist()
            )
            wrench = []
            for (r0, r1, r2), (m0, m1, m2), (x0, x1, x2), k, s in zip(
                ref, m_ref, np.asarray(force_B_N).tolist(), self.force_gain.tolist(), scale,
                strict=True,
            ):  # fmt: skip
                # f_ref + K s (m_ref - f)
                wrench.append(
                    (r0 + k * ((m0 - x0) * s), r1 + k * ((m1 - x1) * s), r2 + k * ((m2 - x2) * s))
                )
        tau = [0.0] * N_JOINTS
        for (w0, w1, w2), J, idx in zip(wrench, jacobians, self._finger_index, strict=True):
            a, b, c = np.asarray(J).tolist()
            for i, a_i, b_i, c_i in zip(idx, a, b, c, strict=True):
                tau[i] = w0 * a_i + w1 * b_i + w2 * c_i  # (J^T w)_i
        if joint_feedforward_Nm is not None:
            ff = np.asarray(joint_feedforward_Nm).tolist()
            tau = [t + f_i for t, f_i in zip(tau, ff, strict=True)]
        # Never beyond the limits (a NaN, impossible here, passes through as with numpy).
        return np.array(
            [
                hi if t > hi else (-hi if t < -hi else t)
                for t, hi in zip(tau, self.limits_Nm.tolist(), strict=True)
            ]
        )
