"""The encode worker: takes a job, decodes the sampled frames, runs the encoder once, writes the
per-frame latents to the store and publishes the video.

The same class runs inside the API process (embedded mode, in-memory queue) and as
``fourrc worker`` processes on a Redis Streams consumer group.  Failures are classified:

- the video itself is bad (an :class:`~fourrc.server.errors.APIError`, e.g. undecodable): the
  job ends ``failed`` at once with that message;
- anything else (store unreachable, frames evicted while written, a crash): the job is handed
  back and retried, at most ``job_max_attempts`` times in all, then ends ``failed`` with the
  last error.  A worker that dies mid-job counts as an attempt too (the next worker sees the
  attempt counter).

A failed job carries ``error`` (text) and ``error_code``: the APIError's code for a bad video
(``undecodable_video``, ``video_too_long``, ``frame_too_large``, ``empty_sampling``, ...),
``store_full`` when the latent store refused the writes, ``encode_timeout`` when its last
attempt ran past ``job_timeout_s``, ``attempts_exhausted`` otherwise.  Latents half-written by a
job that ends failed are deleted, so nothing of it stays behind.

A decode or encode runs in a thread, which cannot be stopped: past ``job_timeout_s`` the attempt
fails and the thread is left to end (a decoder stuck on a hostile file, a hung device).  While
such a thread runs the worker is :attr:`~EncodeWorker.wedged`; ``fourrc worker`` then exits so
that its supervisor starts a fresh one, the embedded worker logs it and goes on.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import os
import time
import uuid
from pathlib import Path
from typing import Protocol

import numpy as np

from fourrc.server import threads
from fourrc.server.errors import APIError, model_mismatch
from fourrc.server.ingest.decode import Sampling, decode
from fourrc.server.jobs.generation import job_of, same_job
from fourrc.server.jobs.queue import Delivery, JobQueue
from fourrc.server.jobs.records import ACTIVE, JobRecord, JobStore
from fourrc.server.store.base import (
    AlreadyCommitted,
    IncompleteVideo,
    LatentStore,
    StoreFull,
    TakenOver,
    VideoMeta,
)
from fourrc.server.store.frame_images import encode_png, image_name

log = logging.getLogger("fourrc.worker")

ENCODER_RUNS = "encoder_runs"  # deployment-wide counter in the job store


class EncodedVideo(Protocol):
    frames: list[bytes]  # serialised FrameLatent per frame, in frame order
    camera_tokens: bytes  # all frames' camera tokens (extra blob "cams")
    reference_view: int
    patch_grid: tuple[int, int]
    image_size: tuple[int, int]
    has_time_token: bool


class VideoEncoder(Protocol):
    """What the worker needs from the model (see :mod:`fourrc.server.encode.encoder`)."""

    model_hash: str
    preset: str

    def frame_transform(self, resolution: int): ...

    def encode(self, frames: np.ndarray, timestamps: np.ndarray, dtype: str, progress=None) -> EncodedVideo: ...


# How long ``fourrc worker`` waits for a timed-out job's thread before it exits as wedged.
STUCK_WAIT_S = 10.0


class JobTimeout(Exception):
    """An attempt's decode and encode ran past ``job_timeout_s``."""


def encode_pngs(frames) -> list[bytes]:
    """The processed frames (S, H, W, 3) as the PNG extras kept beside the latents."""
    return [encode_png(f) for f in frames]


class EncodeWorker:
    def __init__(
        self,
        encoder: VideoEncoder,
        jobs: JobStore,
        queue: JobQueue,
        store: LatentStore,
        *,
        latent_dtype: str = "float16",
        video_ttl_s: int = 86400,
        record_keep_s: int = 7 * 86400,
        max_attempts: int = 3,
        heartbeat_ms: int = 5000,
        max_scan_frames: int | None = None,
        max_duration_s: float | None = None,
        max_pixels: int | None = None,
        job_timeout_s: float = 0.0,
        exit_when_wedged: bool = False,
        name: str | None = None,
        metrics=None,
    ):
        self.encoder = encoder
        self.jobs = jobs
        self.queue = queue
        self.store = store
        self.latent_dtype = latent_dtype
        self.video_ttl_s = video_ttl_s
        self.record_keep_s = record_keep_s
        self.max_attempts = max_attempts
        self.heartbeat_s = heartbeat_ms / 1000
        self.job_timeout_s = job_timeout_s
        self.exit_when_wedged = exit_when_wedged
        self._stuck: list[asyncio.Future] = []  # threads of timed-out attempts
        self.max_scan_frames = max_scan_frames
        self.max_duration_s = max_duration_s
        self.max_pixels = max_pixels
        self.name = name or f"worker-{os.getpid()}-{uuid.uuid4().hex[:6]}"
        self.metrics = metrics
        self.current: Delivery | None = None
        self.current_run: int | None = None  # the run (JobRecord.runs) claimed for ``current``; None: not yet
        self.handed_back = False  # a job was given back at shutdown (its encode thread may still run)

    @property
    def wedged(self) -> bool:
        """A thread of a timed-out attempt still runs."""
        self._stuck = [f for f in self._stuck if not f.done()]
        return bool(self._stuck)

    # -- the loop ----------------------------------------------------------------------------
    async def run(self, stop: asyncio.Event, grace_s: float = 30.0) -> None:
        """Process jobs until ``stop`` is set.  A job in progress at stop gets ``grace_s`` to
        finish; after that it is handed back to the queue for another worker."""
        while not stop.is_set():
            try:
                delivery = await self.queue.receive(self.name, block_ms=500)
            except Exception as exc:  # noqa: BLE001 - e.g. Redis down: wait and retry
                log.warning("job queue unavailable: %s", exc)
                await _sleep_or_stop(stop, 1.0)
                continue
            if delivery is None:
                continue
            self.current, self.current_run = delivery, None
            task = asyncio.create_task(self.process(delivery))
            stopper = asyncio.create_task(stop.wait())
            done, _ = await asyncio.wait({task, stopper}, return_when=asyncio.FIRST_COMPLETED)
            if task not in done:
                try:
                    await asyncio.wait_for(asyncio.shield(task), grace_s)
                except TimeoutError:
                    task.cancel()
                    # its finally first: a progress report in flight lands before the hand-back
                    await asyncio.wait({task}, timeout=5)
                    log.info("handing job back on shutdown", extra={"video_id": delivery.video_id})
                    await self._hand_back(delivery)
                    self.handed_back = True
                except Exception:  # noqa: BLE001 - reported below; the delivery is reclaimed later
                    pass
            stopper.cancel()
            if task.done() and not task.cancelled() and task.exception() is not None:
                log.error(
                    "job stopped by an error (its delivery is reclaimed after the idle timeout): %r",
                    task.exception(),
                    extra={"video_id": delivery.video_id},
                )
            self.current = None
            if self._stuck and self.exit_when_wedged:  # a thread about to end anyway gets a moment
                await asyncio.wait(self._stuck, timeout=STUCK_WAIT_S)
            if self.wedged:
                log.error(
                    "%d thread(s) of timed-out jobs still run%s",
                    len(self._stuck),
                    ": this worker stops taking jobs" if self.exit_when_wedged else "",
                )
                if self.exit_when_wedged:
                    return

    async def _hand_back(self, delivery: Delivery) -> None:
        try:
            record = await self.jobs.get(delivery.video_id)
            if record is None or record.generation != delivery.generation:
                await self.queue.ack(delivery)  # deleted or replaced: nothing to hand back
                return
            if self.current_run is None:  # stopped before claiming it: the delivery is still ours
                if record.status in ACTIVE:
                    await self.queue.requeue(delivery)
                return
            if record.status not in ACTIVE or record.runs != self.current_run:
                return  # finished, or another run took the job over: the delivery is that run's
            # Not counted as a failed attempt: the job was interrupted by our shutdown.  Its runs
            # count stays, so the next run writes a generation of its own.
            handed = await self.jobs.update(
                delivery.video_id,
                delivery.generation,
                status="queued",
                stage="queued",
                attempts=max(record.attempts - 1, 0),
                only_active=True,
                expect={"runs": self.current_run},
            )
            if handed is not None:
                await self.queue.requeue(delivery)
        except Exception as exc:  # noqa: BLE001
            log.error("could not hand job back: %s (it will be reclaimed after the idle timeout)", exc)

    # -- one job -----------------------------------------------------------------------------
    async def process(self, delivery: Delivery) -> None:
        vid = delivery.video_id
        record = await self.jobs.get(vid)
        if record is None or record.generation != delivery.generation or record.status not in ACTIVE:
            await self.queue.ack(delivery)  # deleted, replaced, or a duplicate delivery
            return
        attempt = record.attempts + 1
        published = await self.store.get_meta(vid) is not None  # a stalled run published it, say
        if attempt > self.max_attempts and not published:
            await self._fail(
                delivery,
                record,
                record.error or f"encoding was interrupted {record.attempts} times (worker lost)",
                record.error_code or "attempts_exhausted",
            )
            return
        # Claim run n+1 by compare-and-set on runs: of two workers holding the same delivery (one
        # stalled, one that reclaimed it), only one gets each run, and so each latent generation.
        # (max with attempts: a record written before runs existed numbered its latents by attempt.)
        # The token tells a claim whose reply was lost (the retried compare-and-set fails) from
        # one another worker won.
        run, token = max(record.runs, record.attempts) + 1, uuid.uuid4().hex
        claimed = await self.jobs.update(
            vid,
            record.generation,
            status="encoding",
            stage="decoding",
            progress=0.0,
            attempts=min(attempt, self.max_attempts),
            runs=run,
            claim=token,
            only_active=True,
            expect={"runs": record.runs},
        )
        if claimed is None:
            if await self._owner_check(delivery, record, run) != "mine":  # acknowledges a job that is gone
                return
            claimed = await self.jobs.get(vid)
            if claimed is None or claimed.claim != token:
                return  # another worker claimed run n+1 (its delivery now)
        record, self.current_run = claimed, run
        heartbeat = asyncio.create_task(self._heartbeat(delivery))
        try:
            try:
                if record.model_hash and record.model_hash != self.encoder.model_hash:
                    raise model_mismatch(
                        vid, record.model_hash, self.encoder.model_hash
                    )  # never encode for another model
                if published:  # no need to encode: answer with it (below)
                    raise AlreadyCommitted(f"video {vid} is published already")
                await self._encode(delivery, record, run)
            except AlreadyCommitted:
                # The video is published already (another run of this job finished it, or an
                # earlier job of this same video id did, whose record was lost): answer with it.
                if await self._owner_check(delivery, record, run) == "mine":
                    await self._adopt(delivery, record, run)  # IncompleteVideo if it went away: retried
        except asyncio.CancelledError:
            raise
        except TakenOver as exc:
            # A newer run of this job (its delivery reclaimed from us while we stalled), or a
            # newer job of the video id, owns it now: leave the video and the delivery to it.
            log.warning("stopping: %s", exc, extra={"video_id": vid})
            if await self._owner_check(delivery, record, run) == "mine":  # no other run: retry
                if exc.holder is not None and not same_job(exc.holder, record.generation):
                    # Our job is the current one, so the "later" job is a stale one whose record
                    # is gone (the clock stepped back since it was made): remove what it half-wrote.
                    await self.store.discard(vid, job_of(exc.holder))
                await self._retry(delivery, record, run, exc)
        except APIError as exc:  # the video itself is bad: no retry
            log.info("video rejected: %s", exc.message, extra={"video_id": vid})
            await self._fail(delivery, record, exc.message, exc.code, run)
        except Exception as exc:
            if isinstance(exc, JobTimeout):  # no traceback: it says where the wait ended, not the thread
                log.warning("encode attempt %d (run %d): %s", record.attempts, run, exc, extra={"video_id": vid})
            else:
                log.exception("encode attempt %d (run %d) failed", record.attempts, run, extra={"video_id": vid})
            if await self._owner_check(delivery, record, run) == "mine":  # else: not ours to retry
                await self._retry(delivery, record, run, exc)
        finally:
            heartbeat.cancel()
            await self.store.abandon(vid, latent_generation(record, run))  # a no-op after a commit

    async def _retry(self, delivery: Delivery, record: JobRecord, run: int, exc: Exception) -> None:
        """Queue the job again after a transient failure of run ``run``, or fail it when its
        attempts are used up."""
        message = f"{type(exc).__name__}: {exc}"
        code = (
            "store_full"
            if isinstance(exc, StoreFull)
            else "encode_timeout"
            if isinstance(exc, JobTimeout)
            else "attempts_exhausted"
        )
        if record.attempts >= self.max_attempts:
            await self._fail(delivery, record, f"{message} (after {record.attempts} attempts)", code, run)
            return
        requeued = await self.jobs.update(
            record.video_id,
            record.generation,
            status="queued",
            stage="queued",
            error=message,
            error_code=code,
            only_active=True,
            expect={"runs": run},
        )
        if requeued is not None:
            await self.queue.requeue(delivery)

    async def _settle(self, delivery: Delivery, record: JobRecord) -> None:
        """The job is done (ready or failed): acknowledge its delivery and remove its upload.  The
        delivery is settled first, so nothing after it (a file that will not go) fails the job."""
        await self.queue.ack(delivery)
        with contextlib.suppress(OSError):
            Path(record.upload_path).unlink(missing_ok=True)

    async def _owner_check(self, delivery: Delivery, record: JobRecord, run: int) -> str:
        """ "mine" while run ``run`` still owns the job; "gone" when the job was deleted or
        replaced by a new upload (its delivery is then acknowledged here); "other" when another
        run took it over (reclaimed from this worker while it stalled) or finished it: the job
        and its delivery belong to that run."""
        current = await self.jobs.get(record.video_id)
        if current is None or current.generation != record.generation:
            await self.queue.ack(delivery)
            return "gone"
        return "mine" if current.status in ACTIVE and current.runs == run else "other"

    async def _adopt(self, delivery: Delivery, record: JobRecord, run: int) -> None:
        """Finish the job with the video already published under its id."""
        meta = await self.store.get_meta(record.video_id)
        # adopt marks the video as this job's (a stale run of the job that published it must not
        # clean it up any more); it fails when the video was removed since: encode again
        if meta is None or not await self.store.adopt(record.video_id, meta.generation, record.generation):
            raise IncompleteVideo(f"video {record.video_id}: the published video went away")
        done = await self.jobs.update(
            record.video_id,
            record.generation,
            ttl_s=self.video_ttl_s + self.record_keep_s,
            status="ready",
            stage="done",
            progress=1.0,
            error=None,
            error_code=None,
            image_size=list(meta.image_size),
            patch_grid=list(meta.patch_grid),
            frame_count=meta.n_frames,
            timestamps=list(meta.timestamps),
            source_size=list(meta.source_size),
            expires_at=meta.created_at + self.video_ttl_s,
            only_active=True,
            expect={"runs": run},
        )
        if done is not None:
            log.info("published already (%s): adopted", meta.generation, extra={"video_id": record.video_id})
            await self._settle(delivery, record)

    async def _heartbeat(self, delivery: Delivery) -> None:
        while True:
            await asyncio.sleep(self.heartbeat_s)
            try:
                await self.queue.heartbeat(delivery, self.name)
            except Exception as exc:  # noqa: BLE001
                log.warning("heartbeat failed: %s", exc)

    async def _progress(self, record: JobRecord, stage: str, progress: float) -> None:
        # only_active and runs: a report of this run must not reopen a record another run
        # finished, nor overwrite the stage of a run that took the job over
        await self.jobs.update(
            record.video_id,
            record.generation,
            stage=stage,
            progress=round(progress, 4),
            only_active=True,
            expect={"runs": record.runs},
        )

    async def _in_thread(self, deadline: float | None, fn, *args):
        """``fn(*args)`` in a thread of its own (:mod:`fourrc.server.threads`) until ``deadline``
        (``time.monotonic()``; None: no limit).  Past it raise :class:`JobTimeout`; the thread
        goes on (it cannot be stopped) and is counted in :attr:`wedged` until it ends."""
        future = threads.run_in_thread(fn, *args, name=f"job-{getattr(fn, '__name__', 'fn')}")
        timeout = None if deadline is None else max(0.0, deadline - time.monotonic())
        # not wait_for: fn's own TimeoutError is fn's; a cancelled wait (hand-back) leaves the
        # thread running, its outcome nobody's
        done, _ = await asyncio.wait({future}, timeout=timeout)
        if not done:
            self._stuck.append(future)
            raise JobTimeout(f"decoding and encoding took longer than {self.job_timeout_s:g} s")
        return future.result()

    async def _encode(self, delivery: Delivery, record: JobRecord, run: int) -> None:
        vid, started = record.video_id, time.monotonic()
        deadline = started + self.job_timeout_s if self.job_timeout_s else None
        sampling = Sampling(**record.sampling)
        transform = self.encoder.frame_transform(record.resolution)
        video = await self._in_thread(
            deadline,
            decode,
            Path(record.upload_path),
            sampling,
            transform,
            self.max_scan_frames,
            self.max_duration_s,
            self.max_pixels,
        )
        await self.jobs.update(
            vid,
            record.generation,
            stage="encoding",
            progress=0.3,
            frame_count=int(len(video.frames)),
            timestamps=video.timestamps.tolist(),
            source_size=list(video.source_size),
            only_active=True,
            expect={"runs": run},
        )
        loop = asyncio.get_running_loop()
        reports: list = []
        abandoned = False  # set on the loop, read there: no report runs after it

        async def report(fraction: float) -> None:
            if not abandoned:  # a timed-out or handed-back thread's reports would rewrite the requeued record
                await self._progress(record, "encoding", 0.3 + 0.6 * fraction)

        def on_progress(fraction: float) -> None:  # called from the encoder thread
            if not abandoned:
                reports.append(asyncio.run_coroutine_threadsafe(report(fraction), loop))

        await self.jobs.incr_counter(ENCODER_RUNS)
        if self.metrics is not None:
            self.metrics.encoder_runs.inc()
        try:
            encoded = await self._in_thread(
                deadline, self.encoder.encode, video.frames, video.timestamps, self.latent_dtype, on_progress
            )
            images = await self._in_thread(deadline, encode_pngs, video.frames)
        except BaseException:  # JobTimeout, or cancelled (hand-back at shutdown): the thread goes on
            abandoned = True
            raise
        finally:
            # Every progress report lands before what follows (the next stage, "ready", or the
            # requeue of a failed attempt): none can arrive after it and overwrite it.
            await asyncio.gather(*(asyncio.wrap_future(f) for f in reports), return_exceptions=True)
        owner = await self._owner_check(delivery, record, run)
        if owner == "gone":  # deleted or replaced while encoding
            return
        if owner == "other":  # writing now would replace (wipe) that run's video
            raise TakenOver(f"video {vid}: run {run} no longer owns the job")
        await self._progress(record, "storing", 0.9)
        generation = latent_generation(record, run)
        batch: dict[int, bytes] = {}
        for index, blob in enumerate(encoded.frames):
            batch[index] = blob
            if len(batch) == 8:
                await self.store.write_frames(vid, batch, generation=generation)
                batch = {}
        if batch:
            await self.store.write_frames(vid, batch, generation=generation)
        await self.store.write_extra(vid, "cams", encoded.camera_tokens, generation=generation)
        for index, png in enumerate(images):
            await self.store.write_extra(vid, image_name(index), png, generation=generation)
        meta = VideoMeta(
            video_id=vid,
            n_frames=len(encoded.frames),
            timestamps=video.timestamps.tolist(),
            image_size=tuple(encoded.image_size),
            patch_grid=tuple(encoded.patch_grid),
            source_size=tuple(video.source_size),
            source_indices=video.source_indices.tolist(),
            model_hash=self.encoder.model_hash,
            preset=self.encoder.preset,
            dtype=self.latent_dtype,
            frame_nbytes=len(encoded.frames[0]),
            reference_view=int(encoded.reference_view),
            has_time_token=bool(encoded.has_time_token),
            created_at=time.time(),
            generation=generation,
            sampling=record.sampling,
            tenant=record.tenant,
            extras=["cams", *map(image_name, range(len(images)))],
        )
        await self.store.commit(meta, ttl_s=self.video_ttl_s)
        seconds = time.monotonic() - started
        done = await self.jobs.update(
            # the record outlives the latents, so that an expired video answers 410 (upload again)
            vid,
            record.generation,
            ttl_s=self.video_ttl_s + self.record_keep_s,
            status="ready",
            stage="done",
            progress=1.0,
            error=None,
            error_code=None,
            image_size=list(encoded.image_size),
            patch_grid=list(encoded.patch_grid),
            expires_at=time.time() + self.video_ttl_s,
            encode_seconds=round(seconds, 3),
            only_active=True,
            expect={"runs": run},
        )
        if done is None:
            owner = await self._owner_check(delivery, record, run)
            current = None if owner == "gone" else await self.jobs.get(vid)
            if owner == "gone" or (current is not None and current.status == "failed"):
                # deleted (or replaced), or failed by another worker (out of attempts), during
                # the commit: do not leave our latents behind, unless a new job of the same id
                # adopted them meanwhile (discard checks)
                await self.store.discard(vid, generation)
            return  # else another run of this job owns it now (it adopts what we published)
        if self.metrics is not None:
            self.metrics.encodes.labels(status="ready").inc()
            self.metrics.encode_seconds.observe(seconds)
        log.info("encoded %d frames in %.2fs", len(encoded.frames), seconds, extra={"video_id": vid})
        await self._settle(delivery, record)

    async def _fail(
        self, delivery: Delivery, record: JobRecord, message: str, code: str, run: int | None = None
    ) -> None:
        # only_active (and, from a run, its runs count): a stale run (a delivery reclaimed while
        # its first worker still ran) must not fail, nor clean up after, a job another run owns.
        done = await self.jobs.update(
            record.video_id,
            record.generation,
            ttl_s=self.video_ttl_s + self.record_keep_s,
            status="failed",
            stage="failed",
            error=message,
            error_code=code,
            only_active=True,
            expect=None if run is None else {"runs": run},
        )
        if done is None:  # gone (acknowledged here), or another run's job (and delivery)
            await self._owner_check(delivery, record, record.runs if run is None else run)
            return
        # latents half-written by this job's runs, and only by them (a newer job of the same
        # video id may have written since)
        await self.store.discard(record.video_id, record.generation)
        if self.metrics is not None:
            self.metrics.encodes.labels(status="failed").inc()
        await self._settle(delivery, record)


def latent_generation(record: JobRecord, run: int) -> str:
    """The latent store generation of run ``run`` of a job: ``"{job generation}.{run}"``
    (``store.base.supersedes`` orders the runs of one job by it)."""
    return f"{record.generation}.{run}"


async def _sleep_or_stop(stop: asyncio.Event, seconds: float) -> None:
    try:
        await asyncio.wait_for(stop.wait(), seconds)
    except TimeoutError:
        pass
