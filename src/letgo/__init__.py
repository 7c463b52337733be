"""letgo: reliable robot-to-human handovers through tactile sensing.

The core runs Algorithm 1 of Gómez Eguíluz et al., "Reliable robotic handovers through tactile
sensing", one sensor frame at a time: BioTAC forces (Eq. 3-5), load-force change events
(Eq. 6), Kalman-filtered force-direction features, a recursive Bayes classifier (Eq. 7-8), the
``t_th`` release rule and the effort law (Eq. 2). Start with
:class:`letgo.core.controller.HandoverController`.
"""

__version__ = "0.1.0"
