"""The API's error vocabulary: every client mistake is one of these, answered as JSON
``{"error": code, "message": text}`` with its status (see :mod:`fourrc.server.api.error_handlers`).

Modules below the routers raise these directly; nothing else reaches a client as a 4xx.
"""

from __future__ import annotations


class APIError(Exception):
    status: int = 500
    code: str = "internal_error"

    def __init__(self, message: str, *, code: str | None = None, headers: dict[str, str] | None = None, **extra):
        super().__init__(message)
        self.message = message
        if code is not None:
            self.code = code
        self.headers = headers or {}
        self.extra = extra

    def body(self) -> dict:
        return {"error": self.code, "message": self.message, **self.extra}


class BadRequest(APIError):
    status, code = 400, "bad_request"


class Unauthorized(APIError):
    status, code = 401, "unauthorized"

    def __init__(self, message: str = "missing or invalid API key", **kw):
        super().__init__(message, headers={"WWW-Authenticate": "Bearer"}, **kw)


class Forbidden(APIError):
    status, code = 403, "forbidden"


class NotFound(APIError):
    status, code = 404, "not_found"


class NotReady(APIError):
    """The video exists but cannot answer queries yet (queued, encoding) or ended failed."""

    status, code = 409, "not_ready"


class ModelMismatch(APIError):
    """The video was encoded (or queued) for another checkpoint than the one this process serves:
    its latents must never be decoded with these heads, nor its upload encoded by this encoder."""

    status, code = 409, "model_mismatch"


def model_mismatch(video_id: str, video_model: str, served_model: str) -> ModelMismatch:
    from fourrc.server.ingest.identity import public_id

    video_id = public_id(video_id)
    return ModelMismatch(
        f"video {video_id} belongs to model {video_model[:12]}, this server runs {served_model[:12]}: "
        "query a server of that model, or upload the video again here",
        video_id=video_id,
        video_model=video_model,
        served_model=served_model,
    )


class Gone(APIError):
    status, code = 410, "gone"


class TooLarge(APIError):
    status, code = 413, "too_large"


class UnsupportedMediaType(APIError):
    status, code = 415, "unsupported_media_type"


class Unprocessable(APIError):
    status, code = 422, "invalid_request"


class NotImplementedHere(APIError):
    """This server lacks an optional part the request needs (e.g. a library of an extra)."""

    status, code = 501, "not_implemented"


class RateLimited(APIError):
    status, code = 429, "rate_limited"

    def __init__(self, message: str, retry_after_s: float = 1.0, **kw):
        super().__init__(message, headers={"Retry-After": str(max(1, round(retry_after_s)))}, **kw)


class Unavailable(APIError):
    status, code = 503, "unavailable"

    def __init__(self, message: str, retry_after_s: float = 1.0, **kw):
        super().__init__(message, headers={"Retry-After": str(max(1, round(retry_after_s)))}, **kw)


def unknown_video(video_id: str) -> NotFound:
    """The one answer for an id that does not exist *for this caller* (whoever else has it)."""
    from fourrc.server.ingest.identity import public_id

    video_id = public_id(video_id)
    return NotFound(f"no video with id {video_id}", video_id=video_id)


def video_gone(video_id: str) -> Gone:
    from fourrc.server.ingest.identity import public_id

    video_id = public_id(video_id)  # a storage id carries the tenant tag: never show it
    return Gone(
        f"video {video_id} is no longer cached (evicted or expired); upload it again to re-encode "
        "(the same file and settings get the same id)",
        video_id=video_id,
    )


# Statuses the OpenAPI spec documents for each kind of route (see api/openapi_docs.py).
ERROR_STATUSES = {400, 401, 403, 404, 409, 410, 413, 415, 422, 429, 501, 503}
