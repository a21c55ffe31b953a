"""Prometheus metrics of one process, in a registry owned by the app (no global state).

Deployment-wide figures that other processes produce (encoder runs by ``fourrc worker``
processes, the job queue depth, the latent store's size) are read at scrape time from the
shared stores by :class:`SharedStateCollector`, so any API replica reports them.
"""

from __future__ import annotations

import time
from contextlib import contextmanager

from prometheus_client import CollectorRegistry, Counter, Gauge, Histogram
from prometheus_client.core import CounterMetricFamily, GaugeMetricFamily

LATENCY_BUCKETS = (0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10)
ENCODE_BUCKETS = (0.5, 1, 2.5, 5, 10, 30, 60, 120, 300, 600, 1800)
BATCH_BUCKETS = (1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 64)


class Metrics:
    def __init__(self) -> None:
        self.registry = CollectorRegistry(auto_describe=True)
        r = self.registry
        self.encodes = Counter("fourrc_encodes", "encode jobs finished by this process", ["status"], registry=r)
        self.encode_seconds = Histogram(
            "fourrc_encode_seconds",
            "seconds per successful encode (decode + encoder + store)",
            buckets=ENCODE_BUCKETS,
            registry=r,
        )
        self.encoder_runs = Counter(
            "fourrc_process_encoder_runs", "encoder forward passes run by this process", registry=r
        )
        self.uploads = Counter("fourrc_uploads", "uploads by outcome", ["outcome"], registry=r)
        self.queries = Counter("fourrc_queries", "queries answered, by endpoint", ["endpoint"], registry=r)
        self.query_seconds = Histogram(
            "fourrc_query_seconds", "seconds per query, by endpoint", ["endpoint"], buckets=LATENCY_BUCKETS, registry=r
        )
        self.head_calls = Counter("fourrc_head_calls", "ONNX Runtime head calls", ["head"], registry=r)
        self.head_seconds = Histogram(
            "fourrc_head_seconds", "seconds per ONNX Runtime head call", ["head"], buckets=LATENCY_BUCKETS, registry=r
        )
        self.head_batch_size = Histogram(
            "fourrc_head_batch_size",
            "items per head call (after batching)",
            ["head"],
            buckets=BATCH_BUCKETS,
            registry=r,
        )
        self.head_queue_depth = Gauge("fourrc_head_queue_depth", "head requests waiting", ["head"], registry=r)
        self.cache_hits = Counter("fourrc_cache_hits", "latent frame reads served, by tier", ["tier"], registry=r)
        self.cache_misses = Counter("fourrc_cache_misses", "queries for videos not (or no longer) cached", registry=r)
        self.corrupt_frames = Counter(
            "fourrc_corrupt_records", "latent records that failed their checksum (the video was dropped)", registry=r
        )
        self.hot_cache_bytes = Gauge("fourrc_hot_cache_bytes", "bytes in the in-process hot-frame cache", registry=r)
        self.errors = Counter("fourrc_errors", "error responses, by status", ["status"], registry=r)

    @contextmanager
    def query_timer(self, endpoint: str):
        """Count and time a query that is answered (an error leaves no sample)."""
        started = time.perf_counter()
        yield
        self.queries.labels(endpoint=endpoint).inc()
        self.query_seconds.labels(endpoint=endpoint).observe(time.perf_counter() - started)


class SharedStateCollector:
    """Figures from the shared stores, read at scrape time (failures are skipped, not raised)."""

    def __init__(self, services) -> None:
        self.services = services

    def describe(self):
        return []

    def collect(self):
        snap = self.services.shared_snapshot
        if snap is None:
            return
        # Absent, not 0, when Redis could not be read: a counter that drops to 0 is a reset to
        # Prometheus, and rate()/increase() would count the whole total again when it returns.
        if "encoder_runs" in snap:
            runs = CounterMetricFamily("fourrc_encoder_runs", "encoder forward passes in the whole deployment")
            runs.add_metric([], snap["encoder_runs"])
            yield runs
        for name, help_ in (
            ("queue_depth", "encode jobs queued or running"),
            ("store_videos", "videos in the latent store"),
            ("store_bytes", "bytes used by the latent store"),
        ):
            if name in snap:
                g = GaugeMetricFamily(f"fourrc_{name}", help_)
                g.add_metric([], snap[name])
                yield g
