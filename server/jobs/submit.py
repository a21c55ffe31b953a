"""Turning an accepted upload into a job: the dedupe policy, the file's name, the record with its
queue message, and the hand-over of the file to the worker."""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from pathlib import Path

from fourrc.server.errors import Unavailable
from fourrc.server.ingest.decode import Sampling
from fourrc.server.ingest.upload import ReceivedUpload
from fourrc.server.jobs.queue import JobQueue
from fourrc.server.jobs.records import ACTIVE, JobRecord, JobStore, TooManyActive
from fourrc.server.limits import too_many_encodes
from fourrc.server.store import LatentStore, StoreUnavailable

log = logging.getLogger("fourrc.api")


@dataclass
class Submitted:
    record: JobRecord
    accepted: bool  # a new job (202); False: this exact upload is encoded or encoding already (200)


class JobSubmitter:
    def __init__(self, jobs: JobStore, queue: JobQueue, store: LatentStore, settings, metrics):
        self.jobs = jobs
        self.queue = queue
        self.store = store
        self.settings = settings
        self.metrics = metrics

    async def submit(
        self, upload: ReceivedUpload, video_id: str, sampling: Sampling, resolution: int, model, tenant: str
    ) -> Submitted:
        """Queue a job for ``upload`` as video ``video_id`` (a storage id) of model ``model``,
        unless the same video is queued, encoding or cached already.  The upload's file belongs
        to the job once it is accepted, and is removed otherwise; when the outcome is unknown
        (the store's reply was lost) it stays, for the record that may point at it (the orphan
        sweep removes it if none does)."""
        keep_file = False
        try:
            existing = await self.jobs.get(video_id)
            answer = await self._answer(existing)
            if answer is not None:
                return answer
            generation = await self.jobs.new_generation()
            path = upload.path.with_name(f"{video_id}-{generation}.video")
            upload.path.rename(path)
            upload.path = path
            record = self._record(upload, video_id, generation, sampling, resolution, model, tenant)
            try:
                created = await self._create(record, replace=existing.generation if existing else None)
            except StoreUnavailable:
                keep_file = True
                raise
            if not created:  # another request for the same video won the race
                return await self._winner(video_id)
            keep_file = True  # the worker owns the file now
            self.metrics.uploads.labels(outcome="accepted").inc()
            log.info("upload accepted (%d bytes)", record.upload_bytes, extra={"video_id": video_id})
            return Submitted(record, accepted=True)
        finally:
            if not keep_file:
                upload.discard()

    async def _answer(self, existing: JobRecord | None) -> Submitted | None:
        """The answer to an upload of a video queued, encoding or cached already; None: encode it
        (``existing``, the video's record if any, is replaced)."""
        if existing is None:
            return None
        video_id = existing.video_id
        if existing.status == "queued" and not Path(existing.upload_path).exists():
            # a job whose upload file is gone (removed from the upload folder, or a folder the
            # replicas do not share) can never run: this upload replaces it
            log.warning("replacing a queued job without its upload file", extra={"video_id": video_id})
            return None
        if existing.status in ACTIVE:
            self.metrics.uploads.labels(outcome="duplicate").inc()
            return Submitted(existing, accepted=False)
        if existing.status == "ready" and await self.store.get_meta(video_id) is not None:
            self.metrics.uploads.labels(outcome="cached").inc()
            return Submitted(existing, accepted=False)
        return None

    def _record(self, upload, video_id, generation, sampling, resolution, model, tenant) -> JobRecord:
        now = time.time()
        return JobRecord(
            video_id=video_id,
            generation=generation,
            upload_path=str(upload.path),
            upload_bytes=upload.nbytes,
            content_sha256=upload.sha256,
            sampling=sampling.to_dict(),
            resolution=resolution,
            model_hash=model.hash,
            preset=model.preset,
            tenant=tenant,
            created_at=now,
            updated_at=now,
        )

    async def _create(self, record: JobRecord, replace: str | None) -> bool:
        """The record and its queue message, together."""
        settings = self.settings
        try:
            return await self.jobs.create(
                record,
                replace_generation=replace,
                index_ttl_s=settings.video_ttl_s + settings.record_keep_s,
                max_active=settings.max_encodes_per_tenant,
                queue=self.queue,
            )
        except TooManyActive:
            self.metrics.uploads.labels(outcome="limited").inc()
            raise too_many_encodes(settings.max_encodes_per_tenant) from None

    async def _winner(self, video_id: str) -> Submitted:
        current = await self.jobs.get(video_id)
        self.metrics.uploads.labels(outcome="duplicate").inc()
        if current is None:
            raise Unavailable("concurrent upload of the same video; retry", retry_after_s=1)
        return Submitted(current, accepted=False)
