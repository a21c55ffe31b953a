"""``/videos``: upload, list, status, progress events, delete.

Every video belongs to the caller's tenant: its id is salted per tenant, and every lookup is
made in the caller's own namespace (:func:`~fourrc.server.api.deps.video_key`), so another
tenant's video is exactly as absent as one that never existed."""

from __future__ import annotations

import asyncio
import json
import logging
import time
from pathlib import Path

from fastapi import APIRouter, Depends, Query, Request, Response
from fastapi import Path as PathParam
from fastapi.responses import JSONResponse, StreamingResponse

from fourrc.export.manifest import MIN_FRAME_SIDE
from fourrc.model.preprocess import processed_size
from fourrc.server.api.deps import get_services, get_submitter, get_tenant, reject_unknown_query, video_key
from fourrc.server.api.docs import errors
from fourrc.server.api.schemas import ModelInfo, VideoList, VideoStatus
from fourrc.server.errors import Unavailable, Unprocessable, unknown_video, video_gone
from fourrc.server.ingest.decode import Sampling, UndecodableVideo, probe
from fourrc.server.ingest.identity import public_id, storage_id
from fourrc.server.ingest.identity import video_id as derive_video_id
from fourrc.server.ingest.upload import ReceivedUpload, receive_upload
from fourrc.server.jobs.records import ACTIVE, JobRecord
from fourrc.server.jobs.submit import JobSubmitter
from fourrc.server.store import StoreUnavailable

router = APIRouter(tags=["videos"], dependencies=[Depends(get_tenant), Depends(reject_unknown_query)])

# Any other string is simply an unknown id (404), like an id of another tenant.
VideoId = PathParam(description="id from POST /videos (32 hex digits)")
log = logging.getLogger("fourrc.api")

UPLOAD_BODY = {
    "requestBody": {
        "required": True,
        "description": "the video file as the body, or multipart/form-data with a 'file' part",
        "content": {
            "video/*": {"schema": {"type": "string", "format": "binary"}},
            "application/octet-stream": {"schema": {"type": "string", "format": "binary"}},
            "multipart/form-data": {
                "schema": {
                    "type": "object",
                    "properties": {"file": {"type": "string", "format": "binary"}},
                    "required": ["file"],
                }
            },
        },
    }
}


# One server-sent event (OpenAPI < 3.2: the schema of a text/event-stream describes each event).
SSE_EVENT = {
    "type": "object",
    "properties": {
        "event": {"type": "string", "enum": ["status", "deleted"]},
        "data": {
            "type": "string",
            "contentMediaType": "application/json",
            "description": "a VideoStatus document (status), {} (deleted)",
        },
    },
    "required": ["event", "data"],
}


def status_of(record: JobRecord, services) -> VideoStatus:
    info = services.model_info  # None while this replica is still loading the model
    # "expired" is derived, never stored: the record outlives its latents by FOURRC_RECORD_KEEP_S
    # so that its id answers 410, and a listing should not call such a video ready.
    status = record.status
    if status == "ready" and record.expires_at is not None and record.expires_at <= time.time():
        status = "expired"
    return VideoStatus(
        id=public_id(record.video_id),
        status=status,
        stage=record.stage,
        progress=record.progress,
        error=record.error,
        error_code=record.error_code,
        attempts=record.attempts,
        frame_count=record.frame_count,
        timestamps=record.timestamps,
        image_size=record.image_size,
        patch_grid=record.patch_grid,
        source_size=record.source_size,
        sampling=record.sampling,
        resolution=record.resolution,
        preprocessing=(
            info.preprocessing.model_copy(update={"resolution": record.resolution})
            if info is not None and info.preprocessing is not None and info.hash == record.model_hash
            else None
        ),
        model=ModelInfo(
            hash=record.model_hash,
            preset=record.preset,
            trained=info.trained if info else True,
            motion=info.motion if info else True,
        ),
        upload_bytes=record.upload_bytes,
        created_at=record.created_at,
        updated_at=record.updated_at,
        expires_at=record.expires_at,
        encode_seconds=record.encode_seconds,
    )


def _status_response(record: JobRecord, services, status_code: int) -> JSONResponse:
    return JSONResponse(
        status_of(record, services).model_dump(mode="json"),
        status_code=status_code,
        headers={"Location": f"/videos/{public_id(record.video_id)}"},
    )


@router.post(
    "/videos",
    status_code=202,
    summary="Upload a video; it is encoded once and cached",
    response_model=VideoStatus,
    responses={
        200: {"model": VideoStatus, "description": "this exact upload is already encoded (or encoding)"},
        **errors(400, 401, 413, 415, 422, 429, 503),
    },
    openapi_extra=UPLOAD_BODY,
    description="Limits (see GET /limits): 413 too_large above FOURRC_MAX_UPLOAD_BYTES; 422 "
    "too_many_frames, resolution_too_large, video_too_long (duration or frame count), frame_too_large "
    "(pixels per frame), undecodable_video; 429 too_many_encodes when the tenant already has "
    "FOURRC_MAX_ENCODES_PER_TENANT videos queued or encoding.",
)
async def upload_video(
    request: Request,
    max_frames: int | None = Query(None, ge=1, description="frames to sample (default: FOURRC_DEFAULT_MAX_FRAMES)"),
    stride: int | None = Query(None, ge=1, description="keep every stride-th frame (instead of uniform sampling)"),
    fps: float | None = Query(None, gt=0, le=1000, description="sample at this rate, by real timestamps"),
    start: float = Query(0.0, ge=0, le=1e7, description="first second to sample"),
    end: float | None = Query(None, gt=0, le=1e7, description="last second to sample"),
    resolution: int | None = Query(None, ge=28, description="long side of the processed frames, pixels"),
    services=Depends(get_services),
    submitter: JobSubmitter = Depends(get_submitter),
    tenant: str = Depends(get_tenant),
):
    settings = services.settings
    if services.model_info is None:
        raise Unavailable(f"the server is starting ({services.init_state}); retry shortly", retry_after_s=2)
    max_frames = max_frames or min(services.default_max_frames, settings.max_frames)
    if max_frames > settings.max_frames:
        raise Unprocessable(
            f"max_frames {max_frames} exceeds the limit of {settings.max_frames}", code="too_many_frames"
        )
    resolution = resolution or services.default_resolution
    if resolution > settings.max_resolution:
        raise Unprocessable(
            f"resolution {resolution} exceeds the limit of {settings.max_resolution}", code="resolution_too_large"
        )
    sampling = Sampling(max_frames=max_frames, stride=stride, fps=fps, start=start, end=end)
    upload = await receive_upload(request, settings.upload_dir, settings.max_upload_bytes)
    try:
        vid = await _video_id_of(upload, sampling, resolution, services, tenant)
    except BaseException:
        upload.discard()
        raise
    submitted = await submitter.submit(upload, vid, sampling, resolution, services.model_info, tenant)
    return _status_response(submitted.record, services, 202 if submitted.accepted else 200)


async def _video_id_of(upload: ReceivedUpload, sampling: Sampling, resolution: int, services, tenant: str) -> str:
    """The storage id of the upload's video: 422 unless it decodes within the limits and its
    processed frames are large enough for the heads."""
    settings = services.settings
    try:
        found = await asyncio.to_thread(
            probe, upload.path, settings.max_source_frames, settings.max_duration_s, settings.max_source_pixels
        )
    except UndecodableVideo:
        services.metrics.uploads.labels(outcome="undecodable").inc()
        raise
    check_processed_size(found.height, found.width, resolution, services.preprocessing.resize)
    pid = derive_video_id(
        upload.sha256,
        services.model_info.hash,
        {"sampling": sampling.to_dict(), "resolution": resolution},
        tenant_salt=services.tenant_salt(tenant),
    )
    return storage_id(pid, tenant)


def check_processed_size(height: int, width: int, resolution: int, resize: str = "round") -> None:
    """422 when the processed frames (long side = resolution, sides rounded or cropped to multiples
    of 14) would be too small for the heads, e.g. a very elongated video at a low resolution."""
    H, W = processed_size(height, width, resolution, resize)
    if min(H, W) < MIN_FRAME_SIDE:
        raise Unprocessable(
            f"a {width}x{height} video at resolution {resolution} gives {W}x{H} processed frames; both sides "
            f"must be at least {MIN_FRAME_SIDE} px: ask for a larger resolution",
            code="resolution_too_small",
        )


async def _record(services, video_id: str, tenant: str) -> JobRecord:
    """The caller's record of ``video_id`` (a storage id), or the one 404 for every other case."""
    record = await services.jobs.get(video_id)
    if record is None or record.tenant != tenant:
        raise unknown_video(video_id)
    return record


@router.get(
    "/videos", response_model=VideoList, summary="The caller's videos, newest first", responses=errors(401, 422, 503)
)
async def list_videos(
    limit: int = Query(100, ge=1, le=1000, description="videos per page"),
    offset: int = Query(0, ge=0, le=1_000_000, description="videos to skip"),
    services=Depends(get_services),
    tenant: str = Depends(get_tenant),
):
    records, total = await services.jobs.list_videos(tenant, limit, offset)
    videos = [status_of(r, services) for r in records if r.tenant == tenant]
    return VideoList(videos=videos, total=total, limit=limit, offset=offset)


@router.get(
    "/videos/{video_id}", response_model=VideoStatus, summary="Status of a video", responses=errors(401, 404, 410, 503)
)
async def get_video(video_id: str = VideoId, services=Depends(get_services), tenant: str = Depends(get_tenant)):
    key = video_key(video_id, tenant)
    record = await _record(services, key, tenant)
    status = status_of(record, services)
    if status.status == "expired" or (record.status == "ready" and await services.store.get_meta(key) is None):
        raise video_gone(key)
    return status


@router.delete(
    "/videos/{video_id}",
    status_code=204,
    summary="Delete a video and its cached latents",
    responses=errors(401, 404, 503),
)
async def delete_video(video_id: str = VideoId, services=Depends(get_services), tenant: str = Depends(get_tenant)):
    key = video_key(video_id, tenant)
    record = await _record(services, key, tenant)
    # only the record read: an upload of the same file that replaced it meanwhile stands (this
    # DELETE came first)
    await services.jobs.delete(key, record.generation)
    # this job's latents (its runs', or a video it adopted) and an earlier job's (a record lost, a
    # stale run's late publish): only a new upload of the same file, accepted since the record
    # went, may have adopted or written the video meanwhile
    await services.store.discard(key, record.generation, or_earlier=True)
    services.hot_cache.drop_video(key)
    if record.status in ACTIVE:
        Path(record.upload_path).unlink(missing_ok=True)
    return Response(status_code=204)


@router.get(
    "/videos/{video_id}/events",
    summary="Progress as server-sent events until ready or failed",
    responses={
        200: {
            "content": {"text/event-stream": {"schema": SSE_EVENT}},
            "description": "`event: status` messages whose data is a VideoStatus JSON; a last "
            "`event: deleted` if the video is deleted meanwhile",
        },
        **errors(401, 404, 503),
    },
)
async def video_events(
    request: Request, video_id: str = VideoId, services=Depends(get_services), tenant: str = Depends(get_tenant)
):
    video_id = video_key(video_id, tenant)
    record = await _record(services, video_id, tenant)  # 404 before the stream starts

    async def stream():
        last, last_sent = None, time.monotonic()
        current = record
        while True:
            doc = status_of(current, services).model_dump(mode="json")
            body = json.dumps(doc, separators=(",", ":"))
            if body != last:
                yield f"event: status\ndata: {body}\n\n"
                last, last_sent = body, time.monotonic()
                if current.status in ("ready", "failed"):
                    return
            elif time.monotonic() - last_sent > 15:
                yield ": keep-alive\n\n"
                last_sent = time.monotonic()
            if await request.is_disconnected():
                return
            await asyncio.sleep(services.events_poll_s)
            try:
                current = await services.jobs.get(video_id)
            except StoreUnavailable:
                continue
            if current is None:
                yield "event: deleted\ndata: {}\n\n"
                return

    return StreamingResponse(
        stream(), media_type="text/event-stream", headers={"Cache-Control": "no-cache", "X-Accel-Buffering": "no"}
    )
