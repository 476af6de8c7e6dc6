"""An ASGI middleware that refuses request bodies over a size with 413, declared or streamed."""

from __future__ import annotations

from typing import Any

from starlette.responses import JSONResponse


class _TooLarge(Exception):
    pass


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
        received = 0

        async def counted() -> Any:
            nonlocal received
            message = await receive()
            received += len(message.get("body", b""))
            if received > self.limit:
                raise _TooLarge
            return message

        try:
            await self.app(scope, counted, send)
        except _TooLarge:
            await self._refuse(scope, receive, send, received)

    async def _refuse(self, scope: dict[str, Any], receive: Any, send: Any, size: int) -> None:
        message = f"the request body is over {self.limit} bytes (at least {size}); send a smaller drawing"
        await JSONResponse({"detail": message}, status_code=413)(scope, receive, send)
