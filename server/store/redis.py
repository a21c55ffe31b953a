"""The Redis latent store: one hash per video, frames as fields, published by an atomic commit.

Layout of key ``{prefix}:lat:{video_id}`` (see docs/serving-notes in shared/spec, §2):

- ``gen``: the encode generation that wrote the fields (a new generation wipes the hash first);
- ``f{index}.{part}``: raw bytes of serialised frame ``index``; a frame larger than
  ``part_bytes`` (default 4 MiB - 512 B, just under a jemalloc size class, so a value does not
  spill 25 % into the next class) is split into consecutive parts;
- ``x:{name}``: small per-video extras (e.g. all camera tokens);
- ``meta``: msgpack of :class:`VideoMeta` plus the part layout, written last by a Lua script that
  checks that every expected field of this generation is present (``HLEN``) and sets the TTL.

One key per video means Redis evicts (allkeys-lru) or expires a video whole, so a reader sees
all frames or none; a reader also re-checks ``gen`` on every frame read, so frames of a
re-encode are never mixed with a meta of an earlier one.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import msgpack
import redis.asyncio as aioredis
from redis.exceptions import ConnectionError as RedisConnectionError
from redis.exceptions import OutOfMemoryError, RedisError, ResponseError
from redis.exceptions import TimeoutError as RedisTimeoutError

from fourrc.server.store.base import (
    IncompleteVideo,
    LatentStore,
    StoreFull,
    StoreStats,
    StoreUnavailable,
    VideoGone,
    VideoMeta,
)

# A half-written video expires on its own if its writer dies.
PENDING_TTL_S = 3600
# Bound the bytes buffered by one pipeline (redis-py buffers a pipeline in memory).
PIPELINE_BYTES = 32 * 1024 * 1024

_WRITE_PREFIX = """
local g = redis.call('HGET', KEYS[1], 'gen')
if g ~= ARGV[1] then
  redis.call('UNLINK', KEYS[1])
  redis.call('HSET', KEYS[1], 'gen', ARGV[1])
  redis.call('EXPIRE', KEYS[1], ARGV[2])
  return 1
end
return 0
"""

_COMMIT = """
if redis.call('HGET', KEYS[1], 'gen') ~= ARGV[1] then return -1 end
if redis.call('HLEN', KEYS[1]) ~= tonumber(ARGV[2]) then return -2 end
redis.call('HSET', KEYS[1], 'meta', ARGV[3])
redis.call('EXPIRE', KEYS[1], ARGV[4])
return 1
"""


def part_count(nbytes: int, part_bytes: int) -> int:
    return max(1, -(-nbytes // part_bytes))


def split_parts(blob: bytes | memoryview, part_bytes: int) -> list[memoryview]:
    view = memoryview(blob)
    return [view[i : i + part_bytes] for i in range(0, max(len(view), 1), part_bytes)]


def _unavailable(exc: Exception) -> StoreUnavailable:
    return StoreUnavailable(f"latent Redis unreachable: {exc}")


def _write_error(exc: ResponseError) -> Exception:
    if isinstance(exc, OutOfMemoryError) or str(exc).startswith("OOM") or "'maxmemory'" in str(exc):
        return StoreFull(f"latent Redis is full: {exc}")
    return exc


class RedisLatentStore(LatentStore):
    def __init__(self, client: aioredis.Redis, *, prefix: str = "fourrc", part_bytes: int = 4 * 1024 * 1024 - 512):
        self._r = client
        self._prefix = prefix
        self.part_bytes = part_bytes
        self._write_prefix = client.register_script(_WRITE_PREFIX)
        self._commit = client.register_script(_COMMIT)

    @classmethod
    def from_url(cls, url: str, **kwargs) -> "RedisLatentStore":
        # 1 MiB socket reads: frames are MB-sized (redis-py's default is 32 KiB).
        client = aioredis.Redis.from_url(url, socket_read_size=1 << 20, socket_timeout=10, socket_connect_timeout=3)
        return cls(client, **kwargs)

    def key(self, video_id: str) -> str:
        return f"{self._prefix}:lat:{video_id}"

    # -- writes ------------------------------------------------------------------------------
    async def _ensure_generation(self, key: str, generation: str) -> None:
        await self._write_prefix(keys=[key], args=[generation, PENDING_TTL_S])

    async def write_frames(self, video_id: str, frames: Mapping[int, bytes], *, generation: str) -> None:
        key = self.key(video_id)
        try:
            await self._ensure_generation(key, generation)
            pipe, buffered = self._r.pipeline(transaction=False), 0
            for index, blob in frames.items():
                for p, part in enumerate(split_parts(blob, self.part_bytes)):
                    pipe.hset(key, f"f{index}.{p}", part)
                    buffered += len(part)
                if buffered >= PIPELINE_BYTES:
                    await pipe.execute()
                    pipe, buffered = self._r.pipeline(transaction=False), 0
            await pipe.execute()
        except (RedisConnectionError, RedisTimeoutError) as exc:
            raise _unavailable(exc) from exc
        except ResponseError as exc:
            raise _write_error(exc) from exc

    async def write_extra(self, video_id: str, name: str, data: bytes, *, generation: str) -> None:
        key = self.key(video_id)
        try:
            await self._ensure_generation(key, generation)
            await self._r.hset(key, f"x:{name}", data)
        except (RedisConnectionError, RedisTimeoutError) as exc:
            raise _unavailable(exc) from exc
        except ResponseError as exc:
            raise _write_error(exc) from exc

    async def commit(self, meta: VideoMeta, ttl_s: int) -> None:
        parts = part_count(meta.frame_nbytes, self.part_bytes)
        expected = 1 + meta.n_frames * parts + len(meta.extras)
        payload = msgpack.packb({"meta": meta.to_dict(), "parts": parts, "part_bytes": self.part_bytes})
        try:
            result = await self._commit(keys=[self.key(meta.video_id)], args=[meta.generation, expected, payload, ttl_s])
        except (RedisConnectionError, RedisTimeoutError) as exc:
            raise _unavailable(exc) from exc
        except ResponseError as exc:
            raise _write_error(exc) from exc
        if result != 1:
            reason = "another encode took over" if result == -1 else "frames are missing (evicted while written?)"
            raise IncompleteVideo(f"video {meta.video_id}: commit refused, {reason}")

    # -- reads -------------------------------------------------------------------------------
    async def _get_layout(self, video_id: str) -> dict | None:
        try:
            raw = await self._r.hget(self.key(video_id), "meta")
        except (RedisConnectionError, RedisTimeoutError) as exc:
            raise _unavailable(exc) from exc
        return None if raw is None else msgpack.unpackb(raw)

    async def get_meta(self, video_id: str) -> VideoMeta | None:
        layout = await self._get_layout_or_drop(video_id)
        return None if layout is None else VideoMeta.from_dict(layout["meta"])

    async def _get_layout_or_drop(self, video_id: str) -> dict | None:
        """The layout, or None; a ``meta`` that does not parse is a miss, and the video is dropped."""
        try:
            layout = await self._get_layout(video_id)
            if layout is not None:
                VideoMeta.from_dict(layout["meta"])
                int(layout["parts"])
            return layout
        except StoreUnavailable:
            raise
        except Exception:  # noqa: BLE001 - corrupt meta: never answer from it
            await self.delete(video_id)
            return None

    async def _hmget_checked(self, meta: VideoMeta, fields: list[str]) -> list[bytes]:
        try:
            values = await self._r.hmget(self.key(meta.video_id), ["gen", *fields])
        except (RedisConnectionError, RedisTimeoutError) as exc:
            raise _unavailable(exc) from exc
        gen, *values = values
        if gen is None or gen.decode() != meta.generation or any(v is None for v in values):
            raise VideoGone(meta.video_id)
        return values

    async def read_frames(self, meta: VideoMeta, indices: Sequence[int]) -> list[bytes | bytearray]:
        parts = part_count(meta.frame_nbytes, self.part_bytes)
        fields = [f"f{i}.{p}" for i in indices for p in range(parts)]
        values = await self._hmget_checked(meta, fields)
        if parts == 1:
            return values
        out = []
        for k in range(len(indices)):
            buf = bytearray(meta.frame_nbytes)  # one allocation, no b"".join copy chain
            offset = 0
            for v in values[k * parts : (k + 1) * parts]:
                buf[offset : offset + len(v)] = v
                offset += len(v)
            if offset != meta.frame_nbytes:
                raise VideoGone(meta.video_id)
            out.append(buf)
        return out

    async def read_extra(self, meta: VideoMeta, name: str) -> bytes:
        (value,) = await self._hmget_checked(meta, [f"x:{name}"])
        return value

    async def delete(self, video_id: str) -> bool:
        try:
            return bool(await self._r.unlink(self.key(video_id)))
        except (RedisConnectionError, RedisTimeoutError) as exc:
            raise _unavailable(exc) from exc

    async def stats(self) -> StoreStats:
        try:
            info = await self._r.info("memory")
            videos = 0
            async for _ in self._r.scan_iter(match=f"{self._prefix}:lat:*", count=1000):
                videos += 1
        except (RedisConnectionError, RedisTimeoutError) as exc:
            raise _unavailable(exc) from exc
        capacity = int(info.get("maxmemory", 0)) or None
        return StoreStats(videos=videos, bytes=int(info.get("used_memory", 0)), capacity_bytes=capacity)

    async def ping(self) -> None:
        try:
            await self._r.ping()
        except (RedisError, OSError) as exc:
            raise _unavailable(exc) from exc

    async def close(self) -> None:
        await self._r.aclose()
