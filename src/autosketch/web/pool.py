"""``WorkerPool``: worker processes, a bounded queue of waiting jobs, a supervisor thread each.

A supervisor sends its worker one job at a time and records the job's events. It stops
a job that is cancelled or runs past the time limit by asking the worker (a shared
event the job checks at every progress event), and kills the worker if it has not
stopped within ``STOP_GRACE_S``. A worker that dies fails its job with a message and is
started again; the server keeps serving. Each supervisor alone starts and ends its worker:
closing the pool asks every running job to stop, and each supervisor then closes its
worker's pipe (the worker returns) and kills only one that has not ended within
``STOP_GRACE_S``.
"""

from __future__ import annotations

import dataclasses
import multiprocessing
import signal
import threading
import time
from collections import deque
from multiprocessing.connection import Connection
from typing import Any

from autosketch.errors import one_line
from autosketch.web.board import Job
from autosketch.web.settings import ServerSettings
from autosketch.web.worker import serve_jobs

# How often a supervisor looks at its job's cancel flag and deadline while waiting for an
# event: at most this much delay on a cancel, a negligible cost for one thread.
POLL_S = 0.05
# A job asked to stop checks at its next progress event (every stage-1 step, ~15 ms;
# a stage-2 round, ~0.3 s); one that has not stopped in 5 s is stuck and its worker killed.
STOP_GRACE_S = 5.0
# A new worker imports torch and warms up in ~5 s alone here; 120 s allows a machine
# busy with other jobs before the start counts as failed.
START_SECONDS = 120.0
# Closing waits for a supervisor to stop its job (up to STOP_GRACE_S) and then to end its
# worker (up to STOP_GRACE_S again); a daemon thread still running after that is left.
CLOSE_WAIT_S = 2 * STOP_GRACE_S


class QueueFull(Exception):
    """Every worker is busy and the queue holds as many jobs as it may."""


class WorkerPool:
    """``settings.workers`` worker processes and up to ``settings.queue`` waiting jobs."""

    def __init__(self, settings: ServerSettings) -> None:
        self.settings = settings
        self._waiting: deque[Job] = deque()
        self._idle = 0
        self._closing = False
        self._cond = threading.Condition()
        self._slots = [_Slot(self, n) for n in range(settings.workers)]

    def start(self) -> None:
        """Start the supervisor threads (each starts its worker process, then takes jobs)."""
        for slot in self._slots:
            slot.thread.start()

    def submit(self, job: Job) -> None:
        """Queue ``job``.

        Raises:
            QueueFull: no worker is idle and the queue is full.
        """
        with self._cond:
            if self._closing or len(self._waiting) >= self.settings.queue + self._idle:
                raise QueueFull(
                    f"the server is busy: {self.settings.workers} jobs running and {len(self._waiting)} waiting; "
                    "try again in a few seconds"
                )
            self._waiting.append(job)
            job.add("queued", {"position": len(self._waiting)})
            self._cond.notify()

    def cancel(self, job: Job) -> None:
        """Stop ``job``: a waiting one at once, a running one at its next event."""
        with self._cond:
            job.cancel_requested = True
            if job in self._waiting:
                self._waiting.remove(job)
                job.add("cancelled", {})

    def health(self) -> dict[str, Any]:
        """Workers ready and busy, jobs waiting, the workers' process ids."""
        with self._cond:
            waiting = len(self._waiting)
        return {
            "workers": len(self._slots),
            "ready": sum(slot.ready for slot in self._slots),
            "running": sum(slot.job is not None for slot in self._slots),
            "waiting": waiting,
            "queue": self.settings.queue,
            "worker_pids": [slot.pid for slot in self._slots if slot.pid is not None],
        }

    def close(self) -> None:
        """Stop taking jobs, ask the running ones to stop, and wait for the supervisors to end
        their workers (a stuck one is killed after ``STOP_GRACE_S``)."""
        with self._cond:
            self._closing = True
            self._cond.notify_all()
        for slot in self._slots:
            slot.thread.join(timeout=CLOSE_WAIT_S)

    def _take(self) -> Job | None:
        """The next waiting job, or None once the pool closes."""
        with self._cond:
            self._idle += 1
            while not self._waiting and not self._closing:
                self._cond.wait()
            self._idle -= 1
            return None if self._closing else self._waiting.popleft()


class _Slot:
    """One worker process and the thread that supervises it."""

    def __init__(self, pool: WorkerPool, number: int) -> None:
        self.pool = pool
        self.context = multiprocessing.get_context("spawn")  # no fork of a threaded server
        self.stop = self.context.RawValue("b", 0)  # 1: the running job should stop (shared memory, no lock)
        self.process: Any = None
        self.conn: Connection | None = None
        self.ready = False
        self.job: Job | None = None
        self.start_error = ""
        self.thread = threading.Thread(target=self._supervise, name=f"autosketch-worker-{number}", daemon=True)

    @property
    def pid(self) -> int | None:
        process = self.process  # read once: the supervisor may replace it meanwhile
        return process.pid if process is not None and process.is_alive() else None

    def _supervise(self) -> None:
        try:
            while not self.pool._closing:
                if not self.ready:
                    self._start()
                job = self.pool._take()
                if job is None:
                    return
                if not self.ready:
                    job.add("error", {"message": f"no worker process could start ({self.start_error}); try again"})
                    continue
                self.job = job
                try:
                    self._run(job)
                finally:
                    self.job = None
        finally:
            self.end()

    def _start(self) -> None:
        """Start a worker process and wait until it is warm (``ready``) or has failed."""
        self.kill()
        ours, theirs = self.context.Pipe()
        settings = dataclasses.asdict(self.pool.settings)
        self.process = self.context.Process(target=serve_jobs, args=(theirs, self.stop, settings), daemon=True)
        try:
            self.process.start()
        except (OSError, RuntimeError) as exc:  # no processes left, or an unguarded __main__
            self.start_error = f"the worker process could not start: {one_line(exc)}"
            self.process = None
            return
        finally:
            theirs.close()
        self.conn = ours
        deadline = time.monotonic() + START_SECONDS
        while time.monotonic() < deadline and self.process.is_alive() and not self.pool._closing:
            try:
                if ours.poll(POLL_S):
                    kind, _ = ours.recv()
                    self.ready = kind == "ready"
                    return
            except (EOFError, OSError):
                break
        if self.pool._closing:
            return  # ``end`` lets it finish warming up, then closes it
        self.start_error = f"the worker {_ended(self.process)} before it was ready"
        self.kill()

    def _run(self, job: Job) -> None:
        assert self.conn is not None and self.process is not None  # _start made them
        if job.cancel_requested:
            job.add("cancelled", {})
            return
        job.add("started", {"worker": self.process.pid})
        self.conn.send(job.spec)
        deadline = time.monotonic() + self.pool.settings.job_seconds
        asked_at: float | None = None
        while True:
            now = time.monotonic()
            if asked_at is None and (job.cancel_requested or self.pool._closing or now > deadline):
                self.stop.value = 1
                asked_at = now
            if asked_at is not None and now - asked_at > STOP_GRACE_S:
                self.kill()
                return self._stopped(job)
            try:
                if not self.conn.poll(POLL_S):
                    continue
                kind, data = self.conn.recv()
            except (EOFError, OSError):
                ended = _ended(self.process) if self.process is not None else "was stopped with the server"
                self.kill()
                job.add("error", {"message": f"the worker process {ended} during the job; try again"})
                return
            if kind == "cancelled":
                return self._stopped(job)
            if kind == "animation":
                job.animation = data["gif"]
                continue
            job.add(kind, data)
            if kind in ("done", "error"):
                return

    def _stopped(self, job: Job) -> None:
        if job.cancel_requested:
            job.add("cancelled", {})
        elif self.pool._closing:
            job.add("error", {"message": "the server stopped during the job"})
        else:
            limit = self.pool.settings.job_seconds
            job.add("error", {"message": f"the job ran past this server's time limit of {limit:g} s"})

    def end(self) -> None:
        """End the worker process the way it ends by itself: close its pipe (it returns once
        its job, if any, has stopped), then kill it if it has not ended within ``STOP_GRACE_S``."""
        if self.conn is not None:
            self.conn.close()
            self.conn = None
        if self.process is not None:
            self.process.join(timeout=STOP_GRACE_S)
        self.kill()

    def kill(self) -> None:
        """End the worker process (if any); the next job starts a new one."""
        self.ready = False
        if self.process is not None:
            if self.process.is_alive():
                self.process.kill()
            self.process.join(timeout=STOP_GRACE_S)
        if self.conn is not None:
            self.conn.close()
        self.process, self.conn = None, None


def _ended(process: Any) -> str:
    """How a worker process ended, in words ("was killed by signal 9", "exited with code 1")."""
    process.join(timeout=POLL_S)
    code = process.exitcode
    if code is None:
        return "stopped answering"
    if code < 0:
        try:
            name = signal.Signals(-code).name
        except ValueError:
            name = str(-code)
        return f"was killed by {name}"
    return f"exited with code {code}"
