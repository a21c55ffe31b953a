"""The encode job queue: an in-process queue (embedded mode) or a Redis Streams consumer group.

Messages carry only ``(video_id, generation)``; everything else is in the job record.  Delivery
is at-least-once: a worker acknowledges a job when it is done (ready or failed for good); a job
whose worker died stays pending and is claimed by another worker once it has been idle for
``claim_idle_ms`` (a live worker refreshes its claim with :meth:`JobQueue.heartbeat`).
"""

from __future__ import annotations

import abc
import asyncio
from dataclasses import dataclass

import redis.asyncio as aioredis
from redis.exceptions import RedisError, ResponseError

from fourrc.server.store.base import StoreUnavailable
from fourrc.server.store.redis_errors import reply_code, unavailable


@dataclass
class Delivery:
    video_id: str
    generation: str
    message_id: str | None = None


class JobQueue(abc.ABC):
    @abc.abstractmethod
    async def submit(self, video_id: str, generation: str) -> None: ...

    @abc.abstractmethod
    async def receive(self, consumer: str, block_ms: int = 1000) -> Delivery | None:
        """The next job for ``consumer`` (an abandoned one first), or None after ``block_ms``."""

    @abc.abstractmethod
    async def ack(self, delivery: Delivery) -> None:
        """The job is finished (ready or failed for good); it is never delivered again."""

    @abc.abstractmethod
    async def requeue(self, delivery: Delivery) -> None:
        """Hand the job back (graceful shutdown, transient failure): delivered again at once."""

    async def heartbeat(self, delivery: Delivery, consumer: str) -> None:  # noqa: B027 - optional hook
        """Keep the claim on a running job fresh so nobody else takes it over (a no-op by default)."""

    @abc.abstractmethod
    async def depth(self) -> int:
        """Jobs submitted and not yet acknowledged (queued or running)."""

    async def close(self) -> None:
        return None


class MemoryJobQueue(JobQueue):
    def __init__(self) -> None:
        self._queue: asyncio.Queue[Delivery] = asyncio.Queue()
        self._in_flight = 0

    async def submit(self, video_id: str, generation: str) -> None:
        self._queue.put_nowait(Delivery(video_id, generation))

    async def receive(self, consumer: str, block_ms: int = 1000) -> Delivery | None:
        try:
            delivery = await asyncio.wait_for(self._queue.get(), block_ms / 1000)
        except TimeoutError:
            return None
        self._in_flight += 1
        return delivery

    async def ack(self, delivery: Delivery) -> None:
        self._in_flight -= 1

    async def requeue(self, delivery: Delivery) -> None:
        self._in_flight -= 1
        self._queue.put_nowait(delivery)

    async def depth(self) -> int:
        return self._queue.qsize() + self._in_flight


# Most abandoned entries one receive tries to claim (each lost to another worker or deleted).
AUTOCLAIM_CALLS = 100


class RedisJobQueue(JobQueue):
    GROUP = "encoders"

    def __init__(self, client: aioredis.Redis, prefix: str = "fourrc", claim_idle_ms: int = 60_000):
        self._r = client
        self.stream = f"{prefix}:jobs"
        self.claim_idle_ms = claim_idle_ms
        self._group_ready = False

    @classmethod
    def from_url(cls, url: str, prefix: str = "fourrc", claim_idle_ms: int = 60_000) -> RedisJobQueue:
        return cls(aioredis.Redis.from_url(url, socket_timeout=10, socket_connect_timeout=3), prefix, claim_idle_ms)

    async def _ensure_group(self) -> None:
        if self._group_ready:
            return
        try:
            await self._r.xgroup_create(self.stream, self.GROUP, id="0", mkstream=True)
        except ResponseError as exc:
            if "BUSYGROUP" not in str(exc):
                raise
        self._group_ready = True

    async def _call(self, coro):
        try:
            return await coro
        except RedisError as exc:
            if reply_code(exc) == "NOGROUP":
                # Redis restarted empty (redis-py's own retries can hide the lost connection):
                # the next call recreates the group, and the caller retries as after an outage.
                self._group_ready = False
                raise StoreUnavailable(f"job queue was reset (Redis restarted empty?): {exc}") from exc
            error = unavailable(exc, "job Redis")
            if error is None:
                raise
            self._group_ready = False  # Redis may have restarted empty
            raise error from exc

    @staticmethod
    def _delivery(message_id: bytes, fields: dict) -> Delivery:
        return Delivery(fields[b"video_id"].decode(), fields[b"generation"].decode(), message_id.decode())

    async def ensure_ready(self) -> None:
        """The stream and its consumer group exist (before something else adds to the stream)."""
        await self._call(self._ensure_group())

    async def submit(self, video_id: str, generation: str) -> None:
        await self._call(self._ensure_group())
        await self._call(self._r.xadd(self.stream, {"video_id": video_id, "generation": generation}))

    async def receive(self, consumer: str, block_ms: int = 1000) -> Delivery | None:
        await self._call(self._ensure_group())
        # Abandoned jobs first: pending longer than claim_idle_ms without a heartbeat.  XPENDING
        # IDLE scans the whole pending list in Redis, in one round trip, however many jobs run
        # (XAUTOCLAIM looks at COUNT x 10 entries per call); XCLAIM with the same min idle time
        # takes the entry only if no other worker (or heartbeat) got to it first.
        for _ in range(AUTOCLAIM_CALLS):
            pending = await self._call(
                self._r.xpending_range(self.stream, self.GROUP, "-", "+", 1, idle=self.claim_idle_ms)
            )
            if not pending:
                break
            message_id = pending[0]["message_id"]
            claimed = await self._call(
                self._r.xclaim(self.stream, self.GROUP, consumer, self.claim_idle_ms, [message_id])
            )
            for message_id, fields in claimed:
                if fields:  # an entry deleted since it was delivered leaves the pending list here
                    return self._delivery(message_id, fields)
            # another worker claimed it first, or it was deleted: look again
        reply = await self._call(self._r.xreadgroup(self.GROUP, consumer, {self.stream: ">"}, count=1, block=block_ms))
        for _, messages in reply or []:
            for message_id, fields in messages:
                return self._delivery(message_id, fields)
        return None

    async def ack(self, delivery: Delivery) -> None:
        pipe = self._r.pipeline(transaction=True)
        pipe.xack(self.stream, self.GROUP, delivery.message_id)
        pipe.xdel(self.stream, delivery.message_id)
        await self._call(pipe.execute())

    async def requeue(self, delivery: Delivery) -> None:
        pipe = self._r.pipeline(transaction=True)
        pipe.xadd(self.stream, {"video_id": delivery.video_id, "generation": delivery.generation})
        pipe.xack(self.stream, self.GROUP, delivery.message_id)
        pipe.xdel(self.stream, delivery.message_id)
        await self._call(pipe.execute())

    async def heartbeat(self, delivery: Delivery, consumer: str) -> None:
        # XCLAIM with min-idle 0 and JUSTID resets the idle time without counting a delivery.
        await self._call(self._r.xclaim(self.stream, self.GROUP, consumer, 0, [delivery.message_id], justid=True))

    async def depth(self) -> int:
        await self._call(self._ensure_group())
        return int(await self._call(self._r.xlen(self.stream)))

    async def close(self) -> None:
        await self._r.aclose()
