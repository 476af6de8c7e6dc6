"""``autosketch serve``: the co-drawing web app on this machine."""

from __future__ import annotations

import errno
import socket

import typer

from autosketch.cli.app import BACKEND_FLAGS, app, reports_errors, with_flags
from autosketch.errors import AutosketchError, BackendUnavailableError, InputError

# Hosts that only this machine can reach; any other is warned about (the app has no login).
LOCAL_HOSTS = ("127.0.0.1", "localhost", "::1")


@app.command()
@reports_errors
def serve(
    host: str = typer.Option("127.0.0.1", "--host", help="Address to bind (default: this machine only)."),
    port: int = typer.Option(8000, "--port", help="TCP port."),
    preset_name: str = typer.Option("fast", "--preset", help="paper, default or fast (interactive)."),
    guide: str = typer.Option("auto", "--guide", help="Guide of every job: auto, doodle or clipart (offline), vlm..."),
    critic: str = typer.Option("analytic", "--critic", help="analytic (offline), openai:MODEL, gemini:MODEL or none."),
    guide_vlm: str | None = typer.Option(
        None, "--guide-vlm", help="The VLM that draws each job's guide: openai:MODEL or gemini:MODEL."
    ),
    guide_base_url: str | None = typer.Option(
        None, "--guide-base-url", help="OpenAI-compatible server for --guide-vlm (vLLM, Ollama, LM Studio)."
    ),
    guide_rounds: int | None = typer.Option(
        None, "--guide-rounds", help="Self-check rounds of --guide-vlm (1; 0: off)."
    ),
    workers: int = typer.Option(1, "--workers", help="Worker processes (jobs run at once)."),
    threads: int = typer.Option(1, "--threads", help="torch CPU threads of each worker (see docs/web.md)."),
    queue: int = typer.Option(8, "--queue", help="Jobs that may wait; one more is refused (HTTP 429)."),
    allow_host: list[str] | None = typer.Option(
        None, "--allow-host", help="Another name this server answers to (its network name); repeatable."
    ),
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
    settings = ServerSettings(host=host, allowed_hosts=tuple(allow_host or ()), preset=preset_name, guide=guide,
                              critic=critic, guide_vlm=guide_vlm, guide_base_url=guide_base_url,
                              guide_rounds=guide_rounds, workers=workers, threads=threads, queue=queue)  # fmt: skip
    try:
        application = create_app(settings)
    except AutosketchError as exc:
        raise type(exc)(with_flags(str(exc), BACKEND_FLAGS)) from exc
    listening = listen(host, port)  # before any worker starts: a port in use is one line
    if host not in LOCAL_HOSTS:
        typer.echo(f"warning: serving on {host}: anyone who can reach it can use this server (no login)", err=True)
    typer.echo(f"autosketch serve: http://{host}:{port}/ (API docs at /docs)")
    with listening:
        uvicorn.Server(uvicorn.Config(application, log_level="warning")).run(sockets=[listening])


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
