"""The BioTAC emulator against the real force-sensor recordings (letgo.sim.force_check): the
sampling and the sign conventions on their own, both ways on ../shared (skipped when absent)."""

from __future__ import annotations

import numpy as np

from letgo.core.force_model import ForceModel, tare
from letgo.sim.biotac_emulator import BiotacEmulatorParams
from letgo.sim.force_check import (
    BIOTAC_FT_PARAMS,
    emulated_recordings,
    emulator_vs_real,
    recording_frames,
    sample_contacts,
    sensor_R_E,
)
from test_force_model import FT, needs_ft  # the shared data's place and skip reason

# Measured with these settings (docs/force/emulator.md): emulated -> real 0.94 N, 1.37 N,
# 12.2 deg; real -> emulated 0.71 N, 0.74 N, 7.1 deg. The default emulator: 3.0 N, 6.5 N,
# 55 deg emulated -> real.
E2R_NORMAL, E2R_SHEAR, E2R_DIR = 1.2, 1.8, 16.0
R2E_NORMAL, R2E_SHEAR, R2E_DIR = 1.1, 1.15, 9.5


def test_sampling_is_like_the_real_rows() -> None:
    point, normal, fn, ft = sample_contacts(20000, np.random.default_rng(0))
    shear = np.linalg.norm(ft, axis=1)
    assert fn.min() >= 0.5 and fn.max() <= 10.0 and 4.0 < np.median(fn) < 5.5
    assert shear.max() <= 4.0 + 1e-9 and 0.7 < np.mean(shear > 0.5) < 0.9  # real: 74-86 %
    assert np.allclose(np.sum(ft * normal, axis=1), 0.0, atol=1e-9)  # tangential
    assert np.allclose(np.linalg.norm(normal, axis=1), 1.0)
    # On the pad (facing -z), between E17 and E10, within a few mm.
    assert np.all(normal[:, 2] < -0.6) and -4e-3 < np.median(point[:, 0]) < 1.5e-3


def test_emulated_forces_follow_the_real_files_sign() -> None:
    """force_N is the force on the BioTAC in a sensor frame whose z points into the sensor
    (fz < 0 while pressing); turned back into E, the finger exerts (0, 0, -F) on a pad press,
    and a model fitted on the emulated frames says so in E."""
    recs = emulated_recordings(2, 400, seed=3)
    for rec, frame in zip(recs, recording_frames(2, 3), strict=True):
        assert np.all(rec.force_N[:, 2] < 0.0)
        f_E = -(rec.force_N @ sensor_R_E(*frame))
        assert np.all(f_E[:, 2] < -0.3)
    model = ForceModel.fit(recs)
    f = model.predict_E(recs[0].electrodes_counts, tare(recs[0].rest_counts))
    assert np.median(f[:, 2]) < -3.0 and np.median(np.abs(f[:, :2])) < 1.5


def test_the_fitted_emulator_shows_shear_to_the_electrodes() -> None:
    """A drag of the skin towards -y (the finger exerting +y) presses E1-E6 onto the core:
    the sign the learnt model's frame assumes; the fitted emulator's lateral response is
    hundreds of counts per newton, as on the real sensors."""
    from letgo.sim.biotac_emulator import CORE_RADIUS_M, BiotacEmulator, FingertipContact

    emu = BiotacEmulator(1, BIOTAC_FT_PARAMS, seed=1)
    at = np.array([-1e-3, 0.0, -CORE_RADIUS_M])

    def levels(fy_on_skin: float) -> np.ndarray:
        c = FingertipContact(at, np.array([0.0, 0.0, -1.0]), 4.0, np.array([0, fy_on_skin, 0.0]))
        return emu.noise_free_levels([c])[0, :19]

    drop_minus_plus = levels(1.0) - levels(-1.0)  # drop at -1 N minus drop at +1 N
    left, right = drop_minus_plus[0:6].mean(), drop_minus_plus[10:16].mean()
    assert left > 150.0 and right < -150.0


@needs_ft
def test_the_emulator_against_the_real_sensors_both_ways() -> None:
    """A model fitted on emulated frames reads the real sensors, and the real model reads
    emulated frames, within thresholds the shipped default emulator misses by far."""
    small = {"n_sensors": 3, "n_frames": 800, "real_step": 4}
    fitted = emulator_vs_real(FT, BIOTAC_FT_PARAMS, **small)["worst"]
    assert fitted["emulated_to_real"]["normal_rmse_N"] < E2R_NORMAL
    assert fitted["emulated_to_real"]["shear_rmse_N"] < E2R_SHEAR
    assert fitted["emulated_to_real"]["direction_median_deg"] < E2R_DIR
    assert fitted["real_to_emulated"]["normal_rmse_N"] < R2E_NORMAL
    assert fitted["real_to_emulated"]["shear_rmse_N"] < R2E_SHEAR
    assert fitted["real_to_emulated"]["direction_median_deg"] < R2E_DIR
    default = emulator_vs_real(FT, BiotacEmulatorParams(), **small)["worst"]
    assert default["emulated_to_real"]["normal_rmse_N"] > 2 * E2R_NORMAL
    assert default["emulated_to_real"]["shear_rmse_N"] > 2 * E2R_SHEAR
