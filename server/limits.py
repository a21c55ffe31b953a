"""Per-tenant limits checked before work is accepted: the query rate (a token bucket, in the
state Redis so that every replica draws from the same bucket, or in process memory on the
embedded server) and the number of encodes a tenant may have queued or running.

The encode limit is enforced atomically where the job is created
(:meth:`~fourrc.server.jobs.records.JobStore.create`), after the upload is received: only then is
its id known, and an upload of a video that is already queued, encoding or encoded is answered
200 with that video at any limit (clients replay uploads whose answer they lost).
On an open server every caller is the one anonymous tenant ``""``.
"""

from __future__ import annotations

import abc
import threading
import time

import redis.asyncio as aioredis
from redis.exceptions import RedisError

from fourrc.server.errors import RateLimited
from fourrc.server.ingest.identity import tenant_tag
from fourrc.server.store.redis_errors import unavailable


class TokenBucket(abc.ABC):
    """``rate`` tokens per second, at most ``burst`` saved up; one token per request."""

    def __init__(self, rate: float, burst: int):
        self.rate = rate
        self.burst = burst

    @abc.abstractmethod
    async def take(self, name: str, cost: int = 1) -> float:
        """0.0 when the tokens were taken, else the seconds until they would be there."""

    async def close(self) -> None:
        return None


class MemoryTokenBucket(TokenBucket):
    def __init__(self, rate: float, burst: int, clock=time.monotonic):
        super().__init__(rate, burst)
        self._clock = clock
        self._buckets: dict[str, tuple[float, float]] = {}
        self._lock = threading.Lock()

    async def take(self, name: str, cost: int = 1) -> float:
        with self._lock:
            now = self._clock()
            tokens, ts = self._buckets.get(name, (float(self.burst), now))
            tokens = min(float(self.burst), tokens + max(0.0, now - ts) * self.rate)
            if tokens >= cost:
                self._buckets[name] = (tokens - cost, now)
                return 0.0
            self._buckets[name] = (tokens, now)
            return (cost - tokens) / self.rate


# Redis' own clock (TIME) so that replicas with skewed clocks share one bucket correctly.
_TAKE = """
local rate = tonumber(ARGV[1])
local burst = tonumber(ARGV[2])
local cost = tonumber(ARGV[3])
local t = redis.call('TIME')
local now = tonumber(t[1]) + tonumber(t[2]) / 1000000
local b = redis.call('HMGET', KEYS[1], 'tokens', 'ts')
local tokens = tonumber(b[1]) or burst
local ts = tonumber(b[2]) or now
tokens = math.min(burst, tokens + math.max(0, now - ts) * rate)
local wait = 0
if tokens >= cost then tokens = tokens - cost else wait = (cost - tokens) / rate end
redis.call('HSET', KEYS[1], 'tokens', tostring(tokens), 'ts', tostring(now))
redis.call('PEXPIRE', KEYS[1], math.ceil(burst / rate * 1000) + 1000)
return tostring(wait)
"""


class RedisTokenBucket(TokenBucket):
    def __init__(self, client: aioredis.Redis, rate: float, burst: int, prefix: str = "fourrc"):
        super().__init__(rate, burst)
        self._r = client
        self._prefix = prefix
        self._take = client.register_script(_TAKE)

    @classmethod
    def from_url(cls, url: str, rate: float, burst: int, prefix: str = "fourrc") -> RedisTokenBucket:
        return cls(aioredis.Redis.from_url(url, socket_timeout=5, socket_connect_timeout=3), rate, burst, prefix)

    async def take(self, name: str, cost: int = 1) -> float:
        try:
            wait = await self._take(keys=[f"{self._prefix}:rate:{name}"], args=[self.rate, self.burst, cost])
        except RedisError as exc:
            raise (unavailable(exc, "state Redis") or exc) from exc
        return float(wait)

    async def close(self) -> None:
        await self._r.aclose()


class TenantLimits:
    """``services.limits``: the checks the routers make before accepting work."""

    def __init__(self, bucket: TokenBucket | None):
        self.bucket = bucket

    async def before_query(self, tenant: str) -> None:
        if self.bucket is None:
            return
        wait = await self.bucket.take(f"q:{tenant_tag(tenant) or '_'}")
        if wait > 0:
            raise RateLimited(
                f"query rate limit of {self.bucket.rate:g}/s (burst {self.bucket.burst}) reached; "
                f"retry in {wait:.2f} s",
                retry_after_s=max(wait, 1.0),
                code="rate_limited",
            )

    async def close(self) -> None:
        if self.bucket is not None:
            await self.bucket.close()


def too_many_encodes(limit: int) -> RateLimited:
    return RateLimited(
        f"this tenant already has {limit} videos queued or encoding (the limit); upload again when one is done",
        retry_after_s=5,
        code="too_many_encodes",
    )


class NoLimits:
    async def before_query(self, tenant: str) -> None:
        return None

    async def close(self) -> None:
        return None
