"""What every executor has: the ``Executor`` protocol, ``Lost`` tasks, worker set-up, choosing one."""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from autosketch.errors import InputError

# The executors by name, the default first.
EXECUTORS = ("local", "ray")
# How many more times a task is started when its worker died under it.
RETRIES = 1


@dataclass(frozen=True)
class Lost:
    """What a task gives instead of its result when its worker died or its result could not come back."""

    message: str

    @classmethod
    def of(cls, exc: BaseException) -> Lost:
        return cls(" ".join(f"the worker process died or failed ({type(exc).__name__}: {exc})".split()))


@dataclass(frozen=True)
class WorkerSetup:
    """``function(*args)``, run once in each worker process before its first task."""

    function: Callable[..., Any]
    args: tuple[Any, ...] = ()


class Executor(Protocol):
    """Runs tasks on worker processes.

    Attributes:
        name: "local" or "ray".
        threads: the CPU threads each task may use (torch's), for ``WorkerSetup`` to set.
    """

    name: str
    threads: int

    def run(
        self, fn: Callable[[Any], Any], payloads: Sequence[Any], setup: WorkerSetup | None = None
    ) -> Iterator[tuple[int, Any]]:
        """``fn(payload)`` for each payload, yielded as ``(index, result or Lost)`` in the order they finish.

        Tasks not yet started are cancelled when the caller stops early (Ctrl-C, ``close``).
        """
        ...


def make_executor(
    name: str = "local",
    *,
    jobs: int | None = None,
    cpus_per_task: int | None = None,
    gpus_per_task: float = 0.0,
    address: str | None = None,
) -> Executor:
    """The named executor.

    Args:
        jobs: tasks at once (local: worker processes, default 1; ray: tasks in flight,
            default as many as the cluster's CPUs and GPUs hold).
        cpus_per_task: CPU threads of each task (local default: the cores shared among
            the jobs; ray default 1, the ``num_cpus`` each task declares).
        gpus_per_task: the ``num_gpus`` each Ray task declares (0: none).
        address: the Ray cluster to join ("auto", "ray://host:10001"); None starts a
            local Ray on this machine.

    Raises:
        InputError: an unknown name, a bad number, a Ray option for the local pool, or
            Ray not installed.
    """
    if name not in EXECUTORS:
        raise InputError(f"unknown executor {name!r}; choose one of: {', '.join(EXECUTORS)}")
    for value, what in ((jobs, "jobs"), (cpus_per_task, "cpus_per_task")):
        if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < 1):
            raise InputError(f"{what} must be a positive integer, got {value!r}")
    if isinstance(gpus_per_task, bool) or not isinstance(gpus_per_task, (int, float)) or not gpus_per_task >= 0:
        raise InputError(f"gpus_per_task must be a number >= 0, got {gpus_per_task!r}")
    if name == "local":
        if gpus_per_task or address is not None:
            raise InputError("gpus_per_task and the Ray address are for the ray executor (executor='ray')")
        from autosketch.executor.local import LocalExecutor

        return LocalExecutor(jobs or 1, cpus_per_task)
    from autosketch.executor.ray_cluster import RayExecutor

    return RayExecutor(address, jobs, cpus_per_task or 1, float(gpus_per_task))
