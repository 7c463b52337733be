"""Test helpers: the synthetic stream of :mod:`letgo.synthetic` (known fingertip forces)."""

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
