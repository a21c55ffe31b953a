"""The one implementation behind :class:`Client` and :class:`AsyncClient`.

Everything that is not I/O lives here, written once: configuration, request building, response
parsing, error mapping and the retry policy.  A request is described by a :class:`_Call`; the
generator :meth:`_BaseClient._plan` runs the retry policy for it and *yields* the I/O it needs
(:class:`_Send` a request, :class:`_Sleep` before a retry), receiving the outcome of each send.
The sync and async clients only drive that generator with their own transport and sleep
("sans-IO" core), so both behave identically by construction.
"""

from __future__ import annotations

import json
import mimetypes
import os
import random
import time
from collections.abc import AsyncIterable, AsyncIterator, Callable, Generator, Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any
from urllib.parse import quote

import httpx
import msgpack
import numpy as np

from fourrc import __version__, arrays

from .errors import (
    APIConnectionError,
    APITimeoutError,
    FourRCError,
    GoneError,
    NotFoundError,
    VideoFailedError,
    WaitTimeoutError,
    error_class,
    parse_retry_after,
)
from .types import Cameras, Geometry, Limits, ModelInfo, Motion, QueryResult, Readiness, Tracks, VideoStatus

DEFAULT_BASE_URL = "http://127.0.0.1:8000"
DEFAULT_TIMEOUT = httpx.Timeout(60.0, connect=5.0)
DEFAULT_MAX_RETRIES = 2
RETRY_STATUSES = frozenset({429, 502, 503, 504})
INITIAL_BACKOFF_S = 0.5
MAX_BACKOFF_S = 8.0
MAX_RETRY_AFTER_S = 60.0  # a longer Retry-After is not waited for: the error is raised
UPLOAD_CHUNK = 1 << 20
MSGPACK = "application/msgpack"
ARRAY_ACCEPT = f"{MSGPACK}, application/json;q=0.5"
JSON = "application/json"
MOTION_DEFAULT_FIELDS = ("motion", "motion_conf", "points_target")
EXTRA_VIDEO_TYPES = {
    ".mkv": "video/x-matroska",
    ".webm": "video/webm",
    ".m4v": "video/x-m4v",
    ".mov": "video/quicktime",
    ".mp4": "video/mp4",
    ".avi": "video/x-msvideo",
}

ProgressFn = Callable[[int, "int | None"], Any]


class _NotGiven:
    def __repr__(self) -> str:
        return "NOT_GIVEN"


NOT_GIVEN: Any = _NotGiven()


# -- requests as data ------------------------------------------------------------------------
@dataclass
class _Call:
    """One API request: how to build it and how to read its answer."""

    method: str
    path: str
    params: dict | None = None
    json: Any = None
    upload: _UploadBody | None = None
    accept: str = JSON
    parse: Callable[[httpx.Response], Any] | None = None  # None: the response itself
    idempotent: bool = True  # retried after a connection error that may have reached the server
    stream: bool = False
    timeout: httpx.Timeout | None = None
    max_retries: int | None = None
    ok_statuses: frozenset = frozenset()  # non-2xx statuses that are answers, not errors
    # ... and statuses that are answers once an earlier attempt may have reached the server (a
    # DELETE's 404 after a lost answer: the first attempt deleted it)
    ok_after_replay: frozenset = frozenset()


@dataclass
class _Send:
    request: httpx.Request
    stream: bool


@dataclass
class _Sleep:
    seconds: float


# -- upload bodies ---------------------------------------------------------------------------
def content_type_for(name: str | None) -> str:
    """``video/*`` from a file name's suffix, else ``application/octet-stream`` (never a non-video
    type, which the server would refuse with 415)."""
    if not name:
        return "application/octet-stream"
    suffix = Path(name).suffix.lower()
    guessed, _ = mimetypes.guess_type(name)
    if guessed and guessed.startswith("video/"):
        return guessed
    return EXTRA_VIDEO_TYPES.get(suffix, "application/octet-stream")


class _UploadBody:
    """The video as a streamed raw body, re-readable (bytes, a path, a seekable file) or one-shot
    (a pipe, an iterator of bytes).  ``on_progress(bytes_sent, total)`` is called after each chunk
    is handed to the transport; ``total`` is None when the size is unknown."""

    def __init__(
        self,
        source: Any,
        *,
        chunk_size: int = UPLOAD_CHUNK,
        on_progress: ProgressFn | None = None,
        content_type: str | None = None,
    ):
        if chunk_size < 1:
            raise ValueError("chunk_size must be >= 1")
        self.chunk_size = chunk_size
        self.on_progress = on_progress
        self._bytes: memoryview | None = None
        self._path: Path | None = None
        self._file: Any = None
        self._start = 0
        self._iterable: Any = None
        self._used = False
        name = None
        if isinstance(source, (bytes, bytearray, memoryview)):
            self._bytes = memoryview(source).cast("B")
            self.total: int | None = self._bytes.nbytes
            self.replayable = True
        elif isinstance(source, (str, os.PathLike)):
            self._path = Path(source)
            if not self._path.is_file():
                raise FileNotFoundError(f"no such video file: {self._path}")
            self.total = self._path.stat().st_size
            self.replayable = True
            name = self._path.name
        elif hasattr(source, "read"):
            self._file = source
            name = getattr(source, "name", None)
            name = name if isinstance(name, str) else None
            seekable = False
            try:
                seekable = bool(source.seekable())
            except (AttributeError, OSError, ValueError):
                pass
            if seekable:
                self._start = source.tell()
                end = source.seek(0, os.SEEK_END)
                source.seek(self._start)
                self.total = end - self._start
            else:
                self.total = None
            self.replayable = seekable
        elif isinstance(source, (Iterable, AsyncIterable)):
            self._iterable = source
            self.total = None
            self.replayable = False
        else:
            raise TypeError(
                f"upload() takes a path, bytes, a binary file object or an iterable of bytes, "
                f"not {type(source).__name__}"
            )
        self.content_type = content_type or content_type_for(name)

    def headers(self) -> dict[str, str]:
        h = {"Content-Type": self.content_type}
        if self.total is not None:
            h["Content-Length"] = str(self.total)  # lets the server refuse a too-large upload at once
        return h

    def _start_attempt(self) -> None:
        if not self.replayable and self._used:
            raise RuntimeError("this upload body is a one-shot stream and was already sent")
        self._used = True
        if self._file is not None and self.replayable:
            self._file.seek(self._start)

    def _chunks(self) -> Iterator[bytes]:
        n = self.chunk_size
        if self._bytes is not None:
            for i in range(0, self._bytes.nbytes, n):
                yield bytes(self._bytes[i : i + n])
        elif self._path is not None:
            with open(self._path, "rb") as fh:
                while chunk := fh.read(n):
                    yield chunk
        elif self._file is not None:
            while chunk := self._file.read(n):
                if isinstance(chunk, str):
                    raise TypeError("upload() needs a file opened in binary mode ('rb')")
                yield chunk
        else:
            if not isinstance(self._iterable, Iterable):
                raise TypeError("an async iterable of bytes can only be uploaded with AsyncClient")
            for chunk in self._iterable:
                yield bytes(chunk)

    def _report(self, sent: int) -> None:
        if self.on_progress is not None:
            self.on_progress(sent, self.total)

    def sync_stream(self) -> Iterator[bytes]:
        self._start_attempt()
        sent = 0
        for chunk in self._chunks():
            if chunk:
                yield chunk  # resumes once the transport has written it
                sent += len(chunk)
                self._report(sent)

    async def async_stream(self) -> AsyncIterator[bytes]:
        self._start_attempt()
        sent = 0
        if self._iterable is not None and isinstance(self._iterable, AsyncIterable):
            async for chunk in self._iterable:
                if chunk:
                    yield bytes(chunk)
                    sent += len(chunk)
                    self._report(sent)
            return
        for chunk in self._chunks():  # local reads of one chunk: short enough to not offload
            if chunk:
                yield chunk
                sent += len(chunk)
                self._report(sent)


# -- wire decoding ---------------------------------------------------------------------------
def read_document(response: httpx.Response) -> Any:
    """The decoded body: msgpack (arrays as numpy) or JSON (arrays as nested lists)."""
    ctype = response.headers.get("content-type", "").split(";")[0].strip().lower()
    if ctype in ("application/msgpack", "application/x-msgpack", "application/vnd.msgpack"):
        return arrays.decode_tree(msgpack.unpackb(response.content, raw=False))
    return response.json()


def _video_path(video_id: str, suffix: str = "") -> str:
    if not isinstance(video_id, str) or not video_id:
        raise ValueError("video id must be a non-empty string")
    return f"/videos/{quote(video_id, safe='')}{suffix}"


def _fields_param(fields: Any) -> str | None:
    if fields is None:
        return None
    if isinstance(fields, str):
        return fields
    return ",".join(fields)


def _fields_list(fields: Any) -> list[str] | None:
    if fields is None:
        return None
    if isinstance(fields, str):
        return [f.strip() for f in fields.split(",") if f.strip()]
    return list(fields)


def _scale(value: Any) -> float | None:
    """A query's ``scale`` as sent (None: not sent, the server's default 1); the server says
    which scales it serves (``model_info().scales``) and refuses others (``invalid_scale``)."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"scale must be a number (1, 0.5 or 0.25), not {type(value).__name__}")
    return float(value)


def _int(value: Any, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{what} must be an int frame index, not {type(value).__name__}")
    return int(value)


def _pair(p: Any) -> dict:
    """A query pair from ``(source, target)``, ``source`` or a dict with ``target``/``target_time``."""
    if isinstance(p, dict):
        unknown = set(p) - {"source", "target", "target_time"}
        if unknown or "source" not in p:
            raise ValueError(f"a pair dict has 'source' and optionally 'target' or 'target_time', not {p!r}")
        out = {"source": _int(p["source"], "source")}
        if p.get("target") is not None:
            out["target"] = _int(p["target"], "target")
        if p.get("target_time") is not None:
            out["target_time"] = float(p["target_time"])
        return out
    if isinstance(p, (int, np.integer)) and not isinstance(p, bool):
        return {"source": int(p)}
    if isinstance(p, (tuple, list)) and len(p) == 2:
        s, t = p
        out = {"source": _int(s, "source")}
        if t is not None:
            if isinstance(t, (float, np.floating)):
                raise TypeError(
                    "a (source, target) pair takes frame indices; for a time use {'source': s, 'target_time': seconds}"
                )
            out["target"] = _int(t, "target")
        return out
    raise TypeError(f"a pair is (source, target), a source index or a dict, not {p!r}")


# -- the shared client -----------------------------------------------------------------------
class _BaseClient:
    _is_async = False
    _video_cls: type = VideoStatus

    def __init__(
        self,
        base_url: str | None = None,
        *,
        api_key: str | None = None,
        timeout: Any = NOT_GIVEN,
        max_retries: int = DEFAULT_MAX_RETRIES,
        http_client: Any = None,
        headers: dict[str, str] | None = None,
    ):
        base_url = base_url or os.environ.get("FOURRC_BASE_URL") or DEFAULT_BASE_URL
        self.base_url = str(base_url).rstrip("/")
        if not self.base_url.startswith(("http://", "https://")):
            raise ValueError(f"base_url must start with http:// or https://, not {base_url!r}")
        self.api_key = api_key if api_key is not None else (os.environ.get("FOURRC_API_KEY") or None)
        if timeout is NOT_GIVEN:
            timeout = http_client.timeout if http_client is not None else DEFAULT_TIMEOUT
        self.timeout = timeout if isinstance(timeout, httpx.Timeout) else httpx.Timeout(timeout)
        if max_retries < 0:
            raise ValueError("max_retries must be >= 0")
        self.max_retries = int(max_retries)
        self.default_headers = dict(headers or {})
        self._owns_http = http_client is None
        self._http = http_client if http_client is not None else self._make_http()

    def _make_http(self) -> Any:  # pragma: no cover - overridden
        raise NotImplementedError

    def __repr__(self) -> str:
        return f"{type(self).__name__}(base_url={self.base_url!r})"

    def _copy_kwargs(self, timeout: Any, max_retries: int | None) -> dict:
        return dict(
            base_url=self.base_url,
            api_key=self.api_key,
            timeout=self.timeout if timeout is NOT_GIVEN else timeout,
            max_retries=self.max_retries if max_retries is None else max_retries,
            http_client=self._http,
            headers=self.default_headers,
        )

    # -- request building --------------------------------------------------------------------
    def _headers(self, call: _Call) -> dict[str, str]:
        h = {"User-Agent": f"fourrc-python/{__version__}", "Accept": call.accept, **self.default_headers}
        if self.api_key:
            h["Authorization"] = f"Bearer {self.api_key}"
        if call.upload is not None:
            h.update(call.upload.headers())
        return h

    def _build_request(self, call: _Call) -> httpx.Request:
        params = {k: v for k, v in (call.params or {}).items() if v is not None}
        content = None
        if call.upload is not None:
            content = call.upload.async_stream() if self._is_async else call.upload.sync_stream()
        return self._http.build_request(
            call.method,
            self.base_url + call.path,
            params=params or None,
            json=call.json,
            content=content,
            headers=self._headers(call),
            timeout=call.timeout or self.timeout,
        )

    # -- the retry policy --------------------------------------------------------------------
    def _replayable(self, call: _Call) -> bool:
        return call.upload is None or call.upload.replayable

    def _retry_delay(self, attempt: int, retry_after: float | None) -> float | None:
        """Seconds before retry ``attempt + 1``: the server's ``Retry-After`` (plus up to 10%
        jitter) when given, else exponential backoff with jitter; None = do not retry."""
        if retry_after is not None:
            if retry_after > MAX_RETRY_AFTER_S:
                return None
            return retry_after * (1.0 + 0.1 * random.random())
        backoff = min(INITIAL_BACKOFF_S * (2.0**attempt), MAX_BACKOFF_S)
        return backoff * (1.0 - 0.25 * random.random())

    @staticmethod
    def _unsent(exc: Exception) -> bool:
        """True when the request certainly did not reach the server."""
        return isinstance(exc, (httpx.ConnectError, httpx.ConnectTimeout, httpx.PoolTimeout))

    def _plan(self, call: _Call) -> Generator[_Send | _Sleep, Any, Any]:
        """Run ``call`` with retries: yields I/O actions, returns the parsed answer."""
        retries = self.max_retries if call.max_retries is None else call.max_retries
        attempt = 0
        maybe_delivered = False  # an earlier attempt may have been carried out, its answer lost
        while True:
            request = self._build_request(call)
            response, exc = yield _Send(request, call.stream)
            if exc is not None:
                if attempt < retries and self._replayable(call) and (call.idempotent or self._unsent(exc)):
                    maybe_delivered = maybe_delivered or not self._unsent(exc)
                    yield _Sleep(self._retry_delay(attempt, None))
                    attempt += 1
                    continue
                raise self._connection_error(exc, request) from exc
            status = response.status_code
            if (
                response.is_success
                or status in call.ok_statuses
                or (maybe_delivered and status in call.ok_after_replay)
            ):
                return response if call.parse is None else call.parse(response)
            if attempt < retries and status in RETRY_STATUSES and self._replayable(call):
                delay = self._retry_delay(attempt, parse_retry_after(response.headers.get("retry-after")))
                if delay is not None:
                    yield _Sleep(delay)
                    attempt += 1
                    continue
            raise self._status_error(response)

    # -- error mapping -----------------------------------------------------------------------
    @staticmethod
    def _connection_error(exc: Exception, request: httpx.Request) -> APIConnectionError:
        where = f"{request.method} {request.url}"
        if isinstance(exc, httpx.TimeoutException):
            return APITimeoutError(f"{where} timed out ({type(exc).__name__})", request=request)
        return APIConnectionError(f"{where} failed: {type(exc).__name__}: {exc}", request=request)

    @staticmethod
    def _status_error(response: httpx.Response) -> FourRCError:
        body: Any = None
        try:
            body = read_document(response)
        except Exception:  # noqa: BLE001 - not our JSON (a proxy's HTML page, say)
            body = None
        message = body.get("message") if isinstance(body, dict) else None
        if not message:
            text = response.text.strip() if response.content else ""
            message = text[:500] or response.reason_phrase or f"HTTP {response.status_code}"
        cls = error_class(response.status_code, body.get("error") if isinstance(body, dict) else None)
        if cls is GoneError and "upload" not in message:
            message += " (upload the video again to re-encode it)"
        return cls(str(message), response=response, body=body)

    # -- parsing -----------------------------------------------------------------------------
    def _video(self, doc: dict) -> Any:
        video = self._video_cls.from_dict(doc)
        video._client = self
        return video

    def _parse_video(self, response: httpx.Response) -> Any:
        return self._video(response.json())

    # -- calls (shared by both clients) ------------------------------------------------------
    def _upload_call(
        self,
        source: Any,
        *,
        max_frames: int | None,
        stride: int | None,
        fps: float | None,
        start: float | None,
        end: float | None,
        resolution: int | None,
        on_progress: ProgressFn | None,
        content_type: str | None,
        chunk_size: int,
    ) -> _Call:
        body = _UploadBody(source, chunk_size=chunk_size, on_progress=on_progress, content_type=content_type)
        params = {
            "max_frames": max_frames,
            "stride": stride,
            "fps": fps,
            "start": start,
            "end": end,
            "resolution": resolution,
        }
        # Uploads are content-addressed (same file + settings = same id), so a replay is safe.
        return _Call("POST", "/videos", params=params, upload=body, parse=self._parse_video)

    def _get_video_call(self, video_id: str) -> _Call:
        return _Call("GET", _video_path(video_id), parse=self._parse_video)

    def _list_call(self, limit: int, offset: int) -> _Call:
        """One page of ``GET /videos``: parses to (videos, total)."""

        def parse(r: httpx.Response) -> tuple[list[Any], int]:
            doc = r.json()
            return [self._video(d) for d in doc["videos"]], int(doc["total"])

        return _Call(
            "GET", "/videos", params={"limit": _int(limit, "limit"), "offset": _int(offset, "offset")}, parse=parse
        )

    def _limits_call(self) -> _Call:
        return _Call("GET", "/limits", parse=lambda r: Limits.from_dict(r.json()))

    def _refresh_call(self, video_id: str) -> _Call:
        return _Call("GET", _video_path(video_id), parse=lambda r: r.json())

    def _delete_call(self, video_id: str) -> _Call:
        return _Call("DELETE", _video_path(video_id), parse=lambda r: None, ok_after_replay=frozenset({404}))

    def _query_get(
        self,
        video_id: str,
        source: int,
        *,
        target: int | None,
        target_time: float | None,
        fields: Any,
        cls: type[QueryResult],
        scale: Any = None,
    ) -> _Call:
        if target is not None and target_time is not None:
            raise ValueError("give target or target_time, not both")
        params = {
            "video_id": video_id,
            "source": _int(source, "source"),
            "target": None if target is None else _int(target, "target"),
            "target_time": None if target_time is None else float(target_time),
            "fields": _fields_param(fields),
            "scale": _scale(scale),
        }
        return _Call(
            "GET",
            "/query",
            params=params,
            accept=ARRAY_ACCEPT,
            parse=lambda r: cls.from_dict(read_document(r), video_id),
        )

    def _geometry_call(self, video_id: str, frame: int, fields: Any, scale: Any = None) -> _Call:
        return self._query_get(video_id, frame, target=None, target_time=None, fields=fields, cls=Geometry, scale=scale)

    def _motion_call(
        self,
        video_id: str,
        source: int,
        target: int | None,
        target_time: float | None,
        fields: Any,
        scale: Any = None,
    ) -> _Call:
        if target is None and target_time is None:
            raise ValueError("motion() needs a target frame or a target_time")
        return self._query_get(
            video_id,
            source,
            target=target,
            target_time=target_time,
            fields=MOTION_DEFAULT_FIELDS if fields is None else fields,
            cls=Motion,
            scale=scale,
        )

    def _points_call(
        self, video_id: str, source: int, target: int | None, target_time: float | None, scale: Any = None
    ) -> _Call:
        still = target_time is None and (target is None or target == source)
        fields = ("points", "depth_conf", "colors") if still else ("points_target", "motion_conf", "colors")
        call = self._query_get(
            video_id, source, target=target, target_time=target_time, fields=fields, cls=QueryResult, scale=scale
        )
        parse = call.parse
        call.parse = lambda r: parse(r).point_map()
        return call

    def _batch_call(self, video_id: str, pairs: Any, fields: Any, scale: Any = None) -> _Call:
        body_pairs = [_pair(p) for p in pairs]
        if not body_pairs:
            raise ValueError("query() needs at least one pair")
        body = {"video_id": video_id, "pairs": body_pairs}
        if fields is not None:
            body["fields"] = _fields_list(fields)
        if scale is not None:
            body["scale"] = _scale(scale)

        def parse(r: httpx.Response) -> list[QueryResult]:
            doc = read_document(r)
            return [QueryResult.from_dict(d, video_id) for d in doc["results"]]

        return _Call("POST", "/query", json=body, accept=ARRAY_ACCEPT, parse=parse)  # read-only: idempotent

    def _tracks_call(self, video_id: str, source: int, xy: Any, targets: Any, coords: str) -> _Call:
        if coords not in ("processed", "source"):
            raise ValueError("coords is 'processed' (processed-frame pixels) or 'source' (decoded-video pixels)")
        pts = np.asarray(xy, dtype=np.float64)
        if pts.ndim == 1 and pts.shape == (2,):
            pts = pts[None]
        if pts.ndim != 2 or pts.shape[1] != 2:
            raise ValueError(f"xy must be (K, 2) pixel coordinates (x, y), got shape {pts.shape}")
        body: dict[str, Any] = {"source": _int(source, "source"), "points": pts.tolist(), "coords": coords}
        if targets is not None:
            body["targets"] = [_int(t, "target") for t in targets]
        return _Call(
            "POST",
            _video_path(video_id, "/tracks"),
            json=body,
            accept=ARRAY_ACCEPT,
            parse=lambda r: Tracks.from_dict(read_document(r), video_id),
        )

    def _frame_call(self, video_id: str, index: int, fmt: str = "png") -> _Call:
        return _Call(
            "GET",
            _video_path(video_id, f"/frames/{_int(index, 'index')}"),
            params={"format": fmt},
            parse=lambda r: r.content,
        )

    def _cameras_call(self, video_id: str) -> _Call:
        return _Call(
            "GET",
            _video_path(video_id, "/cameras"),
            accept=ARRAY_ACCEPT,
            parse=lambda r: Cameras.from_dict(read_document(r), video_id),
        )

    def _model_call(self) -> _Call:
        return _Call("GET", "/model", parse=lambda r: ModelInfo.from_dict(r.json()))

    def _readiness_call(self) -> _Call:
        def parse(r: httpx.Response) -> Readiness:
            try:
                return Readiness.from_dict(r.json())
            except Exception:  # noqa: BLE001 - a 503 that is not a readiness document
                raise self._status_error(r) from None

        return _Call("GET", "/readyz", parse=parse, ok_statuses=frozenset({503}), max_retries=0)

    def _events_call(self, video_id: str, read_timeout: float) -> _Call:
        t = self.timeout
        return _Call(
            "GET",
            _video_path(video_id, "/events"),
            accept="text/event-stream",
            stream=True,
            max_retries=0,
            timeout=httpx.Timeout(t.connect, read=read_timeout, write=t.write, pool=t.pool),
        )


# -- waiting (shared state of Video.wait) ----------------------------------------------------
EVENTS_READ_TIMEOUT_S = 30.0  # the server sends a keep-alive every 15 s


class _SSEDecoder:
    """Server-sent events from lines: ``feed(line)`` returns ``(event, data)`` at each blank line."""

    def __init__(self) -> None:
        self.event: str | None = None
        self.data: list[str] = []

    def feed(self, line: str) -> tuple[str, str] | None:
        if line == "":
            if self.event is None and not self.data:
                return None
            out = (self.event or "message", "\n".join(self.data))
            self.event, self.data = None, []
            return out
        if line.startswith(":"):
            return None
        name, _, value = line.partition(":")
        if value.startswith(" "):
            value = value[1:]
        if name == "event":
            self.event = value
        elif name == "data":
            self.data.append(value)
        return None


@dataclass
class _Waiter:
    """The progress of one ``wait()``: deadline, callback, terminal handling."""

    video: Any
    timeout: float | None
    on_progress: Callable[[Any], Any] | None
    deadline: float | None = field(init=False)
    last: Any = field(init=False, default=None)

    def __post_init__(self) -> None:
        self.deadline = None if self.timeout is None else time.monotonic() + self.timeout

    def remaining(self) -> float | None:
        return None if self.deadline is None else self.deadline - time.monotonic()

    def expired(self) -> bool:
        return self.deadline is not None and time.monotonic() >= self.deadline

    def events_read_timeout(self) -> float:
        r = self.remaining()
        return EVENTS_READ_TIMEOUT_S if r is None else max(0.05, min(EVENTS_READ_TIMEOUT_S, r))

    def update(self, doc: dict) -> bool:
        """Apply a status document; True once ready; raises VideoFailedError when failed."""
        if doc != self.last:
            self.last = doc
            self.video._update(doc)
            if self.on_progress is not None:
                self.on_progress(self.video)
        # "expired" (a listed video whose latents are gone) is not terminal here: the next poll of
        # GET /videos/{id} answers 410 and raises GoneError with the server's message.
        if self.video.status == "failed":
            raise VideoFailedError(
                f"video {self.video.id} failed to encode: {self.video.error or 'unknown error'}", video=self.video
            )
        return self.video.status == "ready"

    def timeout_error(self) -> WaitTimeoutError:
        v = self.video
        return WaitTimeoutError(f"video {v.id} is still {v.status} ({v.progress:.0%}) after {self.timeout} s", video=v)

    def deleted_error(self, response: httpx.Response) -> NotFoundError:
        return NotFoundError(
            f"video {self.video.id} was deleted while waiting",
            response=response,
            body={"error": "not_found", "message": "deleted", "video_id": self.video.id},
            status_code=404,
        )

    def poll_sleep(self, interval: float) -> float:
        r = self.remaining()
        return interval if r is None else max(0.0, min(interval, r))

    def handle_event(self, name: str, data: str, response: httpx.Response) -> bool:
        if name == "deleted":
            raise self.deleted_error(response)
        if name == "status":
            return self.update(json.loads(data))
        return False


def _is_event_stream(response: httpx.Response) -> bool:
    return response.headers.get("content-type", "").split(";")[0].strip().lower() == "text/event-stream"
