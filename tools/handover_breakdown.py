"""Live handovers of a campaign broken down by the backward pull's size and by the object's
mass, per shape (``letgo evaluate``'s ``trials.jsonl`` beside the protocol it ran).

    python tools/handover_breakdown.py PROTOCOL.yaml TRIALS.jsonl

Issue #14's targets are set on pulls of 1-2 N and of 2 N or more, and the simulator's heavy
objects behave unlike its light ones, so a campaign's one rate per shape hides where it
fails. A must-release trial counts if it was held at calibration; its pull is the
perturbation its label names (:func:`letgo.sim.protocol.labelled_perturbation`: the one a
sequence or an approach ends with), its size that perturbation's ``magnitude`` (an insisting
receiver's largest). Trials not held at calibration are counted per mass band, apart.
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from pathlib import Path

import yaml

from letgo.sim.protocol import labelled_perturbation
from letgo.sim.scenario import Scenario, parse_scenario

SIZE_BANDS = ((1.0, 2.0, "1-2 N"), (2.0, float("inf"), ">= 2 N"))
MASS_BANDS = (
    (0.0, 0.2, "< 0.2 kg"),
    (0.2, 0.35, "0.2-0.35 kg"),
    (0.35, float("inf"), ">= 0.35 kg"),
)


def _band(value: float, bands: tuple[tuple[float, float, str], ...]) -> str | None:
    return next((name for lo, hi, name in bands if lo <= value < hi), None)


def breakdown(protocol: Scenario, rows: list[dict]) -> dict[str, dict[tuple[str, str], list[int]]]:
    """``{"size" | "mass": {(shape, band): [taken, trials]}}``, and ``"not_held"``: per
    ``(shape, mass band)`` ``[trials not held at calibration, trials]``."""
    out: dict[str, dict[tuple[str, str], list[int]]] = {
        k: defaultdict(lambda: [0, 0]) for k in ("size", "mass", "not_held")
    }
    for r in rows:
        trial = protocol.trials[r["trial"]]
        shape, mass = r["object"], trial.object.mass
        mass_band = _band(mass, MASS_BANDS)
        for key in ((shape, mass_band), ("all", mass_band)):
            out["not_held"][key][0] += not r.get("held_at_calibration")
            out["not_held"][key][1] += 1
        if not r["must_release"] or not r.get("held_at_calibration"):
            continue
        taken = bool(r["live"]["taken"])
        size_band = _band(labelled_perturbation(trial).magnitude, SIZE_BANDS)
        for kind, band in (("size", size_band), ("mass", mass_band)):
            if band is None:
                continue
            for key in ((shape, band), ("all", band)):
                out[kind][key][0] += taken
                out[kind][key][1] += 1
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("protocol", type=Path)
    ap.add_argument("trials", type=Path)
    args = ap.parse_args(argv)
    protocol = parse_scenario(yaml.safe_load(args.protocol.read_text()))
    rows = [json.loads(line) for line in args.trials.read_text().splitlines() if line]
    tables = breakdown(protocol, rows)
    heads = {
        "size": ("backward pull", "handed over"),
        "mass": ("mass", "handed over"),
        "not_held": ("mass", "not held at calibration"),
    }
    order = [b[2] for b in (*SIZE_BANDS, *MASS_BANDS)]
    for kind, (band_head, what) in heads.items():
        print(f"\n| shape | {band_head} | {what} |\n|---|---|---|")
        for (shape, band), (k, n) in sorted(
            tables[kind].items(),
            key=lambda kv: (kv[0][0] != "all", kv[0][0], order.index(kv[0][1])),
        ):
            print(f"| {shape} | {band} | {k} of {n} ({100.0 * k / n:.1f} %) |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
