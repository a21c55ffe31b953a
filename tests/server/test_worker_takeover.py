"""Two attempts of one job on a real Redis: a worker stalls, its delivery is reclaimed by another
worker, which encodes and finishes the video; then the stalled attempt resumes.  It must leave
the finished video alone (its first write used to wipe it: a ready record with no latents).

The encoder is a stand-in (the model is not what is tested here: the job and store protocol is);
the queue, the job records and the latent store are the real Redis ones."""

from __future__ import annotations

import asyncio
import threading
import types

import numpy as np
import pytest

import fourrc.server.encode.worker as worker_module
from fourrc.server.encode.jobs import JobRecord, RedisJobStore
from fourrc.server.encode.queue import RedisJobQueue
from fourrc.server.encode.worker import EncodeWorker
from fourrc.server.store.redis import RedisLatentStore

pytestmark = pytest.mark.anyio


class GatedEncoder:
    """Encodes 3 tiny frames, after ``gate`` opens (a stalled worker until then)."""

    model_hash, preset = "h", "tiny"

    def __init__(self, gate: threading.Event | None = None, blob: bytes = b"b"):
        self.gate, self.blob = gate, blob

    def frame_transform(self, resolution):
        return None

    def encode(self, frames, timestamps, dtype, progress=None):
        if self.gate is not None:
            self.gate.wait(20)
        if progress:
            progress(1.0)
        return types.SimpleNamespace(frames=[self.blob * 64] * 3, camera_tokens=b"c", reference_view=0,
                                     patch_grid=(1, 1), image_size=(14, 14), has_time_token=True)


def _decoded(path, sampling, transform, *limits):
    return types.SimpleNamespace(frames=np.zeros((3, 14, 14, 3), np.uint8), timestamps=np.arange(3.0) / 10,
                                 source_size=(14, 14), source_indices=np.arange(3))


async def test_a_stalled_attempt_leaves_the_video_its_successor_finished(redis_url, key_prefix, monkeypatch):
    monkeypatch.setattr(worker_module, "decode", _decoded)
    jobs = RedisJobStore.from_url(redis_url, key_prefix)
    queue = RedisJobQueue.from_url(redis_url, key_prefix, claim_idle_ms=200)
    store_a = RedisLatentStore.from_url(redis_url, prefix=key_prefix)
    store_b = RedisLatentStore.from_url(redis_url, prefix=key_prefix)
    await jobs.create(JobRecord(video_id="v", generation="g", upload_path="/nonexistent"), replace_generation=None,
                      index_ttl_s=60, queue=queue)
    gate = threading.Event()
    stalled = EncodeWorker(GatedEncoder(gate, b"a"), jobs, queue, store_a, heartbeat_ms=100_000, name="A")
    healthy = EncodeWorker(GatedEncoder(None, b"b"), jobs, queue, store_b, heartbeat_ms=100_000, name="B")
    task_a = asyncio.create_task(stalled.process(await queue.receive("A", block_ms=100)))
    await asyncio.sleep(0.4)  # A sends no heartbeat: its delivery is idle past claim_idle_ms
    await healthy.process(await queue.receive("B", block_ms=100))  # reclaimed, encoded, ready
    assert (await jobs.get("v")).status == "ready"
    gate.set()  # A resumes
    await asyncio.wait_for(task_a, 20)
    record = await jobs.get("v")
    meta = await store_b.get_meta("v")
    assert record.status == "ready" and record.attempts == 2 and meta is not None
    assert [bytes(f) for f in await store_b.read_frames(meta, [0, 1, 2])] == [b"b" * 64] * 3  # B's, whole
    assert await queue.receive("B", block_ms=100) is None  # and no job left behind
    assert await queue.depth() == 0
    for c in (jobs, queue, store_a, store_b):
        await c.close()
