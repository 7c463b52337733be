"""One release path: the offline evaluation replays what the live controller gave its release
rule, so a trial run live (releasing on) and the offline replay of its recording decide the
same, on the same frame."""

from __future__ import annotations

import pytest

from conftest import RESULTS_MODEL
from letgo.analysis.evaluation import release_time
from letgo.core.classifier import GaussianDirectionClassifier
from letgo.core.controller import RETURNING, ControllerConfig
from letgo.core.release import STRUCK
from letgo.sim.campaign import evaluate_scenarios
from letgo.sim.outcomes import live_report
from letgo.sim.protocol import protocol_scenario


@pytest.fixture(scope="module")
def evaluation():
    model = GaussianDirectionClassifier.load(RESULTS_MODEL)
    shapes = ("cube", "cylinder", "triangular_prism", "sphere")
    scenario = protocol_scenario(11, shapes, 1, sequences=False, mass_range_kg=(0.05, 0.15))
    return evaluate_scenarios([scenario], model, ControllerConfig(), live_every=1)


def test_live_and_offline_release_on_the_same_frame(evaluation) -> None:
    ev = evaluation
    assert len(ev.live) == 36 and not ev.failed  # 9 classes (approaches too) x 4 shapes
    compared = 0
    for at, trial, live in ev.live:
        if at is None:  # not held at calibration: no handover to compare
            assert not live.held_at_calibration
            continue
        compared += 1
        offline = release_time(ev.sequences[at])
        assert (offline is None) == (live.release_time is None), trial.name
        if offline is not None:
            assert offline == pytest.approx(live.release_time, abs=1e-9), trial.name
    assert compared >= 20
    assert any(r.released for _, _, r in ev.live)  # something to agree on
    # The gates stopped the classifier's direction on some frames: replayed, not rebuilt.
    assert any(
        given in (RETURNING, STRUCK) and d is not None
        for s in ev.sequences
        for given, d in zip(s.release_input, s.direction, strict=True)
    )
    report = live_report(ev.live, ev.sequences)
    assert report["live_offline_agreement"] == 1.0
    assert report["n_live_compared"] == compared
    assert set(report["by_shape"]) == {"cube", "cylinder", "triangular_prism", "sphere"}
