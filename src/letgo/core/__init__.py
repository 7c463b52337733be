"""The core: one raw sensor frame in, one decision and the joint efforts out (Algorithm 1).

``frames`` (the raw data a hand gives) -> ``biotac`` / ``force_model`` (fingertip forces,
Eq. 3-5 and the learnt 3-D force) -> ``kinematics`` (to the base frame) -> ``events``
(Eq. 6) and ``features`` (Kalman filter) -> ``classifier`` (Eq. 7-8) -> ``release`` (the
``t_th`` rule) and ``control`` (Eq. 2), with ``faults`` guarding every frame, ``calibration``
the rest levels and references, ``pull`` the receiver's force on the object, and
``controller`` running them in order. The core imports nothing above it (``tests/test_layers.py``).
"""
