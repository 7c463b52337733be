"""Where a campaign's trials run: one small interface, a local process pool by default and Ray
for campaigns that outgrow one machine (``pip install 'letgo[ray]'``).

Every job carries its own seed, so a backend decides only where and in which order the jobs
run, never what they return: results come back in job order and are identical by seed.
"""

from __future__ import annotations

import importlib.util
import os
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from contextlib import contextmanager
from dataclasses import dataclass
from types import ModuleType
from typing import Any, Literal, Protocol, TypeVar

J = TypeVar("J")
R = TypeVar("R")
Progress = Callable[[int, int], None]
"""``progress(done, total)``, called as each result arrives."""
Backend = Literal["process", "ray"]
BACKENDS: tuple[Backend, ...] = ("process", "ray")


class BackendError(RuntimeError):
    """A backend that cannot run here (Ray not installed) or a contradictory choice."""


class Executor(Protocol):
    def map(
        self, fn: Callable[[J], R], jobs: Sequence[J], progress: Progress | None = None
    ) -> list[R]:
        """``[fn(j) for j in jobs]``, in job order. ``fn`` and the jobs must pickle (a module
        level function, a builtin, a partial of one): they travel to other processes."""
        ...


def _in_job_order(
    arrivals: Iterable[tuple[int, R]], total: int, progress: Progress | None
) -> list[R]:
    out: list[Any] = [None] * total
    for done, (i, r) in enumerate(arrivals, 1):
        out[i] = r
        if progress is not None:
            progress(done, total)
    return out


@dataclass(frozen=True)
class ProcessExecutor:
    """A local process pool of ``workers`` processes (default: one per core, at most one per
    job); ``workers=1`` runs in this process, with no pool to start and plain tracebacks."""

    workers: int | None = None

    def map(
        self, fn: Callable[[J], R], jobs: Sequence[J], progress: Progress | None = None
    ) -> list[R]:
        n = self.workers or max(1, min(len(jobs), os.cpu_count() or 1))
        if n == 1:
            return _in_job_order(((i, fn(j)) for i, j in enumerate(jobs)), len(jobs), progress)
        with ProcessPoolExecutor(n) as pool:
            futures = {pool.submit(fn, j): i for i, j in enumerate(jobs)}
            try:
                arrivals = ((futures[f], f.result()) for f in as_completed(futures))
                return _in_job_order(arrivals, len(jobs), progress)
            except BaseException:
                pool.shutdown(cancel_futures=True)  # a failed campaign stops, not runs on
                raise


RAY_MISSING = "the ray backend needs Ray: pip install 'letgo[ray]'"


@dataclass(frozen=True)
class RayExecutor:
    """One Ray task per job. With ``address`` (``"auto"``, ``"HOST:6379"``)
    it joins that cluster and leaves it running; without, it starts a local instance of
    ``workers`` CPUs (default: all) on the loopback interface and shuts it down after the map.
    Inside a Ray session someone else started (``ray.init`` already called) it uses that one."""

    address: str | None = None
    workers: int | None = None

    def __post_init__(self) -> None:
        # Checked here, not at the first map: a command fails before its minutes of work.
        if importlib.util.find_spec("ray") is None:
            raise BackendError(RAY_MISSING)

    def map(
        self, fn: Callable[[J], R], jobs: Sequence[J], progress: Progress | None = None
    ) -> list[R]:
        if not jobs:
            return []
        with _ray_session(self.address, self.workers) as ray:
            task = ray.remote(_apply)
            refs = [task.remote(fn, j) for j in jobs]
            index = {ref: i for i, ref in enumerate(refs)}
            pending = list(refs)

            def arrivals() -> Iterator[tuple[int, R]]:
                nonlocal pending
                while pending:
                    ready, pending = ray.wait(pending, num_returns=1)
                    for ref in ready:
                        yield index[ref], ray.get(ref)

            try:
                return _in_job_order(arrivals(), len(jobs), progress)
            except BaseException:
                for ref in pending:  # on a shared cluster, a failed campaign frees its CPUs
                    ray.cancel(ref)
                raise


def _apply(fn: Callable[[J], R], job: J) -> R:
    """The one Ray task: ``ray.remote`` takes only Python functions, a pool any picklable
    callable (a builtin, a ``functools.partial``); through this the two accept the same."""
    return fn(job)


@contextmanager
def _ray_session(address: str | None, workers: int | None) -> Iterator[ModuleType]:
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")  # no usage reports sent anywhere
    if address is None:
        # Ray otherwise serves a local instance on the host's address and all interfaces; off
        # Windows and macOS this switch (read when ray is imported) keeps it on 127.0.0.1.
        os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")
    try:
        import ray
    except ImportError as exc:
        raise BackendError(RAY_MISSING) from exc
    if ray.is_initialized():
        yield ray
        return
    if address is None:
        ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
    else:
        ray.init(address=address, log_to_driver=False)
    try:
        yield ray
    finally:
        ray.shutdown()  # stops a local instance; only disconnects from a cluster


def make_executor(
    backend: Backend = "process", workers: int | None = None, ray_address: str | None = None
) -> Executor:
    """The executor of the command line's ``--backend``, ``--workers``, ``--ray-address``."""
    if backend == "ray":
        return RayExecutor(ray_address, workers)
    if backend != "process":
        raise BackendError(f"unknown backend {backend!r}; expected one of {BACKENDS}")
    if ray_address is not None:
        raise BackendError("a Ray address needs the ray backend (--backend ray)")
    return ProcessExecutor(workers)


def map_trials(
    fn: Callable[[J], R],
    jobs: Sequence[J],
    executor: Executor | None = None,
    progress: Progress | None = None,
) -> list[R]:
    """``[fn(j) for j in jobs]`` on ``executor`` (default: a local process pool), in job order."""
    return (executor or ProcessExecutor()).map(fn, jobs, progress)
