"""The offline release-rule sweep against hand-made decision sequences."""

import math

import numpy as np
import pytest

from letgo.analysis.evaluation import (
    UNDECIDED,
    DecisionSequence,
    clopper_pearson_upper,
    first_consistent,
    release_time,
    sprt_release,
    sweep,
)

CLASSES = ("back", "front", "joint_grasp")


def episodes(t: np.ndarray, event: np.ndarray, quiet_reset_s: float = 0.3) -> np.ndarray:
    """Where the controller would start a new episode: an event after a quiet spell."""
    out, last = np.zeros(len(t), bool), -math.inf
    for k in np.flatnonzero(event):
        out[k] = t[k] - last >= quiet_reset_s
        last = t[k]
    return out


def seq(label: str, directions: list[str | None], onset: float = 0.0, must=None, dt=0.01):
    """A sequence whose frames are all events, as the controller would record them with no
    gate stopping ``back`` (its release inputs are the directions)."""
    n = len(directions)
    t = np.arange(n) * dt
    event = np.array([d is not None for d in directions])
    ll = {
        "back": [0.0, -20.0, -20.0],
        "front": [-20.0, 0.0, -20.0],
        "joint_grasp": [-20.0, -20.0, 0.0],
    }
    logp = np.array([ll[d] if d else [np.nan] * 3 for d in directions])
    return DecisionSequence(
        label, onset, label == "back" if must is None else must, t, event, directions, logp,
        CLASSES, release_input=list(directions), release_event=event,
        new_episode=episodes(t, event),
    )  # fmt: skip


def test_first_consistent_is_algorithm_1() -> None:
    s = seq("back", ["front"] * 10 + ["back"] * 30)
    d, t = first_consistent(s, 0.05, quiet_reset_s=0.3)
    assert d == "front" and t == pytest.approx(0.05)
    d, t = first_consistent(s, 0.25, quiet_reset_s=0.3, target="back")
    assert d == "back" and t == pytest.approx(0.10 + 0.25)
    assert release_time(s, t_th_s=0.25) == pytest.approx(0.10 + 0.25)  # the rule agrees
    assert first_consistent(s, 0.5, 0.3) is None
    # A quiet spell (no event frames) longer than quiet_reset_s restarts the clock.
    gap = seq("back", ["back"] * 20 + [None] * 40 + ["back"] * 20)
    assert first_consistent(gap, 0.25, 0.3) is None
    assert first_consistent(gap, 0.25, 1.0) is not None


def test_sweep_counts_accuracy_false_releases_and_times() -> None:
    sequences = [
        seq("back", [None] * 10 + ["back"] * 40, onset=0.1),
        seq("front", ["front"] * 40),
        seq("front", ["back"] * 12 + ["front"] * 40),  # a false release at t_th <= 0.11
        seq("joint_grasp", ["joint_grasp"] * 50),
    ]
    lo, hi = sweep(sequences, [0.05, 0.2], quiet_reset_s=0.3)
    assert lo.accuracy == pytest.approx(3 / 4) and hi.accuracy == 1.0
    assert lo.false_release_rate == pytest.approx(1 / 3) and hi.false_release_rate == 0.0
    assert hi.identification_mean_s == pytest.approx((0.2 + 0.2 + 0.32) / 3)
    assert hi.confusion["front"] == {"front": 2}
    assert hi.release_rate_on_pulls == 1.0
    assert lo.false_release_upper95 > lo.false_release_rate
    assert hi.identification_from_detection_mean_s == pytest.approx(hi.identification_mean_s)
    # A pull whose load change is first detected 0.1 s after its onset: 0.1 s apart.
    (late,) = sweep([seq("back", [None] * 10 + ["back"] * 40)], [0.2], 0.3)
    assert late.identification_mean_s == pytest.approx(0.3)
    assert late.identification_from_detection_mean_s == pytest.approx(0.2)


def test_a_release_before_a_sequences_pull_is_false() -> None:
    s = seq("sequence", ["back"] * 40 + [None] * 50 + ["back"] * 40, onset=0.9, must=True)
    (r,) = sweep([s], [0.25], quiet_reset_s=0.3)
    assert r.false_release_rate == 1.0 and r.release_rate_on_pulls == 0.0


def test_clopper_pearson() -> None:
    assert clopper_pearson_upper(0, 100) == pytest.approx(1 - 0.05 ** (1 / 100))
    assert clopper_pearson_upper(0, 1000) < 0.003
    assert clopper_pearson_upper(5, 5) == 1.0


def test_sprt_needs_evidence_in_proportion_to_alpha() -> None:
    s = seq("back", ["back"] * 100)
    fast = sprt_release(s, alpha=1e-2, dependence_frames=5.0)
    slow = sprt_release(s, alpha=1e-4, dependence_frames=5.0)
    assert fast is not None and slow is not None and slow > fast
    # 20 nats per frame / 5 frames: log(1/alpha) = 4.6 nats needs 2 frames.
    assert fast == pytest.approx(0.01)
    assert sprt_release(seq("front", ["front"] * 100), 1e-2, 5.0) is None
    assert UNDECIDED == "undecided" and math.isfinite(slow)


def test_the_report_counts_premature_sequence_releases_not_their_rate() -> None:
    from letgo.analysis.report import build_report

    early = seq("sequence", ["back"] * 40 + [None] * 50 + ["back"] * 40, onset=0.9, must=True)
    clean = [
        seq("sequence", ["front"] * 40 + [None] * 50 + ["back"] * 40, onset=0.9, must=True)
        for _ in range(2)
    ]
    (r,) = sweep([early, *clean], [0.25], quiet_reset_s=0.3)
    assert r.premature_releases == 1 and r.release_rate_on_pulls == 2 / 3
    report = build_report([early, *clean], "back", 0.3, 0, "test")
    assert report["sequence_trials"] == 3
    assert report["sequence_false_releases"]["0.25"] == 1  # not 1.0 * 3 sequences
    assert report["sequence_releases_on_pull"]["0.25"] == 2


def _bump(magnitude_N: float, limit_N: float, dropped: bool, direction: str) -> DecisionSequence:
    s = seq("bump", ["joint_grasp"] * 10, must=False)
    s.meta.update(
        kind="impulse", magnitude=magnitude_N, friction_limit_N=limit_N, dropped=dropped,
        direction=direction, name=f"bump-{magnitude_N}",
    )  # fmt: skip
    return s


def test_the_report_sets_bumps_against_the_grasps_friction_limit(tmp_path) -> None:
    from letgo.analysis.report import build_report, write_report

    bumps = [
        _bump(3.0, 6.0, False, "up"),
        _bump(9.0, 6.0, True, "down"),
        _bump(8.0, 5.0, False, "back"),
        _bump(7.0, 5.0, True, "down"),
    ]
    report = build_report(bumps, "back", 0.3, 2, "test")
    b = report["bumps_vs_friction_limit"]
    assert (b["n_bumps"], b["n_above_limit"]) == (4, 3)
    assert (b["dropped_above_limit"], b["dropped_below_limit"]) == (2, 0)
    assert b["dropped_ratio_min"] == pytest.approx(1.4) and b["dropped_ratio_max"] == 1.5
    assert b["held_ratio_max"] == pytest.approx(1.6)
    assert b["by_direction"]["down"] == {"above_limit": 2, "dropped": 2}
    assert b["by_direction"]["up"] == {"above_limit": 0, "dropped": 0}
    assert [d["friction_limit_N"] for d in report["dropped_trials"]] == [6.0, 5.0]
    figs = write_report(report, CLASSES, tmp_path)
    assert tmp_path / "fig_bumps_friction.png" in figs
    md = (tmp_path / "report.md").read_text()
    assert "1.50x the friction limit" in md and "down 2/2" in md
    # Without bumps (or without the limit in the metadata) there is nothing to report.
    no_bumps = build_report([seq("back", ["back"] * 40)], "back", 0.3, 0, "t")
    assert no_bumps["bumps_vs_friction_limit"] is None
