"""What the controller learns from resting data before a handover.

Two kinds of rest, because Eq. 4 and the rest of the algorithm need different ones:

* :class:`SensorRest` — the BioTACs' **no-contact** levels (electrodes and PDC). Eq. 4 is zero
  at these levels and ``|f| = P a`` measures the pressure *rise* over them. They must come from
  frames in which the fingertips touch nothing (the hand open, before the grasp); taken during
  a grasp, the contact itself would be tared away. The paper "calibrated the electrodes before
  the experiments" (Sect. 3).
* :class:`Calibration` — the **steady grasp** (Sect. 2.3-2.4: "before detecting any event we
  collect readings during 5 s"): reference forces for the effort law, resting force directions
  for the features, the load-force change covariance of Eq. 6 and the feature noise ``R`` of the
  Kalman filter.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from letgo.core.frames import N_ELECTRODES, N_FINGERS


class CalibrationError(ValueError):
    """Calibration data that cannot give a trustworthy calibration."""


@dataclass(frozen=True)
class SensorRest:
    """No-contact resting levels, raw counts: ``electrodes (3, 19)``, ``pdc (3,)``."""

    electrodes_counts: NDArray[np.float64]
    pdc_counts: NDArray[np.float64]

    def __post_init__(self) -> None:
        if np.shape(self.electrodes_counts) != (N_FINGERS, N_ELECTRODES):
            raise CalibrationError("rest electrodes must have shape (3, 19)")
        if np.shape(self.pdc_counts) != (N_FINGERS,):
            raise CalibrationError("rest PDC must have shape (3,)")
        if not (
            np.all(np.isfinite(self.electrodes_counts)) and np.all(np.isfinite(self.pdc_counts))
        ):
            raise CalibrationError("rest levels must be finite")

    def to_dict(self) -> dict[str, Any]:
        return {
            "electrodes_counts": np.asarray(self.electrodes_counts).tolist(),
            "pdc_counts": np.asarray(self.pdc_counts).tolist(),
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> SensorRest:
        return cls(np.asarray(d["electrodes_counts"], float), np.asarray(d["pdc_counts"], float))


@dataclass(frozen=True)
class Calibration:
    """The steady-grasp calibration.

    Attributes:
        sensor_rest: the no-contact levels the forces were computed with.
        reference_force_B_N: ``(3, 3)`` the stable-grasp wrench ``^B \\bar F_j`` per finger that
            the effort law's feed-forward holds (N, base frame): Eq. 1 from the efforts that held
            the grasp during calibration when they are known, else the estimated forces.
        estimated_force_B_N: ``(3, 3)`` mean *estimated* fingertip force per finger (base frame,
            Eq. 5 units): the resting value the feedback compares the estimates with.
        force_scale: ``(3,)`` ``|reference| / |estimated|`` per finger: newtons per unit of the
            estimate (1 when no efforts were given). Eq. 5's ``|f| = P a`` is not a calibrated
            force: on the simulated sensor it reads about a sixth of the true force.
        hold_residual_Nm: ``(15,)`` the hold efforts minus ``J^T reference`` at the calibrated
            configuration (zeros without hold efforts): a constant joint-space feed-forward.
        load_force_cov_N2: ``(3, 3)`` covariance of the estimated load force itself at rest
            (how far from rest the load may wander without anybody pulling).
        rest_force_E_N: ``(3, 3)`` mean fingertip force per finger, fingertip frame: the
            resting forces ``^E \\bar f_j`` of Sect. 2.4.
        rest_angles_rad: ``(3, 2)`` azimuth/elevation of ``rest_force_E_N`` (feature frame).
        load_change_cov_N2: ``(3, 3)`` covariance of ``<W^1> - <W^2>`` at rest (Eq. 6).
        feature_noise_cov_rad2: ``(6, 6)`` covariance of ``vartheta`` at rest: ``R``.
        feature_noise_covs: ``R`` of the Kalman filter of each feature set beyond the
            paper's (``load``: ``(3, 3)`` covariance at rest of the window-mean scaled load in
            N^2); empty in records written before it existed (records of the removed
            ``fingers`` set keep its key, unused).
        duration_s: length of the calibration data.
        n_frames: number of frames used.
        contact_opposition_deg: how far the thumb's contact normal is from opposing the
            fingers' (deg; NaN: not measured): the angle between ``-n_TH`` and ``n_FF + n_MF``,
            each ``n_j`` the mean Eq. 5 direction (the weighted electrode normals) of the
            calibration in the base frame. ``ControllerConfig.max_contact_opposition_deg``.
        scaled_to_newtons: whether ``force_scale`` came from known hold efforts (Eq. 1), so
            that scaled estimates are in newtons.
        grasp_centre_B_m: ``(3,)`` the mean of the three fingertip origins over the
            calibration (base frame, m, from the joint angles): the rest of the
            ``load_grasp`` feature set's grasp motion. NaN in records from before it.
    """

    sensor_rest: SensorRest
    reference_force_B_N: NDArray[np.float64]
    estimated_force_B_N: NDArray[np.float64]
    force_scale: NDArray[np.float64]
    hold_residual_Nm: NDArray[np.float64]
    load_force_cov_N2: NDArray[np.float64]
    rest_force_E_N: NDArray[np.float64]
    rest_angles_rad: NDArray[np.float64]
    load_change_cov_N2: NDArray[np.float64]
    feature_noise_cov_rad2: NDArray[np.float64]
    duration_s: float
    n_frames: int
    scaled_to_newtons: bool = False
    feature_noise_covs: dict[str, NDArray[np.float64]] = field(default_factory=dict)
    contact_opposition_deg: float = math.nan
    grasp_centre_B_m: NDArray[np.float64] = field(default_factory=lambda: np.full(3, math.nan))

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"sensor_rest": self.sensor_rest.to_dict()}
        for k in (
            "reference_force_B_N",
            "estimated_force_B_N",
            "force_scale",
            "hold_residual_Nm",
            "load_force_cov_N2",
            "rest_force_E_N",
            "rest_angles_rad",
            "load_change_cov_N2",
            "feature_noise_cov_rad2",
        ):
            out[k] = np.asarray(getattr(self, k)).tolist()
        out["duration_s"] = self.duration_s
        out["n_frames"] = self.n_frames
        out["scaled_to_newtons"] = self.scaled_to_newtons
        if math.isfinite(self.contact_opposition_deg):
            out["contact_opposition_deg"] = self.contact_opposition_deg
        if np.isfinite(self.grasp_centre_B_m).all():
            out["grasp_centre_B_m"] = np.asarray(self.grasp_centre_B_m).tolist()
        out["feature_noise_covs"] = {
            k: np.asarray(v).tolist() for k, v in self.feature_noise_covs.items()
        }
        return out

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Calibration:
        try:
            return cls(
                sensor_rest=SensorRest.from_dict(d["sensor_rest"]),
                reference_force_B_N=np.asarray(d["reference_force_B_N"], float).reshape(3, 3),
                estimated_force_B_N=np.asarray(d["estimated_force_B_N"], float).reshape(3, 3),
                force_scale=np.asarray(d["force_scale"], float).reshape(3),
                hold_residual_Nm=np.asarray(d["hold_residual_Nm"], float).reshape(15),
                load_force_cov_N2=np.asarray(d["load_force_cov_N2"], float).reshape(3, 3),
                rest_force_E_N=np.asarray(d["rest_force_E_N"], float).reshape(3, 3),
                rest_angles_rad=np.asarray(d["rest_angles_rad"], float).reshape(3, 2),
                load_change_cov_N2=np.asarray(d["load_change_cov_N2"], float).reshape(3, 3),
                feature_noise_cov_rad2=np.asarray(d["feature_noise_cov_rad2"], float).reshape(6, 6),
                duration_s=float(d["duration_s"]),
                n_frames=int(d["n_frames"]),
                scaled_to_newtons=bool(d.get("scaled_to_newtons", False)),
                contact_opposition_deg=float(d.get("contact_opposition_deg", math.nan)),
                grasp_centre_B_m=np.asarray(
                    d.get("grasp_centre_B_m", [math.nan] * 3), float
                ).reshape(3),
                feature_noise_covs={
                    # "load_motion": the same load-and-centre noise, keyed by the feature set
                    # that load_grasp replaced (records from before it).
                    ("load_grasp" if k == "load_motion" else str(k)): np.asarray(v, float)
                    for k, v in dict(d.get("feature_noise_covs", {})).items()
                },
            )
        except (KeyError, ValueError, TypeError) as exc:
            raise CalibrationError(f"malformed calibration record: {exc}") from exc
