"""OpenAPI fragments shared by the routers: error responses and the msgpack alternative."""

from __future__ import annotations

from fourrc.server.api.schemas import Error

_ERROR_TEXT = {
    400: "bad request (e.g. empty body, malformed multipart, a body that is not UTF-8 JSON)",
    401: "missing or invalid API key",
    403: "this key's tenant may not read this (see FOURRC_METRICS_TENANTS)",
    404: "unknown video id",
    409: "video not ready (queued, encoding; not_ready), failed to encode (encode_failed), or encoded by another "
    "model than this server's (model_mismatch)",
    410: "video no longer cached (evicted or expired): upload it again",
    413: "body too large (the upload, or a JSON body above the request limit)",
    415: "unsupported content type",
    422: "invalid parameters (or an unknown query parameter), undecodable video, out-of-range frame, unknown field",
    429: "rate limited (see Retry-After)",
    501: "this server lacks an optional library the request needs (export_unavailable: rerun-sdk for format=rrd)",
    503: "temporarily unavailable: overloaded, starting or store unreachable (see Retry-After)",
}


def errors(*statuses: int) -> dict:
    return {s: {"model": Error, "description": _ERROR_TEXT[s]} for s in statuses}


def with_msgpack(model, description: str = "JSON (arrays as nested lists) or msgpack") -> dict:
    return {
        "model": model,
        "description": description,
        "content": {
            "application/msgpack": {
                "schema": {
                    "type": "string",
                    "format": "binary",
                    "description": "the same document as msgpack; every array is a map "
                    "{dtype: '<f4', shape: [...], data: raw little-endian bytes}",
                }
            }
        },
    }
