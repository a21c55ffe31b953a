"""The latent-store interface and the metadata every backend keeps per video."""

from __future__ import annotations

import abc
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any


class VideoGone(Exception):
    """The video's latents are not (or no longer) cached: evicted, expired or deleted."""

    def __init__(self, video_id: str):
        super().__init__(f"video {video_id} is not cached (evicted, expired or deleted)")
        self.video_id = video_id


class IncompleteVideo(Exception):
    """A commit found frames missing (evicted while being written); nothing was published."""


class TakenOver(IncompleteVideo):
    """Another encode of the video (another generation) took it over while this writer was
    writing it.  The writer must stop and leave the video to the other one: its later writes
    would wipe what the other has written.  ``holder``: that generation, where the store knows it."""

    def __init__(self, message: str, holder: str | None = None):
        super().__init__(message)
        self.holder = holder


class AlreadyCommitted(TakenOver):
    """The video is already published (by another run of this job, or by another job of the same
    video id: the id is the hash of the file, sampling and model, so its latents answer this
    job too).  A write never replaces a published video (a DELETE, expiry or eviction removes it
    first); the writer adopts it instead."""


class StoreUnavailable(Exception):
    """The backend cannot be reached (e.g. Redis down)."""


class StoreFull(Exception):
    """The backend refused a write for lack of memory (a Redis with ``noeviction`` at maxmemory)."""


@dataclass
class VideoMeta:
    """What a query needs to know about an encoded video, stored beside its frames.

    ``generation`` changes every time the video is (re-)encoded, so caches keyed by it never
    serve frames of an earlier encode.
    """

    video_id: str
    n_frames: int
    timestamps: list[float]
    image_size: tuple[int, int]  # processed (H, W)
    patch_grid: tuple[int, int]  # (h, w)
    source_size: tuple[int, int]  # decoded video (H0, W0)
    source_indices: list[int]  # index of each encoded frame in the decoded video
    model_hash: str
    preset: str
    dtype: str  # latent dtype, e.g. "float16"
    frame_nbytes: int  # size of one serialised FrameLatent
    reference_view: int
    has_time_token: bool
    created_at: float
    generation: str
    sampling: dict[str, Any] = field(default_factory=dict)
    tenant: str = ""  # owner ("" when the server runs open)
    extras: list[str] = field(default_factory=list)  # names of per-video extra blobs, e.g. "cams"
    # How the store that holds the video laid its frames out, as that store wrote it (private to
    # the store; the Redis store: part size and parts per frame), so that a reader configured
    # differently (a rolling settings change) still reads every byte.
    store_layout: dict[str, Any] = field(default_factory=dict, compare=False)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> VideoMeta:
        d = dict(d)
        for k in ("image_size", "patch_grid", "source_size"):
            d[k] = tuple(d[k])
        known = cls.__dataclass_fields__.keys()
        return cls(**{k: v for k, v in d.items() if k in known})


@dataclass
class StoreStats:
    videos: int
    bytes: int
    capacity_bytes: int | None  # None where the backend does not know (Redis without maxmemory)


class LatentStore(abc.ABC):
    """Per-frame latent records of encoded videos.

    Writers call :meth:`write_frames` (any number of times, any order), optionally
    :meth:`write_extra`, then :meth:`commit`.  Until the commit succeeds readers see nothing.
    """

    @abc.abstractmethod
    async def write_frames(self, video_id: str, frames: Mapping[int, bytes], *, generation: str) -> None:
        """Store serialised frames; ``generation`` identifies this encode (a restart starts a new one).

        The first write of a generation replaces a half-written video of another generation,
        unless that is a later run of the same job or a run of a later job
        (:func:`~fourrc.server.jobs.generation.supersedes`);
        it never replaces a published one (:class:`AlreadyCommitted`).  A later write of the same
        generation by this store object continues it.  Both raise :class:`TakenOver` (writing
        nothing) when the video belongs to another attempt (a later one, or any other once this
        write has begun), and a continuing write raises :class:`IncompleteVideo` when the video
        was evicted or deleted meanwhile."""

    async def discard(self, video_id: str, job_generation: str, *, or_earlier: bool = False) -> bool:
        """Delete the video only if it belongs to job ``job_generation`` (written by any of its
        runs, and not adopted by another job since): a worker's cleanup must not remove what a
        newer job of the same video id wrote or adopted.  ``or_earlier`` (DELETE, once the record
        is gone): also when it belongs to an earlier job
        (:func:`~fourrc.server.jobs.generation.later_job`), which cannot be live
        any more; only a later job's (a racing re-upload) is kept."""
        raise NotImplementedError

    async def adopt(self, video_id: str, generation: str, job_generation: str) -> bool:
        """Mark the published video of ``generation`` as job ``job_generation``'s answer (a job
        that met it published already), so that :meth:`discard` by the job that published it
        leaves it.  False when it is no longer there."""
        raise NotImplementedError

    async def abandon(self, video_id: str, generation: str) -> None:
        """The writer of ``generation`` gives up (its encode failed or stopped): forget what this
        store object keeps about that write (no effect on the stored data)."""
        return None

    @abc.abstractmethod
    async def write_extra(self, video_id: str, name: str, data: bytes, *, generation: str) -> None:
        """Store a small per-video blob (e.g. all camera tokens) published with the commit."""

    @abc.abstractmethod
    async def commit(self, meta: VideoMeta, ttl_s: int) -> None:
        """Publish the video atomically, only if all ``meta.n_frames`` frames and extras of
        ``meta.generation`` are present; otherwise raise :class:`IncompleteVideo` and publish nothing."""

    @abc.abstractmethod
    async def get_meta(self, video_id: str) -> VideoMeta | None:
        """The committed metadata, or None when the video is not cached."""

    @abc.abstractmethod
    async def read_frames(self, meta: VideoMeta, indices: Sequence[int]) -> list[bytes]:
        """Serialised frames ``indices`` of the committed video ``meta`` (one round trip where the
        backend allows).  Raises :class:`VideoGone` when the video vanished since ``meta`` was read."""

    @abc.abstractmethod
    async def read_extra(self, meta: VideoMeta, name: str) -> bytes:
        """A per-video blob; :class:`VideoGone` when the video vanished."""

    @abc.abstractmethod
    async def delete(self, video_id: str) -> bool:
        """Remove the video (committed or half-written); True when something was removed."""

    @abc.abstractmethod
    async def stats(self) -> StoreStats: ...

    @abc.abstractmethod
    async def ping(self) -> None:
        """Raise :class:`StoreUnavailable` when the backend cannot be reached."""

    async def close(self) -> None:  # pragma: no cover - trivial default
        return None
