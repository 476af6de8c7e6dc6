"""A local HTTP server for the tests' stand-ins of remote services: bound to 127.0.0.1 on a
free port, served from a daemon thread, and stopped by itself after ``lifetime_s`` (a
watchdog) if a test never stops it."""

from __future__ import annotations

import threading
from collections.abc import Callable
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer


class LocalServer:
    """``handler`` served on 127.0.0.1; ``start()`` once, ``stop()`` as often as wanted
    (``on_stop`` runs first, once: it can wake handlers that are waiting)."""

    def __init__(
        self, handler: type[BaseHTTPRequestHandler], lifetime_s: float, on_stop: Callable[[], None] | None = None
    ) -> None:
        self._httpd = ThreadingHTTPServer(("127.0.0.1", 0), handler)
        self._httpd.daemon_threads = True
        self._httpd.block_on_close = False
        self._thread = threading.Thread(target=self._httpd.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True)
        self._watchdog = threading.Timer(lifetime_s, self.stop)
        self._watchdog.daemon = True
        self._on_stop = on_stop
        self._lock = threading.Lock()
        self._stopped = False

    def start(self) -> None:
        self._thread.start()
        self._watchdog.start()

    def stop(self) -> None:
        with self._lock:
            if self._stopped:
                return
            self._stopped = True
        if self._on_stop is not None:
            self._on_stop()
        self._watchdog.cancel()
        self._httpd.shutdown()
        self._httpd.server_close()
        self._thread.join(timeout=5)

    @property
    def url(self) -> str:
        """http://127.0.0.1:PORT"""
        host, port = self._httpd.server_address[:2]
        return f"http://{host}:{port}"
