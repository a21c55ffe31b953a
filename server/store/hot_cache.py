"""An in-process LRU of recently read frames, in front of the latent store.

Keys carry the video's encode ``generation``, so a re-encoded video never hits frames of an
earlier encode, and the query path still reads ``meta`` from the store first, so a deleted or
evicted video is a miss here too.  Bounded in bytes.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from typing import Any


class HotFrameCache:
    def __init__(self, capacity_bytes: int):
        self.capacity_bytes = capacity_bytes
        self._items: OrderedDict[tuple[str, str, int], tuple[Any, int]] = OrderedDict()
        self._bytes = 0
        self._lock = threading.Lock()

    @property
    def nbytes(self) -> int:
        return self._bytes

    def get(self, video_id: str, generation: str, index: int) -> Any | None:
        key = (video_id, generation, index)
        with self._lock:
            item = self._items.get(key)
            if item is None:
                return None
            self._items.move_to_end(key)
            return item[0]

    def put(self, video_id: str, generation: str, index: int, value: Any, nbytes: int) -> None:
        if nbytes > self.capacity_bytes:
            return
        key = (video_id, generation, index)
        with self._lock:
            old = self._items.pop(key, None)
            if old is not None:
                self._bytes -= old[1]
            self._items[key] = (value, nbytes)
            self._bytes += nbytes
            while self._bytes > self.capacity_bytes:
                _, (_, n) = self._items.popitem(last=False)
                self._bytes -= n

    def drop_video(self, video_id: str) -> None:
        with self._lock:
            for key in [k for k in self._items if k[0] == video_id]:
                self._bytes -= self._items.pop(key)[1]
