"""letgo installed as a user installs it: the wheel, without extras, into a fresh venv.

The README's commands that need neither ROS nor Ray must work from that environment alone
(issue 15: `letgo replay BAG` once failed there with a traceback, its bag reader being only a
test dependency), and a missing optional dependency must say in one line what to install.
The packages come from pip's configured index (on this machine local mirrors: no network).
About 40 s, most of it pip unpacking numpy, scipy, mujoco and matplotlib.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import REAL_DATA, REPO, RESULTS_MODEL

BAGS = REAL_DATA / "shadow_biotac_bags"


def _run(args: list[str | Path], cwd: Path, env: dict[str, str], timeout_s: float = 600):
    return subprocess.run(
        [str(a) for a in args], cwd=cwd, env=env, capture_output=True, text=True,
        timeout=timeout_s,
    )  # fmt: skip


def _ok(result: subprocess.CompletedProcess) -> str:
    assert result.returncode == 0, f"{result.args}:\n{result.stdout}\n{result.stderr}"
    return result.stdout


@pytest.fixture(scope="module")
def fresh_letgo(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, str], Path]:
    """``letgo`` console script of a fresh venv with the wheel built from this tree; its
    environment (no venv or path of the test's own) and a working folder outside the repo."""
    tmp = tmp_path_factory.mktemp("install")
    src = tmp / "letgo-src"  # a copy: building in the tree would leave build/ behind
    src.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy2(REPO / name, src / name)
    shutil.copytree(
        REPO / "src", src / "src", ignore=shutil.ignore_patterns("__pycache__", "*.egg-info")
    )
    env = {k: v for k, v in os.environ.items() if k not in ("VIRTUAL_ENV", "PYTHONPATH")}
    env["LETGO_CACHE"] = str(tmp / "cache")  # never the user's model cache
    _ok(_run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", tmp / "wheels",
              src], tmp, env))  # fmt: skip
    (wheel,) = (tmp / "wheels").glob("letgo-*.whl")
    venv = tmp / "venv"
    _ok(_run([sys.executable, "-m", "venv", venv], tmp, env))
    # --no-compile: byte-compiling the dependencies would double the time and change nothing.
    _ok(_run([venv / "bin" / "python", "-m", "pip", "install", "-q", "--no-compile", wheel],
             tmp, env))  # fmt: skip
    work = tmp / "work"
    work.mkdir()
    return venv / "bin" / "letgo", env, work


def test_fresh_install_has_no_test_or_optional_packages(fresh_letgo) -> None:
    """What the wheel pulls in is the package's own dependencies: nothing of the test extra
    leaks in through the dev venv, so the commands below run on what a user gets."""
    letgo, env, work = fresh_letgo
    py = letgo.parent / "python"
    code = "import importlib.util as u; "
    code += "print([m for m in ('pytest', 'ray', 'mcap_ros2', 'rosbags') if u.find_spec(m)])"
    assert _ok(_run([py, "-c", code], work, env)).strip() == "['rosbags']"


def test_simulate_the_example_scenario_and_replay_its_recording(fresh_letgo) -> None:
    letgo, env, work = fresh_letgo
    example = REPO / "scenarios" / "example.yaml"
    out, rec = work / "sim", work / "rec"
    _ok(_run([letgo, "simulate", example, "--model", RESULTS_MODEL, "--out", out, "--record",
              rec, "--workers", "1"], work, env))  # fmt: skip
    rows = [json.loads(x) for x in (out / "results.jsonl").read_text().splitlines()]
    assert [r["trial"] for r in rows] == [0, 1, 2, 3]
    assert all(isinstance(r["released"], bool) and not r["false_release"] for r in rows)
    assert rows[3]["faults"][0]["kind"] == "frozen" and not rows[3]["released"]
    first = sorted(rec.glob("*.mcap"))[0]
    _ok(_run([letgo, "replay", first, "--model", RESULTS_MODEL, "--out", work / "replay"],
             work, env))  # fmt: skip
    assert (work / "replay" / "decisions.jsonl").read_text().count("\n") > 100


def test_replay_a_real_bag_from_the_hand(fresh_letgo) -> None:
    if not BAGS.is_dir():
        pytest.skip(f"no real Shadow hand bags at {BAGS} (../shared is absent)")
    letgo, env, work = fresh_letgo
    bag = min(BAGS.glob("*.bag"), key=lambda p: p.stat().st_size)
    out = work / "bag"
    summary = json.loads(_ok(_run([letgo, "replay", bag, "--out", out], work, env)))
    rows = (out / "forces.jsonl").read_text().splitlines()
    assert summary["messages"] == len(rows) > 0 and not summary["truncated"]


def test_a_missing_optional_dependency_is_one_line_naming_the_install(fresh_letgo) -> None:
    letgo, env, work = fresh_letgo
    example = REPO / "scenarios" / "example.yaml"
    r = _run([letgo, "simulate", example, "--backend", "ray", "--model", RESULTS_MODEL,
              "--out", work / "ray"], work, env)  # fmt: skip
    assert r.returncode != 0 and "Traceback" not in r.stderr
    assert r.stderr.strip().count("\n") == 0 and "pip install 'letgo[ray]'" in r.stderr
