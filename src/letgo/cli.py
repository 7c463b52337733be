"""The ``letgo`` command line."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence


def _cmd_bench(args: argparse.Namespace) -> int:
    from letgo.bench import bench_core

    result = bench_core(args.frames, args.seed)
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


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="letgo", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    bench = sub.add_parser("bench", help="time the controller step (and the simulator)")
    bench.add_argument("--frames", type=int, default=10_000, help="frames to time (>= 10000)")
    bench.add_argument("--seed", type=int, default=0)
    bench.add_argument("--json", action="store_true", help="print one JSON object")
    bench.set_defaults(func=_cmd_bench)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return int(args.func(args))


if __name__ == "__main__":
    sys.exit(main())
