r"""The grip (beyond the paper): how hard it squeezes, and where its squeeze points.

:class:`FrictionGrip` chooses the squeeze from the load (below); :class:`FollowingSqueeze`
keeps the effort law's squeeze aimed at the centre of the present fingertips, so that an
object that turns in the pinch is not turned further; :func:`opposition_deg` says whether a
pinch's thumb opposes its fingers.

The paper's effort law (Eq. 2) restores the forces of whatever grasp it was calibrated on; how
hard that grasp squeezes is left to whoever made it. A pinch holds a load only by friction:
with contact normal forces ``N_j`` and friction coefficient ``mu``, the tangential force the
contacts can carry is at most ``mu sum_j N_j``. letgo chooses the squeeze so that this
capacity exceeds the load by a margin:

.. math::
    s = \max\Big(s_{\min},\ \frac{m\, |F_{load}|}{n\, \mu}\Big),

per contact (N), with ``n = 3`` contacts, ``mu`` the design friction coefficient (the lowest
the hand is expected to meet, not the object's, which the hand cannot know) and ``m`` the
margin. The load is the object's weight, known to whoever picked it up (the simulated robot
uses its mass, as for its grasp efforts' weight share; ``letgo.sim.handover.grasp_force_N``).

The defaults were chosen by measurement on exploration draw 70 (280 trials, five shapes,
0.05-0.5 kg; ``docs/design.md``, "The squeeze from the weight"): margin 1.5 at ``mu = 0.5``
with at least 2 N held 227 trials at calibration against 166 at the protocol's former
1.7-2.3 N, and on the 156 trials both held it dropped 18 against 26 and handed over 22 of 89
against 15. A margin of 1.0 held fewer (179); a least squeeze of 1.5 N dropped more light
objects, 2.5 N handed fewer over.

The least squeeze was raised to 3 N in stop 33, measured again on exploration draws 122 and
123 with today's controller (``docs/design.md``, "The squeeze from the weight"): on draw 122,
offline, 235 of 280 backward pulls released against 229 at 2 N, 2 false releases against 3,
9 drops against 11; 4 N released 232, and a margin of 2.5 with 3 N only 188, with 6 false
releases: a heavy object squeezed that hard reads its pulls worse.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

STANDARD_GRAVITY_M_PER_S2 = 9.80665
"""``g`` (m/s^2): a mass's weight in newtons."""


@dataclass(frozen=True)
class FrictionGrip:
    """The squeeze per contact that carries a load by friction with a margin.

    Attributes:
        friction_coefficient: design ``mu``: the lowest friction the hand should hold with
            (0.5: the protocol's objects have 0.5-1.5; rubber on dry plastic or metal is
            0.5-1).
        margin: ``m``: capacity over load (module docstring: chosen by measurement).
        min_squeeze_N: the least squeeze per contact, however light the load: a grasp the
            BioTACs read clearly (Eq. 5 needs contact) and that survives small knocks
            (module docstring).
        n_contacts: ``n``.
    """

    friction_coefficient: float = 0.5
    margin: float = 1.5
    min_squeeze_N: float = 3.0
    n_contacts: int = 3

    def __post_init__(self) -> None:
        if not (self.friction_coefficient > 0 and math.isfinite(self.friction_coefficient)):
            raise ValueError("friction_coefficient must be positive and finite")
        if not (self.margin >= 1.0 and math.isfinite(self.margin)):
            raise ValueError("margin must be at least 1 (a grip below its load slips)")
        if not (self.min_squeeze_N >= 0 and math.isfinite(self.min_squeeze_N)):
            raise ValueError("min_squeeze_N must be non-negative and finite")
        if self.n_contacts < 2:
            raise ValueError("a pinch has at least two contacts")

    def squeeze_N(self, load_N: float) -> float:
        """``s`` (module docstring): the squeeze per contact (N) for a load of ``load_N``."""
        if not math.isfinite(load_N) or load_N < 0:
            raise ValueError(f"load must be finite and non-negative, got {load_N}")
        need = self.margin * load_N / (self.n_contacts * self.friction_coefficient)
        return max(self.min_squeeze_N, need)

    def capacity_N(self, squeeze_N: float) -> float:
        """The load (N) a squeeze per contact carries at the design friction, no margin."""
        return self.n_contacts * self.friction_coefficient * squeeze_N


def opposition_deg(contact_normals_B: ArrayLike) -> float:
    r"""How far a pinch's thumb is from opposing its fingers (deg).

    ``(3, 3)`` contact normals (any length, base frame; rows TH, FF, MF) give
    ``angle(-n_TH, n_FF + n_MF)``: 0 for a thumb pressing straight against the fingers, 90 for
    one pressing across them. A pinch carries a pull through its contacts' normal forces and
    reads it from their change; the further from opposed, the more the grasp holds by
    friction alone and rolls under a pull
    (``letgo.core.controller.ControllerConfig.max_contact_opposition_deg``). NaN when a
    normal is zero or not finite.
    """
    n = np.asarray(contact_normals_B, dtype=np.float64)
    if n.shape != (3, 3):
        raise ValueError(f"contact normals must be (3, 3), got {n.shape}")
    thumb, fingers = -n[0], n[1] + n[2]
    den = float(np.linalg.norm(thumb) * np.linalg.norm(fingers))
    if not (den > 0.0 and math.isfinite(den)):
        return math.nan
    return math.degrees(math.acos(max(-1.0, min(1.0, float(thumb @ fingers) / den))))


def squeeze_directions(tips_B_m: ArrayLike) -> NDArray[np.float64]:
    r"""``(3, 3)`` the pinch's squeeze directions at fingertip positions ``p_j`` (base frame):

    .. math::
        D_j = \frac{c - p_j}{\tfrac{1}{3}\sum_k |c - p_k|}, \qquad c = \tfrac{1}{3}\sum_k p_k,

    each fingertip pushed towards the centre of the three. ``sum_j D_j = 0`` and every
    ``D_j`` points at ``c``, so forces ``s D_j`` put no net force and no net torque on the
    object: they only squeeze it. Their mean length is 1.
    """
    to_centre, mean_dist = _to_centre(np.asarray(tips_B_m, dtype=np.float64))
    if not (mean_dist > 0.0 and math.isfinite(mean_dist)):
        raise ValueError("fingertip positions must be finite and not all equal")
    return np.array(to_centre) / mean_dist


def _to_centre(tips_B_m: NDArray[np.float64]) -> tuple[list[tuple[float, float, float]], float]:
    """``c - p_j`` for the three fingertips, and their mean length (m): the numerator and
    denominator of :func:`squeeze_directions`. On Python floats: for three points numpy's
    per-call cost is most of the work, and :meth:`FollowingSqueeze.reference` runs every
    control step."""
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = tips_B_m.tolist()
    mx, my, mz = (ax + bx + cx) / 3.0, (ay + by + cy) / 3.0, (az + bz + cz) / 3.0
    d = [(mx - ax, my - ay, mz - az), (mx - bx, my - by, mz - bz), (mx - cx, my - cy, mz - cz)]
    return d, sum(math.sqrt(x * x + y * y + z * z) for x, y, z in d) / 3.0


@dataclass(frozen=True)
class FollowingSqueeze:
    r"""The effort law's reference force with its squeeze attached to the fingertips.

    Eq. 2 holds the calibrated reference ``\bar F_j`` (Eq. 1) fixed in the base frame. When the
    object turns or shifts in the pinch, fixed forces at moved contacts put a torque on it
    that turns it further: in the simulator, 10 of 30 heavy grasps (0.2-0.5 kg, five shapes)
    held open loop with fixed forces fell within 5.5 s, against 3 of 30 (the sphere at low
    friction) when the squeeze followed the fingertips (``docs/design.md``, "A squeeze that
    follows the fingertips"). So the reference's squeeze part ``s D_j`` is re-aimed at the
    centre of the current fingertips every step, and the rest of ``\bar F_j`` (the weight's
    support, fixed in the base frame like the weight) is kept:

    .. math::
        F^{ref}_j(q) = \bar F_j + s \big(D_j(q) - D_j(q_0)\big), \qquad
        s = \max\Big(0,\ \frac{\sum_j \bar F_j \cdot D_j(q_0)}{\sum_j |D_j(q_0)|^2}\Big),

    with ``D`` of :func:`squeeze_directions`, ``q_0`` the calibrated configuration and ``s``
    the least-squares squeeze in ``\bar F``. At ``q_0`` the reference is ``\bar F`` (taking
    over from the grasp is seamless); the change sums to zero, so the net force the fingers
    put on the object is the calibrated one whatever the configuration.

    Attributes:
        reference_force_B_N: ``(3, 3)`` ``\bar F_j`` (N, base frame).
        squeeze_N: ``s`` (N).
    """

    reference_force_B_N: NDArray[np.float64]
    squeeze_N: float
    _rest: NDArray[np.float64]  # \bar F - s D(q_0): the reference less its present squeeze

    @classmethod
    def from_reference(
        cls, reference_force_B_N: ArrayLike, tips_B_m: ArrayLike
    ) -> FollowingSqueeze:
        F = np.array(reference_force_B_N, dtype=np.float64)
        p = np.array(tips_B_m, dtype=np.float64)
        if F.shape != (3, 3) or p.shape != (3, 3):
            raise ValueError("reference forces and fingertip positions must be (3, 3)")
        if not (np.isfinite(F).all() and np.isfinite(p).all()):
            raise ValueError("reference forces and fingertip positions must be finite")
        D = squeeze_directions(p)
        s = max(0.0, float(np.einsum("ij,ij->", F, D) / np.einsum("ij,ij->", D, D)))
        return cls(F, s, F - s * D)

    def reference(self, tips_B_m: NDArray[np.float64]) -> NDArray[np.float64]:
        """``(3, 3)`` ``F^ref_j(q)`` (N, base frame) at fingertip positions ``tips_B_m``.

        Degenerate positions (all equal, not finite) give the calibrated reference: the
        squeeze has no direction to follow."""
        d, mean = _to_centre(tips_B_m)
        if not (mean > 0.0 and math.isfinite(mean)):
            return self.reference_force_B_N.copy()
        k = self.squeeze_N / mean
        return self._rest + np.array([[k * x, k * y, k * z] for x, y, z in d])
