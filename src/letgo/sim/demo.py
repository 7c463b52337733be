"""``letgo demo``: one simulated handover, start to end.

On first run a default direction model is trained from simulated cube trials (as the paper
trained: 5 to 10 trials per class) and cached. Then: grasp, calibration, a push towards the
robot and a twist that must not release, and a backward pull that must. Prints what happened
and writes plots like the paper's Fig. 10 (forces) and Fig. 11 (posteriors).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from letgo.analysis.plots import plot_forces, plot_posteriors
from letgo.core.classifier import GaussianDirectionClassifier, ModelFileError
from letgo.core.controller import ControllerConfig
from letgo.execution import Executor, Progress
from letgo.sim.handover import HandoverSim, TrialResult, run_trial
from letgo.sim.scenario import Trial, parse_scenario
from letgo.sim.training import default_model_path, train_model, training_scenario

DEMO_TRIAL = {
    "name": "demo: push, twist, pull",
    "object": {"shape": "cube", "mass": 0.06},
    "perturbations": [
        {"kind": "pull", "direction": "front", "magnitude": 2.5, "onset": 0.8, "duration": 1.4,
         "rise": 0.4, "tremor": 0.03},
        {"kind": "torque", "axis": "roll", "magnitude": 0.03, "onset": 3.2, "duration": 1.4,
         "rise": 0.4},
        {"kind": "pull", "direction": "back", "magnitude": 3.0, "onset": 5.6, "duration": 2.0,
         "rise": 0.7, "off_axis_deg": 5.0, "tremor": 0.03},
    ],
}  # fmt: skip
"""The demo handover (times in s from the end of calibration)."""

TRAINING_TRIALS_PER_CLASS = 8
TRAINING_SEED = 0


def demo_trial() -> Trial:
    return parse_scenario({"seed": 1, "trials": [DEMO_TRIAL]}).trials[0]


def default_model(
    config: ControllerConfig,
    progress: Progress | None = None,
    retrain: bool = False,
    executor: Executor | None = None,
) -> tuple[GaussianDirectionClassifier, Path, bool]:
    """The cached default model, trained first if missing. Returns (model, path, trained)."""
    path = default_model_path(TRAINING_TRIALS_PER_CLASS, TRAINING_SEED, config)
    if path.exists() and not retrain:
        try:
            return GaussianDirectionClassifier.load(path), path, False
        except ModelFileError:
            pass  # a corrupt cache is retrained, never used
    scenario = training_scenario(TRAINING_SEED, TRAINING_TRIALS_PER_CLASS)
    model = train_model(scenario, config, executor=executor, progress=progress)
    path.parent.mkdir(parents=True, exist_ok=True)
    model.save(path)
    return model, path, True


@dataclass
class DemoOutcome:
    result: TrialResult
    ok: bool
    lines: list[str]
    plots: list[Path]
    wall_s: float


def run_demo(
    model: GaussianDirectionClassifier,
    out_dir: Path,
    config: ControllerConfig,
    seed: int = 1,
    video: Path | None = None,
) -> DemoOutcome:
    trial = demo_trial()
    recorder = _VideoRecorder(video) if video is not None else None
    t0 = time.perf_counter()
    result = run_trial(trial, 0, seed, model, config, frame_hook=recorder)
    wall = time.perf_counter() - t0
    if recorder is not None:
        recorder.close()
    out_dir.mkdir(parents=True, exist_ok=True)
    pull = trial.perturbations[-1]
    marks = [(p.onset, f"{p.kind} {p.direction or p.axis}") for p in trial.perturbations]
    plots = [out_dir / "fig10_forces.png", out_dir / "fig11_posteriors.png"]
    plot_forces(result.steps, plots[0], annotations=marks)
    plot_posteriors(result.steps, model.classes, plots[1])
    lines = [f"object: {trial.object.shape}, {trial.object.mass * 1000:.0f} g"]
    for p in trial.perturbations:
        unit = "N m" if p.kind == "torque" else "N"
        what = f"{p.kind} {p.direction or p.axis} {p.magnitude:g} {unit}"
        lines.append(f"  {p.onset:5.2f}-{p.end:5.2f} s  receiver: {what}")
    rt = result.release_time
    early = rt is not None and rt < pull.onset
    ok = result.released and not early and not result.dropped and result.taken
    if rt is None:
        lines.append("hand: kept the object (no release)")
    else:
        lines.append(
            f"hand: released at {rt:.2f} s ({rt - pull.onset:.2f} s after the pull began); "
            f"{'the receiver took it' if result.taken else 'nobody held it'}"
        )
    lines.append(f"dropped: {'YES' if result.dropped else 'no'}")
    lines.append(
        f"peak true contact force {result.peak_contact_force_N:.2f} N, "
        f"peak joint effort {result.peak_joint_effort_Nm:.3f} N m"
    )
    if result.fault:
        lines.append(f"fault: {result.fault}")
    if video is not None:
        plots.append(video)
    return DemoOutcome(result, ok, lines, plots, wall)


class _VideoRecorder:
    """Renders the scene headless every few frames and writes an animated GIF (Pillow)."""

    def __init__(self, path: Path, fps: int = 25, size: tuple[int, int] = (480, 360)) -> None:
        import mujoco

        self.path = path
        self.fps = fps
        self.size = size
        self._mujoco = mujoco
        self._renderer: object | None = None
        self._images: list[np.ndarray] = []
        self._next_t = -np.inf

    def __call__(self, sim: HandoverSim, t_s: float) -> None:
        if t_s < self._next_t:
            return
        self._next_t = t_s + 1.0 / self.fps
        mj = self._mujoco
        if self._renderer is None:
            self._renderer = mj.Renderer(sim.model, height=self.size[1], width=self.size[0])
            self._camera = mj.MjvCamera()
            self._camera.lookat[:] = sim.data.xpos[sim._obj_body]
            self._camera.distance = 0.3
            self._camera.azimuth = 150.0
            self._camera.elevation = -20.0
        renderer = self._renderer
        renderer.update_scene(sim.data, self._camera)  # type: ignore[attr-defined]
        self._images.append(renderer.render().copy())  # type: ignore[attr-defined]

    def close(self) -> None:
        from PIL import Image

        if self._renderer is not None:
            self._renderer.close()  # type: ignore[attr-defined]
        if not self._images:
            return
        frames = [Image.fromarray(im) for im in self._images]
        self.path.parent.mkdir(parents=True, exist_ok=True)
        frames[0].save(
            self.path,
            save_all=True,
            append_images=frames[1:],
            duration=int(1000 / self.fps),
            loop=0,
        )
