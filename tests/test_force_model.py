"""The learnt 3-D fingertip force (letgo.core.force_model, letgo force ...), on synthetic data and
on the real BioTAC + force-sensor recordings of ../shared (skipped when absent)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from conftest import REAL_DATA
from letgo.cli import main
from letgo.core.biotac import ELECTRODE_POSITIONS_M
from letgo.core.force_model import (
    MIRROR_PERMUTATION,
    ForceModel,
    ForceModelError,
    Recording,
    frame_from_symmetry,
    linear_response,
)
from letgo.core.force_model import (
    SHIPPED_MODEL as SHIPPED,
)
from letgo.io.force_io import read_recording

FT = REAL_DATA / "biotac_ft"
needs_ft = pytest.mark.skipif(
    not (FT / "sensor1.csv").exists(), reason=f"real BioTAC force data not found at {FT}"
)


def _rot(angle_deg: float) -> np.ndarray:
    a = math.radians(angle_deg)
    return np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])


def _synthetic(angle_deg: float, n: int = 4000, seed: int = 0) -> Recording:
    """A mirror-symmetric linear 'BioTAC' pressed and rubbed on a sensor turned by angle_deg.

    Drops: normal load under the pad; a force on the finger along +y_E drags the skin to +y,
    so electrodes at y > 0 drop (the physics letgo assumes); along +x_E likewise at x > 0.
    """
    rng = np.random.default_rng(seed)
    p = ELECTRODE_POSITIONS_M * 1e3
    f_on_finger = np.c_[rng.normal(0, 1.0, (n, 2)), rng.uniform(1.0, 8.0, n)]  # E axes
    drops = (
        f_on_finger[:, 2:3] * 60.0 * np.exp(-((p[:, 2] + 5.08) ** 2) / 4.0)
        + f_on_finger[:, 0:1] * 25.0 * p[:, 0] / 10.0
        + f_on_finger[:, 1:2] * 40.0 * p[:, 1] / 5.0
    )
    # Sensor axes: z_S = -z_E, turned about it by angle_deg. f_S is the force on the BioTAC.
    s_r_e = _rot(angle_deg) @ np.diag([1.0, -1.0, -1.0])
    rest = 2500.0 + rng.normal(0, 300, 19)
    return Recording(
        electrodes_counts=rest - drops + rng.normal(0, 3.0, drops.shape),
        force_N=f_on_finger @ s_r_e.T,
        rest_counts=rest + rng.normal(0, 3.0, (200, 19)),
        name=f"synthetic {angle_deg}",
    )


def test_mirror_permutation_is_the_electrode_tables_mirror() -> None:
    p = ELECTRODE_POSITIONS_M
    mirrored = p[MIRROR_PERMUTATION] * np.array([1.0, -1.0, 1.0])
    assert np.allclose(mirrored, p, atol=2e-4)  # the table mirrors to within 0.1 mm


@pytest.mark.parametrize("angle_deg", [0.0, 37.0, 120.0, 250.0])
def test_the_frame_about_the_normal_is_recovered_from_the_electrode_geometry(angle_deg) -> None:
    rec = _synthetic(angle_deg)
    e_r_s = frame_from_symmetry(rec.drops(), rec.force_N)
    truth = (_rot(angle_deg) @ np.diag([1.0, -1.0, -1.0])).T
    assert np.degrees(np.arccos(np.clip((np.trace(e_r_s @ truth.T) - 1) / 2, -1, 1))) < 2.0


def test_fit_recovers_forces_on_two_sensors_at_their_own_angles() -> None:
    model = ForceModel.fit([_synthetic(10.0, seed=1), _synthetic(200.0, seed=2)])
    test = _synthetic(75.0, n=1000, seed=3)
    f_E = model.predict_E(test.electrodes_counts, test.rest_counts.mean(axis=0))
    # In E (z_E = -z_S, the axes the geometry gives), with letgo's sign: -(force on finger).
    f_on_finger_E = test.force_N @ (_rot(75.0) @ np.diag([1.0, -1.0, -1.0]))
    assert np.sqrt(np.mean((f_E + f_on_finger_E) ** 2)) < 0.1


def test_one_frame_path_equals_the_vectorised_one_and_save_load_round_trips(tmp_path) -> None:
    model = ForceModel.fit([_synthetic(30.0)])
    rec = _synthetic(30.0, n=3, seed=5)
    rest = np.tile(rec.rest_counts.mean(axis=0), (3, 1))
    np.testing.assert_allclose(
        model.frame_force_E(rec.electrodes_counts, rest),
        model.predict_E(rec.electrodes_counts, rest),
        rtol=1e-12,
        atol=1e-12,
    )
    model.save(tmp_path / "m.json")
    again = ForceModel.load(tmp_path / "m.json")
    np.testing.assert_array_equal(again.weights, model.weights)
    np.testing.assert_array_equal(again.sensor_R_E, model.sensor_R_E)


def test_a_corrupt_model_file_is_refused(tmp_path) -> None:
    path = tmp_path / "m.json"
    model = ForceModel.fit([_synthetic(30.0)])
    data = model.to_json()
    for bad in ("{not json", json.dumps({"format": "other"})):
        path.write_text(bad)
        with pytest.raises(ForceModelError):
            ForceModel.load(path)
    data["weights"][3][1] = float("nan")
    path.write_text(json.dumps(data))
    with pytest.raises(ForceModelError, match="finite"):
        ForceModel.load(path)
    data = model.to_json()
    data["sensor_R_E"] = [[2, 0, 0], [0, 1, 0], [0, 0, 1]]
    path.write_text(json.dumps(data))
    with pytest.raises(ForceModelError, match="rotation"):
        ForceModel.load(path)


# -- real data ------------------------------------------------------------------------------


def _slice(rec: Recording, start: float, stop: float) -> Recording:
    n = len(rec.force_N)
    return rec.rows(int(start * n), int(stop * n))


@pytest.fixture(scope="module")
def sensors() -> dict[int, Recording]:
    if not (FT / "sensor1.csv").exists():
        pytest.skip(f"real BioTAC force data not found at {FT}")
    return {k: read_recording(FT / f"sensor{k}.csv", FT / f"sensor{k}_rest.csv") for k in (1, 2)}


@needs_ft
def test_real_sensor_across_time(sensors) -> None:
    """Fit on the first 70 % of sensor 1, score on its last 30 % (measured 0.27 / 0.40 N /
    4.0 deg; the tared linear map of the data README: 0.13 / 0.40 / 4.5)."""
    model = ForceModel.fit([_slice(sensors[1], 0.0, 0.7)])
    s = model.score(_slice(sensors[1], 0.7, 1.0))
    assert s["normal_rmse_N"] < 0.35
    assert s["shear_rmse_N"] < 0.5
    assert s["direction_median_deg"] < 5.0


@needs_ft
def test_real_sensor_across_sensors_and_calibration(sensors) -> None:
    """Fit on sensor 2, score on sensor 1, which it never saw (measured 0.38 / 0.56 N /
    6.3 deg; tared linear 0.38 / 0.64 / 7.4); 3,000 rows of sensor 1 calibrate it (last 30 %:
    0.36 / 0.41 / 5.3 -> 0.30 / 0.38 / 4.2)."""
    model = ForceModel.fit([sensors[2]])
    s = model.score(sensors[1])
    assert s["normal_rmse_N"] < 0.5
    assert s["shear_rmse_N"] < 0.65
    assert s["direction_median_deg"] < 7.0
    test = _slice(sensors[1], 0.7, 1.0)
    before = model.score(test)
    n = len(sensors[1].force_N)
    calibrated = model.calibrate([_slice(sensors[1], 0.0, 3000 / n)])
    after = calibrated.score(test)
    assert after["normal_rmse_N"] < before["normal_rmse_N"] - 0.03
    assert after["direction_median_deg"] < before["direction_median_deg"] - 0.5
    assert calibrated.meta["calibrated_on"][0]["rows"] == int(3000 / n * n)


@needs_ft
def test_both_sensors_get_consistent_frames(sensors) -> None:
    """Both BioTACs were held pad down, at about the same angle: the frames the electrode
    geometry gives them agree within a few degrees (a wrong half turn would be 180)."""
    r = [frame_from_symmetry(s.drops(), s.force_N) for s in sensors.values()]
    angle = np.degrees(np.arccos(np.clip((np.trace(r[0] @ r[1].T) - 1) / 2, -1, 1)))
    assert angle < 15.0


@needs_ft
def test_the_longitudinal_axis_obeys_the_skin_stretch_physics_it_was_not_fitted_on(sensors):
    """Symmetry, the lateral sign and right-handedness fix x_E; physics says a force on the
    finger towards its tip drags the skin onto the tip electrodes (E7-E10), which then drop.
    Measured: the response to it correlates with the electrodes' x by 0.88 and 0.75."""
    for s in sensors.values():
        d = s.drops()
        force_on_finger_E = s.force_N @ frame_from_symmetry(d, s.force_N).T
        g = linear_response(d, force_on_finger_E)
        assert np.corrcoef(g[0], ELECTRODE_POSITIONS_M[:, 0])[0, 1] > 0.6
        assert g[0][6:10].mean() > 50.0  # counts per newton, tip electrodes drop


# -- the command line -----------------------------------------------------------------------


def _write_csv(path: Path, header: list[str], rows: np.ndarray | list) -> Path:
    lines = [",".join(header)] + [",".join(str(v) for v in row) for row in rows]
    path.write_text("\n".join(lines) + "\n")
    return path


E = [f"e{i}" for i in range(1, 20)]


def test_force_fit_and_predict_commands(tmp_path, capsys) -> None:
    rec = _synthetic(40.0, n=2000)
    data = np.c_[rec.electrodes_counts.round(), rec.force_N]
    _write_csv(tmp_path / "d.csv", ["t", *E, "fx_N", "fy_N", "fz_N"], np.c_[np.arange(2000), data])
    _write_csv(tmp_path / "r.csv", E, rec.rest_counts.round())
    assert (
        main(["force", "fit", str(tmp_path / "d.csv"), "--rest", str(tmp_path / "r.csv"),
              "--out", str(tmp_path / "m.json")])
        == 0
    )  # fmt: skip
    args = ["force", "predict", "--model", str(tmp_path / "m.json"), "--rest"]
    assert main([*args, str(tmp_path / "r.csv"), str(tmp_path / "d.csv"), "--out",
                 str(tmp_path / "p.csv")]) == 0  # fmt: skip
    lines = (tmp_path / "p.csv").read_text().splitlines()
    assert lines[0] == "fx_N,fy_N,fz_N" and len(lines) == 2001
    pred = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
    # Same sensor, same axes: the prediction compares directly with the force sensor.
    assert np.sqrt(np.mean((pred - rec.force_N) ** 2)) < 0.15
    # --init calibrates the fitted model on the same layout.
    init = ["force", "fit", "--init", str(tmp_path / "m.json"), str(tmp_path / "d.csv")]
    assert main([*init, "--rest", str(tmp_path / "r.csv"), "--out", str(tmp_path / "m2.json")]) == 0
    assert "calibrated_on" in json.loads((tmp_path / "m2.json").read_text())["meta"]


@pytest.mark.parametrize(
    ("case", "expect"),
    [
        ("missing", "line 1: missing column(s) e7"),
        ("text", "line 3: column e2: not a number: 'abc'"),
        ("nan", "line 2: column e5: nan"),
        ("restcols", "r.csv: line 1: 20 columns, expected exactly 19"),
    ],
)
def test_force_commands_refuse_bad_input_in_one_line(tmp_path, capsys, case, expect) -> None:
    rows = [[2500 + i for i in range(19)] for _ in range(3)]
    header = list(E)
    rest_header = list(E)
    if case == "missing":
        header.remove("e7")
        rows = [r[:18] for r in rows]
    elif case == "text":
        rows[1][1] = "abc"
    elif case == "nan":
        rows[0][4] = "nan"
    else:
        rest_header = [*E, "pdc"]
    _write_csv(tmp_path / "d.csv", header, rows)
    rest_rows = [[2500 + i for i in range(len(rest_header))]]
    _write_csv(tmp_path / "r.csv", rest_header, rest_rows)
    model = ForceModel.fit([_synthetic(0.0, n=200)])
    model.save(tmp_path / "m.json")
    code = main(["force", "predict", "--model", str(tmp_path / "m.json"), "--rest",
                 str(tmp_path / "r.csv"), str(tmp_path / "d.csv"), "--out",
                 str(tmp_path / "p.csv")])  # fmt: skip
    err = capsys.readouterr().err
    assert code == 2
    assert expect in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_force_report_runs_on_two_sensors(tmp_path) -> None:
    for k, angle in ((1, 20.0), (2, 110.0)):
        rec = _synthetic(angle, n=3200, seed=k)
        _write_csv(tmp_path / f"sensor{k}.csv", [*E, "fx_N", "fy_N", "fz_N"],
                   np.c_[rec.electrodes_counts.round(), rec.force_N])  # fmt: skip
        _write_csv(tmp_path / f"sensor{k}_rest.csv", E, rec.rest_counts.round())
    assert main(["force", "report", str(tmp_path), "--out", str(tmp_path / "out")]) == 0
    report = json.loads((tmp_path / "out" / "report.json").read_text())
    letgo_cross = report["sensor"]["fit 1, test 2"]["letgo"]
    assert letgo_cross["shear_rmse_N"] < 0.2  # two ideal sensors: it carries across
    eq5 = report["sensor"]["fit 1, test 2"]["Eq. 5 direction"]
    assert eq5["direction_median_deg"] > letgo_cross["direction_median_deg"]
    assert (tmp_path / "out" / "fig_errors.png").stat().st_size > 10_000


def test_the_controller_runs_on_the_shipped_learnt_force() -> None:
    from conftest import grasp_frames, rest_frames
    from letgo.core.controller import ControllerConfig, HandoverController
    from letgo.core.force_model import SHIPPED_MODEL

    model = ForceModel.load(SHIPPED_MODEL)
    assert len(model.meta["fitted_on"]) == 2
    ctl = HandoverController(config=ControllerConfig(force_estimator="learnt"))
    rng = np.random.default_rng(0)
    rest = ctl.tare(rest_frames(0.0, 1.0, rng))
    # At the tare the learnt force is exactly zero (no intercept).
    zero = model.frame_force_E(rest.electrodes_counts, rest.electrodes_counts)
    assert np.array_equal(zero, np.zeros((3, 3)))
    ctl.calibrate(grasp_frames(1.0, 5.0, rng))
    for frame in grasp_frames(6.0, 0.5, rng):
        r = ctl.step(frame)
        assert r.fault is None and not r.released
    with pytest.raises(ForceModelError):
        missing = ControllerConfig(force_estimator="learnt", force_model_path="/nonexistent")
        HandoverController(config=missing)
    with pytest.raises(ValueError, match="force_estimator"):
        ControllerConfig(force_estimator="magic")


def _in_frame(rec: Recording, angle_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """The synthetic recording's drops and the force the finger exerts, in E."""
    s_r_e = _rot(angle_deg) @ np.diag([1.0, -1.0, -1.0])
    return rec.drops(), -(rec.force_N @ s_r_e)


def test_fit_in_frame_recovers_forces_known_in_the_fingertip_frame() -> None:
    d, f = _in_frame(_synthetic(0.0), 0.0)
    model = ForceModel.fit_in_frame(d, f, meta={"fitted_on": "synthetic"})
    test = _synthetic(0.0, n=500, seed=3)
    dt, ft = _in_frame(test, 0.0)
    err = features_of(model, dt) - ft
    assert np.sqrt((err**2).mean()) < 0.15  # N, on a sensor of 3-count noise
    assert model.meta["rows"] == len(d) and model.meta["fitted_on"] == "synthetic"
    with pytest.raises(ForceModelError):
        ForceModel.fit_in_frame(d[:5], f[:5])
    with pytest.raises(ForceModelError):
        ForceModel.fit_in_frame(d * np.nan, f)


def features_of(model: ForceModel, drops: np.ndarray) -> np.ndarray:
    return model.predict_E(-drops, np.zeros(19))


def test_one_model_per_finger_round_trips_and_runs_in_the_controller(tmp_path) -> None:
    from conftest import grasp_frames, rest_frames
    from letgo.core.controller import ControllerConfig, HandoverController
    from letgo.core.force_model import FingertipForceModels, load_force_models

    models = []
    for k, angle in enumerate((0.0, 10.0, -10.0)):  # three sensors, each its own fit
        d, f = _in_frame(_synthetic(angle, seed=k), angle)
        models.append(ForceModel.fit_in_frame(d, f))
    per = FingertipForceModels(tuple(models))
    path = tmp_path / "fingers.json"
    per.save(path)
    again = load_force_models(path)
    assert isinstance(again, FingertipForceModels)
    rec = _synthetic(0.0, n=3, seed=9)
    rest = np.tile(rec.rest_counts.mean(axis=0), (3, 1))
    want = np.array([m.frame_force_E(rec.electrodes_counts, rest)[j] for j, m in enumerate(models)])
    np.testing.assert_allclose(again.frame_force_E(rec.electrodes_counts, rest), want, atol=1e-12)
    assert isinstance(load_force_models(SHIPPED), ForceModel)  # one model for all fingers
    data = per.to_json()
    del data["fingers"]["MF"]
    path.write_text(json.dumps(data))
    with pytest.raises(ForceModelError, match="one model for each"):
        load_force_models(path)
    with pytest.raises(ForceModelError):
        FingertipForceModels(tuple(models[:2]))
    per.save(path)
    ctl = HandoverController(config=ControllerConfig(force_estimator="learnt",
                                                     force_model_path=str(path)))  # fmt: skip
    rng = np.random.default_rng(0)
    ctl.tare(rest_frames(0.0, 1.0, rng))
    ctl.calibrate(grasp_frames(1.0, 5.0, rng))
    for frame in grasp_frames(6.0, 0.3, rng):
        r = ctl.step(frame)
        assert r.fault is None and not r.released
