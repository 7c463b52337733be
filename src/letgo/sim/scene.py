"""The hand, one object and its stored grasp as a keyframe: the model the simulator runs.

``build_scene("cube")`` compiles the hand (:mod:`letgo.sim.hand_model`) with the cube
(:mod:`letgo.sim.objects`) placed in its stored grasp, and a keyframe :data:`GRASP_KEY` with the
grasp's joint angles, object pose and actuator set-points. ``reset_to_grasp`` loads it. In
effort mode the keyframe's finger controls are the torques that held the object offline; in
position mode they are the servo set-points ``q + tau / kp`` that give the same torques at the
keyframe.
"""

from __future__ import annotations

from typing import Final

import mujoco
import numpy as np

from letgo.core.frames import JOINT_NAMES
from letgo.core.kinematics import SHADOW_LINKS
from letgo.sim.actuation import ACTUATION, WRIST_JOINTS
from letgo.sim.grasps import Grasp, get_grasp
from letgo.sim.hand_model import Actuation, build_hand_spec
from letgo.sim.objects import ObjectSpec, add_object, get_object

GRASP_KEY: Final = "grasp"


def keyframe_ctrl(grasp: Grasp, actuation: Actuation) -> np.ndarray:
    """Actuator controls ``(15,)`` reproducing the grasp's torques at its joint angles."""
    ranges = {link.joint: link.range_rad for link in SHADOW_LINKS}
    ctrl = np.empty(len(JOINT_NAMES))
    for i, name in enumerate(JOINT_NAMES):
        act = ACTUATION[name]
        if name in WRIST_JOINTS:
            ctrl[i] = grasp.wrist_setpoint_rad[WRIST_JOINTS.index(name)]
        elif actuation == "effort":
            limit = act.effort_limit_Nm
            ctrl[i] = np.clip(grasp.joint_torques_Nm[i], -limit, limit)
        else:
            q = grasp.joint_positions_rad[i] + grasp.joint_torques_Nm[i] / act.servo_kp_Nm_per_rad
            ctrl[i] = np.clip(q, *ranges[name])
    return ctrl


def build_scene_spec(
    obj: str | ObjectSpec | None = "cube",
    actuation: Actuation = "effort",
    grasp: Grasp | None = None,
    use_stored_grasp: bool = True,
) -> mujoco.MjSpec:
    """Spec of hand + object (+ keyframe). ``grasp`` overrides the stored one; with
    ``use_stored_grasp=False`` and no ``grasp`` the object is placed away from the hand and
    no keyframe is added."""
    spec = build_hand_spec(actuation=actuation)
    if obj is None:
        return spec
    spec_obj = get_object(obj) if isinstance(obj, str) else obj
    if grasp is None and use_stored_grasp:
        grasp = get_grasp(spec_obj.name)
    if grasp is None:
        add_object(spec, spec_obj)
        return spec
    pos = tuple(float(x) for x in grasp.object_pos_m)
    quat = tuple(float(x) for x in grasp.object_quat_wxyz)
    add_object(spec, spec_obj, pos_m=pos, quat_wxyz=quat)  # type: ignore[arg-type]
    key = spec.add_key()
    key.name = GRASP_KEY
    key.qpos = grasp.qpos.tolist()
    key.qvel = [0.0] * (len(JOINT_NAMES) + 6)
    key.ctrl = keyframe_ctrl(grasp, actuation).tolist()
    return spec


def build_scene(
    obj: str | ObjectSpec | None = "cube",
    actuation: Actuation = "effort",
    grasp: Grasp | None = None,
    use_stored_grasp: bool = True,
) -> mujoco.MjModel:
    """Compiled :func:`build_scene_spec`."""
    return build_scene_spec(obj, actuation, grasp, use_stored_grasp).compile()


def reset_to_grasp(model: mujoco.MjModel, data: mujoco.MjData) -> None:
    """Load the grasp keyframe and compute the kinematics for it."""
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, GRASP_KEY)
    if key < 0:
        raise ValueError("model has no grasp keyframe")
    mujoco.mj_resetDataKeyframe(model, data, key)
    mujoco.mj_forward(model, data)
