"""Which Redis errors mean "not available now" (a 503 with Retry-After, and recovery once Redis
is back) rather than a defect (a 500), for every Redis client of the server: the latent store,
the job store and queue, the rate limiter.

Besides lost and timed-out connections (``BusyLoadingError`` is one: a Redis still loading its
data), a Redis can be reachable and refuse to serve: a replica after a failover is read-only
(``READONLY``), a Redis whose RDB save failed refuses writes (``MISCONF``), a cluster without a
master answers ``MASTERDOWN``/``TRYAGAIN``.  All of these pass once an operator or a failover
fixes Redis; none is the caller's or the code's fault.
"""

from __future__ import annotations

from redis.exceptions import ConnectionError as RedisConnectionError
from redis.exceptions import MasterDownError, ReadOnlyError, RedisError, ResponseError, TryAgainError
from redis.exceptions import TimeoutError as RedisTimeoutError

from fourrc.server.store.base import StoreUnavailable

_UNAVAILABLE_TYPES = (RedisConnectionError, RedisTimeoutError, ReadOnlyError, MasterDownError, TryAgainError)
# Error replies redis-py does not map to a class of its own (the first word of the reply).
_UNAVAILABLE_REPLIES = ("MISCONF", "READONLY", "LOADING", "MASTERDOWN", "TRYAGAIN", "NOREPLICAS", "CLUSTERDOWN")


def reply_code(exc: BaseException) -> str:
    """The first word of a Redis error reply, also of one that failed inside a pipeline or
    transaction (redis-py rewrites those to "Command # 1 (...) of pipeline caused error: MISCONF ...")."""
    text = str(exc)
    marker = "caused error: "
    if marker in text:
        text = text.split(marker, 1)[1]
    return text.split(" ", 1)[0]


def is_unavailable(exc: BaseException) -> bool:
    if isinstance(exc, _UNAVAILABLE_TYPES):
        return True
    return isinstance(exc, ResponseError) and reply_code(exc) in _UNAVAILABLE_REPLIES


def unavailable(exc: RedisError, what: str) -> StoreUnavailable | None:
    """``StoreUnavailable("{what} unreachable: ...")`` for an error that means "not now", else None."""
    if is_unavailable(exc):
        return StoreUnavailable(f"{what} unreachable: {exc}")
    return None
