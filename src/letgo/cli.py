"""The ``letgo`` command line."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from dataclasses import dataclass

from letgo.execution import BACKENDS, BackendError, Executor, make_executor


def _cmd_bench(args: argparse.Namespace) -> int:
    if args.sim:
        from letgo.sim.bench import bench_sim

        result = bench_sim(args.seed)
        if args.json:
            print(json.dumps(result))
        else:
            for k, v in result.items():
                print(f"{k}: {v}")
        return 0
    from letgo.analysis.bench import bench_core

    result = bench_core(args.frames, args.seed, config=_config(args))
    if args.json:
        print(json.dumps(result))
        return 0
    from rich.console import Console
    from rich.table import Table

    title = f"letgo bench: HandoverController.step, {result['frames']} frames, 3 fingers"
    table = Table(title=title)
    table.add_column("statistic")
    table.add_column("value", justify="right")
    for key in ("step_us_p50", "step_us_p90", "step_us_p99", "step_us_max", "step_us_mean"):
        table.add_row(key, f"{result[key]:.1f} us")
    table.add_row("event frames", f"{100 * result['event_fraction']:.1f} %")
    table.add_row("releases (reset between)", str(result["releases"]))
    Console().print(table)
    return 0


def _progress(description: str):
    """A rich progress bar as a ``progress(done, total)`` callback, and its context."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeElapsedColumn

    bar = Progress(
        "[progress.description]{task.description}", BarColumn(), MofNCompleteColumn(),
        TimeElapsedColumn(), transient=False,
    )  # fmt: skip
    task = bar.add_task(description, total=None)

    def update(done: int, total: int) -> None:
        bar.update(task, completed=done, total=total)

    return bar, update


def _start_live_view(args: argparse.Namespace):
    """The live view of ``--foxglove``, once a viewer subscribes (or ``--foxglove-wait`` has
    passed); None if the port cannot be had."""
    from letgo.io.live import LiveView

    try:
        view = LiveView(args.foxglove_port)
    except RuntimeError as exc:  # the SDK's FoxgloveError, e.g. the port is taken
        print(f"error: no live view on port {args.foxglove_port}: {exc}", file=sys.stderr)
        return None
    print(
        f"live view: {view.url} (Foxglove: Open connection > Foxglove WebSocket; layout "
        "docs/foxglove/letgo-layout.json)",
        file=sys.stderr,
    )
    if args.foxglove_wait > 0 and not view.wait_for_subscriber(args.foxglove_wait):
        print(f"no viewer after {args.foxglove_wait:g} s: streaming anyway", file=sys.stderr)
    return view


class _ConfigError(ValueError):
    """A ``--set`` the controller's configuration refuses."""


def _config(args: argparse.Namespace):
    """The controller configuration of a command: letgo's defaults, or with ``--paper`` the
    paper's method, then every ``--set NAME=VALUE`` (values read as YAML: ``0.2``, ``null``,
    ``[up, down]``, ``sequential``)."""
    import yaml

    from letgo.core.controller import ControllerConfig

    if getattr(args, "paper", False):
        base = ControllerConfig.paper()
    elif getattr(args, "paper_like", False):
        base = ControllerConfig.paper_like()
    else:
        base = ControllerConfig()
    overrides = {}
    for item in getattr(args, "set", None) or []:
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise _ConfigError(f"--set expects NAME=VALUE, got {item!r}")
        try:
            overrides[name.strip()] = yaml.safe_load(value)
        except yaml.YAMLError as exc:
            raise _ConfigError(f"--set {name.strip()}: {value!r} is not a value") from exc
    try:
        return base.with_overrides(overrides)
    except (TypeError, ValueError) as exc:
        raise _ConfigError(f"--set: {exc}") from exc


def _executor(args: argparse.Namespace) -> Executor:
    """Where the command's trials run (``--backend``, ``--workers``, ``--ray-address``)."""
    return make_executor(args.backend, args.workers, args.ray_address)


def _load_model(path: str | None, config, executor: Executor):
    from letgo.core.classifier import GaussianDirectionClassifier
    from letgo.sim.demo import default_model

    if path is not None:
        return GaussianDirectionClassifier.load(path)
    bar, update = _progress("training the default model (first run only)")
    with bar:
        model, _, _ = default_model(config, update, executor=executor)
    return model


def _cmd_demo(args: argparse.Namespace) -> int:
    import os
    from pathlib import Path

    if args.video:
        os.environ.setdefault("MUJOCO_GL", "egl")
    from rich.console import Console

    from letgo.sim.demo import default_model, run_demo

    console = Console()
    config = _config(args)
    executor = _executor(args)
    if args.model:
        model = _load_model(args.model, config, executor)
    else:
        bar, update = _progress("training the default model on simulated cube trials")
        from letgo.sim.training import cache_dir

        with bar:
            model, path, trained = default_model(config, update, args.retrain, executor)
        console.print(
            f"model: {path} ({'trained now' if trained else 'cached'}; cache: {cache_dir()})"
        )
    out = Path(args.out)
    video = out / "handover.gif" if args.video else None
    outcome = run_demo(model, out, config, video=video)
    for line in outcome.lines:
        console.print(line)
    console.print(
        f"simulated {outcome.result.series['t'][-1] + 6.1:.1f} s in {outcome.wall_s:.1f} s"
    )
    for p in outcome.plots:
        console.print(f"wrote {p}")
    console.print(
        "[green]handover as expected[/green]" if outcome.ok else "[red]unexpected outcome[/red]"
    )
    return 0 if outcome.ok else 1


def _cmd_faults(args: argparse.Namespace) -> int:
    import shlex
    from pathlib import Path

    from rich.console import Console

    from letgo.sim.fault_campaign import campaign_trials, run_fault_campaign, write_report

    config = _config(args)
    executor = _executor(args)
    model = _load_model(args.model, config, executor)
    trials = campaign_trials(args.seed, args.draws)
    bar, update = _progress(f"fault campaign: {len(trials)} trials")
    with bar:
        rows = run_fault_campaign(trials, model, config, executor, update)
    command = "letgo faults " + shlex.join(
        [f"--seed={args.seed}", f"--draws={args.draws}", *(["--model", args.model] if args.model
                                                            else [])]
    )  # fmt: skip
    summary = write_report(rows, Path(args.out), command)
    during = sum(k["released_during_fault"] for k in summary["by_kind"].values())
    caused = sum(k["drops_the_fault_caused"] for k in summary["by_kind"].values())
    Console().print(
        f"{len(rows)} trials: {during} released during a fault, {caused} drops the faults "
        f"caused -> {Path(args.out) / 'report.md'}"
    )
    return 0


def _cmd_simulate(args: argparse.Namespace) -> int:
    from pathlib import Path

    from rich.console import Console

    from letgo.sim.campaign import run_scenario, write_results
    from letgo.sim.scenario import ScenarioError, load_scenario

    console = Console()
    executor = _executor(args)
    try:
        scenario = load_scenario(args.scenario)
    except ScenarioError as exc:
        console.print(f"[red]{exc}[/red]")
        return 2
    config = _config(args)
    model = _load_model(args.model, config, executor)
    record = Path(args.record) if args.record else None
    live = None
    if args.foxglove:
        if args.workers != 1:  # unset means all cores: say so either way
            console.print("--foxglove streams one trial at a time: --workers 1")
        live = _start_live_view(args)
        if live is None:
            return 2
    bar, update = _progress(f"simulating {len(scenario.trials)} trials")
    try:
        with bar:
            results = run_scenario(
                scenario, model, config, executor=executor, progress=update,
                record_dir=record, live=live,
            )  # fmt: skip
    finally:
        if live is not None:
            live.close()
    path = write_results(results, Path(args.out))
    released = sum(r.released for r in results)
    console.print(
        f"{len(results)} trials: {released} released, {sum(r.dropped for r in results)} dropped, "
        f"{sum(r.false_release for r in results)} false releases, "
        f"{sum(bool(r.faults) for r in results)} with a fault -> {path}"
    )
    not_held = sum(not r.held_at_calibration for r in results)
    if not_held:
        console.print(f"{not_held} trials: the grasp did not hold the object at calibration")
    if record is not None:
        console.print(f"recordings: {record}/trial-*.mcap (docs/recordings.md)")
    return _failures(console, [r for r in results if r.error is not None])


def _cmd_fig2(args: argparse.Namespace) -> int:
    from pathlib import Path

    from letgo.sim.fig2 import plot_fig2, run_fig2

    result = run_fig2(args.push_mm)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    plot_fig2(result, out / "fig2.png")
    summary = result.to_json()
    if args.json:
        print(json.dumps(summary))
    else:
        for k, v in summary.items():
            print(f"{k}: {v:.3f}")
        print(f"wrote {out / 'fig2.png'}")
    return 0


def _cmd_protocol(args: argparse.Namespace) -> int:
    from pathlib import Path

    import yaml

    from letgo.sim.protocol import protocol_scenario

    sc = protocol_scenario(
        args.seed, tuple(args.shapes), args.per_class, not args.no_sequences, tuple(args.masses)
    )
    Path(args.out).write_text(yaml.safe_dump(sc.model_dump(exclude_none=True), sort_keys=False))
    print(f"wrote {args.out}: {len(sc.trials)} trials")
    return 0


def _cmd_evaluate(args: argparse.Namespace) -> int:
    import dataclasses
    import shlex
    from pathlib import Path

    from rich.console import Console

    from letgo.analysis.report import build_report, write_report
    from letgo.core.classifier import GaussianDirectionClassifier
    from letgo.sim.campaign import evaluate_dataset, evaluate_scenarios
    from letgo.sim.outcomes import LIVE_HEADLINE, live_report, trial_rows
    from letgo.sim.scenario import load_scenario

    console = Console()
    executor = _executor(args)
    # The model's feature pipeline is applied on top (ControllerConfig.for_model); --paper
    # also runs the paper's release rule and controller (no letgo safeguards, no reflex).
    config = _config(args)
    model = GaussianDirectionClassifier.load(args.model)
    live_every = args.live_every or (10 if args.dataset else 1)
    if args.dataset:
        bar, update = _progress(f"replaying the recordings of {args.dataset}")
        try:
            with bar:
                ev = evaluate_dataset(
                    Path(args.dataset), model, config, executor, update, live_every
                )
        except ValueError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
    else:
        scenarios = [load_scenario(f) for f in args.scenarios]
        n = sum(len(s.trials) for s in scenarios)
        bar, update = _progress(f"simulating {n} trials (live every {live_every})")
        with bar:
            ev = evaluate_scenarios(scenarios, model, config, executor, update, live_every)
    command = "letgo " + " ".join(shlex.quote(a) for a in args.argv)
    sequences = ev.sequences
    report = build_report(
        sequences, config.release_direction, config.quiet_reset_s, ev.drops, command
    )
    report["live"] = live_report(ev.live, sequences)
    report["live_every"] = live_every
    for key in LIVE_HEADLINE:  # the receiver's measures, live, at the configured rule
        report[key] = report["live"][key]
    # The settings the trials ran with (the model's feature pipeline applied): a report must
    # say what produced it.
    report["controller_config"] = dataclasses.asdict(config.for_model(model))
    out = Path(args.out)
    for p in write_report(report, model.classes, out):
        console.print(f"wrote {p}")
    with (out / "trials.jsonl").open("w") as fh:
        for row in trial_rows(sequences, ev.not_held, ev.live):
            fh.write(json.dumps(row) + "\n")
    console.print(f"wrote {out / 'trials.jsonl'}")
    k = "0.25"
    live = report["live"]
    console.print(
        f"t_th 0.25 offline: accuracy {100 * report['accuracy_by_tth'][k]:.2f} %, false releases "
        f"{100 * report['false_release_rate_by_tth'][k]:.2f} % "
        f"(95% bound {100 * report['false_release_upper95_by_tth'][k]:.2f} %), "
        f"id. time {report['identification_time_mean_s_by_tth'][k]:.3f} s; live "
        f"({live['n_live']} trials): handed over {100 * live['handover_success_rate']:.1f} %, "
        f"false releases {live['false_releases']}, drops {live['drops']}, "
        f"live/offline agreement {100 * live['live_offline_agreement']:.1f} %"
    )
    return _failures(console, [*ev.failed, *(r for _, _, r in ev.live if r.error is not None)])


@dataclass
class _Failed:
    """A failed trial as :func:`_failures` lists it."""

    trial: int
    name: str | None
    error: str | None


def _failures(console, failed) -> int:
    """Exit status after everything is written: 1, with a summary, if any trial failed."""
    if not failed:
        return 0
    console.print(f"[red]{len(failed)} trial(s) failed with an error:[/red]")
    for r in failed:
        last = (r.error or "").strip().splitlines()[-1:]
        console.print(f"  trial {r.trial} ({r.name}): {last[0] if last else '?'}")
    return 1


def _labelled_scenario(args: argparse.Namespace):
    """The ``--scenario`` file, or the cube training set of ``--seed`` and ``--per-class``."""
    from letgo.sim.scenario import load_scenario
    from letgo.sim.training import training_scenario

    if args.scenario:
        return load_scenario(args.scenario)
    return training_scenario(args.seed, args.per_class)


def _cmd_collect(args: argparse.Namespace) -> int:
    from pathlib import Path

    from rich.console import Console

    from letgo.sim.training import collect_dataset

    executor = _executor(args)
    scenario = _labelled_scenario(args)
    config = _config(args)
    bar, update = _progress(f"recording {len(scenario.trials)} trials")
    with bar:
        index = collect_dataset(
            scenario, Path(args.out), config, executor=executor, progress=update
        )
    console = Console()
    console.print(f"wrote {len(scenario.trials)} recordings and {index}")
    rows = json.loads(index.read_text())["trials"]
    not_held = sum(not r["held_at_calibration"] for r in rows if not r.get("error"))
    if not_held:
        console.print(f"{not_held} trials: the grasp did not hold the object at calibration")
    return _failures(console, [_Failed(r["trial"], r["name"], r["error"]) for r in rows
                               if r.get("error")])  # fmt: skip


def _cmd_train(args: argparse.Namespace) -> int:
    from pathlib import Path

    from rich.console import Console

    from letgo.sim.training import train_from_dataset, train_model

    executor = _executor(args)
    config = _config(args)
    if args.dataset:
        bar, update = _progress(f"replaying the recordings of {args.dataset}")
        with bar:
            model = train_from_dataset(Path(args.dataset), config, executor, update)
        model.save(args.out)
        Console().print(
            f"wrote {args.out}: samples per class {model.metadata['n_samples_per_class']}"
        )
        return 0
    scenario = _labelled_scenario(args)
    bar, update = _progress(f"simulating {len(scenario.trials)} training trials")
    with bar:
        model = train_model(scenario, config, executor=executor, progress=update)
    model.save(args.out)
    Console().print(f"wrote {args.out}: samples per class {model.metadata['n_samples_per_class']}")
    return 0


def _cmd_replay(args: argparse.Namespace) -> int:
    from pathlib import Path

    from letgo.analysis.replay import ReplayError, replay_bag, replay_bag_stream, replay_recording

    path = Path(args.recording)
    try:
        if path.suffix == ".bag":
            if args.foxglove:
                print("--foxglove streams .mcap replays only", file=sys.stderr)
            if args.calibrate is None:  # snapshots: the force estimator only
                if args.model or args.tare:
                    print("without --calibrate a bag gets the estimator only", file=sys.stderr)
                summary = replay_bag(path, Path(args.out), args.tactile_topic)
            else:
                from letgo.core.classifier import GaussianDirectionClassifier

                model = GaussianDirectionClassifier.load(args.model) if args.model else None
                summary = replay_bag_stream(
                    path, model, Path(args.out), args.tare or (0.0, 0.5), args.calibrate,
                    args.tactile_topic, args.joints_topic, args.force_models,
                )  # fmt: skip
        elif path.suffix == ".mcap":
            model = None
            if args.model:
                from letgo.core.classifier import GaussianDirectionClassifier

                model = GaussianDirectionClassifier.load(args.model)
            if not args.foxglove:
                summary = replay_recording(
                    path, model, Path(args.out), force_models_path=args.force_models
                )
            else:
                from letgo.io.sinks import Paced

                live = _start_live_view(args)
                if live is None:
                    return 2
                with live:
                    paced = Paced(live, args.speed)
                    summary = replay_recording(
                        path, model, Path(args.out), live=paced,
                        force_models_path=args.force_models,
                    )  # fmt: skip
        else:
            print(f"{path}: expected a .mcap recording or a .bag", file=sys.stderr)
            return 2
    except (ReplayError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(json.dumps(summary, indent=1))
    return 0


def _cmd_force(args: argparse.Namespace) -> int:
    """``letgo force fit|predict|report`` (docs/force/README.md)."""
    from letgo.core.force_model import ForceModel, ForceModelError, tare
    from letgo.io.force_io import (
        ForceFileError,
        read_electrodes,
        read_recording,
        read_rest,
        write_forces,
    )

    try:
        if args.action == "fit":
            if len(args.rest) != len(args.data):
                print(
                    f"error: {len(args.data)} data file(s) but {len(args.rest)} rest file(s): "
                    "give the i-th data file's tare as the i-th --rest",
                    file=sys.stderr,
                )
                return 2
            recs = [read_recording(d, r) for d, r in zip(args.data, args.rest, strict=True)]
            if args.init:
                model = ForceModel.load(args.init).calibrate(recs)
            else:
                model = ForceModel.fit(recs)
            model.save(args.out)
            print(f"force model fitted on {sum(len(r.force_N) for r in recs)} rows: {args.out}")
        elif args.action == "predict":
            model = ForceModel.load(args.model)
            rest = tare(read_rest(args.rest))
            write_forces(args.out, model.predict_sensor(read_electrodes(args.data), rest))
            print(f"forces in the force sensor's convention: {args.out}")
        else:
            from letgo.analysis.force_report import main as report_main

            return report_main(args.data_dir, args.out)
    except (ForceFileError, ForceModelError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


def _cmd_ros1(args: argparse.Namespace) -> int:
    try:
        import rospy  # noqa: F401
    except ImportError:
        print(
            "error: rospy not found. ROS 1 comes from Debian: run scripts/setup-ros1.sh, then "
            "use .venv-ros/bin/letgo (README: On a real Shadow hand)",
            file=sys.stderr,
        )
        return 2
    if args.what == "node":
        from letgo.ros1.node import main as node_main

        return node_main(args.rest)
    from letgo.ros1.player import main as play_main

    return play_main(args.rest)


def _span(text: str) -> tuple[float, float]:
    """``A:B`` seconds, for ``--tare`` and ``--calibrate``."""
    try:
        a, b = (float(x) for x in text.split(":"))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"expected START:END in seconds, got {text!r}") from exc
    return a, b


def _add_live_options(parser: argparse.ArgumentParser, what: str) -> None:
    parser.add_argument(
        "--foxglove", action="store_true", help=f"stream {what} to Foxglove (127.0.0.1)"
    )
    parser.add_argument(
        "--foxglove-port", type=int, default=8765, metavar="N", help="its port (0: a free one)"
    )
    parser.add_argument(
        "--foxglove-wait", type=float, default=30.0, metavar="S",
        help="wait up to S s for a viewer to subscribe before streaming (default 30)",
    )  # fmt: skip


def _add_config_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--set", action="append", metavar="NAME=VALUE", default=[],
        help="override a ControllerConfig field (repeatable; YAML values, e.g. t_th_s=0.2, "
        "release_rule=sequential, impact_rate_N_per_s=null)",
    )  # fmt: skip


def _add_execution_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--workers", type=int, default=None, help="processes or CPUs (default: cores)")
    p.add_argument(
        "--backend", choices=BACKENDS, default="process",
        help="a local process pool, or Ray (pip install 'letgo[ray]', docs/execution.md)",
    )  # fmt: skip
    p.add_argument(
        "--ray-address", default=None,
        help="join this Ray cluster (auto, HOST:6379) instead of starting a local one",
    )  # fmt: skip


SHAPES = ("cube", "cylinder", "octagonal_prism", "triangular_prism", "sphere")
"""``letgo protocol``'s objects (``letgo.sim.scenario.SHAPES``, not imported: the parser is
built without the simulator)."""


def _add_paper_args(p: argparse.ArgumentParser) -> None:
    """``--paper`` and ``--paper-like`` (by default letgo's pipeline; a model runs with the
    feature pipeline it was trained with)."""
    group = p.add_mutually_exclusive_group()
    group.add_argument(
        "--paper", action="store_true",
        help="the paper's method as it states it (five events, Eq. 7-8 without forgetting, "
        "no letgo gate, lock or grip reflex; ControllerConfig.paper())",
    )  # fmt: skip
    group.add_argument(
        "--paper-like", action="store_true",
        help="the paper's pipeline with letgo's classifier details (ControllerConfig.paper_like())",
    )  # fmt: skip


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="letgo", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    bench = sub.add_parser("bench", help="time the controller step (and the simulator)")
    bench.add_argument("--frames", type=int, default=10_000, help="frames to time (>= 10000)")
    bench.add_argument("--seed", type=int, default=0)
    bench.add_argument("--json", action="store_true", help="print one JSON object")
    bench.add_argument(
        "--sim", action="store_true", help="time the simulator with the core in the loop"
    )
    _add_config_args(bench)
    bench.set_defaults(func=_cmd_bench)

    demo = sub.add_parser("demo", help="one simulated handover: push, twist, pull")
    demo.add_argument("--model", help="a model file (default: the cached default model)")
    demo.add_argument("--out", default="letgo-demo", help="output folder for the plots")
    demo.add_argument("--video", action="store_true", help="also render an animated GIF")
    demo.add_argument("--retrain", action="store_true", help="retrain the default model")
    _add_execution_args(demo)
    _add_config_args(demo)
    demo.set_defaults(func=_cmd_demo)

    sim = sub.add_parser("simulate", help="run a scenario file's trials with the core in the loop")
    sim.add_argument("scenario", help="scenario YAML (docs/scenarios.md)")
    sim.add_argument("--model", help="a model file (default: the cached default model)")
    sim.add_argument("--out", required=True, help="output folder (results.jsonl)")
    _add_execution_args(sim)
    _add_config_args(sim)
    sim.add_argument("--record", metavar="DIR", help="also record each trial as MCAP into DIR")
    _add_live_options(sim, "each trial as it is simulated (one at a time)")
    sim.set_defaults(func=_cmd_simulate)

    faults = sub.add_parser("faults", help="the fault campaign: every fault kind in handovers")
    faults.add_argument("--out", required=True, help="output folder (report.md, report.json)")
    faults.add_argument("--model", help="a model file (default: the cached default model)")
    faults.add_argument("--seed", type=int, default=15)
    faults.add_argument(
        "--draws", type=int, default=5, help="base trials per shape and context (5: 2,300 trials)"
    )
    _add_execution_args(faults)
    _add_config_args(faults)
    faults.set_defaults(func=_cmd_faults)

    fig2 = sub.add_parser("fig2", help="the paper's Fig. 2: position vs effort control")
    fig2.add_argument("--push-mm", type=float, default=3.0, help="push into the finger (mm)")
    fig2.add_argument("--out", default="letgo-fig2")
    fig2.add_argument("--json", action="store_true")
    fig2.set_defaults(func=_cmd_fig2)

    collect = sub.add_parser("collect", help="record labelled simulated trials (one MCAP each)")
    collect.add_argument("--scenario", help="labelled scenario (default: the cube training set)")
    collect.add_argument("--per-class", type=int, default=8)
    collect.add_argument("--seed", type=int, default=0)
    _add_execution_args(collect)
    _add_config_args(collect)
    collect.add_argument("--out", required=True, help="dataset folder")
    collect.add_argument(
        "--paper", action="store_true",
        help="with the paper's controller (no grip reflex), for evaluate --paper --dataset",
    )  # fmt: skip
    collect.set_defaults(func=_cmd_collect)

    train = sub.add_parser(
        "train", help="train a direction model (from a dataset or by simulating)"
    )
    train.add_argument("dataset", nargs="?", help="a folder written by letgo collect")
    train.add_argument("--scenario", help="labelled training scenario (default: the cube set)")
    train.add_argument("--per-class", type=int, default=8)
    train.add_argument("--seed", type=int, default=0)
    _add_execution_args(train)
    _add_config_args(train)
    train.add_argument("--out", required=True)
    _add_paper_args(train)
    train.set_defaults(func=_cmd_train)

    protocol = sub.add_parser("protocol", help="write the evaluation protocol's scenario file")
    protocol.add_argument("--shapes", nargs="+", default=list(SHAPES), choices=SHAPES)
    protocol.add_argument("--per-class", type=int, default=100)
    protocol.add_argument("--seed", type=int, default=1)
    protocol.add_argument("--no-sequences", action="store_true")
    protocol.add_argument(
        "--masses", nargs=2, type=float, default=[0.05, 0.5], metavar=("LO", "HI"),
        help="objects' masses drawn uniformly from LO to HI kg (default 0.05 0.5)",
    )  # fmt: skip
    protocol.add_argument("--out", required=True)
    protocol.set_defaults(func=_cmd_protocol)

    ev = sub.add_parser("evaluate", help="accuracy, false releases, identification time vs t_th")
    ev.add_argument("--model", required=True)
    source = ev.add_mutually_exclusive_group(required=True)
    source.add_argument("--scenarios", nargs="+", help="simulate these scenario files' trials")
    source.add_argument(
        "--dataset", help="replay a collected dataset (letgo collect) instead of simulating"
    )
    _add_paper_args(ev)
    ev.add_argument(
        "--live-every", type=int, choices=range(1, 11), metavar="N",
        help="also run every N-th trial live, releasing on (1-10; default: every trial with "
        "--scenarios, every tenth with --dataset)",
    )  # fmt: skip
    ev.add_argument("--out", required=True)
    _add_execution_args(ev)
    _add_config_args(ev)
    ev.set_defaults(func=_cmd_evaluate)

    replay = sub.add_parser(
        "replay", help="replay a letgo .mcap through the core, or a ROS 1 .bag's BioTAC forces"
    )
    replay.add_argument("recording", help="a letgo .mcap recording or a ROS 1 .bag")
    replay.add_argument("--model", help="a direction model")
    replay.add_argument("--out", required=True, help="output folder")
    replay.add_argument("--tactile-topic", help=".bag: the BiotacAll topic (default: by type)")
    replay.add_argument("--joints-topic", help=".bag: the JointState topic (default: by type)")
    replay.add_argument(
        "--force-models",
        help="the recorded hand's fingertip force models (a letgo force model file) for the "
        "learnt forces (default: those the .mcap carries, else the models letgo ships)",
    )
    replay.add_argument(
        "--tare", type=_span, metavar="A:B",
        help=".bag: tare on seconds A to B from the first tactile message (default 0:0.5)",
    )  # fmt: skip
    replay.add_argument(
        "--calibrate", type=_span, metavar="C:D",
        help=".bag recorded at the sensor rate: calibrate on C to D s and run the whole core "
        "on what follows (without: the force estimator only, for snapshot bags)",
    )  # fmt: skip
    _add_live_options(replay, "the replay at the recorded timing (.mcap only)")
    replay.add_argument(
        "--speed", type=float, default=1.0, help="with --foxglove: times real time (default 1)"
    )
    replay.set_defaults(func=_cmd_replay)

    force = sub.add_parser(
        "force", help="learnt 3-D fingertip forces: fit on a force sensor's data, predict",
        description="letgo force fit DATA.csv [...] --rest REST.csv [...] --out M.json "
        "[--init PRIOR.json] | letgo force predict --model M.json --rest REST.csv DATA.csv "
        "--out PRED.csv | letgo force report DATA_DIR --out DIR (docs/force/README.md)",
    )  # fmt: skip
    fsub = force.add_subparsers(dest="action", required=True)
    ffit = fsub.add_parser("fit", help="fit a force model (or calibrate one with --init)")
    ffit.add_argument("data", nargs="+", help="CSV with e1..e19 and fx_N, fy_N, fz_N")
    ffit.add_argument("--rest", nargs="+", required=True, help="the i-th data file's tare")
    ffit.add_argument("--out", required=True, help="FORCE_MODEL.json")
    ffit.add_argument("--init", help="calibrate this model to the new sensor instead")
    fpred = fsub.add_parser("predict", help="forces from electrodes, in the sensor's convention")
    fpred.add_argument("data", help="CSV with e1..e19 (other columns ignored)")
    fpred.add_argument("--model", required=True)
    fpred.add_argument("--rest", required=True, help="the sensor's tare (CSV e1..e19)")
    fpred.add_argument("--out", required=True, help="PRED.csv: fx_N,fy_N,fz_N per row")
    frep = fsub.add_parser("report", help="docs/force/README.md's measurements and figures")
    frep.add_argument("data_dir", help="folder with sensor{k}.csv and sensor{k}_rest.csv")
    frep.add_argument("--out", required=True)
    force.set_defaults(func=_cmd_force)

    ros1 = sub.add_parser(
        "ros1",
        help="the ROS 1 node for a Shadow hand (node), or play a recording into it (play)",
        description="letgo ros1 node [--model M] [--record DIR] | letgo ros1 play RECORDING "
        "[--speed S] [--out JSON]; ROS remappings and _param:=value pass through",
    )
    ros1.add_argument("what", choices=["node", "play"])
    ros1.add_argument("rest", nargs=argparse.REMAINDER, help="arguments of node or play")
    ros1.set_defaults(func=_cmd_ros1)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)  # as given: reports record it
    try:
        return int(args.func(args))
    except (BackendError, _ConfigError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
