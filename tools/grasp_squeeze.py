"""How the stored grasps hold as the squeeze grows (offline measurement).

    .venv/bin/python tools/grasp_squeeze.py --out docs/results/grasp-squeeze/before.json
    .venv/bin/python tools/grasp_squeeze.py --objects sphere --factors 1 2 --frictions 1.0 --no-pull
    .venv/bin/python tools/grasp_squeeze.py --protocol-sample 100 --grasps old_grasps.json

The hold is the trial's own (:mod:`letgo.sim.handover`): the stored keyframe, the hand's
pre-handover grasp (the keyframe's squeeze efforts scaled to the trial's ``grasp_force``, plus
the weight share of this object) for the 0.5 s settle and 5 s calibration, then the core
(:class:`letgo.core.controller.HandoverController`, Eq. 2 with feed-forward through
:mod:`letgo.control`, no classifier: it never releases) for ``--hold-s``. The squeeze factor
``k`` is the trial's ``grasp_force = k * grasp.hold.squeeze_N`` (``k = 1``: the efforts the
grasp was stored with). Hand errors are off; sensor noise is the default.

Per case (object, factor, friction) it records over the whole hold (keyframe to the end):

* the object's displacement (mm) and rotation (deg) from the keyframe, and over the core's
  hold alone; whether all three BioTACs kept contact at every frame;
* per BioTAC contact: normal force, friction use ``|f_t| / (mu f_n)`` (``mj_contactForce``),
  where on the pad it touches (``s`` mm behind the tip frame's origin along the finger,
  ``phi`` deg round the finger from the pad centre);
* antipodality: the angle between the thumb's contact normal and the opposite of the mean of
  the first and middle finger's normals (0 = exactly opposed);
* with ``pull``: the largest backward pull (the receiver's ``pull``, direction ``back``, 0.5 s
  rise, 1.5 s hold) the grasp resists without the object slipping more than 5 mm relative to
  the fingertips, found on a grid of magnitudes.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
from numpy.typing import NDArray

from letgo.core.controller import HandoverController
from letgo.sim.grasps import Grasp, get_grasp, load_grasps
from letgo.sim.handover import SHAPE_TO_OBJECT, HandoverSim
from letgo.sim.objects import OBJECTS
from letgo.sim.scenario import Trial

OBJECT_TO_SHAPE = {v: k for k, v in SHAPE_TO_OBJECT.items()}
MAX_SLIP_MM = 5.0
PULL_GRID_N = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0)
PULL_ONSET_S, PULL_RISE_S, PULL_DURATION_S = 0.3, 0.5, 2.5


def _turn_deg(q0: NDArray[np.float64], q1: NDArray[np.float64]) -> float:
    return float(np.degrees(2 * np.arccos(min(1.0, abs(float(q0 @ q1))))))


def _angle_deg(a: NDArray[np.float64], b: NDArray[np.float64]) -> float:
    c = float(a @ b) / max(float(np.linalg.norm(a) * np.linalg.norm(b)), 1e-12)
    return float(np.degrees(np.arccos(np.clip(c, -1.0, 1.0))))


class Probe:
    """Contact figures of the three BioTACs on the object (simulator truth)."""

    def __init__(self, sim: HandoverSim) -> None:
        self.sim = sim
        self.mu = sim.obj.friction
        self._w = np.zeros(6)

    def tips(self) -> list[dict[str, Any]]:
        sim = self.sim
        m, d = sim.model, sim.data
        out = []
        for f, tip in enumerate(sim._tip_geoms):
            fn_sum, ft_sum, use, n_w, p_w = 0.0, np.zeros(3), 0.0, np.zeros(3), np.zeros(3)
            n = 0
            for k in range(d.ncon):
                c = d.contact[k]
                g1, g2 = int(c.geom[0]), int(c.geom[1])
                if {g1, g2} != {tip, sim._obj_geom}:
                    continue
                mujoco.mj_contactForce(m, d, k, self._w)
                fn = float(self._w[0])
                if fn <= 1e-9:
                    continue
                n += 1
                frame = c.frame.reshape(3, 3)
                sign = 1.0 if g1 == tip else -1.0  # normal from the tip into the object
                normal = sign * frame[0]
                ft = sign * (self._w[1] * frame[1] + self._w[2] * frame[2])
                use = max(use, math.hypot(self._w[1], self._w[2]) / (self.mu * fn))
                fn_sum += fn
                ft_sum += ft
                n_w += fn * normal
                p_w += fn * c.pos
            entry: dict[str, Any] = {"n": n, "fn_N": fn_sum, "use": use}
            if n:
                normal = n_w / np.linalg.norm(n_w)
                pos = p_w / fn_sum
                site = sim.index.site_ids[f]
                R = d.site_xmat[site].reshape(3, 3)
                local = R.T @ (pos - d.site_xpos[site])
                entry.update(
                    normal=normal,
                    ft_N=float(np.linalg.norm(ft_sum)),
                    s_mm=-1e3 * float(local[0]),
                    phi_deg=float(np.degrees(math.atan2(local[1], -local[2]))),
                )
            out.append(entry)
        return out

    def sample(self) -> dict[str, Any]:
        tips = self.tips()
        anti = math.nan
        if all(t["n"] for t in tips):
            anti = _angle_deg(tips[0]["normal"], -(tips[1]["normal"] + tips[2]["normal"]))
        return {"tips": tips, "antipodal_deg": anti}


def case_trial(
    obj_name: str,
    factor: float,
    friction: float,
    mass_kg: float,
    pull_N: float,
    hold_s: float,
    grasp: Grasp | None = None,
) -> Trial:
    grasp = get_grasp(obj_name) if grasp is None else grasp
    if pull_N > 0.0:
        pert = {
            "kind": "pull", "direction": "back", "magnitude": pull_N, "onset": PULL_ONSET_S,
            "duration": PULL_DURATION_S, "rise": PULL_RISE_S,
        }  # fmt: skip
    else:  # nobody touches the object: a zero-force impulse only sets the hold's length
        pert = {"kind": "impulse", "direction": "back", "magnitude": 0.0, "onset": 0.0,
                "duration": hold_s}  # fmt: skip
    return Trial.model_validate(
        {
            "object": {"shape": OBJECT_TO_SHAPE[obj_name], "mass": mass_kg, "friction": friction},
            "grasp_force": factor * grasp.hold.squeeze_N,
            "hand_errors": False,
            "perturbations": [pert],
        }
    )


def run_case(
    obj_name: str,
    factor: float,
    friction: float,
    mass_kg: float = 0.2,
    pull_N: float = 0.0,
    hold_s: float = 3.0,
    seed: int = 0,
    grasp: Grasp | None = None,
) -> dict[str, Any]:
    """One hold as a trial runs it (the phases of :func:`letgo.sim.handover.run_trial`);
    ``grasp``: a candidate instead of the stored grasp."""
    trial = case_trial(obj_name, factor, friction, mass_kg, pull_N, hold_s, grasp)
    sim = HandoverSim(trial, seed, grasp=grasp)
    cfg = sim.config
    period = cfg.frame_period_s
    probe = Probe(sim)
    body = sim._obj_body
    p_key, q_key = sim.data.xpos[body].copy(), sim.data.xquat[body].copy()
    ctl = HandoverController(model=None)
    t_cal_end = cfg.tare_s + cfg.settle_s + cfg.calibration_s
    ctl.tare([sim.frame(k * period - t_cal_end, None) for k in range(round(cfg.tare_s / period))])
    min_tips, samples, calib = 3, [], []
    for t in sim.hold_grasp():
        s = probe.sample()
        samples.append(s)
        min_tips = min(min_tips, sum(1 for x in s["tips"] if x["n"]))
        frame = sim.frame(t, sim.contacts())
        if t >= -cfg.calibration_s - 1e-9:
            calib.append(frame)
    result: dict[str, Any] = {
        "object": obj_name, "factor": factor, "friction": friction, "mass_kg": mass_kg,
        "pull_N": pull_N, "grasp_force": trial.grasp_force,
    }  # fmt: skip
    held = sim.object_height_drop_m() < cfg.drop_height_m
    if held:
        try:
            ctl.calibrate(calib, hold_efforts_Nm=sim.grasp_efforts_Nm)
        except Exception as exc:
            held = False
            result["calibration"] = str(exc)
    p0, q0 = sim.data.xpos[body].copy(), sim.data.xquat[body].copy()
    result["settle_shift_mm"] = 1e3 * float(np.linalg.norm(p0 - p_key))
    result["settle_turn_deg"] = _turn_deg(q_key, q0)
    max_slip = 0.0
    tips0 = sim.data.site_xpos[sim.index.site_ids].mean(axis=0)
    rel0 = p0 - tips0
    t_end = max(p.end for p in trial.perturbations) + (0.0 if pull_N == 0 else cfg.tail_s)
    t = 0.0
    peak_effort = 0.0
    if held:
        cal = ctl.calibration
        assert cal is not None
        # What the core squeezes with: Eq. 1's reference forces from the hold efforts.
        result["core_reference_force_N"] = np.linalg.norm(cal.reference_force_B_N, axis=1)
        result["core_reference_force_N"] = result["core_reference_force_N"].tolist()
        result["hold_efforts_Nm"] = sim.grasp_efforts_Nm[2:].tolist()
        while t < t_end - 1e-9:
            frame = sim.frame(t, sim.contacts())
            r = ctl.step(frame)
            if t == 0.0:  # the core's first efforts against the pre-handover hold's
                gap = np.abs(r.efforts_Nm - sim.grasp_efforts_Nm).max()
                result["core_first_effort_gap_Nm"] = float(gap)
            peak_effort = max(peak_effort, float(np.abs(r.efforts_Nm).max()))
            sim.apply_efforts(r.efforts_Nm)
            sim.physics(t, False, sim.substeps)
            t = round(t + period, 9)
            s = probe.sample()
            samples.append(s)
            min_tips = min(min_tips, sum(1 for x in s["tips"] if x["n"]))
            tips = sim.data.site_xpos[sim.index.site_ids].mean(axis=0)
            slip = np.linalg.norm((sim.data.xpos[body] - tips) - rel0)
            max_slip = max(max_slip, 1e3 * float(slip))
            if sim.object_height_drop_m() >= cfg.drop_height_m:
                held = False
                break
    p1, q1 = sim.data.xpos[body].copy(), sim.data.xquat[body].copy()
    last = samples[-1] if samples else {"tips": [{"n": 0}] * 3, "antipodal_deg": math.nan}
    uses = np.array([[x["use"] for x in s["tips"]] for s in samples[-50:]]) if samples else None
    result.update(
        held=bool(held and sim.object_height_drop_m() < cfg.drop_height_m),
        min_tips_in_contact=int(min_tips),
        shift_mm=1e3 * float(np.linalg.norm(p1 - p_key)),
        turn_deg=_turn_deg(q_key, q1),
        hold_shift_mm=1e3 * float(np.linalg.norm(p1 - p0)),
        hold_turn_deg=_turn_deg(q0, q1),
        max_slip_mm=max_slip,
        world_shift_mm=1e3 * float(np.linalg.norm(p1 - p0)),
        peak_effort_Nm=peak_effort,
        fn_N=[x["fn_N"] for x in last["tips"]],
        friction_use=[x["use"] for x in last["tips"]],
        max_friction_use_last_0_5s=None if uses is None else uses.max(axis=0).tolist(),
        pad_s_mm=[x.get("s_mm") for x in last["tips"]],
        pad_phi_deg=[x.get("phi_deg") for x in last["tips"]],
        antipodal_deg=last["antipodal_deg"],
        antipodal_deg_start=samples[0]["antipodal_deg"] if samples else math.nan,
    )
    return result


def max_pull(
    obj_name: str,
    factor: float,
    friction: float,
    mass_kg: float,
    seed: int = 0,
    grasp: Grasp | None = None,
) -> dict[str, Any]:
    """The largest grid pull held with the object slipping at most 5 mm (and not dropped)."""
    best, fail = 0.0, None
    for m in PULL_GRID_N:
        r = run_case(obj_name, factor, friction, mass_kg, pull_N=m, seed=seed, grasp=grasp)
        ok = r["held"] and r["max_slip_mm"] <= MAX_SLIP_MM and r["min_tips_in_contact"] == 3
        if not ok:
            fail = {
                k: r[k]
                for k in ("pull_N", "held", "max_slip_mm", "world_shift_mm", "min_tips_in_contact")
            }
            break
        best = m
    return {"max_pull_N": best, "first_failure": fail}


def protocol_sample(
    n: int, seed: int, grasps: dict[str, Grasp] | None, hold_s: float = 1.0
) -> list[dict[str, Any]]:
    """``n`` holds with the protocol's object and squeeze draws (:mod:`letgo.sim.protocol`:
    shape uniform, mass 0.05-0.5 kg, friction 0.5-1.5, ``grasp_force`` 1.7-2.3 N), no
    receiver: is the object held at calibration and ``hold_s`` later?"""
    from letgo.sim.protocol import FRICTION_RANGE, GRASP_FORCE_RANGE_N, MASS_RANGE_KG

    rng = np.random.default_rng(seed)
    names = sorted(OBJECTS)
    rows = []
    for _ in range(n):
        name = names[int(rng.integers(len(names)))]
        mass = float(rng.uniform(*MASS_RANGE_KG))
        mu = float(rng.uniform(*FRICTION_RANGE))
        force = float(rng.uniform(*GRASP_FORCE_RANGE_N))
        grasp = None if grasps is None else grasps[name]
        squeeze = (grasp or get_grasp(name)).hold.squeeze_N
        r = run_case(name, force / squeeze, mu, mass, hold_s=hold_s, grasp=grasp)
        rows.append(
            {k: r[k] for k in ("object", "mass_kg", "friction", "grasp_force", "held")}
            | {"shift_mm": r["shift_mm"], "turn_deg": r["turn_deg"]}
        )
    return rows


def _round(x: Any) -> Any:
    if isinstance(x, float):
        return None if math.isnan(x) else round(x, 3)
    if isinstance(x, dict):
        return {k: _round(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_round(v) for v in x]
    return x


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--objects", nargs="*", default=sorted(OBJECTS))
    ap.add_argument("--factors", nargs="*", type=float, default=[1.0, 1.5, 2.0, 2.5])
    ap.add_argument("--frictions", nargs="*", type=float, default=[0.5, 1.0])
    ap.add_argument("--mass", type=float, default=0.2)
    ap.add_argument("--hold-s", type=float, default=3.0)
    ap.add_argument("--no-pull", action="store_true")
    ap.add_argument("--pull-frictions", nargs="*", type=float, default=None)
    ap.add_argument("--out", type=Path)
    ap.add_argument("--grasps", type=Path, help="a grasps file instead of the stored one")
    ap.add_argument(
        "--protocol-sample", type=int, default=0, help="instead: N holds of protocol draws"
    )
    ap.add_argument("--seed", type=int, default=0, help="of --protocol-sample")
    args = ap.parse_args(argv)
    grasps = None if args.grasps is None else load_grasps(args.grasps)
    if args.protocol_sample:
        rows = _round(protocol_sample(args.protocol_sample, args.seed, grasps))
        held = sum(r["held"] for r in rows)
        for name in sorted(OBJECTS):
            mine = [r for r in rows if r["object"] == name]
            print(f"{name}: held {sum(r['held'] for r in mine)} of {len(mine)}")
        print(f"all: held {held} of {len(rows)}")
        if args.out is not None:
            args.out.parent.mkdir(parents=True, exist_ok=True)
            args.out.write_text(json.dumps(rows, indent=1) + "\n")
        return 0
    rows = []
    for name in args.objects:
        for mu in args.frictions:
            for k in args.factors:
                t0 = time.perf_counter()
                grasp = None if grasps is None else grasps[name]
                r = run_case(name, k, mu, args.mass, hold_s=args.hold_s, grasp=grasp)
                pulls = args.frictions if args.pull_frictions is None else args.pull_frictions
                if not args.no_pull and mu in pulls:
                    r.update(max_pull(name, k, mu, args.mass, grasp=grasp))
                r = _round(r)
                rows.append(r)
                print(json.dumps(r), f"({time.perf_counter() - t0:.0f} s)", flush=True)
                if args.out is not None:
                    args.out.parent.mkdir(parents=True, exist_ok=True)
                    args.out.write_text(json.dumps(rows, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
