"""Helpers shared by the test modules: paths, free ports, redis-server processes."""

from __future__ import annotations

import shutil
import socket
import subprocess
import time
from pathlib import Path

import httpx
import pytest

ROOT = Path(__file__).resolve().parents[1]
TEST_DATA = ROOT / "tests" / "data"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _ping(port: int, timeout: float = 0.2) -> bool:
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=timeout) as s:
            s.sendall(b"PING\r\n")
            return s.recv(16).startswith(b"+PONG")
    except OSError:
        return False


class RedisServer:
    """A redis-server process of our own on a free port."""

    def __init__(self, *args: str, port: int | None = None):
        if shutil.which("redis-server") is None:
            pytest.skip("redis-server is not installed")
        self.port = port or free_port()
        self.args = [
            "redis-server",
            "--port",
            str(self.port),
            "--bind",
            "127.0.0.1",
            "--save",
            "",
            "--appendonly",
            "no",
            *args,
        ]
        self.proc: subprocess.Popen | None = None
        self.start()

    @property
    def url(self) -> str:
        return f"redis://127.0.0.1:{self.port}/0"

    def start(self) -> None:
        self.proc = subprocess.Popen(self.args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 10
        while not _ping(self.port):
            if time.monotonic() > deadline or self.proc.poll() is not None:
                raise RuntimeError(f"redis-server did not start: {self.args}")
            time.sleep(0.05)

    def stop(self) -> None:
        if self.proc and self.proc.poll() is None:
            self.proc.terminate()
            self.proc.wait(10)
        self.proc = None


def write_synthetic_video(
    path: Path, seed: int = 3, frames: int = 6, height: int = 96, width: int = 128, fps: float = 12.0
) -> Path:
    """A short rendered dynamic scene (fourrc.synth) as an mp4 (OpenCV, mp4v)."""
    import cv2

    from fourrc.synth import generate_scene

    scene = generate_scene(seed, frames, height, width)
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), fps, (width, height))
    assert writer.isOpened()
    for rgb in scene.rgb:
        writer.write(cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    writer.release()
    return path


def metric_value(text: str, name: str, labels: str = "") -> float:
    """A sample of a Prometheus text exposition (0 when absent)."""
    prefix = name + (("{" + labels + "}") if labels else "")
    total = 0.0
    for line in text.splitlines():
        if line.startswith(prefix + " ") or (not labels and line.startswith(name + "{")):
            total += float(line.rsplit(" ", 1)[1])
    return total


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


def msgpack_arrays(r: httpx.Response):
    import msgpack

    from fourrc import arrays

    assert r.status_code == 200, r.text
    return arrays.decode_tree(msgpack.unpackb(r.content))


def readme_block(name: str, doc: str = "README.md") -> str:
    """The text of ``doc`` (a markdown file, relative to the repository root) between
    ``<!-- NAME:begin -->`` and ``<!-- NAME:end -->``: blocks a test keeps current."""
    text = (ROOT / doc).read_text()
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    assert begin in text and end in text, f"{doc} has no {name} block"
    return text[text.index(begin) + len(begin) : text.index(end)].strip("\n")
