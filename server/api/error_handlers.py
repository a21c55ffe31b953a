"""Every error leaves as JSON ``{"error": code, "message": text}`` with its status; a client
mistake is never a 500."""

from __future__ import annotations

import logging

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.responses import JSONResponse
from starlette.routing import Match

from fourrc.server.errors import APIError, BadRequest, Unavailable, UnsupportedMediaType
from fourrc.server.log import REQUEST_ID
from fourrc.server.store import StoreUnavailable

log = logging.getLogger("fourrc.api")

_HTTP_CODES = {
    404: "not_found",
    405: "method_not_allowed",
    406: "not_acceptable",
    413: "too_large",
    415: "unsupported_media_type",
    401: "unauthorized",
}


def error_response(body: dict, status: int, headers: dict | None = None) -> JSONResponse:
    """An error document, with the request's id (``X-Request-ID``) in it."""
    return JSONResponse({**body, "request_id": REQUEST_ID.get()}, status_code=status, headers=headers)


def _count(request: Request, status: int) -> None:
    metrics = getattr(request.app.state, "metrics", None)
    if metrics is not None:
        metrics.errors.labels(status=str(status)).inc()


def _allowed_methods(request: Request) -> list[str]:
    methods: set[str] = set()
    for route in request.app.router.routes:
        match, _ = route.matches({**request.scope, "method": "\0"})  # no method matches: PARTIAL = path
        if match == Match.PARTIAL and getattr(route, "methods", None):
            methods |= route.methods
    return sorted(methods)


def body_error(errors: list[dict]) -> APIError | None:
    """The 400 / 415 for a JSON body FastAPI could not read (it reports them as 422 validation
    errors): not JSON or not UTF-8 (400 malformed_body), absent (400 empty_body), or sent with a
    content type other than JSON, which FastAPI leaves unparsed (415).  None for a body that is
    JSON but invalid (422)."""
    for e in errors:
        loc = tuple(e.get("loc", ()))
        if e.get("type") == "json_invalid":
            reason = (e.get("ctx") or {}).get("error", "JSON decode error")
            return BadRequest(f"the body is not valid UTF-8 JSON: {reason}", code="malformed_body")
        if loc == ("body",) and e.get("type") == "missing":
            return BadRequest("this endpoint needs a JSON body", code="empty_body")
        if loc == ("body",) and isinstance(e.get("input"), (bytes, bytearray)):
            return UnsupportedMediaType("send the body as JSON (Content-Type: application/json)")
    return None


def install(app: FastAPI) -> None:
    @app.exception_handler(APIError)
    async def api_error(request: Request, exc: APIError):
        _count(request, exc.status)
        return error_response(exc.body(), exc.status, exc.headers)

    @app.exception_handler(StoreUnavailable)
    async def store_unavailable(request: Request, exc: StoreUnavailable):
        # the one place a store that cannot be reached becomes a 503: code below the routers raises it as is
        return await api_error(request, Unavailable(str(exc), retry_after_s=2))

    @app.exception_handler(RequestValidationError)
    async def validation_error(request: Request, exc: RequestValidationError):
        errors = exc.errors()
        body = body_error(errors)
        if body is not None:
            return await api_error(request, body)
        _count(request, 422)
        parts = []
        for e in errors[:5]:
            where = ".".join(str(x) for x in e.get("loc", ()) if x not in ("body", "query", "path"))
            parts.append(f"{where}: {e.get('msg')}" if where else str(e.get("msg")))
        detail = [{"loc": list(e.get("loc", ())), "msg": str(e.get("msg")), "type": e.get("type")} for e in errors]
        return error_response(
            {"error": "invalid_request", "message": "; ".join(parts) or "invalid request", "detail": detail}, 422
        )

    @app.exception_handler(StarletteHTTPException)
    async def http_error(request: Request, exc: StarletteHTTPException):
        _count(request, exc.status_code)
        code = _HTTP_CODES.get(exc.status_code, "http_error")
        if exc.status_code == 400:  # only FastAPI's body parsing raises these (e.g. a body that is not UTF-8)
            code, exc.detail = "malformed_body", f"the body is not valid UTF-8 JSON ({exc.detail})"
        headers = dict(getattr(exc, "headers", None) or {})
        if exc.status_code == 405:  # Starlette names the methods of one route; a path may have several
            headers["Allow"] = ", ".join(_allowed_methods(request))
        return error_response({"error": code, "message": str(exc.detail)}, exc.status_code, headers)

    @app.exception_handler(Exception)
    async def unexpected(request: Request, exc: Exception):
        _count(request, 500)
        log.exception("unhandled error on %s %s", request.method, request.url.path)
        return error_response({"error": "internal_error", "message": "internal server error"}, 500)
