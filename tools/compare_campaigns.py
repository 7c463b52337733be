"""Per-shape comparison of live campaigns: handed over, false releases and drops, one bar
per campaign (``letgo evaluate``'s ``report.json``, its ``live.by_shape``), each with its
two-sided 95 % Clopper-Pearson interval.

    python tools/compare_campaigns.py --out BY_SHAPE.png \\
        "letgo default=docs/results/learnt-default/default/report.json" \\
        "paper=docs/results/learnt-default/paper/report.json"
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from letgo.analysis.evaluation import clopper_pearson_upper

SHAPES = ("cube", "cylinder", "octagonal_prism", "triangular_prism", "sphere")
PANELS = (
    ("handed over (% of must-release trials)", "handover_success_rate", "n_must_release"),
    ("false releases (% of must-not-release phases)", "false_release_rate",
     "n_must_not_release_phases"),
    ("drops (% of trials held at calibration)", "drop_rate", "n_trials"),
)  # fmt: skip


def clopper_pearson(k: int, n: int, level: float = 0.95) -> tuple[float, float]:
    """Two-sided exact interval of a rate of ``k`` in ``n`` (0 to 1; (0, 1) for ``n = 0``):
    each end the one-sided bound at ``(1 + level) / 2``, the lower one that of the complement."""
    one_sided = (1.0 + level) / 2.0
    return 1.0 - clopper_pearson_upper(n - k, n, one_sided), clopper_pearson_upper(k, n, one_sided)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("campaigns", nargs="+", help="LABEL=REPORT.json")
    ap.add_argument("--out", required=True, help="the PNG to write")
    args = ap.parse_args(argv)
    runs = []
    for item in args.campaigns:
        label, sep, path = item.partition("=")
        if not sep:
            ap.error(f"expected LABEL=REPORT.json, got {item!r}")
        runs.append((label, json.loads(Path(path).read_text())["live"]["by_shape"]))
    fig, axes = plt.subplots(1, len(PANELS), figsize=(4.2 * len(PANELS), 3.6))
    x = np.arange(len(SHAPES))
    width = 0.8 / len(runs)
    for ax, (title, rate, count) in zip(axes, PANELS, strict=True):
        for k, (label, by_shape) in enumerate(runs):
            values = [100.0 * by_shape[s][rate] for s in SHAPES]
            ns = [by_shape[s][count] for s in SHAPES]
            ci = [clopper_pearson(round(v / 100.0 * n), n) for v, n in zip(values, ns, strict=True)]
            err = [[v - 100.0 * lo for v, (lo, _) in zip(values, ci, strict=True)],
                   [100.0 * hi - v for v, (_, hi) in zip(values, ci, strict=True)]]  # fmt: skip
            bars = ax.bar(x + (k - (len(runs) - 1) / 2) * width, values, width, label=label,
                          yerr=err, capsize=2, error_kw={"elinewidth": 0.8})  # fmt: skip
            for bar, s in zip(bars, SHAPES, strict=True):
                ax.annotate(str(by_shape[s][count]), (bar.get_x() + bar.get_width() / 2, 0),
                            xytext=(0, -9), textcoords="offset points", ha="center",
                            fontsize=6, color="0.2")  # fmt: skip
        ax.set_title(title, fontsize=9)
        ax.set_xticks(x, [s.replace("_", "\n") for s in SHAPES], fontsize=7)
        ax.set_ylim(-7, 100)
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.text(0.5, 0.01, "numbers under the bars: trials or phases counted; whiskers: 95 % "
             "Clopper-Pearson intervals", ha="center", fontsize=7)  # fmt: skip
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(args.out, dpi=130)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
