"""A hand with real errors (``Trial.hand_errors``): on by default, off with one setting, and
with magnitudes that could be checked against the real sensors' spread."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from conftest import REAL_DATA
from letgo.sim.hand_errors import HandErrorModel
from letgo.sim.scenario import HandErrors, parse_scenario

PULL = {"kind": "pull", "direction": "back", "magnitude": 2.0, "onset": 0.5, "duration": 1.0}


def _trial(**extra):
    trial = {"object": {"shape": "cube", "mass": 0.05}, "perturbations": [PULL], **extra}
    return parse_scenario({"seed": 0, "trials": [trial]}).trials[0]


def test_every_trial_gets_the_defaults_and_off_turns_them_off() -> None:
    assert _trial().hand_errors == HandErrors()
    assert _trial(hand_errors={"encoder_bias_deg": 0.5}).hand_errors.encoder_bias_deg == 0.5
    assert _trial(hand_errors=False).hand_errors is False
    from letgo.sim.handover import HandoverSim

    assert HandoverSim(_trial(hand_errors=False), 1).errors is None
    assert HandoverSim(_trial(), 1).errors is not None


def test_encoders_have_bias_noise_and_backlash() -> None:
    quiet = HandErrors(encoder_noise_deg=0.0, encoder_bias_deg=0.0, encoder_backlash_deg=2.0)
    m = HandErrorModel(quiet, 3, seed=1)
    q = np.zeros(15)
    first = m.joints(q)
    assert np.abs(first).max() <= math.radians(1.0) + 1e-12  # inside the dead band
    pushed = m.joints(q + math.radians(5.0))  # through the band: lags by half of it
    assert pushed == pytest.approx(np.full(15, math.radians(4.0)))
    back = m.joints(q + math.radians(4.5))  # a small return stays inside the band
    assert back == pytest.approx(pushed)
    biased = HandErrorModel(HandErrors(encoder_noise_deg=0.0, encoder_backlash_deg=0.0), 3, 2)
    bias = biased.joints(q)
    assert 0.3 < math.degrees(np.std(bias)) < 5.0  # about 2 degrees per joint
    assert biased.joints(q) == pytest.approx(bias)  # fixed for the trial


def test_biotac_gain_applies_to_the_change_from_rest_and_stamps_never_go_back() -> None:
    m = HandErrorModel(HandErrors(biotac_offset_counts=0.0), 3, seed=3)
    rest_el, rest_pdc = np.full((3, 19), 3000), np.full(3, 2000)
    el0, pdc0 = m.counts(rest_el, rest_pdc)
    assert (el0 == 3000).all() and (pdc0 == 2000).all()  # the rest levels stay
    el, _ = m.counts(rest_el - 100, rest_pdc)
    assert el == pytest.approx(3000 - 100 * m.gain[:, :19], abs=0.5)
    assert 0.05 < np.std(np.log(m.gain)) < 0.4
    stamps = [m.stamp(k * 0.01) for k in range(2000)]
    assert all(b > a for a, b in itertools.pairwise(stamps))
    assert all(0.0 <= s - k * 0.01 <= 0.004 for k, s in enumerate(stamps))


@pytest.mark.skipif(
    not (REAL_DATA / "biotac_ft").is_dir(), reason="../shared/data/real/biotac_ft is absent"
)
def test_the_offset_default_is_the_real_sensors_spread_of_rest_levels() -> None:
    """Two real BioTACs' no-contact levels differ by electrode: per sensor, the spread of
    that difference over sqrt(2) is the default offset (70 counts)."""
    rest = [
        np.loadtxt(REAL_DATA / "biotac_ft" / f"sensor{k}_rest.csv", delimiter=",", skiprows=1)
        for k in (1, 2)
    ]
    spread = float(np.std(rest[0].mean(axis=0) - rest[1].mean(axis=0)) / math.sqrt(2.0))
    assert spread == pytest.approx(HandErrors().biotac_offset_counts, rel=0.15)
