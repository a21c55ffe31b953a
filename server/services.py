"""The services of one API process, created in the app's lifespan and injected into the routers.

Start-up is split in two: the stores come up at once (so /healthz answers and /readyz can say
what is missing), then a background task loads the model, exports (or reuses) its ONNX heads,
opens the ONNX Runtime sessions and, in embedded mode, starts the in-process encode worker.
"""

from __future__ import annotations

import asyncio
import contextlib
import functools
import hashlib
import logging
import time
from pathlib import Path
from typing import TYPE_CHECKING

from fourrc.model.preprocess import default_max_frames, default_resolution, spec_for
from fourrc.server import threads
from fourrc.server.api.schemas import ModelInfo, Preprocessing
from fourrc.server.auth import ApiKeyAuth, KeyRing
from fourrc.server.encode.worker import ENCODER_RUNS, EncodeWorker, WorkerOptions
from fourrc.server.heads.batcher import DirectHead, HeadBatcher, pixel_budget
from fourrc.server.jobs.queue import JobQueue, MemoryJobQueue, RedisJobQueue
from fourrc.server.jobs.records import ACTIVE, JobStore, MemoryJobStore, RedisJobStore
from fourrc.server.limits import MemoryTokenBucket, RedisTokenBucket, TenantLimits
from fourrc.server.metrics import Metrics, SharedStateCollector
from fourrc.server.query.service import HeadBatchers, QueryService
from fourrc.server.settings import Settings
from fourrc.server.store import HotFrameCache, LatentStore
from fourrc.server.store.memory import MemoryLatentStore
from fourrc.server.store.redis import RedisLatentStore

if TYPE_CHECKING:  # onnxruntime is imported when the sessions load, not with this module
    from fourrc.export import HeadSessions

log = logging.getLogger("fourrc.server")


def build_stores(settings: Settings) -> tuple[LatentStore, JobStore, JobQueue]:
    """The latent store, job store and job queue of the configured mode (one code path after)."""
    if settings.uses_redis:
        store = RedisLatentStore.from_url(
            settings.redis_url, prefix=settings.key_prefix, part_bytes=settings.redis_part_bytes
        )
        jobs = RedisJobStore.from_url(settings.state_url, prefix=settings.key_prefix)
        queue = RedisJobQueue.from_url(
            settings.state_url, prefix=settings.key_prefix, claim_idle_ms=settings.job_claim_idle_ms
        )
    else:
        store = MemoryLatentStore(capacity_bytes=settings.memory_store_bytes)
        jobs, queue = MemoryJobStore(), MemoryJobQueue()
    return store, jobs, queue


def build_limits(settings: Settings) -> TenantLimits:
    bucket = None
    if settings.query_rate_per_s > 0:
        if settings.uses_redis:  # the state Redis (noeviction): every replica draws from one bucket
            bucket = RedisTokenBucket.from_url(
                settings.state_url, settings.query_rate_per_s, settings.query_burst, prefix=settings.key_prefix
            )
        else:
            bucket = MemoryTokenBucket(settings.query_rate_per_s, settings.query_burst)
    return TenantLimits(bucket)


def remove_stale_uploads(upload_dir: Path, older_than_s: float) -> int:
    """Delete uploads that never became a job: ``.part`` files of interrupted uploads and
    received files whose request died before the job was created (an API killed mid-upload).
    Only files untouched for ``older_than_s`` go, so other replicas' uploads in progress stay."""
    removed = 0
    cutoff = time.time() - older_than_s
    for pattern in ("upload-*.part", "upload-*.video"):
        for path in upload_dir.glob(pattern):
            try:
                if path.stat().st_mtime <= cutoff:
                    path.unlink()
                    removed += 1
            except OSError:
                pass
    return removed


async def remove_orphan_uploads(jobs: JobStore, upload_dir: Path, older_than_s: float) -> int:
    """Delete adopted uploads (``{video}-{generation}.video``) whose job is gone, was replaced, or
    ended: left by a process that died between taking the file and finishing with it."""
    removed = 0
    cutoff = time.time() - older_than_s
    for path in upload_dir.glob("*.video"):
        if path.name.startswith("upload-"):
            continue
        vid, sep, generation = path.stem.rpartition("-")
        try:
            if not sep or path.stat().st_mtime > cutoff:
                continue
            record = await jobs.get(vid)
            if record is None or record.generation != generation or record.status not in ACTIVE:
                path.unlink()
                removed += 1
        except OSError:
            pass
    return removed


def load_model(settings: Settings):
    """(model, checkpoint info) of the configured checkpoint, or the shipped default."""
    from fourrc.model.checkpoint import load_checkpoint
    from fourrc.model.default import load_default_model

    if settings.checkpoint is not None:
        return load_checkpoint(settings.checkpoint)
    return load_default_model()


def build_worker(
    settings: Settings,
    model,
    info,
    jobs,
    queue,
    store,
    metrics=None,
    name=None,
    exit_when_wedged: bool = False,
    threads: int | None = None,
) -> EncodeWorker:
    """The encode worker; ``threads``: its torch threads (default FOURRC_TORCH_THREADS, 0 = torch's)."""
    from fourrc.server.encode.encoder import ModelEncoder

    return EncodeWorker(
        ModelEncoder(
            model, info, device=settings.device, threads=settings.torch_threads if threads is None else threads
        ),
        jobs,
        queue,
        store,
        WorkerOptions.from_settings(settings, exit_when_wedged=exit_when_wedged),
        name=name,
        metrics=metrics,
    )


class Services:
    events_poll_s = 0.25

    def __init__(self, settings: Settings):
        self.settings = settings
        self.metrics = Metrics()
        self.metrics.registry.register(SharedStateCollector(self))
        self.store, self.jobs, self.queue = build_stores(settings)
        self.hot_cache = HotFrameCache(settings.hot_cache_bytes)
        keys = KeyRing.from_settings(settings.api_keys, settings.api_keys_file)  # KeyConfigError: refuse to start
        self.auth = ApiKeyAuth(keys) if keys is not None else None
        self.limits = build_limits(settings)
        from fourrc.export.runtime import machine_cores

        self.threads = settings.thread_split(machine_cores())  # (ONNX Runtime, torch) threads
        self.model_info: ModelInfo | None = None
        self.default_resolution = settings.default_resolution or 0
        self.default_max_frames = settings.default_max_frames or 0
        self.preprocessing = None  # the model's PreprocessSpec, once loaded
        self.query: QueryService | None = None
        self.sessions: HeadSessions | None = None  # the heads' ONNX Runtime sessions, once loaded
        self.worker: EncodeWorker | None = None
        self.init_state = "starting"
        self.shared_snapshot: dict | None = None
        self._stop = asyncio.Event()
        self._tasks: list[asyncio.Task] = []

    # -- lifecycle ---------------------------------------------------------------------------
    async def start(self) -> None:
        if self.auth is None:
            log.warning(
                "no API keys configured (FOURRC_API_KEYS / FOURRC_API_KEYS_FILE): the server runs OPEN, "
                "anyone who reaches it can upload, read and delete every video"
            )
        else:
            log.info("API keys required: %d tenants", len(self.auth.keys.tenants))
        self._tasks.append(asyncio.create_task(self._init(), name="fourrc-init"))
        self._tasks.append(asyncio.create_task(self._sweep_uploads(), name="fourrc-upload-sweep"))

    async def _sweep_uploads(self) -> None:
        """Remove uploads no live job needs: at start, then every ``upload_sweep_s``.  Files are
        left behind by processes that died mid-upload or mid-job, by a job's end whose last reply
        was lost, and by an upload whose job creation had an unknown outcome (a lost reply: the
        file is kept in case the job exists).  A later pass takes only files untouched for a
        whole interval, so a stalled upload in progress gets at least that long.  Without Redis
        a later pass leaves the jobs' files alone: the records are this process's own (and lose
        no replies), and an embedded server sharing the folder by mistake (FOURRC_UPLOAD_DIR is
        one per embedded server) would have jobs this one cannot see."""
        age, first = self.settings.stale_upload_s, True
        while True:
            try:
                stale = await asyncio.to_thread(remove_stale_uploads, self.settings.upload_dir, age)
                orphans = 0
                if first or self.settings.uses_redis:
                    orphans = await remove_orphan_uploads(self.jobs, self.settings.upload_dir, age)
                if stale or orphans:
                    log.info(
                        "removed %d partial uploads and %d uploads whose jobs are gone or ended from %s",
                        stale,
                        orphans,
                        self.settings.upload_dir,
                    )
            except Exception as exc:  # noqa: BLE001 - e.g. Redis not reachable: the next pass
                log.warning("upload folder not cleaned: %s", exc)
            if not self.settings.upload_sweep_s:
                return
            try:
                await asyncio.wait_for(self._stop.wait(), self.settings.upload_sweep_s)
                return
            except TimeoutError:
                age, first = max(self.settings.stale_upload_s, self.settings.upload_sweep_s), False

    async def _init(self) -> None:
        try:
            self.init_state = "loading model"
            model, info = await threads.in_thread(load_model, self.settings, name="load-model")
            self._describe_model(model, info)
            self.init_state = "exporting heads"
            from fourrc.export import ensure_export, load_heads

            export = functools.partial(ensure_export, int8=self.settings.head_precision == "int8")
            export_dir = await threads.in_thread(export, model, info, self.settings.onnx_cache_dir, name="export")
            self.init_state = "loading ONNX sessions"
            self.sessions = await threads.in_thread(
                load_heads, Path(export_dir), info.hash, self.threads[0], name="load-heads"
            )
            self.query = self._query_service(self.sessions, info.hash)
            self.model_info.scales = [1.0 / k for k in self.sessions.scale_divisors]
            if self.settings.runs_embedded_worker:
                self._start_worker(model, info)
            else:
                del model  # the API answers with ONNX Runtime only
                log.info(
                    "this replica does not encode: uploads wait in the Redis job stream for a "
                    "`fourrc worker` (or start the replica with --embedded-worker)"
                )
            self.init_state = "ready"
            log.info(
                "ready: model %s (%s), heads from %s; threads: %d ONNX Runtime%s",
                info.preset,
                info.hash[:12],
                export_dir,
                self.threads[0],
                f", {self.threads[1]} torch (encoder)" if self.worker is not None else "",
            )
        except Exception as exc:
            self.init_state = f"failed: {type(exc).__name__}: {exc}"
            log.exception("start-up failed")

    def _describe_model(self, model, info) -> None:
        """What the API tells about the loaded model: its preprocessing, defaults and identity."""
        spec = spec_for(model.config)
        self.preprocessing = spec
        self.default_resolution = self.settings.default_resolution or default_resolution(model.config)
        self.default_max_frames = self.settings.default_max_frames or default_max_frames(spec)
        self.model_info = ModelInfo(
            hash=info.hash,
            preset=info.preset,
            trained=bool(getattr(info, "trained", True)),
            motion=model.motion_head is not None,
            format=info.format,
            head_precision=self.settings.head_precision,
            preprocessing=Preprocessing(
                **{**spec.to_dict(), "resolution": self.default_resolution, "max_frames": self.default_max_frames}
            ),
        )
        if not self.model_info.trained:
            log.warning("serving an UNTRAINED model: answers have the right shapes but no meaning")

    def _query_service(self, sessions: HeadSessions, model_hash: str) -> QueryService:
        s = self.settings

        def batcher(name, session, max_items=None):
            return HeadBatcher(
                name,
                session.run,
                max_batch=s.batch_max_size,
                max_wait_ms=s.batch_max_wait_ms,
                max_queue=s.query_queue_max,
                max_items=max_items,
                metrics=self.metrics,
            )

        # The scaled geometry head has a batcher of its own: its calls never merge with the
        # full-resolution head's (another graph), and its own key keeps scales apart.
        batchers = HeadBatchers(
            geometry=batcher("geometry", sessions.geometry),
            camera=DirectHead("camera", sessions.camera.run, self.metrics),
            motion=batcher(
                "motion",
                sessions.motion,
                pixel_budget(
                    s.batch_motion_pixels_per_thread * self.threads[0], "source_tokens", sessions.motion.patch_size
                ),
            )
            if sessions.motion is not None
            else None,
            geometry_scaled=batcher("geometry_scaled", sessions.geometry_scaled),
        )
        return QueryService(
            self.store,
            self.jobs,
            batchers,
            self.hot_cache,
            self.metrics,
            max_track_points=s.max_track_points,
            max_batch_pairs=s.max_batch_pairs,
            model_hash=model_hash,
        )

    def _start_worker(self, model, info) -> None:
        s = self.settings
        self.worker = build_worker(
            s, model, info, self.jobs, self.queue, self.store, self.metrics, name="embedded", threads=self.threads[1]
        )
        self._tasks.append(
            asyncio.create_task(self.worker.run(self._stop, grace_s=s.worker_grace_s), name="fourrc-worker")
        )

    async def stop(self) -> None:
        self._stop.set()
        for task in self._tasks:
            if task.get_name() == "fourrc-worker":  # it finishes, or hands back, its job within the grace
                try:  # (after the grace: up to 5 s for the cancelled job's cleanup, then the hand-back)
                    await asyncio.wait_for(task, self.settings.worker_grace_s + 15)
                except TimeoutError:
                    task.cancel()
            elif not task.done():
                task.cancel()
        if isinstance(self.jobs, MemoryJobStore):
            # Embedded store: its queued and handed-back jobs die with this process (their ids
            # answer 404 after a restart), so their upload files would only fill the disk.
            dropped = await self.jobs.active()
            for record in dropped:
                if record.upload_path:
                    with contextlib.suppress(OSError):
                        Path(record.upload_path).unlink(missing_ok=True)
            if dropped:
                log.warning(
                    "%d queued or unfinished jobs end with this process (embedded store): upload them again",
                    len(dropped),
                )
        for closeable in (self.store, self.jobs, self.queue, self.limits):
            try:
                await closeable.close()
            except Exception:  # noqa: BLE001
                pass

    # -- helpers used by the routers ---------------------------------------------------------
    def tenant_salt(self, tenant: str) -> str:
        return "" if not tenant else hashlib.sha256(f"fourrc-tenant:{tenant}".encode()).hexdigest()

    async def readiness(self) -> dict[str, str]:
        checks = {"model": "ok" if self.query is not None else self.init_state}
        for name, component in (("latent_store", self.store), ("job_store", self.jobs)):
            try:
                await asyncio.wait_for(component.ping(), 2)
                checks[name] = "ok"
            except Exception as exc:  # noqa: BLE001
                checks[name] = f"unreachable: {exc}"
        return checks

    async def refresh_shared_snapshot(self) -> None:
        snap: dict = {}
        try:
            snap["encoder_runs"] = (await self.jobs.counters()).get(ENCODER_RUNS, 0)
            snap["queue_depth"] = await self.queue.depth()
            stats = await self.store.stats()
            snap["store_videos"], snap["store_bytes"] = stats.videos, stats.bytes
        except Exception as exc:  # noqa: BLE001 - a scrape must not fail because Redis is down
            log.warning("metrics: shared state unavailable: %s", exc)
        self.shared_snapshot = snap
        self.metrics.hot_cache_bytes.set(self.hot_cache.nbytes)
