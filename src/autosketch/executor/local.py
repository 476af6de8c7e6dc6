"""The local executor: a ``ProcessPoolExecutor`` of ``spawn``ed worker processes on this machine.

At most ``jobs`` tasks run at once, and as many more wait in the pool's queue, so a
long run keeps little in memory and a stop cancels little. A worker that dies breaks
the pool and fails every task in it: each of those is started again alone in a fresh
worker (``RETRIES`` times), so only a task that kills its worker itself becomes ``Lost``.
Workers start with ``OMP_NUM_THREADS`` set to their threads, as Ray's tasks do, and
never outlive the driver: on Linux each asks the kernel for SIGTERM when the driver dies
(``die_with_parent``), however it dies (SIGTERM, SIGKILL, a crash), so a worker is never
left blocked on a pipe nobody reads; SIGTERM lets a worker stop its stage-2 sandbox too.
"""

from __future__ import annotations

import concurrent.futures as futures
import contextlib
import ctypes
import multiprocessing
import os
import signal
import sys
from collections import deque
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from autosketch.executor.base import RETRIES, Lost, WorkerSetup

# Tasks handed to the pool per worker process: one running and one waiting, so a worker
# never idles while the driver handles a result.
QUEUED_PER_JOB = 2
# The variable OpenMP, and OpenBLAS when its own is unset, take their thread count from.
THREADS_VARIABLE = "OMP_NUM_THREADS"
# prctl(2) option: the signal this process gets when its parent exits (linux/prctl.h).
PR_SET_PDEATHSIG = 1


def default_threads(jobs: int) -> int:
    """CPU threads per worker: the machine's cores shared among the workers."""
    return max(1, (os.cpu_count() or 1) // jobs)


class LocalExecutor:
    """``jobs`` worker processes, each with ``threads`` CPU threads (default: ``default_threads``)."""

    name = "local"

    def __init__(self, jobs: int = 1, threads: int | None = None) -> None:
        self.jobs = jobs
        self.threads = threads or default_threads(jobs)

    def run(
        self, fn: Callable[[Any], Any], payloads: Sequence[Any], setup: WorkerSetup | None = None
    ) -> Iterator[tuple[int, Any]]:
        """See ``Executor.run``."""
        waiting = deque(range(len(payloads)))
        with _workers_env(self.threads):
            while waiting:
                taken_down: list[int] = []
                with self._pool(self.jobs, setup) as pool:
                    yield from _drain(pool, fn, payloads, waiting, self.jobs * QUEUED_PER_JOB, taken_down)
                for index in taken_down:
                    yield index, self._alone(fn, payloads[index], setup)

    def _pool(self, workers: int, setup: WorkerSetup | None) -> futures.ProcessPoolExecutor:
        context = multiprocessing.get_context("spawn")
        return futures.ProcessPoolExecutor(
            workers, mp_context=context, initializer=_start_worker, initargs=(os.getpid(), setup)
        )

    def _alone(self, fn: Callable[[Any], Any], payload: Any, setup: WorkerSetup | None) -> Any:
        """``fn(payload)`` in a fresh pool of one worker, up to ``RETRIES`` times while the worker dies."""
        for _ in range(RETRIES):
            with self._pool(1, setup) as pool:
                outcome = _outcome(pool.submit(fn, payload))
            if not isinstance(outcome, futures.process.BrokenProcessPool):
                return outcome
        return Lost.of(outcome)


def _start_worker(driver: int, setup: WorkerSetup | None) -> None:
    """A worker's first act: end with the ``driver`` process, then run the caller's set-up."""
    die_with_parent(driver)
    if setup is not None:
        setup.function(*setup.args)


def die_with_parent(parent: int) -> None:
    """Have this process get SIGTERM when its parent, ``parent``, exits (Linux; elsewhere nothing).

    A parent already gone (this process was re-parented before the request) ends it now.
    """
    if not sys.platform.startswith("linux"):
        return
    libc = ctypes.CDLL(None, use_errno=True)
    if libc.prctl(PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0) != 0:
        error = ctypes.get_errno()
        raise OSError(error, f"prctl(PR_SET_PDEATHSIG): {os.strerror(error)}")
    if os.getppid() != parent:
        os.kill(os.getpid(), signal.SIGTERM)


@contextlib.contextmanager
def _workers_env(threads: int) -> Iterator[None]:
    """``OMP_NUM_THREADS=threads`` for the workers started meanwhile (inherited at their start),
    unless the user set it: as Ray does for its tasks, so numpy's BLAS and OpenMP code do not
    run every core in every worker. This process's libraries read it at their start, long gone."""
    if THREADS_VARIABLE in os.environ:
        yield
        return
    os.environ[THREADS_VARIABLE] = str(threads)
    try:
        yield
    finally:
        os.environ.pop(THREADS_VARIABLE, None)


def _outcome(future: futures.Future) -> Any:
    """The future's result; its ``BrokenProcessPool`` as it is; ``Lost`` for any other failure."""
    try:
        return future.result()
    except futures.process.BrokenProcessPool as exc:
        return exc
    except Exception as exc:  # noqa: BLE001 - e.g. a result that cannot be pickled
        return Lost.of(exc)


def _drain(
    pool: futures.ProcessPoolExecutor,
    fn: Callable[[Any], Any],
    payloads: Sequence[Any],
    waiting: deque[int],
    window: int,
    taken_down: list[int],
) -> Iterator[tuple[int, Any]]:
    """Feed ``pool`` from ``waiting`` until it is empty, or the pool breaks (its tasks go to ``taken_down``)."""
    running: dict[futures.Future, int] = {}
    try:
        while waiting or running:
            while waiting and len(running) < window:
                index = waiting.popleft()
                running[pool.submit(fn, payloads[index])] = index
            done, _ = futures.wait(running, return_when=futures.FIRST_COMPLETED)
            broken = False
            for future in done:
                outcome = _outcome(future)
                if isinstance(outcome, futures.process.BrokenProcessPool):
                    broken = True
                    continue
                yield running.pop(future), outcome
            if broken:  # a broken pool fails all the tasks it holds
                taken_down += sorted(running.values())
                return
    except BaseException:  # Ctrl-C or the caller closing the generator: cancel what has not started
        pool.shutdown(wait=False, cancel_futures=True)
        raise
