"""Dependencies injected into the routers: the app's services, the caller's tenant."""

from __future__ import annotations

from fastapi import Depends, Request
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from fourrc.server.errors import NotFound, Unavailable
from fourrc.server.ingest.identity import is_public_id, storage_id

# Documents the scheme in OpenAPI; the check itself is services.auth (no key configured = open).
bearer = HTTPBearer(auto_error=False, description="an API key (`fourrc keys new TENANT`); required when the "
                    "server has FOURRC_API_KEYS or FOURRC_API_KEYS_FILE")


def get_services(request: Request):
    return request.app.state.services


def get_query_service(request: Request):
    services = request.app.state.services
    if services.query is None:
        raise Unavailable(f"the server is starting ({services.init_state}); retry shortly", retry_after_s=2)
    return services.query


async def get_tenant(request: Request, _: HTTPAuthorizationCredentials | None = Depends(bearer)) -> str:
    """The caller's tenant ("" while the server runs open, without API keys); 401 without a valid key."""
    auth = request.app.state.services.auth
    return await auth.tenant_of(request) if auth is not None else ""


def video_key(video_id: str, tenant: str) -> str:
    """The storage id of the caller's video ``video_id``; 404 for an id that cannot exist."""
    if not is_public_id(video_id):
        shown = video_id[:80]
        raise NotFound(f"no video with id {shown}", video_id=shown)
    return storage_id(video_id, tenant)
