"""Job state (compare-and-set on the generation) and the job queue (at-least-once, claiming of
abandoned jobs) against a real Redis, and the in-memory equivalents."""

from __future__ import annotations

import asyncio
import time

import pytest

from fourrc.server.jobs.queue import MemoryJobQueue, RedisJobQueue
from fourrc.server.jobs.records import JobRecord, MemoryJobStore, RedisJobStore, TooManyActive

pytestmark = pytest.mark.anyio


@pytest.fixture(params=["memory", "redis"])
async def jobs(request, redis_url, key_prefix):
    if request.param == "memory":
        yield MemoryJobStore()
    else:
        store = RedisJobStore.from_url(redis_url, prefix=key_prefix)
        yield store
        await store.close()


async def test_create_is_compare_and_set_on_generation(jobs):
    first = JobRecord(video_id="v", generation="g1", sampling={"max_frames": 4}, timestamps=None)
    assert await jobs.create(first, replace_generation=None, index_ttl_s=60)
    assert not await jobs.create(JobRecord(video_id="v", generation="g2"), replace_generation=None, index_ttl_s=60)
    assert not await jobs.create(JobRecord(video_id="v", generation="g3"), replace_generation="wrong", index_ttl_s=60)
    assert await jobs.create(JobRecord(video_id="v", generation="g4"), replace_generation="g1", index_ttl_s=60)
    assert (await jobs.get("v")).generation == "g4"


async def test_update_only_for_the_current_generation_and_round_trips_fields(jobs):
    await jobs.create(
        JobRecord(video_id="v", generation="g", sampling={"stride": None}), replace_generation=None, index_ttl_s=60
    )
    rec = await jobs.update("v", "g", status="ready", progress=1.0, timestamps=[], image_size=[28, 42], error=None)
    assert rec.status == "ready" and rec.timestamps == [] and rec.image_size == [28, 42]
    got = await jobs.get("v")
    assert got.timestamps == [] and got.sampling == {"stride": None} and got.error is None
    assert await jobs.update("v", "other", status="failed") is None
    assert (await jobs.get("v")).status == "ready"


async def test_delete_of_a_generation_keeps_a_record_that_replaced_it(jobs):
    # DELETE /videos read g1; an upload of the same file replaced the record (g2) before the delete
    await jobs.create(JobRecord(video_id="t.v", generation="g1", tenant="t"), replace_generation=None, index_ttl_s=60)
    assert await jobs.create(
        JobRecord(video_id="t.v", generation="g2", tenant="t"), replace_generation="g1", index_ttl_s=60
    )
    assert not await jobs.delete("t.v", "g1")
    assert (await jobs.get("t.v")).generation == "g2"
    assert [r.video_id for r in (await jobs.list_videos("t", limit=10))[0]] == ["t.v"]
    assert await jobs.active_count("t") == 1
    await jobs.update("t.v", "g2", progress=0.5)  # the same generation, updated: still deleted
    assert await jobs.delete("t.v", "g2")
    assert await jobs.get("t.v") is None
    assert await jobs.list_videos("t", limit=10) == ([], 0) and await jobs.active_count("t") == 0
    assert not await jobs.delete("t.v", "g2") and not await jobs.delete("t.v")


async def test_job_generations_use_the_state_redis_clock_not_the_replicas(redis_url, key_prefix, monkeypatch):
    """Two API replicas whose clocks disagree still order the jobs they create by the one clock
    they share: a re-upload through a replica 60 s behind is later than the deleted job."""
    import redis.asyncio as aioredis

    from fourrc.server.jobs.generation import later_job

    jobs = RedisJobStore.from_url(redis_url, prefix=key_prefix)
    direct = aioredis.Redis.from_url(redis_url)
    try:
        ahead = await jobs.new_generation()  # the deleted job, from a replica with a correct clock
        true_ns = time.time_ns
        monkeypatch.setattr(time, "time_ns", lambda: true_ns() - 60 * 10**9)  # this replica: 60 s behind
        s0, us0 = await direct.time()
        later = await jobs.new_generation()
        s1, us1 = await direct.time()
        assert later_job(later, ahead)
        assert s0 * 10**9 + us0 * 1000 <= int(later[1:20]) <= s1 * 10**9 + us1 * 1000
        assert await MemoryJobStore().new_generation() < f"t{true_ns() - 59 * 10**9:019d}"  # local clock
    finally:
        await direct.aclose()
        await jobs.close()


async def test_counters_are_shared(jobs):
    assert await jobs.incr_counter("encoder_runs") == 1
    assert await jobs.incr_counter("encoder_runs", 2) == 3
    assert (await jobs.counters())["encoder_runs"] == 3


async def test_redis_queue_at_least_once_and_claims_abandoned_jobs(redis_url, key_prefix):
    q1 = RedisJobQueue.from_url(redis_url, prefix=key_prefix, claim_idle_ms=300)
    q2 = RedisJobQueue.from_url(redis_url, prefix=key_prefix, claim_idle_ms=300)
    await q1.submit("a", "ga")
    await q1.submit("b", "gb")
    assert await q1.depth() == 2
    d1 = await q1.receive("worker-1", block_ms=100)
    assert (d1.video_id, d1.generation) == ("a", "ga")
    # worker-1 "dies" holding job a; worker-2 gets b first, then a once it has been idle
    d2 = await q2.receive("worker-2", block_ms=100)
    assert d2.video_id == "b"
    await q2.ack(d2)
    assert await q2.receive("worker-2", block_ms=100) is None  # a is not idle long enough yet
    await asyncio.sleep(0.4)
    again = await q2.receive("worker-2", block_ms=100)
    assert again is not None and again.video_id == "a" and again.message_id == d1.message_id
    await q2.ack(again)
    assert await q2.depth() == 0
    assert await q1.receive("worker-1", block_ms=100) is None
    await q1.close()
    await q2.close()


async def test_redis_queue_finds_an_abandoned_job_behind_many_running_ones(redis_url, key_prefix):
    """XAUTOCLAIM scans ten pending entries per call: the queue must go on from where the last
    scan ended, or a job abandoned behind ten or more running ones waits until they all finish."""
    q = RedisJobQueue.from_url(redis_url, prefix=key_prefix, claim_idle_ms=300)
    for i in range(25):
        await q.submit(f"v{i}", "g")
    running = [await q.receive(f"live{i}", block_ms=100) for i in range(24)]
    abandoned = await q.receive("dead", block_ms=100)
    for _ in range(3):  # the running ones keep heartbeating; the abandoned one idles
        await asyncio.sleep(0.15)
        for i, d in enumerate(running):
            await q.heartbeat(d, f"live{i}")
    again = await q.receive("w", block_ms=100)
    assert again is not None and again.message_id == abandoned.message_id
    assert await q.receive("w", block_ms=100) is None  # and nothing running is taken
    await q.close()


async def test_redis_queue_finds_an_abandoned_job_behind_a_thousand_running_ones(redis_url, key_prefix):
    """One look at the whole pending list per receive (XPENDING IDLE), not ten entries per call."""
    q = RedisJobQueue.from_url(redis_url, prefix=key_prefix, claim_idle_ms=300)
    pipe = q._r.pipeline(transaction=False)
    for i in range(1201):
        pipe.xadd(q.stream, {"video_id": f"v{i}", "generation": "g"})
    await q.ensure_ready()
    await pipe.execute()
    reply = await q._r.xreadgroup(q.GROUP, "many", {q.stream: ">"}, count=1201)
    ids = [message_id for message_id, _ in reply[0][1]]
    await asyncio.sleep(0.4)
    await q._r.xclaim(q.stream, q.GROUP, "many", 0, ids[:-1], justid=True)  # 1200 heartbeats
    again = await q.receive("w", block_ms=100)
    assert again is not None and again.message_id == ids[-1].decode()
    await q.close()


async def test_redis_queue_skips_an_abandoned_entry_deleted_from_the_stream(redis_url, key_prefix):
    q = RedisJobQueue.from_url(redis_url, prefix=key_prefix, claim_idle_ms=200)
    await q.submit("a", "g")
    await q.submit("b", "g")
    first, second = await q.receive("dead", block_ms=100), await q.receive("dead", block_ms=100)
    await q._r.xdel(q.stream, first.message_id)  # gone from the stream, still pending
    await asyncio.sleep(0.3)
    again = await q.receive("w", block_ms=100)
    assert again is not None and again.message_id == second.message_id
    assert await q.receive("w", block_ms=100) is None
    await q.close()


async def test_redis_queue_heartbeat_keeps_a_running_job(redis_url, key_prefix):
    q = RedisJobQueue.from_url(redis_url, prefix=key_prefix, claim_idle_ms=300)
    await q.submit("a", "g")
    d = await q.receive("w1", block_ms=100)
    for _ in range(4):
        await asyncio.sleep(0.15)
        await q.heartbeat(d, "w1")
    assert await q.receive("w2", block_ms=50) is None  # never idle for 300 ms
    await q.requeue(d)  # handed back: delivered again at once, to anyone
    again = await q.receive("w2", block_ms=100)
    assert again.video_id == "a" and again.message_id != d.message_id
    await q.ack(again)
    await q.close()


async def test_memory_queue():
    q = MemoryJobQueue()
    await q.submit("a", "g")
    d = await q.receive("w", block_ms=10)
    assert d.video_id == "a" and await q.depth() == 1
    await q.requeue(d)
    d = await q.receive("w", block_ms=10)
    await q.ack(d)
    assert await q.depth() == 0 and await q.receive("w", block_ms=10) is None


async def test_memory_record_never_expires_while_queued_then_lives_its_ttl_once_done():
    now = [time.time()]
    jobs = MemoryJobStore(clock=lambda: now[0])
    await jobs.create(JobRecord(video_id="v", generation="g"), replace_generation=None, index_ttl_s=10)
    now[0] += 10**8  # an accepted upload is never dropped, however long the queue
    assert (await jobs.get("v")).status == "queued"
    await jobs.update("v", "g", ttl_s=10, status="ready")
    now[0] += 9
    assert (await jobs.get("v")).status == "ready"
    now[0] += 2
    assert await jobs.get("v") is None


async def test_redis_record_is_persistent_while_queued_then_lives_its_ttl_once_done(redis_url, key_prefix):
    jobs = RedisJobStore.from_url(redis_url, prefix=key_prefix)
    try:
        await jobs.create(JobRecord(video_id="v", generation="g1"), replace_generation=None, index_ttl_s=5)
        assert await jobs._r.ttl(jobs.key("v")) == -1  # no expiry
        await jobs.update("v", "g1", ttl_s=100, status="ready")
        assert 90 < await jobs._r.ttl(jobs.key("v")) <= 100
        # re-uploading a ready video (its latents gone) queues it again: persistent again
        assert await jobs.create(JobRecord(video_id="v", generation="g2"), replace_generation="g1", index_ttl_s=5)
        assert await jobs._r.ttl(jobs.key("v")) == -1
        # the index lives as long as the longest-lived record it lists (here the ready one's 100 s)
        assert 90 < await jobs._r.ttl(jobs._index_key("")) <= 100
    finally:
        await jobs.close()


@pytest.fixture
async def queue_for(request, redis_url, key_prefix):
    """The job queue that goes with a job store of the same kind."""
    made = []

    def make(jobs):
        q = (
            MemoryJobQueue()
            if isinstance(jobs, MemoryJobStore)
            else RedisJobQueue.from_url(redis_url, prefix=key_prefix)
        )
        made.append(q)
        return q

    yield make
    for q in made:
        await q.close()


async def test_create_enqueues_with_the_record_and_only_then(jobs, queue_for):
    queue = queue_for(jobs)
    rec = JobRecord(video_id="t.v1", generation="g1", tenant="t")
    assert await jobs.create(rec, replace_generation=None, index_ttl_s=60, queue=queue)
    assert not await jobs.create(
        JobRecord(video_id="t.v1", generation="g2", tenant="t"), replace_generation=None, index_ttl_s=60, queue=queue
    )  # lost the race: no message either
    d = await queue.receive("w", block_ms=100)
    assert (d.video_id, d.generation) == ("t.v1", "g1")
    await queue.ack(d)
    assert await queue.receive("w", block_ms=50) is None


async def test_active_limit_listing_and_delete_per_tenant(jobs):
    for k in range(2):
        await jobs.create(
            JobRecord(video_id=f"a.v{k}", generation="g", tenant="a", created_at=100 + k),
            replace_generation=None,
            index_ttl_s=60,
            max_active=2,
        )
    with pytest.raises(TooManyActive):
        await jobs.create(
            JobRecord(video_id="a.v2", generation="g", tenant="a"),
            replace_generation=None,
            index_ttl_s=60,
            max_active=2,
        )
    assert await jobs.get("a.v2") is None  # refused: nothing stored
    assert await jobs.create(
        JobRecord(video_id="b.v0", generation="g", tenant="b"), replace_generation=None, index_ttl_s=60, max_active=2
    )  # another tenant's allowance
    assert await jobs.active_count("a") == 2 and await jobs.active_count("b") == 1
    await jobs.update("a.v0", "g", status="failed")  # no longer active
    assert await jobs.active_count("a") == 1
    assert await jobs.create(
        JobRecord(video_id="a.v2", generation="g", tenant="a", created_at=102),
        replace_generation=None,
        index_ttl_s=60,
        max_active=2,
    )
    records, total = await jobs.list_videos("a", limit=2)
    assert [r.video_id for r in records] == ["a.v2", "a.v1"] and total == 3  # newest first
    records, _ = await jobs.list_videos("a", limit=2, offset=2)
    assert [r.video_id for r in records] == ["a.v0"]
    await jobs.delete("a.v1")
    records, total = await jobs.list_videos("a", limit=10)
    assert [r.video_id for r in records] == ["a.v2", "a.v0"] and total == 2
    assert await jobs.active_count("a") == 1
    assert [r.video_id for r in (await jobs.list_videos("b", limit=10))[0]] == ["b.v0"]
    assert (await jobs.list_videos("nobody", limit=10)) == ([], 0)


async def test_orphan_uploads_are_removed(jobs, tmp_path):
    from fourrc.server.services import remove_orphan_uploads

    await jobs.create(
        JobRecord(video_id="t.live", generation="g1", tenant="t"), replace_generation=None, index_ttl_s=60
    )
    await jobs.create(
        JobRecord(video_id="t.done", generation="g1", tenant="t"), replace_generation=None, index_ttl_s=60
    )
    await jobs.update("t.done", "g1", status="ready")
    files = {
        name: tmp_path / name
        for name in ("t.live-g1.video", "t.live-g0.video", "t.done-g1.video", "t.gone-g1.video", "upload-x.video")
    }
    for f in files.values():
        f.write_bytes(b"x")
    assert await remove_orphan_uploads(jobs, tmp_path, older_than_s=0) == 3
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.live-g1.video", "upload-x.video"]


@pytest.mark.parametrize("mode", ["redis", "memory"])
async def test_the_upload_folder_is_swept_while_the_server_runs(tmp_path, mode, redis_url, key_prefix):
    """Uploads no job needs are removed at start and then every FOURRC_UPLOAD_SWEEP_S, not only
    at start (a job's end whose last reply was lost, or an upload kept because its job creation
    had an unknown outcome, left files behind until the next restart).  A later pass takes only
    files untouched for a whole interval.  Without Redis a later pass leaves jobs' files alone:
    another embedded server sharing the folder has records this one cannot see."""
    import os

    from fourrc.server.services import Services
    from fourrc.server.settings import Settings

    backend = {"redis_url": redis_url, "key_prefix": key_prefix} if mode == "redis" else {}
    services = Services(Settings(upload_dir=tmp_path, stale_upload_s=0, upload_sweep_s=1, **backend))
    await services.jobs.create(JobRecord(video_id="live", generation="g1"), replace_generation=None, index_ttl_s=60)
    sweeper = asyncio.create_task(services._sweep_uploads())
    try:
        await asyncio.sleep(0.3)  # the first pass has run
        old = time.time() - 30
        later = {
            name: tmp_path / name for name in ("gone-g1.video", "upload-y.part", "live-g1.video", "fresh-g2.video")
        }
        for name, path in later.items():
            path.write_bytes(b"x")
            if name != "fresh-g2.video":
                os.utime(path, (old, old))
            else:  # touched "just now" as the next pass sees it
                os.utime(path, (time.time() + 30, time.time() + 30))
        deadline = time.monotonic() + 10
        while (tmp_path / "upload-y.part").exists() or (mode == "redis" and (tmp_path / "gone-g1.video").exists()):
            assert time.monotonic() < deadline, sorted(p.name for p in tmp_path.iterdir())
            await asyncio.sleep(0.1)
        kept = ["fresh-g2.video", "live-g1.video"] + (["gone-g1.video"] if mode == "memory" else [])
        assert sorted(p.name for p in tmp_path.iterdir()) == sorted(kept)
    finally:
        services._stop.set()
        await asyncio.wait_for(sweeper, 5)  # it ends with the services
        for closeable in (services.store, services.jobs, services.queue, services.limits):
            await closeable.close()


async def test_an_embedded_servers_unfinished_jobs_leave_no_upload_files_at_stop(tmp_path):
    """The embedded store's queued and handed-back jobs die with the process (404 after a
    restart); their upload files stayed, and no later sweep takes an embedded job's files."""
    from fourrc.server.services import Services
    from fourrc.server.settings import Settings

    services = Services(Settings(upload_dir=tmp_path))
    files = {}
    for vid, status in (("queued", "queued"), ("encoding", "encoding"), ("ready", "ready")):
        files[vid] = tmp_path / f"{vid}-g1.video"
        files[vid].write_bytes(b"x")
        await services.jobs.create(
            JobRecord(video_id=vid, generation="g1", upload_path=str(files[vid])),
            replace_generation=None,
            index_ttl_s=60,
        )
        if status != "queued":
            await services.jobs.update(vid, "g1", status=status)
    await services.jobs.create(JobRecord(video_id="no-file", generation="g1"), replace_generation=None, index_ttl_s=60)
    await services.stop()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ready-g1.video"]  # a ready job's file is the sweep's


async def test_concurrent_updates_of_one_record_are_merged_not_lost(jobs):
    """A worker's progress reports, its stage updates and a replayed delivery's writes can overlap;
    each update's fields survive (the Redis store merged client-side and the last write won)."""
    await jobs.create(JobRecord(video_id="v", generation="g"), replace_generation=None, index_ttl_s=60)
    await asyncio.gather(
        jobs.update("v", "g", stage="encoding"),
        jobs.update("v", "g", progress=0.5),
        jobs.update("v", "g", frame_count=7),
        jobs.update("v", "g", error="first attempt lost"),
        jobs.update("v", "g", source_size=[30, 40]),
    )
    got = await jobs.get("v")
    assert (got.stage, got.progress, got.frame_count, got.error, got.source_size) == (
        "encoding",
        0.5,
        7,
        "first attempt lost",
        [30, 40],
    )


async def test_reports_of_a_running_attempt_do_not_reopen_a_finished_record(jobs):
    await jobs.create(JobRecord(video_id="v", generation="g"), replace_generation=None, index_ttl_s=60)
    assert await jobs.update("v", "g", stage="decoding", only_active=True) is not None
    await jobs.update("v", "g", status="ready", stage="done", progress=1.0, ttl_s=60)
    # a late progress report, or a stale attempt that fails, must leave it ready
    assert await jobs.update("v", "g", stage="encoding", progress=0.9, only_active=True) is None
    assert await jobs.update("v", "g", status="failed", stage="failed", only_active=True) is None
    got = await jobs.get("v")
    assert (got.status, got.stage, got.progress) == ("ready", "done", 1.0)


async def test_a_done_record_is_listed_as_long_as_it_lives(jobs):
    """The tenant's index outlived its upload by index_ttl_s only: a job queued longer than that
    dropped out of GET /videos (still there by id).  Finishing it lists it again, for its TTL."""
    await jobs.create(JobRecord(video_id="v", generation="g", tenant="acme"), replace_generation=None, index_ttl_s=1)
    await asyncio.sleep(1.3)  # the index has expired while the job waited in the queue
    await jobs.update("v", "g", status="ready", ttl_s=60)
    records, total = await jobs.list_videos("acme", 10)
    assert [r.video_id for r in records] == ["v"] and total == 1
    if isinstance(jobs, RedisJobStore):
        import redis as redis_sync

        r = redis_sync.Redis(
            connection_pool=None, **{k: jobs._r.connection_pool.connection_kwargs[k] for k in ("host", "port", "db")}
        )
        assert 50 < r.ttl(jobs._index_key("acme")) <= 60
        r.close()


async def test_redis_queue_recovers_from_an_empty_restart_it_did_not_notice(redis_url, key_prefix):
    """Redis restarted empty between two calls, and redis-py's retry hid the lost connection: the
    consumer group is gone (NOGROUP).  That is a transient failure, and the next call recreates it."""
    import redis as redis_sync

    from fourrc.server.store import StoreUnavailable

    queue = RedisJobQueue.from_url(redis_url, prefix=key_prefix)
    await queue.submit("v1", "g1")
    assert (await queue.receive("w", block_ms=100)).video_id == "v1"
    r = redis_sync.Redis.from_url(redis_url)
    r.delete(queue.stream)  # as an empty restart leaves it
    r.xadd(queue.stream, {"video_id": "v2", "generation": "g2"})  # an upload's script, after it
    r.close()
    with pytest.raises(StoreUnavailable, match="reset"):
        await queue.receive("w", block_ms=100)
    assert (await queue.receive("w", block_ms=100)).video_id == "v2"
    await queue.close()


async def test_a_run_is_claimed_once(jobs):
    """Two workers holding one delivery (one stalled, one that reclaimed it) both read runs = 0;
    the claim is a compare-and-set on it, so only one of them gets run 1 (they both did, and
    wrote the same latent generation)."""
    await jobs.create(JobRecord(video_id="v", generation="g"), replace_generation=None, index_ttl_s=60)
    claims = await asyncio.gather(
        *(
            jobs.update("v", "g", status="encoding", runs=1, attempts=1, only_active=True, expect={"runs": 0})
            for _ in range(2)
        )
    )
    assert sum(c is not None for c in claims) == 1
    assert (await jobs.get("v")).runs == 1
    assert await jobs.update("v", "g", runs=2, expect={"runs": 0}) is None
