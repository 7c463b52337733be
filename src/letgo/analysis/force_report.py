"""``letgo force report DATA_DIR --out DIR``: the measurements of ``docs/force/README.md``.

Every figure is rotation-aligned (:func:`letgo.core.force_model.rotation_aligned_errors`): the
BioTACs were hand-held, so each test recording sits at its own fixed angle to the force
sensor, and one rotation per test recording is fitted before scoring.

Models compared, each fitted the same way on the same rows:

* ``letgo``: :class:`letgo.core.force_model.ForceModel` (linear and saturating features, mirror
  augmentation, per-recording frames);
* ``tared linear`` and ``tared quadratic``: least squares on ``e - \\bar e`` (and its
  products), the data README's reference;
* ``Eq. 5 direction``: the paper's contact direction (weighted electrode normals); the data
  has no PDC, so it has a direction but no magnitude and is scored on direction only.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from letgo.core import biotac
from letgo.core.force_model import ForceModel, Recording, rotation_aligned_errors, tare
from letgo.io.force_io import read_recording

CALIBRATION_ROWS = 3000
AUTHORS_CLAIM = {"normal_rmse_N": 0.1, "shear_rmse_N": 0.3}
"""The data's authors' own estimator (a Gaussian mixture regression per sensor), each on its
own sensor (data README)."""

Predictor = Callable[[Recording], NDArray[np.float64]]


def _predictor(model: ForceModel) -> Predictor:
    return lambda r: model.predict_sensor(r.electrodes_counts, tare(r.rest_counts))


def _quadratic_terms(x: NDArray[np.float64]) -> NDArray[np.float64]:
    iu = np.triu_indices(x.shape[1])
    return np.c_[x, (x[:, :, None] * x[:, None, :])[:, iu[0], iu[1]]]


def _tared_least_squares(quadratic: bool) -> Callable[[list[Recording]], Predictor]:
    def fit(train: list[Recording]) -> Predictor:
        def design(r: Recording) -> NDArray[np.float64]:
            x = (r.electrodes_counts - tare(r.rest_counts)) / 1000.0
            return np.c_[_quadratic_terms(x) if quadratic else x, np.ones(len(x))]

        x = np.concatenate([design(r) for r in train])
        y = np.concatenate([r.force_N for r in train])
        ridge = 1e-3 * len(x) if quadratic else 1e-9  # the quadratic map needs some to be stable
        w = np.linalg.solve(x.T @ x + ridge * np.eye(x.shape[1]), x.T @ y)
        return lambda r: design(r) @ w

    return fit


def _eq5_direction(train: list[Recording]) -> Predictor:
    del train  # nothing to fit: the table's electrode normals

    def predict(r: Recording) -> NDArray[np.float64]:
        lam = biotac.contact_weights(r.electrodes_counts, tare(r.rest_counts))
        return lam @ biotac.ELECTRODE_NORMALS  # direction only (no PDC in this data)

    return predict


BASELINES: dict[str, Callable[[list[Recording]], Predictor]] = {
    "tared linear": _tared_least_squares(False),
    "tared quadratic": _tared_least_squares(True),
    "Eq. 5 direction": _eq5_direction,
}


def _score(predict: Predictor, test: Recording) -> dict[str, float]:
    return rotation_aligned_errors(predict(test), test.force_N)


def _compared(letgo: ForceModel, train: Recording, test: Recording) -> dict[str, Any]:
    """letgo's model (fitted on ``train``) and each baseline fitted on ``train``, on ``test``."""
    return {"letgo": letgo.score(test)} | {
        m: _score(f([train]), test) for m, f in BASELINES.items()
    }


def measure(sensors: dict[int, Recording], whole: dict[int, ForceModel]) -> dict[str, Any]:
    """All of the report's numbers, as a JSON-able dict; ``whole``: letgo's model fitted on
    each whole sensor."""
    out: dict[str, Any] = {"time": {}, "sensor": {}, "calibration": {}}
    for k, rec in sensors.items():
        n = len(rec.force_N)
        train, test = rec.rows(0, int(0.7 * n)), rec.rows(int(0.7 * n), n)
        out["time"][f"sensor {k}"] = _compared(ForceModel.fit([train]), train, test)
    for k in sensors:
        for j in sensors:
            if j != k:
                out["sensor"][f"fit {k}, test {j}"] = _compared(whole[k], sensors[k], sensors[j])
    for k in sensors:
        for j in sensors:
            if j == k:
                continue
            target = sensors[j]
            n = len(target.force_N)
            test = target.rows(int(0.7 * n), n)
            prior = whole[k]
            calibrated = prior.calibrate([target.rows(0, CALIBRATION_ROWS)])
            scratch = ForceModel.fit([target.rows(0, CALIBRATION_ROWS)])
            out["calibration"][f"fit {k}, calibrate on {j}"] = {
                name: m.score(test)
                for name, m in (
                    ("no calibration", prior),
                    (f"calibrated ({CALIBRATION_ROWS} rows)", calibrated),
                    (f"fitted on the {CALIBRATION_ROWS} rows alone", scratch),
                )
            }
    return out


def _table(block: dict[str, dict[str, dict[str, float]]]) -> list[str]:
    lines = [
        "| test | model | normal RMSE (N) | shear RMSE (N) | fx / fy RMSE (N) "
        "| direction median (p90) |",
        "|---|---|---|---|---|---|",
    ]
    for test, models in block.items():
        for name, s in models.items():
            if name == "Eq. 5 direction":
                mag = "- | - | -"
            else:
                mag = (
                    f"{s['normal_rmse_N']:.2f} | {s['shear_rmse_N']:.2f} | "
                    f"{s['fx_rmse_N']:.2f} / {s['fy_rmse_N']:.2f}"
                )
            direction = f"{s['direction_median_deg']:.1f}° ({s['direction_p90_deg']:.1f}°)"
            lines.append(f"| {test} | {name} | {mag} | {direction} |")
    return lines


def _figure(
    results: dict[str, Any],
    sensors: dict[int, Recording],
    whole: dict[int, ForceModel],
    out: Path,
) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = ["letgo", "tared linear", "tared quadratic"]
    groups = {**results["time"], **results["sensor"]}
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for ax, (key, label) in zip(
        axes,
        [
            ("normal_rmse_N", "normal RMSE (N)"),
            ("shear_rmse_N", "shear RMSE (N)"),
            ("direction_median_deg", "median direction error (°)"),
        ],
        strict=True,
    ):
        x = np.arange(len(groups))
        models = [*names, "Eq. 5 direction"] if key == "direction_median_deg" else names
        width = 0.8 / len(models)
        for i, m in enumerate(models):
            ax.bar(x + i * width, [groups[g][m][key] for g in groups], width, label=m)
        ax.set_xticks(x + 0.4 - width / 2, [g.replace(", ", "\n") for g in groups], fontsize=8)
        ax.set_ylabel(label)
        ax.grid(axis="y", alpha=0.3)
    axes[0].axhline(AUTHORS_CLAIM["normal_rmse_N"], color="k", ls=":", lw=1)
    axes[1].axhline(AUTHORS_CLAIM["shear_rmse_N"], color="k", ls=":", lw=1)
    axes[2].legend(fontsize=8)
    fig.suptitle("rotation-aligned errors; dotted: the data authors' per-sensor claim")
    fig.tight_layout()
    fig.savefig(out / "fig_errors.png", dpi=110)
    plt.close(fig)

    # Cross-sensor prediction against truth over time, fit on 1, test on 2.
    k, j = sorted(sensors)[:2]
    pred = _predictor(whole[k])(sensors[j])
    truth = sensors[j].force_N
    from letgo.core.force_model import kabsch

    pred = pred @ kabsch(pred, truth).T
    fig, axes = plt.subplots(3, 1, figsize=(12, 6), sharex=True)
    s = slice(0, min(4000, len(truth)))
    for i, (ax, axis) in enumerate(zip(axes, "xyz", strict=True)):
        ax.plot(truth[s, i], "k", lw=1, label="force sensor")
        ax.plot(pred[s, i], "C0", lw=1, label=f"letgo, fitted on sensor {k} only")
        ax.set_ylabel(f"f{axis} (N)")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, loc="upper right")
    axes[-1].set_xlabel(f"sample of sensor {j} (about 100 Hz)")
    fig.tight_layout()
    fig.savefig(out / "fig_cross_sensor_trace.png", dpi=110)
    plt.close(fig)
    return ["fig_errors.png", "fig_cross_sensor_trace.png"]


def main(data_dir: str, out_dir: str) -> int:
    data = Path(data_dir)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    sensors = {
        k: read_recording(data / f"sensor{k}.csv", data / f"sensor{k}_rest.csv")
        for k in (1, 2, 3)
        if (data / f"sensor{k}.csv").exists()
    }
    if len(sensors) < 2:
        print(f"error: {data}: need sensor1.csv and sensor2.csv with their _rest.csv files")
        return 2
    whole = {k: ForceModel.fit([rec]) for k, rec in sensors.items()}  # used three times
    results = measure(sensors, whole)
    (out / "report.json").write_text(json.dumps(results, indent=1) + "\n")
    figures = _figure(results, sensors, whole, out)
    lines = [
        "| test | calibration | normal RMSE (N) | shear RMSE (N) | direction median (p90) |",
        "|---|---|---|---|---|",
    ]
    for test, rows in results["calibration"].items():
        for name, s in rows.items():
            lines.append(
                f"| {test} (last 30 %) | {name} | {s['normal_rmse_N']:.2f} | "
                f"{s['shear_rmse_N']:.2f} | {s['direction_median_deg']:.1f}° "
                f"({s['direction_p90_deg']:.1f}°) |"
            )
    tables = {
        "time": "\n".join(_table(results["time"])),
        "sensor": "\n".join(_table(results["sensor"])),
        "calibration": "\n".join(lines),
    }
    (out / "tables.md").write_text(
        "## Across time (fit on the first 70 %, test on the last 30 %)\n\n"
        + tables["time"]
        + "\n\n## Across sensors (fit on one whole sensor, test on the other)\n\n"
        + tables["sensor"]
        + "\n\n## Calibration of a sensor not fitted on\n\n"
        + tables["calibration"]
        + "\n"
    )
    print(f"force report: {out / 'tables.md'}, report.json, {', '.join(figures)}")
    return 0
