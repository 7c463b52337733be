"""Plots like the paper's Fig. 10 (forces per finger with event lines) and Fig. 11
(posteriors with the release moment), from a run's :class:`letgo.core.controller.StepResult` s."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # headless: files only
import matplotlib.pyplot as plt
import numpy as np
from numpy.typing import NDArray

from letgo.core.controller import StepResult
from letgo.core.frames import FINGERS

_FINGER_NAMES = {"TH": "thumb", "FF": "first finger", "MF": "middle finger"}


def event_spans(
    times_s: NDArray[np.float64], events: NDArray[np.bool_], merge_s: float = 0.3
) -> list[tuple[float, float]]:
    """Start and end of each run of event frames (runs closer than ``merge_s`` merge)."""
    spans: list[tuple[float, float]] = []
    for t, e in zip(times_s, events, strict=True):
        if not e:
            continue
        if spans and t - spans[-1][1] <= merge_s:
            spans[-1] = (spans[-1][0], float(t))
        else:
            spans.append((float(t), float(t)))
    return spans


def plot_forces(
    results: Sequence[StepResult],
    path: str | Path,
    t0_s: float = 0.0,
    annotations: Sequence[tuple[float, str]] = (),
) -> None:
    """Fig. 10: fingertip-frame force components per finger, event starts/ends as lines."""
    t = np.array([r.timestamp_s for r in results]) - t0_s
    f = np.array([r.tip_force_E_N for r in results])  # (n, 3 fingers, 3)
    events = np.array([r.event for r in results])
    release = next((r.release_time_s for r in results if r.release_time_s is not None), None)
    fig, axes = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    for j, ax in enumerate(axes):
        for c, (name, color) in enumerate(
            zip("xyz", ("tab:red", "tab:green", "tab:blue"), strict=True)
        ):
            ax.plot(t, f[:, j, c], color=color, lw=1.2, label=f"$f_{name}$")
        for a, b in event_spans(t, events):
            ax.axvline(a, color="k", lw=0.8)
            ax.axvline(b, color="k", lw=0.8, ls=":")
        if release is not None:
            ax.axvline(release - t0_s, color="0.3", lw=3.0, alpha=0.6, label="release")
        ax.set_ylabel(f"{_FINGER_NAMES[FINGERS[j]]}\nforce (N)")
        ax.grid(alpha=0.3)
    for ts, text in annotations:
        axes[0].annotate(
            text, (ts, 1.02), xycoords=("data", "axes fraction"), fontsize=8, ha="left"
        )
    axes[0].legend(loc="upper right", ncol=4, fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle("Fingertip forces (fingertip frames); event start — / end ···")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_posteriors(
    results: Sequence[StepResult],
    classes: Sequence[str],
    path: str | Path,
    t0_s: float = 0.0,
) -> None:
    """Fig. 11: posterior of each class on the event frames, the release as a vertical line."""
    rows = [
        (r.timestamp_s - t0_s, r.posterior) for r in results if r.event and r.posterior is not None
    ]
    release = next((r.release_time_s for r in results if r.release_time_s is not None), None)
    fig, ax = plt.subplots(figsize=(9, 3.5))
    if rows:
        t = np.array([x[0] for x in rows])
        p = np.array([x[1] for x in rows])
        for c, name in enumerate(classes):
            ax.plot(t, p[:, c], ".", ms=3, label=name)
    if release is not None:
        ax.axvline(release - t0_s, color="0.3", lw=3.0, alpha=0.6, label="release")
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("posterior")
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:  # nothing to label without a model or a release
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=8)
    ax.set_title("Recursive Bayes posterior on load-force change frames (gaps: no change)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
