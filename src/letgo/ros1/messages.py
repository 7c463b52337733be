"""ROS 1 message types that no Debian package ships, generated from their text at run time.

``sr_robot_msgs`` (the Shadow hand's messages) and letgo's own types are not installable here
without catkin, so their classes are built by :func:`genpy.dynamic.generate_dynamic` from the
definitions below. ROS 1 checks a connection by the md5 of the *definition*, so these classes
are wire-compatible with the real packages: ``sr_robot_msgs/BiotacAll`` comes out as
``e27dd065f854b80a2d092dd322ddfd40``, the real package's (tested).

The handover action is expanded by hand into the seven messages ``genaction.py`` would make
(Debian ships no ``genaction.py``): Goal, Result, Feedback, their ``Action*`` wrappers with
``Header``, ``actionlib_msgs/GoalID`` and ``GoalStatus``, and the ``Action`` itself.

Needs ``genpy`` and the ``std_msgs`` and ``actionlib_msgs`` Python modules (Debian's
``python3-genpy``, ``python3-std-msgs``, ``ros-actionlib-msgs``); imported only by the ROS node.
"""

from __future__ import annotations

from functools import cache
from typing import Any, Final

BIOTAC_MSG: Final = """\
int16 pac0
int16 pac1
int16 pdc
int16 tac
int16 tdc
int16[] electrodes
"""
"""``sr_robot_msgs/Biotac`` as the current Shadow driver defines it (no PAC array)."""

BIOTAC_ALL_MSG: Final = """\
Header header
Biotac[5] tactiles
"""
"""``sr_robot_msgs/BiotacAll``: slots FF, MF, RF, LF, TH."""

BIOTAC_ALL_MD5: Final = "e27dd065f854b80a2d092dd322ddfd40"

DECISION_MSG: Final = """\
Header header
string direction
bool event
bool released
float64 load_change
string fault
"""
"""``letgo/Decision``: what one core step decided (the ROS 1 twin of the recordings'
``letgo/msg/Decision``): ``direction`` and ``fault`` are empty for none, ``load_change``
(Eq. 6) is NaN while the window fills."""

POSTERIOR_MSG: Final = """\
Header header
string[] classes
float64[] probabilities
"""
"""``letgo/Posterior``: ``p(h | X)`` at one core step, one value per class (none without a
model, and none before the first load-force event)."""

HANDOVER_GOAL_MSG: Final = """\
string direction
float64 t_th
"""
"""``letgo/HandoverGoal``: the preset release direction ``h*`` (empty: the node's default) and
``t_th`` in seconds (0 or less: the node's default)."""

HANDOVER_RESULT_MSG: Final = """\
bool released
time release_time
string message
"""
"""``letgo/HandoverResult``: whether the object was released, the stamp of the frame that
released it (zero if not), and why not (cancelled, fault, ...)."""

HANDOVER_FEEDBACK_MSG: Final = """\
string[] classes
float64[] posterior
string direction
"""
"""``letgo/HandoverFeedback``: the current posterior and MAP direction."""

_SEP: Final = "=" * 80 + "\n"
PKG: Final = "letgo"
ACTION: Final = "Handover"


def _cat(main: str, deps: list[tuple[str, str]]) -> str:
    """A definition followed by its ``MSG:`` dependency blocks (ROS 1's concatenated form)."""
    return main + "".join(f"{_SEP}MSG: {name}\n{text}" for name, text in deps)


def _std_header_text() -> str:
    from std_msgs.msg import Header

    return Header._full_text


@cache
def sr_robot_msgs() -> dict[str, Any]:
    """``{"Biotac": cls, "BiotacAll": cls}``."""
    import genpy.dynamic

    text = _cat(
        BIOTAC_ALL_MSG,
        [("std_msgs/Header", _std_header_text()), ("sr_robot_msgs/Biotac", BIOTAC_MSG)],
    )
    types = genpy.dynamic.generate_dynamic("sr_robot_msgs/BiotacAll", text)
    return {"Biotac": types["sr_robot_msgs/Biotac"], "BiotacAll": types["sr_robot_msgs/BiotacAll"]}


@cache
def letgo_msgs() -> dict[str, Any]:
    """``Decision``, ``Posterior`` and the handover action's seven messages (``HandoverAction``,
    ``HandoverGoal``, ...), by short name."""
    import genpy.dynamic
    from actionlib_msgs.msg import GoalID, GoalStatus

    header = ("std_msgs/Header", _std_header_text())
    out: dict[str, Any] = {}
    for name, text in (("Decision", DECISION_MSG), ("Posterior", POSTERIOR_MSG)):
        full = f"{PKG}/{name}"
        out[name] = genpy.dynamic.generate_dynamic(full, _cat(text, [header]))[full]

    goal, result, feedback = (f"{PKG}/{ACTION}{s}" for s in ("Goal", "Result", "Feedback"))
    wrappers = {
        f"{PKG}/{ACTION}ActionGoal": f"Header header\nactionlib_msgs/GoalID goal_id\n{goal} goal\n",
        f"{PKG}/{ACTION}ActionResult": (
            f"Header header\nactionlib_msgs/GoalStatus status\n{result} result\n"
        ),
        f"{PKG}/{ACTION}ActionFeedback": (
            f"Header header\nactionlib_msgs/GoalStatus status\n{feedback} feedback\n"
        ),
    }
    action_text = "".join(
        f"{name} action_{name.split('Action')[-1].lower()}\n" for name in wrappers
    )
    deps = [
        *wrappers.items(),
        header,
        ("actionlib_msgs/GoalID", GoalID._full_text),
        ("actionlib_msgs/GoalStatus", GoalStatus._full_text.split(_SEP)[0]),
        (goal, HANDOVER_GOAL_MSG),
        (result, HANDOVER_RESULT_MSG),
        (feedback, HANDOVER_FEEDBACK_MSG),
    ]
    types = genpy.dynamic.generate_dynamic(f"{PKG}/{ACTION}Action", _cat(action_text, deps))
    for full, cls in types.items():
        if full.startswith(f"{PKG}/"):
            out[full.split("/", 1)[1]] = cls
    return out
