"""``autosketch serve``: the co-drawing web app on this machine."""

from __future__ import annotations

import errno
import socket
from typing import Any

import typer

from autosketch.cli.app import BACKEND_FLAGS, app, reports_errors, with_flags
from autosketch.cli.options import with_options
from autosketch.errors import AutosketchError, BackendUnavailableError, InputError
from autosketch.pipeline.options import BACKEND, BACKEND_OPTION

# Hosts that only this machine can reach; any other is warned about (the app has no login).
LOCAL_HOSTS = ("127.0.0.1", "localhost", "::1")


@app.command()
@reports_errors
@with_options(BACKEND, BACKEND_OPTION)
def serve(
    host: str = typer.Option("127.0.0.1", "--host", help="Address to bind (default: this machine only)."),
    port: int = typer.Option(8000, "--port", help="TCP port."),
    preset_name: str = typer.Option("fast", "--preset", help="paper, default or fast (interactive)."),
    workers: int = typer.Option(1, "--workers", help="Worker processes (jobs run at once)."),
    threads: int = typer.Option(1, "--threads", help="torch CPU threads of each worker (see docs/web.md)."),
    queue: int = typer.Option(8, "--queue", help="Jobs that may wait; one more is refused (HTTP 429)."),
    allow_host: list[str] | None = typer.Option(
        None, "--allow-host", help="Another name this server answers to (its network name); repeatable."
    ),
    warm_up: bool = typer.Option(
        True, "--warm-up/--no-warm-up", help="Each worker completes a tiny sketch before its first job."
    ),
    options: dict[str, Any] | None = None,
) -> None:
    """Serve the drawing page and the job API (docs at /docs); Ctrl-C stops it."""
    from autosketch.limits import check_range

    try:
        import uvicorn

        from autosketch.web.app import create_app
        from autosketch.web.settings import ServerSettings
    except ImportError as exc:
        raise BackendUnavailableError(
            f"autosketch serve needs the web extra: pip install -e '.[web]' ({exc})"
        ) from None
    check_range("--port", port, 1, 65535)
    given = dict(options or {})
    names = {name: given.pop(name) for name in ("guide", "critic", "loss")}
    settings = ServerSettings(host=host, allowed_hosts=tuple(allow_host or ()), preset=preset_name, **names,
                              options=given, workers=workers, threads=threads, queue=queue, warm_up=warm_up)  # fmt: skip
    try:
        application = create_app(settings)
    except AutosketchError as exc:
        raise type(exc)(with_flags(str(exc), BACKEND_FLAGS)) from exc
    listening = listen(host, port)  # before any worker starts: a port in use is one line
    if host not in LOCAL_HOSTS:
        typer.echo(f"warning: serving on {host}: anyone who can reach it can use this server (no login)", err=True)
    typer.echo(f"autosketch serve: http://{host}:{port}/ (API docs at /docs)")
    server = _uvicorn_server()(uvicorn.Config(application, log_level="warning"))
    with listening:
        server.run(sockets=[listening])
    if server.stopped_by is not None:
        # Stopped by a signal: end with a shell's code for it, 128 + its number (130 for
        # Ctrl-C, as cli.app.run's EXIT_INTERRUPTED). Uvicorn's own re-raise of the signal
        # after shutting down goes to asyncio's handler, which lets it pass when the
        # server's task has already finished: the exit code was 0 or 130 by timing.
        raise typer.Exit(128 + server.stopped_by)


def _uvicorn_server() -> type:
    """uvicorn's Server, remembering the signal that stopped it (imported with the web extra)."""
    import uvicorn

    class Server(uvicorn.Server):
        stopped_by: int | None = None

        def handle_exit(self, sig: int, frame: Any) -> None:
            self.stopped_by = sig
            super().handle_exit(sig, frame)

    return Server


def listen(host: str, port: int) -> socket.socket:
    """A socket bound to ``host``:``port`` and listening (as uvicorn would bind it).

    Raises:
        InputError: the port is in use, the address is not this machine's, or the name does not resolve.
    """
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    try:
        return socket.create_server((host, port), family=family)
    except OSError as exc:
        reason = exc.strerror or str(exc)
        hint = "stop the other server or pick another --port" if exc.errno == errno.EADDRINUSE else "check --host"
        raise InputError(f"cannot listen on {host}:{port}: {reason.lower()}; {hint}") from None
