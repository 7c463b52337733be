"""Eq. 3-5 against analytic expectations."""

import numpy as np
import pytest

from letgo.core import biotac
from letgo.core.biotac import (
    ELECTRODE_AREAS_M2,
    ELECTRODE_NORMALS,
    ELECTRODE_POSITIONS_M,
    ELECTRODE_RADII_M,
    PASCAL_PER_PDC_COUNT,
    estimate_force,
)

REST_E = np.full(19, 3000.0)
REST_PDC = 2000.0


def test_geometry() -> None:
    assert ELECTRODE_POSITIONS_M.shape == (19, 3)
    np.testing.assert_allclose(np.linalg.norm(ELECTRODE_NORMALS, axis=1), 1.0)
    # E8 and E9 are 3.9 mm apart; E8's nearest neighbour is E10 or E9: radius <= 1.95 mm.
    assert ELECTRODE_RADII_M.min() > 1e-3 and ELECTRODE_RADII_M.max() < 4e-3
    d = np.linalg.norm(ELECTRODE_POSITIONS_M[16] - ELECTRODE_POSITIONS_M[9])  # E17-E10
    assert ELECTRODE_RADII_M[16] <= d / 2 + 1e-15


@pytest.mark.parametrize("i", range(19))
def test_one_saturated_electrode_gives_its_area_and_normal(i: int) -> None:
    e = REST_E.copy()
    e[i] -= 400.0  # exactly e_m below rest: lambda_i = 1
    pdc = REST_PDC + 100.0
    f = estimate_force(e, pdc, REST_E, REST_PDC)
    area = np.pi * ELECTRODE_RADII_M[i] ** 2
    assert np.linalg.norm(f) == pytest.approx(100 * PASCAL_PER_PDC_COUNT * area, rel=1e-12)
    np.testing.assert_allclose(f / np.linalg.norm(f), ELECTRODE_NORMALS[i], atol=1e-12)


def test_lambda_is_piecewise_linear() -> None:
    e = REST_E - np.array([-50.0, 0.0, 100.0, 200.0, 400.0, 900.0] + [0.0] * 13)
    lam = biotac.contact_weights(e, REST_E)
    np.testing.assert_allclose(lam[:6], [0.0, 0.0, 0.25, 0.5, 1.0, 1.0])
    assert biotac.contact_area_m2(lam) == pytest.approx(lam[:6] @ ELECTRODE_AREAS_M2[:6])
    lam2 = biotac.contact_weights(e, REST_E, saturation_drop_counts=200.0)
    np.testing.assert_allclose(lam2[:6], [0.0, 0.0, 0.5, 1.0, 1.0, 1.0])


def test_no_contact_is_exactly_zero_never_nan() -> None:
    # Electrodes above rest (they rise beside a contact) and PDC below rest.
    f = estimate_force(REST_E + 30, REST_PDC - 5, REST_E, REST_PDC)
    assert np.array_equal(f, np.zeros(3))
    # Electrodes pressed but no pressure rise: zero force.
    e = REST_E.copy()
    e[16] -= 300
    assert np.array_equal(estimate_force(e, REST_PDC, REST_E, REST_PDC), np.zeros(3))
    # Opposite electrodes cancel exactly (E2 and E12 mirror each other in y, but not in z).
    e = REST_E.copy()
    e[[0, 10]] -= 400  # E1 and E11: normals mirrored in y
    f = estimate_force(e, REST_PDC + 50, REST_E, REST_PDC)
    assert np.all(np.isfinite(f)) and abs(f[1]) < 1e-12


def test_vectorised_over_leading_axes() -> None:
    rng = np.random.default_rng(0)
    e = REST_E - rng.uniform(-50, 600, size=(4, 3, 19))
    pdc = REST_PDC + rng.uniform(-10, 300, size=(4, 3))
    f = estimate_force(e, pdc, REST_E, REST_PDC)
    assert f.shape == (4, 3, 3)
    for a in range(4):
        for b in range(3):
            np.testing.assert_allclose(
                f[a, b], estimate_force(e[a, b], pdc[a, b], REST_E, REST_PDC)
            )


def test_pad_press_points_out_of_the_pad() -> None:
    """Pressing the pad (E17-E19, normal -z) gives a force along -z: the finger pushes the
    object away from its pad."""
    e = REST_E.copy()
    e[[16, 17, 18]] -= 250
    f = estimate_force(e, REST_PDC + 200, REST_E, REST_PDC)
    assert f[2] < 0 and abs(f[0]) < 1e-12 and abs(f[1]) < 1e-12


def test_the_loops_per_frame_estimate_equals_the_public_one() -> None:
    """The controller's per-frame twin of Eq. 3-5 (Python floats for speed) must not drift."""
    rng = np.random.default_rng(7)
    for _ in range(50):
        e = np.tile(REST_E, (3, 1)) - rng.uniform(-80, 900, (3, 19))
        pdc = REST_PDC + rng.uniform(-20, 600, 3)
        rest_e, rest_pdc = np.tile(REST_E, (3, 1)), np.full(3, REST_PDC)
        np.testing.assert_allclose(
            biotac._estimate_frame_force(e, pdc, rest_e, rest_pdc, 1 / 400),
            estimate_force(e, pdc, rest_e, rest_pdc),
            rtol=1e-12,
            atol=1e-15,
        )
