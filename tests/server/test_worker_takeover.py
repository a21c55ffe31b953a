"""Two attempts of one job on a real Redis: a worker stalls, its delivery is reclaimed by another
worker, which encodes and finishes the video; then the stalled attempt resumes.  It must leave
the finished video alone: a first write that wiped it would leave a ready record with no latents.

The encoder is a stand-in (the model is not what is tested here: the job and store protocol is);
the queue, the job records and the latent store are the real Redis ones."""

from __future__ import annotations

import asyncio
import logging
import threading
import time
import types

import numpy as np
import pytest

import fourrc.server.encode.worker as worker_module
from fourrc.server.api.routers.videos import delete_video
from fourrc.server.encode.worker import EncodeWorker, WorkerOptions
from fourrc.server.jobs.generation import new_job_generation
from fourrc.server.jobs.queue import MemoryJobQueue, RedisJobQueue
from fourrc.server.jobs.records import JobRecord, MemoryJobStore, RedisJobStore
from fourrc.server.store import HotFrameCache, StoreUnavailable
from fourrc.server.store.memory import MemoryLatentStore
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
        return types.SimpleNamespace(
            frames=[self.blob * 64] * 3,
            camera_tokens=b"c",
            reference_view=0,
            patch_grid=(1, 1),
            image_size=(14, 14),
            has_time_token=True,
        )


def _decoded(path, sampling, transform, *limits):
    return types.SimpleNamespace(
        frames=np.zeros((3, 14, 14, 3), np.uint8),
        timestamps=np.arange(3.0) / 10,
        source_size=(14, 14),
        source_indices=np.arange(3),
    )


async def test_a_stalled_attempt_leaves_the_video_its_successor_finished(redis_url, key_prefix, monkeypatch):
    monkeypatch.setattr(worker_module, "decode", _decoded)
    jobs = RedisJobStore.from_url(redis_url, key_prefix)
    queue = RedisJobQueue.from_url(redis_url, key_prefix, claim_idle_ms=200)
    store_a = RedisLatentStore.from_url(redis_url, prefix=key_prefix)
    store_b = RedisLatentStore.from_url(redis_url, prefix=key_prefix)
    await jobs.create(
        JobRecord(video_id="v", generation="g", upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    gate = threading.Event()
    stalled = EncodeWorker(
        GatedEncoder(gate, b"a"), jobs, queue, store_a, WorkerOptions(heartbeat_ms=100_000), name="A"
    )
    healthy = EncodeWorker(
        GatedEncoder(None, b"b"), jobs, queue, store_b, WorkerOptions(heartbeat_ms=100_000), name="B"
    )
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
    await jobs_a.create(
        JobRecord(video_id="v", generation="g", upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    resume_a = _stall_before_ready(jobs_a, monkeypatch)
    options = WorkerOptions(heartbeat_ms=100_000, **worker_options)
    a = EncodeWorker(GatedEncoder(None, b"a"), jobs_a, queue, store_a, options, name="A")
    b = EncodeWorker(GatedEncoder(None, b"b"), jobs_b, queue, store_b, options, name="B")
    return jobs_a, jobs_b, queue, store_a, store_b, a, b, resume_a


def _backends(redis_url, key_prefix, claim_idle_ms=200):
    return (
        RedisJobStore.from_url(redis_url, key_prefix),
        RedisJobQueue.from_url(redis_url, key_prefix, claim_idle_ms),
        RedisLatentStore.from_url(redis_url, prefix=key_prefix),
    )


async def test_a_run_that_meets_a_published_video_adopts_it(redis_url, key_prefix, monkeypatch):
    """Run 1 publishes the video, then stalls before marking the job ready; run 2 reclaims the
    delivery.  Run 2 must adopt the published video, not replace it: replacing it, then giving up
    on a blip, would leave the record ready with no latents."""
    jobs_a, jobs_b, queue, store_a, store_b, a, b, resume_a = await _publisher_that_stalls(
        redis_url, key_prefix, monkeypatch
    )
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
    await jobs.create(
        JobRecord(video_id="v", generation="g", upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    _, resume_a = _stall_first_call(store_a, "write_frames", monkeypatch)
    a = EncodeWorker(GatedEncoder(None, b"a"), jobs, queue, store_a, WorkerOptions(heartbeat_ms=50), name="A")
    b = EncodeWorker(GatedEncoder(None, b"b"), jobs, queue, store_b, WorkerOptions(heartbeat_ms=50), name="B")
    task_a = asyncio.create_task(a.process(await queue.receive("A", block_ms=100)))
    await asyncio.sleep(0.3)
    await jobs.delete("v")  # DELETE /videos/v, then the same upload again: a new job
    await store_b.delete("v")
    await jobs.create(
        JobRecord(video_id="v", generation="g2", upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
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
        redis_url, key_prefix, monkeypatch, max_attempts=1
    )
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


def _stall_first_call(obj, name: str, monkeypatch) -> tuple[asyncio.Event, asyncio.Event]:
    """Make the first call of ``obj.name`` wait (a GC pause, a slow network) until the second
    returned event is set; the first one is set when it starts waiting."""
    reached, resume = asyncio.Event(), asyncio.Event()
    real = getattr(obj, name)

    async def stalls(*args, **kw):
        if not reached.is_set():
            reached.set()
            await resume.wait()
        return await real(*args, **kw)

    monkeypatch.setattr(obj, name, stalls)
    return reached, resume


async def test_a_stale_run_of_a_deleted_job_never_wipes_the_reuploads_half_written_video(
    redis_url, key_prefix, monkeypatch
):
    """A run passes its ownership check and stalls before its first write; the user deletes the
    video and uploads it again, and the new job's worker is half-way through writing it.  The
    stale run's first write replaced (wiped) the half-written video, so the new job's next write
    failed: with one attempt the accepted upload ended failed.  Job generations are now ordered
    by creation, and the earlier job's write is refused."""
    monkeypatch.setattr(worker_module, "decode", _decoded)
    jobs, queue, store_a = _backends(redis_url, key_prefix)
    store_c = RedisLatentStore.from_url(redis_url, prefix=key_prefix)
    g, g2 = new_job_generation(), new_job_generation()
    await jobs.create(
        JobRecord(video_id="v", generation=g, upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    a_reached, resume_a = _stall_first_call(store_a, "write_frames", monkeypatch)
    c_reached, resume_c = _stall_first_call(store_c, "write_extra", monkeypatch)
    a = EncodeWorker(
        GatedEncoder(None, b"a"), jobs, queue, store_a, WorkerOptions(heartbeat_ms=50, max_attempts=1), name="A"
    )
    c = EncodeWorker(
        GatedEncoder(None, b"c"), jobs, queue, store_c, WorkerOptions(heartbeat_ms=50, max_attempts=1), name="C"
    )
    task_a = asyncio.create_task(a.process(await queue.receive("A", block_ms=100)))
    await asyncio.wait_for(a_reached.wait(), 10)
    await jobs.delete("v")  # DELETE /videos/v, then the same upload again: a new job
    await store_c.discard("v", g)
    await jobs.create(
        JobRecord(video_id="v", generation=g2, upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    task_c = asyncio.create_task(c.process(await queue.receive("C", block_ms=100)))
    await asyncio.wait_for(c_reached.wait(), 10)  # C has written its frames, not yet its extra
    resume_a.set()
    await asyncio.wait_for(task_a, 20)  # refused: it acknowledges its delivery and stops
    resume_c.set()
    await asyncio.wait_for(task_c, 20)
    record, meta = await jobs.get("v"), await store_c.get_meta("v")
    assert record.generation == g2 and record.status == "ready" and record.attempts == 1
    assert meta.generation == f"{g2}.1"
    assert [bytes(f) for f in await store_c.read_frames(meta, [0, 1, 2])] == [b"c" * 64] * 3
    assert await queue.depth() == 0 and await queue.receive("C", block_ms=100) is None
    for x in (jobs, queue, store_a, store_c):
        await x.close()


async def test_a_job_failed_while_its_stale_run_wrote_leaves_no_latents(redis_url, key_prefix, monkeypatch):
    """max_attempts 1: a run passes its ownership check and stalls before writing; the worker
    that reclaims it finds the attempts used up and fails the job.  The stale run then published
    its video, saw its ready update refused and left the latents of a failed job published (and
    served by the query endpoints, which read the store)."""
    monkeypatch.setattr(worker_module, "decode", _decoded)
    jobs, queue, store_a = _backends(redis_url, key_prefix)
    store_b = RedisLatentStore.from_url(redis_url, prefix=key_prefix)
    await jobs.create(
        JobRecord(video_id="v", generation=new_job_generation(), upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    reached, resume = _stall_first_call(store_a, "write_frames", monkeypatch)
    a = EncodeWorker(
        GatedEncoder(None, b"a"), jobs, queue, store_a, WorkerOptions(heartbeat_ms=100_000, max_attempts=1), name="A"
    )
    b = EncodeWorker(
        GatedEncoder(None, b"b"), jobs, queue, store_b, WorkerOptions(heartbeat_ms=100_000, max_attempts=1), name="B"
    )
    task_a = asyncio.create_task(a.process(await queue.receive("A", block_ms=100)))
    await asyncio.wait_for(reached.wait(), 10)
    await asyncio.sleep(0.4)  # A's delivery idles past claim_idle_ms
    await b.process(await queue.receive("B", block_ms=100))
    assert (await jobs.get("v")).status == "failed"
    resume.set()
    await asyncio.wait_for(task_a, 20)
    record = await jobs.get("v")
    assert record.status == "failed" and record.error_code == "attempts_exhausted"
    assert await store_b.get_meta("v") is None
    for x in (jobs, queue, store_a, store_b):
        await x.close()


async def test_a_delete_racing_a_reupload_leaves_the_video_the_new_job_adopted(redis_url, key_prefix, monkeypatch):
    """DELETE /videos/{id} removes the record, then the latents.  In between the same file is
    uploaded again and its job adopts the video, still published, and says ready; the DELETE
    then removed that video (a ready job without latents).  It now removes only its own job's."""
    monkeypatch.setattr(worker_module, "decode", _decoded)
    VID = "0" * 32  # a public id (the open server's storage id is the same)
    jobs, queue, store = _backends(redis_url, key_prefix)
    worker = EncodeWorker(GatedEncoder(None, b"a"), jobs, queue, store, WorkerOptions(heartbeat_ms=100_000), name="W")
    await jobs.create(
        JobRecord(video_id=VID, generation=new_job_generation(), upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    await worker.process(await queue.receive("W", block_ms=100))
    reached, resume = _stall_first_call(store, "discard", monkeypatch)
    services = types.SimpleNamespace(jobs=jobs, store=store, hot_cache=HotFrameCache(1 << 20))
    deleting = asyncio.create_task(delete_video(video_id=VID, services=services, tenant=""))
    await asyncio.wait_for(reached.wait(), 10)  # the record is gone, the latents not yet
    g2 = new_job_generation()
    await jobs.create(
        JobRecord(video_id=VID, generation=g2, upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    await worker.process(await queue.receive("W", block_ms=100))  # adopts the published video
    assert (await jobs.get(VID)).status == "ready"
    resume.set()
    assert (await asyncio.wait_for(deleting, 10)).status_code == 204
    record, meta = await jobs.get(VID), await store.get_meta(VID)
    assert record.generation == g2 and record.status == "ready" and meta is not None
    for x in (jobs, queue, store):
        await x.close()


async def test_a_job_that_fails_during_the_shutdown_grace_does_not_escape_the_loop(caplog):
    """A job whose task raises while the worker waits out its grace (the state Redis lost, say)
    made ``run`` raise, so the embedded server's stop skipped closing its stores."""
    jobs, queue, store = MemoryJobStore(), MemoryJobQueue(), MemoryLatentStore(1 << 20)
    await jobs.create(
        JobRecord(video_id="v", generation=new_job_generation(), upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    worker = EncodeWorker(GatedEncoder(None), jobs, queue, store, name="W")
    stop = asyncio.Event()

    async def fails_after_stop(delivery):
        stop.set()
        await asyncio.sleep(0.05)
        raise StoreUnavailable("state Redis unreachable")

    worker.process = fails_after_stop
    with caplog.at_level(logging.ERROR, logger="fourrc.worker"):
        await asyncio.wait_for(worker.run(stop, grace_s=5), 10)
    assert "state Redis unreachable" in caplog.text and worker.current is None


async def test_a_stale_job_with_a_clock_ahead_costs_the_current_job_one_retry(redis_url, key_prefix, monkeypatch):
    """Job generations are ordered by the state Redis's clock.  Should it step back (a failover
    to another host), a stale job's half-written video looks later than the current job's: the current job's first
    write is refused, and its worker (the job is its own) removes the stale job's video and
    retries, instead of burning its attempts against it."""
    monkeypatch.setattr(worker_module, "decode", _decoded)
    jobs, queue, store = _backends(redis_url, key_prefix)
    ahead = new_job_generation(time.time_ns() + 60 * 10**9)  # a deleted job, from a clock 60 s ahead
    await store.write_frames("v", {0: b"x" * 64}, generation=f"{ahead}.1")
    await jobs.create(
        JobRecord(video_id="v", generation=new_job_generation(), upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    worker = EncodeWorker(GatedEncoder(None, b"b"), jobs, queue, store, WorkerOptions(heartbeat_ms=100_000), name="W")
    await worker.process(await queue.receive("W", block_ms=100))
    record = await jobs.get("v")
    assert record.status == "queued" and "TakenOver" in record.error  # retried, the stale video gone
    await worker.process(await queue.receive("W", block_ms=100))
    record, meta = await jobs.get("v"), await store.get_meta("v")
    assert record.status == "ready" and record.attempts == 2
    assert [bytes(f) for f in await store.read_frames(meta, [0, 1, 2])] == [b"b" * 64] * 3
    for x in (jobs, queue, store):
        await x.close()


async def test_a_job_that_hangs_past_its_timeout_fails_its_attempt_and_the_worker_says_wedged(monkeypatch):
    """A decoder stuck on a hostile file (or a hung device) kept its job encoding for ever: the
    heartbeat kept the delivery, so no other worker took it, and it held a slot of the tenant's
    encode limit.  Past job_timeout_s the attempt fails (retried, then error_code
    encode_timeout); the stuck thread cannot be stopped, so the worker says it is wedged until
    the thread ends, and a late progress report of that thread does not reopen the record."""
    gate = threading.Event()
    monkeypatch.setattr(worker_module, "decode", _decoded)
    jobs, queue, store = MemoryJobStore(), MemoryJobQueue(), MemoryLatentStore(1 << 20)
    await jobs.create(
        JobRecord(video_id="v", generation=new_job_generation(), upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    worker = EncodeWorker(
        GatedEncoder(gate),
        jobs,
        queue,
        store,
        WorkerOptions(max_attempts=2, job_timeout_s=0.3, heartbeat_ms=50),
        name="W",
    )
    await asyncio.wait_for(worker.process(await queue.receive("W", block_ms=100)), 10)
    record = await jobs.get("v")
    assert record.status == "queued" and record.error_code == "encode_timeout" and worker.wedged
    await asyncio.wait_for(worker.process(await queue.receive("W", block_ms=100)), 10)  # hangs again
    record = await jobs.get("v")
    assert record.status == "failed" and record.error_code == "encode_timeout" and "0.3 s" in record.error
    gate.set()  # the stuck threads end (and report progress 1.0)
    deadline = time.monotonic() + 10
    while worker.wedged:
        assert time.monotonic() < deadline
        await asyncio.sleep(0.05)
    await asyncio.sleep(0.1)
    assert (await jobs.get("v")).status == "failed" and await store.get_meta("v") is None


async def test_a_worker_told_to_exit_when_wedged_stops_taking_jobs(monkeypatch):
    """``fourrc worker`` (exit_when_wedged) returns from ``run`` after a job whose thread does not
    end, and exits for its supervisor to restart it; later jobs wait in the queue for others."""
    monkeypatch.setattr(worker_module, "STUCK_WAIT_S", 0.2)
    gate = threading.Event()
    monkeypatch.setattr(worker_module, "decode", _decoded)
    jobs, queue, store = MemoryJobStore(), MemoryJobQueue(), MemoryLatentStore(1 << 20)
    for vid in ("v", "w"):
        await jobs.create(
            JobRecord(video_id=vid, generation=new_job_generation(), upload_path="/nonexistent"),
            replace_generation=None,
            index_ttl_s=60,
            queue=queue,
        )
    worker = EncodeWorker(
        GatedEncoder(gate),
        jobs,
        queue,
        store,
        WorkerOptions(max_attempts=1, job_timeout_s=0.3, exit_when_wedged=True),
        name="W",
    )
    try:
        await asyncio.wait_for(worker.run(asyncio.Event()), 10)  # returns by itself
        assert worker.wedged
        assert {(await jobs.get(v)).status for v in ("v", "w")} == {"failed", "queued"}
    finally:
        gate.set()


async def test_a_delete_removes_an_earlier_jobs_latents_that_no_live_job_owns(redis_url, key_prefix, monkeypatch):
    """The record of the job that published a video was lost (a state Redis restarted empty);
    the same file is uploaded again, and its job, still queued, is deleted.  The DELETE removed
    only latents of the deleted job, so the earlier job's video stayed and was served: a user's
    DELETE must remove their video unless a later job (a racing re-upload) owns it now."""
    monkeypatch.setattr(worker_module, "decode", _decoded)
    VID = "1" * 32
    jobs, queue, store = _backends(redis_url, key_prefix)
    worker = EncodeWorker(GatedEncoder(None, b"a"), jobs, queue, store, WorkerOptions(heartbeat_ms=100_000), name="W")
    await jobs.create(
        JobRecord(video_id=VID, generation=new_job_generation(), upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    await worker.process(await queue.receive("W", block_ms=100))
    assert await store.get_meta(VID) is not None
    await jobs.delete(VID)  # the record is lost, the latents (another Redis) are not
    await jobs.create(
        JobRecord(video_id=VID, generation=new_job_generation(), upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )  # the re-upload, queued
    services = types.SimpleNamespace(jobs=jobs, store=store, hot_cache=HotFrameCache(1 << 20))
    assert (await delete_video(video_id=VID, services=services, tenant="")).status_code == 204
    assert await jobs.get(VID) is None and await store.get_meta(VID) is None
    for x in (jobs, queue, store):
        await x.close()


async def test_stuck_job_threads_are_not_the_event_loops_executor(monkeypatch):
    """Timed-out decode/encode threads ran in the loop's default executor, which every
    ``asyncio.to_thread`` of the process shares (upload probes, the sweep): a few hostile
    uploads filled it, and then every upload hung and every job timed out waiting for a thread."""
    import concurrent.futures

    gate = threading.Event()
    monkeypatch.setattr(worker_module, "decode", _decoded)
    asyncio.get_running_loop().set_default_executor(concurrent.futures.ThreadPoolExecutor(max_workers=1))
    jobs, queue, store = MemoryJobStore(), MemoryJobQueue(), MemoryLatentStore(1 << 20)
    await jobs.create(
        JobRecord(video_id="v", generation=new_job_generation(), upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    worker = EncodeWorker(
        GatedEncoder(gate), jobs, queue, store, WorkerOptions(max_attempts=1, job_timeout_s=0.2), name="W"
    )
    try:
        await asyncio.wait_for(worker.process(await queue.receive("W", block_ms=100)), 10)
        assert worker.wedged and (await jobs.get("v")).error_code == "encode_timeout"
        assert await asyncio.wait_for(asyncio.to_thread(lambda: 42), 2) == 42  # the executor is free
    finally:
        gate.set()


class _RaisesTimeoutError(GatedEncoder):
    def encode(self, frames, timestamps, dtype, progress=None):
        raise TimeoutError("device watchdog")


async def test_an_encoders_own_timeout_error_is_not_read_as_the_job_timeout(monkeypatch):
    """``asyncio.TimeoutError`` is ``TimeoutError``: waiting with ``wait_for`` read an
    encoder's own TimeoutError as the job timeout (error_code encode_timeout)."""
    monkeypatch.setattr(worker_module, "decode", _decoded)
    jobs, queue, store = MemoryJobStore(), MemoryJobQueue(), MemoryLatentStore(1 << 20)
    await jobs.create(
        JobRecord(video_id="v", generation=new_job_generation(), upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    worker = EncodeWorker(
        _RaisesTimeoutError(), jobs, queue, store, WorkerOptions(max_attempts=1, job_timeout_s=60), name="W"
    )
    await worker.process(await queue.receive("W", block_ms=100))
    record = await jobs.get("v")
    assert record.status == "failed" and record.error_code == "attempts_exhausted"
    assert "TimeoutError: device watchdog" in record.error and not worker.wedged


class _SlowReporter(GatedEncoder):
    def encode(self, frames, timestamps, dtype, progress=None):
        for i in range(1, 21):
            time.sleep(0.05)
            progress(i / 20)
        return super().encode(frames, timestamps, dtype)


async def test_a_handed_back_jobs_thread_does_not_rewrite_the_requeued_record(monkeypatch):
    """At shutdown a job past its grace is handed back (queued again); its encode thread cannot
    be stopped, and its progress reports kept landing on the requeued record (stage encoding,
    progress climbing, from a run nobody runs)."""
    monkeypatch.setattr(worker_module, "decode", _decoded)
    jobs, queue, store = MemoryJobStore(), MemoryJobQueue(), MemoryLatentStore(1 << 20)
    await jobs.create(
        JobRecord(video_id="v", generation=new_job_generation(), upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    worker = EncodeWorker(_SlowReporter(), jobs, queue, store, WorkerOptions(heartbeat_ms=50), name="W")
    stop = asyncio.Event()
    running = asyncio.create_task(worker.run(stop, grace_s=0.1))
    await asyncio.sleep(0.2)
    stop.set()
    await asyncio.wait_for(running, 10)
    handed = await jobs.get("v")
    assert handed.status == "queued" and worker.handed_back
    await asyncio.sleep(1.2)  # the thread has finished meanwhile
    later = await jobs.get("v")
    assert (later.status, later.stage, later.progress) == (handed.status, handed.stage, handed.progress)


async def test_a_report_in_flight_at_the_hand_back_lands_before_it(monkeypatch):
    """At shutdown the job past its grace was cancelled and handed back at once; a progress
    report already on its way (a slow state Redis) then landed on the requeued record."""
    gate = threading.Event()

    class ReportsThenHangs(GatedEncoder):
        def encode(self, frames, timestamps, dtype, progress=None):
            progress(0.5)
            gate.wait(10)
            raise RuntimeError("never mind")

    monkeypatch.setattr(worker_module, "decode", _decoded)
    jobs, queue, store = MemoryJobStore(), MemoryJobQueue(), MemoryLatentStore(1 << 20)
    await jobs.create(
        JobRecord(video_id="v", generation=new_job_generation(), upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    real_update = jobs.update

    async def slow_progress(vid, gen, ttl_s=None, **kw):
        if kw.get("stage") == "encoding" and kw.get("progress", 0) > 0.3:
            await asyncio.sleep(0.5)  # a slow round trip
        return await real_update(vid, gen, ttl_s, **kw)

    monkeypatch.setattr(jobs, "update", slow_progress)
    worker = EncodeWorker(ReportsThenHangs(), jobs, queue, store, name="W")
    stop = asyncio.Event()
    running = asyncio.create_task(worker.run(stop, grace_s=0.1))
    try:
        await asyncio.sleep(0.3)
        stop.set()
        await asyncio.wait_for(running, 10)
        await asyncio.sleep(0.8)
        record = await jobs.get("v")
        assert (record.status, record.stage) == ("queued", "queued") and worker.handed_back
    finally:
        gate.set()


async def test_a_stop_iteration_from_the_encoder_fails_the_attempt(monkeypatch):
    """An asyncio future refuses StopIteration, so a decoder or encoder raising it never settled
    its attempt: the job stayed encoding for ever (or timed out and left the worker wedged)."""

    class RaisesStopIteration(GatedEncoder):
        def encode(self, frames, timestamps, dtype, progress=None):
            raise StopIteration

    monkeypatch.setattr(worker_module, "decode", _decoded)
    jobs, queue, store = MemoryJobStore(), MemoryJobQueue(), MemoryLatentStore(1 << 20)
    await jobs.create(
        JobRecord(video_id="v", generation=new_job_generation(), upload_path="/nonexistent"),
        replace_generation=None,
        index_ttl_s=60,
        queue=queue,
    )
    worker = EncodeWorker(
        RaisesStopIteration(), jobs, queue, store, WorkerOptions(max_attempts=1, job_timeout_s=2), name="W"
    )
    await asyncio.wait_for(worker.process(await queue.receive("W", block_ms=100)), 10)
    record = await jobs.get("v")
    assert record.status == "failed" and record.error_code == "attempts_exhausted" and not worker.wedged
    assert "StopIteration" in record.error
