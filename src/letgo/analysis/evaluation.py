"""Offline evaluation of release rules over recorded decision sequences (paper Sect. 3.2).

The classifier's posterior and MAP direction do not depend on the release rule, so each trial
is simulated (or replayed) **once** with releasing disabled and its per-frame sequence —
time, event flag, MAP direction, posterior — is swept under every rule afterwards. This is
what makes a ``t_th`` sweep over a thousand trials cheap.

A release is never rebuilt here: :func:`release_time` builds the controller's own rule
(:func:`letgo.core.controller.release_rule`) and feeds it what the controller recorded it gave its
rule on each frame (``StepResult.release_input``, ``release_event``, ``new_episode``): the
gates, the lock and the rule are the live controller's code, and only ``t_th`` (or the rule)
changes between sweeps. The gated inputs do not depend on ``t_th``.

The *decision* of a trial at a given ``t_th`` (the paper's identification, Tables 1-2)
is the first **pulling direction** that stays the MAP class for ``t_th`` from the perturbation's
onset; a trial in which no direction is ever identified is decided as the first holding state
that was (``joint_grasp``, then ``relax``), else ``undecided``. Holding states do not end the
identification: the paper's tables, too, count a pull as "joint grasp" when its direction was
never identified. Releases count from the start of the handover, whatever came first.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy import stats

from letgo.core.controller import ControllerConfig, release_rule
from letgo.core.release import SequentialReleaseRule

UNDECIDED = "undecided"


@dataclass
class DecisionSequence:
    """One trial's per-frame classification, with its ground truth.

    Attributes:
        label: the true class (a model class, or e.g. ``twist``/``bump`` for trials that must
            not release and are no class of the model).
        onset_s: when the labelled perturbation began (identification times count from here).
        must_release: whether releasing is right in this trial.
        t_s, event, direction: per frame; ``direction`` is the MAP class on event frames.
        log_posterior: ``(n, n_classes)`` per frame (NaN rows where no update happened).
        classes: the model's classes.
    """

    label: str
    onset_s: float
    must_release: bool
    t_s: NDArray[np.float64]
    event: NDArray[np.bool_]
    direction: list[str | None]
    log_posterior: NDArray[np.float64]
    classes: tuple[str, ...]
    meta: dict[str, Any] = field(default_factory=dict)
    classified: NDArray[np.bool_] | None = None
    """The frames on which the classifier updated (``StepResult.classified``): with
    ``ControllerConfig.classify_on="episode"`` also frames without an event; default:
    ``event``. Episodes still begin at events."""
    config: ControllerConfig = field(default_factory=ControllerConfig.paper)
    """The controller settings the trial ran with: its release rule is built from them
    (:func:`letgo.core.controller.release_rule`, with the swept ``t_th``)."""
    release_input: list[str | None] | None = None
    """Per frame, what the controller passed to its release rule (``StepResult.
    release_input``: the gated direction, or None where the rule was not updated)."""
    release_event: NDArray[np.bool_] | None = None
    """Per frame, the event flag of that update (``StepResult.release_event``)."""
    new_episode: NDArray[np.bool_] | None = None
    """Per frame, whether the controller started a new episode (``StepResult.new_episode``)."""
    armed_from_s: float = -math.inf
    """When the handover was armed (after an approach): the controller, restarted then with
    its handover configuration, fed the armed rule only the frames from then on."""

    def updated(self) -> NDArray[np.bool_]:
        """Per frame, whether the posterior and the release rule were updated."""
        return self.event if self.classified is None else self.classified


HOLDING_STATES = ("joint_grasp", "relax")


def decide(seq: DecisionSequence, t_th_s: float, quiet_reset_s: float) -> tuple[str, float] | None:
    """The trial's decision (module docstring): a pulling direction first, else a holding
    state."""
    directional = tuple(c for c in seq.classes if c not in HOLDING_STATES)
    found = first_consistent(seq, t_th_s, quiet_reset_s, directional, from_s=seq.onset_s)
    if found is not None:
        return found
    for state in HOLDING_STATES:
        if state in seq.classes:
            found = first_consistent(seq, t_th_s, quiet_reset_s, (state,), from_s=seq.onset_s)
            if found is not None:
                return found
    return None


def first_consistent(
    seq: DecisionSequence,
    t_th_s: float,
    quiet_reset_s: float,
    target: str | tuple[str, ...] | None = None,
    from_s: float = -math.inf,
) -> tuple[str, float] | None:
    """The first (direction, time) at which one direction has been the MAP class on event
    frames for ``t_th_s`` (restarting at each change of direction and each new episode), as
    Algorithm 1 lines 16-21 do: the identification (Tables 1-2), not the release
    (:func:`release_time`). With ``target`` only that direction (or tuple of classes)
    decides. Frames before ``from_s`` are ignored."""
    targets = (target,) if isinstance(target, str) else target
    current: str | None = None
    t_star = 0.0
    last_event = -math.inf
    n_events = 0
    m = seq.config.release_min_event_frames
    for t, ev, up, d in zip(seq.t_s, seq.event, seq.updated(), seq.direction, strict=True):
        if not up or d is None or t < from_s:
            continue
        if ev:  # episodes begin at load-force changes only, as in the controller
            if t - last_event >= quiet_reset_s:
                current = None
            last_event = t
        if d != current:
            current, t_star, n_events = d, t, 0
        n_events += bool(ev)
        held = t - t_star >= t_th_s - 1e-9
        if n_events >= m and held and (targets is None or d in targets):
            return d, float(t)
    return None


def release_time(seq: DecisionSequence, **changes: Any) -> float | None:
    """When the controller's own release rule (:func:`letgo.core.controller.release_rule`, from
    ``seq.config`` with ``changes``, e.g. ``t_th_s``) releases on the frames the controller
    recorded: at each frame a new episode where it began one, and the update it made, with
    the direction it passed (every gate already applied live), or None. The sequential rule
    gets the recorded posterior's logarithm."""
    if seq.release_input is None or seq.new_episode is None or seq.release_event is None:
        raise ValueError("the sequence lacks the controller's release inputs")
    config = replace(seq.config, **changes)
    rule = release_rule(config, seq.classes)
    sequential = isinstance(rule, SequentialReleaseRule)
    for t, new, given, ev, lp in zip(
        seq.t_s, seq.new_episode, seq.release_input, seq.release_event, seq.log_posterior,
        strict=True,
    ):  # fmt: skip
        if t < seq.armed_from_s - 1e-9:  # before the arming: the idle rule, not this one
            continue
        if new:
            rule.new_episode()
        if given is not None and rule.update(
            float(t), given, bool(ev), lp.tolist() if sequential else None
        ):
            return float(t)
    return None


def sprt_release(seq: DecisionSequence, alpha: float, dependence_frames: float) -> float | None:
    """Beyond the paper: the sequential rule (:class:`letgo.core.release.SequentialReleaseRule`,
    ``release_rule="sequential"``) over the recorded frames, the release time or None."""
    return release_time(
        seq, release_rule="sequential", sequential_alpha=alpha,
        sequential_dependence_frames=dependence_frames,
    )  # fmt: skip


def clopper_pearson_upper(k: int, n: int, confidence: float = 0.95) -> float:
    """One-sided upper confidence bound of a binomial rate (exact)."""
    if n == 0:
        return 1.0
    if k >= n:
        return 1.0
    return float(stats.beta.ppf(confidence, k + 1, n - k))


@dataclass
class SweepResult:
    t_th_s: float
    accuracy: float
    false_release_rate: float
    false_release_upper95: float
    identification_mean_s: float
    identification_mean_plus_3sd_s: float
    confusion: dict[str, dict[str, int]]
    release_rate_on_pulls: float
    release_time_mean_s: float = math.nan
    """Mean time from the pull's onset to the release, over the pulls released."""
    premature_releases: int = 0
    identification_from_detection_mean_s: float = math.nan
    """Mean identification time counted from the first frame at or after the onset whose
    load-force change exceeded ``f_th`` (Eq. 6): what a hand without a force sensor on the
    object can time, and perhaps what the paper's "since the perturbation force is first
    applied" measured."""
    """Trials that must release on their pull (Sect. 3.3 sequences) but released before it;
    they count among the false releases."""


def sweep(
    sequences: Sequence[DecisionSequence],
    t_th_values: Sequence[float],
    quiet_reset_s: float,
) -> list[SweepResult]:
    """The ``t_th`` rule at every ``t_th`` over the same sequences."""
    out = []
    rows = sorted({s.label for s in sequences})
    for t_th in t_th_values:
        confusion: dict[str, dict[str, int]] = {r: {} for r in rows}
        correct = n_scored = 0
        false_rel = n_no = 0
        pulls_released = n_pulls = 0
        id_times, release_times, from_detection = [], [], []
        n_premature = 0
        for s in sequences:
            # Identification counts from the labelled perturbation's onset (as the paper's
            # Fig. 7 does); releases count from the start of the handover.
            first = decide(s, t_th, quiet_reset_s)
            decided = first[0] if first else UNDECIDED
            confusion[s.label][decided] = confusion[s.label].get(decided, 0) + 1
            if s.label in s.classes:
                n_scored += 1
                if decided == s.label:
                    correct += 1
                    if first is not None and s.label not in HOLDING_STATES:
                        id_times.append(first[1] - s.onset_s)
                        detected = s.t_s[s.event & (s.t_s >= s.onset_s)]
                        if len(detected):
                            from_detection.append(first[1] - float(detected[0]))
            rel = release_time(s, t_th_s=t_th)
            if s.must_release:
                n_pulls += 1
                # Released before the pull began (a sequence's earlier perturbation): false.
                premature = rel is not None and rel < s.onset_s
                pulls_released += rel is not None and not premature
                if rel is not None and not premature:
                    release_times.append(rel - s.onset_s)
                n_no += premature
                false_rel += premature
                n_premature += premature
            else:
                n_no += 1
                false_rel += rel is not None
        ids = np.array(id_times)
        out.append(
            SweepResult(
                t_th_s=float(t_th),
                accuracy=correct / max(n_scored, 1),
                false_release_rate=false_rel / max(n_no, 1),
                false_release_upper95=clopper_pearson_upper(false_rel, n_no),
                identification_mean_s=float(ids.mean()) if len(ids) else math.nan,
                identification_mean_plus_3sd_s=float(ids.mean() + 3 * ids.std())
                if len(ids)
                else math.nan,
                confusion=confusion,
                release_rate_on_pulls=pulls_released / max(n_pulls, 1),
                release_time_mean_s=float(np.mean(release_times)) if release_times else math.nan,
                premature_releases=n_premature,
                identification_from_detection_mean_s=(
                    float(np.mean(from_detection)) if from_detection else math.nan
                ),
            )
        )
    return out


def sprt_summary(
    sequences: Sequence[DecisionSequence], alpha: float, dependence_frames: float
) -> dict[str, float]:
    false_rel = n_no = released = n_pulls = 0
    times = []
    for s in sequences:
        t = sprt_release(s, alpha, dependence_frames)
        if s.must_release:
            n_pulls += 1
            if t is not None and t < s.onset_s:
                n_no += 1
                false_rel += 1
            elif t is not None:
                released += 1
                times.append(t - s.onset_s)
        else:
            n_no += 1
            false_rel += t is not None
    tt = np.array(times)
    return {
        "alpha": alpha,
        "dependence_frames": dependence_frames,
        "release_rate_on_pulls": released / max(n_pulls, 1),
        "false_release_rate": false_rel / max(n_no, 1),
        "false_release_upper95": clopper_pearson_upper(false_rel, n_no),
        "release_time_mean_s": float(tt.mean()) if len(tt) else math.nan,
        "release_time_mean_plus_3sd_s": float(tt.mean() + 3 * tt.std()) if len(tt) else math.nan,
    }
