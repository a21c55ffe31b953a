"""A bound on request bodies (JSON queries), so that no request makes the server buffer an
unbounded body: 413 ``too_large`` when Content-Length says so, or as soon as a streamed body
passes the limit.  The upload route streams to disk with its own limit and is exempt."""

from __future__ import annotations

import json

from starlette.exceptions import HTTPException
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from fourrc.server.log import REQUEST_ID


class RequestBodyLimit:
    def __init__(self, app: ASGIApp, max_bytes: int, exempt: set[tuple[str, str]] = frozenset()):
        self.app = app
        self.max_bytes = max_bytes
        self.exempt = exempt

    def _message(self) -> str:
        return f"request body exceeds the limit of {self.max_bytes} bytes"

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or (scope["method"], scope["path"]) in self.exempt:
            await self.app(scope, receive, send)
            return
        for name, value in scope.get("headers", ()):
            if name == b"content-length" and value.isdigit() and int(value) > self.max_bytes:
                body = json.dumps(
                    {
                        "error": "too_large",
                        "message": self._message(),
                        "limit_bytes": self.max_bytes,
                        "request_id": REQUEST_ID.get(),
                    }
                ).encode()
                await send(
                    {
                        "type": "http.response.start",
                        "status": 413,
                        "headers": [
                            (b"content-type", b"application/json"),
                            (b"content-length", str(len(body)).encode()),
                            (b"connection", b"close"),
                        ],
                    }
                )
                await send({"type": "http.response.body", "body": body})
                return
        received = 0

        async def limited() -> Message:
            nonlocal received
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > self.max_bytes:
                    raise HTTPException(413, self._message())  # answered by the app's error handler
            return message

        await self.app(scope, limited, send)
