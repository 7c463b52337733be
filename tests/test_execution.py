"""The execution interface: a local process pool and Ray give the same results by seed, in job
order, with progress as results arrive; Ray leaves no process behind."""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from letgo.cli import main
from letgo.core.classifier import GaussianDirectionClassifier
from letgo.execution import BackendError, ProcessExecutor, RayExecutor, make_executor
from letgo.sim.campaign import run_scenario
from letgo.sim.scenario import Scenario, parse_scenario

ROOT = Path(__file__).resolve().parents[1]
needs_ray = pytest.mark.skipif(importlib.util.find_spec("ray") is None, reason="pip install ray")


def small_scenario() -> Scenario:
    """Three short trials of unequal length (they finish out of order): a back pull that
    releases, a front pull and a twist that must not."""

    def pull(direction: str, magnitude: float, duration: float) -> dict:
        return {"kind": "pull", "direction": direction, "magnitude": magnitude, "onset": 0.5,
                "duration": duration, "rise": 0.4, "tremor": 0.03}  # fmt: skip

    twist = {"kind": "torque", "axis": "yaw", "magnitude": 0.02, "onset": 0.3, "duration": 0.6}
    return parse_scenario({"seed": 3, "trials": [
        {"object": {"shape": "cube", "mass": 0.06}, "perturbations": [pull("back", 3.0, 2.5)]},
        {"object": {"shape": "cylinder", "mass": 0.05}, "perturbations": [pull("front", 2.0, 1.0)]},
        {"object": {"shape": "cube", "mass": 0.05}, "perturbations": [twist]},
    ]})  # fmt: skip


def _state_and_parent(pid: int) -> tuple[str, int] | None:
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return None  # gone
    return fields[0], int(fields[1])


def live(pids: set[int]) -> set[int]:
    return {p for p in pids if (s := _state_and_parent(p)) is not None and s[0] != "Z"}


def descendants() -> set[int]:
    """Live processes below this one."""
    children: dict[int, list[int]] = {}
    for pid in live({int(d.name) for d in Path("/proc").glob("[0-9]*")}):
        if (s := _state_and_parent(pid)) is not None:
            children.setdefault(s[1], []).append(pid)
    found, stack = set(), [os.getpid()]
    while stack:
        for c in children.get(stack.pop(), []):
            found.add(c)
            stack.append(c)
    return found


def wait_gone(pids: set[int], timeout_s: float = 20.0) -> set[int]:
    """The ``pids`` still alive after up to ``timeout_s`` (orphans adopted elsewhere count)."""
    deadline = time.monotonic() + timeout_s
    while (alive := live(pids)) and time.monotonic() < deadline:
        time.sleep(0.2)
    return alive


@pytest.fixture
def ray_cleanup() -> Iterator[None]:
    yield
    if "ray" in sys.modules:
        import ray

        if ray.is_initialized():
            ray.shutdown()


def getpid_of(_: object) -> int:
    return os.getpid()


def test_process_pool_keeps_job_order_and_counts_progress() -> None:
    calls: list[tuple[int, int]] = []
    assert ProcessExecutor(2).map(json.dumps, [3, [1], "x"], lambda d, n: calls.append((d, n))) == [
        "3", "[1]", '"x"'
    ]  # fmt: skip
    assert calls == [(1, 3), (2, 3), (3, 3)]
    assert set(ProcessExecutor(1).map(getpid_of, [0, 1])) == {os.getpid()}  # serial: in process
    assert os.getpid() not in ProcessExecutor(2).map(getpid_of, [0, 1])
    with pytest.raises(ValueError):
        ProcessExecutor(2).map(int, ["1", "x"])
    assert ProcessExecutor(2).map(int, []) == []


@needs_ray
@pytest.mark.usefixtures("ray_cleanup")
def test_ray_gives_the_process_pools_results_and_shuts_down_its_instance() -> None:
    model = GaussianDirectionClassifier.load(ROOT / "docs" / "results" / "model.json")
    sc = small_scenario()
    by_pool = run_scenario(sc, model, executor=ProcessExecutor(2))
    ray_pids: set[int] = set()
    calls: list[tuple[int, int]] = []

    nodes: list[str] = []

    def progress(done: int, total: int) -> None:
        import ray  # imported by the executor first, which keeps a local instance on loopback

        calls.append((done, total))
        ray_pids.update(descendants())  # Ray's processes, seen while its instance runs
        nodes.extend(n["NodeManagerAddress"] for n in ray.nodes())

    by_ray = run_scenario(sc, model, executor=RayExecutor(workers=2), progress=progress)
    assert [r.to_json() for r in by_ray] == [r.to_json() for r in by_pool]
    assert [r.trial for r in by_ray] == [0, 1, 2]
    assert [r.released for r in by_ray] == [True, False, False]  # the comparison covers both
    assert calls == [(1, 3), (2, 3), (3, 3)]
    assert set(nodes) == {"127.0.0.1"}
    import ray

    assert not ray.is_initialized()
    assert len(ray_pids) >= 3  # gcs_server, raylet, workers
    assert not wait_gone(ray_pids), "Ray left processes behind"


HEAD = """
import sys, ray
ctx = ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
print(ctx.address_info["address"], flush=True)
sys.stdin.read()
ray.shutdown()
"""


@needs_ray
@pytest.mark.usefixtures("ray_cleanup")
def test_ray_joins_a_running_instance_and_leaves_it_running(monkeypatch) -> None:
    # The head on loopback, as a local instance is, and with Ray's token authentication, which
    # a driver given an address uses only when told to (the token is in ~/.ray).
    for name, value in (("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0"), ("RAY_AUTH_MODE", "token")):
        monkeypatch.setenv(name, value)
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0"}
    head = subprocess.Popen([sys.executable, "-c", HEAD], env=env, text=True,
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE)  # fmt: skip
    try:
        address = head.stdout.readline().strip()  # type: ignore[union-attr]
        assert address.startswith("127.0.0.1:"), address
        ex = RayExecutor(address=address)
        assert ex.map(json.dumps, [2, 1]) == ["2", "1"]
        # Disconnected, the instance runs on: the next map reaches it and gets the job's error.
        with pytest.raises(ValueError):
            ex.map(int, ["1", "x"])
        assert head.poll() is None
        head_pids = descendants()
    finally:
        try:
            head.communicate("", timeout=60)  # the head shuts its own instance down
        except subprocess.TimeoutExpired:
            head.kill()
            raise
    assert head.returncode == 0
    assert not wait_gone(head_pids), "Ray left processes behind"


def test_missing_ray_is_a_clear_error(monkeypatch, capsys, tmp_path: Path) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # as if not installed
    with pytest.raises(BackendError, match=r"pip install 'letgo\[ray\]'"):
        RayExecutor()
    scenario = ROOT / "scenarios" / "example.yaml"
    assert main(["simulate", str(scenario), "--out", str(tmp_path), "--backend", "ray"]) == 2
    assert "pip install 'letgo[ray]'" in capsys.readouterr().err
    assert not (tmp_path / "results.jsonl").exists()
    with pytest.raises(BackendError, match="--backend ray"):
        make_executor("process", ray_address="auto")
