"""Handover outcomes as the receiver sees them, from trials run live (releasing on).

A must-release trial succeeds only when the receiver takes the object; a release the receiver
cannot take is a drop. A must-not-release trial fails on a release or a drop at any time; a
Sect. 3.3 sequence fails the same way when it releases before its pull. Trials whose grasp
did not hold the object at calibration are counted apart: no handover began.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from letgo.analysis.evaluation import DecisionSequence, clopper_pearson_upper, release_time
from letgo.sim.handover import SimConfig, TrialResult
from letgo.sim.protocol import (
    BEFORE_THE_PULL,
    MUST_RELEASE,
    labelled_perturbation,
    must_release,
)
from letgo.sim.scenario import Trial

LIVE_HEADLINE = (
    "handover_success_rate", "false_release_rate", "drop_rate", "release_time_after_onset_s",
    "release_time_after_detection_s", "by_shape", "live_offline_agreement",
)  # fmt: skip
"""The live measures report.json carries at its top level (all of them under ``live``)."""

LiveTrial = tuple[int | None, Trial, TrialResult]
"""``letgo.sim.campaign.Evaluation.live``: (index of its sequence or None, trial, result)."""


def _first_detection_s(result: TrialResult, onset_s: float) -> float | None:
    """The first frame at or after ``onset_s`` whose load-force change was an event."""
    s = result.series
    return next(
        (t for t, ev in zip(s["t"], s["event"], strict=True) if ev and t >= onset_s - 1e-9), None
    )


def _mean_3sd(values: Sequence[float]) -> dict[str, float]:
    v = np.asarray(values, dtype=np.float64)
    if not len(v):
        return {"mean": math.nan, "mean_plus_3sd": math.nan}
    return {"mean": float(v.mean()), "mean_plus_3sd": float(v.mean() + 3 * v.std())}


HANDOVER_STAGES = (
    "taken", "released_not_taken", "lost_before_the_pull", "never_detected", "never_back",
    "back_gated", "back_not_long_enough",
)  # fmt: skip
"""Where a must-release trial ended, in the order of the pipeline (:func:`handover_stage`)."""


def handover_stage(trial: Trial, result: TrialResult) -> str:
    """Where a must-release trial held at calibration ended, read off its live series over
    the labelled pull (onset to end):

    * ``taken``: handed over; ``released_not_taken``: released, and the object fell;
    * ``lost_before_the_pull``: dropped, with no frame classified during the pull;
    * ``never_detected``: no frame of the pull was classified (no load-force change, Eq. 6);
    * ``never_back``: classified, but never as the release direction (Eq. 7-8's MAP);
    * ``back_gated``: ``back`` was the MAP, but every such frame reached the release rule
      as a gate's ``<returning>`` or ``<struck>`` (the pull's size or angle, a lost contact,
      the grip reflex; ``HandoverController.step``);
    * ``back_not_long_enough``: ``back`` reached the rule, but never long enough or only in a
      locked episode (``t_th``, the event frames, the lock; ``letgo.core.release``).
    """
    if result.taken:
        return "taken"
    if result.released:
        return "released_not_taken"
    pull = labelled_perturbation(trial)
    s = result.series
    end = pull.onset + pull.duration
    window = [k for k, t in enumerate(s["t"]) if pull.onset - 1e-9 <= t <= end + 1e-9]
    classified = [k for k in window if s["classified"][k]]
    if not classified:
        return "lost_before_the_pull" if result.dropped else "never_detected"
    if not any(s["direction"][k] == "back" for k in classified):
        return "never_back"
    if not any(s["release_input"][k] == "back" for k in window):
        return "back_gated"
    return "back_not_long_enough"


def handover_stages(rows: Sequence[tuple[Trial, TrialResult]]) -> dict[str, int]:
    """How many must-release trials ended at each of :data:`HANDOVER_STAGES`."""
    out = dict.fromkeys(HANDOVER_STAGES, 0)
    for trial, r in rows:
        if must_release(trial):
            out[handover_stage(trial, r)] += 1
    return out


def _measures(rows: Sequence[tuple[Trial, TrialResult]]) -> dict[str, Any]:
    """The receiver's measures over live trials held at calibration (module docstring)."""
    n_release = taken = n_no = false = dropped = 0
    onset_times, detection_times, drop_ratios = [], [], []
    for trial, r in rows:
        pull = labelled_perturbation(trial)
        dropped += r.dropped or (r.released and not r.taken)
        if r.dropped and not r.released:  # lost from the grasp, not let go
            limit = r.hold_limit_N  # NaN in results written before it was recorded
            drop_ratios.append(r.peak_load_N / limit if limit != 0 else math.inf)
        if must_release(trial):
            n_release += 1
            early = r.released and r.release_time is not None and r.release_time < pull.onset
            if trial.label in BEFORE_THE_PULL:  # its phases before the pull must not release
                n_no += 1
                false += early
            if r.taken and not early:
                taken += 1
                assert r.release_time is not None
                onset_times.append(r.release_time - pull.onset)
                seen = _first_detection_s(r, pull.onset)
                if seen is not None:
                    detection_times.append(r.release_time - seen)
        else:
            n_no += 1
            false += r.released
    return {
        "n_trials": len(rows),
        "n_must_release": n_release,
        "handover_success_rate": taken / n_release if n_release else math.nan,
        "false_release_rate": false / n_no if n_no else math.nan,
        "false_releases": false,
        "false_release_upper95": clopper_pearson_upper(false, n_no) if n_no else math.nan,
        "n_must_not_release_phases": n_no,
        "drop_rate": dropped / len(rows) if rows else math.nan,
        "drops": dropped,
        # Lost from the grasp (not released), and of those the ones whose largest load the
        # hand could have held with every contact at the effort limits (issue #14's target).
        "drops_from_the_grasp": len(drop_ratios),
        "drops_within_effort_limits": sum(x < 1.0 for x in drop_ratios),
        "drop_load_to_limit_max": max(
            (x for x in drop_ratios if not math.isnan(x)), default=math.nan
        ),
        "release_time_after_onset_s": _mean_3sd(onset_times),
        "release_time_after_detection_s": _mean_3sd(detection_times),
        "must_release_ended": handover_stages(rows),
    }


def insist_measures(rows: Sequence[tuple[Trial, TrialResult]]) -> dict[str, Any]:
    """Receivers who pull harder until the object comes (``insist``): how many were handed
    the object, how soon after they began, and how hard they were pulling when it came."""
    mine = [(t, r) for t, r in rows if labelled_perturbation(t).kind == "insist"]
    taken = [(t, r) for t, r in mine if r.taken and r.release_time is not None]
    forces = [r.release_force_N for _, r in taken if r.release_force_N is not None]
    return {
        "n_trials": len(mine),
        "handover_success_rate": len(taken) / len(mine) if mine else math.nan,
        "release_time_after_onset_s": _mean_3sd(
            [r.release_time - labelled_perturbation(t).onset for t, r in taken]  # type: ignore[operator]
        ),
        "release_force_N": {
            "mean": float(np.mean(forces)) if forces else math.nan,
            "max": float(np.max(forces)) if forces else math.nan,
        },
    }


def _calibration_refused(r: TrialResult) -> bool:
    """Not held at calibration although the grasp still held the object: the calibration
    refused it (a fingertip's force read too weak or unsteady), the object did not fall."""
    return not r.held_at_calibration and not r.dropped


def live_report(
    live: Sequence[LiveTrial],
    sequences: Sequence[DecisionSequence],
    frame_period_s: float = SimConfig().frame_period_s,
) -> dict[str, Any]:
    """report.json's live measures at the configuration's own rule: the receiver's measures
    (:func:`_measures`), overall and ``by_shape``, and ``live_offline_agreement``: the share
    of live trials whose release decision and time (within one frame) the offline replay of
    their recording (:func:`letgo.analysis.evaluation.release_time`) reproduces."""
    held = [(t, r) for _, t, r in live if r.error is None and r.held_at_calibration]
    out = _measures(held)
    out["by_shape"] = {
        shape: {
            **_measures([(t, r) for t, r in held if t.object.shape == shape]),
            "n_not_held_at_calibration": sum(
                1 for _, t, r in live if t.object.shape == shape and not r.held_at_calibration
            ),
            "n_calibration_refused": sum(
                1 for _, t, r in live if t.object.shape == shape and _calibration_refused(r)
            ),
        }
        for shape in sorted({t.object.shape for _, t, _ in live})
    }
    out["insist"] = insist_measures(held)
    out["approach"] = _measures([(t, r) for t, r in held if t.approach is not None])
    agree = compared = 0
    disagreements = []
    for at, trial, r in live:
        if at is None or r.error is not None or not r.held_at_calibration:
            continue
        offline = release_time(sequences[at])
        compared += 1
        same = (offline is None) == (r.release_time is None) and (
            offline is None or abs(offline - r.release_time) <= frame_period_s + 1e-6  # type: ignore[operator]
        )
        agree += same
        if not same:
            disagreements.append(
                {
                    "trial": r.trial,
                    "name": trial.name,
                    "live_s": r.release_time,
                    "offline_s": offline,
                }
            )
    out["n_live"] = len(live)
    out["n_live_compared"] = compared
    out["live_offline_agreement"] = agree / compared if compared else math.nan
    out["live_offline_disagreements"] = disagreements
    out["n_not_held_at_calibration"] = sum(1 for _, _, r in live if not r.held_at_calibration)
    # Of those, the grasps that still held the object: the calibration refused them.
    out["n_calibration_refused"] = sum(1 for _, _, r in live if _calibration_refused(r))
    out["n_failed"] = sum(1 for _, _, r in live if r.error is not None)
    return out


LIVE_FIELDS = ("released", "release_time", "dropped", "taken", "false_release",
               "peak_load_N", "hold_limit_N", "fault")  # fmt: skip
"""A live trial's outcome in ``trials.jsonl`` (its ``live`` entry), as ``results.jsonl``."""


def trial_rows(
    sequences: Sequence[DecisionSequence],
    not_held: Sequence[tuple[int, TrialResult]] = (),
    live: Sequence[tuple[int | None, Trial, TrialResult]] = (),
) -> list[dict[str, Any]]:
    """``trials.jsonl``: every trial's offline outcome at the configuration's ``t_th``, in
    scenario order; ``release_time_s`` on the clock of ``letgo simulate``'s ``release_time``.
    A trial not held at calibration is listed too (never released, ``held_at_calibration``
    false); a trial that failed has no outcome. A trial that also ran live (``live``, as
    :class:`letgo.sim.campaign.Evaluation` keeps them) carries its live outcome under
    ``"live"`` (:data:`LIVE_FIELDS`), so two runs of one draw compare trial by trial."""
    rows = [
        {
            "trial": r.trial,
            "scenario": source,
            "name": r.name,
            "object": r.object,
            "must_release": r.label in MUST_RELEASE,
            "released": False,
            "release_time_s": None,
            "held_at_calibration": False,
        }
        for source, r in not_held
    ]
    for s in sequences:
        t = release_time(s)
        rows.append(
            {
                "trial": s.meta.get("trial"),
                "scenario": s.meta.get("scenario", 0),
                "name": s.meta.get("name"),
                "object": s.meta.get("object"),
                "must_release": s.must_release,
                "released": t is not None,
                "release_time_s": t,
                "held_at_calibration": True,
            }
        )
    outcome = {
        (r.name, r.trial): {k: _plain(getattr(r, k)) for k in LIVE_FIELDS}
        for _, _, r in live
        if r.held_at_calibration and r.error is None
    }
    for row in rows:
        if (row["name"], row["trial"]) in outcome:
            row["live"] = outcome[(row["name"], row["trial"])]
    return sorted(rows, key=lambda row: (row["scenario"], row["trial"]))


def _plain(x: Any) -> Any:
    """JSON's value of a result field (NaN, which JSON lacks, as null)."""
    return None if isinstance(x, float) and math.isnan(x) else x
