"""The one wire format of a numpy array: a map ``{"dtype", "shape", "data"}``.

``data`` is the array's raw bytes in C order and little-endian, whatever the producer's layout;
``dtype`` is numpy's description of them (``"<f4"``, ``"|u1"``) and ``shape`` a list of ints.
The API's msgpack responses, the SDK's decoding of them and the small per-video blobs of the
latent store (the camera tokens) all use it.  numpy and msgpack only: the SDK imports it
without the server stack.
"""

from __future__ import annotations

from typing import Any

import msgpack
import numpy as np

KEYS = frozenset({"dtype", "shape", "data"})


def to_wire(a: np.ndarray) -> dict[str, Any]:
    """The map of ``a``; ``data`` is a view of ``a`` where its layout is the wire's already."""
    a = np.ascontiguousarray(a)
    a = a.astype(a.dtype.newbyteorder("<"), copy=False)
    # (memoryview cannot cast an empty array: no bytes to give, e.g. tracks with no targets)
    data = memoryview(a).cast("B") if a.size else b""
    return {"dtype": a.dtype.str, "shape": list(a.shape), "data": data}


def is_wire(obj: Any) -> bool:
    return isinstance(obj, dict) and obj.keys() == KEYS and isinstance(obj["data"], (bytes, bytearray, memoryview))


def from_wire(d: dict[str, Any]) -> np.ndarray:
    """The array of a map (zero-copy: a read-only view of ``data``)."""
    return np.frombuffer(d["data"], dtype=np.dtype(d["dtype"])).reshape(d["shape"])


def encode_tree(obj: Any) -> Any:
    """``obj`` with every array as its map and every numpy scalar as a Python one."""
    if isinstance(obj, np.ndarray):
        return to_wire(obj)
    if isinstance(obj, dict):
        return {k: encode_tree(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [encode_tree(v) for v in obj]
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


def decode_tree(obj: Any) -> Any:
    """The inverse of :func:`encode_tree` on a decoded msgpack document."""
    if is_wire(obj):
        return from_wire(obj)
    if isinstance(obj, dict):
        return {k: decode_tree(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [decode_tree(v) for v in obj]
    return obj


def pack(a: np.ndarray) -> bytes:
    """One array as a msgpack blob."""
    return msgpack.packb(to_wire(a), use_bin_type=True)


def unpack(blob: bytes) -> np.ndarray:
    return from_wire(msgpack.unpackb(blob, raw=False))
