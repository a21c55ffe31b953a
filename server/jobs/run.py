"""A worker's lease on one run of a job.

Two workers can hold the same delivery: one that stalled, and one that reclaimed the delivery
after it idled (:mod:`~fourrc.server.jobs.queue`).  Each claim takes the next run number by
compare-and-set on the record's ``runs``, so only one of them owns each run, and every later
write of a run applies only while the record is still active and still at that run.  That rule
lives here, in :class:`Run`; the worker asks the lease and never writes the record itself.

Outcomes of :meth:`Run.owner`:

- ``"mine"``: the run still owns the job;
- ``"gone"``: the job was deleted or replaced by a new upload (its delivery is acknowledged);
- ``"other"``: another run took the job over or finished it; the job and its delivery are that
  run's.
"""

from __future__ import annotations

import contextlib
import uuid
from pathlib import Path
from typing import Any, Literal

from fourrc.server.jobs.generation import run_generation
from fourrc.server.jobs.queue import Delivery, JobQueue
from fourrc.server.jobs.records import ACTIVE, JobRecord, JobStore

Owner = Literal["mine", "gone", "other"]


class Run:
    """Run ``number`` of the job of ``delivery``, as claimed by this worker.

    ``number`` None is the lease of a worker that has not claimed a run: it may still fail the
    job (out of attempts) while the job is active, whatever run it is at."""

    def __init__(self, jobs: JobStore, queue: JobQueue, delivery: Delivery, record: JobRecord, number: int | None):
        self.jobs = jobs
        self.queue = queue
        self.delivery = delivery
        self.record = record
        self.number = number

    @property
    def video_id(self) -> str:
        return self.record.video_id

    @property
    def generation(self) -> str:
        """The latent generation a claimed run writes."""
        return run_generation(self.record.generation, self.number)

    @classmethod
    async def claim(
        cls, jobs: JobStore, queue: JobQueue, delivery: Delivery, record: JobRecord, max_attempts: int
    ) -> Run | None:
        """Claim run ``record.runs + 1``; None when another worker claimed it first (or the job
        is gone).  The token tells a claim whose reply was lost (the retried compare-and-set
        fails) from one another worker won."""
        number, token = record.runs + 1, uuid.uuid4().hex
        claimed = await jobs.update(
            record.video_id,
            record.generation,
            status="encoding",
            stage="decoding",
            progress=0.0,
            attempts=min(record.attempts + 1, max_attempts),
            runs=number,
            claim=token,
            only_active=True,
            expect={"runs": record.runs},
        )
        if claimed is None:
            if await cls(jobs, queue, delivery, record, number).owner() != "mine":
                return None
            claimed = await jobs.get(record.video_id)
            if claimed is None or claimed.claim != token:
                return None
        return cls(jobs, queue, delivery, claimed, number)

    async def owner(self) -> Owner:
        """Who owns the job now (see the module's docstring); acknowledges a job that is gone."""
        return (await self._read_owner())[0]

    async def _read_owner(self) -> tuple[Owner, JobRecord | None]:
        """:meth:`owner`, with the record it read."""
        current = await self.jobs.get(self.video_id)
        if current is None or current.generation != self.record.generation:
            await self.queue.ack(self.delivery)
            return "gone", current
        number = self.record.runs if self.number is None else self.number
        return ("mine" if current.status in ACTIVE and current.runs == number else "other"), current

    async def owns(self) -> bool:
        return await self.owner() == "mine"

    async def update(self, ttl_s: int | None = None, **fields: Any) -> JobRecord | None:
        """Write ``fields`` while this run owns the job: never onto a record another run
        finished, nor over the stage of a run that took the job over.  The new record, or None."""
        expect = None if self.number is None else {"runs": self.number}
        return await self.jobs.update(
            self.video_id, self.record.generation, ttl_s, only_active=True, expect=expect, **fields
        )

    async def report(self, stage: str, progress: float) -> None:
        await self.update(stage=stage, progress=round(progress, 4))

    async def requeue(self, **fields: Any) -> bool:
        """Queue the job again for another run (a transient failure)."""
        if await self.update(status="queued", stage="queued", **fields) is None:
            return False
        await self.queue.requeue(self.delivery)
        return True

    async def hand_back(self) -> None:
        """Give the job back at shutdown, not counted as a failed attempt: our shutdown
        interrupted it.  Its runs count stays, so the next run writes a generation of its own.
        Nothing to hand back when the job is gone, finished, or another run's."""
        owner, current = await self._read_owner()
        if owner == "mine":
            await self.requeue(attempts=max(current.attempts - 1, 0))

    async def fail(self, message: str, code: str, ttl_s: int) -> bool:
        """End the job ``failed``; False (and nothing written) when this run does not own it."""
        done = await self.update(ttl_s, status="failed", stage="failed", error=message, error_code=code)
        if done is None:
            await self.owner()  # acknowledges a job that is gone
            return False
        return True

    async def finish(self, ttl_s: int, **fields: Any) -> bool:
        """End the job ``ready`` with ``fields``; False when this run no longer owns it."""
        done = await self.update(
            ttl_s, status="ready", stage="done", progress=1.0, error=None, error_code=None, **fields
        )
        return done is not None

    async def settle(self) -> None:
        """The job is done (ready or failed): acknowledge its delivery and remove its upload.  The
        delivery is settled first, so nothing after it (a file that will not go) fails the job."""
        await self.queue.ack(self.delivery)
        with contextlib.suppress(OSError):
            Path(self.record.upload_path).unlink(missing_ok=True)
