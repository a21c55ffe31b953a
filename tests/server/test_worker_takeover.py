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


def _stall_before_ready(jobs, monkeypatch) -> asyncio.Event:
    """Make ``jobs``' worker stall (after publishing) before it marks the job ready, until the
    returned event is set."""
    resume = asyncio.Event()
    real_update = jobs.update

    async def stalls_before_ready(vid, gen, ttl_s=None, **kw):
        if kw.get("status") == "ready":
            await resume.wait()
        return await real_update(vid, gen, ttl_s, **kw)

    monkeypatch.setattr(jobs, "update", stalls_before_ready)
    return resume


async def _publisher_that_stalls(redis_url, key_prefix, monkeypatch, **worker_options):
    """One job, and two workers on their own clients: A (its run publishes "a" frames, then
    stalls before marking the job ready until ``resume_a`` is set) and B ("b" frames)."""
    monkeypatch.setattr(worker_module, "decode", _decoded)
    jobs_a, queue, store_a = _backends(redis_url, key_prefix)
    jobs_b, _, store_b = _backends(redis_url, key_prefix)
    await jobs_a.create(JobRecord(video_id="v", generation="g", upload_path="/nonexistent"), replace_generation=None,
                        index_ttl_s=60, queue=queue)
    resume_a = _stall_before_ready(jobs_a, monkeypatch)
    a = EncodeWorker(GatedEncoder(None, b"a"), jobs_a, queue, store_a, heartbeat_ms=100_000, name="A", **worker_options)
    b = EncodeWorker(GatedEncoder(None, b"b"), jobs_b, queue, store_b, heartbeat_ms=100_000, name="B", **worker_options)
    return jobs_a, jobs_b, queue, store_a, store_b, a, b, resume_a


def _backends(redis_url, key_prefix, claim_idle_ms=200):
    return (RedisJobStore.from_url(redis_url, key_prefix), RedisJobQueue.from_url(redis_url, key_prefix, claim_idle_ms),
            RedisLatentStore.from_url(redis_url, prefix=key_prefix))


async def test_a_run_that_meets_a_published_video_adopts_it(redis_url, key_prefix, monkeypatch):
    """Run 1 publishes the video, then stalls before marking the job ready; run 2 reclaims the
    delivery.  Its first write used to replace run 1's published video (then a blip made run 2
    give up and the record said ready with no latents).  Now it adopts the published video."""
    jobs_a, jobs_b, queue, store_a, store_b, a, b, resume_a = await _publisher_that_stalls(
        redis_url, key_prefix, monkeypatch)
    task_a = asyncio.create_task(a.process(await queue.receive("A", block_ms=100)))
    await asyncio.sleep(0.4)  # A has published and stalls; its delivery is idle past claim_idle_ms
    assert (await store_b.get_meta("v")).generation == "g.1"
    await b.process(await queue.receive("B", block_ms=100))
    record, meta = await jobs_b.get("v"), await store_b.get_meta("v")
    assert record.status == "ready" and meta.generation == "g.1"  # adopted, not rewritten
    assert [bytes(f) for f in await store_b.read_frames(meta, [0, 1, 2])] == [b"a" * 64] * 3
    resume_a.set()
    await asyncio.wait_for(task_a, 20)
    assert (await jobs_b.get("v")).status == "ready" and await store_b.get_meta("v") is not None
    assert await queue.depth() == 0
    for c in (jobs_a, jobs_b, queue, store_a, store_b):
        await c.close()


async def test_a_stale_run_of_a_deleted_job_leaves_the_reuploads_video(redis_url, key_prefix, monkeypatch):
    """A run stalls before its first write; the user deletes the video and uploads the same file
    again, and another worker encodes it.  The stale run resumed, replaced the new video and then
    deleted it (its cleanup removed whatever had the video id)."""
    monkeypatch.setattr(worker_module, "decode", _decoded)
    jobs, queue, store_a = _backends(redis_url, key_prefix)
    store_b = RedisLatentStore.from_url(redis_url, prefix=key_prefix)
    await jobs.create(JobRecord(video_id="v", generation="g", upload_path="/nonexistent"), replace_generation=None,
                      index_ttl_s=60, queue=queue)
    resume_a = asyncio.Event()
    real_write = store_a.write_frames
    stalled = []

    async def stalls_before_first_write(*args, **kw):
        if not stalled:
            stalled.append(True)
            await resume_a.wait()
        return await real_write(*args, **kw)

    monkeypatch.setattr(store_a, "write_frames", stalls_before_first_write)
    a = EncodeWorker(GatedEncoder(None, b"a"), jobs, queue, store_a, heartbeat_ms=50, name="A")
    b = EncodeWorker(GatedEncoder(None, b"b"), jobs, queue, store_b, heartbeat_ms=50, name="B")
    task_a = asyncio.create_task(a.process(await queue.receive("A", block_ms=100)))
    await asyncio.sleep(0.3)
    await jobs.delete("v")  # DELETE /videos/v, then the same upload again: a new job
    await store_b.delete("v")
    await jobs.create(JobRecord(video_id="v", generation="g2", upload_path="/nonexistent"), replace_generation=None,
                      index_ttl_s=60, queue=queue)
    await b.process(await queue.receive("B", block_ms=100))
    assert (await store_b.get_meta("v")).generation == "g2.1"
    resume_a.set()
    await asyncio.wait_for(task_a, 20)
    record, meta = await jobs.get("v"), await store_b.get_meta("v")
    assert record.generation == "g2" and record.status == "ready"
    assert meta is not None and meta.generation == "g2.1"
    assert [bytes(f) for f in await store_b.read_frames(meta, [0, 1, 2])] == [b"b" * 64] * 3
    for c in (jobs, queue, store_a, store_b):
        await c.close()


async def test_a_job_out_of_attempts_adopts_the_video_its_stalled_run_published(redis_url, key_prefix, monkeypatch):
    """max_attempts 1: run 1 publishes, then stalls before marking the job ready; the reclaiming
    worker finds the attempts used up.  It failed the job and deleted the published video, and
    then run 1 turned the failed record into a ready one without latents."""
    jobs_a, jobs_b, queue, store_a, store_b, a, b, resume_a = await _publisher_that_stalls(
        redis_url, key_prefix, monkeypatch, max_attempts=1)
    task_a = asyncio.create_task(a.process(await queue.receive("A", block_ms=100)))
    await asyncio.sleep(0.4)
    await b.process(await queue.receive("B", block_ms=100))
    assert (await jobs_b.get("v")).status == "ready" and (await store_b.get_meta("v")).generation == "g.1"
    resume_a.set()
    await asyncio.wait_for(task_a, 20)
    record, meta = await jobs_b.get("v"), await store_b.get_meta("v")
    assert record.status == "ready" and record.error is None and meta is not None
    assert await queue.depth() == 0
    for c in (jobs_a, jobs_b, queue, store_a, store_b):
        await c.close()
