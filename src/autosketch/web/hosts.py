"""An ASGI middleware that answers only requests addressed to this server by one of its names.

The app has no login, so a page elsewhere must not reach it through DNS rebinding (its own
name made to resolve to 127.0.0.1): the browser then sends that name as the ``Host`` header,
and it gets 400. Only the name is checked, not the port, so an SSH tunnel or a port forward
to another local port still works; the rebinding page's name is what gives it away.
"""

from __future__ import annotations

from typing import Any
from urllib.parse import urlsplit

from starlette.datastructures import Headers
from starlette.responses import JSONResponse

from autosketch.errors import one_line

# Names that always mean this machine.
LOCAL_NAMES = ("localhost", "127.0.0.1", "::1")


def host_name(header: str) -> str | None:
    """The name in a ``Host`` header ("localhost:8000" → "localhost", "[::1]:8000" → "::1"),
    lower case, or None if it holds none."""
    try:
        return urlsplit(f"//{header}").hostname
    except ValueError:  # an unclosed "[" of an IPv6 address
        return None


class HostCheck:
    """Answer 400 with one line to a request whose ``Host`` is not one of ``names``."""

    def __init__(self, app: Any, names: tuple[str, ...]) -> None:
        self.app = app
        self.names = frozenset(name.lower() for name in names)

    async def __call__(self, scope: dict[str, Any], receive: Any, send: Any) -> None:
        if scope["type"] not in ("http", "websocket"):
            return await self.app(scope, receive, send)
        header = Headers(scope=scope).get("host", "")
        if host_name(header) in self.names:
            return await self.app(scope, receive, send)
        allowed = ", ".join(sorted(self.names))
        message = (
            f"this server answers only requests addressed to {allowed}, not {header!r} "
            "(a guard against DNS rebinding); add a name with autosketch serve --allow-host NAME"
        )
        await JSONResponse({"detail": one_line(message)}, status_code=400)(scope, receive, send)
