"""The Ray executor: each payload a Ray task declaring ``num_cpus``/``num_gpus``, on a local Ray or a cluster.

With no address it starts a local Ray on this machine (``jobs × cpus_per_task`` CPUs when
``jobs`` is given) and stops it at the end; with an address ("auto", "ray://head:10001")
it joins that cluster and leaves it running. A Ray already started in this process
(``ray.init`` by the caller) is used as it is. Payloads travel to the workers pickled,
so workers need the package installed, not the driver's files. A task whose worker died
is retried once by Ray (``max_retries``), then given ``Lost``.
"""

from __future__ import annotations

import os
from collections import deque
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from autosketch.errors import BackendUnavailableError, InputError
from autosketch.executor.base import RETRIES, Lost, WorkerSetup

# Tasks in flight per task slot of the cluster when ``jobs`` is not given: one running,
# one queued, so a slot never idles while the driver handles a result.
QUEUED_PER_SLOT = 2
# The set-ups already run in this worker process (Ray reuses its workers across tasks).
_DONE_SETUPS: set[WorkerSetup] = set()


def _import_ray():
    """The ``ray`` module, usage statistics off (it would try to reach the network)."""
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    try:
        import ray
    except ImportError as exc:
        raise BackendUnavailableError(
            "the ray executor needs Ray: pip install 'autosketch[cluster]' (or pip install ray)"
        ) from exc
    return ray


def _call(fn: Callable[[Any], Any], setup: WorkerSetup | None, payload: Any) -> Any:
    """The body of every Ray task: the worker's set-up once, then ``fn(payload)``."""
    if setup is not None and setup not in _DONE_SETUPS:
        setup.function(*setup.args)
        _DONE_SETUPS.add(setup)
    return fn(payload)


class RayExecutor:
    """Ray tasks of ``cpus`` CPUs (the torch threads) and ``gpus`` GPUs each; at most ``jobs`` in flight."""

    name = "ray"

    def __init__(self, address: str | None = None, jobs: int | None = None, cpus: int = 1, gpus: float = 0.0) -> None:
        self.address = address
        self.jobs = jobs
        self.threads = cpus
        self.gpus = gpus
        self.ray = _import_ray()

    def run(
        self, fn: Callable[[Any], Any], payloads: Sequence[Any], setup: WorkerSetup | None = None
    ) -> Iterator[tuple[int, Any]]:
        """See ``Executor.run``."""
        if not payloads:
            return
        ray = self.ray
        started_here = not ray.is_initialized()
        if started_here:
            self._start()
        running: dict[Any, int] = {}
        try:
            task = ray.remote(num_cpus=self.threads, num_gpus=self.gpus, max_retries=RETRIES)(_call)
            window = self.jobs or self._slots() * QUEUED_PER_SLOT
            waiting = deque(range(len(payloads)))
            while waiting or running:
                while waiting and len(running) < window:
                    index = waiting.popleft()
                    running[task.remote(fn, setup, payloads[index])] = index
                done, _ = ray.wait(list(running), num_returns=1)
                index = running.pop(done[0])
                try:
                    result = ray.get(done[0])
                except ray.exceptions.RayError as exc:
                    result = Lost.of(exc)
                yield index, result
        except BaseException:  # Ctrl-C or the caller closing the generator: stop every task of ours
            for ref in running:
                ray.cancel(ref, force=True)
            raise
        finally:
            if started_here:
                ray.shutdown()

    def _start(self) -> None:
        """Join the cluster at ``address``, or start a local Ray sized for ``jobs`` tasks."""
        num_cpus = self.jobs * self.threads if self.address is None and self.jobs else None
        try:
            self.ray.init(
                address=self.address,
                num_cpus=num_cpus,
                include_dashboard=False,
                log_to_driver=False,
                logging_level="ERROR",
            )
        except (ConnectionError, ValueError, RuntimeError) as exc:
            raise InputError(f"cannot start or join Ray at {self.address or 'this machine'}: {exc}") from exc

    def _slots(self) -> int:
        """How many of our tasks the cluster runs at once (its CPUs and GPUs over each task's)."""
        resources = self.ray.cluster_resources()
        slots = resources.get("CPU", 1) // self.threads
        if self.gpus:
            slots = min(slots, resources.get("GPU", 0) // self.gpus)
        if slots < 1:
            raise InputError(
                f"the Ray cluster has {resources.get('CPU', 0):g} CPUs and {resources.get('GPU', 0):g} GPUs; "
                f"a task needs {self.threads} CPUs and {self.gpus:g} GPUs"
            )
        return int(slots)
