"""An ASGI middleware that refuses request bodies over a size with 413, declared or streamed.

The body is read whole (up to the limit) before the app sees the request, so a chunked body
that turns out too large is answered 413 here, not cut short under the app's body parser
(which would answer 400).
"""

from __future__ import annotations

from typing import Any

from starlette.responses import JSONResponse


class BodyLimit:
    """Answer 413 to a request whose body is (or turns out to be) over ``limit`` bytes."""

    def __init__(self, app: Any, limit: int) -> None:
        self.app = app
        self.limit = limit

    async def __call__(self, scope: dict[str, Any], receive: Any, send: Any) -> None:
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        declared = dict(scope["headers"]).get(b"content-length", b"0")
        if declared.isdigit() and int(declared) > self.limit:
            return await self._refuse(scope, receive, send, int(declared))
        body = bytearray()
        while True:
            message = await receive()
            if message["type"] != "http.request":  # the client went away: let the app see it
                return await self.app(scope, _replay(message, receive), send)
            body += message.get("body", b"")
            if len(body) > self.limit:
                return await self._refuse(scope, receive, send, len(body))
            if not message.get("more_body", False):
                break
        whole = {"type": "http.request", "body": bytes(body), "more_body": False}
        await self.app(scope, _replay(whole, receive), send)

    async def _refuse(self, scope: dict[str, Any], receive: Any, send: Any, size: int) -> None:
        message = f"the request body is over {self.limit} bytes (at least {size}); send a smaller drawing"
        await JSONResponse({"detail": message}, status_code=413)(scope, receive, send)


def _replay(first: dict[str, Any], receive: Any) -> Any:
    """A ``receive`` that gives ``first``, then whatever ``receive`` gives (a disconnect)."""
    pending = [first]

    async def replayed() -> Any:
        return pending.pop() if pending else await receive()

    return replayed
