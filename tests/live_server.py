"""Start and stop a real fourrc server (uvicorn subprocess, embedded mode) for tests.

Reusable outside tests/client::

    from live_server import LiveServer          # tests/ is on pytest's pythonpath

    with LiveServer(tmp_path, env={"FOURRC_MAX_UPLOAD_BYTES": "65536"}) as server:
        httpx.get(server.url + "/readyz")

Every ``FOURRC_*`` variable of the calling environment is dropped (so a developer's
FOURRC_REDIS_URL cannot turn it into Redis mode); ``env`` adds the test's own.  The ONNX heads
are exported into ``onnx_cache_dir`` (default ``$FOURRC_TEST_ONNX_CACHE_DIR`` or a folder under
``tmp_dir``); pass the same folder to several servers to export once, or set
``FOURRC_TEST_ONNX_CACHE_DIR=.cache/test-onnx`` to keep the export between runs (the server keys
it by checkpoint hash).  ``$FOURRC_TEST_SERVER_STARTUP_S`` (default 600) bounds the start-up.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
import uuid
from pathlib import Path

import httpx
from support import ROOT, free_port


class ServerFailed(RuntimeError):
    pass


class LiveServer:
    def __init__(
        self,
        tmp_dir: Path,
        env: dict[str, str] | None = None,
        *,
        onnx_cache_dir: Path | None = None,
        port: int | None = None,
        startup_timeout_s: float | None = None,
        threads: int = 1,
    ):
        self.tmp_dir = Path(tmp_dir)
        self.port = port or free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        # the first start exports the ONNX heads: minutes on two busy cores
        self.startup_timeout_s = startup_timeout_s or float(os.environ.get("FOURRC_TEST_SERVER_STARTUP_S", 600))
        cache = onnx_cache_dir or os.environ.get("FOURRC_TEST_ONNX_CACHE_DIR") or self.tmp_dir / "onnx"
        self.env = {k: v for k, v in os.environ.items() if not k.startswith("FOURRC_")}
        self.env.update(
            {
                "FOURRC_ONNX_CACHE_DIR": str(cache),
                "FOURRC_UPLOAD_DIR": str(self.tmp_dir / "uploads"),
                "FOURRC_ORT_THREADS": str(threads),
                "FOURRC_TORCH_THREADS": str(threads),
                "OMP_NUM_THREADS": str(threads),
                "PYTHONUNBUFFERED": "1",
                **(env or {}),
            }
        )
        self.log_path = self.tmp_dir / f"server-{self.port}.log"
        self.proc: subprocess.Popen | None = None

    def start(self) -> LiveServer:
        self.tmp_dir.mkdir(parents=True, exist_ok=True)
        log = open(self.log_path, "wb")
        cmd = [
            sys.executable,
            "-m",
            "uvicorn",
            "--factory",
            "fourrc.server.app:create_app",
            "--host",
            "127.0.0.1",
            "--port",
            str(self.port),
            "--log-level",
            "warning",
        ]
        self.proc = subprocess.Popen(cmd, cwd=ROOT, env=self.env, stdout=log, stderr=subprocess.STDOUT)
        log.close()
        return self

    def log_tail(self, n: int = 60) -> str:
        try:
            return "\n".join(self.log_path.read_text(errors="replace").splitlines()[-n:])
        except OSError:
            return ""

    def wait_ready(self) -> LiveServer:
        """Poll /readyz until 200; raise ServerFailed (with the log) if the process dies, start-up
        fails or the timeout passes."""
        deadline = time.monotonic() + self.startup_timeout_s
        last = "no answer"
        with httpx.Client(timeout=5) as http:
            while time.monotonic() < deadline:
                if self.proc is None or self.proc.poll() is not None:
                    raise ServerFailed(
                        f"fourrc server exited ({self.proc and self.proc.returncode}):\n{self.log_tail()}"
                    )
                try:
                    r = http.get(self.url + "/readyz")
                    if r.status_code == 200:
                        return self
                    last = r.text
                    checks = (
                        r.json().get("checks", {})
                        if r.headers.get("content-type", "").startswith("application/json")
                        else {}
                    )
                    if str(checks.get("model", "")).startswith("failed"):
                        raise ServerFailed(f"fourrc server start-up failed: {checks['model']}\n{self.log_tail()}")
                except httpx.TransportError as exc:
                    last = repr(exc)
                time.sleep(0.25)
        raise ServerFailed(f"fourrc server not ready after {self.startup_timeout_s} s ({last}):\n{self.log_tail()}")

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(20)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(10)
        self.proc = None

    def __enter__(self) -> LiveServer:
        self.start()
        try:
            return self.wait_ready()
        except BaseException:
            self.stop()
            raise

    def __exit__(self, *exc) -> None:
        self.stop()


class LiveWorker:
    """A ``fourrc worker`` subprocess (Redis mode), with the same environment rules as LiveServer."""

    def __init__(self, tmp_dir: Path, env: dict[str, str], *, name: str, threads: int = 1):
        self.tmp_dir = Path(tmp_dir)
        self.name = name
        self.env = {k: v for k, v in os.environ.items() if not k.startswith("FOURRC_")}
        self.env.update(
            {"FOURRC_TORCH_THREADS": str(threads), "OMP_NUM_THREADS": str(threads), "PYTHONUNBUFFERED": "1", **env}
        )
        self.log_path = self.tmp_dir / f"worker-{name}.log"
        self.proc: subprocess.Popen | None = None

    def start(self) -> LiveWorker:
        self.tmp_dir.mkdir(parents=True, exist_ok=True)
        log = open(self.log_path, "ab")
        cmd = [sys.executable, "-m", "fourrc.cli", "worker", "--name", self.name]
        self.proc = subprocess.Popen(cmd, cwd=ROOT, env=self.env, stdout=log, stderr=subprocess.STDOUT)
        log.close()
        return self

    def wait_started(self, timeout_s: float = 120.0) -> LiveWorker:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise ServerFailed(f"worker {self.name} exited:\n{self.log_path.read_text(errors='replace')}")
            if f"worker {self.name} ready" in self.log_path.read_text(errors="replace"):
                return self
            time.sleep(0.1)
        raise ServerFailed(f"worker {self.name} not ready after {timeout_s} s")

    def kill(self) -> None:
        """SIGKILL: the worker dies mid-job without handing anything back."""
        if self.proc is not None and self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait(10)

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(40)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(10)
        self.proc = None


class Deployment:
    """API replicas and ``fourrc worker`` processes on Redis, under a key prefix of their own
    (cleaned up at exit); the upload folder is shared by replicas and workers."""

    def __init__(
        self,
        tmp: Path,
        redis_url: str,
        *,
        apis: int = 1,
        env: dict[str, str] | None = None,
        state_redis_url: str | None = None,
    ):
        self.tmp = Path(tmp)
        self.prefix = f"fourrc-test-{uuid.uuid4().hex[:8]}"
        self.upload_dir = self.tmp / "uploads"  # shared by API replicas and workers
        self.env = {
            "FOURRC_REDIS_URL": redis_url,
            "FOURRC_KEY_PREFIX": self.prefix,
            "FOURRC_UPLOAD_DIR": str(self.upload_dir),
            "FOURRC_JOB_CLAIM_IDLE_MS": "2000",
            "FOURRC_JOB_HEARTBEAT_MS": "300",
            **(env or {}),
        }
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

    def start(self, ready: bool = True) -> Deployment:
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

        for url in {
            self.env["FOURRC_REDIS_URL"],
            self.env.get("FOURRC_STATE_REDIS_URL") or self.env["FOURRC_REDIS_URL"],
        }:
            try:
                r = redis.Redis.from_url(url, socket_connect_timeout=1)
                keys = list(r.scan_iter(match=f"{self.prefix}:*"))
                if keys:
                    r.delete(*keys)
                r.close()
            except redis.RedisError:
                pass
