"""``/videos/{id}/tracks``, ``/videos/{id}/cameras`` and ``/videos/{id}/frames/{i}``: trajectories
of pixels, all cameras, and the frames as the encoder saw them."""

from __future__ import annotations

import numpy as np
from fastapi import APIRouter, Depends, Query, Request
from fastapi.responses import Response

from fourrc.server.api.deps import QueryCaller, get_tenant, query_caller, reject_unknown_query
from fourrc.server.api.docs import errors, with_msgpack
from fourrc.server.api.schemas import CamerasResult, TracksRequest, TracksResult
from fourrc.server.api.wire import array_response
from fourrc.server.errors import Unprocessable
from fourrc.server.store.frame_images import to_jpeg


def source_to_processed(xy: np.ndarray, source_size: tuple[int, int], image_size: tuple[int, int]) -> np.ndarray:
    """Pixels (K, 2) of the decoded video (``source_size`` (H0, W0)) -> pixels of the processed
    frames (``image_size`` (H, W)), pixel centre to pixel centre.  Any pixel of the source frame is
    valid (422 outside it); the edge rows and columns map up to half a processed pixel outside the
    outermost processed pixel centres, and are clamped onto them (the nearest point the heads
    decoded)."""
    (H0, W0), (H, W) = source_size, image_size
    if xy.size and (xy.min() < 0 or (xy[:, 0] > W0 - 1).any() or (xy[:, 1] > H0 - 1).any()):
        raise Unprocessable(
            f"points must lie inside the source frame: 0 <= x <= {W0 - 1}, 0 <= y <= {H0 - 1}",
            code="point_out_of_range",
        )
    out = (xy + 0.5) * np.array([W / W0, H / H0]) - 0.5
    return np.clip(out, 0.0, np.array([W - 1, H - 1], dtype=np.float64))


router = APIRouter(tags=["tracks"], dependencies=[Depends(get_tenant), Depends(reject_unknown_query)])


@router.post(
    "/videos/{video_id}/tracks",
    summary="3D trajectories (world) of pixels of a source frame at the target frames",
    responses={200: with_msgpack(TracksResult), **errors(400, 401, 404, 409, 410, 413, 415, 422, 429, 503)},
)
async def tracks(video_id: str, body: TracksRequest, request: Request, caller: QueryCaller = Depends(query_caller)):
    with caller.timer("tracks"):
        query = caller.query
        if len(body.points) > query.max_track_points:
            raise Unprocessable(
                f"{len(body.points)} points requested; the limit is {query.max_track_points}", code="too_many_points"
            )
        meta = await caller.video(video_id)
        query.frame_index(meta, body.source, "source")
        targets = list(range(meta.n_frames)) if body.targets is None else body.targets
        if len(targets) > meta.n_frames:
            raise Unprocessable(
                f"{len(targets)} targets; the video has {meta.n_frames} frames, so at most {meta.n_frames} targets",
                code="too_many_targets",
            )
        for t in targets:
            query.frame_index(meta, t, "target")
        xy = np.asarray(body.points, dtype=np.float64).reshape(-1, 2)
        if body.coords == "source":
            xy = source_to_processed(xy, tuple(meta.source_size), tuple(meta.image_size))
        result = await query.tracks(meta, body.source, xy, targets)
        result["video_id"] = video_id
        return array_response(request, result)


@router.get(
    "/videos/{video_id}/cameras",
    summary="Every frame's extrinsics (world-to-camera) and intrinsics",
    responses={200: with_msgpack(CamerasResult), **errors(401, 404, 409, 410, 429, 503)},
)
async def cameras(video_id: str, request: Request, caller: QueryCaller = Depends(query_caller)):
    with caller.timer("cameras"):
        meta = await caller.video(video_id)
        result = await caller.query.cameras(meta)
        result.update(video_id=video_id, image_size=list(meta.image_size))
        return array_response(request, result)


@router.get(
    "/videos/{video_id}/frames/{index}",
    summary="Frame `index` as the encoder saw it (processed size, exact pixels), PNG or JPEG",
    response_class=Response,
    responses={
        200: {
            "content": {"image/png": {}, "image/jpeg": {}},
            "description": "the (H, W) = image_size frame; PNG is lossless (the pixels the model saw)",
        },
        **errors(401, 404, 409, 410, 422, 429, 503),
    },
)
async def frame(
    video_id: str,
    index: int,
    format: str = Query("png", pattern="^(png|jpeg)$", description="png (lossless) or jpeg"),
    quality: int = Query(90, ge=1, le=100, description="JPEG quality"),
    caller: QueryCaller = Depends(query_caller),
):
    with caller.timer("frames"):
        meta = await caller.video(video_id)
        if format == "png":
            return Response(await caller.query.frame_png(meta, index), media_type="image/png")
        rgb = await caller.query.frame_rgb(meta, index)
        return Response(to_jpeg(rgb, quality), media_type="image/jpeg")
