"""The fault campaign (issue 15): every injected fault kind, at several onsets, during joint
grasps, twists, bumps and backward pulls on the five shapes, each trial beside the same trial
(same object, perturbation and seed) without the fault.

``letgo faults --out DIR`` runs it and writes ``DIR/report.md``, ``report.json`` and
``trials.jsonl``; ``--draws 5`` (the default) gives 100 base trials and 2,300 trials in all.
What it measures, per fault kind: releases while the fault is active, releases after the
controller raised it (a latched fault must never release), drops, and the drops and lost
handovers the fault caused (the trial without it held, or released to the receiver).

Each base trial also runs once without a fault and with releasing off (``t_th = inf``, as the
controller holds before a handover is armed): the same grasp held through the same
perturbation. A drop with a fault that this held trial has too is what holding costs (the
grasp alone loses the object to the receiver's pull); a drop that it does not have comes
from the fault handling itself (the fault hold's feed-forward without feedback).
"""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from letgo.core.classifier import GaussianDirectionClassifier
from letgo.core.controller import ControllerConfig
from letgo.core.frames import FINGERS, JOINT_NAMES
from letgo.execution import Executor, Progress, map_trials
from letgo.sim.handover import run_trial
from letgo.sim.protocol import GRASP_FORCE_RANGE_N, perturbation
from letgo.sim.scenario import SENSOR_FAULTS, SHAPES, Trial

KINDS = (
    "nan", "frozen", "saturated", "dropout", "clock_jump", "joints_stale", "joint_offset",
    "electrode_zero",
)  # fmt: skip
"""The fault kinds, in the order their parameters are drawn. ``electrode_zero`` came last
and draws from a stream of its own (:func:`campaign_trials`), so that earlier seeds still
give the same trials and faults for the other kinds."""
CONTEXTS = ("joint_grasp", "twist", "bump", "back")
"""What the receiver does while the fault comes: the protocol's perturbations of these labels."""
PERTURBATION_ONSET_S = 0.5
FAULT_ONSETS_S = (-0.2, 0.1, 0.4)
"""Fault onsets relative to the perturbation's: before it, early in it, well into it."""


@dataclass(frozen=True)
class CampaignTrial:
    """One simulated trial of the campaign: ``base`` indexes its base trial (the one without a
    fault has ``kind`` None), all of a base's trials share its seed."""

    base: int
    context: str
    kind: str | None
    trial: Trial
    seed: int
    releasing: bool = True
    """False: the base trial held throughout, releasing off (the module docstring)."""


def _fault(rng: np.random.Generator, kind: str, onset: float) -> dict[str, Any]:
    f: dict[str, Any] = {"kind": kind, "onset": onset}
    if kind != "clock_jump":  # a clock jump lasts: the clock does not jump back
        f["duration"] = float(rng.uniform(0.2, 1.0))
    if kind in SENSOR_FAULTS:
        f["finger"] = str(rng.choice(FINGERS))
    sign = float(rng.choice([-1.0, 1.0]))
    if kind == "clock_jump":
        f["value"] = sign * float(rng.uniform(0.1, 1.0))
    if kind == "joint_offset":  # small ones too: below the jump threshold they go unnoticed
        f["joint"] = str(rng.choice(JOINT_NAMES))
        f["value"] = sign * float(rng.uniform(0.05, 0.6))
    return f


def campaign_trials(
    seed: int = 15, draws: int = 5, shapes: tuple[str, ...] = SHAPES
) -> list[CampaignTrial]:
    """``draws`` base trials per shape and context, each once without a fault, once without a
    fault and with releasing off, and once per fault kind and onset
    (``len(KINDS) * len(FAULT_ONSETS_S)``, fault parameters drawn)."""
    rng = np.random.default_rng(seed)
    out: list[CampaignTrial] = []
    base = 0
    for shape in shapes:
        for context in CONTEXTS:
            for _ in range(draws):
                trial = {
                    "name": f"{shape}-{context}-{base}",
                    "label": context,
                    "object": {"shape": shape, "mass": float(rng.uniform(0.04, 0.1))},
                    "grasp_force": float(rng.uniform(*GRASP_FORCE_RANGE_N)),
                    "sensor_noise": float(rng.uniform(0.5, 2.0)),
                    "perturbations": [perturbation(rng, context, PERTURBATION_ONSET_S)],
                }
                trial_seed = int(rng.integers(2**31))
                clean = Trial.model_validate(trial)
                out.append(CampaignTrial(base, context, None, clean, trial_seed))
                out.append(CampaignTrial(base, context, None, clean, trial_seed, False))
                own = np.random.default_rng([seed, base])  # the later kinds' stream
                for kind in KINDS:
                    for dt in FAULT_ONSETS_S:
                        r = own if kind == "electrode_zero" else rng
                        fault = _fault(r, kind, PERTURBATION_ONSET_S + dt)
                        t = Trial.model_validate({**trial, "faults": [fault]})
                        out.append(CampaignTrial(base, context, kind, t, trial_seed))
                base += 1
    return out


def _run_one(args: tuple) -> dict[str, Any]:
    ct, index, model_dict, config = args
    model = GaussianDirectionClassifier.from_dict(model_dict)
    if not ct.releasing:  # never releases, as before a handover is armed
        config = dataclasses.replace(config, t_th_s=math.inf)
    r = run_trial(ct.trial, index, ct.seed, model, config)
    row: dict[str, Any] = {
        "index": index, "base": ct.base, "context": ct.context, "kind": ct.kind,
        "releasing": ct.releasing, "shape": ct.trial.object.shape, "released": r.released,
        "release_time": r.release_time, "dropped": r.dropped, "taken": r.taken,
        "faults": r.faults,
    }  # fmt: skip
    if ct.trial.faults:
        f = ct.trial.faults[0]
        row["fault"] = f.model_dump(exclude_none=True)
        row["fault_end"] = min(f.end, r.series["t"][-1] + 0.01 if r.series["t"] else f.end)
    return row


def run_fault_campaign(
    trials: list[CampaignTrial],
    model: GaussianDirectionClassifier,
    config: ControllerConfig | None = None,
    executor: Executor | None = None,
    progress: Progress | None = None,
) -> list[dict[str, Any]]:
    """Every trial with the core in the loop; one compact row each, in order."""
    config = (config or ControllerConfig()).for_model(model)
    md = model.to_dict()
    jobs = [(ct, i, md, config) for i, ct in enumerate(trials)]
    return map_trials(_run_one, jobs, executor, progress)


def _stats(values: list[float]) -> dict[str, float | None]:
    if not values:
        return {"mean": None, "max": None}
    return {"mean": float(np.mean(values)), "max": float(np.max(values))}


def summarize(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Per fault kind (and for the trials without a fault) what the issue asks for."""
    clean = [r for r in rows if r["kind"] is None]
    baseline = {r["base"]: r for r in clean if r.get("releasing", True)}
    held = {r["base"]: r for r in clean if not r.get("releasing", True)}
    out: dict[str, Any] = {
        "trials": len(rows),
        "without_fault": {
            "trials": len(baseline),
            "faults_raised": sum(bool(r["faults"]) for r in baseline.values()),
            "released": sum(r["released"] for r in baseline.values()),
            "dropped": sum(r["dropped"] for r in baseline.values()),
        },
        "held_without_fault": {
            "trials": len(held),
            "faults_raised": sum(bool(r["faults"]) for r in held.values()),
            "dropped": sum(r["dropped"] for r in held.values()),
        },
        "by_kind": {},
    }
    for kind in KINDS:
        mine = [r for r in rows if r["kind"] == kind]
        delays, during, taken_during, after, caused, lost, detected = [], 0, 0, 0, 0, 0, 0
        beyond = 0
        for r in mine:
            f, base = r["fault"], baseline[r["base"]]
            kept = held.get(r["base"])
            t_rel = r["release_time"]
            if r["faults"]:
                detected += 1
                delays.append(r["faults"][0]["t_s"] - f["onset"])
                if r["released"] and t_rel >= r["faults"][0]["t_s"]:
                    after += 1
            if r["released"] and f["onset"] - 1e-9 <= t_rel < r["fault_end"]:
                during += 1
                taken_during += bool(r["taken"])
            if r["dropped"] and not base["dropped"]:
                caused += 1
                beyond += not (kept is not None and kept["dropped"])
            lost += base["taken"] and not r["taken"]
        out["by_kind"][kind] = {
            "trials": len(mine),
            "detected": detected,
            "time_to_detect_s": _stats(delays),
            "released_during_fault": during,
            "of_them_taken": taken_during,
            "released_after_detection": after,
            "dropped": sum(r["dropped"] for r in mine),
            "drops_the_fault_caused": caused,
            "of_them_beyond_holding": beyond,
            "handovers_held_instead": lost,
        }
    return out


def _fmt(x: float | None, unit: str = "") -> str:
    return "-" if x is None else f"{x:.3f}{unit}"


def write_report(rows: list[dict[str, Any]], out_dir: Path, command: str) -> dict[str, Any]:
    """``report.json``, ``report.md`` and ``trials.jsonl`` in ``out_dir``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    summary = summarize(rows)
    summary["command"] = command
    (out_dir / "report.json").write_text(json.dumps(summary, indent=2) + "\n")
    with (out_dir / "trials.jsonl").open("w") as fh:
        for r in rows:
            fh.write(json.dumps(r) + "\n")
    base = summary["without_fault"]
    onsets = ", ".join(f"{x:+.1f}" for x in FAULT_ONSETS_S)
    kept = summary["held_without_fault"]
    lines = [
        "# Fault campaign",
        "",
        f"`{command}`: {summary['trials']} trials, {base['trials']} base trials (joint grasps,",
        "twists, bumps and backward pulls on the five shapes) each once without a fault, once",
        "without a fault and releasing off, and once per fault kind at",
        f"{len(FAULT_ONSETS_S)} onsets ({onsets} s from the perturbation's onset);",
        "`letgo.sim.fault_campaign`, faults as in docs/scenarios.md. Times in seconds.",
        "",
        f"Without a fault: {base['faults_raised']} faults raised, {base['released']} released, "
        f"{base['dropped']} dropped. Without a fault and releasing off (held throughout): "
        f"{kept['faults_raised']} faults raised, {kept['dropped']} dropped.",
        "",
        "| kind | trials | detected | time to detect (mean / max) | released during the fault "
        "(taken) | released after detection | drops | drops the fault caused (beyond "
        "holding) | handovers held instead |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for kind, k in summary["by_kind"].items():
        t = k["time_to_detect_s"]
        lines.append(
            f"| `{kind}` | {k['trials']} | {k['detected']} | {_fmt(t['mean'])} / {_fmt(t['max'])} "
            f"| {k['released_during_fault']} ({k['of_them_taken']}) | "
            f"{k['released_after_detection']} | {k['dropped']} | {k['drops_the_fault_caused']} "
            f"({k['of_them_beyond_holding']}) | "
            f"{k['handovers_held_instead']} |"
        )
    lines += [
        "",
        '"Released during the fault" counts releases between its onset and its end (a clock',
        'jump lasts to the end of the trial); "taken": of them, the receiver was pulling back',
        'and took the object. "Drops the fault caused": dropped, where the same trial without',
        'the fault did not drop; "beyond holding": of them, those the same trial held without',
        "a fault (releasing off) did not drop either, the drops of the fault handling itself;",
        'the others are what holding costs. "Handovers held instead": the trial without the',
        "fault was taken by the receiver, this one was not (the fault held it).",
        "",
    ]
    (out_dir / "report.md").write_text("\n".join(lines))
    return summary
