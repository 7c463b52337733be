"""The paper's hand-over objects as free rigid bodies.

Object frame ``O`` (``docs/frames.md``): origin at the centroid (= centre of mass, uniform
density), axes along the object's symmetry axes. Each object has a *grasp axis* ``z_O``: the
thumb presses on the ``-z_O`` side towards ``+z_O``, the first and middle finger on the
``+z_O`` side, side by side along ``y_O``.

* ``cube`` — the paper's foam cube, 4.5 x 3.9 x 3.25 cm (``x_O``, ``y_O``, ``z_O``): pinched
  across its 3.25 cm side, the fingers side by side along the 4.5 cm side.
* ``cylinder`` — 3.9 cm diameter, 4.5 cm long, axis ``y_O``: pinched across the diameter.
* ``octagon`` — octagonal prism 3.9 cm across flats, 4.5 cm long, axis ``y_O``, flats facing
  ``±z_O``: pinched across two flats.
* ``triangle`` — equilateral triangular prism, 4.5 cm sides, 3.25 cm long, axis ``z_O``:
  pinched across its two triangular ends (its only parallel faces).
* ``sphere`` — 3.9 cm diameter.

Prisms are convex meshes whose vertices are computed here (nothing read from disk).
Contacts between a BioTAC and the object are explicit pairs carrying the soft skin's
``solref``/``solimp`` and the object's friction ``mu`` (sliding ``mu``, torsional and rolling
from :data:`letgo.sim.hand_model.TIP_FRICTION`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Final, Literal

import mujoco
import numpy as np
from numpy.typing import NDArray

from letgo.core.frames import FINGERS
from letgo.sim.hand_model import TIP_FRICTION, TIP_GEOM, TIP_SOLIMP, TIP_SOLREF

Shape = Literal["box", "cylinder", "prism", "sphere"]

OBJECT_BODY: Final = "object"
OBJECT_GEOM: Final = "object_geom"
OBJECT_JOINT: Final = "object_free"

DEFAULT_MASS_KG: Final = 0.05
"""A stiff foam block of this size weighs 10-60 g; 50 g makes the weight a clear load."""

DEFAULT_FRICTION: Final = 1.0
"""BioTAC rubber on foam: high (paper, Sect. 2.1)."""


@dataclass(frozen=True, slots=True)
class ObjectSpec:
    """A hand-over object.

    Attributes:
        name: identifier (also the grasp's key in ``grasps.json``).
        shape: ``box`` (``size_m`` = full x, y, z), ``cylinder`` (diameter, length; axis
            ``y_O``), ``prism`` (across flats or side, length, see ``n_sides``), ``sphere``
            (diameter).
        size_m: dimensions in metres as above.
        mass_kg: total mass; the inertia follows from the shape at uniform density.
        friction: sliding friction coefficient against the fingertips (and other links).
        n_sides: polygon sides of a prism (8: ``size_m[0]`` is across flats, axis ``y_O``;
            3: ``size_m[0]`` is the side, axis ``z_O``).
    """

    name: str
    shape: Shape
    size_m: tuple[float, ...]
    mass_kg: float = DEFAULT_MASS_KG
    friction: float = DEFAULT_FRICTION
    n_sides: int = 0

    def with_(self, **changes: float) -> ObjectSpec:
        """A copy with other mass or friction, e.g. ``cube.with_(mass_kg=0.1)``."""
        return replace(self, **changes)  # type: ignore[arg-type]

    @property
    def grasp_width_m(self) -> float:
        """Extent along the grasp axis ``z_O`` (thumb pad to finger pads)."""
        if self.shape == "box":
            return self.size_m[2]
        if self.shape == "prism" and self.n_sides == 3:
            return self.size_m[1]
        return self.size_m[0]


OBJECTS: Final[dict[str, ObjectSpec]] = {
    o.name: o
    for o in (
        ObjectSpec("cube", "box", (0.045, 0.039, 0.0325)),
        ObjectSpec("cylinder", "cylinder", (0.039, 0.045)),
        ObjectSpec("octagon", "prism", (0.039, 0.045), n_sides=8),
        ObjectSpec("triangle", "prism", (0.045, 0.0325), n_sides=3),
        ObjectSpec("sphere", "sphere", (0.039,)),
    )
}
"""The objects of the paper (cube, cylinder, octagonal prism) and two more."""


def prism_vertices(obj: ObjectSpec) -> NDArray[np.float64]:
    """Vertices ``(2 n, 3)`` of a right prism with a regular n-gon section, in frame O.

    Octagon (axis ``y_O``): circumradius ``R = d / (2 cos(pi / n))`` for ``d`` across flats,
    vertices at angles ``pi/n + 2 pi k / n`` in the ``z_O x_O`` plane, so that flats face
    ``±z_O`` and ``±x_O``. Triangle (axis ``z_O``): ``R = s / sqrt(3)``, one vertex on
    ``+x_O``.
    """
    n = obj.n_sides
    width, length = obj.size_m[0], obj.size_m[1]
    if n == 3:
        radius = width / math.sqrt(3.0)
        angles = 2 * math.pi * np.arange(n) / n
        ring = np.column_stack([radius * np.cos(angles), radius * np.sin(angles)])
        return np.array([(x, y, s * length / 2) for s in (-1, 1) for x, y in ring])
    radius = width / (2 * math.cos(math.pi / n))
    angles = math.pi / n + 2 * math.pi * np.arange(n) / n
    ring = np.column_stack([radius * np.cos(angles), radius * np.sin(angles)])  # (z, x)
    return np.array([(x, s * length / 2, z) for s in (-1, 1) for z, x in ring])


def add_object(
    spec: mujoco.MjSpec,
    obj: ObjectSpec,
    pos_m: tuple[float, float, float] = (0.0, 0.0, 0.5),
    quat_wxyz: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0),
) -> None:
    """Add ``obj`` as a free body named :data:`OBJECT_BODY`, with BioTAC contact pairs."""
    body = spec.worldbody.add_body()
    body.name = OBJECT_BODY
    body.pos = pos_m
    body.quat = quat_wxyz
    joint = body.add_freejoint()
    joint.name = OBJECT_JOINT
    geom = body.add_geom()
    geom.name = OBJECT_GEOM
    if obj.shape == "box":
        geom.type = mujoco.mjtGeom.mjGEOM_BOX
        geom.size = tuple(s / 2 for s in obj.size_m)
    elif obj.shape == "sphere":
        geom.type = mujoco.mjtGeom.mjGEOM_SPHERE
        geom.size = (obj.size_m[0] / 2, 0, 0)
    elif obj.shape == "cylinder":
        geom.type = mujoco.mjtGeom.mjGEOM_CYLINDER
        geom.size = (obj.size_m[0] / 2, obj.size_m[1] / 2, 0)
        geom.quat = (math.sqrt(0.5), -math.sqrt(0.5), 0.0, 0.0)  # geom z along y_O
    elif obj.shape == "prism":
        mesh = spec.add_mesh()
        mesh.name = f"{obj.name}_mesh"
        mesh.uservert = prism_vertices(obj).ravel().tolist()
        geom.type = mujoco.mjtGeom.mjGEOM_MESH
        geom.meshname = mesh.name
    else:
        raise ValueError(f"unknown shape {obj.shape!r}")
    geom.mass = obj.mass_kg
    geom.friction = (obj.friction, TIP_FRICTION[1], TIP_FRICTION[2])
    geom.condim = 4
    geom.rgba = (0.20, 0.45, 0.85, 1.0)
    geom.contype, geom.conaffinity = 1, 1
    for finger in FINGERS:
        pair = spec.add_pair()
        pair.name = f"{finger}_object"
        pair.geomname1 = TIP_GEOM[finger]
        pair.geomname2 = OBJECT_GEOM
        pair.condim = 4
        mu = obj.friction
        pair.friction = (mu, mu, TIP_FRICTION[1], TIP_FRICTION[2], TIP_FRICTION[2])
        pair.solref = TIP_SOLREF
        pair.solimp = TIP_SOLIMP
        _add_contact_sensor(spec, finger)


def _add_contact_sensor(spec: mujoco.MjSpec, finger: str) -> None:
    """Sensor ``<F>_object_contact``: (number of contacts, net force of the BioTAC on the
    object in world axes (N)) — MuJoCo's ``contact`` sensor, ``data="found force"``,
    ``reduce="netforce"``, geom1 = the BioTAC, geom2 = the object."""
    sensor = spec.add_sensor()
    sensor.name = contact_sensor_name(finger)
    sensor.type = mujoco.mjtSensor.mjSENS_CONTACT
    sensor.objtype = mujoco.mjtObj.mjOBJ_GEOM
    sensor.objname = TIP_GEOM[finger]
    sensor.reftype = mujoco.mjtObj.mjOBJ_GEOM
    sensor.refname = OBJECT_GEOM
    found, force, netforce = 1 << 0, 1 << 1, 3
    sensor.intprm = [found | force, netforce, 1] + [0] * (len(sensor.intprm) - 3)


def contact_sensor_name(finger: str) -> str:
    return f"{finger}_object_contact"


def get_object(name: str) -> ObjectSpec:
    try:
        return OBJECTS[name]
    except KeyError:
        raise KeyError(f"unknown object {name!r}; known: {sorted(OBJECTS)}") from None
