"""letgo collect / train: labelled trials recorded as MCAP, replayed through the core."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from letgo.cli import main
from letgo.core.classifier import GaussianDirectionClassifier
from letgo.io.recording import read_recording
from letgo.sim.training import TRAINING_CLASSES, replay_steps


def test_collect_then_train_from_the_recordings(tmp_path: Path) -> None:
    ds = tmp_path / "ds"
    assert main(["collect", "--per-class", "2", "--out", str(ds), "--workers", "2"]) == 0
    index = json.loads((ds / "dataset.json").read_text())
    assert len(index["trials"]) == 10
    assert {row["label"] for row in index["trials"]} == {
        "back",
        "front",
        "up",
        "down",
        "joint_grasp",
    }
    rec = read_recording(ds / index["trials"][0]["file"])
    assert not rec.truncated
    assert rec.metadata["label"] == index["trials"][0]["label"]
    assert "/receiver/wrench" in rec.wrenches
    # Replaying a recording through the core reproduces the live run's decisions exactly.
    _trial, steps = replay_steps(ds / index["trials"][0]["file"])
    live = [d for d in rec.decisions]
    assert len(live) == len(steps)
    assert [d.event for d in live] == [s.event for s in steps]
    np.testing.assert_allclose([d.load_change for d in live if d.event],
                               [s.load_change for s in steps if s.event], rtol=1e-12)  # fmt: skip
    model_path = tmp_path / "model.json"
    assert main(["train", str(ds), "--out", str(model_path), "--workers", "2"]) == 0
    model = GaussianDirectionClassifier.load(model_path)
    assert model.classes == TRAINING_CLASSES
    assert model.metadata["trained_on"] == ["cube"] and model.metadata["n_trials"] == 10
