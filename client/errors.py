"""The SDK's exception hierarchy.

Every error the server answers is JSON ``{"error": code, "message": text}`` with an HTTP status;
the SDK raises the :class:`APIStatusError` subclass of that status, carrying the server's code
and message::

    FourRCError
    ├── APIStatusError                 (any non-2xx answer: .status_code .code .message .response)
    │   ├── BadRequestError            400, 422 (invalid parameters, undecodable video, bad field...)
    │   ├── AuthenticationError        401
    │   ├── NotFoundError              404 (unknown video id)
    │   ├── NotReadyError              409 (queued / encoding, or code "encode_failed")
    │   ├── ModelMismatchError         409 code "model_mismatch" (the video belongs to another model)
    │   ├── GoneError                  410 (evicted or expired: upload the video again)
    │   ├── TooLargeError              413
    │   ├── UnsupportedMediaTypeError  415
    │   ├── RateLimitedError           429 (.retry_after)
    │   ├── ServerUnavailableError     503 (.retry_after)
    │   └── InternalServerError        other 5xx
    ├── APIConnectionError             the server could not be reached or the connection broke
    │   └── APITimeoutError            a timeout (connect, read, write or pool)
    ├── VideoFailedError               the video's encode ended ``failed`` (from ``Video.wait``)
    └── WaitTimeoutError               ``Video.wait(timeout=...)`` ran out (also a TimeoutError)

Example::

    from fourrc.client import Client, NotFoundError

    with Client() as client:
        try:
            client.get_video("no-such-id")
        except NotFoundError as exc:
            print(exc.status_code, exc.code, exc.message)   # 404 not_found no video with id ...
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import httpx

if TYPE_CHECKING:  # pragma: no cover
    from .types import VideoStatus

__all__ = [
    "FourRCError",
    "APIStatusError",
    "BadRequestError",
    "AuthenticationError",
    "NotFoundError",
    "NotReadyError",
    "ModelMismatchError",
    "GoneError",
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


class FourRCError(Exception):
    """Base class of every error the SDK raises (besides ``ValueError``/``TypeError`` for misuse)."""

    message: str

    def __init__(self, message: str):
        super().__init__(message)
        self.message = message


class APIStatusError(FourRCError):
    """The server answered with a non-2xx status.

    Attributes: ``status_code``, ``code`` (the server's machine-readable ``error``, e.g.
    ``"not_found"``), ``message`` (the server's text), ``body`` (the decoded error document, with
    any extra keys such as ``video_id``), ``response`` (the ``httpx.Response``), ``retry_after``
    (seconds from ``Retry-After``, or None), ``video_id`` (when the server names one) and
    ``request_id`` (the server's ``X-Request-ID`` of the request: quote it in a report; the
    server's log lines carry it).
    """

    status_code: int

    def __init__(
        self,
        message: str,
        *,
        response: httpx.Response,
        body: Any = None,
        code: str | None = None,
        status_code: int | None = None,
    ):
        super().__init__(message)
        self.response = response
        self.status_code = response.status_code if status_code is None else status_code
        self.body = body
        self.code = code or (body.get("error") if isinstance(body, dict) else None) or "http_error"
        self.retry_after: float | None = parse_retry_after(response.headers.get("retry-after"))
        self.video_id: str | None = body.get("video_id") if isinstance(body, dict) else None
        self.request_id: str | None = response.headers.get("x-request-id")

    @property
    def request(self) -> httpx.Request:
        return self.response.request

    def __str__(self) -> str:
        where = f" (request {self.request_id})" if self.request_id else ""
        return f"{self.status_code} {self.code}: {self.message}{where}"


class BadRequestError(APIStatusError):
    """400 or 422: the request is invalid (``code`` says how: ``invalid_fields``,
    ``frame_out_of_range``, ``undecodable_video``, ``invalid_request``, ...)."""


class AuthenticationError(APIStatusError):
    """401: missing or invalid API key (pass ``api_key=`` or set ``FOURRC_API_KEY``)."""


class PermissionDeniedError(APIStatusError):
    """403: the API key is valid but may not use this endpoint (e.g. ``/metrics`` restricted to
    operators' tenants by FOURRC_METRICS_TENANTS)."""


class NotFoundError(APIStatusError):
    """404: no video with this id (for this API key)."""


class NotReadyError(APIStatusError):
    """409: the video is still queued or encoding (``Video.wait()`` first), or its encode failed
    (``code == "encode_failed"``)."""


class ModelMismatchError(APIStatusError):
    """409 ``model_mismatch``: the video was encoded by (or queued for) another checkpoint than the
    server's; ask a server of that model (``.body["video_model"]`` is its hash), or upload the video
    again to this one."""


class GoneError(APIStatusError):
    """410: the video's cached latents were evicted or expired; upload the same file with the
    same settings again to re-encode it (it gets the same id)."""


class TooLargeError(APIStatusError):
    """413: the upload exceeds the server's size limit."""


class UnsupportedMediaTypeError(APIStatusError):
    """415: the upload's content type is not a video (send ``video/*`` or
    ``application/octet-stream``)."""


class RateLimitedError(APIStatusError):
    """429: too many requests; retried automatically (``max_retries``) honouring ``Retry-After``."""


class ServerUnavailableError(APIStatusError):
    """503: the server is starting, overloaded or its store is unreachable; retried automatically
    honouring ``Retry-After``."""


class InternalServerError(APIStatusError):
    """A 5xx answer other than 503."""


class APIConnectionError(FourRCError):
    """The request did not get an answer: connection refused or reset, DNS failure, protocol error."""

    def __init__(self, message: str = "connection error", *, request: httpx.Request | None = None):
        super().__init__(message)
        self.request = request


class APITimeoutError(APIConnectionError):
    """The request timed out (connect, read, write or pool timeout)."""

    def __init__(self, message: str = "request timed out", *, request: httpx.Request | None = None):
        super().__init__(message, request=request)


class VideoFailedError(FourRCError):
    """The video's encode ended ``failed``; ``message`` is the server's reason and ``video`` the
    final status."""

    def __init__(self, message: str, *, video: VideoStatus):
        super().__init__(message)
        self.video = video
        self.video_id = video.id
        # machine-readable reason, e.g. "undecodable_video", "store_full", "attempts_exhausted"
        self.code: str | None = video.error_code


class WaitTimeoutError(FourRCError, TimeoutError):
    """``Video.wait(timeout=...)`` ran out before the video was ready; ``video`` is the last status."""

    def __init__(self, message: str, *, video: VideoStatus):
        super().__init__(message)
        self.video = video


_BY_STATUS: dict[int, type[APIStatusError]] = {
    400: BadRequestError,
    422: BadRequestError,
    401: AuthenticationError,
    403: PermissionDeniedError,
    404: NotFoundError,
    409: NotReadyError,
    410: GoneError,
    413: TooLargeError,
    415: UnsupportedMediaTypeError,
    429: RateLimitedError,
    503: ServerUnavailableError,
}


_BY_CODE: dict[str, type[APIStatusError]] = {"model_mismatch": ModelMismatchError}


def error_class(status: int, code: str | None = None) -> type[APIStatusError]:
    """The exception class for an HTTP status (and the server's error code, where it refines it)."""
    if code in _BY_CODE:
        return _BY_CODE[code]
    if status in _BY_STATUS:
        return _BY_STATUS[status]
    return InternalServerError if status >= 500 else APIStatusError


def parse_retry_after(value: str | None) -> float | None:
    """Seconds to wait from a ``Retry-After`` header (delta-seconds or an HTTP date), or None."""
    if not value:
        return None
    value = value.strip()
    try:
        seconds = float(value)
    except ValueError:
        import email.utils
        import time

        try:
            when = email.utils.parsedate_to_datetime(value)
        except (TypeError, ValueError):
            return None
        if when is None:
            return None
        seconds = when.timestamp() - time.time()
    if seconds != seconds:  # NaN
        return None
    return max(0.0, seconds)
