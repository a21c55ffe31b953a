"""Dependencies injected into the routers: the app's services, the caller's tenant."""

from __future__ import annotations

from dataclasses import dataclass

from fastapi import Depends, Request
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from fourrc.server.errors import NotFound, Unavailable, Unprocessable, unknown_video
from fourrc.server.ingest.identity import is_public_id, storage_id
from fourrc.server.jobs.submit import JobSubmitter

# Documents the scheme in OpenAPI; the check itself is services.auth (no key configured = open).
bearer = HTTPBearer(
    auto_error=False,
    description="an API key (`fourrc keys new TENANT`); required when the "
    "server has FOURRC_API_KEYS or FOURRC_API_KEYS_FILE",
)


# Dependencies are coroutines even where they do not await: FastAPI runs a plain function in its
# thread pool, a hop per request.
async def get_services(request: Request):
    return request.app.state.services


async def get_submitter(request: Request) -> JobSubmitter:
    services = request.app.state.services
    return JobSubmitter(services.jobs, services.queue, services.store, services.settings, services.metrics)


def get_query_service(request: Request):
    services = request.app.state.services
    if services.query is None:
        raise Unavailable(f"the server is starting ({services.init_state}); retry shortly", retry_after_s=2)
    return services.query


def _dependant_query_names(dependant) -> set[str]:
    names = {p.alias for p in dependant.query_params}
    for sub in dependant.dependencies:
        names |= _dependant_query_names(sub)
    return names


def _query_names(route) -> frozenset[str]:
    names = getattr(route, "_fourrc_query_names", None)  # computed once per route, kept on it
    if names is None:
        names = frozenset(_dependant_query_names(route.dependant))
        route._fourrc_query_names = names
    return names


async def reject_unknown_query(request: Request) -> None:
    """422 for a query parameter the route does not have (a typo such as `max_frame=8` must not
    be silently ignored)."""
    route = request.scope.get("route")
    if route is None or not request.query_params:
        return
    unknown = sorted(set(request.query_params.keys()) - _query_names(route))
    if unknown:
        shown = ", ".join(repr(n[:40]) for n in unknown[:5])
        raise Unprocessable(
            f"unknown query parameter(s) {shown}; this endpoint takes "
            f"{', '.join(sorted(_query_names(route))) or 'none'}",
            code="unknown_parameter",
        )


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


@dataclass
class QueryCaller:
    """What a query endpoint works with: the services, the query service, the caller's tenant
    (already charged one token of its query rate)."""

    services: object
    query: object
    tenant: str

    async def video(self, video_id: str):
        """The caller's committed video ``video_id`` (public id), looked up in its namespace."""
        key = video_key(video_id, self.tenant)
        meta = await self.query.meta(key)
        if meta.tenant != self.tenant:  # cannot happen with scoped keys; kept as a second lock
            raise unknown_video(key)
        return meta

    def timer(self, endpoint: str):
        return self.services.metrics.query_timer(endpoint)


async def query_caller(request: Request, tenant: str = Depends(get_tenant)) -> QueryCaller:
    services = request.app.state.services
    query = get_query_service(request)
    await services.limits.before_query(tenant)
    return QueryCaller(services, query, tenant)
