"""Response encoding: JSON (arrays as nested lists) or msgpack (arrays as raw bytes).

``Accept: application/msgpack`` (also ``application/x-msgpack``, ``application/vnd.msgpack``)
gives every numpy array as a map ``{"dtype": "<f4", "shape": [...], "data": <bytes>}``
(:mod:`fourrc.arrays`: raw bytes, little-endian, C order); anything else gets JSON with arrays as
nested lists.
"""

from __future__ import annotations

import json
import math
from typing import Any

import msgpack
import numpy as np
from starlette.requests import Request
from starlette.responses import Response

from fourrc import arrays
from fourrc.server import timing

MSGPACK_TYPES = ("application/msgpack", "application/x-msgpack", "application/vnd.msgpack")


def wants_msgpack(request: Request) -> bool:
    accept = request.headers.get("accept", "").lower()
    return any(t in accept for t in MSGPACK_TYPES)


def _finite(x: float) -> float | None:
    return x if math.isfinite(x) else None


def _to_json_tree(obj: Any) -> Any:
    if isinstance(obj, np.ndarray):
        if obj.dtype.kind == "f" and not np.isfinite(obj).all():
            return np.where(np.isfinite(obj), obj, None).tolist()  # JSON has no NaN/inf
        return obj.tolist()
    if isinstance(obj, dict):
        return {k: _to_json_tree(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_to_json_tree(v) for v in obj]
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, float):
        return _finite(obj)
    return obj


class MsgpackResponse(Response):
    media_type = "application/msgpack"

    def render(self, content: Any) -> bytes:
        return msgpack.packb(arrays.encode_tree(content), use_bin_type=True)


class ArrayJSONResponse(Response):
    media_type = "application/json"

    def render(self, content: Any) -> bytes:
        return json.dumps(_to_json_tree(content), separators=(",", ":"), allow_nan=False).encode()


def array_response(request: Request, content: Any, status_code: int = 200, headers=None) -> Response:
    cls = MsgpackResponse if wants_msgpack(request) else ArrayJSONResponse
    with timing.measure("render"):  # Starlette renders the body in the constructor
        return cls(content, status_code=status_code, headers=headers)
