"""The latent store contract on both backends, plus Redis-specific layout and eviction behaviour."""

from __future__ import annotations

import os
import re
import time
import uuid

import msgpack
import pytest
import redis as redis_sync

from fourrc.server.jobs.generation import job_of, new_job_generation, supersedes
from fourrc.server.store import AlreadyCommitted, HotFrameCache, IncompleteVideo, TakenOver, VideoGone, VideoMeta
from fourrc.server.store.memory import MemoryLatentStore
from fourrc.server.store.redis import RedisLatentStore, part_count

pytestmark = pytest.mark.anyio


def make_meta(video_id: str, n: int, nbytes: int, generation: str, extras=()) -> VideoMeta:
    return VideoMeta(
        video_id=video_id,
        n_frames=n,
        timestamps=[i / 10 for i in range(n)],
        image_size=(28, 42),
        patch_grid=(2, 3),
        source_size=(30, 40),
        source_indices=list(range(n)),
        model_hash="m",
        preset="tiny",
        dtype="float16",
        frame_nbytes=nbytes,
        reference_view=0,
        has_time_token=True,
        created_at=time.time(),
        generation=generation,
        extras=list(extras),
    )


def frames_of(n: int, nbytes: int, seed: int = 0) -> dict[int, bytes]:
    return {
        i: os.urandom(nbytes) if seed else bytes([(i * 7 + k) % 251 for k in range(64)]) * (nbytes // 64)
        for i in range(n)
    }


@pytest.fixture(params=["memory", "redis"])
async def store(request, redis_url, key_prefix):
    if request.param == "memory":
        yield MemoryLatentStore(capacity_bytes=64 << 20)
    else:
        s = RedisLatentStore.from_url(redis_url, prefix=key_prefix, part_bytes=1000)
        yield s
        await s.close()


async def test_invisible_until_commit_then_reads_exact_frames(store):
    vid, gen = uuid.uuid4().hex, "g1"
    frames = frames_of(5, 2560, seed=1)
    await store.write_frames(vid, {i: frames[i] for i in (0, 1, 2)}, generation=gen)
    assert await store.get_meta(vid) is None
    await store.write_frames(vid, {i: frames[i] for i in (3, 4)}, generation=gen)
    await store.write_extra(vid, "cams", b"camera-tokens", generation=gen)
    meta = make_meta(vid, 5, 2560, gen, extras=["cams"])
    await store.commit(meta, ttl_s=60)
    got = await store.get_meta(vid)
    assert got == meta
    blobs = await store.read_frames(got, [4, 0, 2])
    assert [bytes(b) for b in blobs] == [frames[4], frames[0], frames[2]]
    assert await store.read_extra(got, "cams") == b"camera-tokens"


async def test_commit_refuses_missing_frames_and_publishes_nothing(store):
    vid = uuid.uuid4().hex
    await store.write_frames(vid, frames_of(2, 128), generation="g")
    with pytest.raises(IncompleteVideo):
        await store.commit(make_meta(vid, 3, 128, "g"), ttl_s=60)
    assert await store.get_meta(vid) is None
    with pytest.raises(IncompleteVideo):  # extras are part of the video too
        await store.commit(make_meta(vid, 2, 128, "g", extras=["cams"]), ttl_s=60)


async def test_new_generation_replaces_a_half_written_encode(store):
    vid = uuid.uuid4().hex
    await store.write_frames(vid, {0: b"old" * 100, 1: b"old" * 100}, generation="crashed")
    await store.write_frames(vid, {0: b"new" * 100}, generation="retry")
    with pytest.raises(IncompleteVideo):  # frame 1 of the crashed encode must not count
        await store.commit(make_meta(vid, 2, 300, "retry"), ttl_s=60)
    await store.write_frames(vid, {1: b"new" * 100}, generation="retry")
    meta = make_meta(vid, 2, 300, "retry")
    await store.commit(meta, ttl_s=60)
    assert [bytes(b) for b in await store.read_frames(meta, [0, 1])] == [b"new" * 100] * 2


async def test_delete_and_stale_meta_are_clean_misses(store):
    vid = uuid.uuid4().hex
    await store.write_frames(vid, frames_of(2, 128), generation="g")
    meta = make_meta(vid, 2, 128, "g")
    await store.commit(meta, ttl_s=60)
    assert await store.delete(vid)
    assert await store.get_meta(vid) is None
    with pytest.raises(VideoGone):
        await store.read_frames(meta, [0])
    assert not await store.delete(vid)


async def test_expiry_is_a_clean_miss(store):
    vid = uuid.uuid4().hex
    await store.write_frames(vid, frames_of(1, 128), generation="g")
    meta = make_meta(vid, 1, 128, "g")
    await store.commit(meta, ttl_s=1)
    assert await store.get_meta(vid) is not None
    if isinstance(store, MemoryLatentStore):
        store._clock = lambda: time.time() + 5
    else:
        time.sleep(1.2)
    assert await store.get_meta(vid) is None
    with pytest.raises(VideoGone):
        await store.read_frames(meta, [0])


async def test_memory_store_evicts_whole_least_recently_used_videos():
    store = MemoryLatentStore(capacity_bytes=10_000)
    for name in ("a", "b"):
        await store.write_frames(name, {i: bytes(1000) for i in range(4)}, generation="g")
        await store.commit(make_meta(name, 4, 1000, "g"), ttl_s=60)
    await store.get_meta("a")  # a is now more recent than b
    await store.write_frames("c", {i: bytes(1000) for i in range(4)}, generation="g")
    await store.commit(make_meta("c", 4, 1000, "g"), ttl_s=60)
    assert await store.get_meta("b") is None  # evicted whole
    assert await store.get_meta("a") is not None and await store.get_meta("c") is not None
    stats = await store.stats()
    assert stats.videos == 2 and stats.bytes == 8000 <= stats.capacity_bytes


async def test_memory_store_video_evicted_while_written_fails_commit():
    store = MemoryLatentStore(capacity_bytes=5_000)
    await store.write_frames("a", {0: bytes(3000)}, generation="g")
    await store.write_frames("b", {0: bytes(3000)}, generation="g")  # evicts a (pending)
    with pytest.raises(IncompleteVideo):
        await store.commit(make_meta("a", 1, 3000, "g"), ttl_s=60)
    assert await store.get_meta("a") is None


async def test_redis_layout_parts_just_under_a_size_class(redis_url, key_prefix):
    store = RedisLatentStore.from_url(redis_url, prefix=key_prefix)  # default part size
    nbytes = 9 * 1024 * 1024  # larger than a part: split
    frame = os.urandom(nbytes)
    await store.write_frames("v", {0: frame}, generation="g")
    meta = make_meta("v", 1, nbytes, "g")
    await store.commit(meta, ttl_s=120)
    r = redis_sync.Redis.from_url(redis_url)
    key = store.key("v")
    fields = sorted(f.decode() for f in r.hkeys(key))
    assert fields == ["f0.0", "f0.1", "f0.2", "gen", "meta"]
    assert part_count(nbytes, store.part_bytes) == 3
    assert r.hstrlen(key, "f0.0") == 4 * 1024 * 1024 - 512
    assert 0 < r.ttl(key) <= 120
    layout = msgpack.unpackb(r.hget(key, "meta"))
    assert layout["parts"] == 3 and layout["meta"]["video_id"] == "v"
    assert bytes((await store.read_frames(meta, [0]))[0]) == frame
    # a frame part 512 B under 4 MiB is charged ~4 MiB, not the next (5 MiB) class
    r.hset(key_prefix + ":probe", "a", bytes(4 * 1024 * 1024 - 512))
    r.hset(key_prefix + ":probe2", "a", bytes(4 * 1024 * 1024))
    under = r.memory_usage(key_prefix + ":probe")
    exact = r.memory_usage(key_prefix + ":probe2")
    assert under < 4.05 * 1024 * 1024 < 5 * 1024 * 1024 <= exact
    r.close()
    await store.close()


async def test_redis_eviction_removes_whole_videos(redis_server_factory):
    server = redis_server_factory("--maxmemory", "24mb", "--maxmemory-policy", "allkeys-lru")
    store = RedisLatentStore.from_url(server.url, prefix="ev", part_bytes=1 << 20)
    metas = []
    for k in range(12):  # 12 videos x 4 MB >> 24 MB
        vid = f"v{k}"
        meta = make_meta(vid, 4, 1 << 20, "g")
        try:  # evicted while written: the write or the commit says so
            await store.write_frames(vid, {i: os.urandom(1 << 20) for i in range(4)}, generation="g")
            await store.commit(meta, ttl_s=600)
            metas.append(meta)
        except IncompleteVideo:
            pass
    present = 0
    for meta in metas:
        if await store.get_meta(meta.video_id) is None:
            with pytest.raises(VideoGone):
                await store.read_frames(meta, [0, 1, 2, 3])
        else:
            present += 1
            blobs = await store.read_frames(meta, [0, 1, 2, 3])  # all or nothing
            assert all(len(b) == 1 << 20 for b in blobs)
    assert 0 < present < 12
    await store.close()


def test_hot_cache_is_bounded_and_generation_keyed():
    cache = HotFrameCache(capacity_bytes=250)
    cache.put("v", "g1", 0, "a", 100)
    cache.put("v", "g1", 1, "b", 100)
    assert cache.get("v", "g1", 0) == "a"  # 0 is now most recent
    cache.put("v", "g1", 2, "c", 100)  # evicts 1
    assert cache.get("v", "g1", 1) is None and cache.get("v", "g1", 0) == "a"
    assert cache.get("v", "g2", 0) is None  # another encode never hits
    cache.drop_video("v")
    assert cache.nbytes == 0 and cache.get("v", "g1", 2) is None


async def test_redis_reader_with_another_part_size_reads_what_was_written(redis_url, key_prefix):
    """The part layout is the writer's, stored with the video: a replica configured with another
    FOURRC_REDIS_PART_BYTES (a rolling change) reads every byte (it read one part, or none)."""
    writer = RedisLatentStore.from_url(redis_url, prefix=key_prefix, part_bytes=1000)
    frames = frames_of(3, 2560, seed=1)
    await writer.write_frames("v", frames, generation="g")
    await writer.commit(make_meta("v", 3, 2560, "g"), ttl_s=60)
    for part_bytes in (100, 1000, 1 << 20):
        reader = RedisLatentStore.from_url(redis_url, prefix=key_prefix, part_bytes=part_bytes)
        meta = await reader.get_meta("v")
        assert [bytes(b) for b in await reader.read_frames(meta, [2, 0, 1])] == [frames[2], frames[0], frames[1]]
        await reader.close()
    await writer.close()


async def test_redis_writer_that_lost_the_video_mid_write_writes_nothing(redis_url, key_prefix, monkeypatch):
    """Between two of a writer's batches another encode takes the video over: the stale writer's
    next batch is refused in the same script that would write it, so no stale frame lands."""
    import fourrc.server.store.redis as redis_store

    monkeypatch.setattr(redis_store, "PIPELINE_BYTES", 1)  # one batch per frame
    store = RedisLatentStore.from_url(redis_url, prefix=key_prefix)
    r = redis_sync.Redis.from_url(redis_url)
    key = store.key("v")

    class TakenOverAfterFirstFrame(dict):
        def items(self):
            for n, (i, blob) in enumerate(super().items()):
                if n == 1:  # the first batch is written: now a newer encode takes over
                    r.unlink(key)
                    r.hset(key, "gen", "newer")
                yield i, blob

    with pytest.raises(TakenOver, match="another encode took it over"):
        await store.write_frames(
            "v", TakenOverAfterFirstFrame({0: b"a" * 64, 1: b"b" * 64, 2: b"c" * 64}), generation="stale"
        )
    assert sorted(f.decode() for f in r.hkeys(key)) == ["gen"] and r.hget(key, "gen") == b"newer"
    r.close()
    await store.close()


async def test_commit_checks_every_field_and_a_repeated_commit_succeeds(store):
    vid = uuid.uuid4().hex
    frames = frames_of(3, 2560, seed=1)
    meta = make_meta(vid, 3, 2560, "g")
    await store.write_frames(vid, {1: frames[1], 2: frames[2]}, generation="g")
    if isinstance(store, RedisLatentStore):  # as many fields as expected, but not frame 0's
        # (a count of fields alone, as before, accepted this)
        redis_sync.Redis.from_url(redis_url_of(store)).hset(store.key(vid), mapping={f"s{i}": b"x" for i in range(3)})
    with pytest.raises(IncompleteVideo):
        await store.commit(meta, ttl_s=60)
    assert await store.get_meta(vid) is None
    other = uuid.uuid4().hex
    await store.write_frames(other, frames, generation="g")
    meta = make_meta(other, 3, 2560, "g")
    await store.commit(meta, ttl_s=60)
    await store.commit(meta, ttl_s=60)  # a retry after a lost reply
    got = await store.get_meta(other)
    assert [bytes(b) for b in await store.read_frames(got, [0, 1, 2])] == [frames[0], frames[1], frames[2]]


def redis_url_of(store: RedisLatentStore) -> str:
    kw = store._r.connection_pool.connection_kwargs
    return f"redis://{kw['host']}:{kw['port']}/{kw.get('db', 0)}"


async def test_a_read_only_redis_is_unavailable_not_an_error(redis_server_factory):
    """A replica after a failover answers READONLY to writes: that is a 503 (StoreUnavailable),
    for the latent store, the job store and the rate limiter alike, not a 500."""
    from fourrc.server.jobs.records import JobRecord, RedisJobStore
    from fourrc.server.limits import RedisTokenBucket
    from fourrc.server.store import StoreUnavailable

    primary = redis_server_factory()
    replica = redis_server_factory("--replicaof", "127.0.0.1", str(primary.port))
    latents = RedisLatentStore.from_url(replica.url)
    jobs = RedisJobStore.from_url(replica.url)
    bucket = RedisTokenBucket.from_url(replica.url, rate=10, burst=10)
    with pytest.raises(StoreUnavailable, match="read only replica"):
        await latents.write_frames("v", {0: b"x"}, generation="g")
    with pytest.raises(StoreUnavailable, match="read only replica"):
        await jobs.create(JobRecord(video_id="v", generation="g"), replace_generation=None, index_ttl_s=60)
    with pytest.raises(StoreUnavailable, match="read only replica"):
        await bucket.take("tenant")
    for client in (latents, jobs, bucket):
        await client.close()


async def test_a_writer_whose_video_another_attempt_took_over_stops(store):
    """A stalled worker whose job was reclaimed resumes writing: it must not wipe the newer
    attempt's frames, on either backend and whichever wrote first (attempt n of job g writes
    generation "g.n").  A video deleted (or evicted) under a writer fails its writes instead."""
    vid = uuid.uuid4().hex
    await store.write_frames(vid, {0: b"a" * 64}, generation="job.1")  # attempt 1 starts
    await store.write_frames(vid, {0: b"b" * 64, 1: b"b" * 64}, generation="job.2")  # attempt 2 takes over
    with pytest.raises(TakenOver):  # attempt 1 resumes
        await store.write_frames(vid, {1: b"a" * 64}, generation="job.1")
    await store.abandon(vid, "job.1")
    with pytest.raises(TakenOver):  # even as a first write: a later attempt holds the video
        await store.write_frames(vid, {1: b"a" * 64}, generation="job.1")
    await store.commit(make_meta(vid, 2, 64, "job.2"), ttl_s=60)
    with pytest.raises(TakenOver):  # nor does it replace the committed video
        await store.write_extra(vid, "cams", b"a", generation="job.1")
    meta = await store.get_meta(vid)
    assert meta.generation == "job.2"
    assert [bytes(b) for b in await store.read_frames(meta, [0, 1])] == [b"b" * 64, b"b" * 64]
    # nor does another job of the same video id (a re-upload after its record was lost): the id
    # is the hash of file, sampling and model, so the worker adopts the published video instead
    with pytest.raises(AlreadyCommitted):
        await store.write_frames(vid, {0: b"c" * 64}, generation="other.1")
    assert (await store.get_meta(vid)).generation == "job.2"
    # a cleanup by another job leaves it; the job's own cleanup removes it
    assert not await store.discard(vid, "other") and not await store.discard(vid, "jo")
    assert await store.discard(vid, "job") and await store.get_meta(vid) is None
    gone = uuid.uuid4().hex
    await store.write_frames(gone, {0: b"a" * 64}, generation="g.1")
    await store.delete(gone)
    with pytest.raises(IncompleteVideo) as info:
        await store.write_frames(gone, {1: b"a" * 64}, generation="g.1")
    assert type(info.value) is IncompleteVideo  # not TakenOver: the worker retries it
    assert await store.get_meta(gone) is None


async def test_a_commit_of_a_deleted_video_is_incomplete_not_taken_over(store):
    """A video evicted or deleted before its commit: IncompleteVideo (the worker retries the job),
    not TakenOver (the worker would leave the job to an attempt that does not exist)."""
    vid = uuid.uuid4().hex
    await store.write_frames(vid, {0: b"a" * 64}, generation="g.1")
    await store.delete(vid)
    with pytest.raises(IncompleteVideo) as info:
        await store.commit(make_meta(vid, 1, 64, "g.1"), ttl_s=60)
    assert type(info.value) is IncompleteVideo


async def test_a_redis_that_refuses_writes_after_a_failed_save_is_unavailable(redis_server_factory, tmp_path):
    """MISCONF (an RDB save failed; Redis refuses writes until one succeeds) is a 503 on every
    path, also inside a MULTI, where redis-py rewrites the reply to "Command # 1 (...) of pipeline
    caused error: MISCONF ..." (it escaped as a ResponseError: a 500 for DELETE /videos/{id})."""
    import shutil

    from fourrc.server.jobs.records import JobRecord, RedisJobStore
    from fourrc.server.store import StoreUnavailable

    data = tmp_path / "rdb"
    data.mkdir()
    server = redis_server_factory("--save", "3600 1", "--dir", str(data))
    r = redis_sync.Redis.from_url(server.url)
    jobs = RedisJobStore.from_url(server.url)
    await jobs.create(JobRecord(video_id="v", generation="g"), replace_generation=None, index_ttl_s=60)
    shutil.rmtree(data)  # the next save cannot write its file
    r.bgsave()
    for _ in range(100):
        if r.info("persistence")["rdb_last_bgsave_status"] == "err":
            break
        time.sleep(0.05)
    with pytest.raises(StoreUnavailable, match="MISCONF"):
        await jobs.update("v", "g", stage="encoding")  # WATCH / MULTI
    with pytest.raises(StoreUnavailable, match="MISCONF"):
        await jobs.delete("v")  # a transaction pipeline
    await jobs.close()
    r.config_set("save", "")  # else the shutdown's own save fails and Redis refuses to exit
    r.close()


async def test_an_adopted_video_is_kept_by_the_cleanup_of_the_job_that_published_it(store):
    """Job g published the video, job g2 (a re-upload) adopted it: g's late cleanup leaves it."""
    vid = uuid.uuid4().hex
    await store.write_frames(vid, {0: b"a" * 64}, generation="g.1")
    await store.commit(make_meta(vid, 1, 64, "g.1"), ttl_s=60)
    assert not await store.adopt(vid, "g.0", "g2")  # only the published generation
    assert await store.adopt(vid, "g.1", "g2")
    assert not await store.discard(vid, "g") and not await store.discard(vid, "g.1")
    assert (await store.get_meta(vid)).generation == "g.1"
    await store.commit(make_meta(vid, 1, 64, "g.1"), ttl_s=60)  # a retried commit still succeeds
    assert await store.discard(vid, "g2") and await store.get_meta(vid) is None
    assert not await store.adopt(vid, "g.1", "g2")  # gone


async def test_a_run_of_an_earlier_job_never_replaces_a_later_jobs_half_written_video(store):
    """A stale run of a deleted job resumes while the re-upload's job writes the same video id:
    whichever writes first, the later job keeps the video (job generations are ordered by their
    creation time), and the refusal names the holder.  A name not of the job form is not ordered:
    any first write of another job replaces its half-written video."""
    old, new = new_job_generation(10**18), new_job_generation(10**18 + 1)
    vid = uuid.uuid4().hex
    await store.write_frames(vid, {0: b"n" * 64}, generation=f"{new}.1")  # the new job's run writes
    with pytest.raises(TakenOver) as info:  # the stale run's first write
        await store.write_frames(vid, {0: b"o" * 64}, generation=f"{old}.3")
    assert info.value.holder == f"{new}.1"
    await store.write_frames(vid, {1: b"n" * 64}, generation=f"{new}.1")  # the new run goes on
    await store.commit(make_meta(vid, 2, 64, f"{new}.1"), ttl_s=60)
    meta = await store.get_meta(vid)
    assert [bytes(b) for b in await store.read_frames(meta, [0, 1])] == [b"n" * 64] * 2
    other = uuid.uuid4().hex  # the stale run wrote first: the new job's first write replaces it
    await store.write_frames(other, {0: b"o" * 64}, generation=f"{old}.1")
    await store.write_frames(other, {0: b"n" * 64}, generation=f"{new}.1")
    with pytest.raises(TakenOver):
        await store.write_frames(other, {1: b"o" * 64}, generation=f"{old}.1")
    unordered = uuid.uuid4().hex
    await store.write_frames(unordered, {0: b"a" * 64}, generation="b" * 32 + ".1")
    await store.write_frames(unordered, {0: b"c" * 64}, generation=f"{old}.1")  # replaced
    await store.write_frames(unordered, {1: b"c" * 64}, generation=f"{old}.1")


def test_job_generations_are_unique_and_ordered_by_creation():
    made = [new_job_generation() for _ in range(200)]
    assert len(set(made)) == 200 and all(re.fullmatch(r"t[0-9]{19}x[0-9a-f]{12}", g) for g in made)
    a, b = new_job_generation(5 * 10**17), new_job_generation(2 * 10**18)  # fixed width: 0-padded
    assert supersedes(f"{b}.1", f"{a}.7") and not supersedes(f"{a}.7", f"{b}.1")
    assert supersedes(f"{a}.2", f"{a}.1") and not supersedes(f"{a}.1", f"{a}.1")
    assert not supersedes("x" * 32 + ".1", f"{a}.1") and not supersedes(f"{b}", f"{a}.1")
    assert job_of(f"{a}.12") == a and job_of(a) == a


async def test_a_delete_removes_an_earlier_or_its_own_jobs_video_but_not_a_later_jobs(store):
    """``discard(..., or_earlier=True)`` (DELETE, once the record is gone) removes the video of
    the deleted job or of any earlier one, which no live job can own any more (a record lost,
    a stale run's late publish); only a later job's (a racing re-upload's) stays.  Owners of
    the older form (plain ids) count as earlier."""
    early, mine, late = (new_job_generation(10**18 + i) for i in range(3))
    for owner, kept in ((early, False), ("c" * 32, False), (mine, False), (late, True)):
        vid = uuid.uuid4().hex
        await store.write_frames(vid, {0: b"a" * 64}, generation=f"{owner}.1")
        await store.commit(make_meta(vid, 1, 64, f"{owner}.1"), ttl_s=60)
        if owner != mine:
            assert not await store.discard(vid, mine)  # the plain rule (a worker's cleanup): only its own
        removed = await store.discard(vid, mine, or_earlier=True)
        assert removed is not kept and (await store.get_meta(vid) is not None) is kept, owner
    adopted = uuid.uuid4().hex  # adopted by a later job: the adopter owns it now
    await store.write_frames(adopted, {0: b"a" * 64}, generation=f"{early}.1")
    await store.commit(make_meta(adopted, 1, 64, f"{early}.1"), ttl_s=60)
    assert await store.adopt(adopted, f"{early}.1", late)
    assert not await store.discard(adopted, mine, or_earlier=True)
    assert await store.discard(adopted, late, or_earlier=True)


async def test_the_discard_and_write_rules_read_job_times_alike_in_lua_and_python(store):
    """The Redis store's Lua scripts and the memory store (Python) must agree on which strings are
    ordered job generations: only ``t`` + 19 digits + ``x`` + 12 lowercase hex digits (a pattern
    that took any hex would make an odd generation a "later job" in Redis and not in memory)."""
    mine, late = new_job_generation(10**18 + 5), f"{10**18 + 9:019d}"
    odd = [f"t{late}xABCDEF012345", f"t{late}xabc", f"t{late}x{'a' * 40}", f"t{late}xabcdef012345\n"]
    for job in odd:  # none is ordered: earlier than any ordered job, so DELETE removes its video
        vid = uuid.uuid4().hex
        await store.write_frames(vid, {0: b"a" * 64}, generation=f"{job}.1")
        await store.commit(make_meta(vid, 1, 64, f"{job}.1"), ttl_s=60)
        assert await store.discard(vid, mine, or_earlier=True), job
        half = uuid.uuid4().hex  # nor does it hold a half-written video against an ordered job
        await store.write_frames(half, {0: b"a" * 64}, generation=f"{job}.1")
        await store.write_frames(half, {0: b"b" * 64}, generation=f"{mine}.1")
