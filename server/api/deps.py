"""Dependencies injected into the routers: the app's services, the caller's tenant."""

from __future__ import annotations

from fastapi import Request

from fourrc.server.errors import Unavailable


def get_services(request: Request):
    return request.app.state.services


def get_query_service(request: Request):
    services = request.app.state.services
    if services.query is None:
        raise Unavailable(f"the server is starting ({services.init_state}); retry shortly", retry_after_s=2)
    return services.query


async def get_tenant(request: Request) -> str:
    """The caller's tenant ("" while the server runs open, without API keys)."""
    auth = request.app.state.services.auth
    return await auth.tenant_of(request) if auth is not None else ""
