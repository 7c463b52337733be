"""Eq. 5's contact direction against a measured surface normal on real BioTAC recordings.

Data: ``../shared/data/real/robotic_finger`` (EPFL Robotic-Finger, see its README): a BioTAC
pressed on a flat surface in many orientations, with ``z_dir``, the surface normal measured by
motion capture in a hand frame that is rigidly attached to the BioTAC but rotated by an unknown
fixed rotation. The rotation is fitted on one file and the angular error is measured on the
other, both ways. Skips when ``../shared`` is absent; the data are never copied in.

Most of the remaining error (median ~11 deg) comes from the electrode table, not from the
data: it gives the four tip electrodes E7-E10 one shared normal (0.5, 0, -0.866). With
radial normals for them (position / |position|) the held-out median is ~6 deg, p90 ~11 deg.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation

from conftest import REAL_DATA
from letgo.core.biotac import estimate_force
from real_data import FingerLog, load_log, parse_text

DATA_DIR = REAL_DATA / "robotic_finger"

# Resting levels drift: PDC goes 2412 -> 2436 over file A and 2437 -> 2460 over file B
# (temperature), electrodes by up to ~45 counts, as much as a light press. So tare locally:
# the rest at time t is the median of the contact-free samples within +-REST_WINDOW_S / 2.
# The window is longer than any press in the files (<= 8 s), so it always holds lift-off
# samples, and short enough that the drift inside it (~3 counts) is below REST_TOL_COUNTS.
# Contact-free = PDC within REST_TOL_COUNTS of the window's low PDC plateau, taken as the
# REST_QUANTILE-th percentile rather than the minimum because the PDC undershoots rest by up
# to ~8 counts for a moment after each release.
REST_WINDOW_S = 15.0
REST_STEP_S = 0.5
REST_QUANTILE = 5.0
REST_TOL_COUNTS = 5.0

# In contact: PDC at least 50 counts (1.8 kPa) over rest, ~5x the no-contact excursions
# (noise +-1, release undershoot ~8), and some electrode below rest (non-zero Eq. 5 force).
CONTACT_RISE_COUNTS = 50.0

# Sign of z_dir relative to the estimate, determined once from the data (see
# test_z_dir_sign_convention): z_dir points the same way as the force the fingertip exerts,
# i.e. out of the pad into the surface. A wrong sign is a reflection, which no rotation can
# absorb since the directions span 3-D: fitting -z_dir leaves about twice the residual.
Z_DIR_SIGN = 1.0

MAX_MEDIAN_ERROR_DEG = 12.0


@dataclass(frozen=True)
class Contacts:
    """In-contact samples of one file."""

    name: str
    estimate: NDArray[np.float64]  # (m, 3) unit Eq. 5 direction, BioTAC frame
    z_dir: NDArray[np.float64]  # (m, 3) unit surface normal, motion-capture hand frame


def resting_levels(log: FingerLog) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Per-sample no-contact levels ``(pdc (n,), electrodes (n, 19))``, from this file alone."""
    centres = np.arange(log.t_s[0], log.t_s[-1] + REST_STEP_S, REST_STEP_S)
    channels = np.column_stack([log.pdc, log.electrodes])
    rest = np.full((len(centres), channels.shape[1]), np.nan)
    for k, c in enumerate(centres):
        window = channels[np.abs(log.t_s - c) <= REST_WINDOW_S / 2]
        pdc = window[:, 0]
        free = np.abs(pdc - np.percentile(pdc, REST_QUANTILE)) <= REST_TOL_COUNTS
        if free.any():
            rest[k] = np.median(window[free], axis=0)
    ok = ~np.isnan(rest[:, 0])
    assert ok.mean() > 0.9, "too few windows with contact-free samples"
    at_t = np.column_stack([np.interp(log.t_s, centres[ok], r) for r in rest[ok].T])
    return at_t[:, 0], at_t[:, 1:]


def _unit(v: NDArray[np.float64]) -> NDArray[np.float64]:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


@cache
def contacts(path: Path) -> Contacts:
    log = load_log(path)
    rest_pdc, rest_electrodes = resting_levels(log)
    force = estimate_force(log.electrodes, log.pdc, rest_electrodes, rest_pdc)
    norm = np.linalg.norm(force, axis=1)
    touching = (log.pdc - rest_pdc > CONTACT_RISE_COUNTS) & (norm > 0)
    return Contacts(path.name, _unit(force[touching]), _unit(log.z_dir[touching]))


def fit_rotation(c: Contacts, sign: float = Z_DIR_SIGN) -> Rotation:
    """Rotation ``R`` with ``estimate ~ R (sign z_dir)``: motion-capture hand frame -> BioTAC."""
    rotation, _ = Rotation.align_vectors(c.estimate, sign * c.z_dir)
    return rotation


def angular_errors_deg(
    c: Contacts, rotation: Rotation, sign: float = Z_DIR_SIGN
) -> NDArray[np.float64]:
    predicted = rotation.apply(sign * c.z_dir)
    cos = np.clip(np.sum(predicted * c.estimate, axis=1), -1.0, 1.0)
    return np.degrees(np.arccos(cos))


@pytest.fixture(scope="module")
def log_paths() -> tuple[Path, Path]:
    if not DATA_DIR.is_dir():
        pytest.skip(f"../shared/data/real/robotic_finger not found: {DATA_DIR}")
    paths = sorted(DATA_DIR.glob("biochip_listener_*.log"))
    if len(paths) < 2:
        pytest.skip(f"../shared/data/real/robotic_finger not found: need 2 logs in {DATA_DIR}")
    return paths[0], paths[1]


def test_parser_keeps_padded_numbers_and_drops_partial_and_repeated_blocks() -> None:
    block = (
        "[rosout][INFO] 2019-10-16 18:16:04,{ms}: \n"
        "pdc: \n2412\nelectrode: \n(" + ", ".join(["3000"] * 19) + ")\n"
        "z_dir: \n[[-0.00445487]\n [ 0.0304494 ]\n [ 9.9952638e-01]]\n"
    )
    text = (
        "[rospy.init][INFO] 2019-10-16 18:16:04,113: registered with master\n"
        + block.format(ms="238")
        + block.format(ms="238")  # exact repeat
        + "[rosout][INFO] 2019-10-16 18:16:04,248: \npdc: \n2411\nelectrode: \n(1, 2)\n"
        + "[rospy.internal][INFO] 2019-10-16 18:16:04,250: topic[/rosout] adding connection\n"
        + block.format(ms="258")
        + "[rosout][INFO] 2019-10-16 18:16:04,268: \npdc: \n2411\nelectrode: \n("  # cut off
    )
    log = parse_text(text)
    assert (log.n_records, log.n_partial, log.n_repeats, len(log)) == (5, 2, 1, 2)
    np.testing.assert_allclose(log.t_s, [0.0, 0.02], atol=1e-6)
    np.testing.assert_allclose(log.z_dir[0], [-0.00445487, 0.0304494, 0.99952638])
    assert log.electrodes.shape == (2, 19)


def test_logs_parse_completely(log_paths: tuple[Path, Path]) -> None:
    for path in log_paths:
        text = path.read_text(encoding="utf-8", errors="replace")
        log = parse_text(text)
        dt_ms = 1e3 * np.median(np.diff(log.t_s))
        print(
            f"\n{path.name}: {len(log)} samples of {log.n_records} records "
            f"({log.n_partial} partial, {log.n_repeats} repeats), {log.t_s[-1]:.1f} s, "
            f"median spacing {dt_ms:.0f} ms, PDC {log.pdc.min():.0f}..{log.pdc.max():.0f}"
        )
        # Every "electrode:" block is a whole, distinct sample: none is discarded.
        assert len(log) == text.count("\nelectrode:") == log.n_records
        assert np.all(np.diff(log.t_s) >= 0)
        np.testing.assert_allclose(np.linalg.norm(log.z_dir, axis=1), 1.0, atol=1e-6)


def test_z_dir_sign_convention(log_paths: tuple[Path, Path]) -> None:
    for path in log_paths:
        c = contacts(path)
        kept = np.median(angular_errors_deg(c, fit_rotation(c, Z_DIR_SIGN), Z_DIR_SIGN))
        flipped = np.median(angular_errors_deg(c, fit_rotation(c, -Z_DIR_SIGN), -Z_DIR_SIGN))
        rotvec = fit_rotation(c).as_rotvec(degrees=True)
        print(
            f"\n{path.name}: fit residual median {kept:.1f} deg with z_dir sign "
            f"{Z_DIR_SIGN:+.0f}, {flipped:.1f} deg flipped; rotation vector {rotvec.round(1)} deg"
        )
        assert kept < 0.75 * flipped


@pytest.mark.parametrize(("fit", "test"), [(0, 1), (1, 0)], ids=["fit-A-test-B", "fit-B-test-A"])
def test_held_out_contact_direction_error(
    log_paths: tuple[Path, Path], fit: int, test: int
) -> None:
    train, held_out = contacts(log_paths[fit]), contacts(log_paths[test])
    rotation = fit_rotation(train)
    train_err = angular_errors_deg(train, rotation)
    err = angular_errors_deg(held_out, rotation)
    median, p90 = np.median(err), np.percentile(err, 90)
    print(
        f"\nfit on {train.name} ({len(train_err)} contacts, median {np.median(train_err):.1f} deg)"
        f"\ntest on {held_out.name}: {len(err)} contacts, median {median:.1f} deg, "
        f"p90 {p90:.1f} deg"
    )
    assert len(err) > 1000
    assert median < MAX_MEDIAN_ERROR_DEG
