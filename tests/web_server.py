"""A real ``autosketch serve`` app on 127.0.0.1 in a thread, for the web tests."""

from __future__ import annotations

import socket
import threading
from collections.abc import Iterator
from contextlib import contextmanager

import httpx
import uvicorn

from autosketch.bench.serve import wait_ready
from autosketch.web.app import create_app
from autosketch.web.settings import ServerSettings


@contextmanager
def running_server(settings: ServerSettings) -> Iterator[str]:
    """Serve ``settings``' app on a free local port until the block ends; yields its URL once
    every worker is ready."""
    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    url = f"http://127.0.0.1:{sock.getsockname()[1]}"
    server = uvicorn.Server(uvicorn.Config(create_app(settings), log_level="warning"))
    thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    try:
        wait_ready(url, settings.workers)
        yield url
    finally:
        server.should_exit = True
        thread.join(timeout=30)
        sock.close()


def read_events(url: str, job_id: str, timeout: float = 180) -> list[tuple[str, dict]]:
    """A job's Server-Sent Events, (kind, data) in order, read until the server ends the stream."""
    import json

    events, kind = [], ""
    with httpx.stream("GET", f"{url}/api/jobs/{job_id}/events", timeout=timeout) as stream:
        for line in stream.iter_lines():
            if line.startswith("event: "):
                kind = line[len("event: ") :]
            elif line.startswith("data: "):
                events.append((kind, json.loads(line[len("data: ") :])))
    return events
