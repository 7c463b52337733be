"""MuJoCo model of the Shadow hand (forearm, wrist, palm, TH, FF, MF) with BioTAC fingertips.

Built in code with :class:`mujoco.MjSpec` from the chain :data:`letgo.core.kinematics.SHADOW_LINKS`,
so the simulated kinematics is the numpy one by construction. Shapes are primitives (capsules,
boxes): nothing is read from disk or downloaded.

World placement (see ``docs/frames.md``): world ``z`` is up and the receiver stands at world
``+x`` facing the robot. The forearm is fixed and horizontal, its axis ``z_B`` along world
``+x`` (the fingers point at the receiver), with the palm facing down: ``x_B`` (the palm's
normal) is world ``-z``, ``y_B`` (towards the thumb and first finger) world ``+y``, i.e.
``R_world<-B = R_y(90 deg) = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]``. Why: the pinch axis of this
hand lies in its ``x_B``-``z_B`` plane, so with the palm down gravity lies in that plane, and
the wrist extension of the documented pinch (WRJ1 = -0.5255 rad) tilts the pinch about 30 deg
against the weight: the thumb, under and behind the object, pushes it upwards and carries part
of the weight as a normal force; the first and middle finger lie side by side over it, on the
receiver's side. A sideways palm would leave the whole weight to friction.

Contact model: BioTAC fingertips are soft (``solref``/``solimp`` of :data:`TIP_SOLREF`,
:data:`TIP_SOLIMP`: 1.7 mm penetration at 1 N, 2.0 mm at 2 N); their contacts with an object are
explicit pairs (added by :mod:`letgo.sim.objects`) so that the object's friction applies. The
other links are hard and touch the object through ``contype``/``conaffinity``; fingers collide
with each other but not with the palm or within a finger.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Final, Literal

import mujoco
import numpy as np
from numpy.typing import NDArray

from letgo.core.frames import FINGERS, JOINT_NAMES
from letgo.core.kinematics import DISTAL_P_TIP_M, DISTAL_R_TIP, FINGER_DISTAL_BODY, SHADOW_LINKS
from letgo.sim.actuation import ACTUATION, WRIST_JOINTS

Actuation = Literal["effort", "position"]

TIMESTEP_S: Final = 0.002
"""2 ms: a 0.85 N push on the held cube moves it along the same path (within 0.01 mm) as with
1 ms and 0.5 ms steps, and the hold loop runs >10x real time with a Python controller."""

NOSLIP_ITERATIONS: Final = 10
"""No-slip solver passes (see :func:`build_hand_spec`)."""

FOREARM_POS_M: Final = (-0.35, 0.0, 1.05)
"""Forearm (base B) origin in the world (m): the grasped object ends up near world x = 0."""

WORLD_R_BASE: Final = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
"""Rotation world <- B: columns are x_B, y_B, z_B in world (x_B = -z, y_B = +y, z_B = +x)."""

BASE_BODY: Final = "forearm"

LINK_MASS_KG: Final[dict[str, float]] = {
    "forearm": 3.0, "wrist": 0.1, "palm": 0.3,
    "ffknuckle": 0.008, "ffproximal": 0.03, "ffmiddle": 0.017, "ffdistal": 0.013,
    "mfknuckle": 0.008, "mfproximal": 0.03, "mfmiddle": 0.017, "mfdistal": 0.013,
    "thbase": 0.01, "thproximal": 0.04, "thhub": 0.005, "thmiddle": 0.02, "thdistal": 0.017,
}  # fmt: skip
"""Body masses of ``docs/shadow_hand.md`` (kg)."""

FINGER_DAMPING_NMS_PER_RAD: Final = 0.05
WRIST_DAMPING_NMS_PER_RAD: Final = 0.5
FINGER_ARMATURE_KGM2: Final = 2e-4
WRIST_ARMATURE_KGM2: Final = 1e-3
"""Joint damping and reflected rotor/tendon inertia, as in the public E3M5 model."""

TIP_RADIUS_M: Final = 0.008
TIP_LENGTH_M: Final = 0.028
"""BioTAC outer skin: 8 mm radius, 28 mm long, from the distal joint to the tip's end."""

TIP_SOLREF: Final = (0.01, 1.0)
TIP_SOLIMP: Final = (0.3, 0.95, 0.003, 0.5, 2.0)
"""Soft skin: impedance rises from 0.3 to 0.95 over 3 mm of penetration, 10 ms time constant."""

TIP_FRICTION: Final = (1.0, 0.005, 0.0001)
"""Rubber skin: sliding, torsional (m), rolling (m) friction."""

TIP_GEOM: Final[dict[str, str]] = {f: f"{f}_biotac" for f in FINGERS}
TIP_SITE: Final[dict[str, str]] = {f: f"{f}_tip" for f in FINGERS}
"""Names of the BioTAC geoms and of the sites at the BioTAC frames E_j."""

# Collision bits: 1 world/object, 2 palm and forearm, one bit per finger.
_BIT_WORLD, _BIT_PALM = 1, 2
_FINGER_BIT: Final = {"TH": 4, "FF": 8, "MF": 16}
_ALL_FINGER_BITS: Final = sum(_FINGER_BIT.values())

_BODY_FINGER: Final = {
    link.body: f for f in FINGERS for link in SHADOW_LINKS if link.body.startswith(f.lower())
}


@dataclass(frozen=True, slots=True)
class _Capsule:
    """A capsule from ``p0_m`` to ``p1_m`` (body frame) of radius ``radius_m``."""

    p0_m: tuple[float, float, float]
    p1_m: tuple[float, float, float]
    radius_m: float


@dataclass(frozen=True, slots=True)
class _Box:
    centre_m: tuple[float, float, float]
    half_m: tuple[float, float, float]


_TIP = _Capsule((0, 0, TIP_RADIUS_M), (0, 0, TIP_LENGTH_M - TIP_RADIUS_M), TIP_RADIUS_M)
_PROXIMAL = _Capsule((0, 0, 0.005), (0, 0, 0.045), 0.009)
# Shorter than the link so its rounded end stays inside the BioTAC when the tip flexes.
_MIDDLE = _Capsule((0, 0, 0.003), (0, 0, 0.021), 0.009)

_SHAPES: Final[dict[str, _Capsule | _Box]] = {
    "forearm": _Capsule((0, 0, 0.02), (0, 0, 0.16), 0.04),
    "wrist": _Capsule((-0.018, 0, 0.016), (0.018, 0, 0.016), 0.016),
    "palm": _Box((0.0, 0.0, 0.044), (0.042, 0.011, 0.044)),
    "ffproximal": _PROXIMAL, "ffmiddle": _MIDDLE, "ffdistal": _TIP,
    "mfproximal": _PROXIMAL, "mfmiddle": _MIDDLE, "mfdistal": _TIP,
    "thbase": _Capsule((0, 0, 0), (0, 0, 0), 0.013),
    "thproximal": _Capsule((0, 0, 0.011), (0, 0, 0.029), 0.0105),
    "thmiddle": _Capsule((0, 0, 0.008), (0, 0, 0.024), 0.0085),
    "thdistal": _TIP,
}  # fmt: skip
"""Collision shapes per body; bodies without one (knuckles, thumb hub) are point-like."""

_GREY = (0.25, 0.25, 0.27, 1.0)
_SKIN = (0.85, 0.75, 0.45, 1.0)


def _inertia(shape: _Capsule | _Box | None, mass_kg: float) -> tuple[NDArray[np.float64], ...]:
    """Centre of mass and principal inertia (body axes) of a solid of uniform density.

    A capsule is treated as a solid cylinder of length ``L = |p1 - p0| + 2 r`` along its axis:
    ``I_axis = m r^2 / 2``, ``I_perp = m (3 r^2 + L^2) / 12``. A box of half sizes ``a, b, c``:
    ``I_x = m (b^2 + c^2) / 3`` and cyclic. A point-like body gets a 6 mm sphere,
    ``I = 2 m r^2 / 5``.
    """
    if isinstance(shape, _Box):
        a, b, c = shape.half_m
        inertia = mass_kg / 3.0 * np.array([b * b + c * c, a * a + c * c, a * a + b * b])
        return np.array(shape.centre_m), inertia
    if shape is None:
        return np.zeros(3), np.full(3, 0.4 * mass_kg * 0.006**2)
    p0, p1 = np.array(shape.p0_m), np.array(shape.p1_m)
    r = shape.radius_m
    length = float(np.linalg.norm(p1 - p0)) + 2 * r
    i_axis = mass_kg * r * r / 2.0
    i_perp = mass_kg * (3 * r * r + length * length) / 12.0
    # All capsules run along a body axis; pick which one.
    axis = int(np.argmax(np.abs(p1 - p0))) if length > 2 * r else 2
    inertia = np.full(3, i_perp)
    inertia[axis] = i_axis
    return (p0 + p1) / 2.0, inertia


def _collision_bits(body: str, is_tip: bool) -> tuple[int, int]:
    """``(contype, conaffinity)``: links touch the world/object and the other fingers; the
    BioTAC touches objects only through explicit pairs (so no world bit)."""
    finger = _BODY_FINGER.get(body)
    if finger is None:
        return _BIT_PALM, _BIT_WORLD
    own = _FINGER_BIT[finger]
    others = _ALL_FINGER_BITS - own
    return own, others if is_tip else others | _BIT_WORLD


def _add_shape(body: mujoco.MjsBody, name: str, shape: _Capsule | _Box) -> mujoco.MjsGeom:
    is_tip = shape is _TIP
    geom = body.add_geom()
    geom.name = TIP_GEOM[_BODY_FINGER[name]] if is_tip else f"{name}_geom"
    if isinstance(shape, _Box):
        geom.type = mujoco.mjtGeom.mjGEOM_BOX
        geom.pos = shape.centre_m
        geom.size = shape.half_m
    elif shape.p0_m == shape.p1_m:
        geom.type = mujoco.mjtGeom.mjGEOM_SPHERE
        geom.pos = shape.p0_m
        geom.size = (shape.radius_m, 0, 0)
    else:
        geom.type = mujoco.mjtGeom.mjGEOM_CAPSULE
        geom.fromto = (*shape.p0_m, *shape.p1_m)
        geom.size = (shape.radius_m, 0, 0)
    geom.contype, geom.conaffinity = _collision_bits(name, is_tip)
    geom.mass = 0.0  # inertia is explicit on the body
    if is_tip:
        geom.rgba = _SKIN
        geom.solref = TIP_SOLREF
        geom.solimp = TIP_SOLIMP
        geom.friction = TIP_FRICTION
        geom.condim = 4
    else:
        geom.rgba = _GREY
    return geom


def _add_body(parent: mujoco.MjsBody, name: str) -> mujoco.MjsBody:
    body = parent.add_body()
    body.name = name
    shape = _SHAPES.get(name)
    com, inertia = _inertia(shape, LINK_MASS_KG[name])
    body.explicitinertial = True
    body.mass = LINK_MASS_KG[name]
    body.ipos = com
    body.inertia = inertia
    if shape is not None:
        _add_shape(body, name, shape)
    return body


def _mat_to_quat(R: NDArray[np.float64]) -> NDArray[np.float64]:
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(R, dtype=np.float64).ravel())
    return quat


def _add_scene_dressing(spec: mujoco.MjSpec) -> None:
    """Sky, floor, light and cameras (the receiver's view from +x, a view from the thumb's
    side); all generated, no files."""
    sky = spec.add_texture()
    sky.name = "sky"
    sky.type = mujoco.mjtTexture.mjTEXTURE_SKYBOX
    sky.builtin = mujoco.mjtBuiltin.mjBUILTIN_GRADIENT
    sky.rgb1, sky.rgb2 = (0.92, 0.94, 0.97), (0.55, 0.62, 0.72)
    sky.width, sky.height = 256, 1536
    checker = spec.add_texture()
    checker.name = "floor_checker"
    checker.type = mujoco.mjtTexture.mjTEXTURE_2D
    checker.builtin = mujoco.mjtBuiltin.mjBUILTIN_CHECKER
    checker.rgb1, checker.rgb2 = (0.62, 0.64, 0.67), (0.52, 0.54, 0.57)
    checker.width, checker.height = 256, 256
    material = spec.add_material()
    material.name = "floor_material"
    material.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = checker.name
    material.texrepeat = (8, 8)
    material.reflectance = 0.05
    world = spec.worldbody
    floor = world.add_geom()
    floor.name = "floor"
    floor.type = mujoco.mjtGeom.mjGEOM_PLANE
    floor.size = (2.0, 2.0, 0.05)
    floor.material = material.name
    floor.contype, floor.conaffinity = _BIT_WORLD, _BIT_WORLD
    light = world.add_light()
    light.name = "key_light"
    light.pos = (0.5, -0.6, 2.2)
    light.dir = (-0.3, 0.35, -1.0)
    light.castshadow = True
    for name, pos, target in (
        ("receiver_view", (0.45, 0.0, 1.15), (0.0, 0.0, 1.02)),
        ("thumb_side_view", (-0.05, 0.50, 1.12), (-0.08, 0.0, 1.03)),
    ):
        add_camera(spec, name, pos, target)


def look_at_quat(
    pos: tuple[float, float, float],
    target: tuple[float, float, float],
    up: tuple[float, float, float] = (0.0, 0.0, 1.0),
) -> NDArray[np.float64]:
    """Orientation of a camera at ``pos`` looking at ``target``, ``up`` pointing up in the
    image (MuJoCo cameras look along their ``-z`` axis with ``y`` up in the image)."""
    back = np.asarray(pos, dtype=float) - np.asarray(target, dtype=float)
    back /= np.linalg.norm(back)
    right = np.cross(np.asarray(up, dtype=float), back)
    right /= np.linalg.norm(right)
    return _mat_to_quat(np.column_stack([right, np.cross(back, right), back]))


def add_camera(
    spec: mujoco.MjSpec,
    name: str,
    pos: tuple[float, float, float],
    target: tuple[float, float, float],
    fovy_deg: float = 40.0,
    up: tuple[float, float, float] = (0.0, 0.0, 1.0),
) -> None:
    """A fixed world camera at ``pos`` looking at ``target``."""
    cam = spec.worldbody.add_camera()
    cam.name = name
    cam.pos = pos
    cam.quat = look_at_quat(pos, target, up)
    cam.fovy = fovy_deg


def _add_actuators(spec: mujoco.MjSpec, actuation: Actuation) -> None:
    """One actuator per joint, in the order of :data:`letgo.core.frames.JOINT_NAMES` (so
    ``data.ctrl[i]`` drives ``JOINT_NAMES[i]``)."""
    ranges = {link.joint: link.range_rad for link in SHADOW_LINKS}
    for name in JOINT_NAMES:
        spec_act = ACTUATION[name]
        act = spec.add_actuator()
        act.name = name
        act.target = name
        act.trntype = mujoco.mjtTrn.mjTRN_JOINT
        limit = spec_act.effort_limit_Nm
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.forcerange = (-limit, limit)
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        if name in WRIST_JOINTS or actuation == "position":
            act.set_to_position(kp=spec_act.servo_kp_Nm_per_rad, kv=spec_act.servo_kv_Nms_per_rad)
            act.ctrlrange = ranges[name]
        else:
            act.set_to_motor()
            act.ctrlrange = (-limit, limit)


def build_hand_spec(
    actuation: Actuation = "effort",
    timestep_s: float = TIMESTEP_S,
    forearm_pos_m: tuple[float, float, float] = FOREARM_POS_M,
    world_R_base: NDArray[np.float64] = WORLD_R_BASE,
) -> mujoco.MjSpec:
    """The hand in its world, without an object.

    Args:
        actuation: ``"effort"`` — torque motors on the 13 finger joints (the paper's effort
            control), or ``"position"`` — position servos on them (the comparison). The wrist
            is always held by stiff position servos.
        timestep_s: integration step.
        forearm_pos_m, world_R_base: placement of the fixed forearm (base frame B).

    Returns:
        An editable spec; compile with ``spec.compile()``.
    """
    spec = mujoco.MjSpec()
    spec.modelname = "letgo_shadow_biotac"
    spec.compiler.degree = False  # every angle here is in radians
    opt = spec.option
    opt.timestep = timestep_s
    opt.gravity = (0.0, 0.0, -9.81)
    opt.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    # Elliptic cones with a high impratio: little creep of a held object under steady load.
    opt.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    opt.impratio = 10.0
    # MuJoCo's soft friction lets a held object creep (~1 mm/s here); the no-slip pass
    # removes that creep, as a rubber pad under the friction limit does not slide.
    opt.noslip_iterations = NOSLIP_ITERATIONS
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 960
    spec.visual.quality.shadowsize = 2048

    _add_scene_dressing(spec)
    forearm = _add_body(spec.worldbody, BASE_BODY)
    forearm.pos = forearm_pos_m
    forearm.quat = _mat_to_quat(world_R_base)

    bodies = {BASE_BODY: forearm}
    for link in SHADOW_LINKS:
        body = _add_body(bodies[link.parent], link.body)
        body.pos = link.pos_m
        n = math.sqrt(sum(c * c for c in link.quat_wxyz))
        body.quat = tuple(c / n for c in link.quat_wxyz)
        joint = body.add_joint()
        joint.name = link.joint
        joint.type = mujoco.mjtJoint.mjJNT_HINGE
        joint.axis = link.axis
        joint.range = link.range_rad
        joint.limited = mujoco.mjtLimited.mjLIMITED_TRUE
        wrist = link.joint in WRIST_JOINTS
        damping = WRIST_DAMPING_NMS_PER_RAD if wrist else FINGER_DAMPING_NMS_PER_RAD
        joint.damping = (damping, 0.0, 0.0)  # linear term only
        joint.armature = WRIST_ARMATURE_KGM2 if wrist else FINGER_ARMATURE_KGM2
        bodies[link.body] = body

    tip_quat = _mat_to_quat(DISTAL_R_TIP)
    for finger in FINGERS:
        site = bodies[FINGER_DISTAL_BODY[finger]].add_site()
        site.name = TIP_SITE[finger]
        site.pos = DISTAL_P_TIP_M
        site.quat = tip_quat
        site.size = (0.002, 0, 0)
        site.rgba = (0.9, 0.1, 0.1, 1.0)
    _add_actuators(spec, actuation)
    return spec
