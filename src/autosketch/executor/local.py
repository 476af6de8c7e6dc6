"""The local executor: a ``ProcessPoolExecutor`` of ``spawn``ed worker processes on this machine.

At most ``jobs`` tasks run at once, and a few more wait in the pool's queue, so a long
run keeps little in memory and a stop cancels little. A worker that dies breaks the
pool: the tasks it took down are started once more in a fresh pool, then given ``Lost``.
"""

from __future__ import annotations

import concurrent.futures as futures
import multiprocessing
import os
from collections import Counter, deque
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from autosketch.executor.base import ATTEMPTS, Lost, WorkerSetup

# Tasks handed to the pool per worker process: one running and one waiting, so a worker
# never idles while the driver handles a result.
QUEUED_PER_JOB = 2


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
        tries: Counter[int] = Counter()
        context = multiprocessing.get_context("spawn")
        while waiting:
            initializer, initargs = (setup.function, setup.args) if setup is not None else (None, ())
            with futures.ProcessPoolExecutor(
                self.jobs, mp_context=context, initializer=initializer, initargs=initargs
            ) as pool:
                yield from self._drain(pool, fn, payloads, waiting, tries)

    def _drain(self, pool, fn, payloads, waiting: deque[int], tries: Counter[int]) -> Iterator[tuple[int, Any]]:
        """Feed ``pool`` from ``waiting`` until it is empty or the pool breaks (its tasks go back to ``waiting``)."""
        running: dict[futures.Future, int] = {}
        try:
            while waiting or running:
                while waiting and len(running) < self.jobs * QUEUED_PER_JOB:
                    index = waiting.popleft()
                    running[pool.submit(fn, payloads[index])] = index
                done, _ = futures.wait(running, return_when=futures.FIRST_COMPLETED)
                if any(isinstance(f.exception(), futures.process.BrokenProcessPool) for f in done):
                    done = set(running)  # a broken pool fails all its tasks: take them all back now
                    futures.wait(done)
                broken = []
                for future in done:
                    index = running.pop(future)
                    try:
                        result = future.result()
                    except futures.process.BrokenProcessPool as exc:
                        tries[index] += 1
                        if tries[index] < ATTEMPTS:
                            broken.append(index)
                            continue
                        result = Lost.of(exc)
                    except Exception as exc:  # noqa: BLE001 - e.g. a result that cannot be pickled
                        result = Lost.of(exc)
                    yield index, result
                if broken:
                    waiting.extendleft(sorted(broken, reverse=True))
                    return
        except BaseException:  # Ctrl-C or the caller closing the generator: cancel what has not started
            pool.shutdown(wait=False, cancel_futures=True)
            raise
