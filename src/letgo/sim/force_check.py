r"""The BioTAC emulator against real force-sensor recordings, both ways (issue 12, item 5).

Emulated presses and rubs are sampled like the real recordings of ``biotac_ft`` (a hand-held
BioTAC pressed pad down on a round probe on a force sensor, ``docs/force/emulator.md``), turned
into raw electrodes by :class:`~letgo.sim.biotac_emulator.BiotacEmulator` from the contact
physics alone, and packed as :class:`~letgo.core.force_model.Recording` s in the real data's
convention (the force on the BioTAC, in a force sensor's axes). Then:

* **emulated -> real**: a :class:`~letgo.core.force_model.ForceModel` fitted only on emulated
  sensors, scored on each real sensor;
* **real -> emulated**: the model fitted on the real sensors, scored on each emulated sensor;

both with :func:`~letgo.core.force_model.rotation_aligned_errors` (one rotation per recording), and
compared with the real-to-real cross-sensor error of the same fit.

Sampling (all in the fingertip frame ``E``; :func:`sample_contacts`):

* contact point on the core's pad between E17 and E10 (``x = -2.4 mm``), spread 0.1 mm along the
  finger and 2.7 degrees about its axis (fitted with the physics; wider spreads make a model
  fitted on emulated frames brittle, ``docs/force/emulator.md``); the contact normal is the
  core's surface normal there (the common normal of a round probe and the fingertip);
* normal force mostly 3-7 N with a tail over 0.5-10 N (the real rows: 0.6-10.5 N, means
  4.1 and 5.2 N); shear a 2-D Gaussian in the tangent plane, at most 4 N and at most 0.8 of the
  normal force (the real rows: up to 3.7 N, 74-86 % above 0.5 N);
* each emulated sensor is one recording, its own seed (rest levels, gains), its own angle of
  the force sensor about the pad normal, and 300 no-contact frames as its tare.

Sign: the emulator takes the force of the object **on the skin** split into ``normal_force_n``
(along ``-normal``) and ``tangential_force_n``; the force on the BioTAC is then
``f_on = -F_n n + F_t`` and the force the finger exerts (``ForceModel.predict_E``) is
``-f_on``. The force sensor reports ``f_on`` in its axes, ``{}^S R_E f_on`` with
``{}^S R_E = R_z(theta) diag(1, -1, -1)`` (its ``z`` down into the sensor, ``-z_E``).
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from letgo.core.force_model import ForceModel, Recording, linear_response
from letgo.io.force_io import read_recording
from letgo.sim.biotac_emulator import CORE_RADIUS_M, BiotacEmulator, BiotacEmulatorParams

REAL_TO_REAL = {
    "1->2": {"normal_rmse_N": 0.47, "shear_rmse_N": 0.69, "direction_median_deg": 4.8},
    "2->1": {"normal_rmse_N": 0.38, "shear_rmse_N": 0.56, "direction_median_deg": 6.3},
}
"""The real-to-real cross-sensor error of ``ForceModel.fit`` (``docs/force/README.md``)."""
TARGET_FACTOR = 1.5
"""Each way should be within this factor of the real-to-real figure."""
SCORES = ("normal_rmse_N", "shear_rmse_N", "direction_median_deg")


@dataclass(frozen=True)
class Sampling:
    """How emulated presses and rubs are drawn (units in the names; module docstring)."""

    centre_x_m: float = -2.4e-3
    """Mean contact position along the finger (m): between E17 (-2.8 mm) and E10 (1.3 mm)."""
    spread_x_m: float = 0.1e-3
    """Standard deviation of the contact position along the finger (m)."""
    spread_angle_deg: float = 2.7
    """Standard deviation of the contact's angle about the finger axis from the pad (deg)."""
    recording_spread_x_m: float = 0.0
    """Standard deviation of a recording's own mean contact position along the finger (m):
    each hand-held recording presses its own spot."""
    recording_spread_angle_deg: float = 0.0
    """Standard deviation of a recording's own mean contact angle about the finger axis
    (deg); the force sensor's ``z`` is that spot's normal."""
    normal_mean_n: float = 4.7
    normal_std_n: float = 1.3
    normal_tail_fraction: float = 0.2
    """Fraction of presses drawn uniformly over ``normal_range_n`` instead."""
    normal_range_n: tuple[float, float] = (0.5, 10.0)
    shear_std_n: tuple[float, float] = (1.0, 0.75)
    """Standard deviation of the shear along the finger and across it (N)."""
    shear_max_n: float = 4.0
    friction: float = 0.8
    """The shear never exceeds this times the normal force."""
    rest_frames: int = 300


def _pad_frame(x_m: NDArray[np.float64], angle_rad: NDArray[np.float64]):
    """Core surface points, outward normals and the tangent along the finger at position
    ``x`` along the finger and ``angle`` about its axis from the pad (cylinder for ``x <= 0``,
    hemisphere for ``x > 0``)."""
    tilt = np.arcsin(np.clip(np.maximum(x_m, 0.0) / CORE_RADIUS_M, 0.0, 1.0))
    ca, sa = np.cos(angle_rad), np.sin(angle_rad)
    normal = np.c_[np.sin(tilt), -np.cos(tilt) * sa, -np.cos(tilt) * ca]
    point = np.where((x_m > 0)[:, None], CORE_RADIUS_M * normal, 0.0)
    flat = x_m <= 0
    point[flat] = np.c_[x_m, CORE_RADIUS_M * normal[:, 1:]][flat]
    t1 = np.c_[np.cos(tilt), np.sin(tilt) * sa, np.sin(tilt) * ca]
    return point, normal, t1


BIOTAC_FT_REST = {
    "electrode_rest_mean_range_counts": (2800.0, 2900.0),
    "electrode_rest_spread_counts": 330.0,
}
"""Rest levels of the two ``biotac_ft`` sensors (means 2850 and 2873, spread 319-338 counts):
the sensors being emulated, not physics."""

BIOTAC_FT_PHYSICS: dict[str, float] = {
    "deformation_sigma_m": 4.9e-3,
    "indentation_ref_m": 3.3e-3,
    "indentation_exponent": 0.5,
    "bulge_gain_m": 1.18e-3,
    "shear_gain_m_per_n": 0.95e-3,
    "sleeve_gain_m_per_n": 1.33e-3,
    "sleeve_sigma_m": 25e-3,
    "pressure_shift_m_per_n": 0.24e-3,
    "inflation_m": 1.29e-3,
    "inflation_force_n": 0.57,
    "tension_m_per_n": 0.018e-3,
}
"""The emulator's physics fitted to the real ``biotac_ft`` sensors (``docs/force/emulator.md``)."""

BIOTAC_FT_PARAMS = BiotacEmulatorParams(**BIOTAC_FT_REST, **BIOTAC_FT_PHYSICS)  # type: ignore[arg-type]
"""The emulator as fitted to the real ``biotac_ft`` sensors: their rest levels and physics."""


def sample_contacts(
    n: int,
    rng: np.random.Generator,
    sampling: Sampling = Sampling(),
    centre_x_m: float | None = None,
    centre_angle_rad: float = 0.0,
):
    """``n`` pad contacts: ``(points (n,3) m, normals (n,3) out of the finger, F_n (n,) N,
    F_t (n,3) N on the skin)``, all in ``E``, about ``(centre_x_m, centre_angle_rad)``
    (default: the sampling's centre on the pad's midline)."""
    s = sampling
    cx = s.centre_x_m if centre_x_m is None else centre_x_m
    x = np.clip(rng.normal(cx, s.spread_x_m, n), -8e-3, 3.5e-3)
    ang = centre_angle_rad + np.radians(rng.normal(0.0, s.spread_angle_deg, n))
    point, normal, t1 = _pad_frame(x, ang)
    tail = rng.random(n) < s.normal_tail_fraction
    fn = np.where(
        tail,
        rng.uniform(*s.normal_range_n, n),
        np.clip(rng.normal(s.normal_mean_n, s.normal_std_n, n), *s.normal_range_n),
    )
    # Tangent basis: t1 along the finger (x), t2 across it, both perpendicular to the normal.
    t2 = np.cross(normal, t1)
    a, b = rng.normal(0.0, s.shear_std_n[0], n), rng.normal(0.0, s.shear_std_n[1], n)
    mag = np.hypot(a, b)
    cap = np.minimum(s.shear_max_n, s.friction * fn)
    scale = np.where(mag > cap, cap / np.maximum(mag, 1e-12), 1.0)
    ft = (a * scale)[:, None] * t1 + (b * scale)[:, None] * t2
    return point, normal, fn, ft


def sensor_R_E(
    angle_rad: float, centre_x_m: float = 0.0, centre_angle_rad: float = 0.0
) -> NDArray[np.float64]:
    """``{}^S R_E``: a force sensor pressed by the spot ``(centre_x_m, centre_angle_rad)``
    of the core (its ``z`` down along that spot's normal, into the sensor), turned by
    ``angle_rad`` about it. The pad's midline at ``x <= 0`` gives ``z_S = -z_E``."""
    _, n, t1 = (a[0] for a in _pad_frame(np.array([centre_x_m]), np.array([centre_angle_rad])))
    spot = np.array([t1, np.cross(t1, n), -n])  # rows: n -> (0, 0, -1), t1 -> x
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return rz @ np.diag([1.0, -1.0, -1.0]) @ spot


def recording_frames(
    n_sensors: int, seed: int, sampling: Sampling = Sampling()
) -> list[tuple[float, float, float]]:
    """Per emulated recording: the force sensor's angle about the normal (rad), and the
    recording's own contact spot (``x`` in m, angle about the finger axis in rad)."""
    g = np.random.default_rng([seed, 13])
    angle = g.uniform(0.0, 2.0 * math.pi, n_sensors)
    x = sampling.centre_x_m + sampling.recording_spread_x_m * g.standard_normal(n_sensors)
    spot = np.radians(sampling.recording_spread_angle_deg) * g.standard_normal(n_sensors)
    return [(float(a), float(b), float(c)) for a, b, c in zip(angle, x, spot, strict=True)]


def emulated_recordings(
    n_sensors: int = 3,
    n_frames: int = 3000,
    seed: int = 0,
    params: BiotacEmulatorParams | None = None,
    sampling: Sampling = Sampling(),
) -> list[Recording]:
    """One :class:`Recording` per emulated sensor (module docstring), 100 Hz frames.

    ``force_N`` is the force on the BioTAC in that recording's force-sensor axes, as in the
    real files; the force the finger exerts in ``E`` is ``-force_N @ sensor_R_E(*frame)``
    with ``frame`` the recording's entry of :func:`recording_frames`.
    """
    rng = np.random.default_rng([seed, 12])
    emu = BiotacEmulator(n_sensors, params, seed=seed)
    k = n_sensors
    rest = np.array(
        [emu.emulate([None] * k, t_s=0.01 * i)[0] for i in range(sampling.rest_frames)]
    )  # (m, k, 19)
    frames_ = recording_frames(k, seed, sampling)
    drawn = [sample_contacts(n_frames, rng, sampling, x, a) for _, x, a in frames_]
    pts, nrm, fn, ft = (np.stack([d[i] for d in drawn], axis=1) for i in range(4))
    t0 = 0.01 * sampling.rest_frames
    frames = np.array(
        [
            emu.emulate_arrays(pts[i], nrm[i], fn[i], ft[i], t_s=t0 + 0.01 * i)[0]
            for i in range(n_frames)
        ]
    )  # (n, k, 19)
    f_on = -fn[..., None] * nrm + ft  # force of the object on the BioTAC, E
    return [
        Recording(
            electrodes_counts=frames[:, j].astype(np.float64),
            force_N=f_on[:, j] @ sensor_R_E(*frames_[j]).T,
            rest_counts=rest[:, j].astype(np.float64),
            name=f"emulated sensor {j} (seed {seed})",
        )
        for j in range(k)
    ]


def real_recordings(data_dir: str | Path, step: int = 1) -> list[Recording]:
    """Real sensors 1 and 2 of ``biotac_ft`` (every ``step``-th row)."""
    d = Path(data_dir)
    out = []
    for k in (1, 2):
        r = read_recording(d / f"sensor{k}.csv", d / f"sensor{k}_rest.csv")
        out.append(
            replace(r, electrodes_counts=r.electrodes_counts[::step], force_N=r.force_N[::step])
        )
    return out


def _scores(model: ForceModel, recordings: Sequence[Recording]) -> dict[str, dict[str, float]]:
    return {r.name: {k: v for k, v in model.score(r).items() if k in SCORES} for r in recordings}


def _worst(scores: dict[str, dict[str, float]]) -> dict[str, float]:
    return {k: max(s[k] for s in scores.values()) for k in SCORES}


def targets() -> dict[str, float]:
    """``TARGET_FACTOR`` times the real-to-real figure (mean of both directions), per score:
    0.64 N normal, 0.94 N shear, 8.3 degrees."""
    return {
        k: TARGET_FACTOR * float(np.mean([v[k] for v in REAL_TO_REAL.values()])) for k in SCORES
    }


def sensitivity(recording: Recording, E_R_S: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(4, 19)``: least-squares drop (counts) per newton of the force the finger exerts
    along ``x_E, y_E, z_E``, then the drop at zero force. ``E_R_S`` turns the recording's
    sensor axes into ``E``."""
    return linear_response(recording.drops(), -(recording.force_N @ E_R_S.T))


def emulator_vs_real(
    data_dir: str | Path,
    params: BiotacEmulatorParams | None = None,
    *,
    n_sensors: int = 3,
    n_frames: int = 3000,
    seed: int = 0,
    real_step: int = 1,
    sampling: Sampling = Sampling(),
) -> dict[str, Any]:
    """Both ways (module docstring). Returns per-recording scores, the worst per way, the
    targets, and the linear sensitivities (real: each sensor in its fitted frame; emulated:
    in ``E``)."""
    real = real_recordings(data_dir, real_step)
    emu = emulated_recordings(n_sensors, n_frames, seed, params, sampling)
    frames = recording_frames(n_sensors, seed, sampling)
    emu_model = ForceModel.fit(emu)
    real_model = ForceModel.fit(real)
    e2r, r2e = _scores(emu_model, real), _scores(real_model, emu)
    sens_real = [
        sensitivity(r, np.array(fo["E_R_sensor"]))
        for r, fo in zip(real, real_model.meta["fitted_on"], strict=True)
    ]
    sens_emu = [sensitivity(r, sensor_R_E(*f).T) for r, f in zip(emu, frames, strict=True)]
    return {
        "emulated_to_real": e2r,
        "real_to_emulated": r2e,
        "worst": {"emulated_to_real": _worst(e2r), "real_to_emulated": _worst(r2e)},
        "targets": targets(),
        "real_to_real": REAL_TO_REAL,
        "sensitivity_real": np.mean(sens_real, axis=0),
        "sensitivity_emulated": np.mean(sens_emu, axis=0),
    }


def format_table(result: dict[str, Any]) -> str:
    """The measurement table as markdown."""
    lines = [
        "| way | scored on | normal RMSE (N) | shear RMSE (N) | median direction (deg) |",
        "|---|---|---|---|---|",
    ]
    for way, label in (
        ("emulated_to_real", "emulated -> real"),
        ("real_to_emulated", "real -> emulated"),
    ):
        for name, s in result[way].items():
            lines.append(
                f"| {label} | {name} | {s['normal_rmse_N']:.2f} | {s['shear_rmse_N']:.2f} | "
                f"{s['direction_median_deg']:.1f} |"
            )
    for name, s in result["real_to_real"].items():
        lines.append(
            f"| real -> real | {name} | {s['normal_rmse_N']:.2f} | {s['shear_rmse_N']:.2f} | "
            f"{s['direction_median_deg']:.1f} |"
        )
    t = result["targets"]
    lines.append(
        f"| target ({TARGET_FACTOR}x) | | {t['normal_rmse_N']:.2f} | {t['shear_rmse_N']:.2f} | "
        f"{t['direction_median_deg']:.1f} |"
    )
    return "\n".join(lines)


def format_sensitivity(result: dict[str, Any]) -> str:
    """Drop per newton of exerted force, real (mean of the sensors) against emulated."""
    names = [f"E{i}" for i in range(1, 20)]
    lines = ["| | " + " | ".join(names) + " |", "|---" * 20 + "|"]
    rows = ("f_x", "f_y", "f_z", "at 0 N")
    for src in ("real", "emulated"):
        g = result[f"sensitivity_{src}"]
        for label, row in zip(rows, g, strict=True):
            lines.append(f"| {src} {label} | " + " | ".join(f"{v:.0f}" for v in row) + " |")
    return "\n".join(lines)


EMULATORS = {
    "default": (BiotacEmulatorParams(**BIOTAC_FT_REST), "the simulator's default physics"),
    "biotac_ft": (BIOTAC_FT_PARAMS, "physics fitted to the biotac_ft sensors"),
}
"""The emulators the command compares (both with the ``biotac_ft`` sensors' rest levels)."""


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m letgo.sim.force_check", description=__doc__.split("\n")[0]
    )
    ap.add_argument("data_dir", help="the biotac_ft folder (sensor{1,2}.csv and _rest.csv)")
    ap.add_argument("--sensors", type=int, default=3, help="emulated sensors (default 3)")
    ap.add_argument("--frames", type=int, default=3000, help="frames per emulated sensor")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument(
        "--emulator",
        nargs="+",
        choices=sorted(EMULATORS),
        default=["default", "biotac_ft"],
        help="emulator parameter sets to compare (default: both)",
    )
    args = ap.parse_args(argv)
    if not (Path(args.data_dir) / "sensor1.csv").exists():
        print(f"{args.data_dir}: no sensor1.csv (the biotac_ft recordings)", file=sys.stderr)
        return 2
    for name in args.emulator:
        params, what = EMULATORS[name]
        result = emulator_vs_real(
            args.data_dir, params, n_sensors=args.sensors, n_frames=args.frames, seed=args.seed
        )
        print(f"## emulator {name!r} ({what})\n")
        print(format_table(result))
        print()
        print(format_sensitivity(result))
        print()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
