"""``/videos/{id}/tracks`` and ``/videos/{id}/cameras``: trajectories of pixels and all cameras."""

from __future__ import annotations

import numpy as np
from fastapi import APIRouter, Depends, Request

from fourrc.server.api.deps import QueryCaller, get_tenant, query_caller, reject_unknown_query
from fourrc.server.api.docs import errors, with_msgpack
from fourrc.server.api.schemas import CamerasResult, TracksRequest, TracksResult
from fourrc.server.api.wire import array_response
from fourrc.server.errors import Unprocessable

router = APIRouter(tags=["tracks"], dependencies=[Depends(get_tenant), Depends(reject_unknown_query)])


@router.post(
    "/videos/{video_id}/tracks",
    summary="3D trajectories (world) of pixels of a source frame at the target frames",
    responses={200: with_msgpack(TracksResult), **errors(400, 401, 404, 409, 410, 413, 422, 429, 503)},
)
async def tracks(video_id: str, body: TracksRequest, request: Request, caller: QueryCaller = Depends(query_caller)):
    with caller.timer("tracks"):
        query = caller.query
        if len(body.points) > query.max_track_points:
            raise Unprocessable(f"{len(body.points)} points requested; the limit is {query.max_track_points}",
                                code="too_many_points")
        meta = await caller.video(video_id)
        query.frame_index(meta, body.source, "source")
        targets = list(range(meta.n_frames)) if body.targets is None else body.targets
        if len(targets) > meta.n_frames:
            raise Unprocessable(f"{len(targets)} targets; the video has {meta.n_frames} frames, so at most "
                                f"{meta.n_frames} targets", code="too_many_targets")
        for t in targets:
            query.frame_index(meta, t, "target")
        xy = np.asarray(body.points, dtype=np.float64).reshape(-1, 2)
        if body.coords == "source":  # decoded-video pixels -> processed-frame pixels (pixel centres)
            (H, W), (H0, W0) = meta.image_size, meta.source_size
            xy = (xy + 0.5) * np.array([W / W0, H / H0]) - 0.5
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
