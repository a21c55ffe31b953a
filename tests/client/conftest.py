"""Fixtures of the SDK tests: a real fourrc server (uvicorn subprocess, embedded mode), a short
real video made with OpenCV, and that video uploaded and encoded once per session."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))  # live_server, scripted_server

from live_server import LiveServer  # noqa: E402

# Small enough to see 413 with a junk body that uvicorn reads in one go (< its 64 KiB buffer),
# large enough for the test video.
MAX_UPLOAD_BYTES = 40_000
RESOLUTION = 112  # processed long side: 112 x 84 frames, fast encodes with the tiny model
FRAMES = 8


def make_video(path: Path, frames: int = FRAMES, size: tuple[int, int] = (64, 80), fps: float = 10.0) -> Path:
    """An mp4 (mp4v) of a bright square moving right over a textured background."""
    import cv2

    H, W = size
    yy, xx = np.mgrid[0:H, 0:W]
    background = np.stack([(xx * 3) % 256, (yy * 4) % 256, ((xx + yy) * 2) % 256], axis=-1).astype(np.uint8)
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), fps, (W, H))
    assert writer.isOpened()
    for i in range(frames):
        img = background.copy()
        x0 = 8 + 6 * i
        img[20:40, x0:x0 + 16] = (255, 255, 255)
        writer.write(img)
    writer.release()
    return path


@pytest.fixture(scope="session")
def sample_video(tmp_path_factory) -> Path:
    path = make_video(tmp_path_factory.mktemp("video") / "square.mp4")
    assert 0 < path.stat().st_size < MAX_UPLOAD_BYTES
    return path


@pytest.fixture(scope="session")
def fourrc_server(tmp_path_factory):
    with LiveServer(tmp_path_factory.mktemp("fourrc-server"),
                    env={"FOURRC_MAX_UPLOAD_BYTES": str(MAX_UPLOAD_BYTES)}) as server:
        yield server


@pytest.fixture(scope="session")
def client(fourrc_server):
    from fourrc.client import Client

    with Client(fourrc_server.url, timeout=60) as c:
        yield c


@pytest.fixture(scope="session")
def video(client, sample_video):
    """The sample video, uploaded and encoded (shared by the read-only tests: never delete it)."""
    return client.upload(sample_video, max_frames=FRAMES, resolution=RESOLUTION).wait(timeout=120)
