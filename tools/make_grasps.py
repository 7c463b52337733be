"""Find, check and store a stable three-finger pinch for every object (offline).

    .venv/bin/python tools/make_grasps.py [--objects cube sphere] [--check-s 3]

For each object and each candidate (wrist extension, finger spacing, squeeze):

1. Kinematic pinch (numpy kinematics): joint angles putting the BioTAC pads on the object's
   surface — the thumb pad on the ``-z_O`` face, the first and middle finger pads side by side
   on the ``+z_O`` face, pad normals opposed (for the sphere: all pad normals through the
   centre) — by least squares with a soft margin from the joint limits.
2. Settle in MuJoCo: the object welded where the pinch puts it, the hold controller squeezing
   (0.4 s); then the weld is released and the object settles in the fingers (1.0 s).
3. Keyframe = that state. Check: reset to the keyframe, run the hold controller for
   ``--check-s`` seconds; stable if the object moved < 3 mm, turned < 3 deg and all three
   BioTACs kept contact at every step.

The candidate with the smallest motion is written to ``src/letgo/sim/data/grasps.json``.
"""

from __future__ import annotations

import argparse
import itertools
import sys
import time
from dataclasses import replace
from typing import Any

import mujoco
import numpy as np
from numpy.typing import NDArray
from pinch_ik import Candidate, Pinch, solve_pinch

from letgo.sim.grasps import GRASPS_PATH, Grasp, load_grasps, save_grasps
from letgo.sim.hand_model import FOREARM_POS_M, TIMESTEP_S, TIP_GEOM, WORLD_R_BASE
from letgo.sim.hold import HoldController, HoldParams
from letgo.sim.objects import OBJECT_BODY, OBJECT_GEOM, OBJECTS, ObjectSpec
from letgo.sim.scene import build_scene_spec

MAX_SHIFT_M = 0.003
MAX_TURN_DEG = 3.0
SETTLE_WELDED_S = 0.4
SETTLE_FREE_S = 1.5


def _object_pose(data: mujoco.MjData, body: int) -> tuple[NDArray, NDArray]:
    return data.xpos[body].copy(), data.xquat[body].copy()


def _turn_deg(q0: NDArray[np.float64], q1: NDArray[np.float64]) -> float:
    return float(np.degrees(2 * np.arccos(min(1.0, abs(float(q0 @ q1))))))


def settle(obj: ObjectSpec, cand: Candidate, pinch: Pinch) -> Grasp | None:
    """Close the hand on the welded object, release it, let it settle: the keyframe."""
    pos_w, quat_w = pinch.world_pose()
    params = HoldParams(squeeze_N=cand.squeeze_N)
    placeholder = Grasp(
        obj.name, pinch.q, np.zeros(15), np.array(cand.wrist_rad), pos_w, quat_w,
        obj.mass_kg, obj.friction, params,
    )  # fmt: skip
    spec = build_scene_spec(obj, "effort", grasp=placeholder)
    weld = spec.add_equality()
    weld.type = mujoco.mjtEq.mjEQ_WELD
    weld.objtype = mujoco.mjtObj.mjOBJ_BODY
    # body1 = world: the reverse order (object first) drifts in MuJoCo 4.0.0.
    weld.name1 = "world"
    weld.name2 = OBJECT_BODY
    weld.data = [0.0] * 10 + [1.0, 0.0]  # no relpose: hold the spawn pose, the pinch's
    weld.solref = (0.004, 1.0)  # stiff: the closing fingers must not push the object away
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_forward(model, data)
    data.eq_active[0] = 1
    ctl = HoldController(model, obj.mass_kg, pinch.q, params)
    steps = round(SETTLE_WELDED_S / TIMESTEP_S)
    for _ in range(steps):
        ctl.apply(model, data)
        mujoco.mj_step(model, data)
    data.eq_active[0] = 0
    for _ in range(round(SETTLE_FREE_S / TIMESTEP_S)):
        ctl.apply(model, data)
        mujoco.mj_step(model, data)
    if ctl.tips_in_contact() < 3:
        return None
    body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, OBJECT_BODY)
    q_hand = data.qpos[:15].copy()
    tau = ctl.torques(model, data)
    mujoco.mj_forward(model, data)
    pos, quat = _object_pose(data, body)
    return Grasp(
        obj.name, q_hand, tau, np.array(cand.wrist_rad), pos, quat, obj.mass_kg, obj.friction,
        params,
    )  # fmt: skip


def support_figures(
    model: mujoco.MjModel, data: mujoco.MjData, obj: ObjectSpec
) -> dict[str, float]:
    """How the weight is carried: the thumb's push direction above the horizontal, the share of
    the weight carried by normal (not friction) forces, and the largest friction use
    ``|f_t| / (mu f_n)`` over the BioTAC contacts (< 1 while nothing slips)."""
    obj_geom = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, OBJECT_GEOM)
    thumb = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, TIP_GEOM["TH"])
    tips = {mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, g) for g in TIP_GEOM.values()}
    wrench = np.zeros(6)
    normal_up_N = 0.0
    thumb_push = np.zeros(3)
    use = 0.0
    for i in range(data.ncon):
        con = data.contact[i]
        g1, g2 = int(con.geom[0]), int(con.geom[1])
        if obj_geom not in (g1, g2):
            continue
        other, sign = (g1, 1.0) if g2 == obj_geom else (g2, -1.0)
        mujoco.mj_contactForce(model, data, i, wrench)
        normal = sign * con.frame[:3]  # into the object
        normal_up_N += wrench[0] * normal[2]
        if other == thumb:
            thumb_push += wrench[0] * normal
        if other in tips and wrench[0] > 1e-6:
            use = max(use, float(np.hypot(wrench[1], wrench[2]) / (obj.friction * wrench[0])))
    elevation = np.degrees(np.arcsin(thumb_push[2] / max(np.linalg.norm(thumb_push), 1e-12)))
    return {
        "thumb_push_elevation_deg": round(float(elevation), 1),
        "weight_share_by_normal_forces": round(float(normal_up_N) / (obj.mass_kg * 9.81), 3),
        "max_friction_use": round(use, 3),
    }


def check(obj: ObjectSpec, grasp: Grasp, duration_s: float) -> dict[str, Any]:
    """Run the hold controller from the keyframe; motion and contact figures."""
    model = build_scene_spec(obj, "effort", grasp=grasp).compile()
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_forward(model, data)
    body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, OBJECT_BODY)
    p0, q0 = _object_pose(data, body)
    ctl = HoldController(model, obj.mass_kg, grasp.joint_positions_rad, grasp.hold)
    min_contacts = 3
    forces = []
    max_shift = 0.0
    for _ in range(round(duration_s / TIMESTEP_S)):
        ctl.apply(model, data)
        mujoco.mj_step(model, data)
        min_contacts = min(min_contacts, ctl.tips_in_contact())
        forces.append(np.linalg.norm(ctl.last_f_meas_world, axis=1))
        max_shift = max(max_shift, float(np.linalg.norm(data.xpos[body] - p0)))
    p1, q1 = _object_pose(data, body)
    f = np.array(forces)
    return {
        "duration_s": duration_s,
        "displacement_mm": round(1e3 * float(np.linalg.norm(p1 - p0)), 3),
        "max_displacement_mm": round(1e3 * max_shift, 3),
        "rotation_deg": round(_turn_deg(q0, q1), 3),
        "min_tips_in_contact": min_contacts,
        "tip_force_N": [round(float(x), 3) for x in f[-1]],
        "tip_force_range_N": [
            [round(float(a), 3), round(float(b), 3)]
            for a, b in zip(f.min(0), f.max(0), strict=True)
        ],
        "max_abs_torque_Nm": round(float(np.abs(data.ctrl[2:]).max()), 3),
        **support_figures(model, data, obj),
    }


CANDIDATES = [
    Candidate((0.0, wrj1), spacing, squeeze)
    for wrj1, spacing, squeeze in itertools.product(
        (-0.5255, -0.35, -0.65), (0.022, 0.026, 0.019), (1.5, 1.2, 2.0)
    )
]
"""In order of preference: the documented pinch's wrist extension, knuckle-wide finger spacing,
a squeeze that keeps the thumb near 2 N (the BioTAC's pressure signal saturates about there)."""

GOOD_SHIFT_MM = 1.0
GOOD_TURN_DEG = 1.5


def find(obj: ObjectSpec, check_s: float, verbose: bool) -> Grasp | None:
    """The first candidate that holds well, else the best one that holds at all."""
    best: tuple[float, Grasp] | None = None
    for cand in CANDIDATES:
        t0 = time.perf_counter()
        pinch = solve_pinch(obj, cand)
        grasp = settle(obj, cand, pinch)
        if grasp is None:
            if verbose:
                print(f"  {cand}: lost contact while settling")
            continue
        fig = check(obj, grasp, check_s)
        fig["ik_contact_error"] = round(pinch.residual, 5)
        fig["ik_clearance_mm"] = round(1e3 * pinch.clearance_m, 2)
        ok = (
            fig["min_tips_in_contact"] == 3
            and fig["max_displacement_mm"] < 1e3 * MAX_SHIFT_M
            and fig["rotation_deg"] < MAX_TURN_DEG
        )
        if verbose:
            print(f"  {cand} ok={ok} {fig} ({time.perf_counter() - t0:.1f} s)")
        if not ok:
            continue
        score = fig["max_displacement_mm"] + fig["rotation_deg"]
        if best is None or score < best[0]:
            best = (score, replace(grasp, check=fig))
        if fig["max_displacement_mm"] < GOOD_SHIFT_MM and fig["rotation_deg"] < GOOD_TURN_DEG:
            break
    return None if best is None else best[1]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--objects", nargs="*", default=sorted(OBJECTS))
    ap.add_argument("--check-s", type=float, default=3.0)
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args(argv)
    grasps = load_grasps() if GRASPS_PATH.exists() else {}
    failed = []
    for name in args.objects:
        print(f"{name}:")
        grasp = find(OBJECTS[name], args.check_s, not args.quiet)
        if grasp is None:
            failed.append(name)
            print("  no stable grasp found")
            continue
        grasps[name] = grasp
        print(f"  stored: {grasp.check}")
    meta = {
        "timestep_s": TIMESTEP_S,
        "forearm_pos_m": list(FOREARM_POS_M),
        "world_R_base": WORLD_R_BASE.tolist(),
        "made_by": "tools/make_grasps.py",
    }
    save_grasps(grasps, meta)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
