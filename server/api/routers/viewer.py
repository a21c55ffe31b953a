"""``/viewer``: the browser viewer (static HTML and JavaScript in ``fourrc/server/viewer/static``).

The pages hold no data: the script in them calls the same API as the SDK (msgpack arrays), with
the tenant's key that the person gives it (``#key=`` in the address, or a prompt after a 401).
So the pages are open like /docs, and every video's data stays behind the key."""

from __future__ import annotations

from pathlib import Path

from fastapi import APIRouter, FastAPI
from fastapi.responses import FileResponse
from fastapi.staticfiles import StaticFiles

STATIC = Path(__file__).resolve().parents[2] / "viewer" / "static"

# The pages run only their own scripts and talk only to this server: an injected script could
# otherwise read the key the tab keeps.  blob: images are the frames, fetched with the key.
PAGE_HEADERS = {
    "Content-Security-Policy": "default-src 'self'; img-src 'self' blob: data:; object-src 'none'; "
    "base-uri 'none'; frame-ancestors 'none'; form-action 'self'",
    "Referrer-Policy": "no-referrer",
    "X-Content-Type-Options": "nosniff",
    "Cache-Control": "no-cache",
}

router = APIRouter(tags=["viewer"], include_in_schema=False)


@router.get("/viewer")
async def videos_page():
    """The tenant's videos and an upload form."""
    return FileResponse(STATIC / "index.html", headers=PAGE_HEADERS)


@router.get("/viewer/{video_id}")
async def video_page(video_id: str):
    """One video in 3D (the script reads the id from the address and asks the API for the rest)."""
    return FileResponse(STATIC / "video.html", headers=PAGE_HEADERS)


def install(app: FastAPI) -> None:
    """The pages and their static files (scripts, styles, the vendored libraries)."""
    app.include_router(router)
    app.mount("/viewer/static", StaticFiles(directory=STATIC), name="viewer-static")
