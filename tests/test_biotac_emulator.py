"""The BioTAC emulator against the real sensor's behaviour and against the estimator (Eq. 3-5).

Rest levels for the estimator are always measured from emulated no-contact frames, as on a real
hand, never read from the emulator. Tests against real recordings skip when
``../shared/data/real`` is absent.
"""

from __future__ import annotations

import re
import time

import numpy as np
import pytest
from numpy.typing import NDArray

from conftest import REAL_DATA
from letgo.core.biotac import ELECTRODE_NORMALS, ELECTRODE_POSITIONS_M, estimate_force
from letgo.sim.biotac_emulator import (
    CORE_RADIUS_M,
    BiotacEmulator,
    BiotacEmulatorParams,
    FingertipContact,
    combine_contacts,
    contact_from_mujoco,
    project_onto_core,
)

ROBOTIC_FINGER = REAL_DATA / "robotic_finger"
SHADOW_BAGS = REAL_DATA / "shadow_biotac_bags"

PAD = np.array([0.0, 0.0, -1.0])
SKIN_M = 2.5e-3  # a contact point this far outside the core (the emulator projects it)


def surface_contact(
    x_m: float, angle_rad: float, force_n: float, shear_n: tuple[float, float, float] = (0, 0, 0)
) -> FingertipContact:
    """A contact on the cylinder part at ``x``, ``angle`` from the pad towards ``-y``."""
    n = np.array([0.0, -np.sin(angle_rad), -np.cos(angle_rad)])
    point = np.array([x_m, 0.0, 0.0]) + (CORE_RADIUS_M + SKIN_M) * n
    return FingertipContact(point, n, force_n, np.asarray(shear_n, dtype=float))


def measured_rest(
    emu: BiotacEmulator, n_frames: int = 100, t0_s: float = 0.0
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Rest levels as the core measures them: mean of no-contact frames at 100 Hz."""
    frames = [emu.emulate([None] * emu.n_sensors, t0_s + 0.01 * k) for k in range(n_frames)]
    e = np.mean([f[0] for f in frames], axis=0)
    pdc = np.mean([f[1] for f in frames], axis=0)
    return e, pdc


def mean_frame(
    emu: BiotacEmulator, contact: FingertipContact, n_frames: int = 20, t0_s: float = 1.0
) -> tuple[NDArray[np.float64], float]:
    frames = [emu.emulate([contact], t0_s + 0.01 * k) for k in range(n_frames)]
    return np.mean([f[0][0] for f in frames], axis=0), float(np.mean([f[1][0] for f in frames]))


def angle_deg(a: NDArray[np.float64], b: NDArray[np.float64]) -> float:
    c = a @ b / (np.linalg.norm(a) * np.linalg.norm(b))
    return float(np.degrees(np.arccos(np.clip(c, -1.0, 1.0))))


# --------------------------------------------------------------------------------------------
# Parameters, geometry, conventions


def test_params_are_validated() -> None:
    BiotacEmulatorParams()
    with pytest.raises(ValueError, match="fluid_thickness_m"):
        BiotacEmulatorParams(fluid_thickness_m=0.0)
    with pytest.raises(ValueError, match="pdc_rest_range_counts"):
        BiotacEmulatorParams(pdc_rest_range_counts=(2000.0, 1000.0))
    with pytest.raises(ValueError, match="electrode_noise_std_counts"):
        BiotacEmulatorParams(electrode_noise_std_counts=-1.0)
    with pytest.raises(ValueError, match="n_sensors"):
        BiotacEmulator(n_sensors=0)


def test_params_laws() -> None:
    p = BiotacEmulatorParams()
    assert p.indentation_m(8.0) == pytest.approx(2.2e-3)
    assert p.indentation_m(0.0) == 0.0
    np.testing.assert_allclose(p.pdc_rise_counts([0.0, 1e-6]), [0.0, 150e-6], rtol=1e-6)


def test_core_radius_and_projection() -> None:
    assert abs(CORE_RADIUS_M - 5.08e-3) < 2e-5
    pts = np.array([[-6e-3, 0.0, -9e-3], [-6e-3, -9e-3, 0.0], [3e-3, 0.0, -4e-3], [-3e-3, 0, 0]])
    c = project_onto_core(pts)
    np.testing.assert_allclose(np.hypot(c[:2, 1], c[:2, 2]), CORE_RADIUS_M)
    np.testing.assert_allclose(c[:2, 0], -6e-3)
    assert np.linalg.norm(c[2]) == pytest.approx(CORE_RADIUS_M)
    np.testing.assert_allclose(c[3], [-3e-3, 0.0, -CORE_RADIUS_M])  # on the axis: to the pad


def test_from_force_splits_normal_and_tangential() -> None:
    c = FingertipContact.from_force([0, 0, -7e-3], [0, 0, -2.0], [0.3, 0.0, 2.0])
    np.testing.assert_allclose(c.normal, PAD)
    assert c.normal_force_n == pytest.approx(2.0)  # pressing the pad is +z on the finger
    np.testing.assert_allclose(c.tangential_force_n, [0.3, 0.0, 0.0])
    pull = FingertipContact.from_force([0, 0, -7e-3], PAD, [0.0, 0.0, -1.0])  # adhesion: none
    assert pull.normal_force_n == 0.0


def test_combine_contacts_sums_forces() -> None:
    a = FingertipContact(np.array([-4e-3, 0, -7e-3]), PAD, 1.0, np.array([0.2, 0, 0]))
    b = FingertipContact(np.array([-8e-3, 0, -7e-3]), PAD, 3.0, np.array([0.2, 0, 0]))
    c = combine_contacts([a, b])
    assert c.normal_force_n == pytest.approx(4.0)
    np.testing.assert_allclose(c.tangential_force_n, [0.4, 0, 0], atol=1e-12)
    np.testing.assert_allclose(c.point_m, [-7e-3, 0, -7e-3])
    assert combine_contacts([]).normal_force_n == 0.0


def test_contact_from_mujoco_conventions_with_real_mujoco() -> None:
    """A 50 g box resting on a BioTAC-sized capsule whose pad faces up, tilted 0.3 rad: the
    contact converted to the fingertip frame presses the pad with the box's weight."""
    mujoco = pytest.importorskip("mujoco")
    c, s = np.cos(0.3), np.sin(0.3)
    world_R_tip = np.array([[1, 0, 0], [0, c, -s], [0, s, c]]) @ np.diag([1.0, -1.0, -1.0])
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, world_R_tip.ravel())
    xml = f"""<mujoco><option timestep="0.001" cone="elliptic"/><worldbody>
      <body name="tip" pos="0 0 0.1" quat="{" ".join(map(str, quat))}">
        <geom name="pad" type="capsule" fromto="-0.015 0 0 0 0 0" size="0.0075" friction="1.5"/>
      </body>
      <body name="box" pos="-0.007 0 0.115"><freejoint/>
        <geom type="box" size="0.005 0.005 0.005" mass="0.05" friction="1.5"/></body>
    </worldbody></mujoco>"""
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    for _ in range(2000):
        mujoco.mj_step(model, data)
    pad = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "pad")
    tip = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "tip")
    R, p = data.xmat[tip].reshape(3, 3), data.xpos[tip]
    contacts = []
    for k in range(data.ncon):
        con = data.contact[k]
        f6 = np.zeros(6)
        mujoco.mj_contactForce(model, data, k, f6)
        contacts.append(contact_from_mujoco(con.pos, con.frame, f6, con.geom1 == pad, R, p))
    assert contacts
    tot = combine_contacts(contacts)
    weight_on_finger_tip = R.T @ np.array([0.0, 0.0, -0.05 * 9.81])
    recomposed = -tot.normal_force_n * tot.normal + tot.tangential_force_n
    np.testing.assert_allclose(recomposed, weight_on_finger_tip, atol=2e-3)
    assert tot.normal[2] < -0.9  # the pad (-z) faces the box
    assert tot.point_m[2] < 0.0
    # The same contact with the geoms swapped: every axis of the frame flips, and the force on
    # the new geom2 is the opposite of the old one, so its components stay the same.
    con = data.contact[0]
    f6 = np.zeros(6)
    mujoco.mj_contactForce(model, data, 0, f6)
    a = contact_from_mujoco(con.pos, con.frame, f6, con.geom1 == pad, R, p)
    b = contact_from_mujoco(con.pos, -con.frame, f6, con.geom1 != pad, R, p)
    assert a.normal_force_n == pytest.approx(b.normal_force_n)
    np.testing.assert_allclose(a.normal, b.normal, atol=1e-12)
    np.testing.assert_allclose(a.tangential_force_n, b.tangential_force_n, atol=1e-12)


# --------------------------------------------------------------------------------------------
# Sensor effects: rest levels, noise, quantisation, drift, reproducibility


def test_resting_frames_lie_in_real_resting_ranges() -> None:
    emu = BiotacEmulator(n_sensors=30, seed=11)
    e, pdc = emu.emulate([None] * 30, 0.0)
    assert e.shape == (30, 19) and pdc.shape == (30,)
    assert e.min() >= 2000 - 10 and e.max() <= 3700 + 10  # rest limits, plus drift and noise
    assert pdc.min() >= 880 - 10 and pdc.max() <= 2410 + 10
    means, spreads = e.mean(1), e.std(1)
    assert means.min() > 2850 and means.max() < 3500  # real sensor means 3200-3450
    assert 60 < np.median(spreads) < 250  # real within-sensor spread 107-164
    # Different sensors differ (per-sensor offsets).
    assert len(np.unique(pdc)) > 25


def test_noise_quantisation_and_clipping() -> None:
    emu = BiotacEmulator(n_sensors=3, seed=2)
    frames = [emu.emulate([None] * 3, 0.01 * k) for k in range(300)]
    e = np.array([f[0] for f in frames])
    pdc = np.array([f[1] for f in frames])
    assert np.issubdtype(e.dtype, np.integer) and np.issubdtype(pdc.dtype, np.integer)
    std = e.std(axis=0)
    assert 0.5 < np.median(std) < 1.6  # 1 count of white noise, rounded (real: 0.4-0.5)
    assert 0.5 < np.median(pdc.std(axis=0)) < 1.6
    # Extreme inputs stay 12-bit integers.
    hard = FingertipContact(np.array([-6e-3, 0, -6e-3]), PAD, 500.0, np.array([50.0, 30, 0]))
    e2, p2 = emu.emulate([hard, hard, None], 1.0)
    assert e2.min() >= 0 and e2.max() <= 4095 and p2.max() <= 4095
    # Clipping at the top of the ADC: a sensor resting near full scale saturates at 4095.
    high = BiotacEmulatorParams(pdc_rest_range_counts=(3900.0, 3950.0))
    _, p3 = BiotacEmulator(1, high, seed=0).emulate([surface_contact(-6e-3, 0, 8.0)], 0.0)
    assert p3[0] == 4095


def test_reproducible_for_equal_seeds_and_independent_sensors() -> None:
    contacts = [surface_contact(-6e-3, 0.2, 1.5, (0.3, 0, 0)), None, surface_contact(-9e-3, 0, 3)]
    a, b, c = BiotacEmulator(3, seed=5), BiotacEmulator(3, seed=5), BiotacEmulator(3, seed=6)
    for k in range(5):
        fa, fb, fc = (emu.emulate(contacts, 0.01 * k) for emu in (a, b, c))
        np.testing.assert_array_equal(fa[0], fb[0])
        np.testing.assert_array_equal(fa[1], fb[1])
        assert not np.array_equal(fa[0], fc[0])
    # Sensor k's offsets do not depend on how many sensors the emulator has.
    one = BiotacEmulator(1, seed=5).noise_free_levels([None])
    three = BiotacEmulator(3, seed=5).noise_free_levels([None] * 3)
    np.testing.assert_array_equal(one[0], three[0])
    # A contact on one finger leaves the others untouched.
    emu = BiotacEmulator(3, seed=5)
    rest = emu.noise_free_levels([None] * 3)
    pressed = emu.noise_free_levels(contacts)
    np.testing.assert_allclose(pressed[1], rest[1], rtol=0, atol=1e-9)
    assert np.abs(pressed[0] - rest[0]).max() > 100
    # The white noise is independent across fingers.
    frames = np.array([emu.emulate([None] * 3, 0.0)[0] for _ in range(400)], dtype=float)
    noise = frames - frames.mean(axis=0)
    r = np.corrcoef(noise[:, 0, 0], noise[:, 1, 0])[0, 1]
    assert abs(r) < 0.2


def test_drift_is_slow_and_a_function_of_time() -> None:
    quiet = BiotacEmulatorParams(electrode_noise_std_counts=0.0, pdc_noise_std_counts=0.0)
    emu = BiotacEmulator(3, quiet, seed=8)
    f0 = emu.emulate([None] * 3, 0.0)
    f60 = emu.emulate([None] * 3, 60.0)
    change = np.abs(np.concatenate([f60[0] - f0[0], (f60[1] - f0[1])[:, None]], axis=1))
    assert change.max() <= 3 + 1  # at most 3 counts per minute, plus rounding
    assert change.max() >= 1  # but it does drift
    # Deterministic in t: the same time gives the same frame whatever was called before.
    again = emu.emulate([None] * 3, 0.0)
    np.testing.assert_array_equal(again[0], f0[0])
    other = BiotacEmulator(3, quiet, seed=8)
    np.testing.assert_array_equal(other.emulate([None] * 3, 60.0)[0], f60[0])
    # Over an hour the drift stays bounded (a few counts, not a random walk).
    levels = np.array([emu.emulate([None] * 3, t)[0] for t in np.linspace(0, 3600, 200)])
    assert np.ptp(levels, axis=0).max() < 40


# --------------------------------------------------------------------------------------------
# Contact response


def test_electrodes_drop_under_the_contact_and_rise_beside_it() -> None:
    emu = BiotacEmulator(1, seed=3)
    rest = emu.noise_free_levels([None])[0, :19]

    def delta(c: FingertipContact) -> NDArray[np.float64]:
        return emu.noise_free_levels([c])[0, :19] - rest

    # Light touch over E17 (pad, x = -2.8 mm): E17 drops 100-350 counts.
    light = delta(surface_contact(-2.8e-3, 0.0, 0.3))
    assert int(np.argmin(light)) == 16
    assert 100 <= -light.min() <= 350
    # Firm press: over 1500 counts.
    firm = delta(surface_contact(-2.8e-3, 0.0, 8.0))
    assert int(np.argmin(firm)) == 16 and -firm.min() > 1500
    # Moderate press on the side: the electrodes nearest the contact drop the most...
    side = delta(surface_contact(-8e-3, np.pi / 2, 2.0))
    c = project_onto_core(surface_contact(-8e-3, np.pi / 2, 2.0).point_m)
    nearest = np.argsort(np.linalg.norm(ELECTRODE_POSITIONS_M - c, axis=1))
    assert int(np.argmin(side)) == nearest[0] == 3  # E4
    assert set(np.argsort(side)[:3]) <= set(nearest[:4])
    # ...and some electrodes away from it rise by 60-250 counts.
    for d in (side, delta(surface_contact(-6e-3, 0.0, 3.0))):
        assert 60 <= d.max() <= 250
        assert (d > 30).sum() >= 2


def test_drops_grow_monotonically_with_force() -> None:
    emu = BiotacEmulator(1, seed=3)
    rest = emu.noise_free_levels([None])[0]
    forces = np.linspace(0.05, 10.0, 40)
    levels = np.array([emu.noise_free_levels([surface_contact(-6e-3, 0.3, f)])[0] for f in forces])
    drop = rest[:19] - levels[:, :19]
    assert np.all(np.diff(drop.max(axis=1)) > 0)
    assert np.all(np.diff(levels[:, 19]) > 0)  # PDC too


def test_pdc_per_newton_is_of_the_order_of_the_real_sensor() -> None:
    """Real Shadow thumb: 100-160 counts/N over 0.2-3.5 N (see the bag test); the docs: linear
    at low force, saturating."""
    emu = BiotacEmulator(1, seed=4)
    _, pdc_rest = measured_rest(emu)
    rises = []
    for f in (0.25, 0.5, 1.0, 2.0, 3.0, 8.0, 16.0):
        _, pdc = mean_frame(emu, surface_contact(-6e-3, 0.0, f))
        rises.append(pdc - pdc_rest[0])
    per_n = np.array(rises[:5]) / np.array([0.25, 0.5, 1.0, 2.0, 3.0])
    print(f"emulated PDC per newton at 0.25-3 N: {np.round(per_n, 1)}")
    assert np.all((per_n > 100) & (per_n < 200))
    slope_low, slope_high = rises[1] / 0.5, (rises[6] - rises[5]) / 8.0
    assert slope_high < 0.1 * slope_low  # saturated
    assert 500 < rises[-1] < 700  # full-scale rise like the USB BioTAC's ~670


def test_shear_is_visible_in_the_electrodes() -> None:
    emu = BiotacEmulator(1, seed=9)
    fwd = surface_contact(-6e-3, 0.0, 2.0, (+0.8, 0.0, 0.0))  # skin dragged towards the tip
    back = surface_contact(-6e-3, 0.0, 2.0, (-0.8, 0.0, 0.0))
    none = surface_contact(-6e-3, 0.0, 2.0)
    e_f, e_b, e_0 = (emu.noise_free_levels([c])[0, :19] for c in (fwd, back, none))
    diff = e_f - e_b
    assert np.abs(diff).max() > 100  # far above the noise
    # Leading and trailing sides change in opposite senses: E17 (ahead, x = -2.8 mm) drops
    # for the forward drag, E18 (behind, x = -9.8 mm) rises, and the other way round.
    assert e_f[16] < e_0[16] < e_b[16]
    assert e_f[17] > e_0[17] > e_b[17]
    # Same PDC (shear does not change the pressure), so only the electrodes tell them apart.
    assert emu.noise_free_levels([fwd])[0, 19] == emu.noise_free_levels([back])[0, 19]
    # Also visible in noisy frames.
    fa = np.array([emu.emulate([fwd], 0.01 * k)[0][0] for k in range(10)])
    fb = np.array([emu.emulate([back], 0.01 * k)[0][0] for k in range(10)])
    assert np.abs(fa.mean(0) - fb.mean(0)).max() > 100
    # A normal component in the tangential input is ignored.
    skew = surface_contact(-6e-3, 0.0, 2.0, (+0.8, 0.0, 5.0))
    np.testing.assert_allclose(emu.noise_free_levels([skew]), emu.noise_free_levels([fwd]))


def test_electrode_depths_give_the_shape_and_the_force_the_magnitude() -> None:
    emu = BiotacEmulator(1, seed=1)
    rest = emu.noise_free_levels([None])[0, :19]
    point = np.array([-6e-3, 0.0, -7e-3])
    depths = np.zeros(19)
    depths[[17, 18]] = [0.4e-3, 0.3e-3]  # E18, E19 penetrated
    c1 = FingertipContact(point, PAD, 2.0, electrode_depths_m=depths)
    c2 = FingertipContact(point, PAD, 2.0, electrode_depths_m=3 * depths)
    d1 = emu.noise_free_levels([c1])[0, :19] - rest
    np.testing.assert_allclose(emu.noise_free_levels([c2])[0, :19] - rest, d1)
    assert int(np.argmin(d1)) == 17
    # Zero depths fall back to the Gaussian about the contact point.
    c0 = FingertipContact(point, PAD, 2.0, electrode_depths_m=np.zeros(19))
    np.testing.assert_allclose(
        emu.noise_free_levels([c0]), emu.noise_free_levels([FingertipContact(point, PAD, 2.0)])
    )
    # The array path gives the same frames as the object path.
    a, b = BiotacEmulator(2, seed=3), BiotacEmulator(2, seed=3)
    fa = a.emulate([c1, None], 0.5)
    fb = b.emulate_arrays(
        [point, point], [PAD, PAD], [2.0, 0.0], np.zeros((2, 3)), 0.5, [depths, np.zeros(19)]
    )
    np.testing.assert_array_equal(fa[0], fb[0])
    np.testing.assert_array_equal(fa[1], fb[1])


# --------------------------------------------------------------------------------------------
# Round trip through the estimator (Eq. 3-5)

ROUND_TRIP_CASES = {
    # name: (contact builder, max direction error to the true normal, deg)
    "pad": (lambda f: surface_contact(-6e-3, 0.0, f), 10.0),
    "pad, over E17": (lambda f: surface_contact(-2.8e-3, 0.0, f), 15.0),
    "side -y (E4)": (lambda f: surface_contact(-8e-3, np.pi / 2, f), 40.0),
    "45 deg to -y": (lambda f: surface_contact(-5e-3, np.pi / 4, f), 15.0),
    "tip, 45 deg": (
        lambda f: FingertipContact(
            np.array([5e-3, 0, -5e-3]), np.array([1.0, 0, -1.0]) / np.sqrt(2), f
        ),
        25.0,
    ),
}


@pytest.mark.parametrize("name", list(ROUND_TRIP_CASES))
def test_round_trip_through_estimate_force(name: str) -> None:
    build, max_err_deg = ROUND_TRIP_CASES[name]
    emu = BiotacEmulator(1, seed=21)
    rest_e, rest_pdc = measured_rest(emu)
    forces = [0.2, 0.35, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0]
    mags, errs = [], []
    for f in forces:
        c = build(f)
        frames = [emu.emulate([c], 1.0 + 0.01 * k) for k in range(20)]
        est = np.mean(
            [estimate_force(e[0], p[0], rest_e[0], rest_pdc[0]) for e, p in frames], axis=0
        )
        mags.append(float(np.linalg.norm(est)))
        errs.append(angle_deg(est, c.normal))
    ratios = np.array(mags) / np.array(forces)
    print(
        f"\n{name}: direction error {min(errs):.1f}-{max(errs):.1f} deg, "
        f"|f_est|/F_n {ratios.min():.3f}-{ratios.max():.3f} over 0.2-5 N"
    )
    assert max(errs) < max_err_deg
    assert np.all(np.diff(mags) > 0)  # monotone in the true normal force
    assert np.all((ratios > 0.02) & (ratios < 1.0))  # Eq. 5 underestimates (reported)


def test_side_press_tilts_the_estimate_towards_the_side_normals() -> None:
    emu = BiotacEmulator(1, seed=22)
    rest_e, rest_pdc = measured_rest(emu)
    e, p = mean_frame(emu, surface_contact(-8e-3, np.pi / 2, 2.0))
    est = estimate_force(e, p, rest_e[0], rest_pdc[0])
    side_normal = ELECTRODE_NORMALS[3]  # E4, (0, -0.976, -0.22)
    assert angle_deg(est, side_normal) < angle_deg(est, PAD)
    assert est[1] < -0.5 * np.linalg.norm(est)
    e, p = mean_frame(emu, surface_contact(-8e-3, -np.pi / 2, 2.0))  # the other side, +y
    assert estimate_force(e, p, rest_e[0], rest_pdc[0])[1] > 0


# --------------------------------------------------------------------------------------------
# Speed


def test_speed_for_three_fingers() -> None:
    emu = BiotacEmulator(3, seed=0)
    contacts = [surface_contact(-6e-3, 0.2 * k, 1.0 + k, (0.2, 0.1, 0.0)) for k in range(3)]
    pts = np.array([c.point_m for c in contacts])
    nrm = np.array([c.normal for c in contacts])
    fn = np.array([c.normal_force_n for c in contacts])
    ft = np.array([c.tangential_force_n for c in contacts])
    timings = {}
    for label, call in (
        ("emulate (3 contacts)", lambda t: emu.emulate(contacts, t)),
        ("emulate_arrays (3 contacts)", lambda t: emu.emulate_arrays(pts, nrm, fn, ft, t)),
        ("emulate (no contact)", lambda t: emu.emulate([None, None, None], t)),
    ):
        best = np.inf
        for rep in range(5):
            t0 = time.perf_counter()
            for k in range(2000):
                call(0.01 * (k + 2000 * rep))
            best = min(best, (time.perf_counter() - t0) / 2000)
        timings[label] = best * 1e6
    print("\n" + ", ".join(f"{k}: {v:.1f} us" for k, v in timings.items()))
    # Budget is 100 us per call (measured 60-100 us); only a 10x regression fails here, so
    # that a loaded machine never does (`letgo bench` is where the speed is measured).
    assert timings["emulate (3 contacts)"] < 1000.0


# --------------------------------------------------------------------------------------------
# Realism against real recordings (skipped without ../shared/data/real)

_LOG_SAMPLE = re.compile(r"pdc: \n(\d+)\nelectrode: \n\(([^)]*)\)\n")
"""One sample of the robotic_finger logs: PDC and the 19 electrodes (``z_dir`` not needed)."""


def _robotic_finger_logs() -> list[tuple[NDArray[np.float64], NDArray[np.float64]]]:
    if not ROBOTIC_FINGER.is_dir():
        pytest.skip(f"real BioTAC logs not found at {ROBOTIC_FINGER}")
    out = []
    for path in sorted(ROBOTIC_FINGER.glob("*.log")):
        samples = _LOG_SAMPLE.findall(path.read_text())
        pdc = np.array([float(s[0]) for s in samples])
        e = np.array([[float(v) for v in s[1].split(",")] for s in samples])
        out.append((pdc, e))
    if not out:
        pytest.skip(f"no .log files in {ROBOTIC_FINGER}")
    return out


@pytest.fixture(scope="module")
def robotic_finger() -> list[tuple[NDArray[np.float64], NDArray[np.float64]]]:
    return _robotic_finger_logs()


def _contact_stats(
    rise: NDArray[np.float64], delta_e: NDArray[np.float64], lo: float, hi: float
) -> tuple[float, float]:
    m = (rise >= lo) & (rise < hi)
    return float(np.median(-delta_e[m].min(axis=1))), float(np.median(delta_e[m].max(axis=1)))


def test_resting_levels_and_noise_match_the_robotic_finger_logs(
    robotic_finger: list[tuple[NDArray[np.float64], NDArray[np.float64]]],
) -> None:
    emu = BiotacEmulator(50, seed=31)
    e_emu = emu.noise_free_levels([None] * 50)[:, :19]
    frames = np.array([emu.emulate([None] * 50, 0.01 * k)[0] for k in range(200)], dtype=float)
    noise_emu = np.median(frames.std(axis=0))
    for pdc, e in robotic_finger:
        rest = pdc <= pdc.min() + 3
        e_rest = np.median(e[rest], axis=0)
        noise_real = np.median(e[rest][:300].std(axis=0))
        print(
            f"\nreal rest: mean {e_rest.mean():.0f}, spread {e_rest.std():.0f}, noise"
            f" {noise_real:.2f}; emulated: means {e_emu.mean(1).min():.0f}-"
            f"{e_emu.mean(1).max():.0f}, spread {np.median(e_emu.std(1)):.0f}, noise"
            f" {noise_emu:.2f}"
        )
        assert e_emu.mean(1).min() < e_rest.mean() < e_emu.mean(1).max()
        assert 0.5 < np.median(e_emu.std(1)) / e_rest.std() < 2.0
        assert noise_real <= noise_emu < 5 * max(noise_real, 0.3)
        assert e_rest.min() >= 2000 and e_rest.max() <= 3700


def test_contact_drops_and_rises_match_the_robotic_finger_logs(
    robotic_finger: list[tuple[NDArray[np.float64], NDArray[np.float64]]],
) -> None:
    """Flat-surface presses in many orientations. Without force ground truth the frames are
    binned by PDC rise; per bin the median largest drop and largest rise are compared."""
    rng = np.random.default_rng(0)
    emu = BiotacEmulator(1, seed=3)
    rest = emu.noise_free_levels([None])[0]
    rises, deltas = [], []
    for _ in range(1500):
        force = rng.uniform(0.3, 8.0)
        if rng.random() < 0.75:  # cylinder part, +-100 deg around the pad
            c = surface_contact(rng.uniform(-14e-3, 0.0), rng.uniform(-1.7, 1.7), force)
        else:  # tip hemisphere
            th, ph = rng.uniform(0.0, 1.4), rng.uniform(-1.7, 1.7)
            n = np.array([np.sin(th), -np.cos(th) * np.sin(ph), -np.cos(th) * np.cos(ph)])
            c = FingertipContact(7e-3 * n, n, force)
        levels = emu.noise_free_levels([c])[0]
        rises.append(levels[19] - rest[19])
        deltas.append(levels[:19] - rest[:19])
    rise_emu, delta_emu = np.array(rises), np.array(deltas)
    for pdc, e in robotic_finger:
        rest_mask = pdc <= pdc.min() + 3
        rise_real = pdc - np.median(pdc[rest_mask])
        delta_real = e - np.median(e[rest_mask], axis=0)
        for lo, hi in ((150.0, 300.0), (300.0, 450.0), (450.0, 600.0)):
            drop_r, up_r = _contact_stats(rise_real, delta_real, lo, hi)
            drop_e, up_e = _contact_stats(rise_emu, delta_emu, lo, hi)
            print(
                f"\nPDC rise {lo:.0f}-{hi:.0f}: max drop real {drop_r:.0f} / emulated"
                f" {drop_e:.0f}, max rise real {up_r:.0f} / emulated {up_e:.0f}"
            )
            assert 1 / 3 < drop_e / drop_r < 3.5  # the real flat presses spread wider
            assert 0.6 < up_e / up_r < 1.6


def _shadow_thumb_frames() -> tuple[NDArray[np.float64], ...]:
    """Frames of the Shadow bags where only the thumb touches, with the force the other
    robot's wrist measured (change since the start of the bag): the thumb's contact force."""
    if not SHADOW_BAGS.is_dir():
        pytest.skip(f"Shadow hand bags not found at {SHADOW_BAGS}")
    pytest.importorskip("rosbags", reason="reading ROS 1 bags needs `pip install rosbags`")
    from rosbags.rosbag1 import Reader
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    store = get_typestore(Stores.ROS1_NOETIC)
    types = {}
    # The definition recorded in these bags (it has an `int16[] pac` field that the layout in
    # docs/biotac.md lacks).
    types.update(
        get_types_from_msg(
            "int16 pac0\nint16 pac1\nint16[] pac\nint16 pdc\nint16 tac\nint16 tdc\n"
            "int16[] electrodes\n",
            "sr_robot_msgs/msg/Biotac",
        )
    )
    types.update(
        get_types_from_msg(
            "std_msgs/Header header\nsr_robot_msgs/Biotac[5] tactiles\n",
            "sr_robot_msgs/msg/BiotacAll",
        )
    )
    store.register(types)
    force_n, pdc_rise, e_th, e_rest, p_th, p_rest = [], [], [], [], [], []
    for bag in sorted(SHADOW_BAGS.glob("*.bag")):
        tact: list[tuple[int, NDArray[np.float64], NDArray[np.float64]]] = []
        wrench: list[tuple[int, NDArray[np.float64]]] = []
        with Reader(bag) as reader:
            for conn, stamp, raw in reader.messages():
                if conn.topic == "obs_tactile":
                    msg = store.deserialize_ros1(raw, conn.msgtype)
                    tact.append(
                        (
                            stamp,
                            np.array([s.pdc for s in msg.tactiles], dtype=float),
                            np.array([s.electrodes for s in msg.tactiles], dtype=float),
                        )
                    )
                elif conn.topic == "obs_force":
                    msg = store.deserialize_ros1(raw, conn.msgtype)
                    f = msg.wrench.force
                    wrench.append((stamp, np.array([f.x, f.y, f.z])))
        if len(tact) < 6 or len(wrench) < 6:
            continue
        w_t = np.array([w[0] for w in wrench])
        w_f = np.array([w[1] for w in wrench])
        pdc = np.array([t[1] for t in tact])
        el = np.array([t[2] for t in tact])
        f_near = w_f[[int(np.argmin(np.abs(w_t - t[0]))) for t in tact]]
        pdc0, el0, f0 = pdc[:4].mean(0), el[:4].mean(0), f_near[:4].mean(0)
        rise = pdc - pdc0
        only_thumb = (rise[:, 4] > 20) & (np.abs(rise[:, :4]) < 15).all(axis=1)
        for k in np.flatnonzero(only_thumb):
            force_n.append(np.linalg.norm(f_near[k] - f0))
            pdc_rise.append(rise[k, 4])
            e_th.append(el[k, 4])
            e_rest.append(el0[4])
            p_th.append(pdc[k, 4])
            p_rest.append(pdc0[4])
    if len(force_n) < 30:
        pytest.skip("too few thumb-only contact frames in the bags")
    return tuple(np.array(v) for v in (force_n, pdc_rise, e_th, e_rest, p_th, p_rest))


@pytest.fixture(scope="module")
def shadow_thumb() -> tuple[NDArray[np.float64], ...]:
    return _shadow_thumb_frames()


def test_pdc_per_newton_matches_the_shadow_thumb(shadow_thumb: tuple[NDArray, ...]) -> None:
    force, rise = shadow_thumb[0], shadow_thumb[1]
    use = (force > 0.2) & (force < 3.5)
    real = float(np.median(rise[use] / force[use]))
    emu_rise = BiotacEmulatorParams().pdc_rise_counts(force[use])
    emulated = float(np.median(emu_rise / force[use]))
    print(f"\nPDC per newton, Shadow thumb 0.2-3.5 N: real {real:.0f}, emulated {emulated:.0f}")
    assert 0.67 < emulated / real < 1.5


def test_estimator_scale_on_emulated_frames_matches_real_frames(
    shadow_thumb: tuple[NDArray, ...],
) -> None:
    """Eq. 5 underestimates the force on real frames; on emulated frames it should do so by a
    similar factor (same sensor physics), not be exact."""
    force, _, e_th, e_rest, p_th, p_rest = shadow_thumb
    firm = (force > 2.0) & (force < 5.0)
    est = estimate_force(e_th[firm], p_th[firm], e_rest[firm], p_rest[firm])
    real_ratio = float(np.median(np.linalg.norm(est, axis=1) / force[firm]))
    emu = BiotacEmulator(1, seed=13)
    rest_e, rest_pdc = measured_rest(emu)
    rng = np.random.default_rng(1)
    ratios = []
    for f in force[firm]:
        c = surface_contact(rng.uniform(-10e-3, 0.0), rng.uniform(-1.6, 1.6), float(f))
        e, p = emu.emulate([c], 2.0)
        ratios.append(np.linalg.norm(estimate_force(e[0], p[0], rest_e[0], rest_pdc[0])) / f)
    emu_ratio = float(np.median(ratios))
    print(f"\n|f_est| / |f| at 2-5 N: real Shadow thumb {real_ratio:.2f}, emulated {emu_ratio:.2f}")
    assert 0.5 < emu_ratio / real_ratio < 2.0
