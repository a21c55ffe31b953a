"""The embedded latent store: process memory, bounded in bytes, least-recently-used videos evicted whole."""

from __future__ import annotations

import threading
import time
from collections import OrderedDict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from fourrc.server.jobs.generation import discardable, supersedes
from fourrc.server.store.base import (
    AlreadyCommitted,
    IncompleteVideo,
    LatentStore,
    StoreStats,
    TakenOver,
    VideoGone,
    VideoMeta,
)


@dataclass
class _Entry:
    generation: str
    frames: dict[int, bytes] = field(default_factory=dict)
    extras: dict[str, bytes] = field(default_factory=dict)
    meta: VideoMeta | None = None
    expires_at: float = float("inf")
    nbytes: int = 0
    adopted_by: str | None = None  # the job that adopted the published video (LatentStore.adopt)


class MemoryLatentStore(LatentStore):
    """An LRU of whole videos bounded by ``capacity_bytes`` (frames being written count too).

    Eviction removes whole videos only, so a reader sees a video entirely or not at all; a video
    evicted while being written fails its commit with :class:`IncompleteVideo`.
    """

    def __init__(self, capacity_bytes: int, clock=time.time):
        self.capacity_bytes = capacity_bytes
        self._clock = clock
        self._videos: OrderedDict[str, _Entry] = OrderedDict()
        self._bytes = 0
        self._lock = threading.Lock()  # the worker may call from its own thread
        self._started: set[tuple[str, str]] = set()  # (video, generation) this store has begun to write

    # -- internals (hold the lock) -----------------------------------------------------------
    def _live(self, video_id: str) -> _Entry | None:
        entry = self._videos.get(video_id)
        if entry is not None and entry.expires_at <= self._clock():
            self._drop(video_id)
            return None
        return entry

    def _drop(self, video_id: str) -> bool:
        entry = self._videos.pop(video_id, None)
        if entry is None:
            return False
        self._bytes -= entry.nbytes
        return True

    def _entry_for_write(self, video_id: str, generation: str) -> _Entry:
        entry = self._live(video_id)
        if entry is None or entry.generation != generation:
            if (video_id, generation) in self._started:  # this writer's video is gone or replaced
                if entry is None:
                    raise IncompleteVideo(f"video {video_id} was evicted or deleted while it was written")
                raise TakenOver(f"video {video_id}: another encode took it over while this one was writing")
            if entry is not None and entry.meta is not None:
                raise AlreadyCommitted(f"video {video_id} is already published ({entry.generation})")
            if entry is not None and supersedes(entry.generation, generation):
                raise TakenOver(f"video {video_id}: a later run or job ({entry.generation}) holds it", entry.generation)
            if entry is not None:
                self._drop(video_id)
            entry = _Entry(generation=generation)
            self._videos[video_id] = entry
            self._started.add((video_id, generation))
        self._videos.move_to_end(video_id)
        return entry

    def _add_bytes(self, entry: _Entry, delta: int, keep: str) -> None:
        entry.nbytes += delta
        self._bytes += delta
        while self._bytes > self.capacity_bytes and self._videos:
            oldest = next(iter(self._videos))
            if oldest == keep and len(self._videos) == 1:
                break  # a single video larger than the store: keep it, the commit will tell
            self._drop(oldest if oldest != keep else list(self._videos)[1])

    # -- LatentStore -------------------------------------------------------------------------
    async def write_frames(self, video_id: str, frames: Mapping[int, bytes], *, generation: str) -> None:
        with self._lock:
            entry = self._entry_for_write(video_id, generation)
            delta = 0
            for index, blob in frames.items():
                old = entry.frames.get(index)
                delta += len(blob) - (len(old) if old is not None else 0)
                entry.frames[index] = bytes(blob)
            self._add_bytes(entry, delta, keep=video_id)

    async def write_extra(self, video_id: str, name: str, data: bytes, *, generation: str) -> None:
        with self._lock:
            entry = self._entry_for_write(video_id, generation)
            old = entry.extras.get(name)
            entry.extras[name] = bytes(data)
            self._add_bytes(entry, len(data) - (len(old) if old is not None else 0), keep=video_id)

    async def discard(self, video_id: str, job_generation: str, *, or_earlier: bool = False) -> bool:
        with self._lock:
            entry = self._live(video_id)
            if entry is None:
                return False
            owner = entry.adopted_by or entry.generation
            return discardable(owner, job_generation, or_earlier) and self._drop(video_id)

    async def adopt(self, video_id: str, generation: str, job_generation: str) -> bool:
        with self._lock:
            entry = self._live(video_id)
            if entry is None or entry.meta is None or entry.generation != generation:
                return False
            entry.adopted_by = job_generation
            return True

    async def abandon(self, video_id: str, generation: str) -> None:
        with self._lock:
            self._started.discard((video_id, generation))

    async def commit(self, meta: VideoMeta, ttl_s: int) -> None:
        with self._lock:
            # this write is over, whatever the outcome (a failed commit is retried as a new attempt)
            self._started.discard((meta.video_id, meta.generation))
            entry = self._live(meta.video_id)
            if entry is None or entry.generation != meta.generation:
                raise IncompleteVideo(f"video {meta.video_id}: no frames of this encode are present")
            missing = [i for i in range(meta.n_frames) if i not in entry.frames]
            missing_extras = [n for n in meta.extras if n not in entry.extras]
            if missing or missing_extras:
                raise IncompleteVideo(f"video {meta.video_id}: missing frames {missing[:8]} extras {missing_extras}")
            if self._bytes > self.capacity_bytes:
                self._drop(meta.video_id)
                raise IncompleteVideo(f"video {meta.video_id} is larger than the store's capacity")
            entry.meta = meta
            entry.expires_at = self._clock() + ttl_s

    async def get_meta(self, video_id: str) -> VideoMeta | None:
        with self._lock:
            entry = self._live(video_id)
            if entry is None or entry.meta is None:
                return None
            self._videos.move_to_end(video_id)
            return entry.meta

    def _committed(self, meta: VideoMeta) -> _Entry:
        entry = self._live(meta.video_id)
        if entry is None or entry.meta is None or entry.generation != meta.generation:
            raise VideoGone(meta.video_id)
        self._videos.move_to_end(meta.video_id)
        return entry

    async def read_frames(self, meta: VideoMeta, indices: Sequence[int]) -> list[bytes]:
        with self._lock:
            entry = self._committed(meta)
            return [entry.frames[i] for i in indices]

    async def read_extra(self, meta: VideoMeta, name: str) -> bytes:
        with self._lock:
            return self._committed(meta).extras[name]

    async def delete(self, video_id: str) -> bool:
        with self._lock:
            return self._drop(video_id)

    async def stats(self) -> StoreStats:
        with self._lock:
            for vid in [v for v, e in self._videos.items() if e.expires_at <= self._clock()]:
                self._drop(vid)
            committed = sum(1 for e in self._videos.values() if e.meta is not None)
            return StoreStats(videos=committed, bytes=self._bytes, capacity_bytes=self.capacity_bytes)

    async def ping(self) -> None:
        return None
