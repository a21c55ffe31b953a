"""The FastAPI application: ``create_app(settings)``.

Everything stateful lives in :class:`~fourrc.server.services.Services`, created in the lifespan
and reached through dependencies; nothing is global.
"""

from __future__ import annotations

from contextlib import asynccontextmanager

from fastapi import FastAPI

import fourrc
from fourrc.server.api import error_handlers
from fourrc.server.api.body_limit import RequestBodyLimit
from fourrc.server.api.request_id import RequestID
from fourrc.server.api.routers import exports, ops, query, tracks, videos, viewer
from fourrc.server.api.server_timing import ServerTimingHeader
from fourrc.server.log import configure as configure_logging
from fourrc.server.services import Services
from fourrc.server.settings import Settings

DESCRIPTION = """\
**Encode once, query anywhere and anytime.**  Upload a video (`POST /videos`); a worker runs the
4RC encoder once and caches its latent F per frame.  Queries then run only the light geometry or
motion heads (ONNX Runtime) over the cached frames they need.

Arrays are JSON nested lists, or with `Accept: application/msgpack` maps
`{dtype, shape, data}` holding raw little-endian bytes.  Errors are JSON
`{"error": code, "message": text}`.  With API keys configured every endpoint but /healthz and
/readyz needs `Authorization: Bearer KEY`; videos belong to the key's tenant and are invisible to
every other tenant.  `GET /limits` lists the limits this server enforces.  Coordinates: OpenCV camera convention, extrinsics
world-to-camera, world = frame 0's camera (frame 0's extrinsic is [I | 0]), pixels of the
processed frame (principal point (W/2, H/2), pixel centres at integers).
"""


def create_app(settings: Settings | None = None, *, start_services: bool = True) -> FastAPI:
    settings = settings or Settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        configure_logging()
        services = Services(settings)
        app.state.services = services
        app.state.metrics = services.metrics
        if start_services:
            await services.start()
        try:
            yield
        finally:
            await services.stop()

    app = FastAPI(title="fourrc", version=fourrc.__version__, description=DESCRIPTION, lifespan=lifespan)
    error_handlers.install(app)
    for router in (videos.router, query.router, tracks.router, exports.router, ops.router, ops.authed):
        app.include_router(router)
    viewer.install(app)  # the browser pages, open like /docs (they hold no data)
    # JSON bodies are bounded (the upload has its own streaming limit)
    app.add_middleware(RequestBodyLimit, max_bytes=settings.max_request_bytes, exempt={("POST", "/videos")})
    app.add_middleware(ServerTimingHeader)
    app.add_middleware(RequestID)  # outermost but CORS: every response, errors of the body limit included
    if settings.cors_origins:  # off unless configured: browsers on other origins get no access
        from fastapi.middleware.cors import CORSMiddleware

        app.add_middleware(
            CORSMiddleware,
            allow_origins=[o.strip() for o in settings.cors_origins.split(",") if o.strip()],
            allow_methods=["GET", "POST", "DELETE"],
            allow_headers=["Authorization", "Content-Type", "Accept"],
        )
    return app
