"""Helpers of the hardening tests: deployments of real processes (uvicorn API replicas, `fourrc
worker` processes, redis-server), API keys made with `fourrc keys`, tenant clients, videos."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import httpx
from live_server import Deployment, LiveServer, LiveWorker  # noqa: F401 (re-exported)
from support import ROOT, assert_error, msgpack_arrays, wait_status, write_synthetic_video  # noqa: F401

RESOLUTION = 112  # processed 84 x 112 from the 96 x 128 synthetic video
FRAMES = 3


def make_key(tenant: str) -> tuple[str, str]:
    """(key, keys-file line) from the real `fourrc keys new` command."""
    out = subprocess.run(
        [sys.executable, "-m", "fourrc.cli", "keys", "new", tenant],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    ).stdout.split()
    assert len(out) == 2 and out[1].startswith(f"{tenant}:sha256:"), out
    return out[0], out[1]


def client(url: str, key: str | None = None, timeout: float = 120) -> httpx.Client:
    headers = {"Authorization": f"Bearer {key}"} if key else {}
    return httpx.Client(base_url=url, headers=headers, timeout=timeout)


def upload(http: httpx.Client, path: Path, **params) -> httpx.Response:
    params.setdefault("max_frames", FRAMES)
    params.setdefault("resolution", RESOLUTION)
    return http.post("/videos", params=params, content=Path(path).read_bytes(), headers={"Content-Type": "video/mp4"})


def videos(tmp: Path, n: int, frames: int = FRAMES, **kw) -> list[Path]:
    """``n`` different short synthetic videos (different scenes, so different ids)."""
    return [write_synthetic_video(tmp / f"scene{seed}.mp4", seed=seed, frames=frames, **kw) for seed in range(1, n + 1)]
