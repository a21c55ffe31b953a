"""Where a request's time went, as the ``Server-Timing`` response header (W3C Server Timing).

Each HTTP request gets a fresh :class:`Timings` (set by ``api.server_timing.ServerTimingHeader``
through the :data:`CURRENT` context variable); the layers that spend the time add to it:

- ``fetch``: reading the request's frame latents (hot cache or store, checksum, fp16 decode);
- ``geometry``, ``geometry_scaled`` (a query at scale < 1), ``camera``, ``motion``: the ONNX
  Runtime calls of that head that answered the request, timed inside the worker thread (the bare ``session.run``; a call merged with other
  requests' items counts whole for each of them);
- ``queue``: time the request's head calls waited for the head (the batcher's wait and other
  requests' calls ahead of it);
- ``render``: encoding the response body (msgpack or JSON);
- ``total``: from the request's arrival to its response's start, measured by the middleware.

Durations are milliseconds in the header (``geometry;dur=9.8, total;dur=12.1``), as browsers'
developer tools and ``bench/query_vs_encode.py`` read them.  Outside a request (tests, the
worker) :func:`record` does nothing.
"""

from __future__ import annotations

import contextlib
import time
from contextvars import ContextVar

ORDER = ("fetch", "queue", "camera", "geometry", "geometry_scaled", "motion", "render", "total")


class Timings:
    """Seconds per name for one request; names recorded twice add up."""

    def __init__(self) -> None:
        self.seconds: dict[str, float] = {}

    def add(self, name: str, seconds: float) -> None:
        self.seconds[name] = self.seconds.get(name, 0.0) + seconds

    def header(self) -> str:
        """``name;dur=ms`` entries, in :data:`ORDER` (then any other name), 2 decimals."""
        names = [n for n in ORDER if n in self.seconds] + [n for n in self.seconds if n not in ORDER]
        return ", ".join(f"{n};dur={self.seconds[n] * 1000:.2f}" for n in names)


CURRENT: ContextVar[Timings | None] = ContextVar("fourrc_server_timing", default=None)


def record(name: str, seconds: float) -> None:
    """Adds ``seconds`` under ``name`` to the current request's timings (if any)."""
    timings = CURRENT.get()
    if timings is not None:
        timings.add(name, seconds)


@contextlib.contextmanager
def measure(name: str):
    """Records the wall time of the ``with`` body under ``name``."""
    started = time.perf_counter()
    try:
        yield
    finally:
        record(name, time.perf_counter() - started)


def parse(header: str) -> dict[str, float]:
    """A ``Server-Timing`` header back to ``{name: milliseconds}`` (entries without ``dur`` skipped)."""
    out: dict[str, float] = {}
    for entry in header.split(","):
        name, *params = (p.strip() for p in entry.split(";"))
        for p in params:
            if p.startswith("dur="):
                out[name] = float(p[4:])
    return out
