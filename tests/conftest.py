"""Test helpers: the synthetic stream of :mod:`letgo.analysis.synthetic` (known fingertip
forces), and where the real recordings are (``../shared``, beside the repo; tests skip when it
is absent)."""

from pathlib import Path

from letgo.analysis.synthetic import (  # noqa: F401  (re-exported for the tests)
    GRASP_FORCE_E,
    PUSH_E,
    Q_PINCH,
    REST_E,
    REST_PDC,
    grasp_frames,
    make_frame,
    perturbation_frames,
    rest_frames,
)

REAL_DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "real"
"""The real BioTAC recordings of ``../shared/data/real`` (never copied into the repo)."""

REPO = Path(__file__).resolve().parents[1]
RESULTS_MODEL = REPO / "docs" / "results" / "model.json"
"""The committed campaign model (trained on the simulated cube)."""


def record_pull(
    path: Path, direction: str, magnitude_N: float, seed: int = 1, shape: str = "cube"
) -> Path:
    """Simulate one pull on the cube, or ``shape`` (onset 0.5 s, rise 0.3 s, 1.5 s long; no
    direction model, so nothing is released) and record it as ``letgo collect`` does."""
    from letgo.io.recording import RecordingWriter
    from letgo.sim.handover import run_trial
    from letgo.sim.scenario import parse_scenario

    pull = {"kind": "pull", "direction": direction, "magnitude": magnitude_N, "onset": 0.5,
            "duration": 1.5, "rise": 0.3}  # fmt: skip
    # An exact hand (hand_errors off): the stamps on the 10 ms grid the replay tests' windows
    # are given in.
    trial = {"object": {"shape": shape, "mass": 0.05}, "perturbations": [pull],
             "hand_errors": False}  # fmt: skip
    scenario = parse_scenario({"seed": seed, "trials": [trial]})
    with RecordingWriter(path) as writer:
        run_trial(scenario.trials[0], 0, seed, None, recorder=writer)
    return path
