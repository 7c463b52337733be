"""Markdown tables of ``tools/grasp_squeeze.py`` results (one or two runs: before / after).

.venv/bin/python tools/grasp_squeeze_table.py before.json [after.json]
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any


def _f(x: Any, fmt: str = "{:.1f}") -> str:
    return "-" if x is None else fmt.format(x)


def _cell(r: dict[str, Any]) -> str:
    if not r["held"]:
        why = "no steady contact" if "calibration" in r else "dropped"
        return f"**lost** ({why})"
    tips = "" if r["min_tips_in_contact"] == 3 else f", {r['min_tips_in_contact']} tips"
    return f"{r['shift_mm']:.1f} mm / {r['turn_deg']:.0f}°{tips}"


def table(rows: list[dict[str, Any]], label: str) -> str:
    out = [
        f"| object | mu | k | thumb N | {label}: shift / turn | TH FF MF friction use "
        "| pad phi TH FF MF (deg) | antipodal (deg) start → end | max back pull (N) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        use = " ".join(_f(u, "{:.2f}") for u in r["friction_use"]) if r["held"] else "-"
        phi = " ".join(_f(p, "{:.0f}") for p in r["pad_phi_deg"]) if r["held"] else "-"
        anti = f"{_f(r['antipodal_deg_start'])} → {_f(r['antipodal_deg'])}"
        out.append(
            f"| {r['object']} | {r['friction']} | {r['factor']} | "
            f"{_f(r['fn_N'][0]) if r['held'] else '-'} | {_cell(r)} | {use} | {phi} | {anti} "
            f"| {_f(r.get('max_pull_N'))} |"
        )
    return "\n".join(out)


def _use(r: dict[str, Any]) -> str:
    return " ".join(_f(u, "{:.2f}") for u in r["friction_use"]) if r["held"] else "-"


def _phi(r: dict[str, Any]) -> str:
    return " ".join(_f(p, "{:.0f}") for p in r["pad_phi_deg"]) if r["held"] else "-"


def compare(before: list[dict[str, Any]], after: list[dict[str, Any]]) -> str:
    """One table per object: each case before and after."""
    key = lambda r: (r["object"], r["friction"], r["factor"])  # noqa: E731
    a = {key(r): r for r in after}
    out: list[str] = []
    for name in dict.fromkeys(r["object"] for r in before):
        out += [
            f"### {name}",
            "",
            "| mu | k | thumb N | shift / turn, before | after | friction use TH FF MF, "
            "before | after | pad phi TH FF MF (deg), before | after | antipodal (deg), "
            "before → after | max back pull (N), before → after |",
            "|---|---|---|---|---|---|---|---|---|---|---|",
        ]
        for r in (r for r in before if r["object"] == name):
            s = a.get(key(r))
            if s is None:
                continue
            thumb = s["fn_N"][0] if s["held"] else (r["fn_N"][0] if r["held"] else None)
            out.append(
                f"| {r['friction']} | {r['factor']} | {_f(thumb)} | {_cell(r)} | {_cell(s)} | "
                f"{_use(r)} | {_use(s)} | {_phi(r)} | {_phi(s)} | "
                f"{_f(r['antipodal_deg'])} → {_f(s['antipodal_deg'])} | "
                f"{_f(r.get('max_pull_N'))} → {_f(s.get('max_pull_N'))} |"
            )
        out.append("")
    return "\n".join(out)


def main(argv: list[str]) -> int:
    before = json.loads(Path(argv[0]).read_text())
    if len(argv) == 1:
        print(table(before, "hold"))
    else:
        print(compare(before, json.loads(Path(argv[1]).read_text())))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
