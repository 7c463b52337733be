"""Scenario files: what the simulated receiver does in each trial (schema in
``docs/scenarios.md``).

A scenario is YAML with a top-level ``seed`` and a list ``trials``. Every field is validated;
an unknown field or a bad value is refused with an error that names it (:class:`ScenarioError`).

Directions are from the receiver's viewpoint and defined once, in ``docs/frames.md``: the
receiver stands at world ``+x`` facing the robot, so ``back`` (towards the receiver, the
release direction) is ``+x``, ``front`` is ``-x``, ``up`` ``+z``, ``down`` ``-z``, the
receiver's ``right`` ``+y`` and ``left`` ``-y``. Torque axes: ``roll`` about ``+x`` (the
back-front axis), ``pitch`` about ``+y``, ``yaw`` about ``+z`` (right-handed); a leading ``-``
reverses one.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
import yaml
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from letgo.core.frames import FINGERS, JOINT_NAMES

DIRECTIONS: dict[str, tuple[float, float, float]] = {
    "back": (1.0, 0.0, 0.0),
    "front": (-1.0, 0.0, 0.0),
    "up": (0.0, 0.0, 1.0),
    "down": (0.0, 0.0, -1.0),
    "right": (0.0, 1.0, 0.0),
    "left": (0.0, -1.0, 0.0),
}
"""Receiver-viewpoint directions as world unit vectors (``docs/frames.md``)."""

TORQUE_AXES: dict[str, tuple[float, float, float]] = {
    "roll": (1.0, 0.0, 0.0),
    "pitch": (0.0, 1.0, 0.0),
    "yaw": (0.0, 0.0, 1.0),
}
"""Receiver-viewpoint torque axes as world unit vectors."""

SHAPES = ("cube", "cylinder", "octagonal_prism", "triangular_prism", "sphere")


class ScenarioError(ValueError):
    """A scenario file that is not valid; the message names the field."""


def _unit(
    value: str | list[float], names: dict[str, tuple[float, float, float]], what: str
) -> str | list[float]:
    if isinstance(value, str):
        key = value[1:] if value.startswith("-") else value
        if key not in names:
            raise ValueError(f"unknown {what} {value!r}; use one of {sorted(names)} or a 3-vector")
        return value
    v = np.asarray(value, dtype=float)
    if v.shape != (3,) or not np.all(np.isfinite(v)) or np.linalg.norm(v) < 1e-9:
        raise ValueError(f"{what} must be a name or a non-zero 3-vector, got {value!r}")
    return [float(x) for x in v]


def resolve(
    value: str | list[float], names: dict[str, tuple[float, float, float]]
) -> NDArray[np.float64]:
    """A direction or axis (name, ``-name`` or vector) as a world unit vector."""
    if isinstance(value, str):
        sign = -1.0 if value.startswith("-") else 1.0
        return sign * np.array(names[value.lstrip("-")])
    v = np.asarray(value, dtype=float)
    return v / np.linalg.norm(v)


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class ObjectConfig(_Strict):
    """The object handed over. ``size`` (m) as in :mod:`letgo.sim.objects` for that shape
    (box: x y z; cylinder and prisms: diameter, length; sphere: diameter); default: the paper's."""

    shape: Literal["cube", "cylinder", "octagonal_prism", "triangular_prism", "sphere"]
    mass: Annotated[float, Field(gt=0.0, le=1.0, description="kg")]
    size: list[Annotated[float, Field(gt=0.005, le=0.15)]] | None = None
    friction: Annotated[float, Field(gt=0.05, le=3.0)] | None = None


class Perturbation(_Strict):
    """One thing the receiver does. Force magnitudes in N (``pull``, ``impulse``, ``hold``;
    for ``insist`` the force it rises to), torque magnitudes in N m (``torque``); times in s
    from the end of calibration. ``insist``: a receiver who pulls harder until the object
    comes, at ``rate`` N/s up to ``magnitude``, giving up after ``duration``."""

    kind: Literal["pull", "torque", "impulse", "hold", "insist"]
    direction: str | list[float] | None = None
    axis: str | list[float] | None = None
    magnitude: Annotated[float, Field(ge=0.0, le=50.0)]
    onset: Annotated[float, Field(ge=0.0, le=120.0)]
    duration: Annotated[float, Field(gt=0.0, le=60.0)]
    rise: Annotated[float, Field(ge=0.0, le=10.0)] = 0.2  # an impulse: 0 (it has none)
    off_axis_deg: Annotated[float, Field(ge=0.0, le=90.0)] = 0.0
    tremor: Annotated[float, Field(ge=0.0, le=5.0)] = 0.0
    rate: Annotated[float, Field(gt=0.0, le=1000.0, description="N/s")] | None = None

    @model_validator(mode="before")
    @classmethod
    def _impulse_rise(cls, data: object) -> object:
        # An impulse is a half-sine pulse over its duration: the ramp's default means nothing
        # for it (and exceeded a 20 ms pulse's duration), so its rise defaults to 0.
        if isinstance(data, dict) and data.get("kind") == "impulse" and "rise" not in data:
            return {**data, "rise": 0.0}
        return data

    @field_validator("direction")
    @classmethod
    def _direction(cls, v: str | list[float] | None) -> str | list[float] | None:
        return None if v is None else _unit(v, DIRECTIONS, "direction")

    @field_validator("axis")
    @classmethod
    def _axis(cls, v: str | list[float] | None) -> str | list[float] | None:
        return None if v is None else _unit(v, TORQUE_AXES, "axis")

    @model_validator(mode="after")
    def _needs(self) -> Perturbation:
        if self.kind in ("pull", "impulse", "insist") and self.direction is None:
            raise ValueError(f"a {self.kind} needs a direction")
        if (self.kind == "insist") != (self.rate is not None):
            raise ValueError("an insist needs a rate (N/s), and only an insist has one")
        if self.kind == "torque" and self.axis is None:
            raise ValueError("a torque needs an axis")
        if self.kind != "torque" and self.axis is not None:
            raise ValueError(f"a {self.kind} has no axis (use direction)")
        if self.kind in ("torque", "hold") and self.direction is not None:
            raise ValueError(f"a {self.kind} has no direction")
        if self.kind == "impulse" and self.rise > 0.0:
            raise ValueError("an impulse has no rise (a half-sine pulse over its duration)")
        if self.rise > self.duration:
            raise ValueError("rise must not exceed duration")
        return self

    @property
    def end(self) -> float:
        return self.onset + self.duration


SENSOR_FAULTS = ("nan", "frozen", "saturated", "electrode_zero")
"""Fault kinds of one finger's BioTAC (they need ``finger``)."""

VALUE_FAULTS = {"clock_jump": (-60.0, 60.0, "s"), "joint_offset": (-10.0, 10.0, "rad")}
"""Fault kinds that need a ``value``, its bounds and unit."""


class Fault(_Strict):
    """Something wrong with the hand's data, injected between the simulated hand and the core
    (``letgo.sim.fault_injection``); times in s from the end of calibration, as perturbations.
    ``clock_jump`` shifts the timestamps by ``value`` from ``onset`` on (until ``onset +
    duration`` if a duration is given, the end of the trial otherwise)."""

    kind: Literal[
        "nan",
        "frozen",
        "saturated",
        "electrode_zero",
        "dropout",
        "clock_jump",
        "joints_stale",
        "joint_offset",
    ]
    onset: Annotated[float, Field(ge=0.0, le=120.0)]
    duration: Annotated[float, Field(gt=0.0, le=60.0)] | None = None
    finger: Literal["TH", "FF", "MF"] | None = None
    joint: str | None = None
    value: float | None = None

    @model_validator(mode="after")
    def _needs(self) -> Fault:
        if self.duration is None and self.kind != "clock_jump":
            raise ValueError(f"a {self.kind} fault needs a duration")
        if self.kind in SENSOR_FAULTS and self.finger is None:
            raise ValueError(f"a {self.kind} fault needs a finger (one of {list(FINGERS)})")
        if self.kind not in SENSOR_FAULTS and self.finger is not None:
            raise ValueError(f"a {self.kind} fault has no finger")
        if self.kind == "joint_offset" and self.joint not in JOINT_NAMES:
            raise ValueError(f"a joint_offset needs a joint, one of {list(JOINT_NAMES)}")
        if self.kind != "joint_offset" and self.joint is not None:
            raise ValueError(f"a {self.kind} fault has no joint")
        if self.kind in VALUE_FAULTS:
            lo, hi, unit = VALUE_FAULTS[self.kind]
            if self.value is None or not lo <= self.value <= hi:
                raise ValueError(f"a {self.kind} needs a value in [{lo}, {hi}] {unit}")
        elif self.value is not None:
            raise ValueError(f"a {self.kind} fault has no value")
        return self

    @property
    def end(self) -> float:
        return math.inf if self.duration is None else self.onset + self.duration

    def active(self, t_s: float) -> bool:
        return self.onset - 1e-9 <= t_s < self.end - 1e-9


class Approach(_Strict):
    """The robot carries the object to the person before the handover: from the end of
    calibration the forearm moves by ``displacement`` (m) and turns by the rotation vector
    ``turn_deg`` (degrees; roll and pitch change the weight's direction in the hand) along a
    minimum-jerk path over ``duration`` (s), and stops; the handover is armed at the stop.
    Vectors in the hand's starting frame, which the receiver's directions keep."""

    duration: Annotated[float, Field(gt=0.2, le=20.0)]
    displacement: list[Annotated[float, Field(ge=-2.0, le=2.0)]] = Field(
        default_factory=lambda: [0.0, 0.0, 0.0], min_length=3, max_length=3
    )
    turn_deg: list[Annotated[float, Field(ge=-90.0, le=90.0)]] = Field(
        default_factory=lambda: [0.0, 0.0, 0.0], min_length=3, max_length=3
    )


class HandErrors(_Strict):
    """What a real hand's sensors add to the truth (magnitudes and their sources:
    ``docs/scenarios.md``; applied by :class:`letgo.sim.hand_errors.HandErrorModel`). Every
    trial gets these defaults unless it says otherwise; ``hand_errors: off`` turns them all
    off (the exact joint angles and identical sensors of the earlier campaigns)."""

    encoder_noise_deg: Annotated[float, Field(ge=0.0, le=10.0)] = 0.1
    encoder_bias_deg: Annotated[float, Field(ge=0.0, le=20.0)] = 2.0
    encoder_backlash_deg: Annotated[float, Field(ge=0.0, le=10.0)] = 1.0
    biotac_gain_spread: Annotated[float, Field(ge=0.0, le=1.0)] = 0.2
    biotac_offset_counts: Annotated[float, Field(ge=0.0, le=500.0)] = 70.0
    frame_jitter_s: Annotated[float, Field(ge=0.0, le=0.004)] = 0.001


class Trial(_Strict):
    """One handover: an object, an optional grasp force (N per finger, default the stored
    grasp's) and sensor-noise scale, the hand's sensor errors, and what the receiver does."""

    name: str | None = None
    object: ObjectConfig
    grasp_force: Annotated[float, Field(gt=0.1, le=10.0)] | None = None
    sensor_noise: Annotated[float, Field(ge=0.0, le=10.0)] = 1.0
    hand_errors: HandErrors | Literal[False] = HandErrors()
    approach: Approach | None = None
    perturbations: list[Perturbation] = Field(min_length=1)
    label: str | None = None
    faults: list[Fault] = Field(default_factory=list)

    @model_validator(mode="after")
    def _after_the_approach(self) -> Trial:
        if self.approach is not None and any(
            p.onset < self.approach.duration for p in self.perturbations
        ):
            raise ValueError("the receiver acts only once the approach has stopped")
        return self


class Scenario(_Strict):
    seed: int
    trials: list[Trial] = Field(min_length=1)


def _describe(exc: ValidationError) -> str:
    lines = []
    for err in exc.errors():
        where = ".".join(str(p) for p in err["loc"])
        msg = err["msg"]
        if err["type"] == "extra_forbidden":
            msg = "unknown field"
        lines.append(f"{where}: {msg}")
    return "; ".join(lines)


def parse_scenario(data: object) -> Scenario:
    try:
        return Scenario.model_validate(data)
    except ValidationError as exc:
        raise ScenarioError(f"invalid scenario: {_describe(exc)}") from exc


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file."""
    try:
        data = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise ScenarioError(f"cannot read scenario {path}: {exc}") from exc
    return parse_scenario(data)
