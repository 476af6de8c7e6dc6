"""A worker process: builds its engine once, warms up, then runs jobs one at a time on it.

Without the warm-up it is ready at once and its first job builds the engine.

It talks to its supervisor (``web.pool``) over a pipe: it sends ("ready", {}) once warm,
then each job's events; it receives job specs. A shared flag asks the running job to
stop. A job's own failure is its "error" event; the process keeps serving. The server
alone stops it, by closing the pipe: Ctrl-C in the terminal reaches every process of the
group, and the worker leaves it to the server (no traceback, nothing left half-done).
"""

from __future__ import annotations

import signal
from multiprocessing.connection import Connection
from typing import Any

from autosketch.errors import AutosketchError, one_line

# The warm-up job: the bundled example for a few steps (imports, first torch kernels,
# guide data and caches all loaded before the first user's Complete).
WARM_UP_ITERATIONS = 2


def serve_jobs(conn: Connection, stop: Any, settings: dict[str, Any]) -> None:
    """The process's main loop; ends when the pipe closes.

    Args:
        conn: the pipe to the supervisor.
        stop: a shared byte (``multiprocessing.RawValue``): 1 asks the running job to stop.
        settings: a ``ServerSettings``' fields.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        _serve(conn, stop, settings)
    except BrokenPipeError:
        return  # the supervisor closed its end: the server is stopping


def _serve(conn: Connection, stop: Any, settings: dict[str, Any]) -> None:
    """Build the engine, warm up, then run one job at a time on it until the pipe closes."""
    import torch

    from autosketch.backends import backend_configs
    from autosketch.pipeline import SketchPipeline, preset
    from autosketch.web.run_job import JobStopped, run_job
    from autosketch.web.settings import ServerSettings

    config = ServerSettings(**settings)
    torch.set_num_threads(config.threads)
    backends = backend_configs(config.guide, config.critic, config.loss, **config.backend_options())
    pipeline: SketchPipeline | None = None
    if config.warm_up:
        pipeline = SketchPipeline.from_configs(backends, preset(config.preset))
        _warm_up(pipeline)
    conn.send(("ready", {}))

    def send(kind: str, data: dict[str, Any]) -> None:
        conn.send((kind, data))

    while True:
        try:
            spec = conn.recv()
        except EOFError:
            return
        stop.value = 0
        try:
            if pipeline is None:  # no warm-up: the first job builds the engine
                pipeline = SketchPipeline.from_configs(backends, preset(config.preset))
            run_job(spec, config.preset, pipeline, send, lambda: bool(stop.value))
        except JobStopped:
            send("cancelled", {})
        except AutosketchError as exc:
            send("error", {"message": one_line(exc)})
        except BrokenPipeError:
            raise  # the supervisor is gone: no one to tell, the process ends
        except Exception as exc:  # a bug must fail its job, not the worker
            send("error", {"message": f"internal error ({type(exc).__name__}): {one_line(exc)}"})


def _warm_up(pipeline: Any) -> None:
    """The bundled example for a few steps on the worker's engine (a run of its own)."""
    from autosketch.examples import example_path, example_prompt
    from autosketch.svg import read_svg

    config = pipeline.config.with_overrides(iterations=WARM_UP_ITERATIONS)
    pipeline(read_svg(example_path()), example_prompt(), config=config)
