"""docs/foxglove/letgo-layout.json: Foxglove's layout export format, the panels the issue asks
for, and every message path naming a topic letgo writes and a field of that topic's type."""

from __future__ import annotations

import importlib.util
import json
import re
from pathlib import Path
from typing import Any

import numpy as np

from letgo.core.controller import StepResult
from letgo.core.frames import SensorFrame
from letgo.io import messages as msgs
from letgo.sim.training import TRAINING_CLASSES

ROOT = Path(__file__).resolve().parents[1]
LAYOUT = ROOT / "docs" / "foxglove" / "letgo-layout.json"
_PRIMITIVES = {"bool", "float64", "int16", "int32", "uint32", "string"}


def load_tool() -> Any:
    spec = importlib.util.spec_from_file_location(
        "foxglove_layout", ROOT / "tools" / "foxglove_layout.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def panel_ids(node: Any) -> list[str]:
    if isinstance(node, str):
        return [node]
    assert set(node) == {"direction", "first", "second", "splitPercentage"}
    assert node["direction"] in ("row", "column") and 0 < node["splitPercentage"] < 100
    return panel_ids(node["first"]) + panel_ids(node["second"])


def field_type(msgtype: str, path: str) -> str:
    """The type a message path's fields lead to in letgo's definitions (AssertionError if a
    field does not exist); ``[k]`` indexes an array."""
    for segment in path.split("."):
        name, index = re.fullmatch(r"(\w+)(\[\d+\])?", segment).groups()  # type: ignore[union-attr]
        fields = dict(
            reversed(line.split()[:2]) for line in msgs.MSG_DEFINITIONS[msgtype].splitlines()
        )
        assert name in fields, f"{msgtype} has no field {name!r}"
        typ = fields[name]
        if index is not None:
            assert typ.endswith("[]"), f"{name} of {msgtype} is not an array"
            typ = typ[:-2]
        if typ not in _PRIMITIVES:
            pkg, _, base = typ.rpartition("/")
            typ = f"{pkg}/msg/{base}"
        msgtype = typ
    return msgtype


def message_paths(config: dict[str, Any]) -> list[str]:
    paths = [p["value"] for p in config.get("paths", [])]
    return paths + ([config["topicPath"]] if "topicPath" in config else [])


def written_topics() -> set[str]:
    """The topics one frame, one core step (with a model) and a receiver wrench produce."""
    enc = msgs.MessageEncoder()
    frame = SensorFrame.from_arrays(0.0, np.zeros(3), np.zeros((3, 19)), np.zeros(15))
    z3 = np.zeros((3, 3))
    step = StepResult(0.0, z3, z3, np.zeros(3), 1.0, True, np.zeros(12), np.full(6, 1 / 6),
                      "back", np.zeros(15), False, None, None)  # fmt: skip
    out = [*enc.frame(frame), *enc.step(step, TRAINING_CLASSES)]
    out.append(enc.wrench(msgs.RECEIVER_WRENCH_TOPIC, 0.0, (0, 0, 0), (0, 0, 0), "world"))
    return {m.topic for m in out}


def test_layout_is_the_committed_tools_output() -> None:
    assert LAYOUT.read_text() == load_tool().render(), "run tools/foxglove_layout.py"


def test_layout_is_a_foxglove_layout_with_the_panels_asked_for() -> None:
    layout = json.loads(LAYOUT.read_text())
    assert set(layout) == {"configById", "globalVariables", "userNodes", "playbackConfig", "layout"}
    ids = panel_ids(layout["layout"])
    assert sorted(ids) == sorted(layout["configById"])  # every panel placed once
    kinds = [i.split("!")[0] for i in ids]
    assert kinds.count("Plot") == 5 and "StateTransitions" in kinds and "RawMessages" in kinds
    config = layout["configById"]
    for finger in ("TH", "FF", "MF"):
        values = [p["value"] for p in config[f"Plot!force{finger}"]["paths"]]
        assert values == [f"/letgo/contact_force/{finger}.wrench.force.{a}" for a in "xyz"]
    assert config["Plot!load"]["paths"][0]["value"] == "/letgo/decision.load_change"
    posterior = config["Plot!posterior"]["paths"]
    assert [p["label"] for p in posterior] == list(TRAINING_CLASSES)
    model = json.loads((ROOT / "docs" / "results" / "model.json").read_text())
    assert tuple(model["classes"]) == TRAINING_CLASSES  # the labels fit the shipped model
    release = [p["value"] for p in config["StateTransitions!release"]["paths"]]
    assert "/letgo/decision.released" in release
    assert config["RawMessages!decision"]["topicPath"] == "/letgo/decision"


def test_every_message_path_is_a_field_letgo_writes() -> None:
    layout = json.loads(LAYOUT.read_text())
    topics = written_topics()
    assert topics == set(msgs.TOPICS)
    seen = set()
    for config in layout["configById"].values():
        for path in message_paths(config):
            if re.fullmatch(r"-?[\d.]+", path):
                continue  # a number: a reference line
            topic, _, fields = path.partition(".")
            assert topic in topics, path
            seen.add(topic)
            if fields:
                leaf = field_type(msgs.TOPICS[topic], fields)
                assert leaf in _PRIMITIVES, path
    assert seen == {t for t in topics if t.startswith("/letgo/")}
