"""The MuJoCo model of the hand, its objects and stored grasps (``letgo.sim``)."""

from __future__ import annotations

import time
from pathlib import Path

import mujoco
import numpy as np
import pytest

from letgo.core.frames import FINGERS, JOINT_NAMES
from letgo.core.kinematics import (
    DISTAL_P_TIP_M,
    FINGER_DISTAL_BODY,
    SHADOW_LINKS,
    HandKinematics,
    ShadowHandKinematics,
)
from letgo.sim.actuation import ACTUATION, WRIST_JOINTS
from letgo.sim.fingertips import SimHandKinematics, fingertip_kinematics
from letgo.sim.grasps import load_grasps
from letgo.sim.hand_model import (
    LINK_MASS_KG,
    TIMESTEP_S,
    TIP_GEOM,
    TIP_LENGTH_M,
    TIP_RADIUS_M,
    TIP_SITE,
    WORLD_R_BASE,
    build_hand_spec,
)
from letgo.sim.hold import HoldController
from letgo.sim.objects import OBJECT_BODY, OBJECTS, prism_vertices
from letgo.sim.scene import build_scene, reset_to_grasp

KIN = ShadowHandKinematics()
HAND = build_hand_spec().compile()
GRASPS = load_grasps()
SHADOW_DOC = Path(__file__).resolve().parents[2] / "shared" / "docs" / "shadow_hand.md"


def _object_body(model: mujoco.MjModel) -> int:
    return mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, OBJECT_BODY)


# (a) builds and steps -------------------------------------------------------------------------


@pytest.mark.parametrize("actuation", ["effort", "position"])
def test_hand_builds_and_steps(actuation: str) -> None:
    model = build_hand_spec(actuation=actuation).compile()  # type: ignore[arg-type]
    assert [model.joint(i).name for i in range(model.njnt)] == list(JOINT_NAMES)
    assert [model.actuator(i).name for i in range(model.nu)] == list(JOINT_NAMES)
    assert model.opt.timestep == TIMESTEP_S
    np.testing.assert_allclose(model.opt.gravity, [0, 0, -9.81])
    data = mujoco.MjData(model)
    for _ in range(200):
        mujoco.mj_step(model, data)
    assert np.isfinite(data.qpos).all()


def test_scene_has_tips_masses_and_objects() -> None:
    for f in FINGERS:
        site = HAND.site(TIP_SITE[f])
        assert HAND.body(site.bodyid[0]).name == FINGER_DISTAL_BODY[f]
        geom = HAND.geom(TIP_GEOM[f])
        assert geom.size[0] == pytest.approx(TIP_RADIUS_M)
        # The tip frame origin is the centre of the BioTAC's hemispherical end.
        np.testing.assert_allclose(site.pos, DISTAL_P_TIP_M)
        assert pytest.approx(DISTAL_P_TIP_M[2]) == TIP_LENGTH_M - TIP_RADIUS_M
    for body, mass in LINK_MASS_KG.items():
        assert HAND.body(body).mass[0] == pytest.approx(mass)
    for name, obj in OBJECTS.items():
        model = build_scene(obj, use_stored_grasp=False)
        assert model.body(OBJECT_BODY).mass[0] == pytest.approx(obj.mass_kg), name


def test_prism_meshes() -> None:
    octagon = prism_vertices(OBJECTS["octagon"])
    assert octagon.shape == (16, 3)
    # Flats face +-z_O: the largest |z| is half the across-flats width (at two vertices each).
    assert np.abs(octagon[:, 2]).max() == pytest.approx(0.039 / 2)
    tri = prism_vertices(OBJECTS["triangle"])
    side = np.linalg.norm(tri[0] - tri[1])
    assert side == pytest.approx(0.045)
    assert np.ptp(tri[:, 2]) == pytest.approx(0.0325)


def test_world_placement_palm_down_fingers_at_receiver() -> None:
    data = mujoco.MjData(HAND)
    mujoco.mj_forward(HAND, data)
    R_B = data.xmat[HAND.body("forearm").id].reshape(3, 3)
    np.testing.assert_allclose(R_B, WORLD_R_BASE, atol=1e-12)
    np.testing.assert_allclose(R_B[:, 2], [1, 0, 0], atol=1e-12)  # fingers -> receiver (+x)
    np.testing.assert_allclose(R_B[:, 0], [0, 0, -1], atol=1e-12)  # palm faces down


@pytest.mark.skipif(not SHADOW_DOC.exists(), reason="shared/docs/shadow_hand.md not available")
def test_model_chain_matches_the_shadow_hand_document() -> None:
    """An independent check of the transcribed chain: the model's body placements, joint axes
    and ranges against the table in ``shadow_hand.md``."""
    rows = {}
    for line in SHADOW_DOC.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 8 and cells[0] in {link.body for link in SHADOW_LINKS}:
            rows[cells[0]] = cells
    assert len(rows) == len(SHADOW_LINKS)
    for body, parent, pos, quat, _mass, joint, axis, rng in rows.values():
        b = HAND.body(body)
        assert HAND.body(b.parentid[0]).name == parent
        np.testing.assert_allclose(b.pos, [float(x) for x in pos.split()], atol=1e-12)
        q = np.array([float(x) for x in quat.split()])
        np.testing.assert_allclose(b.quat, q / np.linalg.norm(q), atol=1e-9)
        j = HAND.joint(joint)
        assert j.bodyid[0] == b.id
        np.testing.assert_allclose(j.axis, [float(x) for x in axis.split()], atol=1e-12)
        np.testing.assert_allclose(j.range, [float(x) for x in rng.split("..")], atol=1e-12)


# (b) MuJoCo kinematics = letgo.core.kinematics ------------------------------------------------


@pytest.mark.parametrize("seed", range(6))
def test_fingertips_and_jacobians_match_numpy_kinematics(seed: int) -> None:
    mj_kin = SimHandKinematics(HAND)
    assert isinstance(mj_kin, HandKinematics)
    assert mj_kin.finger_joints == KIN.finger_joints
    lo, hi = KIN.joint_ranges_rad.T
    q = np.random.default_rng(seed).uniform(lo, hi)
    a, b = mj_kin.fingertips(q), KIN.fingertips(q)
    assert np.abs(a.base_p_tip_m - b.base_p_tip_m).max() < 0.5e-3
    assert np.abs(a.base_R_tip - b.base_R_tip).max() < 1e-6
    for Ja, Jb in zip(a.jacobians, b.jacobians, strict=True):
        assert Ja.shape == Jb.shape
        assert np.abs(Ja - Jb).max() < 1e-3


def test_jacobian_columns_are_finite_differences() -> None:
    """MuJoCo's Jacobian is d p_tip / d q in B: check it against stepping q."""
    mj_kin = SimHandKinematics(HAND)
    q = np.random.default_rng(11).uniform(*KIN.joint_ranges_rad.T)
    eps = 1e-6
    J = mj_kin.fingertips(q).jacobians
    for f, joints in enumerate(KIN.finger_joints):
        for c, j in enumerate(joints):
            dq = np.zeros_like(q)
            dq[j] = eps
            fd = (
                mj_kin.fingertips(q + dq).base_p_tip_m[f]
                - mj_kin.fingertips(q - dq).base_p_tip_m[f]
            ) / (2 * eps)
            np.testing.assert_allclose(J[f][:, c], fd, atol=1e-7)


def test_fingertip_kinematics_after_a_step_is_in_the_base_frame() -> None:
    model = build_scene("cube")
    data = mujoco.MjData(model)
    reset_to_grasp(model, data)
    fk = fingertip_kinematics(model, data)
    q = data.qpos[: len(JOINT_NAMES)].copy()
    np.testing.assert_allclose(fk.base_p_tip_m, KIN.fingertips(q).base_p_tip_m, atol=1e-9)


# (c) stored grasps hold -----------------------------------------------------------------------


def test_every_object_has_a_grasp() -> None:
    assert set(GRASPS) == set(OBJECTS)


@pytest.mark.parametrize("name", sorted(OBJECTS))
def test_stored_grasp_holds_for_2_s(name: str) -> None:
    grasp = GRASPS[name]
    model = build_scene(name)
    data = mujoco.MjData(model)
    reset_to_grasp(model, data)
    body = _object_body(model)
    p0 = data.xpos[body].copy()
    ctl = HoldController(model, OBJECTS[name].mass_kg, grasp.joint_positions_rad, grasp.hold)
    least_contacts = 3
    for _ in range(round(2.0 / model.opt.timestep)):
        ctl.apply(model, data)
        mujoco.mj_step(model, data)
        least_contacts = min(least_contacts, ctl.tips_in_contact())
    shift_mm = 1e3 * np.linalg.norm(data.xpos[body] - p0)
    forces_N = np.linalg.norm(ctl.last_f_meas_world, axis=1).round(2)
    print(f"{name}: moved {shift_mm:.2f} mm in 2 s, tip forces {forces_N} N")
    assert shift_mm < 5.0
    assert least_contacts == 3
    # At rest the BioTACs alone carry the weight: the contact sensors (force of each tip on the
    # object, world axes) sum to m g upwards, so their frame and sign are right, and no other
    # link touches the object.
    weight_N = OBJECTS[name].mass_kg * 9.81
    np.testing.assert_allclose(ctl.last_f_meas_world.sum(axis=0), [0, 0, weight_N], atol=0.01)


def test_position_mode_keyframe_reproduces_the_torques() -> None:
    """In servo mode the keyframe's set-points give the stored torques at the stored angles."""
    model = build_scene("cube", actuation="position")
    data = mujoco.MjData(model)
    reset_to_grasp(model, data)
    fingers = [i for i, n in enumerate(JOINT_NAMES) if n not in WRIST_JOINTS]
    tau = data.actuator_force[fingers]
    np.testing.assert_allclose(tau, GRASPS["cube"].joint_torques_Nm[fingers], atol=1e-6)


# (d) actuator limits --------------------------------------------------------------------------


@pytest.mark.parametrize("actuation", ["effort", "position"])
def test_actuator_limits_are_the_documented_table(actuation: str) -> None:
    model = build_hand_spec(actuation=actuation).compile()  # type: ignore[arg-type]
    for i, name in enumerate(JOINT_NAMES):
        spec = ACTUATION[name]
        np.testing.assert_allclose(
            model.actuator_forcerange[i], [-spec.effort_limit_Nm, spec.effort_limit_Nm]
        )
        servo = name in WRIST_JOINTS or actuation == "position"
        assert (model.actuator_biastype[i] == mujoco.mjtBias.mjBIAS_AFFINE) == servo
        if servo:
            assert model.actuator_gainprm[i, 0] == pytest.approx(spec.servo_kp_Nm_per_rad)
    assert max(ACTUATION[n].effort_limit_Nm for n in JOINT_NAMES if n[:2] in ("FF", "MF")) == 1.0
    assert ACTUATION["THJ5"].effort_limit_Nm == 3.0
    assert ACTUATION["THJ4"].effort_limit_Nm == 2.0


def test_commanded_torques_are_clipped() -> None:
    model = build_hand_spec().compile()
    data = mujoco.MjData(model)
    data.ctrl[:] = 50.0
    mujoco.mj_step(model, data)
    for i, name in enumerate(JOINT_NAMES):
        if name not in WRIST_JOINTS:
            assert abs(data.actuator_force[i]) == pytest.approx(ACTUATION[name].effort_limit_Nm)


# (e) speed ------------------------------------------------------------------------------------


def _steps_per_s(model: mujoco.MjModel, data: mujoco.MjData, ctl: HoldController | None) -> float:
    n = 1500
    best = 0.0
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(n):
            if ctl is not None:
                ctl.apply(model, data)
            mujoco.mj_step(model, data)
        best = max(best, n / (time.perf_counter() - t0))
    return best


def test_simulation_speed() -> None:
    model = build_scene("cube")
    data = mujoco.MjData(model)
    reset_to_grasp(model, data)
    raw = _steps_per_s(model, data, None)
    reset_to_grasp(model, data)
    grasp = GRASPS["cube"]
    ctl = HoldController(model, OBJECTS["cube"].mass_kg, grasp.joint_positions_rad, grasp.hold)
    held = _steps_per_s(model, data, ctl)
    dt = model.opt.timestep
    print(
        f"\nsteps/s at dt = {1e3 * dt:.0f} ms: raw {raw:.0f} ({raw * dt:.1f}x real time), "
        f"with the Python hold controller {held:.0f} ({held * dt:.1f}x real time)"
    )
    # Only a 10x regression (about 10x real time idle, 4-5x with both cores busy): the speed
    # itself is `letgo bench --sim`'s business, not a test's (machine load must not fail it).
    assert held * dt >= 1.0
