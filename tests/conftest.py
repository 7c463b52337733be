"""Test helpers: the synthetic stream of :mod:`letgo.synthetic` (known fingertip forces), and
where the real recordings are (``../shared``, beside the repo; tests skip when it is absent)."""

from pathlib import Path

from letgo.synthetic import (  # noqa: F401  (re-exported for the tests)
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
