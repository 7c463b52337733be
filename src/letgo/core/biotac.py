r"""Contact force of a BioTAC fingertip from its raw channels (paper Sect. 2.2, Eq. 3-5).

All functions are vectorised over leading axes and take **raw counts** and the sensor's
**no-contact resting levels** (see :class:`letgo.core.calibration.SensorRest`): resting offsets
differ per sensor and drift, so they are always measured, never assumed.

Model:

* Electrode ``i`` has a contact patch of radius ``r_i``, half the distance to its nearest
  neighbour (:data:`ELECTRODE_RADII_M`).
* Eq. 4, written with the *drop* below rest ``d_i = \bar e_i - e_i`` (counts), because the
  paper's ``e_m = -400`` is relative to rest:
  ``lambda_i = clip(d_i / e_m, 0, 1)`` with ``e_m = 400`` counts by default — 0 at or above
  rest (no contact), 1 at ``e_m`` counts below rest or lower.
* Eq. 3: contact area ``a = sum_i lambda_i pi r_i^2`` (m^2).
* ``|f| = P a`` with ``P = max(PDC - \bar{PDC}, 0) * 36.5`` Pa per count.
* Eq. 5: ``f = |f| * sum_i lambda_i n_i / |sum_i lambda_i n_i|`` in the fingertip frame.

Sign convention: the ``n_i`` point *out of* the sensor core (``docs/biotac.md``), so the
estimate points from the fingertip into the object: it is the force the fingertip **exerts on
the object**, in newtons, in the fingertip frame ``E``. (The object pushes back with ``-f``.)
This is the convention of the effort law (``Gamma = J^T f``) and of the load force sum.

No contact — no electrode below rest, PDC at or below rest, or normals that cancel — gives
exactly ``(0, 0, 0)``, never NaN.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

PASCAL_PER_PDC_COUNT = 36.5
"""Static pressure per PDC count (SynTouch manual)."""

DEFAULT_SATURATION_DROP_COUNTS = 400.0
"""``e_m`` of Eq. 4: an electrode this many counts below rest counts as full contact."""

_ELECTRODE_TABLE_MM = np.array(
    [
        # x, y, z, nx, ny, nz  (fingertip frame, mm; normals out of the core)
        [0.993, -4.855, -1.116, 0.196, -0.956, -0.220],
        [-2.700, -3.513, -3.670, 0.0, -0.692, -0.722],
        [-6.200, -3.513, -3.670, 0.0, -0.692, -0.722],
        [-8.000, -4.956, -1.116, 0.0, -0.976, -0.220],
        [-10.500, -3.513, -3.670, 0.0, -0.692, -0.722],
        [-13.400, -4.956, -1.116, 0.0, -0.976, -0.220],
        [4.763, 0.000, -2.330, 0.5, 0.0, -0.866],
        [3.031, -1.950, -3.330, 0.5, 0.0, -0.866],
        [3.031, 1.950, -3.330, 0.5, 0.0, -0.866],
        [1.299, 0.000, -4.330, 0.5, 0.0, -0.866],
        [0.993, 4.855, -1.116, 0.196, 0.956, -0.220],
        [-2.700, 3.513, -3.670, 0.0, 0.692, -0.722],
        [-6.200, 3.513, -3.670, 0.0, 0.692, -0.722],
        [-8.000, 4.956, -1.116, 0.0, 0.976, -0.220],
        [-10.500, 3.513, -3.670, 0.0, 0.692, -0.722],
        [-13.400, 4.956, -1.116, 0.0, 0.976, -0.220],
        [-2.800, 0.000, -5.080, 0.0, 0.0, -1.000],
        [-9.800, 0.000, -5.080, 0.0, 0.0, -1.000],
        [-13.600, 0.000, -5.080, 0.0, 0.0, -1.000],
    ]
)

ELECTRODE_POSITIONS_M: NDArray[np.float64] = _ELECTRODE_TABLE_MM[:, :3] * 1e-3
"""``(19, 3)`` electrode positions E1..E19 in the fingertip frame (m)."""

ELECTRODE_NORMALS: NDArray[np.float64] = _ELECTRODE_TABLE_MM[:, 3:] / np.linalg.norm(
    _ELECTRODE_TABLE_MM[:, 3:], axis=1, keepdims=True
)
"""``(19, 3)`` unit normals out of the core (the table's, renormalised)."""


def _nearest_neighbour_distances(points: NDArray[np.float64]) -> NDArray[np.float64]:
    d = np.linalg.norm(points[:, None, :] - points[None, :, :], axis=-1)
    np.fill_diagonal(d, np.inf)
    return d.min(axis=1)


ELECTRODE_RADII_M: NDArray[np.float64] = 0.5 * _nearest_neighbour_distances(ELECTRODE_POSITIONS_M)
"""``(19,)`` contact-patch radius per electrode: half the distance to its nearest neighbour."""

ELECTRODE_AREAS_M2: NDArray[np.float64] = np.pi * ELECTRODE_RADII_M**2
"""``(19,)`` ``pi r_i^2`` (m^2)."""


def contact_weights(
    electrodes: ArrayLike,
    rest_electrodes: ArrayLike,
    saturation_drop_counts: float = DEFAULT_SATURATION_DROP_COUNTS,
) -> NDArray[np.float64]:
    """Eq. 4: per-electrode contact weights ``lambda_i`` in [0, 1], shape ``(..., 19)``."""
    if saturation_drop_counts <= 0:
        raise ValueError("saturation_drop_counts must be positive")
    drop = np.asarray(rest_electrodes, dtype=np.float64) - np.asarray(electrodes, dtype=np.float64)
    return np.clip(drop / saturation_drop_counts, 0.0, 1.0)


def contact_area_m2(weights: ArrayLike) -> NDArray[np.float64]:
    """Eq. 3: ``a = sum_i lambda_i pi r_i^2`` (m^2), shape ``(...)``."""
    return np.asarray(weights, dtype=np.float64) @ ELECTRODE_AREAS_M2


def pressure_pa(pdc: ArrayLike, rest_pdc: ArrayLike) -> NDArray[np.float64]:
    """Static pressure rise over rest in pascal, never negative."""
    rise = np.asarray(pdc, dtype=np.float64) - np.asarray(rest_pdc, dtype=np.float64)
    return np.maximum(rise, 0.0) * PASCAL_PER_PDC_COUNT


def estimate_force(
    electrodes: ArrayLike,
    pdc: ArrayLike,
    rest_electrodes: ArrayLike,
    rest_pdc: ArrayLike,
    saturation_drop_counts: float = DEFAULT_SATURATION_DROP_COUNTS,
) -> NDArray[np.float64]:
    """Eq. 5: contact force exerted by the fingertip on the object, fingertip frame (N).

    Args:
        electrodes: ``(..., 19)`` raw electrode counts.
        pdc: ``(...)`` raw PDC counts.
        rest_electrodes: ``(..., 19)`` (or broadcastable) no-contact electrode levels.
        rest_pdc: ``(...)`` (or broadcastable) no-contact PDC level.
        saturation_drop_counts: ``e_m`` of Eq. 4, counts below rest.

    Returns:
        ``(..., 3)`` force in newtons; exactly zero where there is no contact.
    """
    if saturation_drop_counts <= 0:
        raise ValueError("saturation_drop_counts must be positive")
    return _estimate_force(
        np.asarray(electrodes, dtype=np.float64),
        np.asarray(pdc, dtype=np.float64),
        np.asarray(rest_electrodes, dtype=np.float64),
        np.asarray(rest_pdc, dtype=np.float64),
        1.0 / saturation_drop_counts,
    )


_AREA_DIRECTION_MATRIX = np.column_stack(
    [ELECTRODE_AREAS_M2 * PASCAL_PER_PDC_COUNT, ELECTRODE_NORMALS]
)
"""``(19, 4)``: ``lambda @ M`` gives ``36.5 a`` (Eq. 3, scaled to counts) and
``sum_i lambda_i n_i`` (Eq. 5) in one product."""


def _estimate_force(
    electrodes: NDArray[np.float64],
    pdc: NDArray[np.float64],
    rest_electrodes: NDArray[np.float64],
    rest_pdc: NDArray[np.float64],
    inv_drop: float,
) -> NDArray[np.float64]:
    """:func:`estimate_force` without argument handling, in few numpy calls (the 1 kHz loop).

    ``norm + 1e-12`` in the denominator: with no contact both the magnitude and the direction
    sum are exactly zero, so the result is exactly zero; with contact the norm of the direction
    sum is at least of order 0.1, so the offset changes nothing measurable.
    """
    # Eq. 4. (np.minimum/np.maximum: np.clip costs several times more per call.)
    lam = np.minimum(np.maximum((rest_electrodes - electrodes) * inv_drop, 0.0), 1.0)
    ad = lam @ _AREA_DIRECTION_MATRIX  # (..., 4): 36.5 a, then sum_i lambda_i n_i
    direction = ad[..., 1:]
    norm = np.sqrt((direction * direction).sum(axis=-1))
    magnitude = np.maximum(pdc - rest_pdc, 0.0) * ad[..., 0]  # |f| = P a
    return direction * (magnitude / (norm + 1e-12))[..., None]


def _estimate_frame_force(
    electrodes: NDArray[np.float64],
    pdc: NDArray[np.float64],
    rest_electrodes: NDArray[np.float64],
    rest_pdc: NDArray[np.float64],
    inv_drop: float,
) -> NDArray[np.float64]:
    """:func:`_estimate_force` for one frame, ``(n, 19)`` electrodes and ``(n,)`` PDC, with
    the same operations in the same order (so the same result).

    Eq. 4 and the ``lambda`` products stay in numpy (57 weights); the per-finger tail (a norm,
    a magnitude and a scale of three 3-vectors) is done on Python floats, which is several times
    cheaper than the dozen numpy calls it replaces at this size.
    """
    lam = np.minimum(np.maximum((rest_electrodes - electrodes) * inv_drop, 0.0), 1.0)
    rows = []
    for (area, dx, dy, dz), p, p0 in zip(
        (lam @ _AREA_DIRECTION_MATRIX).tolist(), pdc.tolist(), rest_pdc.tolist(), strict=True
    ):
        s = (max(p - p0, 0.0) * area) / (math.sqrt(dx * dx + dy * dy + dz * dz) + 1e-12)
        rows.append((dx * s, dy * s, dz * s))
    return np.array(rows)
