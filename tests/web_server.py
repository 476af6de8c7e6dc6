"""A real ``autosketch serve`` app on 127.0.0.1 in a thread, for the web tests."""

from __future__ import annotations

import socket
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager

import httpx
import uvicorn

from autosketch.web.app import create_app
from autosketch.web.settings import ServerSettings

# A worker imports torch and warms up in ~5 s alone; on a busy 2-core machine far more.
READY_SECONDS = 180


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


def wait_ready(url: str, workers: int) -> None:
    """Return once ``/api/health`` reports ``workers`` ready workers (bounded wait)."""
    deadline = time.monotonic() + READY_SECONDS
    while time.monotonic() < deadline:
        try:
            if httpx.get(f"{url}/api/health", timeout=5).json()["ready"] >= workers:
                return
        except httpx.HTTPError:
            pass
        time.sleep(0.2)
    raise TimeoutError(f"the server at {url} had no {workers} ready workers in {READY_SECONDS} s")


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
