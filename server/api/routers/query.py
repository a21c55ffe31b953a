"""``/query``: geometry of a frame and its motion to any target time, one pair or a batch."""

from __future__ import annotations

from dataclasses import dataclass

from fastapi import APIRouter, Depends, Query, Request

from fourrc.server.api.deps import QueryCaller, get_tenant, query_caller, reject_unknown_query
from fourrc.server.api.docs import errors, with_msgpack
from fourrc.server.api.schemas import BatchQuery, BatchResult, QueryResult
from fourrc.server.api.wire import array_response
from fourrc.server.errors import Unprocessable
from fourrc.server.query.fields import FIELDS_DOC, parse_fields
from fourrc.server.query.scale import SCALE_DOC, SCALE_TEXTS, parse_scale

router = APIRouter(tags=["query"], dependencies=[Depends(get_tenant), Depends(reject_unknown_query)])


def resolve_target(query, meta, source: int, target: int | None, target_time: float | None) -> int:
    if target is not None and target_time is not None:
        raise Unprocessable("give target or target_time, not both", code="invalid_target")
    if target_time is not None:
        return query.nearest_frame(meta, target_time)
    return source if target is None else query.frame_index(meta, target, "target")


@dataclass
class PairParams:
    """The query parameters of one (source, target) pair, shared by both GET routes."""

    source: int
    target: int | None
    target_time: float | None
    fields: str | None
    scale: str


async def pair_params(
    source: int = Query(ge=0, description="source frame index i"),
    target: int | None = Query(None, ge=0, description="target frame index (default: the source)"),
    target_time: float | None = Query(
        None, ge=0, le=1e7, description="target time in seconds, snapped to the nearest frame"
    ),
    fields: str | None = Query(None, description=FIELDS_DOC),
    # Read as text and checked by parse_scale, so that every value not served (0.3, "half",
    # true) is the one documented 422 invalid_scale, not a generic validation error.
    scale: str = Query("1", description=SCALE_DOC, json_schema_extra={"enum": list(SCALE_TEXTS)}),
) -> PairParams:
    # A coroutine, not the dataclass itself as the dependency: FastAPI runs a sync dependency in its
    # thread pool, a hop every query would pay.
    return PairParams(source, target, target_time, fields, scale)


async def _answer_pair(request: Request, video_id: str, p: PairParams, caller: QueryCaller):
    with caller.timer("query"):
        divisor = parse_scale(p.scale, text=True)
        query = caller.query
        meta = await caller.video(video_id)
        query.frame_index(meta, p.source, "source")
        tgt = resolve_target(query, meta, p.source, p.target, p.target_time)
        selected = parse_fields(p.fields, moving=tgt != p.source)
        (result,) = await query.query_pairs(meta, [(p.source, tgt)], selected, divisor)
        result.update(video_id=video_id, requested_time=p.target_time)
        return array_response(request, result)


@router.get(
    "/query",
    summary="Geometry of frame `source` and, when the target differs, its motion to the target time",
    responses={200: with_msgpack(QueryResult), **errors(401, 404, 409, 410, 422, 429, 503)},
)
async def get_query(
    request: Request,
    video_id: str = Query(description="id from POST /videos"),
    p: PairParams = Depends(pair_params),
    caller: QueryCaller = Depends(query_caller),
):
    return await _answer_pair(request, video_id, p, caller)


@router.get(
    "/videos/{video_id}/query",
    summary="GET /query with the video in the path",
    responses={200: with_msgpack(QueryResult), **errors(401, 404, 409, 410, 422, 429, 503)},
)
async def get_video_query(
    request: Request, video_id: str, p: PairParams = Depends(pair_params), caller: QueryCaller = Depends(query_caller)
):
    return await _answer_pair(request, video_id, p, caller)


@router.post(
    "/query",
    summary="A batch of (source, target) pairs, answered with batched head calls",
    responses={200: with_msgpack(BatchResult), **errors(400, 401, 404, 409, 410, 413, 415, 422, 429, 503)},
)
async def post_query(body: BatchQuery, request: Request, caller: QueryCaller = Depends(query_caller)):
    with caller.timer("batch"):
        divisor = parse_scale(body.scale)
        query = caller.query
        if len(body.pairs) > query.max_batch_pairs:
            raise Unprocessable(f"{len(body.pairs)} pairs; the limit is {query.max_batch_pairs}", code="too_many_pairs")
        meta = await caller.video(body.video_id)
        pairs, requested = [], []
        for p in body.pairs:
            query.frame_index(meta, p.source, "source")
            pairs.append((p.source, resolve_target(query, meta, p.source, p.target, p.target_time)))
            requested.append(p.target_time)
        # one field selection for the batch: explicit, or the defaults of a moving pair
        selected = parse_fields(body.fields, moving=any(s != t for s, t in pairs))
        results = await query.query_pairs(meta, pairs, selected, divisor)
        for r, req in zip(results, requested):
            r.update(video_id=body.video_id, requested_time=req)
        return array_response(request, {"video_id": body.video_id, "results": results})
