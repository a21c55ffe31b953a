"""The Redis latent store: one hash per video, frames as fields, published by an atomic commit.

Layout of key ``{prefix}:lat:{video_id}``:

- ``gen``: the encode generation that wrote the fields (a new generation wipes the hash first);
- ``f{index}.{part}``: raw bytes of serialised frame ``index``; a frame larger than
  ``part_bytes`` (default 4 MiB - 512 B, just under a jemalloc size class, so a value does not
  spill 25 % into the next class) is split into consecutive parts;
- ``x:{name}``: small per-video extras (e.g. all camera tokens);
- ``meta``: msgpack of :class:`VideoMeta` plus the part layout (the writer's part size and each
  frame's part count: a reader uses those, not its own setting), written last by a Lua script
  that checks that every expected field of this generation is present and sets the TTL.

One key per video means Redis evicts (allkeys-lru) or expires a video whole, so a reader sees
all frames or none.  Every write checks ``gen`` in the same script that writes, and a reader
re-checks it on every frame read, so frames of a re-encode are never mixed with those or the
meta of an earlier one.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import msgpack
import redis.asyncio as aioredis
from redis.exceptions import OutOfMemoryError, RedisError

from fourrc.server.jobs import generation
from fourrc.server.store.base import (
    AlreadyCommitted,
    IncompleteVideo,
    LatentStore,
    StoreFull,
    StoreStats,
    StoreUnavailable,
    TakenOver,
    VideoGone,
    VideoMeta,
)
from fourrc.server.store.redis_errors import reply_code, unavailable

# A half-written video expires on its own if its writer dies.
PENDING_TTL_S = 3600
# Bound the bytes buffered by one pipeline (redis-py buffers a pipeline in memory).
PIPELINE_BYTES = 32 * 1024 * 1024

# The first write of a generation: replace what the key holds, writing nothing instead when that
# is a published video (-3: base.AlreadyCommitted) or a generation that supersedes this one
# ({-1, holder}).  ARGV: generation, pending ttl.
_WRITE_PREFIX = (
    generation.LUA
    + """
local g = redis.call('HGET', KEYS[1], 'gen')
if g == ARGV[1] then return 0 end
if g then
  if redis.call('HEXISTS', KEYS[1], 'meta') == 1 then return -3 end
  if supersedes(g, ARGV[1]) then return {-1, g} end
end
redis.call('UNLINK', KEYS[1])
redis.call('HSET', KEYS[1], 'gen', ARGV[1])
redis.call('EXPIRE', KEYS[1], ARGV[2])
return 1
"""
)

# Fields are written only while ``gen`` is the writer's: a writer that lost the video to another
# encode between two batches gets -1, one whose video was evicted or deleted -2; neither writes.
# ARGV: generation, field, value, ...
_WRITE_IF_GENERATION = """
local g = redis.call('HGET', KEYS[1], 'gen')
if not g then return -2 end
if g ~= ARGV[1] then return -1 end
for i = 2, #ARGV, 2 do redis.call('HSET', KEYS[1], ARGV[i], ARGV[i + 1]) end
return 1
"""

# ARGV: generation, meta, ttl, then every field the video must have.  Exactly those fields (and
# 'gen') must be present; a repeated commit of the same generation (a retry after a lost reply)
# succeeds again.
_COMMIT = """
local g = redis.call('HGET', KEYS[1], 'gen')
if not g then return -2 end
if g ~= ARGV[1] then return -1 end
for i = 4, #ARGV do
  if redis.call('HEXISTS', KEYS[1], ARGV[i]) == 0 then return -2 end
end
local extra = redis.call('HEXISTS', KEYS[1], 'meta') + redis.call('HEXISTS', KEYS[1], 'job')
if redis.call('HLEN', KEYS[1]) - extra ~= #ARGV - 2 then return -2 end
redis.call('HSET', KEYS[1], 'meta', ARGV[2])
redis.call('EXPIRE', KEYS[1], ARGV[3])
return 1
"""


# Mark a published video as the answer of job ARGV[2] (base.LatentStore.adopt).  ARGV: generation, job.
_ADOPT = """
if redis.call('HGET', KEYS[1], 'gen') ~= ARGV[1] or redis.call('HEXISTS', KEYS[1], 'meta') == 0 then return 0 end
redis.call('HSET', KEYS[1], 'job', ARGV[2])
return 1
"""

# Delete the key only if job ARGV[1] may (generation.discardable; its owner is the job that
# adopted it, else its generation).  ARGV: job, or_earlier ('1' or '0').
_DISCARD = (
    generation.LUA
    + """
local g = redis.call('HGET', KEYS[1], 'job') or redis.call('HGET', KEYS[1], 'gen')
if g and discardable(g, ARGV[1], ARGV[2] == '1') then return redis.call('UNLINK', KEYS[1]) end
return 0
"""
)


def part_count(nbytes: int, part_bytes: int) -> int:
    return max(1, -(-nbytes // part_bytes))


def split_parts(blob: bytes | memoryview, part_bytes: int) -> list[memoryview]:
    view = memoryview(blob)
    return [view[i : i + part_bytes] for i in range(0, max(len(view), 1), part_bytes)]


def _read_error(exc: RedisError) -> Exception:
    return unavailable(exc, "latent Redis") or exc


def _write_error(exc: RedisError) -> Exception:
    if isinstance(exc, OutOfMemoryError) or reply_code(exc) == "OOM" or "'maxmemory'" in str(exc):
        return StoreFull(f"latent Redis is full: {exc}")
    return _read_error(exc)


class RedisLatentStore(LatentStore):
    def __init__(self, client: aioredis.Redis, *, prefix: str = "fourrc", part_bytes: int = 4 * 1024 * 1024 - 512):
        self._r = client
        self._prefix = prefix
        self.part_bytes = part_bytes
        self._write_prefix = client.register_script(_WRITE_PREFIX)
        self._write_if_generation = client.register_script(_WRITE_IF_GENERATION)
        self._commit = client.register_script(_COMMIT)
        self._discard = client.register_script(_DISCARD)
        self._adopt = client.register_script(_ADOPT)
        # parts per frame written by this process, per (video, generation), until its commit
        self._written: dict[tuple[str, str], dict[int, int]] = {}

    @classmethod
    def from_url(cls, url: str, **kwargs) -> RedisLatentStore:
        # 1 MiB socket reads: frames are MB-sized (redis-py's default is 32 KiB).
        client = aioredis.Redis.from_url(url, socket_read_size=1 << 20, socket_timeout=10, socket_connect_timeout=3)
        return cls(client, **kwargs)

    def key(self, video_id: str) -> str:
        return f"{self._prefix}:lat:{video_id}"

    # -- writes ------------------------------------------------------------------------------
    async def _ensure_generation(self, key: str, video_id: str, generation: str) -> None:
        result = await self._write_prefix(keys=[key], args=[generation, PENDING_TTL_S])
        if result == -3:
            raise AlreadyCommitted(f"video {video_id} is already published")
        if isinstance(result, list):  # [-1, holder]
            holder = result[1].decode() if isinstance(result[1], bytes) else str(result[1])
            raise TakenOver(f"video {video_id}: a later run or job ({holder}) holds it", holder)

    async def _write_fields(self, key: str, video_id: str, generation: str, fields: list) -> None:
        """HSET ``fields`` (name, value, name, value, ...) while the key is this generation's."""
        result = await self._write_if_generation(keys=[key], args=[generation, *fields])
        if result != 1:
            self._written.pop((video_id, generation), None)  # this writer is done with it
        if result == -1:
            raise TakenOver(f"video {video_id}: another encode took it over while this one was writing")
        if result != 1:
            raise IncompleteVideo(f"video {video_id} was evicted or deleted while it was written")

    async def _begin(self, key: str, video_id: str, generation: str) -> dict[int, int]:
        """The parts written so far by this store object for (video, generation); the first write
        of a generation replaces whatever the key held (a half-written earlier encode)."""
        written = self._written.get((video_id, generation))
        if written is None:
            await self._ensure_generation(key, video_id, generation)
            written = self._written[(video_id, generation)] = {}
        return written

    async def discard(self, video_id: str, job_generation: str, *, or_earlier: bool = False) -> bool:
        try:
            return bool(await self._discard(keys=[self.key(video_id)], args=[job_generation, int(or_earlier)]))
        except RedisError as exc:
            raise _read_error(exc) from exc

    async def adopt(self, video_id: str, generation: str, job_generation: str) -> bool:
        try:
            return bool(await self._adopt(keys=[self.key(video_id)], args=[generation, job_generation]))
        except RedisError as exc:
            raise _write_error(exc) from exc

    async def abandon(self, video_id: str, generation: str) -> None:
        self._written.pop((video_id, generation), None)

    async def write_frames(self, video_id: str, frames: Mapping[int, bytes], *, generation: str) -> None:
        key = self.key(video_id)
        try:
            written = await self._begin(key, video_id, generation)
            fields, buffered = [], 0
            for index, blob in frames.items():
                parts = split_parts(blob, self.part_bytes)
                for p, part in enumerate(parts):
                    fields += [f"f{index}.{p}", part]
                    buffered += len(part)
                written[index] = len(parts)
                if buffered >= PIPELINE_BYTES:
                    await self._write_fields(key, video_id, generation, fields)
                    fields, buffered = [], 0
            if fields:
                await self._write_fields(key, video_id, generation, fields)
        except RedisError as exc:
            raise _write_error(exc) from exc

    async def write_extra(self, video_id: str, name: str, data: bytes, *, generation: str) -> None:
        key = self.key(video_id)
        try:
            await self._begin(key, video_id, generation)
            await self._write_fields(key, video_id, generation, [f"x:{name}", data])
        except RedisError as exc:
            raise _write_error(exc) from exc

    async def commit(self, meta: VideoMeta, ttl_s: int) -> None:
        # this write is over, whatever the outcome (a failed commit is retried as a new attempt)
        written = self._written.pop((meta.video_id, meta.generation), {})
        # A frame this process did not write (none, in the worker) has the count its size gives.
        frame_parts = [written.get(i, part_count(meta.frame_nbytes, self.part_bytes)) for i in range(meta.n_frames)]
        fields = [f"f{i}.{p}" for i, n in enumerate(frame_parts) for p in range(n)]
        fields += [f"x:{name}" for name in meta.extras]
        payload = msgpack.packb(
            {
                "meta": meta.to_dict() | {"store_layout": {}},
                "parts": max(frame_parts, default=1),
                "part_bytes": self.part_bytes,
                "frame_parts": frame_parts,
            }
        )
        try:
            result = await self._commit(keys=[self.key(meta.video_id)], args=[meta.generation, payload, ttl_s, *fields])
        except RedisError as exc:
            raise _write_error(exc) from exc
        if result == -1:
            raise TakenOver(f"video {meta.video_id}: commit refused, another encode took over")
        if result != 1:
            raise IncompleteVideo(f"video {meta.video_id}: commit refused, frames are missing (evicted while written?)")

    # -- reads -------------------------------------------------------------------------------
    async def _get_layout(self, video_id: str) -> dict | None:
        try:
            raw = await self._r.hget(self.key(video_id), "meta")
        except RedisError as exc:
            raise _read_error(exc) from exc
        return None if raw is None else msgpack.unpackb(raw)

    async def get_meta(self, video_id: str) -> VideoMeta | None:
        layout = await self._get_layout_or_drop(video_id)
        if layout is None:
            return None
        meta = VideoMeta.from_dict(layout["meta"])
        # Videos committed before frame_parts was stored have one part count for every frame.
        frame_parts = layout.get("frame_parts") or [int(layout["parts"])] * meta.n_frames
        meta.store_layout = {"part_bytes": int(layout["part_bytes"]), "frame_parts": [int(n) for n in frame_parts]}
        return meta

    async def _get_layout_or_drop(self, video_id: str) -> dict | None:
        """The layout, or None; a ``meta`` that does not parse is a miss, and the video is dropped."""
        try:
            layout = await self._get_layout(video_id)
            if layout is not None:
                VideoMeta.from_dict(layout["meta"])
                int(layout["parts"])
            return layout
        except (StoreUnavailable, RedisError):
            raise
        except Exception:  # noqa: BLE001 - corrupt meta: never answer from it
            await self.delete(video_id)
            return None

    async def _hmget_checked(self, meta: VideoMeta, fields: list[str]) -> list[bytes]:
        try:
            values = await self._r.hmget(self.key(meta.video_id), ["gen", *fields])
        except RedisError as exc:
            raise _read_error(exc) from exc
        gen, *values = values
        if gen is None or gen.decode() != meta.generation or any(v is None for v in values):
            raise VideoGone(meta.video_id)
        return values

    async def read_frames(self, meta: VideoMeta, indices: Sequence[int]) -> list[bytes | bytearray]:
        layout = meta.store_layout
        if "frame_parts" in layout:  # as written, whatever this reader's part size is
            counts = [layout["frame_parts"][i] for i in indices]
        else:  # a meta made elsewhere (tests): this store's own layout
            counts = [part_count(meta.frame_nbytes, self.part_bytes)] * len(indices)
        fields = [f"f{i}.{p}" for i, n in zip(indices, counts) for p in range(n)]
        values = await self._hmget_checked(meta, fields)
        if all(n == 1 for n in counts):
            return values
        out, k = [], 0
        for n in counts:
            if n == 1:
                out.append(values[k])
            else:
                # one allocation, no b"".join copy chain
                buf = bytearray(sum(len(v) for v in values[k : k + n]))
                offset = 0
                for v in values[k : k + n]:
                    buf[offset : offset + len(v)] = v
                    offset += len(v)
                out.append(buf)
            k += n
        return out

    async def read_extra(self, meta: VideoMeta, name: str) -> bytes:
        (value,) = await self._hmget_checked(meta, [f"x:{name}"])
        return value

    async def delete(self, video_id: str) -> bool:
        try:
            return bool(await self._r.unlink(self.key(video_id)))
        except RedisError as exc:
            raise _read_error(exc) from exc

    async def stats(self) -> StoreStats:
        try:
            info = await self._r.info("memory")
            videos = 0
            async for _ in self._r.scan_iter(match=f"{self._prefix}:lat:*", count=1000):
                videos += 1
        except RedisError as exc:
            raise _read_error(exc) from exc
        capacity = int(info.get("maxmemory", 0)) or None
        return StoreStats(videos=videos, bytes=int(info.get("used_memory", 0)), capacity_bytes=capacity)

    async def ping(self) -> None:
        try:
            await self._r.ping()
        except (RedisError, OSError) as exc:
            raise StoreUnavailable(f"latent Redis unreachable: {exc}") from exc

    async def close(self) -> None:
        await self._r.aclose()
