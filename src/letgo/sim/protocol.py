"""The evaluation protocol (issue: reproduce Sect. 3.2-3.3 at scale) and decision sequences
from simulated trials.

``protocol_scenario`` varies what the paper's 48 trials could not: the object's mass (and with
it the squeeze the grip chooses), friction, pull magnitude (1-5 N), rise time, off-axis angle
(up to 20 degrees) and sensor noise, on any objects; twists and bumps are included as trials
that must not release, and the Sect. 3.3 sequences (two non-release perturbations, then a
backward pull) as trials that must release on the pull only.
"""

from __future__ import annotations

import itertools
import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from letgo.analysis.evaluation import DecisionSequence
from letgo.core.controller import ControllerConfig
from letgo.sim.approach import PEAK_ACCELERATION_FACTOR
from letgo.sim.handover import TrialResult, armed_from_s, grasp_friction_limit_N
from letgo.sim.scenario import Perturbation, Scenario, Trial, parse_scenario

PULL_CLASSES = ("back", "front", "up", "down")
GRASP_FORCE_RANGE_N = (1.7, 2.3)
"""Squeeze per finger (N) the fault campaign varies over (its trials give ``grasp_force``).
The protocol's trials give none: the simulated robot squeezes for the object's weight
(:class:`letgo.core.grip.FrictionGrip`, ``SimConfig.grip``), as issue #14 asks."""
NON_RELEASE = ("front", "up", "down", "twist", "bump")
MASS_RANGE_KG = (0.05, 0.5)
FRICTION_RANGE = (0.5, 1.5)
"""Objects' mass and sliding friction drawn uniformly over these ranges. Heavy objects are
not all held by the protocol's squeeze: a trial whose grasp loses the object (or a contact)
before calibration ends is recorded as not held at calibration, an outcome."""
INSIST = "insist"
"""The protocol's class of receivers who pull back harder until the object comes (labelled
``back``: they must be handed the object)."""


def _insist(rng: np.random.Generator, onset: float) -> dict[str, Any]:
    """A receiver who pulls back harder at 2-10 N/s up to 4-8 N and gives up after 3 s."""
    return {
        "kind": "insist",
        "direction": "back",
        "rate": float(rng.uniform(2.0, 10.0)),
        "magnitude": float(rng.uniform(4.0, 8.0)),
        "onset": onset,
        "duration": 3.0,
        "off_axis_deg": float(rng.uniform(0.0, 20.0)),
        "tremor": float(rng.uniform(0.0, 0.08)),
    }


MAX_APPROACH_ACCELERATION_MPS2 = 4.0


def _approach(rng: np.random.Generator) -> dict[str, Any]:
    """The robot carries the object 0.2-0.6 m in a random direction, turning the hand by up to
    30 degrees about a horizontal axis (the weight's direction in the hand changes) and up to
    90 about the vertical, at most 4 m/s^2 (minimum jerk), then stops."""
    d = rng.normal(size=3)
    d *= float(rng.uniform(0.2, 0.6)) / np.linalg.norm(d)
    fastest = math.sqrt(
        PEAK_ACCELERATION_FACTOR * float(np.linalg.norm(d)) / MAX_APPROACH_ACCELERATION_MPS2
    )
    tilt = math.radians(float(rng.uniform(0.0, 30.0))) * _unit_horizontal(rng)
    turn = np.degrees(tilt) + np.array([0.0, 0.0, float(rng.uniform(-90.0, 90.0))])
    return {"duration": fastest * float(rng.uniform(1.0, 1.5)),
            "displacement": d.tolist(), "turn_deg": turn.tolist()}  # fmt: skip


def _unit_horizontal(rng: np.random.Generator) -> NDArray[np.float64]:
    a = float(rng.uniform(0.0, 2.0 * math.pi))
    return np.array([math.cos(a), math.sin(a), 0.0])


def _object(
    rng: np.random.Generator, shape: str, mass_range_kg: tuple[float, float]
) -> dict[str, Any]:
    return {"shape": shape, "mass": float(rng.uniform(*mass_range_kg)),
            "friction": float(rng.uniform(*FRICTION_RANGE))}  # fmt: skip


def _pull(rng: np.random.Generator, direction: str, onset: float) -> dict[str, Any]:
    rise = float(rng.uniform(0.2, 0.8))
    return {
        "kind": "pull",
        "direction": direction,
        "magnitude": float(rng.uniform(1.0, 5.0)),
        "onset": onset,
        "duration": rise + float(rng.uniform(0.8, 1.5)),
        "rise": rise,
        "off_axis_deg": float(rng.uniform(0.0, 20.0)),
        "tremor": float(rng.uniform(0.0, 0.08)),
    }


def _twist(rng: np.random.Generator, onset: float) -> dict[str, Any]:
    axis = str(rng.choice(["roll", "-roll", "pitch", "-pitch", "yaw", "-yaw"]))
    rise = float(rng.uniform(0.2, 0.6))
    return {
        "kind": "torque",
        "axis": axis,
        "magnitude": float(rng.uniform(0.01, 0.04)),
        "onset": onset,
        "duration": rise + float(rng.uniform(0.6, 1.2)),
        "rise": rise,
    }


def _bump(rng: np.random.Generator, onset: float) -> dict[str, Any]:
    direction = str(rng.choice(["back", "front", "up", "down", "left", "right"]))
    return {
        "kind": "impulse",
        "direction": direction,
        "magnitude": float(rng.uniform(3.0, 10.0)),
        "onset": onset,
        "duration": 0.02,
        "rise": 0.0,
    }


def _hold(rng: np.random.Generator, onset: float) -> dict[str, Any]:
    return {
        "kind": "hold",
        "magnitude": float(rng.uniform(0.1, 0.5)),
        "onset": onset,
        "duration": 3.0,
        "rise": 0.3,
        "tremor": float(rng.uniform(0.02, 0.1)),
    }


def perturbation(rng: np.random.Generator, label: str, onset: float) -> dict[str, Any]:
    """A random perturbation of the protocol's class ``label`` at ``onset`` (s after the end of
    calibration), as a scenario's ``perturbations`` entry (docs/scenarios.md), its parameters
    drawn from ``rng`` over the protocol's ranges: a pull for the four pull classes (1-5 N,
    rise 0.2-0.8 s, up to 20 degrees off axis), a twist (``twist``: 0.01-0.04 N m about a random
    axis), a bump (``bump``: a 3-10 N, 20 ms impulse in one of six directions), a receiver who
    pulls back harder until the object comes (:data:`INSIST`), otherwise a joint grasp (a
    ``hold`` of 0.1-0.5 N with tremor). :func:`protocol_scenario` and the fault campaign
    (:mod:`letgo.sim.fault_campaign`) draw their receivers' actions with it."""
    if label == INSIST:
        return _insist(rng, onset)
    if label in PULL_CLASSES:
        return _pull(rng, label, onset)
    if label == "twist":
        return _twist(rng, onset)
    if label == "bump":
        return _bump(rng, onset)
    return _hold(rng, onset)


def protocol_scenario(
    seed: int,
    shapes: tuple[str, ...],
    per_class: int,
    sequences: bool = True,
    mass_range_kg: tuple[float, float] = MASS_RANGE_KG,
) -> Scenario:
    """``per_class`` trials of each class (the four pulls, joint grasp, twists, bumps,
    receivers who insist, labelled ``back``, and approaches followed by a backward pull,
    labelled ``approach``) per object, plus (with ``sequences``) every
    ordered pair of non-release perturbations followed by a backward pull, once per object.
    Masses vary over ``mass_range_kg``, friction over :data:`FRICTION_RANGE`."""
    rng = np.random.default_rng(seed)
    trials: list[dict[str, Any]] = []
    for shape in shapes:
        for label in (*PULL_CLASSES, "joint_grasp", "twist", "bump", INSIST):
            for k in range(per_class):
                trials.append(
                    {
                        "name": f"{shape}-{label}-{k}",
                        "label": "back" if label == INSIST else label,
                        "object": _object(rng, shape, mass_range_kg),
                        "sensor_noise": float(rng.uniform(0.5, 2.0)),
                        "perturbations": [perturbation(rng, label, 0.5)],
                    }
                )
        for k in range(per_class):  # carried to the person, then a backward pull
            approach = _approach(rng)
            settle = float(rng.uniform(0.5, 1.5))
            p = _pull(rng, "back", approach["duration"] + settle)
            p["magnitude"] = max(p["magnitude"], 2.0)
            trials.append({"name": f"{shape}-approach-{k}", "label": "approach",
                           "object": _object(rng, shape, mass_range_kg), "approach": approach,
                           "perturbations": [p]})  # fmt: skip
        if sequences:
            for a, b in itertools.permutations(NON_RELEASE, 2):
                p1 = perturbation(rng, a, 0.5)
                p2 = perturbation(rng, b, p1["onset"] + p1["duration"] + 0.8)
                p3 = _pull(rng, "back", p2["onset"] + p2["duration"] + 0.8)
                p3["magnitude"] = max(p3["magnitude"], 2.0)
                trials.append(
                    {
                        "name": f"{shape}-sequence-{a}-{b}",
                        "label": "sequence",
                        "object": _object(rng, shape, mass_range_kg),
                        "perturbations": [p1, p2, p3],
                    }
                )
    return parse_scenario({"seed": seed, "trials": trials})


MUST_RELEASE = ("back", "sequence", "approach")
"""Labels of the trials that must release: a backward pull, a Sect. 3.3 sequence, an
approach followed by a backward pull."""
BEFORE_THE_PULL = ("sequence", "approach")
"""Labels whose phases before their pull must not release (Sect. 3.3; the transport)."""


def must_release(trial: Trial) -> bool:
    """Whether releasing is right in this trial (on its labelled pull only)."""
    return trial.label in MUST_RELEASE


def labelled_perturbation(trial: Trial) -> Perturbation:
    """The perturbation a trial's label names: a sequence's last (its pull), else its first."""
    return trial.perturbations[-1 if trial.label in BEFORE_THE_PULL else 0]


def decision_sequence(
    trial: Trial, result: TrialResult, classes: tuple[str, ...], config: ControllerConfig
) -> DecisionSequence:
    """A trial's per-frame decisions and its ground truth; ``config``: the settings it ran
    with (the evaluation rebuilds its release rule from them)."""
    label = trial.label or "unlabelled"
    s = result.series
    logp = np.full((len(s["t"]), len(classes)), np.nan)
    for i, p in enumerate(s["posterior"]):
        if p is not None:
            logp[i] = np.log(np.maximum(p, 1e-300))
    labelled = labelled_perturbation(trial)
    # The frames the classifier updated on: event frames (the paper), or every frame of an
    # episode (ControllerConfig.classify_on="episode").
    classified = s["classified"]
    directions = [d if c else None for d, c in zip(s["direction"], classified, strict=True)]
    return DecisionSequence(
        label=label,
        onset_s=labelled.onset,
        must_release=must_release(trial),
        t_s=np.asarray(s["t"], dtype=np.float64),
        event=np.asarray(s["event"], dtype=bool),
        direction=directions,
        log_posterior=logp,
        classes=classes,
        meta={
            "object": trial.object.shape,
            "name": trial.name,
            "trial": result.trial,
            "dropped": result.dropped,
            "rise_s": labelled.rise,
            "magnitude": labelled.magnitude,
            "kind": labelled.kind,
            "direction": labelled.direction if isinstance(labelled.direction, str) else None,
            "friction_limit_N": grasp_friction_limit_N(trial),
        },
        classified=np.asarray(classified, dtype=bool),
        config=config,
        release_input=list(s["release_input"]),
        release_event=np.asarray(s["release_event"], dtype=bool),
        new_episode=np.asarray(s["new_episode"], dtype=bool),
        armed_from_s=armed_from_s(trial),
    )
