"""The release rule (paper Sect. 2.6; Algorithm 1, lines 16-21).

On every event frame the MAP direction ``dir_k`` is compared with the previous one: a change
restarts the clock (``t* = t``); otherwise, once ``t - t* >= t_th`` with ``dir_k = h*`` (the
preset release direction), the object is released.

Choices (see ``docs/design.md``):

* Time is measured with the frames' timestamps, never by counting frames, and the rule fires
  *at* ``t* + t_th`` (a 1 us tolerance absorbs floating-point error in the timestamps, about
  0.2 us for seconds since 1970): the paper's "during more than t_th seconds" is ``>``, which
  on a 10 ms grid would fire one frame late for no reason.
* A new episode (a load-force change after a quiet spell, when the priors are reset) forgets
  ``dir_{k-1}``, so the clock restarts on its first frame. Read literally, Algorithm 1 would
  keep ``t*`` from the previous episode and could release on the very first frame of a new one.
* Once released, the rule stays released until :meth:`reset`.
* Beyond the paper, ``lock_on``: once a direction among these (the pulls that must not
  release) has held for ``t_th``, the episode has been identified as no handover, and it
  cannot release until a new episode begins. In simulation a strong up pull that began to
  pull the cube out of the fingers swung to ``back`` after it had been identified as ``up``
  for 0.33 s, and was released; a receiver who wants the object pulls again after the load
  settles (``ControllerConfig.quiet_reset_s``). ``lock_after_s`` sets how long a lock
  direction must hold to lock, shorter than ``t_th`` by default in the controller
  (``ControllerConfig.release_lock_after_s``): two more up pulls that swung to ``back`` had
  been ``up`` for 0.18 and 0.24 s.
* Beyond the paper, :data:`STRUCK`: the controller passes it instead of the MAP direction
  while its grip reflex is active, and it locks the episode at once. A bump can leave the
  object settled in the fingers at an offset that a classifier can read as a weak pull; in
  simulation, with a candidate classifier that favoured weak pulls, one such offset was
  released 0.25 s after the reflex ended.
* Beyond the paper, :attr:`ReleaseRule.locked_by` says what locked an episode, so that the
  controller can lift a lock that a later reading contradicts
  (``ControllerConfig.release_unlock_from_rest``): it calls :meth:`ReleaseRule.new_episode`,
  which the offline evaluation replays from the recorded ``new_episode`` flag.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

_TIME_TOL_S = 1e-6  # float seconds since 1970 resolve about 0.2 us

STRUCK = "<struck>"
"""The direction the controller passes while its grip reflex is active: it locks the episode
at once (module docstring)."""


def _locks(rule: ReleaseRule | SequentialReleaseRule, direction: str, dwell_s: float) -> bool:
    """Whether ``direction``, the MAP class for ``dwell_s`` so far, locks the episode:
    :data:`STRUCK` at once, a ``lock_on`` direction after ``lock_after_s`` (default
    ``t_th_s``)."""
    if direction == STRUCK:
        return True
    after = rule.t_th_s if rule.lock_after_s is None else rule.lock_after_s
    return direction in rule.lock_on and dwell_s >= after - _TIME_TOL_S


def _lock(rule: ReleaseRule | SequentialReleaseRule, direction: str, dwell_s: float) -> None:
    """Lock ``rule``'s episode if ``direction`` locks it (:func:`_locks`); ``locked_by`` is
    the latest direction that did."""
    if _locks(rule, direction, dwell_s):
        rule.locked, rule.locked_by = True, direction


@dataclass
class ReleaseRule:
    """Release on ``target`` once it has been the MAP direction for ``t_th_s`` seconds.

    Attributes:
        target: ``h*``, the class name that releases (from the receiver's viewpoint).
        t_th_s: ``t_th`` in seconds.
    """

    target: str = "back"
    t_th_s: float = 0.25
    min_event_frames: int = 1
    """Beyond the paper: a release needs at least this many frames with a load-force change
    among those on which the direction has held (see :meth:`update`). 1 is the paper's rule
    whenever only event frames are passed."""
    lock_on: tuple[str, ...] = ()
    """Beyond the paper: directions that, once identified (held for ``lock_after_s``), lock
    the episode against a release (module docstring). Empty is the paper's rule."""
    lock_after_s: float | None = None
    """How long a ``lock_on`` direction must hold to lock (s); None: ``t_th_s``."""

    def __post_init__(self) -> None:
        if self.t_th_s < 0:
            raise ValueError("t_th must be non-negative")
        if self.min_event_frames < 0:
            raise ValueError("min_event_frames must be non-negative")
        if self.lock_after_s is not None and not self.lock_after_s >= 0:
            raise ValueError("lock_after_s must be non-negative or None")
        self.reset()

    def reset(self) -> None:
        self.released = False
        self.release_time_s: float | None = None
        self.new_episode()

    def new_episode(self) -> None:
        """Forget ``dir_{k-1}``: the next event frame restarts the clock (and lifts a lock)."""
        self.direction: str | None = None
        self.t_star_s: float | None = None
        self.event_frames = 0
        self.locked = False
        self.locked_by: str | None = None  # the direction that locked the episode

    def update(
        self,
        t_s: float,
        direction: str,
        event: bool = True,
        log_posterior: Sequence[float] | None = None,
    ) -> bool:
        """Lines 16-21 on a classified frame with MAP direction ``direction``; returns
        released.

        ``event``: whether the frame had a load-force change (Algorithm 1 classifies only
        those; with ``ControllerConfig.classify_on="episode"`` the frames in between are
        classified too). The release needs ``min_event_frames`` of them since ``t*``: a bump
        is over in a few frames and the grasp can settle at an offset that looks like a pull,
        which a dwell on the frames after it would take for one. ``log_posterior`` is not
        used (the signature of :class:`SequentialReleaseRule`)."""
        if self.released:
            return True
        if direction != self.direction or self.t_star_s is None:
            self.direction = direction
            self.t_star_s = t_s
            self.event_frames = 0
        self.event_frames += event
        dwell = t_s - self.t_star_s
        held = dwell >= self.t_th_s - _TIME_TOL_S
        _lock(self, direction, dwell)
        if (
            not self.locked
            and direction == self.target
            and self.event_frames >= self.min_event_frames
            and held
        ):
            self.released = True
            self.release_time_s = t_s
        return self.released


@dataclass
class SequentialReleaseRule:
    r"""Beyond the paper: release on accumulated evidence instead of a dwell time.

    On each classified frame whose (gated) MAP direction is ``target`` it adds the log ratio
    of the posterior of ``h*`` to its strongest rival, divided by ``dependence_frames``
    (``m``), and releases once the sum reaches ``log(1 / alpha)``:

    .. math::
        \Lambda_k = \max\Big(0,\ \Lambda_{k-1}
            + \tfrac{1}{m}\big[\log P(h^* | \cdot) - \max_{j \ne h^*} \log P(h^j | \cdot)\big]
            \Big), \qquad \text{release when } \Lambda_k \ge \log(1/\alpha).

    Consecutive frames share most of their window and filter state, so they are far from
    independent: dividing by ``m`` counts ``m`` frames as one observation, and under that
    assumption Wald's bound caps the false-release probability per episode at ``alpha``. A
    frame on which the direction is not ``target`` (another class, or ``h*`` stopped by a
    gate of the controller) restarts the sum, as a change of direction restarts the
    ``t_th`` clock; ``lock_on`` works as in :class:`ReleaseRule`, with ``t_th_s`` as the
    identification time of the locking directions; ``t_th_s = inf`` disables releasing, as it
    does for :class:`ReleaseRule` (the ROS node holds that way while no handover is asked
    for). How fast and how safe it is against the ``t_th`` rule on the same trials:
    ``letgo evaluate``'s report (docs/results).
    """

    target: str
    classes: tuple[str, ...]
    alpha: float = 1e-3
    dependence_frames: float = 5.0
    lock_on: tuple[str, ...] = ()
    t_th_s: float = 0.25
    lock_after_s: float | None = None
    """As :attr:`ReleaseRule.lock_after_s`; None: ``t_th_s``."""

    def __post_init__(self) -> None:
        if not 0.0 < self.alpha < 1.0:
            raise ValueError("alpha must be in (0, 1)")
        if self.dependence_frames <= 0.0:
            raise ValueError("dependence_frames must be positive")
        if self.lock_after_s is not None and not self.lock_after_s >= 0:
            raise ValueError("lock_after_s must be non-negative or None")
        if self.target not in self.classes:
            raise ValueError(f"target {self.target!r} is not among the classes")
        self._k = self.classes.index(self.target)
        self._threshold = math.log(1.0 / self.alpha)
        self.reset()

    def reset(self) -> None:
        self.released = False
        self.release_time_s: float | None = None
        self.new_episode()

    def new_episode(self) -> None:
        """Evidence, direction and lock start again."""
        self.evidence = 0.0
        self.direction: str | None = None
        self.t_star_s: float | None = None
        self.locked = False
        self.locked_by: str | None = None  # the direction that locked the episode

    def update(
        self,
        t_s: float,
        direction: str,
        event: bool = True,
        log_posterior: Sequence[float] | None = None,
    ) -> bool:
        """One classified frame: its gated MAP direction and the posterior's logarithm."""
        if self.released:
            return True
        if direction != self.direction or self.t_star_s is None:
            self.direction, self.t_star_s = direction, t_s
        _lock(self, direction, t_s - self.t_star_s)
        if direction != self.target or log_posterior is None:
            self.evidence = 0.0
            return False
        lp = list(log_posterior)
        rival = max(v for j, v in enumerate(lp) if j != self._k)
        self.evidence = max(0.0, self.evidence + (lp[self._k] - rival) / self.dependence_frames)
        if self.evidence >= self._threshold and not self.locked and math.isfinite(self.t_th_s):
            self.released = True
            self.release_time_s = t_s
        return self.released
