r"""A grip inside the friction cone: the squeeze chosen from the load (beyond the paper).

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
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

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
    min_squeeze_N: float = 2.0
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
