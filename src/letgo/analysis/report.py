"""The evaluation report: ``report.json``, ``report.md`` and figures like the paper's Fig. 7-8
and Tables 1-2."""

from __future__ import annotations

import itertools
import json
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from letgo.analysis.evaluation import (
    HOLDING_STATES,
    UNDECIDED,
    DecisionSequence,
    decide,
    sprt_summary,
    sweep,
)

T_TH_VALUES = tuple(round(x, 2) for x in np.arange(0.0, 0.51, 0.05))
SPRT_ALPHAS = (1e-2, 1e-3, 1e-4)


RISE_BINS_S = (0.0, 0.35, 0.5, 0.65, math.inf)
"""Edges of the pulls' rise-time bins of the identification-time breakdown."""


def _key(t: float) -> str:
    return f"{t:.2f}"


def identification_by_rise(
    sequences: Sequence[DecisionSequence], quiet_reset_s: float, t_th_s: float = 0.25
) -> dict[str, Any]:
    """Identification times of the correctly identified pulls, by how long the pull took to
    rise to its full force (``meta["rise_s"]``), at ``t_th_s`` and at ``t_th = 0`` (the time
    the direction first took over). A slow pull is identified late whatever the rule: the
    force must first grow out of the joint grasp's range."""
    rows: list[tuple[float, float, float]] = []
    for s in sequences:
        rise = s.meta.get("rise_s")
        if rise is None or s.label not in s.classes or s.label in HOLDING_STATES:
            continue
        late, first = decide(s, t_th_s, quiet_reset_s), decide(s, 0.0, quiet_reset_s)
        if late is not None and late[0] == s.label and first is not None:
            rows.append((float(rise), late[1] - s.onset_s, first[1] - s.onset_s))
    bins = []
    for lo, hi in itertools.pairwise(RISE_BINS_S):
        sel = [r for r in rows if lo <= r[0] < hi]
        bins.append(
            {
                "rise_s": [lo, hi],
                "n": len(sel),
                "identification_time_mean_s": float(np.mean([r[1] for r in sel]))
                if sel
                else math.nan,
                "first_direction_mean_s": float(np.mean([r[2] for r in sel])) if sel else math.nan,
            }
        )
    return {"t_th_s": t_th_s, "bins": bins, "points": rows}


def bumps_vs_friction(sequences: Sequence[DecisionSequence]) -> dict[str, Any] | None:
    """The bumps (``impulse`` perturbations) of trials that must not release, against the
    grasp's friction limit (``meta["friction_limit_N"]``, ``3 mu s``): how many exceeded it,
    how many of those and of the others dropped, per direction too, and the ratios bump /
    limit of the dropped and the held. A bump beyond the limit must be carried by the finger
    joints or the hand's links, within the few frames a short bump lasts."""
    bumps = [
        (
            float(s.meta["magnitude"]),
            float(s.meta["friction_limit_N"]),
            bool(s.meta.get("dropped")),
            s.meta.get("direction") or "other",
        )
        for s in sequences
        if s.meta.get("kind") == "impulse" and s.meta.get("friction_limit_N") and not s.must_release
    ]
    if not bumps:
        return None
    dropped, held = [], []
    by_direction: dict[str, dict[str, int]] = {}
    for force, limit, fell, direction in bumps:
        (dropped if fell else held).append(force / limit)
        row = by_direction.setdefault(direction, {"above_limit": 0, "dropped": 0})
        row["above_limit"] += force > limit
        row["dropped"] += fell
    return {
        "n_bumps": len(bumps),
        "n_above_limit": sum(r["above_limit"] for r in by_direction.values()),
        "dropped_above_limit": sum(r > 1.0 for r in dropped),
        "dropped_below_limit": sum(r <= 1.0 for r in dropped),
        "dropped_ratio_min": min(dropped, default=None),
        "dropped_ratio_max": max(dropped, default=None),
        "held_ratio_max": max(held, default=None),
        "by_direction": dict(sorted(by_direction.items())),
        "points": [list(b) for b in bumps],  # bump N, limit N, dropped, direction
    }


def build_report(
    sequences: Sequence[DecisionSequence],
    target: str,
    quiet_reset_s: float,
    drops: int,
    command: str,
    dependence_frames: float = 5.0,
) -> dict[str, Any]:
    results = sweep(sequences, T_TH_VALUES, quiet_reset_s)
    by = {_key(r.t_th_s): r for r in results}
    seq = [s for s in sequences if s.label == "sequence"]
    seq_results = sweep(seq, T_TH_VALUES, quiet_reset_s) if seq else []
    per_object: dict[str, Any] = {}
    for obj in sorted({s.meta.get("object", "?") for s in sequences}):
        subset = [s for s in sequences if s.meta.get("object") == obj]
        r = sweep(subset, (0.25,), quiet_reset_s)[0]
        per_object[obj] = {
            "n_trials": len(subset),
            "accuracy": r.accuracy,
            "false_release_rate": r.false_release_rate,
            "identification_time_mean_s": r.identification_mean_s,
        }
    n_no = sum(1 for s in sequences if not s.must_release)
    report: dict[str, Any] = {
        "command": command,
        "n_trials": len(sequences),
        "n_must_not_release": n_no,
        "release_direction": target,
        "t_th_values": [_key(t) for t in T_TH_VALUES],
        "accuracy_by_tth": {k: r.accuracy for k, r in by.items()},
        "false_release_rate_by_tth": {k: r.false_release_rate for k, r in by.items()},
        "false_release_upper95_by_tth": {k: r.false_release_upper95 for k, r in by.items()},
        "release_rate_on_pulls_by_tth": {k: r.release_rate_on_pulls for k, r in by.items()},
        "release_time_mean_s_by_tth": {k: r.release_time_mean_s for k, r in by.items()},
        "identification_time_mean_s_by_tth": {k: r.identification_mean_s for k, r in by.items()},
        "identification_time_mean_plus_3sd_s_by_tth": {
            k: r.identification_mean_plus_3sd_s for k, r in by.items()
        },
        "identification_time_from_detection_mean_s_by_tth": {
            k: r.identification_from_detection_mean_s for k, r in by.items()
        },
        "confusion_by_tth": {k: r.confusion for k, r in by.items()},
        "drops": drops,
        "dropped_trials": [
            {
                "name": s.meta.get("name"),
                "label": s.label,
                "magnitude": s.meta.get("magnitude"),
                "friction_limit_N": s.meta.get("friction_limit_N"),
            }
            for s in sequences
            if s.meta.get("dropped") and not s.must_release
        ],
        "bumps_vs_friction_limit": bumps_vs_friction(sequences),
        "sequence_trials": len(seq),
        "sequence_false_releases": {_key(r.t_th_s): r.premature_releases for r in seq_results},
        "sequence_releases_on_pull": {
            _key(r.t_th_s): round(r.release_rate_on_pulls * len(seq)) for r in seq_results
        },
        "per_object_at_0.25": per_object,
        "identification_by_rise_at_0.25": identification_by_rise(sequences, quiet_reset_s),
        "sprt": [sprt_summary(sequences, a, dependence_frames) for a in SPRT_ALPHAS],
    }
    return report


def _friction_line(b: dict[str, Any] | None) -> list[str]:
    """The report.md line on bumps against the grasp's friction limit (none without bumps)."""
    if not b:
        return []
    line = (
        f"- bumps against the grasp's friction limit (3 mu x squeeze per finger): "
        f"{b['n_above_limit']} of {b['n_bumps']} exceeded it; drops above it "
        f"{b['dropped_above_limit']}, below it {b['dropped_below_limit']}"
    )
    lo, hi = b["dropped_ratio_min"], b["dropped_ratio_max"]
    if lo is not None:
        span = f"{lo:.2f}" if f"{lo:.2f}" == f"{hi:.2f}" else f"{lo:.2f}-{hi:.2f}"
        line += f"; dropped at {span} times the limit"
    if b["held_ratio_max"] is not None:
        line += f", held at up to {b['held_ratio_max']:.2f}"
    dirs = b.get("by_direction") or {}
    if dirs:
        line += "; dropped / above the limit by direction: " + ", ".join(
            f"{k} {v['dropped']}/{v['above_limit']}" for k, v in dirs.items()
        )
    return [line]


def _live_lines(live: dict[str, Any] | None) -> list[str]:
    """report.md's section on the trials run live (releasing on, the configured rule)."""
    if not live:
        return []

    def num(x: float | None, spec: str = ".3f", scale: float = 1.0) -> str:
        return "-" if x is None or not math.isfinite(x) else f"{scale * x:{spec}}"

    def row(name: str, m: dict[str, Any]) -> str:
        on, det = m["release_time_after_onset_s"], m["release_time_after_detection_s"]
        return (
            f"| {name} | {m['n_trials']} | {num(m['handover_success_rate'], '.1f', 100)} "
            f"| {m['false_releases']} of {m['n_must_not_release_phases']} "
            f"(bound {num(m['false_release_upper95'], '.2f', 100)} %) "
            f"| {m['drops']} | {m.get('drops_within_effort_limits', '-')} of "
            f"{m.get('drops_from_the_grasp', '-')} "
            f"| {num(on['mean'])} ({num(on['mean_plus_3sd'])}) "
            f"| {num(det['mean'])} ({num(det['mean_plus_3sd'])}) |"
        )

    out = [
        "",
        "## Live, as the receiver sees it",
        "",
        f"{live['n_live']} trials run live (releasing on, the configured rule); a handover "
        "succeeds only when the receiver takes the object, a release it cannot take is a drop; "
        "a sequence's phases before its pull count among those that must not release. "
        f"Not held at calibration (left out of the rates): {live['n_not_held_at_calibration']}"
        f" (of them the calibration refused {live.get('n_calibration_refused', '-')} grasps "
        "that still held the object: a fingertip's force read too weak or unsteady); "
        f"failed with an error: {live['n_failed']}. The offline replay of their recordings "
        "decided the same, on the same frame, in "
        f"{num(live['live_offline_agreement'], '.1f', 100)} % "
        f"of {live['n_live_compared']}.",
        "",
        "| shape | trials | handed over (%) | false releases (95% bound) | drops "
        "| lost from the grasp: within the effort limits of all | release after onset, "
        "mean (mean + 3 sd) (s) | after detection (s) |",
        "|---|---|---|---|---|---|---|---|",
        row("all", live),
    ]
    out += [row(k, v) for k, v in live["by_shape"].items()]
    out += [
        "",
        "A drop lost from the grasp is within the effort limits when the largest load before it "
        "(the receiver's force and the weight) was below what the pinch could hold by friction "
        "with every contact squeezed to the effort limits (`TrialResult.hold_limit_N`); the "
        "largest ratio of load to that limit among the drops: "
        f"{num(live.get('drop_load_to_limit_max'), '.2f')}.",
    ]
    ended = live.get("must_release_ended")
    if ended:
        stages = list(ended)
        out += [
            "",
            "Where the must-release trials ended (`letgo.sim.outcomes.handover_stage`): taken; "
            "released and fallen; lost before the pull was classified; the pull never "
            "detected; never classified `back`; `back` only behind a gate; `back` never long "
            "enough or locked.",
            "",
            "| shape | " + " | ".join(stages) + " |",
            "|---|" + "---|" * len(stages),
            "| all | " + " | ".join(str(ended[k]) for k in stages) + " |",
        ]
        out += [
            f"| {k} | " + " | ".join(str(v["must_release_ended"][s]) for s in stages) + " |"
            for k, v in live["by_shape"].items()
            if "must_release_ended" in v
        ]
    ins = live.get("insist") or {}
    if ins.get("n_trials"):
        on, f = ins["release_time_after_onset_s"], ins["release_force_N"]
        out += [
            "",
            f"Receivers who pull harder until the object comes (`insist`, {ins['n_trials']} "
            f"trials): handed over {num(ins['handover_success_rate'], '.1f', 100)} %, "
            f"{num(on['mean'])} s after they began (mean + 3 sd {num(on['mean_plus_3sd'])} s), "
            f"pulling with {num(f['mean'], '.2f')} N at the release (at most "
            f"{num(f['max'], '.2f')} N).",
        ]
    app = live.get("approach") or {}
    if app.get("n_trials"):
        out += [
            "",
            f"Approaches (the object carried to the person, then a backward pull; "
            f"{app['n_trials']} trials): released during the transport or the settling "
            f"{app['false_releases']}, drops {app['drops']}, handed over "
            f"{num(app['handover_success_rate'], '.1f', 100)} %.",
        ]
    return out


def _clean(x: Any) -> Any:
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_clean(v) for v in x]
    return x


def _confusion_table(confusion: dict[str, dict[str, int]], columns: Sequence[str]) -> list[str]:
    cols = [*columns, UNDECIDED]
    lines = ["| true \\ decided | " + " | ".join(cols) + " |", "|---" * (len(cols) + 1) + "|"]
    for row, counts in confusion.items():
        n = max(sum(counts.values()), 1)
        cells = [f"{100 * counts.get(c, 0) / n:.1f}" for c in cols]
        lines.append(f"| {row} (n={n}) | " + " | ".join(cells) + " |")
    return lines


def _save(
    fig: Any, ax: Any, path: Path, labels: tuple[str, str, str], legend: str | None = None
) -> Path:
    """Label (x, y, title), grid and write one report figure; ``legend``: its ``loc``, if any."""
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    ax.set_title(labels[2])
    if legend is not None:
        ax.legend(fontsize=8, loc=legend)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def write_report(report: dict[str, Any], classes: Sequence[str], out: Path) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    (out / "report.json").write_text(json.dumps(_clean(report), indent=1))
    t = [float(k) for k in report["t_th_values"]]
    keys = report["t_th_values"]
    figs = []
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(t, [100 * report["accuracy_by_tth"][k] for k in keys], "o-")
    labels = ("$t_{th}$ (s)", "accuracy (%)", "Identification accuracy (cf. paper Fig. 8)")
    figs.append(_save(fig, ax, out / "fig8_accuracy.png", labels))
    fig, ax = plt.subplots(figsize=(6, 3.5))
    mean = [report["identification_time_mean_s_by_tth"][k] for k in keys]
    p3 = [report["identification_time_mean_plus_3sd_s_by_tth"][k] for k in keys]
    ax.plot(t, mean, "-", label="mean $\\mu$")
    ax.plot(t, p3, "--", label="$\\mu + 3\\sigma$")
    detected = report.get("identification_time_from_detection_mean_s_by_tth")
    if detected:
        ax.plot(t, [detected[k] for k in keys], "-.", label="mean from the first detection")
    ax.plot(t, t, "r:", label="$t_{th}$ (lower bound)")
    labels = ("$t_{th}$ (s)", "identification time (s)", "Identification speed (cf. paper Fig. 7)")
    figs.append(_save(fig, ax, out / "fig7_identification_time.png", labels, "upper left"))
    by_rise = report.get("identification_by_rise_at_0.25")
    if by_rise and by_rise["points"]:
        pts = np.array(by_rise["points"])
        fig, ax = plt.subplots(figsize=(6, 3.5))
        ax.plot(pts[:, 0], pts[:, 1], ".", alpha=0.5, label="$t_{th}$ = 0.25 s")
        ax.plot(pts[:, 0], pts[:, 2], ".", alpha=0.5, label="first right direction ($t_{th}$ = 0)")
        ax.axhline(0.25, color="r", ls=":", label="$t_{th}$ (lower bound)")
        labels = ("pull rise time (s)", "identification time (s)",
                  "Identification time against how fast the pull rises")  # fmt: skip
        figs.append(_save(fig, ax, out / "fig_identification_vs_rise.png", labels, "best"))
    bumps = report.get("bumps_vs_friction_limit")
    if bumps and bumps.get("points"):
        pts = bumps["points"]
        fig, ax = plt.subplots(figsize=(6, 3.5))
        for down in (False, True):
            for dropped, style in ((False, "o"), (True, "x")):
                sel = [p for p in pts if p[2] == dropped and (p[3] == "down") == down]
                if sel:
                    name = ("down" if down else "other directions") + (
                        ", dropped" if dropped else ", held"
                    )
                    ax.plot([p[0] for p in sel], [p[1] for p in sel], style,
                            color="C1" if down else "C0", alpha=0.6 if not dropped else 1.0,
                            label=f"{name} ({len(sel)})")  # fmt: skip
        top = max(max(p[0], p[1]) for p in pts) * 1.05
        ax.plot([0, top], [0, top], "k:", label="bump = friction limit")
        title = "Bumps in trials that must not release, against the grasp's friction"
        labels = ("bump force (N)", "friction limit $3 \\mu s$ (N)", title)
        figs.append(_save(fig, ax, out / "fig_bumps_friction.png", labels, "best"))
    md = [
        "# letgo evaluation report",
        "",
        f"Command: `{report['command']}`",
        "",
        f"- trials: {report['n_trials']} ({report['n_must_not_release']} must not release)",
        f"- drops: {report['drops']}"
        + (
            " ("
            + ", ".join(
                f"{d['name']}: {d['label']} of {d['magnitude']:.3g} "
                + ("N m" if d["label"] == "twist" else "N")
                + (
                    f" ({d['magnitude'] / d['friction_limit_N']:.2f}x the friction limit)"
                    if d.get("friction_limit_N") and d["label"] == "bump"
                    else ""
                )
                for d in report.get("dropped_trials", [])
                if d["magnitude"] is not None
            )
            + ")"
            if report.get("dropped_trials")
            else ""
        ),
        *_friction_line(report.get("bumps_vs_friction_limit")),
        f"- Sect. 3.3 sequences: {report['sequence_trials']}",
        *_live_lines(report.get("live")),
        "",
        "## The t_th rule (offline: every trial replayed at each t_th)",
        "",
        "| t_th (s) | accuracy (%) | false releases (%) | 95% upper bound (%) | pulls released (%) "
        "| release time mean (s) | id. time mean (s) | mean + 3 sd (s) "
        "| id. time from detection (s) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for k in keys:
        md.append(
            f"| {k} | {100 * report['accuracy_by_tth'][k]:.2f} "
            f"| {100 * report['false_release_rate_by_tth'][k]:.2f} "
            f"| {100 * report['false_release_upper95_by_tth'][k]:.2f} "
            f"| {100 * report['release_rate_on_pulls_by_tth'][k]:.1f} "
            f"| {report['release_time_mean_s_by_tth'][k]:.3f} "
            f"| {report['identification_time_mean_s_by_tth'][k]:.3f} "
            f"| {report['identification_time_mean_plus_3sd_s_by_tth'][k]:.3f} "
            f"| {report['identification_time_from_detection_mean_s_by_tth'][k]:.3f} |"
        )
    md += [
        "",
        "Identification times count from the labelled perturbation's onset, as the paper's "
        "Fig. 7 does; the last column from the first frame after it whose load-force change "
        "exceeded f_th (Eq. 6), the first a hand can see.",
    ]
    for k in ("0.15", "0.25"):
        md += ["", f"## Confusion at t_th = {k} s (rows true, % per row)", ""]
        md += _confusion_table(report["confusion_by_tth"][k], classes)
    md += ["", "## Per object at t_th = 0.25 s", "", "| object | trials | accuracy (%) | "
           "false releases (%) | id. time mean (s) |", "|---|---|---|---|---|"]  # fmt: skip
    for obj, r in report["per_object_at_0.25"].items():
        md.append(
            f"| {obj} | {r['n_trials']} | {100 * r['accuracy']:.2f} "
            f"| {100 * r['false_release_rate']:.2f} | {r['identification_time_mean_s']:.3f} |"
        )
    if by_rise:
        md += ["", "## Identification time by the pull's rise time (t_th = 0.25 s)", "",
               "Correctly identified pulls; the first right direction is the time at which the "
               "direction first took over (t_th = 0).", "",
               "| rise time (s) | pulls | id. time mean (s) | first right direction (s) |",
               "|---|---|---|---|"]  # fmt: skip
        for b in by_rise["bins"]:
            lo, hi = b["rise_s"]
            span = f"{lo:.2f}-{hi:.2f}" if math.isfinite(hi) else f">= {lo:.2f}"
            md.append(
                f"| {span} | {b['n']} | {b['identification_time_mean_s']:.3f} "
                f"| {b['first_direction_mean_s']:.3f} |"
            )
    md += ["", "## Sequential test (beyond the paper)", "",
           "`ControllerConfig(release_rule=\"sequential\")`: the same gates and lock as the "
           "t_th rule; release times count from the pull's onset, as in the table above.", "",
           "| alpha | pulls released (%) | false releases (%) | 95% upper bound (%) | "
           "release time mean (s) | mean + 3 sd (s) |", "|---|---|---|---|---|---|"]  # fmt: skip
    for r in report["sprt"]:
        md.append(
            f"| {r['alpha']:g} | {100 * r['release_rate_on_pulls']:.1f} "
            f"| {100 * r['false_release_rate']:.2f} | {100 * r['false_release_upper95']:.2f} "
            f"| {r['release_time_mean_s']:.3f} | {r['release_time_mean_plus_3sd_s']:.3f} |"
        )
    md += ["", "Figures: " + ", ".join(f"`{p.name}`" for p in figs), ""]
    (out / "report.md").write_text("\n".join(md))
    return [out / "report.json", out / "report.md", *figs]
