r"""A 3-D fingertip force, normal and shear, learnt from a real force sensor (beyond Eq. 3-5).

Eq. 5 of the paper puts the whole force along a weighted mean of electrode normals and
admits it cannot see the tangential part. Real BioTAC electrodes do see shear (the skin is
dragged over the core), and :class:`ForceModel` maps them to a force vector in newtons,
learnt from electrodes recorded together with a force/torque sensor
(``docs/force/README.md``).

Model (all units explicit; ``d`` is the tared *drop*, as in Eq. 4):

* ``d_i = \bar e_i - e_i`` (counts), ``\bar e`` the sensor's no-contact levels (its tare);
* features ``phi(d) = [d, s_1 tanh(d / s_1), s_2 tanh(d / s_2)] / 1000`` with
  ``s = (300, 1000)`` counts: the linear part plus two saturating copies, since an electrode
  whose skin already touches the core drops less per newton;
* ``{}^E f = W^T phi(d)``: the force the fingertip **exerts on the object**, in the
  fingertip frame ``E`` of ``docs/biotac.md`` (letgo's sign, as
  :func:`letgo.core.biotac.estimate_force`). No intercept: at the tare (``d = 0``) the force is
  exactly zero, as with Eq. 5 (with an intercept the fit, all of whose rows are in contact,
  read 2.2 N at rest, and it carried worse to the other sensor).

Fitting is ridge regression (closed form), with three measured choices
(``docs/force/README.md`` has the numbers):

* **Each recording in its own frame.** A hand-held BioTAC sits at its own angle to the force
  sensor. Each recording's sensor forces are turned into ``E`` by a rotation ``{}^E R_S``:
  the pad normal is ``-z`` of the sensor (the pad presses down into it), and the rotation
  about that normal, which the forces alone do not pin, comes from the electrode geometry:
  the BioTAC is mirror-symmetric about its ``x z`` plane (E1-E6 mirror E11-E16, E8 mirrors
  E9), so the electrodes' response to a lateral (``y``) force must be antisymmetric and their
  response to a longitudinal (``x``) force symmetric. The angle that best satisfies both fixes
  the axes up to a half turn; the half turn is fixed by the skin-stretch physics also used by
  the emulator (``docs/biotac-emulator.md``, item 6): the electrodes on the side the object
  drags the skin towards are pressed onto the core and drop. Then each recording's frame is
  refined by the rotation that best aligns it with the joint fit (Kabsch), twice.
* **Mirror augmentation.** Every sample also enters mirrored (electrodes permuted by the
  mirror, ``f_y`` negated): a physically valid contact on an ideal BioTAC, which doubles the
  contact geometry seen in training and carries to sensors not fitted on.
* **Calibration of a new sensor** (:meth:`ForceModel.calibrate`, ``letgo force fit --init``):
  a few thousand rows of the new sensor fit a linear map of the prior model's output,
  ``f' = A f`` (9 numbers), shrunk towards ``A = I``:
  ``min sum |A f_k - f^*_k|^2 / n + lambda_cal |A - I|^2``. Measured against refitting
  all 171 weights from the prior (ridge towards them), which overfits the narrow range of
  contacts a short calibration sees (``docs/force/README.md``). ``A`` folds into ``W``, so a
  calibrated model is a model like any other.

A sensor that was never fitted on is handled from its tare alone: only *drops below its own
rest* enter the model, so its resting levels (which differ by hundreds of counts between
sensors) never do.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from letgo.core.frames import FINGERS, N_ELECTRODES, N_FINGERS

SHIPPED_MODEL = Path(__file__).parent.parent / "data" / "biotac_force_model.json"
"""The model letgo ships: fitted on the two real BioTACs of ``docs/force/README.md``."""
FORMAT = "letgo.force_model/1"  # weights (57, 3), no intercept
PER_FINGER_FORMAT = "letgo.fingertip_force_models/1"  # one FORMAT model per finger
SATURATION_SCALES_COUNTS = (300.0, 1000.0)
"""``s`` of the saturating features (counts below rest)."""
_COUNTS_PER_UNIT = 1000.0
N_FEATURES = N_ELECTRODES * (1 + len(SATURATION_SCALES_COUNTS))

MIRROR_PERMUTATION = np.array([10, 11, 12, 13, 14, 15, 6, 8, 7, 9, 0, 1, 2, 3, 4, 5, 16, 17, 18])
"""Electrode index under the BioTAC's mirror about its ``x z`` plane (0-based: E1<->E11 ...
E6<->E16, E8<->E9; E7, E10, E17-E19 lie on the plane)."""

_LEFT = np.arange(0, 6)  # E1-E6, at y < 0
_RIGHT = np.arange(10, 16)  # E11-E16, at y > 0
_TIP = np.arange(6, 10)  # E7-E10, at x > 0

DEFAULT_RIDGE = 3e-4
"""``lambda`` of the ridge fit, feature units (kilocounts^2) per row (chosen by the
cross-sensor error, ``docs/force/README.md``)."""
DEFAULT_CALIBRATION_RIDGE = 1.0
"""``lambda_cal`` of :meth:`ForceModel.calibrate`, per row (``docs/force/README.md``)."""


class ForceModelError(ValueError):
    """A force model file or fit input that cannot be trusted."""


def features(drop_counts: ArrayLike) -> NDArray[np.float64]:
    """``phi(d)``: ``(..., 19)`` tared drops (counts) to ``(..., 57)`` features."""
    d = np.asarray(drop_counts, dtype=np.float64)
    parts = [d] + [s * np.tanh(d / s) for s in SATURATION_SCALES_COUNTS]
    return np.concatenate(parts, axis=-1) / _COUNTS_PER_UNIT


def _frame_features(
    electrodes_counts: NDArray[np.float64], rest_counts: NDArray[np.float64]
) -> NDArray[np.float64]:
    """:func:`features` of one frame's ``(n, 19)`` electrodes, in few numpy calls (the loop)."""
    d = (rest_counts - electrodes_counts) * (1.0 / _COUNTS_PER_UNIT)
    s1, s2 = (s / _COUNTS_PER_UNIT for s in SATURATION_SCALES_COUNTS)
    return np.concatenate((d, s1 * np.tanh(d / s1), s2 * np.tanh(d / s2)), axis=1)


def _rz(angle_rad: float) -> NDArray[np.float64]:
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def kabsch(source: NDArray[np.float64], target: NDArray[np.float64]) -> NDArray[np.float64]:
    """The rotation ``R`` minimising ``sum |R source_k - target_k|^2`` over rows ``k``."""
    u, _, vt = np.linalg.svd(source.T @ target)
    sign = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    return vt.T @ np.diag([1.0, 1.0, sign]) @ u.T


def linear_response(
    drop_counts: NDArray[np.float64], force_N: NDArray[np.float64]
) -> NDArray[np.float64]:
    """``(4, 19)``: the least-squares drop of each electrode (counts) per newton along each of
    ``force_N``'s three axes, then the drop at zero force: ``d = [f, 1] @ G``."""
    x = np.c_[force_N, np.ones(len(force_N))]
    return np.linalg.lstsq(x, drop_counts, rcond=None)[0]


def frame_from_symmetry(
    drop_counts: NDArray[np.float64], sensor_force_N: NDArray[np.float64]
) -> NDArray[np.float64]:
    """``{}^E R_S`` for one recording: sensor-frame force on the BioTAC to ``E``, sign flipped.

    ``{}^E f = -{}^E R_S f_S`` is the force the finger exerts, in ``E``. ``z_E = -z_S``; the
    angle about it makes the electrodes' linear response to a lateral force antisymmetric
    and to a longitudinal one symmetric under :data:`MIRROR_PERMUTATION`; the half turn puts
    the drop on the side the object drags the skin towards (module docstring).
    """
    # Linear response d = G f_E + c, with f_E in a frame E0 that has z_E = -z_S.
    flip = np.diag([1.0, -1.0, -1.0])  # a rotation: turns z_S into -z_S
    f0 = -(sensor_force_N @ flip.T)
    g = linear_response(drop_counts, f0)[:3]  # (3, 19)
    p = MIRROR_PERMUTATION
    best = (math.inf, 0.0)
    for angle in np.radians(np.arange(0.0, 180.0, 0.25)):
        # Response to a unit force along the x and y axes of E0 turned by `angle` about z.
        rx, ry = _rz(angle)[:, 0] @ g, _rz(angle)[:, 1] @ g
        cost = float(np.sum((ry + ry[p]) ** 2) + np.sum((rx - rx[p]) ** 2))
        if cost < best[0]:
            best = (cost, float(angle))
    e_r_0 = _rz(best[1]).T  # E0 coordinates to E coordinates
    # Half turn: a force the object applies on the finger along +y_E (that is, f_E along -y_E)
    # drags the skin to +y, so E11-E16 drop more than E1-E6.
    ry = _rz(best[1])[:, 1] @ g  # response of the drops to f_E along +y_E
    if np.sum(ry[_RIGHT] - ry[_LEFT]) > 0.0:
        e_r_0 = _rz(math.pi) @ e_r_0
    return e_r_0 @ flip


def _mirror(drop_counts: NDArray[np.float64], force_E_N: NDArray[np.float64]):
    return drop_counts[:, MIRROR_PERMUTATION], force_E_N * np.array([1.0, -1.0, 1.0])


def _ridge(
    x: NDArray[np.float64],
    target: NDArray[np.float64],
    ridge: float,
    prior: NDArray[np.float64] | None = None,
) -> NDArray[np.float64]:
    """``W`` minimising ``|x W - target|^2 / n + ridge |W - prior|^2`` (``prior`` zero if not
    given): per row, so ``ridge`` means the same for any ``n``."""
    a = x.T @ x / len(x) + ridge * np.eye(x.shape[1])
    rhs = x.T @ target / len(x)
    if prior is not None:
        rhs += ridge * prior
    return np.linalg.solve(a, rhs)


@dataclass(frozen=True)
class Recording:
    """One recording for a fit: electrodes with a force sensor's force, and the sensor's tare.

    ``electrodes_counts (n, 19)`` raw; ``force_N (n, 3)`` the sensor's force on the BioTAC in
    the sensor's frame (``docs/force/README.md``); ``rest_counts (m, 19)`` no-contact frames.
    """

    electrodes_counts: NDArray[np.float64]
    force_N: NDArray[np.float64]
    rest_counts: NDArray[np.float64]
    name: str = ""

    def drops(self) -> NDArray[np.float64]:
        return tare(self.rest_counts) - self.electrodes_counts

    def rows(self, start: int, stop: int) -> Recording:
        """Rows ``start:stop`` (a time slice), with the same tare."""
        s = slice(start, stop)
        return Recording(self.electrodes_counts[s], self.force_N[s], self.rest_counts, self.name)


def tare(rest_counts: ArrayLike) -> NDArray[np.float64]:
    """The no-contact level per electrode (counts): the mean of ``(m, 19)`` rest frames."""
    r = np.asarray(rest_counts, dtype=np.float64)
    if r.ndim != 2 or r.shape[1] != N_ELECTRODES or len(r) == 0:
        raise ForceModelError(f"rest frames must have shape (m, 19), got {r.shape}")
    if not np.all(np.isfinite(r)):
        raise ForceModelError("rest frames hold non-finite values")
    return r.mean(axis=0)


@dataclass(frozen=True)
class ForceModel:
    """Tared electrodes to a 3-D fingertip force (module docstring).

    Attributes:
        weights: ``(57, 3)``: ``W``; ``{}^E f = phi(d) W`` (N).
        sensor_R_E: ``(3, 3)`` the rotation from ``E`` to the reference force sensor's frame:
            :meth:`predict_sensor` gives ``-sensor_R_E {}^E f``, the force on the BioTAC as that
            sensor reports it.
        meta: what it was fitted on, and the scores measured then (JSON-able).
    """

    weights: NDArray[np.float64]
    sensor_R_E: NDArray[np.float64] = field(default_factory=lambda: np.eye(3))
    meta: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        w = np.asarray(self.weights, dtype=np.float64)
        r = np.asarray(self.sensor_R_E, dtype=np.float64)
        if w.shape != (N_FEATURES, 3) or not np.all(np.isfinite(w)):
            raise ForceModelError(f"weights must be finite with shape ({N_FEATURES}, 3)")
        if r.shape != (3, 3) or not np.allclose(r @ r.T, np.eye(3), atol=1e-6):
            raise ForceModelError("sensor_R_E must be a rotation matrix")
        object.__setattr__(self, "weights", w)
        object.__setattr__(self, "sensor_R_E", r)

    # -- prediction ------------------------------------------------------------------------
    def predict_E(
        self, electrodes_counts: ArrayLike, rest_counts: ArrayLike
    ) -> NDArray[np.float64]:
        """``(..., 3)``: the force the fingertip exerts, frame ``E`` (N).

        ``rest_counts`` is the tare per electrode, ``(..., 19)`` or broadcastable.
        """
        d = np.asarray(rest_counts, dtype=np.float64) - np.asarray(electrodes_counts, np.float64)
        return features(d) @ self.weights

    def predict_sensor(
        self, electrodes_counts: ArrayLike, rest_counts: ArrayLike
    ) -> NDArray[np.float64]:
        """``(..., 3)``: the force on the BioTAC in the reference force sensor's axes (N)."""
        return -(self.predict_E(electrodes_counts, rest_counts) @ self.sensor_R_E.T)

    def score(self, recording: Recording) -> dict[str, float]:
        """:func:`rotation_aligned_errors` of this model's forces on a recording."""
        pred = self.predict_sensor(recording.electrodes_counts, tare(recording.rest_counts))
        return rotation_aligned_errors(pred, recording.force_N)

    def frame_force_E(
        self, electrodes_counts: NDArray[np.float64], rest_counts: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        """:meth:`predict_E` for one frame of ``(n, 19)`` electrodes, in few numpy calls."""
        return _frame_features(electrodes_counts, rest_counts) @ self.weights

    # -- fitting ---------------------------------------------------------------------------
    @classmethod
    def fit(
        cls,
        recordings: Sequence[Recording],
        *,
        ridge: float = DEFAULT_RIDGE,
        mirror: bool = True,
        refine_iterations: int = 2,
    ) -> ForceModel:
        """Fit on one or more recordings, each with its own tare and sensor frame (module
        docstring).

        Args:
            recordings: electrodes, the force sensor's force and the tare of each.
            ridge: ``lambda`` per row, feature units.
            mirror: add every sample mirrored (measured better across sensors).
            refine_iterations: Kabsch refinements of each recording's frame against the fit.
        """
        drops = _checked_drops(recordings)
        frames = [frame_from_symmetry(d, r.force_N) for d, r in zip(drops, recordings, strict=True)]
        for it in range(refine_iterations + 1):
            targets = [-(r.force_N @ fr.T) for r, fr in zip(recordings, frames, strict=True)]
            d_all, f_all = np.concatenate(drops), np.concatenate(targets)
            if mirror:
                dm, fm = _mirror(d_all, f_all)
                d_all, f_all = np.r_[d_all, dm], np.r_[f_all, fm]
            model = cls(_ridge(features(d_all), f_all, ridge))
            if it < refine_iterations:
                frames = model._frames(recordings)
        meta = {"fitted_on": _provenance(recordings, frames), "ridge": ridge, "mirror": mirror}
        # Reference sensor axes: the first recording's (predictions compare with such a sensor).
        return cls(model.weights, sensor_R_E=frames[0].T, meta=meta)

    @classmethod
    def fit_in_frame(
        cls,
        drop_counts: ArrayLike,
        force_E_N: ArrayLike,
        *,
        ridge: float = DEFAULT_RIDGE,
        mirror: bool = True,
        meta: dict[str, Any] | None = None,
    ) -> ForceModel:
        """Fit on ``(n, 19)`` tared drops paired with the force the fingertip exerts, already
        in ``E`` (a simulator's contact forces, or a sensor mounted in known axes): the ridge
        fit of :meth:`fit` without its frame estimation."""
        d = np.asarray(drop_counts, dtype=np.float64)
        f = np.asarray(force_E_N, dtype=np.float64)
        if d.ndim != 2 or d.shape[1] != N_ELECTRODES or f.shape != (len(d), 3) or len(d) < 10:
            raise ForceModelError("need >= 10 rows of 19 tared drops and 3 forces")
        if not (np.isfinite(d).all() and np.isfinite(f).all()):
            raise ForceModelError("non-finite values")
        if mirror:
            dm, fm = _mirror(d, f)
            d, f = np.r_[d, dm], np.r_[f, fm]
        info = {"rows": len(d) // (2 if mirror else 1), "ridge": ridge, "mirror": mirror}
        return cls(_ridge(features(d), f, ridge), meta={**info, **(meta or {})})

    def calibrate(
        self, recordings: Sequence[Recording], *, ridge: float = DEFAULT_CALIBRATION_RIDGE
    ) -> ForceModel:
        """This model adapted to a new sensor by ``f' = A f`` (module docstring).

        Each recording's frame is the rotation that best aligns its forces with this model's
        predictions; ``A`` is shrunk towards the identity by ``ridge`` (per row, N^2).
        """
        drops = _checked_drops(recordings)
        frames = self._frames(recordings)
        pred = np.concatenate([features(d) @ self.weights for d in drops])
        target = np.concatenate(
            [-(r.force_N @ fr.T) for r, fr in zip(recordings, frames, strict=True)]
        )
        a_t = _ridge(pred, target, ridge, prior=np.eye(3))  # f' = f @ a_t, that is A = a_t^T
        weights = self.weights @ a_t
        meta = {
            "fitted_on": self.meta.get("fitted_on"),
            "calibrated_on": _provenance(recordings, frames),
            "calibration_ridge": ridge,
            "ridge": self.meta.get("ridge"),
            "mirror": self.meta.get("mirror"),
        }
        return ForceModel(weights, sensor_R_E=frames[0].T, meta=meta)

    def _frames(self, recordings: Sequence[Recording]) -> list[NDArray[np.float64]]:
        """Per recording, ``{}^E R_S`` that best turns its finger force onto this model's."""
        return [
            kabsch(-r.force_N, self.predict_E(r.electrodes_counts, tare(r.rest_counts)))
            for r in recordings
        ]

    # -- files -----------------------------------------------------------------------------
    def to_json(self) -> dict[str, Any]:
        return {
            "format": FORMAT,
            "features": {"saturation_scales_counts": list(SATURATION_SCALES_COUNTS)},
            "weights": self.weights.tolist(),
            "sensor_R_E": self.sensor_R_E.tolist(),
            "meta": self.meta,
        }

    def save(self, path: str | Path) -> None:
        _write_json(path, self.to_json())

    @classmethod
    def from_json(cls, data: Any, source: str = "force model") -> ForceModel:
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            raise ForceModelError(f"{source}: not a letgo force model ({FORMAT})")
        scales = data.get("features", {}).get("saturation_scales_counts")
        if scales != list(SATURATION_SCALES_COUNTS):
            raise ForceModelError(f"{source}: features {scales} are not this letgo's")
        try:
            return cls(
                np.asarray(data["weights"], dtype=np.float64),
                np.asarray(data["sensor_R_E"], dtype=np.float64),
                dict(data.get("meta", {})),
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise ForceModelError(f"{source}: {exc}") from None

    @classmethod
    def load(cls, path: str | Path) -> ForceModel:
        return cls.from_json(_read_json(path), str(path))


@dataclass(frozen=True)
class FingertipForceModels:
    """One :class:`ForceModel` per fingertip sensor, in :data:`letgo.core.frames.FINGERS` order:
    a hand each of whose BioTACs was fitted on its own (file format
    ``letgo.fingertip_force_models/1``). Used by the controller exactly as one model."""

    models: tuple[ForceModel, ...]
    meta: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if len(self.models) != N_FINGERS:
            raise ForceModelError(f"need one force model per finger ({N_FINGERS})")
        object.__setattr__(self, "_weights", np.stack([m.weights for m in self.models]))

    def frame_force_E(
        self, electrodes_counts: NDArray[np.float64], rest_counts: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        """``(3, 3)``: each finger's force in its ``E`` from its own model (N)."""
        phi = _frame_features(electrodes_counts, rest_counts)
        return np.einsum("fk,fkj->fj", phi, self._weights)  # type: ignore[attr-defined]

    def to_json(self) -> dict[str, Any]:
        return {
            "format": PER_FINGER_FORMAT,
            "fingers": {f: m.to_json() for f, m in zip(FINGERS, self.models, strict=True)},
            "meta": self.meta,
        }

    def save(self, path: str | Path) -> None:
        _write_json(path, self.to_json())


def load_force_models(path: str | Path) -> ForceModel | FingertipForceModels:
    """A force model file: one model for every finger, or one per finger."""
    return force_models_from_json(_read_json(path), str(path))


def force_models_from_json(
    data: Any, source: str = "force models"
) -> ForceModel | FingertipForceModels:
    """The models of a force model file's parsed JSON (:func:`load_force_models`; a
    recording's metadata carries its hand's models so)."""
    if isinstance(data, dict) and data.get("format") == PER_FINGER_FORMAT:
        fingers = data.get("fingers")
        if not isinstance(fingers, dict) or set(fingers) != set(FINGERS):
            raise ForceModelError(f"{source}: needs one model for each of {list(FINGERS)}")
        return FingertipForceModels(
            tuple(ForceModel.from_json(fingers[f], f"{source} ({f})") for f in FINGERS),
            dict(data.get("meta", {})),
        )
    return ForceModel.from_json(data, source)


def _read_json(path: str | Path) -> Any:
    try:
        return json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise ForceModelError(f"{path}: cannot read a force model: {exc}") from None


def _write_json(path: str | Path, data: dict[str, Any]) -> None:
    Path(path).write_text(json.dumps(data, indent=1) + "\n")


def _checked_drops(recordings: Sequence[Recording]) -> list[NDArray[np.float64]]:
    if not recordings:
        raise ForceModelError("no recordings to fit on")
    drops = [r.drops() for r in recordings]
    for rec, d in zip(recordings, drops, strict=True):
        name = rec.name or "recording"
        if rec.force_N.shape != (len(d), 3) or len(d) < 10:
            raise ForceModelError(f"{name}: need >= 10 rows of 19 electrodes and 3 forces")
        if not (np.all(np.isfinite(d)) and np.all(np.isfinite(rec.force_N))):
            raise ForceModelError(f"{name}: non-finite values")
    return drops


def _provenance(recordings: Sequence[Recording], frames: list[NDArray[np.float64]]):
    return [
        {"name": r.name, "rows": len(r.force_N), "E_R_sensor": fr.round(6).tolist()}
        for r, fr in zip(recordings, frames, strict=True)
    ]


def rotation_aligned_errors(pred: ArrayLike, truth: ArrayLike) -> dict[str, float]:
    """Scores after the one rotation that best aligns ``pred`` with ``truth`` (both ``(n, 3)``,
    in the truth's axes, ``z`` the normal): normal RMSE, shear-vector RMSE (N), and the median
    and 90th percentile of the angle between the force vectors (degrees)."""
    p = np.asarray(pred, dtype=np.float64)
    t = np.asarray(truth, dtype=np.float64)
    p = p @ kabsch(p, t).T
    cos = np.sum(p * t, axis=1) / (np.linalg.norm(p, axis=1) * np.linalg.norm(t, axis=1) + 1e-12)
    angle = np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))
    err = p - t
    return {
        "normal_rmse_N": float(np.sqrt(np.mean(err[:, 2] ** 2))),
        "shear_rmse_N": float(np.sqrt(np.mean(np.sum(err[:, :2] ** 2, axis=1)))),
        "fx_rmse_N": float(np.sqrt(np.mean(err[:, 0] ** 2))),
        "fy_rmse_N": float(np.sqrt(np.mean(err[:, 1] ** 2))),
        "direction_median_deg": float(np.median(angle)),
        "direction_p90_deg": float(np.percentile(angle, 90)),
    }
