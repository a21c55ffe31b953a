"""fourrc.client: the Python SDK of the fourrc server (httpx, msgpack and numpy only).

Upload a video once, wait for its encode, then query geometry, motion, point maps, tracks and
cameras as typed results holding numpy arrays::

    from fourrc.client import Client, pixel_grid

    with Client("http://127.0.0.1:8000") as client:          # or $FOURRC_BASE_URL
        video = client.upload("clip.mp4", max_frames=16).wait()
        video.points(0).to_ply("frame0.ply")                   # P_0 in world coordinates
        video.points(0, 8).to_ply("frame0_at_8.ply")           # P_0(t_8) = points + motion
        video.tracks(0, pixel_grid(video.image_size, 8)).to_ply("tracks.ply")

``AsyncClient`` has the same API with ``await``.  Errors are typed (see
:mod:`fourrc.client.errors`); 429/503 answers are retried honouring ``Retry-After``.
"""

from fourrc import __version__

from ._client import AsyncClient, AsyncVideo, Client, Video
from .errors import (
    APIConnectionError,
    APIStatusError,
    APITimeoutError,
    AuthenticationError,
    BadRequestError,
    FourRCError,
    GoneError,
    InternalServerError,
    ModelMismatchError,
    NotFoundError,
    NotReadyError,
    PermissionDeniedError,
    RateLimitedError,
    ServerUnavailableError,
    TooLargeError,
    UnsupportedMediaTypeError,
    VideoFailedError,
    WaitTimeoutError,
)
from .types import (
    Cameras,
    Geometry,
    Limits,
    ModelInfo,
    Motion,
    PointMap,
    QueryResult,
    Readiness,
    Tracks,
    VideoStatus,
    pixel_grid,
)

__all__ = [
    "__version__",
    "Client",
    "AsyncClient",
    "Video",
    "AsyncVideo",
    "VideoStatus",
    "ModelInfo",
    "Limits",
    "Readiness",
    "QueryResult",
    "Geometry",
    "Motion",
    "PointMap",
    "Tracks",
    "Cameras",
    "pixel_grid",
    "FourRCError",
    "APIStatusError",
    "BadRequestError",
    "AuthenticationError",
    "NotFoundError",
    "NotReadyError",
    "ModelMismatchError",
    "GoneError",
    "PermissionDeniedError",
    "TooLargeError",
    "UnsupportedMediaTypeError",
    "RateLimitedError",
    "ServerUnavailableError",
    "InternalServerError",
    "APIConnectionError",
    "APITimeoutError",
    "VideoFailedError",
    "WaitTimeoutError",
]
