"""``GET /videos/{id}/export?format=``: the whole video in another tool's format, built by the same
writers as the SDK's ``Video.export`` (``fourrc.client.exports``) from the same answers.

``format=rrd`` needs rerun-sdk on the server (the ``rerun`` extra): without it the answer is 501
``export_unavailable``."""

from __future__ import annotations

import asyncio
import io
import tempfile
import zipfile
from pathlib import Path

import numpy as np
from fastapi import APIRouter, Depends, Query
from fastapi.responses import Response

from fourrc.client.exports import (
    FOLDER_FORMATS,
    FORMATS,
    ExportUnavailable,
    InvalidExport,
    check_export,
    plan_export,
    write_export,
)
from fourrc.client.types import Cameras, QueryResult, Tracks
from fourrc.server.api.deps import QueryCaller, get_tenant, query_caller, reject_unknown_query
from fourrc.server.api.docs import errors
from fourrc.server.errors import NotImplementedHere, Unprocessable
from fourrc.server.query.fields import parse_fields

router = APIRouter(tags=["exports"], dependencies=[Depends(get_tenant), Depends(reject_unknown_query)])

MEDIA = {
    "glb": "model/gltf-binary",
    "ply": "application/octet-stream",
    "colmap": "application/zip",
    "nerfstudio": "application/zip",
    "rrd": "application/vnd.rerun.rrd",
}
SUFFIX = {"glb": ".glb", "ply": ".ply", "colmap": ".zip", "nerfstudio": ".zip", "rrd": ".rrd"}


def _build(
    fmt: str,
    results: list[dict],
    cams: dict,
    images: list[bytes],
    tracks: dict | None,
    stride: int,
    min_confidence: float | None,
) -> bytes:
    with tempfile.TemporaryDirectory(prefix="fourrc-export-") as tmp:
        out = write_export(
            fmt,
            Path(tmp) / ("export" if fmt in FOLDER_FORMATS else f"export{SUFFIX[fmt]}"),
            [QueryResult.from_dict(r) for r in results],
            Cameras.from_dict(cams),
            images,
            stride,
            min_confidence,
            Tracks.from_dict(tracks) if tracks is not None else None,
        )
        if out.is_file():
            return out.read_bytes()
        buf = io.BytesIO()  # a folder (COLMAP model, nerfstudio dataset): one zip
        with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
            for f in sorted(out.rglob("*")):
                if f.is_file():
                    z.write(f, f.relative_to(out).as_posix())
        return buf.getvalue()


@router.get(
    "/videos/{video_id}/export",
    summary="The video's coloured points and cameras as GLB, PLY, a COLMAP text model, a nerfstudio dataset "
    "or a Rerun recording",
    response_class=Response,
    responses={
        200: {
            "content": {m: {} for m in sorted(set(MEDIA.values()))},
            "description": "glb / ply / rrd: the file; colmap / nerfstudio: a zip of the folder (with images/)",
        },
        **errors(401, 404, 409, 410, 422, 429, 501, 503),
    },
)
async def export(
    video_id: str,
    format: str = Query("glb", pattern="^(" + "|".join(FORMATS) + ")$", description=", ".join(FORMATS)),
    target: int | None = Query(
        None,
        ge=0,
        description="every frame's points at this frame's time (default: each its own; "
        "not with rrd, whose frames are each at their own time: 422 invalid_export)",
    ),
    stride: int = Query(1, ge=1, le=64, description="keep every stride-th pixel of each point map"),
    min_confidence: float | None = Query(None, ge=0, description="drop points of lower confidence"),
    caller: QueryCaller = Depends(query_caller),
):
    with caller.timer("export"):
        query = caller.query
        try:  # what this server cannot make, before the video is read
            check_export(format, target)
        except InvalidExport as exc:
            raise Unprocessable(str(exc), code="invalid_export") from None
        except ExportUnavailable as exc:
            raise NotImplementedHere(f"{exc} (on the server)", code="export_unavailable") from None
        meta = await caller.video(video_id)
        plan = plan_export(format, meta.n_frames, tuple(meta.image_size), target)
        if target is not None:
            query.frame_index(meta, target, "target")
        results = await query.query_pairs(meta, plan.pairs, parse_fields(plan.fields, True))
        cams = await query.cameras(meta)
        cams.update(video_id=video_id, image_size=list(meta.image_size))
        images = [await query.frame_png(meta, i) for i in range(meta.n_frames)] if plan.images else []
        tracks = None
        if plan.track_xy is not None:
            tracks = await query.tracks(meta, 0, plan.track_xy.astype(np.float64), list(range(meta.n_frames)))
            tracks["video_id"] = video_id
        body = await asyncio.to_thread(_build, format, results, cams, images, tracks, stride, min_confidence)
        name = f"{video_id}{SUFFIX[format]}"
        return Response(
            body, media_type=MEDIA[format], headers={"Content-Disposition": f'attachment; filename="{name}"'}
        )
