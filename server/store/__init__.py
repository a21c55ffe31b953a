"""The latent store: per-frame latent records of encoded videos, in memory or in Redis.

One interface (:class:`LatentStore`), two backends, and a hot-frame LRU (:class:`HotFrameCache`)
that sits in front of either.  A video is published atomically: frames are written first, then a
commit makes ``meta`` visible only when every frame is present.  An evicted or expired video is a
clean miss (:class:`VideoGone`), never a partial answer.
"""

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
from fourrc.server.store.hot_cache import HotFrameCache

__all__ = [
    "AlreadyCommitted",
    "HotFrameCache",
    "IncompleteVideo",
    "LatentStore",
    "StoreFull",
    "StoreStats",
    "StoreUnavailable",
    "TakenOver",
    "VideoGone",
    "VideoMeta",
]
