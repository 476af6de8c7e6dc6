"""``ServerSettings``: how ``autosketch serve`` runs, and the bounds it puts on each request."""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from typing import Any

from autosketch.errors import InputError
from autosketch.limits import check_range

# Largest request body (the drawing's SVG text and the options), in bytes. A drawing of
# MAX_INPUT_STROKES hand-drawn strokes of ~40 points is ~40 bytes a point, about 1.6 MB;
# 2 MB is that plus room, and a hundredth of what ``read_svg`` would read from a file.
MAX_BODY_BYTES = 2 * 1024 * 1024
# Stage-1 steps and strokes one job may ask for: 2.5x the fast preset's 80 steps and the
# paper's 512 strokes. 2000 fast steps are ~25 s on the 2-core reference machine, well
# inside JOB_SECONDS; more is a batch job (``autosketch complete``), not a co-drawing turn.
MAX_JOB_ITERATIONS = 2000
MAX_JOB_STROKES = 512
# A job's wall-clock limit: a default-preset run is ~9 s alone on 2 cores, so 120 s
# leaves room for a queue of CPU-sharing neighbours; past it the job fails with a message.
JOB_SECONDS = 120.0
# How long a finished job's result and events stay fetchable: long enough to accept,
# download or reconnect after a pause, short enough that a busy server's memory stays flat.
RESULT_SECONDS = 600.0
# Most finished jobs kept at once, the oldest forgotten first: each holds its result (at most
# about MAX_BODY_BYTES of SVG, its new strokes and report), so however fast jobs come and go
# the kept results stay within ~0.2 GB.
KEPT_JOBS = 64
# Stage-1 steps between preview frames: ~15 ms a fast step here, so ~13 frames a second,
# smooth in the browser and small next to the optimisation itself.
PREVIEW_EVERY = 5
# Most worker processes and queued jobs: each worker holds a warm pipeline (~0.5 GB).
MAX_WORKERS = 32
MAX_QUEUE = 1000
# torch CPU threads per worker. On the 2-core reference machine, busy with other work (load
# ~5), a warm fast run of the bundled example gave its first preview in 0.26-0.30 s and
# finished in 3.3 s with one thread, against 0.45-5.9 s and 7-46 s with two: stage 1's many
# small ops gain little from intra-op threads and lose much when a thread is descheduled.
# One thread a worker also leaves the other cores to the other workers and the server.
DEFAULT_THREADS = 1
MAX_THREADS = 256


@dataclass(frozen=True)
class ServerSettings:
    """The server's knobs (``autosketch serve``'s options).

    Attributes:
        host: the address the server is bound to; requests must name it, a local name
            (localhost, 127.0.0.1, ::1) or one of ``allowed_hosts`` in their Host header.
        allowed_hosts: other names this server answers to (its name on a network).
        preset: the completion preset every job starts from ("fast" is interactive).
        guide, critic, loss: the backends by name, as for ``autosketch complete``.
        options: the backends' options by name (``pipeline.options``' backend options,
            ``complete``'s flags: ``{"vlm": "openai:gpt-4o"}`` is ``--guide-vlm``); None: not given.
        workers: worker processes, each running one job at a time.
        threads: torch CPU threads of each worker.
        queue: jobs that may wait for a worker; one more is refused with 429.
        job_seconds: a job's wall-clock limit.
        result_seconds: how long a finished job stays fetchable.
        kept_jobs: most finished jobs kept at once (the oldest is forgotten first).
        warm_up: each worker completes a tiny sketch before taking jobs (the first
            user's preview then arrives as fast as the next one's).
    """

    host: str = "127.0.0.1"
    allowed_hosts: tuple[str, ...] = ()
    preset: str = "fast"
    guide: str = "auto"
    critic: str = "analytic"
    loss: str = "pixel"
    options: dict[str, Any] = field(default_factory=dict)
    workers: int = 1
    threads: int = DEFAULT_THREADS
    queue: int = 8
    job_seconds: float = JOB_SECONDS
    result_seconds: float = RESULT_SECONDS
    kept_jobs: int = KEPT_JOBS
    warm_up: bool = True

    def __post_init__(self) -> None:
        check_range("workers", self.workers, 1, MAX_WORKERS)
        check_range("threads", self.threads, 1, MAX_THREADS)
        check_range("queue", self.queue, 0, MAX_QUEUE)
        check_range("kept_jobs", self.kept_jobs, 1, sys.maxsize)
        for name in ("job_seconds", "result_seconds"):
            if not getattr(self, name) > 0:
                raise InputError(f"{name} must be a positive number of seconds, got {getattr(self, name)!r}")

    def backend_options(self) -> dict[str, Any]:
        """The backends' options that were given (``backends.backend_configs``'s keywords)."""
        return {name: value for name, value in self.options.items() if value is not None}
