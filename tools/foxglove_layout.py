"""Write docs/foxglove/letgo-layout.json, the Foxglove layout for letgo's channels (offline).

    .venv/bin/python tools/foxglove_layout.py [--out docs/foxglove/letgo-layout.json]

The file is Foxglove's layout export format (what *Layouts > Import from file* reads):
``configById`` holds each panel's settings under an id ``Type!name``, ``layout`` arranges the
ids as a tree of splits (``direction``, ``first``, ``second``, ``splitPercentage``). The panels
are those of the paper's Fig. 10 and 11 and of the release: each finger's contact force
components, the load-force change against its threshold, the posterior of each class, the
decision's release, event and direction as state transitions, and the raw decision messages.
``tests/test_foxglove_layout.py`` checks that the committed file is what this writes and that
every message path names a field letgo publishes.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from letgo.core.controller import ControllerConfig
from letgo.core.frames import FINGERS
from letgo.io.messages import DECISION_TOPIC, POSTERIOR_TOPIC, contact_force_topic
from letgo.sim.training import TRAINING_CLASSES

OUT = Path(__file__).resolve().parents[1] / "docs" / "foxglove" / "letgo-layout.json"
TITLE = "foxglovePanelTitle"
XYZ_COLOURS = {"x": "#e15759", "y": "#59a14f", "z": "#4e79a7"}  # Fig. 10's red, green, blue
CLASS_COLOURS = ("#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#b07aa1", "#9c755f")
FINGER_NAMES = {"TH": "thumb", "FF": "first finger", "MF": "middle finger"}


def series(value: str, label: str, color: str | None = None) -> dict[str, Any]:
    path: dict[str, Any] = {"value": value, "label": label, "enabled": True}
    path["timestampMethod"] = "receiveTime"  # = the header stamp in letgo's files and streams
    if color is not None:
        path["color"] = color
    return path


def plot(title: str, paths: list[dict[str, Any]], **extra: Any) -> dict[str, Any]:
    return {
        TITLE: title,
        "paths": paths,
        "xAxisVal": "timestamp",
        "showLegend": True,
        "legendDisplay": "floating",
        "showPlotValuesInLegend": False,
        "showXAxisLabels": True,
        "showYAxisLabels": True,
        "isSynced": True,
        "sidebarDimension": 240,
        **extra,
    }


def split(direction: str, first: Any, second: Any, percentage: float = 50) -> dict[str, Any]:
    return {"direction": direction, "first": first, "second": second,
            "splitPercentage": percentage}  # fmt: skip


def layout() -> dict[str, Any]:
    panels: dict[str, Any] = {}
    for finger in FINGERS:
        topic = contact_force_topic(finger)
        panels[f"Plot!force{finger}"] = plot(
            f"{FINGER_NAMES[finger]} ({finger}): contact force in its BioTAC frame",
            [series(f"{topic}.wrench.force.{a}", f"f_{a}", c) for a, c in XYZ_COLOURS.items()],
        )
    f_th = ControllerConfig().load_change_threshold
    panels["Plot!load"] = plot(
        "load-force change Δf_L (Eq. 6) and its threshold f_th",
        [series(f"{DECISION_TOPIC}.load_change", "Δf_L", "#4e79a7"),
         series(f"{f_th:g}", f"f_th = {f_th:g}", "#e15759")],  # a number: a reference line
    )  # fmt: skip
    panels["Plot!posterior"] = plot(
        "posterior p(h | X) per class (the default model's class order)",
        [
            series(f"{POSTERIOR_TOPIC}.probabilities[{k}]", name, CLASS_COLOURS[k])
            for k, name in enumerate(TRAINING_CLASSES)
        ],
        minYValue=0,
        maxYValue=1,
    )
    panels["StateTransitions!release"] = {
        TITLE: "release moment: released, event, direction",
        "paths": [
            series(f"{DECISION_TOPIC}.released", "released"),
            series(f"{DECISION_TOPIC}.event", "event (Δf_L > f_th)"),
            series(f"{DECISION_TOPIC}.direction", "direction (MAP class)"),
        ],
        "isSynced": True,
    }
    panels["RawMessages!decision"] = {
        TITLE: "decision",
        "topicPath": DECISION_TOPIC,
        "diffEnabled": False,
        "diffMethod": "custom",
        "diffTopicPath": "",
        "showFullMessageForDiff": False,
    }
    forces = split("row", "Plot!forceTH", split("row", "Plot!forceFF", "Plot!forceMF"), 33.3)
    middle = split("row", "Plot!load", "Plot!posterior")
    bottom = split("row", "StateTransitions!release", "RawMessages!decision", 65)
    return {
        "configById": panels,
        "globalVariables": {},
        "userNodes": {},
        "playbackConfig": {"speed": 1},
        "layout": split("column", forces, split("column", middle, bottom, 60), 38),
    }


def render() -> str:
    return json.dumps(layout(), indent=2, ensure_ascii=False) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=OUT)
    args = parser.parse_args()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(render())
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
