"""Operations: liveness and readiness (open to probes), Prometheus metrics, model information
and the server's limits (these need an API key when the server has keys)."""

from __future__ import annotations

from fastapi import APIRouter, Depends
from fastapi.responses import JSONResponse, RedirectResponse, Response
from prometheus_client import CONTENT_TYPE_LATEST, generate_latest

from fourrc.export.manifest import MIN_FRAME_SIDE
from fourrc.server.api.deps import get_services, get_tenant
from fourrc.server.api.docs import errors
from fourrc.server.api.schemas import Health, Limits, ModelInfo, Readiness
from fourrc.server.errors import Forbidden, Unavailable

# No reject_unknown_query here: these endpoints take no parameters, so there is no typo to catch,
# and probes and scrapers add their own (Prometheus' `params:`, cache-busting).
router = APIRouter(tags=["operations"])
authed = APIRouter(tags=["operations"], dependencies=[Depends(get_tenant)])


@router.get("/", include_in_schema=False)
async def root():
    """A person opening the server's address lands on its API documentation."""
    return RedirectResponse("/docs")


@router.get("/healthz", response_model=Health, summary="The process is alive")
async def healthz():
    return Health(status="ok")


@router.get(
    "/readyz",
    response_model=Readiness,
    summary="Model, ONNX sessions and stores are ready",
    responses={503: {"model": Readiness, "description": "not ready; `checks` says why"}},
)
async def readyz(services=Depends(get_services)):
    checks = await services.readiness()
    ready = all(v == "ok" for v in checks.values())
    doc = Readiness(
        ready=ready,
        checks=checks,
        model=services.model_info,
        mode="redis" if services.settings.uses_redis else "embedded",
    )
    return JSONResponse(doc.model_dump(mode="json"), status_code=200 if ready else 503)


@authed.get(
    "/metrics",
    summary="Prometheus metrics (deployment-wide figures: operators' tenants only)",
    response_class=Response,
    responses={200: {"content": {"text/plain": {"schema": {"type": "string"}}}}, **errors(401, 403)},
)
async def metrics(services=Depends(get_services), tenant: str = Depends(get_tenant)):
    allowed = services.settings.metrics_tenants
    if services.auth is not None and allowed and tenant not in {t.strip() for t in allowed.split(",")}:
        raise Forbidden("this key's tenant may not read /metrics (FOURRC_METRICS_TENANTS)")
    await services.refresh_shared_snapshot()
    return Response(generate_latest(services.metrics.registry), media_type=CONTENT_TYPE_LATEST)


@authed.get(
    "/model", response_model=ModelInfo, summary="The model this server answers with", responses=errors(401, 503)
)
async def model(services=Depends(get_services)):
    if services.model_info is None:
        raise Unavailable(f"starting ({services.init_state})", retry_after_s=2)
    return services.model_info


@authed.get("/limits", response_model=Limits, summary="The limits this server enforces", responses=errors(401))
async def limits(services=Depends(get_services)):
    s = services.settings
    return Limits(
        auth_required=services.auth is not None,
        max_upload_bytes=s.max_upload_bytes,
        max_request_bytes=s.max_request_bytes,
        max_duration_s=s.max_duration_s,
        max_source_frames=s.max_source_frames,
        max_source_pixels=s.max_source_pixels,
        max_frames=s.max_frames,
        default_max_frames=services.default_max_frames,
        max_resolution=s.max_resolution,
        min_frame_side=MIN_FRAME_SIDE,
        default_resolution=services.default_resolution,
        max_encodes_per_tenant=s.max_encodes_per_tenant,
        query_rate_per_s=s.query_rate_per_s,
        query_burst=s.query_burst,
        max_track_points=s.max_track_points,
        max_batch_pairs=s.max_batch_pairs,
    )
