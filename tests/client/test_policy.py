"""The SDK's transport policy (retries, Retry-After, replay of uploads, timeouts, error mapping,
headers) against a real scripted HTTP server on a free port: real sockets, no mocked HTTP."""

from __future__ import annotations

import io
import time

import msgpack
import numpy as np
import pytest
from scripted_server import Answer, ScriptedServer
from support import free_port

from fourrc.client import (
    APIConnectionError,
    APIStatusError,
    APITimeoutError,
    AsyncClient,
    AuthenticationError,
    BadRequestError,
    Client,
    GoneError,
    InternalServerError,
    NotFoundError,
    NotReadyError,
    RateLimitedError,
    ServerUnavailableError,
    TooLargeError,
    UnsupportedMediaTypeError,
)

VIDEO_DOC = {
    "id": "v1",
    "status": "ready",
    "stage": "done",
    "progress": 1.0,
    "error": None,
    "attempts": 1,
    "frame_count": 2,
    "timestamps": [0.0, 0.5],
    "image_size": [28, 42],
    "patch_grid": [2, 3],
    "source_size": [64, 96],
    "sampling": {"max_frames": 2},
    "resolution": 42,
    "model": {"hash": "abc", "preset": "tiny", "trained": False, "motion": True},
    "upload_bytes": 10,
    "created_at": 1.0,
    "updated_at": 2.0,
    "expires_at": None,
    "encode_seconds": 0.1,
}
BUSY = Answer(503, {"error": "unavailable", "message": "busy"}, {"Retry-After": "1"})
BUSY_NOW = Answer(503, {"error": "unavailable", "message": "busy"}, {"Retry-After": "0"})


def test_retry_on_503_honours_retry_after():
    with ScriptedServer([BUSY, BUSY, Answer(200, VIDEO_DOC)]) as srv, Client(srv.url, max_retries=2) as client:
        started = time.monotonic()
        video = client.get_video("v1")
        elapsed = time.monotonic() - started
    assert video.id == "v1" and video.status == "ready"
    assert srv.attempts == 3
    assert elapsed >= 2.0, elapsed  # two waits of Retry-After: 1
    gaps = [b.at - a.at for a, b in zip(srv.received, srv.received[1:])]
    assert all(g >= 1.0 for g in gaps), gaps
    assert all(r.path == "/videos/v1" for r in srv.received)


def test_retries_exhausted_raises_with_server_code():
    with ScriptedServer([Answer(429, {"error": "rate_limited", "message": "slow down"}, {"Retry-After": "1"})]) as srv:
        with Client(srv.url, max_retries=1) as client, pytest.raises(RateLimitedError) as info:
            client.get_video("v1")
    assert srv.attempts == 2
    err = info.value
    assert (err.status_code, err.code, err.message, err.retry_after) == (429, "rate_limited", "slow down", 1.0)


def test_no_retry_on_client_errors():
    with ScriptedServer(
        [Answer(404, {"error": "not_found", "message": "no video with id v1", "video_id": "v1"})]
    ) as srv:
        with Client(srv.url, max_retries=3) as client, pytest.raises(NotFoundError) as info:
            client.get_video("v1")
    assert srv.attempts == 1
    assert info.value.video_id == "v1" and info.value.response.status_code == 404


def test_too_long_retry_after_is_not_waited_for():
    long_busy = Answer(503, {"error": "unavailable", "message": "maintenance"}, {"Retry-After": "3600"})
    with ScriptedServer([long_busy]) as srv, Client(srv.url) as client, pytest.raises(ServerUnavailableError):
        client.get_video("v1")
    assert srv.attempts == 1


@pytest.mark.anyio
async def test_async_retry_on_503_honours_retry_after(anyio_backend):
    with ScriptedServer([BUSY, BUSY, Answer(200, VIDEO_DOC)]) as srv:
        async with AsyncClient(srv.url, max_retries=2) as client:
            started = time.monotonic()
            video = await client.get_video("v1")
            elapsed = time.monotonic() - started
    assert video.frame_count == 2 and srv.attempts == 3 and elapsed >= 2.0


def test_replayable_upload_is_retried_with_the_whole_body(tmp_path):
    data = bytes(range(256)) * 40  # 10240 bytes
    path = tmp_path / "clip.mp4"
    path.write_bytes(data)
    for source in (data, path, io.BytesIO(data)):
        seen = []
        with ScriptedServer([BUSY_NOW, Answer(202, VIDEO_DOC)]) as srv, Client(srv.url) as client:
            client.upload(
                source, max_frames=2, chunk_size=4096, on_progress=lambda s, t, seen=seen: seen.append((s, t))
            )
        assert srv.attempts == 2
        assert [r.body for r in srv.received] == [data, data]
        assert all(r.headers["Content-Length"] == str(len(data)) for r in srv.received)
        assert srv.received[0].path == "/videos?max_frames=2"
        assert seen[-1] == (len(data), len(data)) and seen.count((len(data), len(data))) == 2  # once per attempt
    assert srv.received[0].headers["Content-Type"] == "application/octet-stream"  # BytesIO: no name


def test_one_shot_upload_is_not_retried():
    chunks = [b"a" * 1000, b"b" * 1000]
    with ScriptedServer([BUSY_NOW, Answer(202, VIDEO_DOC)]) as srv, Client(srv.url) as client:
        with pytest.raises(ServerUnavailableError):
            client.upload(iter(chunks))
    assert srv.attempts == 1
    assert srv.received[0].body == b"".join(chunks)
    assert srv.received[0].headers.get("Transfer-Encoding") == "chunked"


@pytest.mark.anyio
async def test_async_upload_async_iterable_and_progress(anyio_backend):
    async def gen():
        for i in range(3):
            yield bytes([i]) * 500

    seen = []
    with ScriptedServer([Answer(202, VIDEO_DOC)]) as srv:
        async with AsyncClient(srv.url) as client:
            video = await client.upload(gen(), on_progress=lambda s, t: seen.append((s, t)))
    assert video.id == "v1"
    assert srv.received[0].body == b"\x00" * 500 + b"\x01" * 500 + b"\x02" * 500
    assert seen == [(500, None), (1000, None), (1500, None)]


def test_connection_error_is_retried_then_raised():
    port = free_port()  # nothing listens there
    with Client(f"http://127.0.0.1:{port}", max_retries=1, timeout=2) as client:
        started = time.monotonic()
        with pytest.raises(APIConnectionError) as info:
            client.get_video("v1")
    assert not isinstance(info.value, APITimeoutError)
    assert time.monotonic() - started >= 0.3  # one backoff (0.5 s minus jitter)


def test_delete_replayed_after_a_lost_answer_takes_404_as_done():
    """The first DELETE times out after reaching the server (it deleted the video); the replay's
    404 means done.  A 404 with no earlier attempt that could have deleted it is still an error."""
    gone = Answer(404, {"error": "not_found", "message": "no video with id v1"})
    with ScriptedServer([Answer(204, None, delay_s=1.0), gone]) as srv:
        with Client(srv.url, timeout=0.3, max_retries=2) as client:
            assert client.delete_video("v1") is None
        assert [r.method for r in srv.received] == ["DELETE", "DELETE"]
    with ScriptedServer([BUSY_NOW, gone]) as srv:  # a 503 did nothing: the 404 stands
        with Client(srv.url, max_retries=2) as client, pytest.raises(NotFoundError):
            client.delete_video("v1")


def test_timeout_maps_to_api_timeout_error():
    with ScriptedServer([Answer(200, VIDEO_DOC, delay_s=1.5)]) as srv:
        with Client(srv.url, timeout=0.3, max_retries=0) as client, pytest.raises(APITimeoutError):
            client.get_video("v1")
        assert srv.attempts == 1


@pytest.mark.parametrize(
    "status,cls,code",
    [
        (400, BadRequestError, "empty_body"),
        (422, BadRequestError, "invalid_fields"),
        (401, AuthenticationError, "unauthorized"),
        (404, NotFoundError, "not_found"),
        (409, NotReadyError, "not_ready"),
        (410, GoneError, "gone"),
        (413, TooLargeError, "too_large"),
        (415, UnsupportedMediaTypeError, "unsupported_media_type"),
        (500, InternalServerError, "internal_error"),
        (418, APIStatusError, "teapot"),
    ],
)
def test_status_maps_to_exception(status, cls, code):
    with ScriptedServer([Answer(status, {"error": code, "message": f"told {status}"})]) as srv:
        with Client(srv.url, max_retries=0) as client, pytest.raises(cls) as info:
            client.get_video("v1")
    err = info.value
    assert type(err) is cls and err.status_code == status and err.code == code
    assert err.message.startswith(f"told {status}")
    assert str(status) in str(err)


def test_non_json_error_body_still_maps():
    with ScriptedServer([Answer(502, b"<html>bad gateway</html>")]) as srv:
        with Client(srv.url, max_retries=0) as client, pytest.raises(InternalServerError) as info:
            client.get_video("v1")
    assert info.value.code == "http_error" and "bad gateway" in info.value.message


def test_gone_message_tells_to_upload_again():
    with ScriptedServer([Answer(410, {"error": "gone", "message": "video v1 is no longer cached"})]) as srv:
        with Client(srv.url) as client, pytest.raises(GoneError) as info:
            client.get_video("v1")
    assert "upload" in info.value.message


def test_headers_env_defaults_and_msgpack_arrays(monkeypatch):
    depth = np.arange(6, dtype=np.float32).reshape(2, 3)
    doc = {
        "video_id": "v1",
        "source": 0,
        "target": 0,
        "target_time": 0.0,
        "requested_time": None,
        "fields": {"depth": {"dtype": "<f4", "shape": [2, 3], "data": depth.tobytes()}},
    }
    answer = Answer(200, msgpack.packb(doc, use_bin_type=True), {"Content-Type": "application/msgpack"})
    with ScriptedServer([Answer(200, VIDEO_DOC), answer]) as srv:
        monkeypatch.setenv("FOURRC_BASE_URL", srv.url)
        monkeypatch.setenv("FOURRC_API_KEY", "sekret")
        with Client() as client:
            video = client.get_video("v1")
            g = video.geometry(0, fields=["depth"])
    assert srv.received[0].headers["Authorization"] == "Bearer sekret"
    assert srv.received[0].headers["User-Agent"].startswith("fourrc-python/")
    assert srv.received[1].path == "/query?video_id=v1&source=0&fields=depth"
    assert "application/msgpack" in srv.received[1].headers["Accept"]
    assert isinstance(g.depth, np.ndarray) and g.depth.dtype == np.float32
    np.testing.assert_array_equal(g.depth, depth)
    assert g.points is None and g.fields.keys() == {"depth"}


def test_upload_content_type_from_suffix(tmp_path):
    for name, expected in (
        ("a.mp4", "video/mp4"),
        ("b.MOV", "video/quicktime"),
        ("c.bin", "application/octet-stream"),
        ("d.png", "application/octet-stream"),
    ):
        path = tmp_path / name
        path.write_bytes(b"x" * 10)
        with ScriptedServer([Answer(202, VIDEO_DOC)]) as srv, Client(srv.url) as client:
            client.upload(path)
        assert srv.received[0].headers["Content-Type"] == expected, name


def test_injected_http_client_is_not_closed():
    import httpx

    with ScriptedServer([Answer(200, VIDEO_DOC)]) as srv:
        http = httpx.Client()
        with Client(srv.url, http_client=http) as client:
            client.with_options(max_retries=0).get_video("v1")
        assert not http.is_closed
        http.close()


def test_waiting_on_a_listed_expired_video_raises_gone():
    """A listing shows a video whose latents expired as ``expired``; waiting on it asks the server,
    whose 410 becomes GoneError (it used to be listed as ready)."""
    expired = {**VIDEO_DOC, "status": "expired", "expires_at": 1.5}
    listing = Answer(200, {"videos": [expired], "total": 1, "limit": 100, "offset": 0})
    gone = Answer(410, {"error": "gone", "message": "video v1 is no longer cached: upload it again"})
    with ScriptedServer([listing, gone]) as srv:
        with Client(srv.url, max_retries=0) as client:
            (video,) = client.list_videos()
            assert video.is_expired and video.is_terminal and not video.is_ready
            with pytest.raises(GoneError):
                video.wait(timeout=5)
