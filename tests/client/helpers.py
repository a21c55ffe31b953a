"""Helpers of the SDK tests: the test video, its settings, an independent PLY reader."""

from __future__ import annotations

from pathlib import Path

import numpy as np

# Small enough to see 413 with a junk body that uvicorn reads in one go (< its 64 KiB buffer),
# large enough for the test video.
MAX_UPLOAD_BYTES = 40_000
RESOLUTION = 112  # processed long side: 112 x 84 frames, fast encodes with the tiny model
FRAMES = 8


def make_video(path: Path, frames: int = FRAMES, size: tuple[int, int] = (64, 80), fps: float = 10.0) -> Path:
    """An mp4 (mp4v) of a bright square moving right over a textured background."""
    import cv2

    H, W = size
    yy, xx = np.mgrid[0:H, 0:W]
    background = np.stack([(xx * 3) % 256, (yy * 4) % 256, ((xx + yy) * 2) % 256], axis=-1).astype(np.uint8)
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), fps, (W, H))
    assert writer.isOpened()
    for i in range(frames):
        img = background.copy()
        x0 = 8 + 6 * i
        img[20:40, x0 : x0 + 16] = (255, 255, 255)
        writer.write(img)
    writer.release()
    return path


_TYPES = {
    "float": "<f4",
    "double": "<f8",
    "int": "<i4",
    "uint": "<u4",
    "uchar": "u1",
    "char": "i1",
    "short": "<i2",
    "ushort": "<u2",
}


def read_ply(path: Path) -> tuple[dict[str, np.ndarray], list[str]]:
    """{element: structured array} and the header lines of a binary little-endian PLY."""
    raw = Path(path).read_bytes()
    end = raw.index(b"end_header\n") + len(b"end_header\n")
    header = raw[:end].decode("ascii").splitlines()
    assert header[0] == "ply" and header[1] == "format binary_little_endian 1.0", header[:2]
    elements: list[tuple[str, int, list]] = []
    for line in header[2:]:
        parts = line.split()
        if parts[0] == "element":
            elements.append((parts[1], int(parts[2]), []))
        elif parts[0] == "property":
            assert parts[1] != "list"
            elements[-1][2].append((parts[2], _TYPES[parts[1]]))
    out, offset = {}, end
    for name, count, props in elements:
        dt = np.dtype(props)
        out[name] = np.frombuffer(raw, dtype=dt, count=count, offset=offset)
        offset += count * dt.itemsize
    assert offset == len(raw), "trailing bytes after the last element"
    return out, header
