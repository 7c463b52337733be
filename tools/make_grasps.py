"""Find, check and store a stable three-finger pinch for every object (offline).

    .venv/bin/python tools/make_grasps.py [--objects cube sphere] [--check-s 3]

For each object and each candidate (wrist extension, finger spacing, squeeze):

1. Kinematic pinch (numpy kinematics): joint angles putting the BioTAC pads on the object's
   surface — the thumb pad on the ``-z_O`` face, the first and middle finger pads side by side
   on the ``+z_O`` face, pad normals opposed (for the sphere: all pad normals through the
   centre and the thumb's opposite the fingers' mean) — by least squares with a soft margin
   from the joint limits.
2. Settle in MuJoCo: the object welded where the pinch puts it, the hold controller squeezing
   (0.4 s); then the weld is released and the object settles in the fingers (1.5 s). The
   grasp stores weight shares of the fingers balanced about the centre of mass at the
   settled contacts (:func:`balanced_weight_share`; the keyframe itself is settled with equal
   shares).
3. Keyframe = that state. Check: reset to the keyframe, run the hold controller for
   ``--check-s`` seconds; it passes if the object moved < 3 mm, turned < 3 deg and all three
   BioTACs kept contact at every step.
4. Trial-hold checks (:func:`trial_checks`): the keyframe held as a trial holds it (the
   squeeze efforts scaled, then the core) at 1x and 2x the squeeze, with the grasp's mass and
   with 0.2 kg; stable if the object moved < 3 mm and turned < 3 deg from the keyframe and
   all three BioTACs kept contact. Figures of how opposed the contacts are and where on the
   pads they lie go into the check (:func:`geometry_figures`).

The first candidate that is stable in all trial-hold checks with opposed contacts (thumb
normal within 15 deg of the fingers' mean) and moves little ends the search; else the one with
the least motion in them among those that hold still at least at 1x with their own mass. The
grasp stored now is ranked with the candidates (as it is, and with balanced weight shares) and
kept unless something ranks better (of the same rank: with less than 90 % of its worst motion;
``--replace``: not ranked). The result is written to
``src/letgo/sim/data/grasps.json``.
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
from grasp_squeeze import run_case
from numpy.typing import NDArray
from pinch_ik import Candidate, Pinch, solve_pinch
from scipy.optimize import lsq_linear

from letgo.sim.fingertips import HandIndex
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


def settle(
    obj: ObjectSpec, cand: Candidate, pinch: Pinch, params: HoldParams | None = None
) -> Grasp | None:
    """Close the hand on the welded object, release it, let it settle: the keyframe."""
    pos_w, quat_w = pinch.world_pose()
    params = HoldParams(squeeze_N=cand.squeeze_N) if params is None else params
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


def contact_points(
    model: mujoco.MjModel, data: mujoco.MjData
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Per BioTAC (TH, FF, MF) the force-weighted contact point on the object and the unit
    normal from the tip into the object (world); NaN rows for a tip without contact."""
    obj_geom = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, OBJECT_GEOM)
    P = np.full((3, 3), np.nan)
    N = np.full((3, 3), np.nan)
    wrench = np.zeros(6)
    for f, finger in enumerate(("TH", "FF", "MF")):
        tip = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, TIP_GEOM[finger])
        fn, pw, nw = 0.0, np.zeros(3), np.zeros(3)
        for i in range(data.ncon):
            con = data.contact[i]
            g1, g2 = int(con.geom[0]), int(con.geom[1])
            if {g1, g2} != {tip, obj_geom}:
                continue
            mujoco.mj_contactForce(model, data, i, wrench)
            if wrench[0] <= 0.0:
                continue
            sign = 1.0 if g1 == tip else -1.0
            fn += wrench[0]
            pw += wrench[0] * con.pos
            nw += wrench[0] * sign * con.frame[:3]
        if fn > 0.0:
            P[f], N[f] = pw / fn, nw / np.linalg.norm(nw)
    return P, N


def normal_forces(model: mujoco.MjModel, data: mujoco.MjData) -> NDArray[np.float64]:
    """``(3,)`` each BioTAC's total normal force on the object (N)."""
    obj_geom = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, OBJECT_GEOM)
    out = np.zeros(3)
    wrench = np.zeros(6)
    for f, finger in enumerate(("TH", "FF", "MF")):
        tip = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, TIP_GEOM[finger])
        for i in range(data.ncon):
            con = data.contact[i]
            if {int(con.geom[0]), int(con.geom[1])} == {tip, obj_geom}:
                mujoco.mj_contactForce(model, data, i, wrench)
                out[f] += max(0.0, wrench[0])
    return out


def balanced_weight_share(
    model: mujoco.MjModel, data: mujoco.MjData, centre_w: NDArray[np.float64]
) -> tuple[float, float, float] | None:
    """Shares ``w`` of the object's weight per finger (sum 1) whose weighted contact centroid
    ``sum_j w_j p_j`` lies as nearly as it can straight above or below the object's centre of
    mass: then the fingers' weight-carrying forces put no moment on the object. Each share is
    kept within [0.05, 1.3 f_j / sum_k f_k] (``f_j`` the BioTAC's normal force): no finger
    carries much more of the weight than its part of the grip, whose friction holds it.

    Why it matters: a trial holds with the keyframe's squeeze efforts scaled by ``k`` plus
    the trial object's weight share (``letgo.sim.handover.HandoverSim``). At the keyframe the
    measured forces balance the weight of mass ``m_0`` about the centre of mass, so the held
    forces leave an unbalanced moment ``(m - k m_0) M_w`` with ``M_w = sum_j w_j (p_j - c) x
    g``: with the equal shares the fingers' centroid sits a sixth of the grasp width off the
    centre, and at 0.2 kg the objects turned 20-50 deg in the fingers."""
    P, _ = contact_points(model, data)
    if np.isnan(P).any():
        return None
    fn = normal_forces(model, data)
    up = -np.asarray(model.opt.gravity, dtype=np.float64)
    up /= np.linalg.norm(up)
    e1 = np.cross(up, [1.0, 0.0, 0.0] if abs(up[0]) < 0.9 else [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(up, e1)
    rel = P - centre_w
    A = np.vstack([rel @ e1, rel @ e2, 100.0 * np.ones(3)])
    hi = np.maximum(0.06, np.minimum(0.9, 1.3 * fn / fn.sum()))
    sol = lsq_linear(A, np.array([0.0, 0.0, 100.0]), bounds=(0.05, hi))
    w = sol.x / sol.x.sum()
    return (float(w[0]), float(w[1]), float(w[2]))


def geometry_figures(model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, Any]:
    """How well the contacts are opposed and where on the pads they lie, at the state in
    ``data``: the angle between the thumb's contact normal and the opposite of the fingers'
    mean normal (0 = antipodal), and per BioTAC ``phi`` (deg round the finger from the pad
    centre, ``-z`` of its frame) and ``s`` (mm behind the frame origin along the finger)."""
    P, N = contact_points(model, data)
    if np.isnan(P).any():
        return {"antipodal_deg": None}
    fingers = N[1] + N[2]
    cos = float(N[0] @ (-fingers / np.linalg.norm(fingers)))
    idx = HandIndex(model)
    phi, s = [], []
    for f, site in enumerate(idx.site_ids):
        R = data.site_xmat[site].reshape(3, 3)
        local = R.T @ (P[f] - data.site_xpos[site])
        phi.append(round(float(np.degrees(np.arctan2(local[1], -local[2]))), 1))
        s.append(round(-1e3 * float(local[0]), 2))
    return {
        "antipodal_deg": round(float(np.degrees(np.arccos(np.clip(cos, -1, 1)))), 2),
        "pad_phi_deg": phi,
        "pad_s_mm": s,
    }


SQUEEZE_CHECKS = ((1.0, None), (2.0, None), (1.0, 0.2), (2.0, 0.2))
"""(squeeze factor, object mass in kg; None: the grasp's own) of the trial-hold checks."""
TRIAL_MAX_SHIFT_MM = 3.0
TRIAL_MAX_TURN_DEG = 3.0


def trial_checks(obj: ObjectSpec, grasp: Grasp) -> dict[str, Any]:
    """The grasp held as a trial holds it (``tools/grasp_squeeze.py``: the pre-handover hold
    with the keyframe's squeeze scaled, then the core, 1 s) at 1x and 2x the squeeze, with
    the grasp's own mass and with 0.2 kg, at the grasp's friction: motion from the keyframe
    and whether all three BioTACs kept contact."""
    runs = []
    worst = 0.0
    stable = True
    for factor, mass in SQUEEZE_CHECKS:
        m = grasp.object_mass_kg if mass is None else mass
        r = run_case(obj.name, factor, grasp.object_friction, m, hold_s=1.0, grasp=grasp)
        ok = (
            r["held"]
            and r["min_tips_in_contact"] == 3
            and r["shift_mm"] < TRIAL_MAX_SHIFT_MM
            and r["turn_deg"] < TRIAL_MAX_TURN_DEG
        )
        stable = stable and ok
        motion = r["shift_mm"] + r["turn_deg"] if r["held"] else 1e3
        worst = max(worst, motion)
        runs.append(
            {
                "factor": factor,
                "mass_kg": m,
                "held": r["held"],
                "min_tips_in_contact": r["min_tips_in_contact"],
                "shift_mm": round(r["shift_mm"], 2),
                "turn_deg": round(r["turn_deg"], 2),
            }
        )
    return {"stable": stable, "worst_motion": round(worst, 2), "runs": runs}


CANDIDATES = [
    Candidate((0.0, wrj1), spacing, 1.5, pad)
    for wrj1, spacing, pad in itertools.product(
        (-0.5255, -0.35), (0.022, 0.019, 0.026), (0.004, 0.0, 0.008)
    )
]
"""In order of preference: the documented pinch's wrist extension, knuckle-wide finger spacing,
the contacts 4 mm behind the BioTAC frame's origin (then at it, then 8 mm behind: where along
the finger it touches changes how the pinch rolls under a harder squeeze; the wrist only turns
the same pinch against gravity).
One squeeze, 1.5 N (the thumb near 2 N; the BioTAC's pressure signal saturates about there):
a trial scales the stored squeeze to its ``grasp_force`` anyway, and one stored squeeze keeps
the squeeze factors of all objects comparable (the softer and harder squeezes 1.2 and 2.0 N
of earlier searches were never chosen)."""

GOOD_SHIFT_MM = 1.0
GOOD_TURN_DEG = 1.5
GOOD_TRIAL_MOTION = 2.0
"""A candidate whose worst trial-hold motion (mm + deg) is below this ends the search."""
MAX_ANTIPODAL_DEG = 15.0


def keyframe_geometry(obj: ObjectSpec, grasp: Grasp) -> tuple[Any, ...]:
    """Model, data at the grasp's keyframe, and the object's centre (world)."""
    model = build_scene_spec(obj, "effort", grasp=grasp).compile()
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_forward(model, data)
    body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, OBJECT_BODY)
    return model, data, data.xipos[body].copy()


def settle_balanced(
    obj: ObjectSpec, cand: Candidate, pinch: Pinch, equal_share: bool
) -> tuple[Grasp | None, dict[str, Any]]:
    """:func:`settle` (equal weight shares), then, unless ``equal_share``, the weight shares
    balanced about the centre of mass at the settled contacts stored with it. The keyframe
    is not settled again with them: a trial's hold only uses the shares to split the weight
    off the keyframe's efforts, and keyframes settled with unequal shares held worse (the
    sphere turned 34 deg under its own 1x hold)."""
    params = HoldParams(squeeze_N=cand.squeeze_N)
    grasp = settle(obj, cand, pinch, params)
    if grasp is None:
        return None, {}
    model, data, centre = keyframe_geometry(obj, grasp)
    geometry = geometry_figures(model, data)
    if not equal_share:
        share = balanced_weight_share(model, data, centre)
        if share is None:
            return None, {}
        grasp = replace(grasp, hold=replace(params, weight_share=share))
    return grasp, geometry


def evaluate(
    obj: ObjectSpec, grasp: Grasp, check_s: float, extra: dict[str, Any]
) -> tuple[tuple[int, float], dict[str, Any]] | None:
    """The hold controller's check and the trial-hold checks of one grasp: its rank and its
    figures; None if it fails the hold controller's check. Rank: stable in all trial holds
    with opposed contacts first; then those that hold still at least in the first (1x, own
    mass: the conditions the grasp was made for); each by the least worst motion."""
    fig = check(obj, grasp, check_s)
    fig.update(extra)
    ok = (
        fig["min_tips_in_contact"] == 3
        and fig["max_displacement_mm"] < 1e3 * MAX_SHIFT_M
        and fig["rotation_deg"] < MAX_TURN_DEG
    )
    if not ok:
        return None
    trial = trial_checks(obj, grasp)
    fig["trial_hold"] = trial
    opposed = (fig.get("antipodal_deg") or 0.0) < MAX_ANTIPODAL_DEG
    base = trial["runs"][0]
    base_ok = (
        base["held"]
        and base["min_tips_in_contact"] == 3
        and base["shift_mm"] < TRIAL_MAX_SHIFT_MM
        and base["turn_deg"] < TRIAL_MAX_TURN_DEG
    )
    rank = 0 if trial["stable"] and opposed else 1 if base_ok else 2
    return (rank, trial["worst_motion"]), fig


def _describe(grasp: Grasp, fig: dict[str, Any]) -> str:
    trial = fig["trial_hold"]
    runs = [(r["factor"], r["mass_kg"], r["shift_mm"], r["turn_deg"]) for r in trial["runs"]]
    geometry = {k: fig.get(k) for k in ("antipodal_deg", "pad_phi_deg", "pad_s_mm")}
    return (
        f"share={[round(w, 3) for w in grasp.hold.weight_share]} stable={trial['stable']} "
        f"worst={trial['worst_motion']} runs={runs} geometry={geometry}"
    )


STORED_MARGIN = 0.9
"""A grasp of the same rank replaces the stored one only with less than this fraction of its
worst trial-hold motion (no churn for a difference within the checks' scatter)."""


def _better(a: tuple[int, float], b: tuple[int, float], b_is_stored: bool) -> bool:
    if a[0] != b[0]:
        return a[0] < b[0]
    return a[1] < (STORED_MARGIN * b[1] if b_is_stored else b[1])


def find(
    obj: ObjectSpec,
    check_s: float,
    verbose: bool,
    equal_share: bool,
    stored: Grasp | None = None,
) -> Grasp | None:
    """The first candidate that holds well as a trial holds it at 1x and 2x the squeeze and
    at 0.2 kg, with opposed contacts; else the one with the least motion in those holds
    (among those that pass the hold controller's check). ``stored``: the grasp stored now,
    ranked with the candidates as it is and (unless ``equal_share``) with balanced weight
    shares; returned unchanged if nothing ranks better."""
    best: tuple[tuple[int, float], Grasp] | None = None
    if stored is not None:
        model, data, centre = keyframe_geometry(obj, stored)
        geometry = geometry_figures(model, data)
        variants = [("stored", stored)]
        share = None if equal_share else balanced_weight_share(model, data, centre)
        if share is not None:
            hold = replace(stored.hold, weight_share=share)
            variants.append(("stored keyframe, balanced shares", replace(stored, hold=hold)))
        for label, grasp in variants:
            res = evaluate(obj, grasp, check_s, geometry)
            if res is None:
                continue
            if verbose:
                print(f"  {label}: {_describe(grasp, res[1])}")
            if best is None or _better(res[0], best[0], best[1] is stored):
                # The stored grasp as it is keeps its own check figures.
                best = (res[0], grasp if label == "stored" else replace(grasp, check=res[1]))
    pinches: dict[tuple[Any, ...], Pinch] = {}
    for cand in CANDIDATES:
        if best is not None and best[0][0] == 0 and best[0][1] < GOOD_TRIAL_MOTION:
            break
        t0 = time.perf_counter()
        key = (cand.wrist_rad, cand.spacing_m, cand.pad_offset_m)
        if key not in pinches:
            pinches[key] = solve_pinch(obj, cand)
        pinch = pinches[key]
        grasp, geometry = settle_balanced(obj, cand, pinch, equal_share)
        if grasp is None:
            if verbose:
                print(f"  {cand}: lost contact while settling")
            continue
        extra = {
            "ik_contact_error": round(pinch.residual, 5),
            "ik_clearance_mm": round(1e3 * pinch.clearance_m, 2),
            **geometry,
        }
        res = evaluate(obj, grasp, check_s, extra)
        if res is None:
            if verbose:
                print(f"  {cand}: hold check failed ({time.perf_counter() - t0:.1f} s)")
            continue
        if verbose:
            print(f"  {cand} {_describe(grasp, res[1])} ({time.perf_counter() - t0:.1f} s)")
        if best is None or _better(res[0], best[0], best[1] is stored):
            best = (res[0], replace(grasp, check=res[1]))
    return None if best is None else best[1]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--objects", nargs="*", default=sorted(OBJECTS))
    ap.add_argument("--check-s", type=float, default=3.0)
    ap.add_argument("--quiet", action="store_true")
    ap.add_argument(
        "--replace",
        action="store_true",
        help="store the best candidate even if the stored "
        "grasp holds better in the trial-hold checks",
    )
    ap.add_argument(
        "--wrj1",
        nargs="*",
        type=float,
        help="search only candidates with these wrist extensions (rad)",
    )
    ap.add_argument(
        "--equal-share", action="store_true", help="carry the weight 1/3 per finger (as before)"
    )
    args = ap.parse_args(argv)
    if args.wrj1:
        CANDIDATES[:] = [c for c in CANDIDATES if c.wrist_rad[1] in args.wrj1]
    grasps = load_grasps() if GRASPS_PATH.exists() else {}
    failed = []
    for name in args.objects:
        print(f"{name}:")
        stored = None if args.replace else grasps.get(name)
        grasp = find(OBJECTS[name], args.check_s, not args.quiet, args.equal_share, stored)
        if grasp is None:
            failed.append(name)
            print("  no stable grasp found")
            continue
        if grasp is stored:
            print("  the stored grasp holds at least as well: kept")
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
