"""``Server-Timing`` on every HTTP response: the request's time per stage (``fourrc.server.timing``)."""

from __future__ import annotations

import time

from starlette.types import ASGIApp, Message, Receive, Scope, Send

from fourrc.server import timing

HEADER = b"server-timing"


class ServerTimingHeader:
    def __init__(self, app: ASGIApp):
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        started = time.perf_counter()
        timings = timing.Timings()
        token = timing.CURRENT.set(timings)

        async def with_header(message: Message) -> None:
            if message["type"] == "http.response.start":
                timings.add("total", time.perf_counter() - started)
                message["headers"] = [*message.get("headers", []), (HEADER, timings.header().encode())]
            await send(message)

        try:
            await self.app(scope, receive, with_header)
        finally:
            timing.CURRENT.reset(token)
