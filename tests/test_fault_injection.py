"""Faults in scenarios: the schema, what the injector does to frames, and simulated trials in
which a fault during a backward pull holds the object instead of releasing it."""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import GRASP_FORCE_E, RESULTS_MODEL, make_frame
from letgo.core.classifier import GaussianDirectionClassifier
from letgo.sim.fault_injection import FaultInjector
from letgo.sim.handover import run_trial
from letgo.sim.scenario import Fault, ScenarioError, parse_scenario

PULL = {"kind": "pull", "direction": "back", "magnitude": 3.0, "onset": 0.5, "duration": 1.5,
        "rise": 0.4}  # fmt: skip
"""Released about 0.9 s after calibration without a fault."""


def scenario(*faults: dict) -> dict:
    trial = {"object": {"shape": "cube", "mass": 0.06}, "perturbations": [PULL]}
    return {"seed": 1, "trials": [{**trial, "faults": list(faults)}]}


@pytest.mark.parametrize(
    ("fault", "message"),
    [
        ({"kind": "nan", "onset": 1, "duration": 1}, r"needs a finger"),
        ({"kind": "dropout", "onset": 1, "duration": 1, "finger": "TH"}, r"has no finger"),
        ({"kind": "frozen", "onset": 1, "duration": 1, "finger": "RF"}, r"faults\.0\.finger"),
        ({"kind": "joint_offset", "onset": 1, "duration": 1, "value": 0.3}, r"needs a joint"),
        (
            {"kind": "joint_offset", "onset": 1, "duration": 1, "joint": "XXJ1", "value": 0.3},
            r"needs a joint",
        ),
        ({"kind": "joints_stale", "onset": 1, "duration": 1, "joint": "FFJ3"}, r"has no joint"),
        ({"kind": "clock_jump", "onset": 1}, r"needs a value"),
        ({"kind": "frozen", "onset": 1, "duration": 1, "finger": "TH", "value": 2}, r"no value"),
        ({"kind": "saturated", "onset": 1, "finger": "TH"}, r"needs a duration"),
        ({"kind": "dropout", "onset": 1, "duration": 1, "lenght": 2}, r"lenght: unknown field"),
        ({"kind": "stuck", "onset": 1, "duration": 1}, r"faults\.0\.kind"),
    ],
)
def test_bad_faults_are_refused_naming_the_field(fault: dict, message: str) -> None:
    with pytest.raises(ScenarioError, match=message):
        parse_scenario(scenario(fault))


def test_a_clock_jump_lasts_to_the_end_unless_given_a_duration() -> None:
    sc = parse_scenario(scenario({"kind": "clock_jump", "onset": 1, "value": 0.3}))
    f = sc.trials[0].faults[0]
    assert f.active(1.0) and f.active(100.0) and not f.active(0.99) and f.end == math.inf
    g = Fault(kind="clock_jump", onset=1, duration=0.5, value=-0.2)
    assert g.active(1.49) and not g.active(1.5)


def test_the_injector_changes_only_what_each_fault_names() -> None:
    rng = np.random.default_rng(0)
    frames = [make_frame(0.01 * k, GRASP_FORCE_E, rng=rng) for k in range(6)]
    frames = [
        type(f)(f.timestamp_s, f.pdc_counts, f.electrodes_counts, f.joint_positions_rad,
                f.timestamp_s) for f in frames
    ]  # fmt: skip
    faults = [
        Fault(kind="frozen", onset=0.02, duration=1, finger="FF"),
        Fault(kind="joint_offset", onset=0.03, duration=0.02, joint="THJ2", value=0.3),
        Fault(kind="joints_stale", onset=0.04, duration=1),
    ]
    inj = FaultInjector(faults)
    out = [inj.apply(f.timestamp_s, f) for f in frames]
    assert out[0] is frames[0] and out[1] is frames[1]
    for k in (2, 3, 4, 5):  # FF repeats frame 1's channels, TH and MF are live
        np.testing.assert_array_equal(out[k].electrodes_counts[1], frames[1].electrodes_counts[1])
        np.testing.assert_array_equal(out[k].electrodes_counts[[0, 2]],
                                      frames[k].electrodes_counts[[0, 2]])  # fmt: skip
    assert out[3].joint_positions_rad[13] == pytest.approx(frames[3].joint_positions_rad[13] + 0.3)
    assert out[4].joint_timestamp_s == out[5].joint_timestamp_s == frames[3].timestamp_s
    assert (
        FaultInjector([Fault(kind="dropout", onset=0.0, duration=0.1)]).apply(0, frames[0]) is None
    )


@pytest.fixture(scope="module")
def model() -> GaussianDirectionClassifier:
    return GaussianDirectionClassifier.load(RESULTS_MODEL)


ONSET_S = 0.55  # during the pull's rise, before its release at about 0.9 s


@pytest.mark.parametrize(
    ("fault", "raised"),
    [
        ({"kind": "nan", "finger": "TH"}, "nonfinite"),
        ({"kind": "frozen", "finger": "FF"}, "frozen"),
        ({"kind": "saturated", "finger": "MF"}, "saturated"),
        ({"kind": "dropout"}, "sensor_lost"),  # the driver's watchdog, after 0.1 s
        ({"kind": "clock_jump", "value": 0.5}, "gap"),
        ({"kind": "clock_jump", "value": -0.5}, "time_not_increasing"),
        ({"kind": "joints_stale"}, "joints_stale"),
        ({"kind": "joint_offset", "joint": "FFJ3", "value": 0.3}, "joint_jump"),
        # below the jump check: the campaign's released case, and a small one on a distal joint
        ({"kind": "joint_offset", "joint": "THJ4", "value": -0.125}, "joint_step"),
        ({"kind": "joint_offset", "joint": "MFJ1", "value": 0.05}, "joint_step"),
    ],
)
def test_a_fault_during_a_back_pull_holds_and_is_recorded(
    model: GaussianDirectionClassifier, fault: dict, raised: str
) -> None:
    (trial,) = parse_scenario(scenario({**fault, "onset": ONSET_S, "duration": 0.5})).trials
    r = run_trial(trial, 0, 5, model)
    assert not r.released and not r.dropped
    (got,) = r.faults
    assert got["kind"] == raised and ONSET_S <= got["t_s"] <= ONSET_S + 0.55
    assert r.to_json(with_series=False)["faults"] == r.faults


def test_a_dead_electrode_holds_the_pull_and_is_a_fault_after_half_a_second(
    model: GaussianDirectionClassifier,
) -> None:
    """``electrode_zero``: the thumb's E10 reads 0 through the pull's rise and dwell. For 0.5 s
    it is an overload (``ControllerConfig.max_overload_s``): no fault, and its frames count
    towards no release; then ``saturated``, latched. A shorter one delays the release past
    its end, without a fault; its steps onto and off the rail are no impact for the grip
    reflex (``ControllerConfig.impact_rate_N_per_s``), though they step the thumb's learnt
    force faster than the reflex's rate."""
    from letgo.sim.fault_injection import ZERO_ELECTRODE

    inj = FaultInjector([Fault(kind="electrode_zero", onset=0.0, duration=1, finger="MF")])
    f = make_frame(0.0, GRASP_FORCE_E, rng=np.random.default_rng(0))
    out = inj.apply(0.0, f)
    assert out.electrodes_counts[2, ZERO_ELECTRODE] == 0.0
    changed = out.electrodes_counts != f.electrodes_counts
    assert changed.sum() == 1 and (out.pdc_counts == f.pdc_counts).all()
    long = {"kind": "electrode_zero", "finger": "TH", "onset": ONSET_S, "duration": 1.0}
    (trial,) = parse_scenario(scenario(long)).trials
    r = run_trial(trial, 0, 5, model)
    assert not r.released and not r.dropped
    (got,) = r.faults
    assert got["kind"] == "saturated" and ONSET_S + 0.49 <= got["t_s"] <= ONSET_S + 0.53
    short = {**long, "duration": 0.3}
    (trial,) = parse_scenario(scenario(short)).trials
    r = run_trial(trial, 0, 5, model)
    assert r.faults == [] and r.released and r.release_time >= ONSET_S + 0.3 + 0.25 - 0.011
    assert not any(r.series["struck"])


def test_the_same_pull_without_a_fault_releases(model: GaussianDirectionClassifier) -> None:
    """The comparison that makes the test above mean something: the pull is a real one."""
    (trial,) = parse_scenario(scenario()).trials
    r = run_trial(trial, 0, 5, model)
    assert r.released and r.taken and r.faults == [] and r.release_time > ONSET_S


def test_the_clean_trial_closest_to_the_step_check_raises_no_fault(
    model: GaussianDirectionClassifier,
) -> None:
    """The fault campaign's fault-free trial that came closest to the step check (0.016 of its
    0.03 rad, THJ2): a 10 N bump on the octagonal prism, read through the simulated encoders'
    noise, bias and backlash (on by default). No fault, nothing released."""
    from letgo.sim.fault_campaign import campaign_trials

    ct = next(c for c in campaign_trials() if c.base == 53 and c.kind is None)
    assert ct.trial.object.shape == "octagonal_prism" and ct.context == "bump"
    r = run_trial(ct.trial, 0, ct.seed, model)
    assert r.faults == [] and not r.released and not r.dropped


def test_the_campaign_pairs_every_faulty_trial_with_its_clean_one() -> None:
    from letgo.sim.fault_campaign import CONTEXTS, FAULT_ONSETS_S, KINDS, campaign_trials
    from letgo.sim.scenario import SHAPES

    trials = campaign_trials(seed=3, draws=1)
    per_base = 2 + len(KINDS) * len(FAULT_ONSETS_S)
    assert len(trials) == len(SHAPES) * len(CONTEXTS) * per_base
    assert len(campaign_trials(seed=3, draws=5)) >= 2000  # the documented full size
    for b in range(len(trials) // per_base):
        group = trials[b * per_base : (b + 1) * per_base]
        clean, held = group[:2]
        assert clean.kind is None and not clean.trial.faults and clean.releasing
        assert held.kind is None and held.trial == clean.trial and not held.releasing
        for ct in group[2:]:  # the same trial and seed, with one fault
            assert ct.seed == clean.seed and ct.base == b and len(ct.trial.faults) == 1
            assert ct.trial.model_copy(update={"faults": []}) == clean.trial
    kinds = {ct.trial.faults[0].kind for ct in trials if ct.kind}
    assert kinds == set(KINDS)


def test_the_campaign_summary_counts_what_the_fault_caused(
    model: GaussianDirectionClassifier,
) -> None:
    from letgo.sim.fault_campaign import campaign_trials, run_fault_campaign, summarize

    trials = campaign_trials(seed=3, draws=1, shapes=("cube",))
    back = next(ct.base for ct in trials if ct.context == "back")
    three = [ct for ct in trials if ct.base == back and ct.kind in (None, "nan")][:3]
    rows = run_fault_campaign(three, model)
    s = summarize(rows)
    assert s["trials"] == 3 and s["without_fault"]["faults_raised"] == 0
    assert s["held_without_fault"] == {"trials": 1, "faults_raised": 0,
                                       "dropped": int(rows[1]["dropped"])}  # fmt: skip
    assert not rows[1]["released"]  # releasing off
    nan = s["by_kind"]["nan"]
    assert nan["trials"] == 1 and nan["detected"] == 1 and nan["released_after_detection"] == 0
    assert nan["handovers_held_instead"] == int(rows[0]["taken"] and not rows[2]["taken"])
    caused = rows[2]["dropped"] and not rows[0]["dropped"]
    assert nan["drops_the_fault_caused"] == caused
    assert nan["of_them_beyond_holding"] == int(caused and not rows[1]["dropped"])
