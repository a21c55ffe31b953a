"""Blocking work in fourrc's daemon threads (fourrc.server.threads): what ``fourrc serve`` and
``fourrc worker`` look at before they leave with os._exit."""

from __future__ import annotations

import asyncio
import threading

import pytest

from fourrc.server import threads

pytestmark = pytest.mark.anyio


async def test_result_exception_and_a_cancelled_wait_that_leaves_the_thread_running():
    other = threading.Event()
    bystander = threading.Thread(target=other.wait, name="someone-else", daemon=True)
    bystander.start()
    for t in threading.enumerate():  # another test's timed-out job thread, about to end
        if t.name.startswith(threads.PREFIX):
            t.join(10)
    assert not threads.alive()  # only fourrc's own threads count
    assert await threads.in_thread(lambda a, b: a + b, 2, 3) == 5
    with pytest.raises(ValueError, match="bad"):
        await threads.in_thread(lambda: (_ for _ in ()).throw(ValueError("bad")))
    with pytest.raises(RuntimeError, match="StopIteration"):  # a Future refuses StopIteration itself
        await threads.in_thread(lambda: next(iter(())))

    gate = threading.Event()
    waiter = asyncio.ensure_future(threads.in_thread(gate.wait, name="export"))
    await asyncio.sleep(0.05)
    assert threads.alive() and any(t.name == "fourrc-thread-export" and t.daemon for t in threading.enumerate())
    waiter.cancel()  # e.g. the server stops during a first-start export
    with pytest.raises(asyncio.CancelledError):
        await waiter
    assert threads.alive()  # the thread cannot be stopped: the process must not wait for it
    gate.set()
    for _ in range(100):
        if not threads.alive():
            break
        await asyncio.sleep(0.02)
    assert not threads.alive()
    other.set()
    bystander.join(5)


def test_serve_stopped_during_its_first_start_export_exits_at_once(tmp_path):
    """SIGINT while the heads export (~70 s on two cores): ``fourrc serve`` must not wait for the
    export thread at interpreter exit."""
    import os
    import signal
    import subprocess
    import sys
    import time

    import httpx
    from support import ROOT, free_port

    port = free_port()
    env = {k: v for k, v in os.environ.items() if not k.startswith("FOURRC_")}
    env.update(
        {
            "FOURRC_ONNX_CACHE_DIR": str(tmp_path / "onnx"),
            "FOURRC_UPLOAD_DIR": str(tmp_path / "uploads"),
            "FOURRC_TORCH_THREADS": "1",
            "OMP_NUM_THREADS": "1",
        }
    )
    log = open(tmp_path / "serve.log", "wb")
    proc = subprocess.Popen(
        [sys.executable, "-m", "fourrc.cli", "serve", "--port", str(port), "--log-level", "warning"],
        cwd=ROOT,
        env=env,
        stdout=log,
        stderr=subprocess.STDOUT,
    )
    try:
        state, deadline = "", time.monotonic() + 120
        while state != "exporting heads" and time.monotonic() < deadline and proc.poll() is None:
            try:
                state = httpx.get(f"http://127.0.0.1:{port}/readyz", timeout=2).json()["checks"]["model"]
            except httpx.TransportError:
                pass
            time.sleep(0.1)
        assert state == "exporting heads", (tmp_path / "serve.log").read_text()
        proc.send_signal(signal.SIGINT)
        assert proc.wait(30) == 0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        log.close()


def test_thread_split_gives_an_encoding_process_two_pools_and_a_pure_api_every_core():
    from fourrc.server.settings import Settings

    embedded = Settings(_env_file=None)
    assert embedded.runs_embedded_worker
    assert embedded.thread_split(2) == (1, 1)  # the query never waits for the encoder's threads
    assert embedded.thread_split(16) == (8, 8)
    assert embedded.thread_split(3) == (1, 2)
    assert embedded.thread_split(1) == (1, 1)
    api_only = Settings(_env_file=None, redis_url="redis://127.0.0.1:1/0")
    assert not api_only.runs_embedded_worker and api_only.thread_split(16) == (16, 16)
    given = Settings(_env_file=None, ort_threads=3, torch_threads=0)
    assert given.thread_split(16) == (3, 13)
