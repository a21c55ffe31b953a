"""Operations: liveness, readiness, Prometheus metrics, model information."""

from __future__ import annotations

from fastapi import APIRouter, Depends
from fastapi.responses import JSONResponse, Response
from prometheus_client import CONTENT_TYPE_LATEST, generate_latest

from fourrc.server.api.deps import get_services
from fourrc.server.api.schemas import Health, ModelInfo, Readiness

router = APIRouter(tags=["operations"])


@router.get("/healthz", response_model=Health, summary="The process is alive")
async def healthz():
    return Health(status="ok")


@router.get("/readyz", response_model=Readiness, summary="Model, ONNX sessions and stores are ready",
            responses={503: {"model": Readiness, "description": "not ready; `checks` says why"}})
async def readyz(services=Depends(get_services)):
    checks = await services.readiness()
    ready = all(v == "ok" for v in checks.values())
    doc = Readiness(ready=ready, checks=checks, model=services.model_info,
                    mode="redis" if services.settings.uses_redis else "embedded")
    return JSONResponse(doc.model_dump(mode="json"), status_code=200 if ready else 503)


@router.get("/metrics", summary="Prometheus metrics", response_class=Response,
            responses={200: {"content": {"text/plain": {"schema": {"type": "string"}}}}})
async def metrics(services=Depends(get_services)):
    await services.refresh_shared_snapshot()
    return Response(generate_latest(services.metrics.registry), media_type=CONTENT_TYPE_LATEST)


@router.get("/model", response_model=ModelInfo, summary="The model this server answers with",
            responses={503: {"description": "the server is starting"}})
async def model(services=Depends(get_services)):
    if services.model_info is None:
        return JSONResponse({"error": "unavailable", "message": f"starting ({services.init_state})"},
                            status_code=503, headers={"Retry-After": "2"})
    return services.model_info
