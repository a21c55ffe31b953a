"""Micro-batching of head calls.

Requests that arrive while a call is running (or within ``max_wait_ms`` of an idle head) are
merged into one ONNX Runtime call when their inputs have the same trailing shapes (same patch
grid), up to ``max_batch`` items, or fewer where ``max_items`` says so for inputs of that shape
(the motion head's pixel budget, :func:`pixel_budget`); a request of more items is run in chunks
of that size (the memory of one call grows with its batch: ~50 MiB per motion pair at 252 px
for ``tiny``), at most
:data:`CHUNKS_IN_FLIGHT` of them queued at a time, each next one behind what arrived meanwhile, so
that a large request shares the head with the others instead of holding it.  At most one call per
head runs at a time: on CPU one call already uses every core, so concurrency comes from batching,
not from parallel calls.  A request whose first chunk would take the waiting items past
``max_queue`` is refused with :class:`Overloaded` (503; an idle head takes any request); an
admitted request's later chunks are not refused (a request of more than ``max_queue`` items was
refused whenever anything else waited: under steady load, always).  A request whose caller goes
away (client disconnect, a failed sibling) leaves the queue at once: nothing runs for it.
"""

from __future__ import annotations

import asyncio
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from fourrc.server import timing

# Chunks of one request in the queue at a time: the next is queued as one returns, so the head
# never waits for it.
CHUNKS_IN_FLIGHT = 2


class Overloaded(Exception):
    """The head's queue is full."""


@dataclass
class _Pending:
    feeds: dict[str, np.ndarray]
    n: int
    key: tuple
    limit: int  # most items of one call of this key
    future: asyncio.Future
    enqueued: float = field(default_factory=time.monotonic)
    started: float | None = None  # when its batch's call began
    run_s: float = 0.0  # its batch's bare ONNX Runtime seconds


class HeadBatcher:
    def __init__(
        self,
        name: str,
        run: Callable[[dict[str, np.ndarray]], dict[str, np.ndarray]],
        *,
        max_batch: int = 8,
        max_wait_ms: float = 2.0,
        max_queue: int = 64,
        max_items: Callable[[dict[str, np.ndarray]], int] | None = None,
        metrics=None,
    ):
        self.name = name
        self._run = run
        self.max_batch = max_batch
        self._max_items = max_items  # (a request's feeds) -> most items per call for its shapes
        self.max_wait_s = max_wait_ms / 1000
        self.max_queue = max_queue
        self.metrics = metrics
        self._queue: deque[_Pending] = deque()
        self._queued_items = 0
        self._drainer: asyncio.Task | None = None
        self.calls = 0  # ONNX Runtime calls made (tests and benchmarks read it)

    @property
    def depth(self) -> int:
        return self._queued_items

    async def __call__(self, feeds: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """Run the head on ``feeds`` (each with the same leading batch size n >= 1)."""
        n = next(iter(feeds.values())).shape[0]
        limit = self.max_batch if self._max_items is None else max(1, min(self.max_batch, self._max_items(feeds)))
        first = min(n, limit)
        if self._queued_items + first > self.max_queue and self._queued_items > 0:
            raise Overloaded(
                f"{self.name} head queue is full: {self._queued_items} items waiting, this request "
                f"needs {first} in it, the limit is {self.max_queue}"
            )
        key = tuple((k, v.shape[1:], v.dtype.str) for k, v in sorted(feeds.items()))
        starts = range(0, n, limit)
        waiting = deque(self._enqueue(feeds, i, n, key, limit) for i in starts[:CHUNKS_IN_FLIGHT])
        parts = []
        try:
            for i in [*starts[CHUNKS_IN_FLIGHT:], None]:
                while waiting and (i is None or len(waiting) == CHUNKS_IN_FLIGHT):
                    parts.append(await waiting[0].future)  # left in ``waiting`` until done: withdrawn if cancelled
                    _record(self.name, waiting.popleft())
                if i is not None:
                    waiting.append(self._enqueue(feeds, i, n, key, limit))
        except BaseException:  # cancelled (or a chunk failed): the rest must not run for nobody
            self._withdraw(list(waiting))
            raise
        if len(parts) == 1:
            return parts[0]
        return {k: np.concatenate([part[k] for part in parts]) for k in parts[0]}

    def _enqueue(self, feeds: dict[str, np.ndarray], start: int, n: int, key: tuple, limit: int) -> _Pending:
        """Queue the chunk of ``feeds`` from item ``start`` (views, no copies)."""
        chunk = _Pending(
            {k: v[start : start + limit] for k, v in feeds.items()},
            min(limit, n - start),
            key,
            limit,
            asyncio.get_running_loop().create_future(),
        )
        self._queue.append(chunk)
        self._queued_items += chunk.n
        self._gauge()
        if self._drainer is None or self._drainer.done():
            self._drainer = asyncio.create_task(self._drain())
        return chunk

    def _withdraw(self, chunks: list[_Pending]) -> None:
        for p in chunks:
            p.future.cancel()
        mine = {id(p) for p in chunks}
        gone = [p for p in self._queue if id(p) in mine]
        if gone:
            self._queue = deque(p for p in self._queue if id(p) not in mine)
            self._queued_items -= sum(p.n for p in gone)
            self._gauge()

    def _gauge(self) -> None:
        if self.metrics is not None:
            self.metrics.head_queue_depth.labels(head=self.name).set(self._queued_items)

    def _take_batch(self) -> list[_Pending]:
        first = self._queue.popleft()
        batch, items = [first], first.n
        rest = deque()
        while self._queue:
            p = self._queue.popleft()
            if p.key == first.key and items + p.n <= first.limit:  # one key, one limit
                batch.append(p)
                items += p.n
            else:
                rest.append(p)
        self._queue.extendleft(reversed(rest))
        return batch

    async def _drain(self) -> None:
        idle = True
        while self._queue:
            if idle and self._queued_items < self._queue[0].limit and self.max_wait_s > 0:
                await asyncio.sleep(self.max_wait_s)  # give companions a moment to arrive
                if not self._queue:  # all withdrawn meanwhile
                    break
            batch = self._take_batch()
            n = sum(p.n for p in batch)
            self._queued_items -= n
            self._gauge()
            idle = False
            try:
                await self._run_batch(batch, n)
            except BaseException as exc:  # whatever failed (a merge out of memory, too): nobody waits forever
                for p in batch:
                    if not p.future.done():
                        p.future.set_exception(exc if isinstance(exc, Exception) else Overloaded("head stopped"))
                if not isinstance(exc, Exception):
                    raise

    async def _run_batch(self, batch: list[_Pending], n: int) -> None:
        feeds = (
            batch[0].feeds
            if len(batch) == 1
            else {k: np.concatenate([p.feeds[k] for p in batch]) for k in batch[0].feeds}
        )
        started = time.monotonic()
        outputs, run_s = await _timed_run(self, feeds, n)
        offset = 0
        for p in batch:
            part = {k: v[offset : offset + p.n] for k, v in outputs.items()}
            offset += p.n
            p.started, p.run_s = started, run_s
            if not p.future.done():  # the client may have gone away
                p.future.set_result(part)


def pixel_budget(max_pixels: int, tokens: str, patch_size: int) -> Callable[[dict[str, np.ndarray]], int]:
    """``max_items`` for a head whose every item decodes maps of (patch·h, patch·w) pixels from
    ``feeds[tokens]`` of shape (B, L, h, w, C): as many items as fit ``max_pixels``, at least 1."""

    def max_items(feeds: dict[str, np.ndarray]) -> int:
        h, w = feeds[tokens].shape[2:4]
        return max(1, max_pixels // (patch_size * patch_size * h * w))

    return max_items


class DirectHead:
    """A head called without batching (e.g. the camera decoder, whose ``image_size`` input is a
    value, not a shape, so calls of different videos cannot be merged)."""

    def __init__(self, name: str, run: Callable[[dict[str, np.ndarray]], dict[str, np.ndarray]], metrics=None):
        self.name = name
        self._run = run
        self.metrics = metrics
        self.calls = 0
        self.depth = 0

    async def __call__(self, feeds: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        outputs, run_s = await _timed_run(self, feeds, next(iter(feeds.values())).shape[0])
        timing.record(self.name, run_s)
        return outputs


def _record(name: str, chunk: _Pending) -> None:
    """The chunk's head seconds and its wait for the head, in the request's Server-Timing."""
    timing.record(name, chunk.run_s)
    if chunk.started is not None:
        timing.record("queue", chunk.started - chunk.enqueued)


async def _timed_run(head, feeds: dict[str, np.ndarray], n: int) -> tuple[dict[str, np.ndarray], float]:
    """One ONNX Runtime call of ``head`` (a HeadBatcher or DirectHead) off the event loop, counted
    in ``head.calls`` and the head metrics (calls, seconds, batch size ``n``).  Returns the outputs
    and the bare call's seconds, timed inside the thread (the hop to it excluded)."""
    started = time.perf_counter()

    def run() -> tuple[dict[str, np.ndarray], float]:
        t0 = time.perf_counter()
        out = head._run(feeds)
        return out, time.perf_counter() - t0

    outputs, run_s = await asyncio.to_thread(run)
    head.calls += 1
    if head.metrics is not None:
        head.metrics.head_calls.labels(head=head.name).inc()
        head.metrics.head_seconds.labels(head=head.name).observe(time.perf_counter() - started)
        head.metrics.head_batch_size.labels(head=head.name).observe(n)
    return outputs, run_s
