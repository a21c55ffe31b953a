"""Shared fixtures: real Redis servers, free ports, unique key prefixes.

The tests use the Redis at 127.0.0.1:6379 when it answers (CI starts one), otherwise a
``redis-server`` started on a free port.  Tests that need their own settings (maxmemory,
eviction, stopping the server) start a dedicated one with ``redis_server_factory``.
"""

from __future__ import annotations

import os
import uuid

import pytest
from support import RedisServer, _ping


@pytest.fixture
def anyio_backend():
    return "asyncio"


@pytest.fixture
def redis_server_factory():
    servers: list[RedisServer] = []

    def make(*args: str, port: int | None = None) -> RedisServer:
        server = RedisServer(*args, port=port)
        servers.append(server)
        return server

    yield make
    for s in servers:
        s.stop()


@pytest.fixture(scope="session")
def redis_url():
    """URL of a running Redis: 127.0.0.1:6379 where it answers, else one started for the session."""
    url = os.environ.get("FOURRC_TEST_REDIS_URL")
    if url:
        yield url
        return
    if _ping(6379):
        yield "redis://127.0.0.1:6379/0"
        return
    server = RedisServer()
    yield server.url
    server.stop()


@pytest.fixture
def key_prefix(redis_url):
    """A unique Redis key prefix; every key under it is removed after the test."""
    prefix = f"fourrc-test-{uuid.uuid4().hex[:12]}"
    yield prefix
    import redis

    r = redis.Redis.from_url(redis_url)
    keys = list(r.scan_iter(match=f"{prefix}:*", count=1000))
    if keys:
        r.delete(*keys)
    r.close()
