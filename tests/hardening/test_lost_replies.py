"""A Redis reply lost on the wire (the command ran, the connection dropped before its answer):
an API replica whose state Redis is behind a TCP proxy that can lose one chosen reply, a
`fourrc worker` on the state Redis directly.

The upload's job creation (one Lua script: the record and its stream message) ran, but its
reply was lost: POST /videos answers 503.  The upload file must stay when the outcome is unknown:
deleting it would leave the job it created to be failed by the worker as undecodable (and a
client retry that met it while encoding would be answered 200 with that doomed job).  The job
ends ready."""

from __future__ import annotations

import hashlib
import socket
import threading

import pytest
import redis
from hardening_support import Deployment, assert_error, client, upload, videos, wait_status
from support import free_port

from fourrc.server.jobs.records import _CREATE

pytestmark = pytest.mark.redis


class LossyProxy:
    """Forwards TCP to ``target``.  After :meth:`lose_reply_to` the next request chunk that
    contains ``marker`` is forwarded (the server runs it), and its reply is swallowed and both
    sides of that connection closed, as a network blip would."""

    def __init__(self, target: tuple[str, int]):
        self.target, self.port = target, free_port()
        self._marker: bytes | None = None
        self.lost = threading.Event()
        self._listener = socket.create_server(("127.0.0.1", self.port))
        threading.Thread(target=self._accept, daemon=True).start()

    def lose_reply_to(self, marker: bytes) -> None:
        self._marker = marker

    def _accept(self) -> None:
        while True:
            try:
                conn, _ = self._listener.accept()
            except OSError:
                return
            upstream = socket.create_connection(self.target)
            doomed = threading.Event()
            threading.Thread(target=self._up, args=(conn, upstream, doomed), daemon=True).start()
            threading.Thread(target=self._down, args=(upstream, conn, doomed), daemon=True).start()

    def _up(self, src, dst, doomed) -> None:
        try:
            while data := src.recv(1 << 16):
                if self._marker is not None and self._marker in data:
                    self._marker = None
                    doomed.set()
                dst.sendall(data)
        except OSError:
            pass

    def _down(self, src, dst, doomed) -> None:
        try:
            while data := src.recv(1 << 16):
                if doomed.is_set():  # the reply of the marked request: lose it
                    self.lost.set()
                    break
                dst.sendall(data)
        except OSError:
            pass
        for s in (src, dst):
            try:
                s.close()
            except OSError:
                pass

    def close(self) -> None:
        self._listener.close()


def test_an_upload_whose_job_creation_reply_was_lost_still_encodes(tmp_path, redis_url):
    host, port = redis_url.split("//")[1].split("/")[0].split(":")
    proxy = LossyProxy((host, int(port)))
    d = Deployment(tmp_path, redis_url, state_redis_url=f"redis://127.0.0.1:{proxy.port}/0")
    try:
        d.start()
        # load the script first, so that the API's EVALSHA runs it (no NOSCRIPT round trip)
        sha = redis.Redis.from_url(redis_url).script_load(_CREATE)
        assert sha == hashlib.sha1(_CREATE.encode()).hexdigest()
        clip = videos(tmp_path, 1)[0]
        with client(d.url) as http:
            proxy.lose_reply_to(sha.encode())
            r = upload(http, clip)
            assert proxy.lost.is_set()
            assert_error(r, 503, "unavailable")
            listed = http.get("/videos").json()["videos"]  # the job exists: created before the loss
            assert len(listed) == 1, listed
            d.worker("w", FOURRC_STATE_REDIS_URL=redis_url).wait_started()  # after the request ended
            doc = wait_status(http, listed[0]["id"], want=("ready", "failed"))
            assert doc["status"] == "ready", doc
            again = upload(http, clip)  # the client's retry finds the encoded video
            assert again.status_code == 200 and again.json()["id"] == doc["id"]
            assert http.get("/query", params={"video_id": doc["id"], "source": 0}).status_code == 200
    finally:
        d.stop()
        proxy.close()
