"""Binary little-endian PLY writing with numpy structured arrays (no extra dependency)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

_PLY_TYPES = {
    "f4": "float",
    "f8": "double",
    "i4": "int",
    "u4": "uint",
    "i2": "short",
    "u2": "ushort",
    "i1": "char",
    "u1": "uchar",
}


def _ply_type(dt: np.dtype) -> str:
    key = f"{dt.kind}{dt.itemsize}"
    if key not in _PLY_TYPES:
        raise TypeError(f"no PLY type for dtype {dt}")
    return _PLY_TYPES[key]


def _le_struct(arr: np.ndarray) -> np.ndarray:
    """The structured array with every field little-endian, packed (no padding)."""
    descr = [(name, arr.dtype[name].newbyteorder("<")) for name in arr.dtype.names]
    return arr.astype(np.dtype(descr), copy=False)


def write_ply(
    path: str | os.PathLike, vertex: np.ndarray, edge: np.ndarray | None = None, comments: tuple[str, ...] = ()
) -> Path:
    """Write ``vertex`` (and optionally ``edge``) structured arrays as a binary little-endian PLY.

    Each field of a structured array becomes a scalar property, in field order.
    """
    path = Path(path)
    elements = [("vertex", _le_struct(vertex))]
    if edge is not None:
        elements.append(("edge", _le_struct(edge)))
    lines = ["ply", "format binary_little_endian 1.0", *(f"comment {c}" for c in comments)]
    for name, arr in elements:
        lines.append(f"element {name} {len(arr)}")
        lines.extend(f"property {_ply_type(arr.dtype[f])} {f}" for f in arr.dtype.names)
    lines.append("end_header")
    with open(path, "wb") as fh:
        fh.write(("\n".join(lines) + "\n").encode("ascii"))
        for _, arr in elements:
            fh.write(np.ascontiguousarray(arr).tobytes())
    return path


def colors_uint8(colors: np.ndarray) -> np.ndarray:
    """(..., 3) colours as uint8: uint8 as is, floats in [0, 1] scaled by 255."""
    c = np.asarray(colors)
    if c.dtype == np.uint8:
        return c
    if c.dtype.kind == "f":
        return np.clip(np.rint(c * 255.0), 0, 255).astype(np.uint8)
    return np.clip(c, 0, 255).astype(np.uint8)
