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
import logging
import os
import time
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np

from fourrc.server import threads
from fourrc.server.errors import APIError, model_mismatch
from fourrc.server.ingest.decode import DecodedVideo, Sampling, decode
from fourrc.server.jobs.generation import job_of, same_job
from fourrc.server.jobs.queue import Delivery, JobQueue
from fourrc.server.jobs.records import ACTIVE, JobStore
from fourrc.server.jobs.run import Run
from fourrc.server.store.base import AlreadyCommitted, IncompleteVideo, LatentStore, StoreFull, TakenOver, VideoMeta
from fourrc.server.store.frame_images import encode_png, image_name

log = logging.getLogger("fourrc.worker")

ENCODER_RUNS = "encoder_runs"  # deployment-wide counter in the job store

# Frames per store write: bounds the bytes one write buffers, in few round trips.
WRITE_BATCH = 8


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


@dataclass(frozen=True)
class WorkerOptions:
    """How a worker encodes and how long what it makes lives (see :class:`Settings` for each)."""

    latent_dtype: str = "float16"
    video_ttl_s: int = 86400
    record_keep_s: int = 7 * 86400
    max_attempts: int = 3
    heartbeat_ms: int = 5000
    max_scan_frames: int | None = None
    max_duration_s: float | None = None
    max_pixels: int | None = None
    job_timeout_s: float = 0.0
    exit_when_wedged: bool = False  # ``fourrc worker``: stop taking jobs, for a supervisor to restart it

    @classmethod
    def from_settings(cls, settings, *, exit_when_wedged: bool = False) -> WorkerOptions:
        return cls(
            latent_dtype=settings.latent_dtype,
            video_ttl_s=settings.video_ttl_s,
            record_keep_s=settings.record_keep_s,
            max_attempts=settings.job_max_attempts,
            heartbeat_ms=settings.job_heartbeat_ms,
            max_scan_frames=settings.max_source_frames,
            max_duration_s=settings.max_duration_s,
            max_pixels=settings.max_source_pixels,
            job_timeout_s=settings.job_timeout_s,
            exit_when_wedged=exit_when_wedged,
        )

    @property
    def done_ttl_s(self) -> int:
        """A finished record outlives the latents, so that an expired video answers 410."""
        return self.video_ttl_s + self.record_keep_s


@dataclass
class _Encoded:
    video: DecodedVideo
    encoded: EncodedVideo
    images: list[bytes]


class EncodeWorker:
    def __init__(
        self,
        encoder: VideoEncoder,
        jobs: JobStore,
        queue: JobQueue,
        store: LatentStore,
        options: WorkerOptions | None = None,
        *,
        name: str | None = None,
        metrics=None,
    ):
        self.encoder = encoder
        self.jobs = jobs
        self.queue = queue
        self.store = store
        self.options = options or WorkerOptions()
        self.name = name or f"worker-{os.getpid()}-{uuid.uuid4().hex[:6]}"
        self.metrics = metrics
        self._stuck: list[asyncio.Future] = []  # threads of timed-out attempts
        self.current: Delivery | None = None
        self.current_run: Run | None = None  # the run claimed for ``current``; None: not yet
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
            await self._process_until_stop(delivery, stop, grace_s)
            self.current = None
            if self._stuck and self.options.exit_when_wedged:  # a thread about to end anyway gets a moment
                await asyncio.wait(self._stuck, timeout=STUCK_WAIT_S)
            if self.wedged:
                log.error(
                    "%d thread(s) of timed-out jobs still run%s",
                    len(self._stuck),
                    ": this worker stops taking jobs" if self.options.exit_when_wedged else "",
                )
                if self.options.exit_when_wedged:
                    return

    async def _process_until_stop(self, delivery: Delivery, stop: asyncio.Event, grace_s: float) -> None:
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
                if task.done() and not task.cancelled():  # the cancel came after its last await
                    log.info("job finished during shutdown", extra={"video_id": delivery.video_id})
                else:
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

    async def _hand_back(self, delivery: Delivery) -> None:
        try:
            if self.current_run is not None:
                await self.current_run.hand_back()
                return
            record = await self.jobs.get(delivery.video_id)  # stopped before claiming it
            if record is None or record.generation != delivery.generation:
                await self.queue.ack(delivery)  # deleted or replaced: nothing to hand back
            elif record.status in ACTIVE:  # the delivery is still ours
                await self.queue.requeue(delivery)
        except Exception as exc:  # noqa: BLE001
            log.error("could not hand job back: %s (it will be reclaimed after the idle timeout)", exc)

    # -- one job -----------------------------------------------------------------------------
    async def process(self, delivery: Delivery) -> None:
        """Claim a run of the delivered job, and run it."""
        record = await self.jobs.get(delivery.video_id)
        if record is None or record.generation != delivery.generation or record.status not in ACTIVE:
            await self.queue.ack(delivery)  # deleted, replaced, or a duplicate delivery
            return
        published = await self.store.get_meta(record.video_id) is not None  # a stalled run published it, say
        if record.attempts >= self.options.max_attempts and not published:
            message = record.error or f"encoding was interrupted {record.attempts} times (worker lost)"
            code = record.error_code or "attempts_exhausted"
            await self._fail(Run(self.jobs, self.queue, delivery, record, None), message, code)
            return
        run = await Run.claim(self.jobs, self.queue, delivery, record, self.options.max_attempts)
        if run is None:
            return
        self.current_run = run
        heartbeat = asyncio.create_task(self._heartbeat(delivery))
        try:
            await self._run(run, published)
        finally:
            heartbeat.cancel()
            await self.store.abandon(run.video_id, run.generation)  # a no-op after a commit

    async def _run(self, run: Run, published: bool) -> None:
        """Encode (or adopt) the video, and classify what went wrong: retry, or fail the job."""
        vid = run.video_id
        try:
            try:
                if run.record.model_hash and run.record.model_hash != self.encoder.model_hash:
                    raise model_mismatch(vid, run.record.model_hash, self.encoder.model_hash)
                if published:
                    raise AlreadyCommitted(f"video {vid} is published already")
                await self._encode(run)
            except AlreadyCommitted:
                # Another run of this job finished it, or an earlier job of this same video id
                # did, whose record was lost: its latents answer this job too.
                if await run.owns():
                    await self._adopt(run)  # IncompleteVideo if it went away: retried
        except asyncio.CancelledError:
            raise
        except TakenOver as exc:
            # A newer run of this job, or a newer job of the video id, owns the video: leave it
            # and the delivery to that one.
            log.warning("stopping: %s", exc, extra={"video_id": vid})
            if await run.owns():  # no other run: retry
                if exc.holder is not None and not same_job(exc.holder, run.record.generation):
                    # Our job is the current one, so the "later" job is a stale one whose record
                    # is gone (the clock stepped back since it was made): remove what it half-wrote.
                    await self.store.discard(vid, job_of(exc.holder))
                await self._retry(run, exc)
        except APIError as exc:  # the video itself is bad: no retry
            log.info("video rejected: %s", exc.message, extra={"video_id": vid})
            await self._fail(run, exc.message, exc.code)
        except Exception as exc:
            attempt = (run.record.attempts, run.number)
            if isinstance(exc, JobTimeout):  # no traceback: it says where the wait ended, not the thread
                log.warning("encode attempt %d (run %d): %s", *attempt, exc, extra={"video_id": vid})
            else:
                log.exception("encode attempt %d (run %d) failed", *attempt, extra={"video_id": vid})
            if await run.owns():  # else: not ours to retry
                await self._retry(run, exc)

    async def _retry(self, run: Run, exc: Exception) -> None:
        """Queue the job again after a transient failure, or fail it when its attempts are used up."""
        message = f"{type(exc).__name__}: {exc}"
        code = (
            "store_full"
            if isinstance(exc, StoreFull)
            else "encode_timeout"
            if isinstance(exc, JobTimeout)
            else "attempts_exhausted"
        )
        if run.record.attempts >= self.options.max_attempts:
            await self._fail(run, f"{message} (after {run.record.attempts} attempts)", code)
            return
        await run.requeue(error=message, error_code=code)

    async def _fail(self, run: Run, message: str, code: str) -> None:
        if not await run.fail(message, code, self.options.done_ttl_s):
            return
        # latents half-written by this job's runs, and only by them (a newer job of the same
        # video id may have written since)
        await self.store.discard(run.video_id, run.record.generation)
        if self.metrics is not None:
            self.metrics.encodes.labels(status="failed").inc()
        await run.settle()

    async def _adopt(self, run: Run) -> None:
        """Finish the job with the video already published under its id."""
        vid = run.video_id
        meta = await self.store.get_meta(vid)
        # adopt marks the video as this job's (a stale run of the job that published it must not
        # clean it up any more); it fails when the video was removed since: encode again
        if meta is None or not await self.store.adopt(vid, meta.generation, run.record.generation):
            raise IncompleteVideo(f"video {vid}: the published video went away")
        done = await run.finish(
            self.options.done_ttl_s,
            image_size=list(meta.image_size),
            patch_grid=list(meta.patch_grid),
            frame_count=meta.n_frames,
            timestamps=list(meta.timestamps),
            source_size=list(meta.source_size),
            expires_at=meta.created_at + self.options.video_ttl_s,
        )
        if done:
            log.info("published already (%s): adopted", meta.generation, extra={"video_id": vid})
            await run.settle()

    async def _heartbeat(self, delivery: Delivery) -> None:
        while True:
            await asyncio.sleep(self.options.heartbeat_ms / 1000)
            try:
                await self.queue.heartbeat(delivery, self.name)
            except Exception as exc:  # noqa: BLE001
                log.warning("heartbeat failed: %s", exc)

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
            raise JobTimeout(f"decoding and encoding took longer than {self.options.job_timeout_s:g} s")
        return future.result()

    # -- the pipeline: decode, encode, write, commit -----------------------------------------
    async def _encode(self, run: Run) -> None:
        started = time.monotonic()
        timeout = self.options.job_timeout_s
        deadline = started + timeout if timeout else None
        video = await self._decode(run, deadline)
        result = await self._run_encoder(run, video, deadline)
        owner = await run.owner()
        if owner == "gone":  # deleted or replaced while encoding
            return
        if owner == "other":  # writing now would replace (wipe) that run's video
            raise TakenOver(f"video {run.video_id}: run {run.number} no longer owns the job")
        await run.report("storing", 0.9)
        meta = await self._write(run, result)
        await self._commit(run, meta, started)

    async def _decode(self, run: Run, deadline: float | None) -> DecodedVideo:
        record, options = run.record, self.options
        video = await self._in_thread(
            deadline,
            decode,
            Path(record.upload_path),
            Sampling(**record.sampling),
            self.encoder.frame_transform(record.resolution),
            options.max_scan_frames,
            options.max_duration_s,
            options.max_pixels,
        )
        await run.update(
            stage="encoding",
            progress=0.3,
            frame_count=int(len(video.frames)),
            timestamps=video.timestamps.tolist(),
            source_size=list(video.source_size),
        )
        return video

    async def _run_encoder(self, run: Run, video: DecodedVideo, deadline: float | None) -> _Encoded:
        """The encoder's latents and the frames' PNGs, with the encoder's progress reported."""
        loop = asyncio.get_running_loop()
        reports: list = []
        abandoned = False  # set on the loop, read there: no report runs after it

        async def report(fraction: float) -> None:
            if not abandoned:  # a timed-out or handed-back thread's reports would rewrite the requeued record
                await run.report("encoding", 0.3 + 0.6 * fraction)

        def on_progress(fraction: float) -> None:  # called from the encoder thread
            if not abandoned:
                reports.append(asyncio.run_coroutine_threadsafe(report(fraction), loop))

        await self.jobs.incr_counter(ENCODER_RUNS)
        if self.metrics is not None:
            self.metrics.encoder_runs.inc()
        frames, timestamps = video.frames, video.timestamps
        try:
            encoded = await self._in_thread(
                deadline, self.encoder.encode, frames, timestamps, self.options.latent_dtype, on_progress
            )
            images = await self._in_thread(deadline, encode_pngs, frames)
        except BaseException:  # JobTimeout, or cancelled (hand-back at shutdown): the thread goes on
            abandoned = True
            raise
        finally:
            # Every progress report lands before what follows (the next stage, "ready", or the
            # requeue of a failed attempt): none can arrive after it and overwrite it.
            await asyncio.gather(*(asyncio.wrap_future(f) for f in reports), return_exceptions=True)
        return _Encoded(video, encoded, images)

    async def _write(self, run: Run, result: _Encoded) -> VideoMeta:
        """Write the run's frames and extras (unpublished), and the meta that publishes them."""
        vid, generation = run.video_id, run.generation
        video, encoded, images = result.video, result.encoded, result.images
        frames = encoded.frames
        for start in range(0, len(frames), WRITE_BATCH):
            batch = {i: frames[i] for i in range(start, min(start + WRITE_BATCH, len(frames)))}
            await self.store.write_frames(vid, batch, generation=generation)
        await self.store.write_extra(vid, "cams", encoded.camera_tokens, generation=generation)
        for index, png in enumerate(images):
            await self.store.write_extra(vid, image_name(index), png, generation=generation)
        return VideoMeta(
            video_id=vid,
            n_frames=len(frames),
            timestamps=video.timestamps.tolist(),
            image_size=tuple(encoded.image_size),
            patch_grid=tuple(encoded.patch_grid),
            source_size=tuple(video.source_size),
            source_indices=video.source_indices.tolist(),
            model_hash=self.encoder.model_hash,
            preset=self.encoder.preset,
            dtype=self.options.latent_dtype,
            frame_nbytes=len(frames[0]),
            reference_view=int(encoded.reference_view),
            has_time_token=bool(encoded.has_time_token),
            created_at=time.time(),
            generation=generation,
            sampling=run.record.sampling,
            tenant=run.record.tenant,
            extras=["cams", *map(image_name, range(len(images)))],
        )

    async def _commit(self, run: Run, meta: VideoMeta, started: float) -> None:
        """Publish the video, then mark the job ready."""
        vid = run.video_id
        await self.store.commit(meta, ttl_s=self.options.video_ttl_s)
        seconds = time.monotonic() - started
        done = await run.finish(
            self.options.done_ttl_s,
            image_size=list(meta.image_size),
            patch_grid=list(meta.patch_grid),
            expires_at=time.time() + self.options.video_ttl_s,
            encode_seconds=round(seconds, 3),
        )
        if not done:
            owner = await run.owner()
            current = None if owner == "gone" else await self.jobs.get(vid)
            if owner == "gone" or (current is not None and current.status == "failed"):
                # deleted (or replaced), or failed by another worker (out of attempts), during
                # the commit: do not leave our latents behind, unless a new job of the same id
                # adopted them meanwhile (discard checks)
                await self.store.discard(vid, meta.generation)
            return  # else another run of this job owns it now (it adopts what we published)
        if self.metrics is not None:
            self.metrics.encodes.labels(status="ready").inc()
            self.metrics.encode_seconds.observe(seconds)
        log.info("encoded %d frames in %.2fs", meta.n_frames, seconds, extra={"video_id": vid})
        await run.settle()


async def _sleep_or_stop(stop: asyncio.Event, seconds: float) -> None:
    try:
        await asyncio.wait_for(stop.wait(), seconds)
    except TimeoutError:
        pass
