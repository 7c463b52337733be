"""Render ``docs/img/frames.png``: the hand holding the cube, its frames and the directions.

    MUJOCO_GL=egl .venv/bin/python tools/render_frames.py [--out docs/img/frames.png]

Headless MuJoCo renders of the stored cube grasp with matplotlib overlays (3-D points are
projected with each camera's pinhole model):

1. side view from the receiver's left (world -y): back/front and up/down, world axes W and the
   base frame B;
2. top view (x to the right, y up): back/front and the receiver's right/left;
3. close-up: the fingertip frames E_1..E_3 and the object frame O.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import mujoco
import numpy as np
from matplotlib.axes import Axes
from numpy.typing import NDArray

from letgo.core.frames import FINGERS
from letgo.sim.hand_model import BASE_BODY, TIP_SITE, add_camera
from letgo.sim.objects import OBJECT_BODY
from letgo.sim.scene import build_scene_spec, reset_to_grasp

WIDTH, HEIGHT = 800, 600
AXIS_COLOURS = ("#d62728", "#2ca02c", "#1f77b4")
BACK_FRONT = "#ff7f0e"
UP_DOWN = "#9467bd"
RIGHT_LEFT = "#17becf"


class Camera:
    """Pinhole projection of a fixed MuJoCo camera (looks along its -z, y up)."""

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, name: str) -> None:
        cam = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, name)
        self.pos = data.cam_xpos[cam].copy()
        self.R = data.cam_xmat[cam].reshape(3, 3).copy()
        self.f_px = (HEIGHT / 2) / np.tan(np.radians(model.cam_fovy[cam]) / 2)

    def project(self, p: NDArray[np.float64]) -> NDArray[np.float64]:
        c = self.R.T @ (np.asarray(p, dtype=float) - self.pos)
        return np.array(
            [WIDTH / 2 + self.f_px * c[0] / -c[2], HEIGHT / 2 - self.f_px * c[1] / -c[2]]
        )


def _label(ax: Axes, xy: NDArray, text: str, colour: str, size: float, ha: str = "center") -> None:
    box = {"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.8}
    ax.text(*xy, text, color=colour, fontsize=size, ha=ha, va="center", bbox=box)


def _arrow(
    ax: Axes, cam: Camera, p0: NDArray, p1: NDArray, colour: str, label: str = "",
    size: float = 10, gap_px: float = 16, label_offset_px: tuple[float, float] | None = None,
) -> None:  # fmt: skip
    """An arrow from ``p0`` to ``p1`` (world), labelled beyond its tip (or at
    ``label_offset_px`` from it)."""
    a, b = cam.project(p0), cam.project(p1)
    ax.annotate("", xy=b, xytext=a, arrowprops={"arrowstyle": "-|>", "color": colour, "lw": 2.4})
    if not label:
        return
    if label_offset_px is not None:
        _label(ax, b + np.asarray(label_offset_px), label, colour, size)
        return
    d = (b - a) / max(float(np.linalg.norm(b - a)), 1e-9)
    _label(ax, b + gap_px * d, label, colour, size)


def _triad(
    ax: Axes, cam: Camera, o: NDArray, R: NDArray, length: float, name: str, size: float = 9
) -> None:
    for k, colour in enumerate(AXIS_COLOURS):
        _arrow(ax, cam, o, o + length * R[:, k], colour, f"{'xyz'[k]}$_{{{name}}}$", size, 12)


def _directions(ax: Axes, cam: Camera, o: NDArray, which: tuple[str, ...]) -> None:
    table = {  # direction, label, colour, label offset from the tip (px) or None
        "back": ((1, 0, 0), "back (+x): towards the\nreceiver, the release", BACK_FRONT, (0, -42)),
        "front": ((-1, 0, 0), "front (-x): pushed\ntowards the robot", BACK_FRONT, (0, -42)),
        "up": ((0, 0, 1), "up (+z)", UP_DOWN, None),
        "down": ((0, 0, -1), "down (-z)", UP_DOWN, None),
        "right": ((0, 1, 0), "receiver's right (+y)", RIGHT_LEFT, None),
        "left": ((0, -1, 0), "receiver's left (-y)", RIGHT_LEFT, None),
    }
    for key in which:
        d, label, colour, offset = table[key]
        tip = o + 0.09 * np.array(d, dtype=float)
        _arrow(ax, cam, o, tip, colour, label, 11, 22, offset)


LEGEND = """\
World W: z up; the receiver stands at +x and faces -x (towards the robot).
Base B: the forearm, fixed; z_B along the arm to the fingers (= world +x),
   x_B the palm's normal (= world -z: palm down), y_B towards thumb and
   first finger (= world +y).
Fingertip E_j (j = 1 TH, 2 FF, 3 MF): the BioTAC frame; x along the
   finger to the tip, y lateral, z normal to the pad, the pad facing -z.
Object O: at the centroid; z_O from the thumb to the first and middle
   finger, y_O from the middle to the first finger.

Directions (the receiver's viewpoint):
   back / backward = towards the receiver = world +x (release)
   front / forward = pushed towards the robot = world -x
   up = world +z,  down = world -z
   receiver's right = world +y,  receiver's left = world -y"""


LABEL_OFFSET_PX = {"TH": (-70, 10), "FF": (20, -75), "MF": (-75, -45)}


def _legend(ax: Axes) -> None:
    ax.axis("off")
    ax.text(
        0.02,
        0.98,
        LEGEND,
        va="top",
        ha="left",
        fontsize=13,
        family="monospace",
        transform=ax.transAxes,
    )


def render(out: Path) -> None:
    spec = build_scene_spec("cube")
    add_camera(spec, "side", (-0.13, -0.72, 1.03), (-0.13, 0.0, 1.03), fovy_deg=36)
    add_camera(spec, "top", (-0.13, 0.0, 1.75), (-0.13, 0.0, 1.0), fovy_deg=36, up=(0, 1, 0))
    add_camera(spec, "closeup", (0.10, -0.16, 0.92), (0.033, 0.018, 1.028), fovy_deg=34)
    model = spec.compile()
    data = mujoco.MjData(model)
    reset_to_grasp(model, data)
    renderer = mujoco.Renderer(model, HEIGHT, WIDTH)
    try:
        images = {}
        for name in ("side", "top", "closeup"):
            renderer.update_scene(data, camera=name)
            images[name] = renderer.render().copy()
    finally:
        renderer.close()

    base = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, BASE_BODY)
    obj = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, OBJECT_BODY)
    o_obj, R_obj = data.xpos[obj], data.xmat[obj].reshape(3, 3)
    o_B, R_B = data.xpos[base], data.xmat[base].reshape(3, 3)
    fig = plt.figure(figsize=(16, 12.4))
    axes = [fig.add_axes((x, y, 0.47, 0.44)) for y in (0.52, 0.03) for x in (0.02, 0.51)]

    ax, cam = axes[0], Camera(model, data, "side")
    ax.imshow(images["side"])
    _directions(ax, cam, o_obj, ("back", "front", "up", "down"))
    _triad(ax, cam, o_B, R_B, 0.06, "B", 11)
    w = np.array([-0.33, 0.0, 0.90])
    _triad(ax, cam, w, np.eye(3), 0.05, "W", 11)
    _label(ax, cam.project(w) + np.array([0.0, 30.0]), "world W (y into the page)", "0.25", 9)
    _label(ax, [WIDTH - 90, 40], "receiver\n(at +x, facing -x) →", "black", 12)
    ax.set_title("Side view from the receiver's left: back / front, up / down", fontsize=13)

    ax, cam = axes[1], Camera(model, data, "top")
    ax.imshow(images["top"])
    _directions(ax, cam, o_obj, ("back", "front", "right", "left"))
    _triad(ax, cam, o_B, R_B, 0.06, "B", 11)
    _label(ax, [WIDTH - 60, 40], "receiver →", "black", 12)
    ax.set_title("Top view (z out of the page): back / front, receiver's right / left", fontsize=13)

    ax, cam = axes[2], Camera(model, data, "closeup")
    ax.imshow(images["closeup"])
    for j, f in enumerate(FINGERS, start=1):
        site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, TIP_SITE[f])
        p, R = data.site_xpos[site], data.site_xmat[site].reshape(3, 3)
        _triad(ax, cam, p, R, 0.016, f"E{j}", 9)
        _label(ax, cam.project(p) + LABEL_OFFSET_PX[f], f"E$_{j}$ ({f})", "black", 12)
    _triad(ax, cam, o_obj, R_obj, 0.03, "O", 10)
    ax.set_title(
        "Fingertip frames E$_j$ (x along the finger, pad faces -z), object frame O", fontsize=13
    )
    _legend(axes[3])
    for a in axes[:3]:
        a.set_xlim(0, WIDTH)
        a.set_ylim(HEIGHT, 0)
        a.axis("off")
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=80)
    plt.close(fig)


def main() -> None:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument(
        "--out", type=Path, default=Path(__file__).resolve().parents[1] / "docs/img/frames.png"
    )
    render(ap.parse_args().out)


if __name__ == "__main__":
    main()
