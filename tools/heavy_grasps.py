"""Do heavy objects stay in the simulated robot's grasp before the handover? (offline)

    .venv/bin/python tools/heavy_grasps.py [--seed 3] [--fixed]

Runs the grasp phase of a trial (``letgo.sim.handover.HandoverSim.hold_grasp``: 0.5 s of
settling and 5 s of calibration, the squeeze from the object's weight) on the five shapes at
0.2, 0.35 and 0.5 kg and friction 0.6 and 1.2, and prints for each whether the object fell
(sank 50 mm), how far it sank, and the largest tangential-over-normal force of each
fingertip's contact (the friction cone's edge is the object's friction). ``--fixed`` holds
the efforts fixed at the keyframe's instead, as the robot's grasp did before its squeeze
followed the fingertips (docs/design.md, "A squeeze that follows the fingertips").
"""

from __future__ import annotations

import argparse
import itertools

import numpy as np

from letgo.sim.handover import HandoverSim
from letgo.sim.scenario import parse_scenario

SHAPES = ("cube", "cylinder", "octagonal_prism", "triangular_prism", "sphere")
MASSES_KG = (0.2, 0.35, 0.5)
FRICTIONS = (0.6, 1.2)
FELL_M = 0.05


def hold(shape: str, mass_kg: float, friction: float, seed: int, fixed: bool) -> dict:
    trial = {
        "name": "heavy",
        "object": {"shape": shape, "mass": mass_kg, "friction": friction},
        "perturbations": [{"kind": "hold", "magnitude": 0.3, "onset": 0.5, "duration": 1.0}],
    }
    sim = HandoverSim(parse_scenario({"seed": seed, "trials": [trial]}).trials[0], seed)
    if fixed:
        keyframe = sim.grasp_efforts_Nm.copy()
        sim.grasp_efforts_now = lambda: keyframe  # type: ignore[method-assign]
    use = np.zeros(3)
    for k, _ in enumerate(sim.hold_grasp()):
        if k % 10 == 0:
            for j, c in enumerate(sim.contacts()):
                if c.normal_force_n > 1e-9:
                    t = float(np.linalg.norm(c.tangential_force_n)) / c.normal_force_n
                    use[j] = max(use[j], t)
        if sim.object_height_drop_m() > FELL_M:
            break
    sank = sim.object_height_drop_m()
    return {"fell": sank > FELL_M, "sank_mm": 1e3 * sank, "tangential_over_normal": use}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--fixed", action="store_true", help="the keyframe's fixed efforts")
    args = ap.parse_args()
    fell = 0
    cases = list(itertools.product(SHAPES, MASSES_KG, FRICTIONS))
    for shape, mass, mu in cases:
        r = hold(shape, mass, mu, args.seed, args.fixed)
        fell += r["fell"]
        tn = " ".join(f"{x:.2f}" for x in r["tangential_over_normal"])
        print(
            f"{shape:17s} {mass:.2f} kg  mu {mu:.1f}  {'FELL' if r['fell'] else 'held'}  "
            f"sank {min(r['sank_mm'], 50.0):5.1f} mm  t/n TH FF MF {tn}"
        )
    print(f"fell: {fell} of {len(cases)}")


if __name__ == "__main__":
    main()
