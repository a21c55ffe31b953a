"""Helpers of the hardening tests: deployments of real processes (uvicorn API replicas, `fourrc
worker` processes, redis-server), API keys made with `fourrc keys`, tenant clients, videos."""

from __future__ import annotations

import subprocess
import sys
import time
import uuid
from pathlib import Path

import httpx
import numpy as np

from live_server import LiveServer, LiveWorker
from support import ROOT, write_synthetic_video

RESOLUTION = 112  # processed 84 x 112 from the 96 x 128 synthetic video
FRAMES = 3


def make_key(tenant: str) -> tuple[str, str]:
    """(key, keys-file line) from the real `fourrc keys new` command."""
    out = subprocess.run([sys.executable, "-m", "fourrc.cli", "keys", "new", tenant], cwd=ROOT, check=True,
                         capture_output=True, text=True).stdout.split()
    assert len(out) == 2 and out[1].startswith(f"{tenant}:sha256:"), out
    return out[0], out[1]


def client(url: str, key: str | None = None, timeout: float = 120) -> httpx.Client:
    headers = {"Authorization": f"Bearer {key}"} if key else {}
    return httpx.Client(base_url=url, headers=headers, timeout=timeout)


def upload(http: httpx.Client, path: Path, **params) -> httpx.Response:
    params.setdefault("max_frames", FRAMES)
    params.setdefault("resolution", RESOLUTION)
    return http.post("/videos", params=params, content=Path(path).read_bytes(), headers={"Content-Type": "video/mp4"})


def wait_status(http: httpx.Client, video_id: str, want=("ready",), timeout: float = 300) -> dict:
    deadline = time.monotonic() + timeout
    doc: dict = {}
    while time.monotonic() < deadline:
        r = http.get(f"/videos/{video_id}")
        if r.status_code == 200:
            doc = r.json()
            if doc["status"] in want:
                return doc
            assert doc["status"] not in ("ready", "failed"), doc
        time.sleep(0.2)
    raise AssertionError(f"video {video_id} never reached {want}: {doc}")


def assert_error(r: httpx.Response, status: int, code: str | None = None) -> dict:
    assert r.status_code == status, (r.status_code, r.text)
    assert r.headers["content-type"].startswith("application/json"), r.headers
    body = r.json()
    assert set(body) >= {"error", "message"} and body["message"], body
    if code is not None:
        assert body["error"] == code, body
    return body


def videos(tmp: Path, n: int, frames: int = FRAMES, **kw) -> list[Path]:
    """``n`` different short synthetic videos (different scenes, so different ids)."""
    return [write_synthetic_video(tmp / f"scene{seed}.mp4", seed=seed, frames=frames, **kw) for seed in range(1, n + 1)]


def msgpack_arrays(r: httpx.Response):
    import msgpack

    def arrays(doc):
        if isinstance(doc, dict) and set(doc) == {"dtype", "shape", "data"}:
            return np.frombuffer(doc["data"], dtype=np.dtype(doc["dtype"])).reshape(doc["shape"])
        if isinstance(doc, dict):
            return {k: arrays(v) for k, v in doc.items()}
        if isinstance(doc, list):
            return [arrays(v) for v in doc]
        return doc

    assert r.status_code == 200, r.text
    return arrays(msgpack.unpackb(r.content))


class Deployment:
    """API replicas and workers on Redis under a key prefix of their own (cleaned up at exit)."""

    def __init__(self, tmp: Path, redis_url: str, *, apis: int = 1, env: dict[str, str] | None = None,
                 state_redis_url: str | None = None):
        self.tmp = Path(tmp)
        self.prefix = f"fourrc-hard-{uuid.uuid4().hex[:8]}"
        self.upload_dir = self.tmp / "uploads"  # shared by API replicas and workers
        self.env = {"FOURRC_REDIS_URL": redis_url, "FOURRC_KEY_PREFIX": self.prefix,
                    "FOURRC_UPLOAD_DIR": str(self.upload_dir),
                    "FOURRC_JOB_CLAIM_IDLE_MS": "2000", "FOURRC_JOB_HEARTBEAT_MS": "300", **(env or {})}
        if state_redis_url:
            self.env["FOURRC_STATE_REDIS_URL"] = state_redis_url
        self.apis = [LiveServer(self.tmp / f"api{i}", env=dict(self.env)) for i in range(apis)]
        self.workers: list[LiveWorker] = []

    @property
    def url(self) -> str:
        return self.apis[0].url

    def worker(self, name: str, **env: str) -> LiveWorker:
        w = LiveWorker(self.tmp, env={**self.env, **env}, name=name)
        self.workers.append(w)
        return w.start()

    def start(self, ready: bool = True) -> "Deployment":
        for api in self.apis:
            api.start()
        if ready:
            for api in self.apis:
                api.wait_ready()
        return self

    def stop(self) -> None:
        for p in [*self.apis, *self.workers]:
            p.stop()
        import redis

        for url in {self.env["FOURRC_REDIS_URL"], self.env.get("FOURRC_STATE_REDIS_URL") or self.env["FOURRC_REDIS_URL"]}:
            try:
                r = redis.Redis.from_url(url, socket_connect_timeout=1)
                keys = list(r.scan_iter(match=f"{self.prefix}:*"))
                if keys:
                    r.delete(*keys)
                r.close()
            except redis.RedisError:
                pass
