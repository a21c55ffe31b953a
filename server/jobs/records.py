"""Job state: one record per video id, in memory or in a (non-evicting) Redis.

The record is what ``GET /videos/{id}`` shows.  Every encode request gets a fresh
``generation``; writes that must not race (creating a job, a worker taking a job over) are
compare-and-set on it.
"""

from __future__ import annotations

import abc
import json
import math
import threading
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import Any, Literal

import redis.asyncio as aioredis
from redis.exceptions import RedisError, WatchError

from fourrc.server.ingest.identity import tenant_tag
from fourrc.server.jobs.generation import new_job_generation
from fourrc.server.store.base import StoreUnavailable
from fourrc.server.store.redis_errors import unavailable

Status = Literal["queued", "encoding", "ready", "failed"]
ACTIVE: frozenset[str] = frozenset({"queued", "encoding"})


@dataclass
class JobRecord:
    video_id: str
    generation: str
    status: Status = "queued"
    stage: str = "queued"
    progress: float = 0.0
    error: str | None = None
    error_code: str | None = None  # machine-readable reason of a failed encode
    attempts: int = 0  # attempts charged against the worker's max_attempts (a hand-back is not one)
    runs: int = 0  # times a worker claimed the job, never rewound: run n writes latents "{generation}.{n}"
    claim: str = ""  # the token of the claim of run ``runs`` (a claim whose reply was lost is known by it)
    created_at: float = field(default_factory=time.time)
    updated_at: float = field(default_factory=time.time)
    expires_at: float | None = None
    upload_path: str = ""
    upload_bytes: int = 0
    content_sha256: str = ""
    sampling: dict[str, Any] = field(default_factory=dict)
    resolution: int = 0
    model_hash: str = ""
    preset: str = ""
    tenant: str = ""
    frame_count: int | None = None
    timestamps: list[float] | None = None
    image_size: list[int] | None = None
    source_size: list[int] | None = None
    patch_grid: list[int] | None = None
    encode_seconds: float | None = None

    def to_json(self) -> str:
        return json.dumps(asdict(self), separators=(",", ":"))

    @classmethod
    def from_json(cls, raw: str | bytes) -> JobRecord:
        d = json.loads(raw)
        known = cls.__dataclass_fields__.keys()
        return cls(**{k: v for k, v in d.items() if k in known})


def _applies(current: JobRecord | None, generation: str, only_active: bool, expect: dict[str, Any] | None) -> bool:
    """Whether ``JobStore.update``'s conditions hold for the record as it is now."""
    if current is None or current.generation != generation or (only_active and current.status not in ACTIVE):
        return False
    return all(getattr(current, k) == v for k, v in (expect or {}).items())


class TooManyActive(Exception):
    """The tenant already has the most queued or encoding jobs it may have."""


class JobStore(abc.ABC):
    @abc.abstractmethod
    async def get(self, video_id: str) -> JobRecord | None: ...

    @abc.abstractmethod
    async def create(
        self, record: JobRecord, *, replace_generation: str | None, index_ttl_s: int, max_active: int = 0, queue=None
    ) -> bool:
        """Store ``record`` if there is no record (``replace_generation`` None) or the current
        record has generation ``replace_generation``.  False when another request won the race.
        The record does not expire (an accepted upload is never dropped, however long the queue):
        it gets its lifetime from :meth:`update` ``ttl_s`` when it is done (ready or failed).
        ``index_ttl_s``: how long the tenant's index of videos lives after its latest upload.
        With ``max_active`` > 0, raise :class:`TooManyActive` (storing nothing) when the record's
        tenant already has that many jobs queued or encoding; check and insert are atomic.
        With ``queue``, the job is also submitted to it, atomically with the record where the
        backends share a Redis (a crash never leaves a record without its message)."""

    @abc.abstractmethod
    async def active_count(self, tenant: str) -> int:
        """Jobs of ``tenant`` queued or encoding."""

    @abc.abstractmethod
    async def list_videos(self, tenant: str, limit: int, offset: int = 0) -> tuple[list[JobRecord], int]:
        """The tenant's records, newest first (a page of them), and how many it has in all."""

    @abc.abstractmethod
    async def update(
        self,
        video_id: str,
        generation: str,
        ttl_s: int | None = None,
        *,
        only_active: bool = False,
        expect: dict[str, Any] | None = None,
        **fields: Any,
    ) -> JobRecord | None:
        """Update fields of the record if it still has ``generation`` (and, with ``only_active``,
        is still queued or encoding; with ``expect``, has those field values: a worker claims a
        job with ``expect={"runs": n}``, so two workers never claim the same run); the new
        record, or None.  Concurrent updates of one record are merged, none lost.
        ``only_active`` is for reports of a running run (progress, a failure) that must not
        overwrite a record another run of the same job already finished.  With ``ttl_s`` the
        record gets that lifetime, and the tenant's index lives at least as long (so that the
        listing shows the record as long as it lives)."""

    @abc.abstractmethod
    async def delete(self, video_id: str, generation: str | None = None) -> bool:
        """Delete the record (only if it still has ``generation``, when given); whether it did.
        DELETE /videos passes the generation it read, so that an upload of the same file that
        replaced the record meanwhile keeps its record (the delete came first)."""

    async def new_generation(self) -> str:
        """A new job's generation (:func:`~fourrc.server.jobs.generation.new_job_generation`) on this
        store's clock: every process that creates jobs in it shares the clock, so the order of two
        jobs of one video id (a deleted job and its re-upload) is never an artefact of two
        replicas' clock skew."""
        return new_job_generation()

    @abc.abstractmethod
    async def incr_counter(self, name: str, amount: int = 1) -> int:
        """A deployment-wide counter (e.g. encoder runs), shared by every process."""

    @abc.abstractmethod
    async def counters(self) -> dict[str, int]: ...

    @abc.abstractmethod
    async def ping(self) -> None: ...

    async def close(self) -> None:
        return None


class MemoryJobStore(JobStore):
    def __init__(self, clock=time.time):
        self._records: dict[str, tuple[str, float]] = {}
        self._counters: dict[str, int] = {}
        self._clock = clock
        self._lock = threading.Lock()

    def _live(self, video_id: str) -> JobRecord | None:
        item = self._records.get(video_id)
        if item is None:
            return None
        raw, expires = item
        if expires <= self._clock():
            del self._records[video_id]
            return None
        return JobRecord.from_json(raw)

    async def get(self, video_id: str) -> JobRecord | None:
        with self._lock:
            return self._live(video_id)

    async def active(self) -> list[JobRecord]:
        """Every queued or encoding job (they die with this process: see ``Services.stop``)."""
        with self._lock:
            live = (self._live(vid) for vid in list(self._records))
            return [rec for rec in live if rec is not None and rec.status in ACTIVE]

    def _tenant_records(self, tenant: str) -> list[JobRecord]:
        out = []
        for vid in list(self._records):
            rec = self._live(vid)
            if rec is not None and rec.tenant == tenant:
                out.append(rec)
        return out

    async def create(
        self, record: JobRecord, *, replace_generation: str | None, index_ttl_s: int, max_active: int = 0, queue=None
    ) -> bool:
        with self._lock:
            current = self._live(record.video_id)
            if (current is None) != (replace_generation is None):
                return False
            if current is not None and current.generation != replace_generation:
                return False
            if (
                max_active
                and sum(
                    r.status in ACTIVE and r.video_id != record.video_id for r in self._tenant_records(record.tenant)
                )
                >= max_active
            ):
                raise TooManyActive(record.tenant)
            self._records[record.video_id] = (record.to_json(), math.inf)
        if queue is not None:  # in-process: record and queue live and die with this process
            await queue.submit(record.video_id, record.generation)
        return True

    async def active_count(self, tenant: str) -> int:
        with self._lock:
            return sum(r.status in ACTIVE for r in self._tenant_records(tenant))

    async def list_videos(self, tenant: str, limit: int, offset: int = 0) -> tuple[list[JobRecord], int]:
        with self._lock:
            records = sorted(self._tenant_records(tenant), key=lambda r: (r.created_at, r.video_id), reverse=True)
            return records[offset : offset + limit], len(records)

    async def update(
        self,
        video_id: str,
        generation: str,
        ttl_s: int | None = None,
        *,
        only_active: bool = False,
        expect: dict[str, Any] | None = None,
        **fields: Any,
    ) -> JobRecord | None:
        with self._lock:
            current = self._live(video_id)
            if not _applies(current, generation, only_active, expect):
                return None
            for k, v in fields.items():
                setattr(current, k, v)
            current.updated_at = self._clock()
            expires = self._records[video_id][1] if ttl_s is None else self._clock() + ttl_s
            self._records[video_id] = (current.to_json(), expires)
            return current

    async def delete(self, video_id: str, generation: str | None = None) -> bool:
        with self._lock:
            current = self._live(video_id)
            if current is None or (generation is not None and current.generation != generation):
                return False
            del self._records[video_id]
            return True

    async def incr_counter(self, name: str, amount: int = 1) -> int:
        with self._lock:
            self._counters[name] = self._counters.get(name, 0) + amount
            return self._counters[name]

    async def counters(self) -> dict[str, int]:
        with self._lock:
            return dict(self._counters)

    async def ping(self) -> None:
        return None


# Compare-and-set on the record's generation.  A job is a hash {gen, st, rec}: the generation
# and the status are fields of their own so that the scripts read them without parsing the JSON
# record.  Per tenant, a sorted set indexes its videos (score: creation time; GET /videos) and a
# set holds its queued/encoding jobs (the concurrent-encode limit); members whose job hash has
# expired or left the active states are pruned when the sets are read.
#
# KEYS: job hash, tenant's video index, tenant's active set, job stream ('' = do not enqueue).
# ARGV: record, generation to replace ('' = none), new generation, index ttl, status, member, score,
#       max active (0 = no limit), job key prefix.  The job hash is made persistent (a replaced
#       record may have had a lifetime): it gets one when it is done (_SET_IF_GENERATION).
# Storing the record and adding its message to the job stream happen in one script, so no crash
# can leave a queued record that no worker will ever receive.  (The script reads the job hashes
# of the active set's members, keys it is not given: fine on one Redis, not on a Redis Cluster.)
_CREATE = """
local cur = redis.call('HGET', KEYS[1], 'gen')
if ARGV[2] == '' then
  if cur then return 0 end
elseif cur ~= ARGV[2] then
  return 0
end
local limit = tonumber(ARGV[8])
if limit > 0 then
  local n = 0
  for _, m in ipairs(redis.call('SMEMBERS', KEYS[3])) do
    local st = redis.call('HGET', ARGV[9] .. m, 'st')
    if st == 'queued' or st == 'encoding' then
      if m ~= ARGV[6] then n = n + 1 end
    else
      redis.call('SREM', KEYS[3], m)
    end
  end
  if n >= limit then return -1 end
end
redis.call('HSET', KEYS[1], 'gen', ARGV[3], 'st', ARGV[5], 'rec', ARGV[1])
redis.call('PERSIST', KEYS[1])
redis.call('ZADD', KEYS[2], ARGV[7], ARGV[6])
if redis.call('TTL', KEYS[2]) < tonumber(ARGV[4]) then redis.call('EXPIRE', KEYS[2], ARGV[4]) end
if ARGV[5] == 'queued' or ARGV[5] == 'encoding' then
  redis.call('SADD', KEYS[3], ARGV[6])
  redis.call('PERSIST', KEYS[3])
end
if KEYS[4] ~= '' then
  redis.call('XADD', KEYS[4], '*', 'video_id', ARGV[6], 'generation', ARGV[3])
end
return 1
"""

# An update is a merge of some fields into the JSON record: optimistic, under WATCH (a script
# would have to re-encode the record with Lua's cjson, which rounds floats and cannot tell [] from
# {}).  Retried when another writer changed the record in between; contention is a handful of
# writers (a worker's progress reports, a replayed delivery), so a few tries always suffice.
UPDATE_TRIES = 20

# KEYS: tenant's active set.  ARGV: job key prefix.  Prunes, then counts.
_ACTIVE_COUNT = """
local n = 0
for _, m in ipairs(redis.call('SMEMBERS', KEYS[1])) do
  local st = redis.call('HGET', ARGV[1] .. m, 'st')
  if st == 'queued' or st == 'encoding' then n = n + 1 else redis.call('SREM', KEYS[1], m) end
end
return n
"""


def _unavailable(exc: Exception) -> StoreUnavailable:
    return StoreUnavailable(f"state Redis unreachable: {exc}")


def _state_error(exc: RedisError) -> Exception:
    return unavailable(exc, "state Redis") or exc


class RedisJobStore(JobStore):
    def __init__(self, client: aioredis.Redis, prefix: str = "fourrc"):
        self._r = client
        self._prefix = prefix
        self._create = client.register_script(_CREATE)
        self._active_count = client.register_script(_ACTIVE_COUNT)

    @classmethod
    def from_url(cls, url: str, prefix: str = "fourrc") -> RedisJobStore:
        return cls(aioredis.Redis.from_url(url, socket_timeout=5, socket_connect_timeout=3), prefix)

    def key(self, video_id: str) -> str:
        return f"{self._prefix}:job:{video_id}"

    def _index_key(self, tenant: str) -> str:
        return f"{self._prefix}:videos:{tenant_tag(tenant) or '_'}"

    def _active_key(self, tenant: str) -> str:
        return f"{self._prefix}:active:{tenant_tag(tenant) or '_'}"

    async def _call(self, coro):
        try:
            return await coro
        except RedisError as exc:
            raise _state_error(exc) from exc

    async def get(self, video_id: str) -> JobRecord | None:
        raw = await self._call(self._r.hget(self.key(video_id), "rec"))
        return None if raw is None else JobRecord.from_json(raw)

    async def create(
        self, record: JobRecord, *, replace_generation: str | None, index_ttl_s: int, max_active: int = 0, queue=None
    ) -> bool:
        stream = ""
        if queue is not None:
            stream = getattr(queue, "stream", None)
            if stream is None:  # not a Redis stream: submit after the record (same process only)
                raise TypeError("a Redis job store enqueues atomically only onto a Redis job stream")
            await queue.ensure_ready()
        keys = [self.key(record.video_id), self._index_key(record.tenant), self._active_key(record.tenant), stream]
        args = [
            record.to_json(),
            replace_generation or "",
            record.generation,
            index_ttl_s,
            record.status,
            record.video_id,
            repr(record.created_at),
            max_active,
            f"{self._prefix}:job:",
        ]
        result = await self._call(self._create(keys=keys, args=args))
        if result == -1:
            raise TooManyActive(record.tenant)
        return bool(result)

    async def active_count(self, tenant: str) -> int:
        return int(await self._call(self._active_count(keys=[self._active_key(tenant)], args=[f"{self._prefix}:job:"])))

    async def list_videos(self, tenant: str, limit: int, offset: int = 0) -> tuple[list[JobRecord], int]:
        index = self._index_key(tenant)
        members = await self._call(self._r.zrevrange(index, offset, offset + limit - 1))
        total = int(await self._call(self._r.zcard(index)))
        if not members:
            return [], total
        pipe = self._r.pipeline(transaction=False)
        for m in members:
            pipe.hget(self.key(m.decode()), "rec")
        raws = await self._call(pipe.execute())
        records, gone = [], []
        for m, raw in zip(members, raws):
            if raw is None:
                gone.append(m)  # the record expired or was deleted
            else:
                records.append(JobRecord.from_json(raw))
        if gone:
            await self._call(self._r.zrem(index, *gone))
        return records, total - len(gone)

    async def _watched(self, video_id: str, what: str, plan: Callable[[JobRecord | None], tuple[Any, Any]]) -> Any:
        """Optimistic read-modify-write of one record: ``plan(current record or None)`` returns
        ``(result, queue)``, where ``queue(pipe)`` queues the writes (None: write nothing); they
        apply only if nobody changed the record since it was read, else it is read again."""
        key = self.key(video_id)
        for _ in range(UPDATE_TRIES):
            try:
                async with self._r.pipeline(transaction=True) as pipe:
                    await pipe.watch(key)
                    raw = await pipe.hget(key, "rec")
                    result, queue = plan(None if raw is None else JobRecord.from_json(raw))
                    if queue is not None:
                        pipe.multi()
                        queue(pipe)
                        await pipe.execute()
                    return result
            except WatchError:
                continue  # another writer changed the record: plan again on the new one
            except RedisError as exc:
                raise _state_error(exc) from exc
        raise StoreUnavailable(f"state Redis: job {video_id} changed {UPDATE_TRIES} times during one {what}")

    async def update(
        self,
        video_id: str,
        generation: str,
        ttl_s: int | None = None,
        *,
        only_active: bool = False,
        expect: dict[str, Any] | None = None,
        **fields: Any,
    ) -> JobRecord | None:
        def plan(current: JobRecord | None):
            if not _applies(current, generation, only_active, expect):
                return None, None
            for k, v in fields.items():
                setattr(current, k, v)
            current.updated_at = time.time()

            def queue(pipe) -> None:
                pipe.hset(self.key(video_id), mapping={"rec": current.to_json(), "st": current.status})
                if ttl_s is not None:
                    # The tenant's index must list the record as long as it lives: put it back
                    # (a job queued longer than the index's lifetime) and make the index live
                    # at least as long (NX: a key that ZADD just made; GT: an older one).
                    index = self._index_key(current.tenant)
                    pipe.expire(self.key(video_id), ttl_s)
                    pipe.zadd(index, {video_id: current.created_at}, nx=True)
                    pipe.expire(index, ttl_s, nx=True)
                    pipe.expire(index, ttl_s, gt=True)
                if current.status not in ACTIVE:
                    pipe.srem(self._active_key(current.tenant), video_id)

            return current, queue

        return await self._watched(video_id, "update", plan)

    async def delete(self, video_id: str, generation: str | None = None) -> bool:
        def plan(current: JobRecord | None):
            if current is None or (generation is not None and current.generation != generation):
                return False, None

            def queue(pipe) -> None:
                pipe.delete(self.key(video_id))
                pipe.zrem(self._index_key(current.tenant), video_id)
                pipe.srem(self._active_key(current.tenant), video_id)

            return True, queue

        return await self._watched(video_id, "delete", plan)

    async def new_generation(self) -> str:
        seconds, micros = await self._call(self._r.time())  # the state Redis's clock, one for all replicas
        return new_job_generation(seconds * 10**9 + micros * 1000)

    async def incr_counter(self, name: str, amount: int = 1) -> int:
        return int(await self._call(self._r.hincrby(f"{self._prefix}:counters", name, amount)))

    async def counters(self) -> dict[str, int]:
        raw = await self._call(self._r.hgetall(f"{self._prefix}:counters"))
        return {k.decode(): int(v) for k, v in raw.items()}

    async def ping(self) -> None:
        try:
            await self._r.ping()
        except Exception as exc:
            raise _unavailable(exc) from exc

    async def close(self) -> None:
        await self._r.aclose()
