"""Fixtures of the SDK tests: a real fourrc server (uvicorn subprocess, embedded mode), a short
real video made with OpenCV, and that video uploaded and encoded once per session."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))  # helpers, scripted_server

from helpers import FRAMES, MAX_UPLOAD_BYTES, RESOLUTION, make_video
from live_server import LiveServer


@pytest.fixture(scope="session")
def sample_video(tmp_path_factory) -> Path:
    path = make_video(tmp_path_factory.mktemp("video") / "square.mp4")
    assert 0 < path.stat().st_size < MAX_UPLOAD_BYTES
    return path


@pytest.fixture(scope="session")
def fourrc_server(tmp_path_factory):
    with LiveServer(
        tmp_path_factory.mktemp("fourrc-server"), env={"FOURRC_MAX_UPLOAD_BYTES": str(MAX_UPLOAD_BYTES)}
    ) as server:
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
