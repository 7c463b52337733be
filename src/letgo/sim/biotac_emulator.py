r"""BioTAC emulator: raw 19-electrode + PDC frames from a simulated fingertip contact.

The core of ``letgo`` only ever sees raw 12-bit counts, exactly as on a real hand. This module is
the simulator's forward sensor model: from the contact state of one fingertip (point, normal,
normal and tangential force, optionally per-electrode penetration depths from MuJoCo's
``tactile`` sensor) it produces what a BioTAC would report. It never encodes the answer: the
force can only be recovered from the counts by the same estimator as on real data
(:func:`letgo.core.biotac.estimate_force`), with rest levels measured from no-contact frames.

Every number of the model is a field of :class:`BiotacEmulatorParams` (units in the names);
``docs/biotac-emulator.md`` derives the defaults from ``docs/biotac.md`` and real recordings.

Frames and sign conventions
---------------------------
Everything is in the fingertip frame ``E`` of :mod:`letgo.core.kinematics` (the electrode-table
frame of ``docs/biotac.md``): ``x`` along the finger to the tip, ``y`` lateral, ``z`` normal to
the pad, the pad facing ``-z``; origin at the centre of the core's hemispherical end.

* ``normal`` is the unit contact normal **pointing out of the finger** (from the finger into
  the object); a press on the pad has ``normal = (0, 0, -1)``.
* ``normal_force_n >= 0`` is the magnitude of the force with which the object presses into the
  skin (along ``-normal``).
* ``tangential_force_n`` is the tangential part of the force **the object exerts on the skin**
  (perpendicular to ``normal``): the direction in which the skin is dragged.

Model (sensor ``s``, electrode ``i`` at ``p_i`` with outward normal ``n_i``)
-----------------------------------------------------------------------------
Names in brackets are fields of :class:`BiotacEmulatorParams`.

1. Contact on the core. The core is a capsule of radius ``R`` (:data:`CORE_RADIUS_M`, 5.08 mm,
   the electrodes' distance from the finger axis): a cylinder along ``x`` for ``x <= 0`` and a
   hemisphere about the origin for ``x > 0``. The contact point ``c`` (on the skin of whatever
   shape the simulator uses) is projected radially onto it, giving ``c'``, and
   ``d_i = |p_i - c'|``.
2. Deformation shape ``S_i = exp(-d_i^2 / (2 sigma^2))`` [``deformation_sigma_m``]: the skin
   and fluid spread a contact over neighbouring electrodes. When per-electrode penetration
   depths ``q_j`` are given (MuJoCo ``tactile``) they define the shape instead,
   ``S_i = sum_j K_ij q_j / max_k sum_j K_kj q_j`` with ``K_ij = exp(-|p_i - p_j|^2 / (2
   sigma^2))``; the force law below still sets the magnitude, so the counts do not depend on
   the simulator's contact softness.
3. Indentation ``w_i = delta(F_n) S_i`` with ``delta(F_n) = delta_ref (F_n / F_ref)^p``
   [``indentation_ref_m``, ``indentation_ref_force_n``, ``indentation_exponent``].
4. Static pressure ``Delta PDC = A tanh(F_n / F_s)``: ``A / F_s`` counts per newton at low
   force, saturating at high force [``pdc_saturation_counts``, ``pdc_saturation_force_n``].
5. Skin lift by the fluid pressure where the contact does not hold the skin, largest over
   electrodes facing away from the contact (the pressed skin shell is pushed over the core; on
   the real Shadow thumb the far side rises most):
   ``b_i = b_max (Delta PDC / A) (1 - S_i) (1 - n_i . n) / 2`` [``bulge_gain_m``].
6. Skin stretch by tangential load ``F_t``: a dipole along the drag. Ahead of the contact (where
   the skin is dragged to) the skin is pushed onto the core, behind it it is lifted:
   ``s_i = -(k_t / sigma) (F_t . (p_i - c')) S_i`` [``shear_gain_m_per_n``]. Opposite shears
   give opposite patterns, so shear is visible in the electrodes.
7. Fluid thickness ``h_i = h_0 max(1 + (b_i + s_i - w_i) / h_0, eta)`` [``fluid_thickness_m``,
   ``min_fluid_fraction``]. The electrode impedance is that of the fluid path,
   ``Z_i = Z_{0,i} h_0 / h_i``, read through a divider whose voltage falls as the impedance
   rises (SynTouch manual): ``e_i = V / (1 + r_i h_0 / h_i)`` with ``r_i = V / e_{0,i} - 1`` so
   that ``e_i = e_{0,i}`` at rest [``divider_full_scale_counts``]. Electrodes under a contact
   drop (at most to ~0 when the skin reaches the core), electrodes beside it rise.
8. Sensor effects: per-sensor rest levels ``e_{0,i}`` and ``PDC_0`` drawn once from a seeded
   generator; slow drift ``D(t) = sum_{k=1,2} a_k sin(2 pi t / T_k + phi_k)`` per channel, a
   deterministic function of ``t_s`` (evaluated every ``drift_update_interval_s``); white
   noise; rounding to integer counts and clipping to ``0..4095``.

Optional terms, all off by default (``docs/force/emulator.md`` fits them to real BioTACs
pressed on a force sensor, :data:`letgo.sim.force_check.BIOTAC_FT_PARAMS`): a second, wide
skin-stretch dipole for the lateral drag (the sleeve turning about the core,
[``sleeve_gain_m_per_n``, ``sleeve_sigma_m``]); the pressed spot moving along the drag
[``pressure_shift_m_per_n``]; a uniform skin lift once pressed, ``g_max tanh(F_n / F_g)``, and a
uniform thinning per newton [``inflation_m``, ``inflation_force_n``, ``tension_m_per_n``]; and
log-normal per-sensor and per-electrode gains on ``h_i / h_0 - 1`` [``sensor_gain_spread``,
``electrode_gain_spread``, drawn after the rest levels, which they leave unchanged].

Steps 1-7 are linear in per-sensor quantities up to one ``exp`` and the divider, so a call for
three sensors is one small matrix product and about fifteen numpy operations (see
:meth:`BiotacEmulator._contact_levels`); it costs a few tens of microseconds.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from letgo.core.biotac import ELECTRODE_NORMALS, ELECTRODE_POSITIONS_M
from letgo.core.force_model import FingertipForceModels, ForceModel, load_force_models
from letgo.core.frames import ADC_MAX_COUNTS, N_ELECTRODES

SIMULATED_FORCE_MODELS = Path(__file__).parent / "data" / "simulated_biotac_force_models.json"
"""The emulated BioTACs' calibration: one force model per simulated fingertip, fitted on the
simulator's contact forces as a force sensor would fit a real hand's (``python -m
letgo.sim.sensor_fit --seed 0 --per-class 8``). The learnt force estimator needs them in
simulation, as a real hand needs its own sensors calibrated: the models letgo ships were
fitted on real BioTACs, which this emulator is not (``docs/force/emulator.md``)."""


@functools.cache
def simulated_force_models() -> ForceModel | FingertipForceModels:
    """:data:`SIMULATED_FORCE_MODELS`, read once per process."""
    return load_force_models(SIMULATED_FORCE_MODELS)


__all__ = [
    "CORE_RADIUS_M",
    "BiotacEmulator",
    "BiotacEmulatorParams",
    "FingertipContact",
    "combine_contacts",
    "contact_from_mujoco",
    "project_onto_core",
]


def _core_radius_m() -> float:
    """Distance of the cylinder-part electrodes (``x <= 0``) from the finger axis (m)."""
    p = ELECTRODE_POSITIONS_M[ELECTRODE_POSITIONS_M[:, 0] <= 0.0]
    return float(np.median(np.hypot(p[:, 1], p[:, 2])))


CORE_RADIUS_M: float = _core_radius_m()
_NOISE_BLOCK_FRAMES = 256
"""Radius of the sensor core (m), from the electrode table: all cylinder-part electrodes lie
5.08 mm from the finger axis; the tip electrodes lie 4.5 to 5.3 mm from the origin."""


@dataclass(frozen=True, slots=True)
class BiotacEmulatorParams:
    """Every parameter of the BioTAC emulator, in one place (``docs/biotac-emulator.md`` says
    where each default comes from)."""

    # --- per-sensor resting levels (drawn once per sensor) ---------------------------------
    electrode_rest_mean_range_counts: tuple[float, float] = (2900.0, 3450.0)
    """Range of a sensor's mean electrode rest level (counts, uniform per sensor). Real: 3200 to
    3450 (four healthy Shadow-hand sensors, two robotic_finger logs)."""
    electrode_rest_spread_counts: float = 140.0
    """Standard deviation of the electrode rest levels about the sensor mean (counts). Real:
    107 to 164 within one sensor."""
    electrode_rest_limits_counts: tuple[float, float] = (2000.0, 3700.0)
    """Clip of the drawn electrode rest levels (counts); real rest levels lie in 2000-3650."""
    pdc_rest_range_counts: tuple[float, float] = (880.0, 2410.0)
    """Range of the PDC rest level (counts, uniform per sensor): Shadow-hand sensors rest at
    880 to 1700, a USB-driver BioTAC at about 2410 (``docs/biotac.md``)."""

    # --- noise and drift --------------------------------------------------------------------
    electrode_noise_std_counts: float = 1.0
    """White noise on each electrode before rounding (counts). Real: 0.4 to 0.5 counts std at
    rest (both data sets), so 1 count is slightly pessimistic."""
    pdc_noise_std_counts: float = 1.0
    """White noise on PDC before rounding (counts). Real: 0.9 to 1.1 counts (robotic_finger)."""
    drift_rate_counts_per_min: float = 3.0
    """Peak rate of the slow drift of every channel (counts per minute); each channel drifts as
    the sum of two sinusoids, each with at most half this rate."""
    drift_period_range_s: tuple[float, float] = (120.0, 900.0)
    """Range of the drift sinusoids' periods (s, uniform per channel and component)."""
    drift_update_interval_s: float = 0.1
    """The drift is evaluated at ``t_s`` rounded down to this grid (s); at 3 counts/min it moves
    0.005 counts per step, far below one count, and is computed once per step, not per call."""

    # --- static pressure (PDC) -------------------------------------------------------------
    pdc_saturation_counts: float = 600.0
    """``A``: PDC rise at full saturation (counts above rest). The USB BioTAC of the
    robotic_finger logs rises by at most ~670 counts; a tanh fit to the Shadow bags gives ~650."""
    pdc_saturation_force_n: float = 4.0
    """``F_s`` (N): ``A / F_s`` = 150 counts/N at low force (real Shadow thumb: 100-160
    counts/N over 0.2-3.5 N, 118 median); the slope halves by 3.5 N."""

    # --- skin and fluid ---------------------------------------------------------------------
    indentation_ref_m: float = 2.2e-3
    """``delta_ref``: skin indentation at the reference force (m)."""
    indentation_ref_force_n: float = 8.0
    """``F_ref``: reference normal force of the indentation law (N)."""
    indentation_exponent: float = 0.5
    """``p`` of ``delta = delta_ref (F_n / F_ref)^p``: 0.35 mm at 0.2 N, 0.78 mm at 1 N, 1.74 mm
    at 5 N. An electrode under the contact then drops 100-350 counts for light touches (0.3 to
    1.5 N) and over 1500 counts for firm presses (8 N), as on real sensors."""
    fluid_thickness_m: float = 2.5e-3
    """``h_0``: fluid layer between core and skin over an electrode at rest (m)."""
    min_fluid_fraction: float = 0.01
    """``eta``: the fluid layer never gets thinner than ``eta h_0`` (skin on the core)."""
    divider_full_scale_counts: float = float(ADC_MAX_COUNTS)
    """``V``: divider output for zero electrode impedance (counts); the rest level sets each
    electrode's impedance ratio ``r_i = V / e_0i - 1``."""
    deformation_sigma_m: float = 4.0e-3
    """``sigma``: width of the Gaussian spread of the skin deformation and of the skin-stretch
    dipole (m), 3-5 mm."""
    bulge_gain_m: float = 1.2e-3
    """``b_max``: skin lift at full pressure over an electrode facing straight away from the
    contact (m). Gives rises of 60-200 counts beside and opposite firm contacts (real: 100-160
    typical, 230 at most on the Shadow thumb)."""
    shear_gain_m_per_n: float = 0.4e-3
    """``k_t``: skin-stretch thickness change per newton of tangential load (m/N): at most
    ``0.61 k_t`` = 0.24 mm per newton, ``sigma`` from the contact, about +-110 counts per newton
    on the leading and trailing electrodes of a 2 N pad press."""

    sleeve_gain_m_per_n: float = 0.0
    """``k_s``: a second, wide skin-stretch dipole for the **lateral** part of the drag (its
    component across the finger): the skin sleeve turns about the core, anchored along the
    finger at the nail and the base. Real ``biotac_ft`` sensors: a lateral shear moves the
    side electrodes by 140-500 counts/N, up to 13 mm from the contact, a longitudinal one the
    tip electrodes by 70-100 counts/N only (``docs/force/emulator.md``)."""
    sleeve_sigma_m: float = 10.0e-3
    """``sigma_s``: width of the lateral sleeve dipole (m)."""
    pressure_shift_m_per_n: float = 0.0
    """``k_c``: the pressed spot moves along the drag, ``c -> c + k_c F_t`` (m/N), before
    steps 1-5: a soft pad on a round probe carries more of the load on the side the skin is
    dragged towards (real ``biotac_ft``: a drag towards the finger's base lifts the tip
    electrodes E7-E10 by 70-100 counts/N)."""
    inflation_m: float = 0.0
    """``g_max``: uniform skin lift over every electrode once the skin is pressed (m),
    ``g = g_max tanh(F_n / F_g)``: the fluid pushed out of the contact lifts the whole sleeve
    (on the real ``biotac_ft`` sensors every electrode reads 150-350 counts above its tare at
    light contact)."""
    inflation_force_n: float = 0.5
    """``F_g`` of the inflation (N)."""
    tension_m_per_n: float = 0.0
    """Uniform skin thinning per newton of normal force (m/N): the indented pad pulls the
    sleeve onto the core (real: electrodes 10 mm from the contact drop 10-25 counts/N)."""
    sensor_gain_spread: float = 0.0
    """Log-normal spread of a sensor's overall mechanical gain (the thickness changes of
    steps 3-6 and the inflation scale by ``exp(sigma z)``, one ``z`` per sensor)."""
    electrode_gain_spread: float = 0.0
    """Log-normal spread of each electrode's gain within a sensor (same, one ``z`` per
    electrode)."""

    def __post_init__(self) -> None:
        for name in (
            "sleeve_sigma_m",
            "inflation_force_n",
            "electrode_rest_spread_counts",
            "drift_update_interval_s",
            "pdc_saturation_counts",
            "pdc_saturation_force_n",
            "indentation_ref_m",
            "indentation_ref_force_n",
            "indentation_exponent",
            "fluid_thickness_m",
            "min_fluid_fraction",
            "divider_full_scale_counts",
            "deformation_sigma_m",
        ):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be positive, got {getattr(self, name)!r}")
        for name in (
            "electrode_noise_std_counts",
            "pdc_noise_std_counts",
            "drift_rate_counts_per_min",
            "bulge_gain_m",
            "shear_gain_m_per_n",
            "sleeve_gain_m_per_n",
            "pressure_shift_m_per_n",
            "inflation_m",
            "tension_m_per_n",
            "sensor_gain_spread",
            "electrode_gain_spread",
        ):
            if not getattr(self, name) >= 0:
                raise ValueError(f"{name} must be non-negative, got {getattr(self, name)!r}")
        for name in (
            "electrode_rest_mean_range_counts",
            "electrode_rest_limits_counts",
            "pdc_rest_range_counts",
            "drift_period_range_s",
        ):
            lo, hi = getattr(self, name)
            if not lo <= hi:
                raise ValueError(f"{name} must be (low, high), got {(lo, hi)!r}")
        if not self.drift_period_range_s[0] > 0:
            raise ValueError("drift periods must be positive")
        if not self.min_fluid_fraction < 1:
            raise ValueError("min_fluid_fraction must be below 1")
        if not self.electrode_rest_limits_counts[0] > 0:
            raise ValueError("electrode rest levels must be positive")
        if not self.electrode_rest_limits_counts[1] < self.divider_full_scale_counts:
            raise ValueError("electrode rest levels must stay below divider_full_scale_counts")

    def pdc_rise_counts(self, normal_force_n: ArrayLike) -> NDArray[np.float64]:
        """Noise-free PDC rise over rest, ``A tanh(F_n / F_s)`` (counts)."""
        f = np.maximum(np.asarray(normal_force_n, dtype=np.float64), 0.0)
        return self.pdc_saturation_counts * np.tanh(f / self.pdc_saturation_force_n)

    def indentation_m(self, normal_force_n: ArrayLike) -> NDArray[np.float64]:
        """Skin indentation at the contact, ``delta_ref (F_n / F_ref)^p`` (m)."""
        f = np.maximum(np.asarray(normal_force_n, dtype=np.float64), 0.0)
        return self.indentation_ref_m * (f / self.indentation_ref_force_n) ** (
            self.indentation_exponent
        )


@dataclass(frozen=True, slots=True)
class FingertipContact:
    """Contact state of one fingertip, in its fingertip frame ``E`` (module docstring).

    Attributes:
        point_m: ``(3,)`` contact point on (or in) the skin (m).
        normal: ``(3,)`` unit contact normal pointing out of the finger, into the object.
        normal_force_n: magnitude of the force pressing the object into the skin (N, >= 0);
            0 means no contact.
        tangential_force_n: ``(3,)`` tangential force of the object on the skin (N); its
            component along ``normal`` is ignored.
        electrode_depths_m: optional ``(19,)`` penetration depth at each electrode (m, >= 0),
            e.g. MuJoCo's ``tactile`` sensor on a 19-vertex mesh at the electrode positions.
    """

    point_m: NDArray[np.float64]
    normal: NDArray[np.float64]
    normal_force_n: float
    tangential_force_n: NDArray[np.float64] = field(default_factory=lambda: np.zeros(3))
    electrode_depths_m: NDArray[np.float64] | None = None

    @classmethod
    def none(cls) -> FingertipContact:
        """No contact: zero forces (point and normal are placeholders on the pad)."""
        return cls(np.array([0.0, 0.0, -CORE_RADIUS_M]), np.array([0.0, 0.0, -1.0]), 0.0)

    @classmethod
    def from_force(
        cls,
        point_m: ArrayLike,
        normal: ArrayLike,
        force_on_finger_n: ArrayLike,
        electrode_depths_m: ArrayLike | None = None,
    ) -> FingertipContact:
        """Split the force the object exerts on the finger into normal and tangential parts:
        ``F_n = max(-f . n, 0)`` (pressing into the skin is along ``-n``) and
        ``F_t = f - (f . n) n``. All vectors in the fingertip frame."""
        n = np.asarray(normal, dtype=np.float64)
        n = n / np.linalg.norm(n)
        f = np.asarray(force_on_finger_n, dtype=np.float64)
        fn = float(f @ n)
        depths = None
        if electrode_depths_m is not None:
            depths = np.asarray(electrode_depths_m, dtype=np.float64)
        return cls(np.asarray(point_m, dtype=np.float64), n, max(-fn, 0.0), f - fn * n, depths)


def contact_from_mujoco(
    contact_pos_world_m: ArrayLike,
    contact_frame_world: ArrayLike,
    contact_force_local_n: ArrayLike,
    finger_is_geom1: bool,
    world_R_tip: ArrayLike,
    world_p_tip_m: ArrayLike,
    electrode_depths_m: ArrayLike | None = None,
) -> FingertipContact:
    """A :class:`FingertipContact` from one MuJoCo contact (pure numpy, no MuJoCo import).

    MuJoCo conventions (``mjContact``, ``mj_contactForce``, checked in the tests): ``frame``
    holds the contact axes as **rows** (9 numbers; row 0 is the normal, pointing from ``geom1``
    to ``geom2``); ``mj_contactForce`` gives ``(f_n, f_t1, f_t2, torques...)`` in that frame,
    ``f_n >= 0``, the force on ``geom2`` (``geom1`` gets the opposite).

    Args:
        contact_pos_world_m: ``data.contact[k].pos`` (world, m).
        contact_frame_world: ``data.contact[k].frame`` (9 numbers or ``(3, 3)``).
        contact_force_local_n: output of ``mj_contactForce`` (6 numbers, or the first 3).
        finger_is_geom1: whether the fingertip geom is ``geom1`` of the contact.
        world_R_tip: ``(3, 3)`` rotation of the fingertip frame in the world (columns: the tip
            axes in world coordinates).
        world_p_tip_m: ``(3,)`` origin of the fingertip frame in the world (m).
        electrode_depths_m: optional ``(19,)`` per-electrode depths (m), passed through.
    """
    frame = np.asarray(contact_frame_world, dtype=np.float64).reshape(3, 3)
    f_local = np.asarray(contact_force_local_n, dtype=np.float64).ravel()[:3]
    force_on_geom2_world = frame.T @ f_local
    sign = -1.0 if finger_is_geom1 else 1.0  # geom1 feels the opposite force
    normal_out_world = -sign * frame[0]  # out of the finger, into the object
    R = np.asarray(world_R_tip, dtype=np.float64)
    p_tip = R.T @ (np.asarray(contact_pos_world_m, dtype=np.float64) - np.asarray(world_p_tip_m))
    return FingertipContact.from_force(
        p_tip, R.T @ normal_out_world, R.T @ (sign * force_on_geom2_world), electrode_depths_m
    )


def combine_contacts(contacts: Sequence[FingertipContact]) -> FingertipContact:
    """Merge several contacts of one fingertip into one (the emulator takes one per finger).

    The forces on the finger ``f_k = -F_{n,k} n_k + F_{t,k}`` are summed; the point is their
    normal-force-weighted mean and the normal the normalised ``sum_k F_{n,k} n_k``; the total
    force is split again about that normal. Depths combine by the per-electrode maximum. An
    empty sequence gives :meth:`FingertipContact.none`.
    """
    if not contacts:
        return FingertipContact.none()
    if len(contacts) == 1:
        return contacts[0]
    fn = np.array([c.normal_force_n for c in contacts])
    normals = np.array([c.normal for c in contacts])
    points = np.array([c.point_m for c in contacts])
    total = (np.array([c.tangential_force_n for c in contacts]) - fn[:, None] * normals).sum(0)
    weights = fn / fn.sum() if fn.sum() > 0 else np.full(len(contacts), 1.0 / len(contacts))
    n = weights @ normals
    n = n / np.linalg.norm(n) if np.linalg.norm(n) > 1e-12 else normals[0]
    depth_list = [c.electrode_depths_m for c in contacts if c.electrode_depths_m is not None]
    depths = np.max(depth_list, axis=0) if depth_list else None
    return FingertipContact.from_force(weights @ points, n, total, depths)


def project_onto_core(point_m: ArrayLike) -> NDArray[np.float64]:
    """Radial projection ``c -> c'`` of points ``(..., 3)`` onto the core capsule (m).

    ``x <= 0``: onto the cylinder ``y^2 + z^2 = R^2`` (keeping ``x``); ``x > 0``: onto the
    hemisphere ``|c| = R``. A point on the axis goes to the pad, ``(x, 0, -R)``.
    """
    c = np.asarray(point_m, dtype=np.float64)
    flat = c.reshape(-1, 3)
    out = np.array([_core_point(*row) for row in flat.tolist()]).reshape(c.shape)
    return out


def _core_point(x: float, y: float, z: float) -> tuple[float, float, float]:
    """:func:`project_onto_core` for one point, in plain Python (the emulator's inner loop)."""
    tip = x > 0.0
    rad = math.sqrt(x * x + y * y + z * z) if tip else math.hypot(y, z)
    if rad <= 1e-9:
        return (x, 0.0, -CORE_RADIUS_M)
    s = CORE_RADIUS_M / rad
    return (x * s if tip else x, y * s, z * s)


class BiotacEmulator:
    """Raw BioTAC frames for ``n_sensors`` fingertips (vectorised), seeded and reproducible.

    Per-sensor rest levels and drift come from independent child streams of ``seed`` (sensor
    ``k`` is the same whatever ``n_sensors``), the white noise from one more stream: two
    emulators with the same seed and the same calls give identical frames. There is no other
    state; the drift is a function of ``t_s``.

    Example::

        emu = BiotacEmulator(n_sensors=3, seed=7)
        electrodes, pdc = emu.emulate([contact_th, None, contact_mf], t_s=0.01)
        # electrodes: (3, 19) integer counts, pdc: (3,) integer counts, all in 0..4095
    """

    def __init__(
        self,
        n_sensors: int = 3,
        params: BiotacEmulatorParams | None = None,
        seed: int | None = 0,
    ) -> None:
        if n_sensors < 1:
            raise ValueError("n_sensors must be at least 1")
        self.params = p = params if params is not None else BiotacEmulatorParams()
        self.n_sensors = n_sensors
        children = np.random.SeedSequence(seed).spawn(n_sensors + 1)
        ne, n_ch = N_ELECTRODES, N_ELECTRODES + 1  # 19 electrodes, then PDC
        rest = np.empty((n_sensors, n_ch))
        omega = np.empty((2, n_sensors, n_ch))
        phase = np.empty((2, n_sensors, n_ch))
        gain = np.ones((ne, n_sensors))  # per-electrode mechanical gain, channel-major
        for k in range(n_sensors):
            g = np.random.default_rng(children[k])
            mean = g.uniform(*p.electrode_rest_mean_range_counts)
            rest[k, :ne] = np.clip(
                mean + p.electrode_rest_spread_counts * g.standard_normal(ne),
                *p.electrode_rest_limits_counts,
            )
            rest[k, ne] = g.uniform(*p.pdc_rest_range_counts)
            omega[:, k] = 2.0 * math.pi / g.uniform(*p.drift_period_range_s, size=(2, n_ch))
            phase[:, k] = g.uniform(0.0, 2.0 * math.pi, size=(2, n_ch))
            # Drawn last, so that the rest levels and drift do not depend on them.
            z_sensor, z_el = g.standard_normal(), g.standard_normal(ne)
            gain[:, k] = np.exp(p.sensor_gain_spread * z_sensor + p.electrode_gain_spread * z_el)
        self._gain_cm = gain if (p.sensor_gain_spread or p.electrode_gain_spread) else None
        self._extra = (
            bool(p.sleeve_gain_m_per_n or p.inflation_m or p.tension_m_per_n)
            or self._gain_cm is not None
        )
        self._noise_rng = np.random.default_rng(children[n_sensors])
        # Internally channel-major, (20, n): row blocks of small arrays are contiguous, which
        # halves the cost of each numpy operation at this size.
        self._rest_cm = np.ascontiguousarray(rest.T)  # noise-free rest levels; private
        self._pdc0 = rest[:, ne].tolist()
        self._ratio_cm = p.divider_full_scale_counts / self._rest_cm[:ne] - 1.0  # r_i
        self._drift_omega = np.ascontiguousarray(omega.transpose(0, 2, 1))
        self._drift_phase = np.ascontiguousarray(phase.transpose(0, 2, 1))
        self._drift_amp = 0.5 * (p.drift_rate_counts_per_min / 60.0) / self._drift_omega
        self._drift_key: int | None = None
        self._drift_cm = np.zeros((n_ch, n_sensors))
        self._base_cm = self._rest_cm.copy()  # rest + drift, for frames without contact
        self._noise_std = np.concatenate(
            [np.full(ne, p.electrode_noise_std_counts), [p.pdc_noise_std_counts]]
        )[:, None]
        # White noise is drawn in blocks of frames (same sequence, fewer calls).
        self._noise_block = np.empty((0, n_ch, n_sensors))
        self._noise_next = 0
        self._kernel = np.exp(
            -((ELECTRODE_POSITIONS_M[:, None] - ELECTRODE_POSITIONS_M[None]) ** 2).sum(-1)
            / (2.0 * p.deformation_sigma_m**2)
        )  # K_ij (symmetric)
        self._weights = self._build_weights()

    def _build_weights(self) -> NDArray[np.float64]:
        r"""The ``(58, 15)`` matrix ``W`` of :meth:`_contact_levels`.

        Per sensor the feature vector is
        ``u = [c'_x, c'_y, c'_z, |c'|^2, 1, b n_x, b n_y, b n_z, b, t F_x, t F_y, t F_z,
        t c'.F_t, delta, PDC]`` with ``b = b_max Delta PDC / A``, ``t = -k_t / sigma``, ``F`` the
        tangential force and ``delta`` the indentation, and ``W u`` gives, per electrode,
        ``A_i = -d_i^2 / (2 sigma^2)`` (rows 0-18), the PDC level (row 19),
        ``B_i = 1 + b_i' / h_0`` (20-38, ``b_i' = b (1 - n . n_i) / 2``) and ``D_i = C_i - B_i``
        (39-57) with ``C_i = 1 + (t F_t . (p_i - c') - delta) / h_0``. Then
        ``h_i / h_0 = 1 + (b_i + s_i - w_i) / h_0 = B_i + S_i D_i`` with ``S_i = exp(A_i)``.
        """
        p = self.params
        P, N = ELECTRODE_POSITIONS_M, ELECTRODE_NORMALS
        ne = N_ELECTRODES
        k = -1.0 / (2.0 * p.deformation_sigma_m**2)
        inv_h0 = 1.0 / p.fluid_thickness_m
        a, pdc, b, c = slice(0, ne), ne, slice(ne + 1, 2 * ne + 1), slice(2 * ne + 1, 3 * ne + 1)
        W = np.zeros((15, 3 * ne + 1))
        W[0:3, a] = -2.0 * k * P.T  # -2 c'.p_i
        W[3, a] = k  # |c'|^2
        W[4, a] = k * (P**2).sum(1)  # |p_i|^2
        W[4, b] = 1.0
        W[4, c] = 1.0
        W[5:8, b] = -0.5 * inv_h0 * N.T  # -b (n . n_i) / 2
        W[8, b] = 0.5 * inv_h0  # b / 2
        W[9:12, c] = inv_h0 * P.T  # t F_t . p_i
        W[12, c] = -inv_h0  # -t c'.F_t
        W[13, c] = -inv_h0  # -delta
        W[14, pdc] = 1.0
        W[:, c] -= W[:, b]  # D = C - B
        return np.ascontiguousarray(W.T)

    # ------------------------------------------------------------------------------------
    def emulate(
        self, contacts: Sequence[FingertipContact | None], t_s: float
    ) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        """One frame per sensor at time ``t_s`` (s).

        Args:
            contacts: one entry per sensor; ``None`` (or zero normal force) means no contact.
            t_s: simulation time (s); it drives the drift.

        Returns:
            ``(electrodes, pdc)``: ``(n_sensors, 19)`` and ``(n_sensors,)`` integer counts in
            ``0..4095``.
        """
        if len(contacts) != self.n_sensors:
            raise ValueError(f"expected {self.n_sensors} contacts, got {len(contacts)}")
        rows: list[tuple[float, ...] | None] = []
        depths: NDArray[np.float64] | None = None
        for k, c in enumerate(contacts):
            if c is None or not c.normal_force_n > 0.0:
                rows.append(None)
                continue
            rows.append(
                (*c.point_m.tolist(), *c.normal.tolist(), float(c.normal_force_n),
                 *c.tangential_force_n.tolist())
            )  # fmt: skip
            if c.electrode_depths_m is not None:
                if depths is None:
                    depths = np.zeros((self.n_sensors, N_ELECTRODES))
                depths[k] = np.maximum(c.electrode_depths_m, 0.0)
        return self._frame(rows, float(t_s), depths)

    def emulate_arrays(
        self,
        point_m: ArrayLike,
        normal: ArrayLike,
        normal_force_n: ArrayLike,
        tangential_force_n: ArrayLike,
        t_s: float,
        electrode_depths_m: ArrayLike | None = None,
    ) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        """Array form of :meth:`emulate`.

        Args:
            point_m: ``(n, 3)`` contact points in the fingertip frames (m).
            normal: ``(n, 3)`` unit normals out of the fingers.
            normal_force_n: ``(n,)`` normal forces (N); 0 (or less) for no contact.
            tangential_force_n: ``(n, 3)`` tangential forces on the skin (N).
            t_s: time (s).
            electrode_depths_m: optional ``(n, 19)`` per-electrode depths (m); rows of zeros
                fall back to the Gaussian about the contact point.
        """
        n = self.n_sensors
        pts = np.asarray(point_m, dtype=np.float64).reshape(n, 3).tolist()
        nrm = np.asarray(normal, dtype=np.float64).reshape(n, 3).tolist()
        fns = np.asarray(normal_force_n, dtype=np.float64).reshape(n).tolist()
        fts = np.asarray(tangential_force_n, dtype=np.float64).reshape(n, 3).tolist()
        rows: list[tuple[float, ...] | None] = [
            (*pts[k], *nrm[k], fns[k], *fts[k]) if fns[k] > 0.0 else None for k in range(n)
        ]
        depths = None
        if electrode_depths_m is not None:
            depths = np.maximum(
                np.asarray(electrode_depths_m, dtype=np.float64).reshape(n, N_ELECTRODES), 0.0
            )
        return self._frame(rows, float(t_s), depths)

    def noise_free_levels(self, contacts: Sequence[FingertipContact | None]) -> NDArray[np.float64]:
        """The analog ``(n, 20)`` levels (19 electrodes, PDC) before drift, noise and the ADC.

        For analysis and tests of the model only; a consumer of frames must not use it (on a
        real hand there is no such thing).
        """
        rows: list[tuple[float, ...] | None] = [
            None
            if c is None or not c.normal_force_n > 0.0
            else (*c.point_m.tolist(), *c.normal.tolist(), float(c.normal_force_n),
                  *c.tangential_force_n.tolist())
            for c in contacts
        ]  # fmt: skip
        depths = None
        if any(c is not None and c.electrode_depths_m is not None for c in contacts):
            depths = np.array(
                [
                    np.zeros(N_ELECTRODES)
                    if c is None or c.electrode_depths_m is None
                    else np.maximum(c.electrode_depths_m, 0.0)
                    for c in contacts
                ]
            )
        if all(r is None for r in rows):
            return self._rest_cm.T.copy()
        return self._contact_levels(rows, depths).T.copy()

    # ------------------------------------------------------------------------------------
    def _frame(
        self,
        rows: list[tuple[float, ...] | None],
        t_s: float,
        depths: NDArray[np.float64] | None,
    ) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        """Noise-free levels, then drift, white noise and the 12-bit ADC."""
        self._update_drift(t_s)
        if self._noise_next >= self._noise_block.shape[0]:
            self._noise_block = self._noise_rng.standard_normal(
                (_NOISE_BLOCK_FRAMES, *self._rest_cm.shape)
            )
            self._noise_block *= self._noise_std
            self._noise_next = 0
        noise = self._noise_block[self._noise_next]
        self._noise_next += 1
        if any(r is not None for r in rows):
            counts = self._contact_levels(rows, depths)  # (20, n), a fresh array
            counts += self._drift_cm
            counts += noise
        else:
            counts = noise + self._base_cm
        np.rint(counts, out=counts)
        np.maximum(counts, 0.0, out=counts)
        np.minimum(counts, float(ADC_MAX_COUNTS), out=counts)
        out = counts.astype(np.int64)
        return out[:N_ELECTRODES].T, out[N_ELECTRODES]

    def _update_drift(self, t_s: float) -> None:
        """``D(t) = sum_k a_k sin(omega_k t + phi_k)`` at ``t`` on the update grid, cached."""
        step = self.params.drift_update_interval_s
        key = math.floor(t_s / step)
        if key != self._drift_key:
            s = np.sin(self._drift_omega * (key * step) + self._drift_phase)
            s *= self._drift_amp
            self._drift_cm = s[0] + s[1]
            self._base_cm = self._rest_cm + self._drift_cm
            self._drift_key = key

    def _extra_terms(
        self, h: NDArray[np.float64], a: NDArray[np.float64], x: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        """``h / h_0`` with the optional terms (sleeve, inflation, tension, gains).

        ``a``: ``-d_i^2 / (2 sigma^2)`` (19, n); ``x`` (8, n) per sensor: the scaled lateral
        drag ``t_s F_lat`` with ``t_s = -k_s / sigma_s``, the core point ``c'``, the uniform
        lift (m) and 1 for a contact.
        """
        p = self.params
        inv_h0 = 1.0 / p.fluid_thickness_m
        if p.sleeve_gain_m_per_n:  # s_i = t' F_lat . (p_i - c') exp(-d_i^2 / 2 sigma_s^2)
            wide = np.exp(a * (p.deformation_sigma_m / p.sleeve_sigma_m) ** 2)
            drag = ELECTRODE_POSITIONS_M @ x[0:3] - (x[0:3] * x[3:6]).sum(0)
            h = h + inv_h0 * drag * wide
        h = h + inv_h0 * x[6]
        if self._gain_cm is not None:  # each electrode's deviation from rest, scaled
            h = 1.0 + self._gain_cm * (h - 1.0)
        return h

    def _contact_levels(
        self, rows: list[tuple[float, ...] | None], depths: NDArray[np.float64] | None
    ) -> NDArray[np.float64]:
        """Noise-free ``(20, n)`` levels (19 electrodes, PDC) for the contacts in ``rows``.

        Per-sensor scalars are computed in plain Python (cheaper than numpy for a handful of
        sensors) into the feature vectors ``u`` of :meth:`_build_weights`; one product ``W u``
        then gives every per-electrode term.
        """
        p = self.params
        a_pdc, f_sat = p.pdc_saturation_counts, p.pdc_saturation_force_n
        d_ref, f_ref, expo = p.indentation_ref_m, p.indentation_ref_force_n, p.indentation_exponent
        b_scale = p.bulge_gain_m / a_pdc
        t = -p.shear_gain_m_per_n / p.deformation_sigma_m
        t_wide = -p.sleeve_gain_m_per_n / p.sleeve_sigma_m
        shift = p.pressure_shift_m_per_n
        extra: list[tuple[float, ...]] = []
        u: list[float] = []
        for pdc0, r in zip(self._pdc0, rows, strict=True):
            if r is None:  # no contact: h_i = h_0 exactly, e_i = e_0i
                u += (0.0, 0.0, -1.0, 1.0, 1.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, pdc0)
                extra.append((0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0))
                continue
            x, y, z, nx, ny, nz, fn, fx, fy, fz = r
            if shift:  # along the tangential part of the drag
                f_n = fx * nx + fy * ny + fz * nz
                x += shift * (fx - f_n * nx)
                y += shift * (fy - f_n * ny)
                z += shift * (fz - f_n * nz)
            cx, cy, cz = _core_point(x, y, z)
            norm = math.sqrt(nx * nx + ny * ny + nz * nz)
            if norm > 0.0:
                nx, ny, nz = nx / norm, ny / norm, nz / norm
            else:
                nx, ny, nz = 0.0, 0.0, -1.0
            f_n = fx * nx + fy * ny + fz * nz  # drop any normal part of the shear input
            if self._extra:
                # The lateral part of the drag: without its component along the finger (x).
                sy, sz = t_wide * (fy - f_n * ny), t_wide * (fz - f_n * nz)
                lift = p.inflation_m * math.tanh(fn / p.inflation_force_n) - p.tension_m_per_n * fn
                extra.append((0.0, sy, sz, cx, cy, cz, lift, 1.0))
            fx, fy, fz = t * (fx - f_n * nx), t * (fy - f_n * ny), t * (fz - f_n * nz)
            dpdc = a_pdc * math.tanh(fn / f_sat)
            b = b_scale * dpdc
            u += (
                cx, cy, cz, cx * cx + cy * cy + cz * cz, 1.0,
                b * nx, b * ny, b * nz, b,
                fx, fy, fz, cx * fx + cy * fy + cz * fz,
                d_ref * (fn / f_ref) ** expo, pdc0 + dpdc,
            )  # fmt: skip
        ne = N_ELECTRODES
        g = np.dot(self._weights, np.array(u).reshape(-1, 15).T)  # (58, n): A | PDC | B | D
        shape = np.exp(g[:ne])  # S_i
        if depths is not None:  # shape from the depths: sum_j K_ij q_j, normalised per sensor
            spread = np.dot(self._kernel, depths.T)
            peak = spread.max(0)
            if min(peak.tolist()) > 0.0:
                spread /= peak
            else:  # a sensor without depths (or without contact): the Gaussian about the point
                ok = peak > 0.0
                spread = np.where(ok, spread / np.where(ok, peak, 1.0), shape)
            shape = spread
        h = g[2 * ne + 1 :]
        h *= shape
        h += g[ne + 1 : 2 * ne + 1]  # h_i / h_0 = B_i + S_i D_i
        if self._extra:
            h = self._extra_terms(h, g[:ne], np.array(extra).T)
        np.maximum(h, p.min_fluid_fraction, out=h)
        # e_i = V / (1 + r_i / (h_i / h_0)) = V h / (h + r_i), written over the A rows.
        levels = g[: ne + 1]
        np.multiply(h, p.divider_full_scale_counts, out=levels[:ne])
        h += self._ratio_cm
        levels[:ne] /= h
        return levels
