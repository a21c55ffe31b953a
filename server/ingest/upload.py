"""Receive an upload straight to disk while hashing it, never holding it in memory.

Accepted bodies: the raw video (``video/*``, ``application/octet-stream`` or no content type) or
``multipart/form-data`` with the video in a file part (field ``file``, or the first file part).
Multipart is parsed as it streams (python-multipart), so the video is written once, not spooled
to a temporary file first as Starlette's form parser would.
"""

from __future__ import annotations

import hashlib
import os
import uuid
from dataclasses import dataclass
from pathlib import Path

from python_multipart.multipart import MultipartParser, parse_options_header
from starlette.requests import ClientDisconnect, Request

from fourrc.server.errors import BadRequest, TooLarge, UnsupportedMediaType

RAW_TYPES = {"application/octet-stream", ""}


@dataclass
class ReceivedUpload:
    path: Path
    sha256: str
    nbytes: int
    filename: str | None

    def discard(self) -> None:
        self.path.unlink(missing_ok=True)


class _Sink:
    """The destination file, the running hash and the size limit."""

    def __init__(self, path: Path, max_bytes: int):
        self.path = path
        self.max_bytes = max_bytes
        self.hash = hashlib.sha256()
        self.nbytes = 0
        self.file = open(path, "wb")

    def write(self, data: bytes | memoryview) -> None:
        self.nbytes += len(data)
        if self.nbytes > self.max_bytes:
            raise TooLarge(f"upload exceeds the limit of {self.max_bytes} bytes", limit_bytes=self.max_bytes)
        self.hash.update(data)
        self.file.write(data)


def _too_large_early(request: Request, max_bytes: int) -> None:
    length = request.headers.get("content-length")
    if length is not None and length.isdigit() and int(length) > max_bytes:
        raise TooLarge(f"upload of {length} bytes exceeds the limit of {max_bytes} bytes", limit_bytes=max_bytes)


async def receive_upload(request: Request, upload_dir: Path, max_bytes: int) -> ReceivedUpload:
    """Stream the request body to ``upload_dir``; raise the documented 4xx on a bad body."""
    ctype, params = parse_options_header(request.headers.get("content-type", ""))
    ctype = ctype.decode("latin-1").lower()  # header bytes are latin-1 (RFC 9110); a stray byte is a 415, not a 500
    multipart = ctype == "multipart/form-data"
    if not (multipart or ctype in RAW_TYPES or ctype.startswith("video/")):
        raise UnsupportedMediaType(
            f"unsupported content type {ctype!r}: send the video as the body (video/*, "
            "application/octet-stream) or as multipart/form-data with a 'file' part"
        )
    _too_large_early(request, max_bytes)
    upload_dir.mkdir(parents=True, exist_ok=True)
    path = upload_dir / f"upload-{uuid.uuid4().hex}.part"
    sink = _Sink(path, max_bytes)
    filename = None
    try:
        if multipart:
            filename = await _receive_multipart(request, sink, params.get(b"boundary"))
        else:
            async for chunk in request.stream():
                sink.write(chunk)
        sink.file.close()
        if sink.nbytes == 0:
            raise BadRequest("the upload is empty", code="empty_body")
    except ClientDisconnect:
        sink.file.close()
        path.unlink(missing_ok=True)
        raise BadRequest("the client disconnected before the upload finished", code="incomplete_upload") from None
    except BaseException:
        sink.file.close()
        path.unlink(missing_ok=True)
        raise
    final = path.with_suffix(".video")
    os.replace(path, final)  # only complete uploads leave the .part name
    return ReceivedUpload(path=final, sha256=sink.hash.hexdigest(), nbytes=sink.nbytes, filename=filename)


class _FilePart:
    """The multipart parser's callbacks: the video's part goes to ``sink``, the others nowhere."""

    CALLBACKS = (
        "on_part_begin",
        "on_header_field",
        "on_header_value",
        "on_header_end",
        "on_headers_finished",
        "on_part_data",
        "on_part_end",
        "on_end",
    )

    def __init__(self, sink: _Sink):
        self.sink = sink
        self.headers: dict[str, bytes] = {}
        self.field, self.value = b"", b""
        self.target = False  # the part being parsed is the video
        self.taken = False  # the video's part has begun
        self.filename: str | None = None
        self.done = False  # the closing boundary was read

    def callbacks(self) -> dict:
        return {name: getattr(self, name) for name in self.CALLBACKS}

    def on_part_begin(self):
        self.headers = {}

    def on_header_field(self, data, start, end):
        self.field += data[start:end]

    def on_header_value(self, data, start, end):
        self.value += data[start:end]

    def on_header_end(self):
        self.headers[self.field.decode("latin-1").lower()] = self.value
        self.field, self.value = b"", b""

    def on_headers_finished(self):
        _, disp = parse_options_header(self.headers.get("content-disposition", b""))
        is_file = b"filename" in disp
        name = disp.get(b"name", b"")
        # The video is the part named "file", else the first part that carries a file name.
        self.target = not self.taken and (name == b"file" or is_file)
        if self.target:
            self.taken = True
            fn = disp.get(b"filename")
            self.filename = fn.decode("utf-8", "replace") if fn else None

    def on_part_data(self, data, start, end):
        if self.target:
            self.sink.write(data[start:end])

    def on_part_end(self):
        self.target = False

    def on_end(self):
        self.done = True


async def _receive_multipart(request: Request, sink: _Sink, boundary: bytes | None) -> str | None:
    if not boundary:
        raise BadRequest("multipart/form-data without a boundary", code="bad_multipart")
    part = _FilePart(sink)
    parser = MultipartParser(boundary, part.callbacks())
    try:
        async for chunk in request.stream():
            parser.write(chunk)
        parser.finalize()
    except (TooLarge, ClientDisconnect):
        raise
    except Exception as exc:  # python-multipart raises its own parse errors
        raise BadRequest(f"malformed multipart body: {exc}", code="bad_multipart") from exc
    if not part.taken:
        raise BadRequest("multipart body has no 'file' part", code="bad_multipart")
    if not part.done:  # no closing boundary: the body was cut short
        raise BadRequest("multipart body ends before its closing boundary", code="bad_multipart")
    return part.filename
