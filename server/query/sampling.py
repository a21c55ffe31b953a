"""Sampling dense per-pixel maps at sub-pixel locations (pure numpy)."""

from __future__ import annotations

import numpy as np


def bilinear(maps: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """Sample ``maps`` at pixel locations.

    maps: (T, H, W, C) or (T, H, W); xy: (K, 2) pixel coordinates (x = column, y = row), pixel
    centres at integer coordinates, inside [0, W-1] x [0, H-1].  Returns (T, K, C) or (T, K).
    """
    squeeze = maps.ndim == 3
    if squeeze:
        maps = maps[..., None]
    _, H, W, _ = maps.shape
    x = np.clip(xy[:, 0], 0, W - 1)
    y = np.clip(xy[:, 1], 0, H - 1)
    x0 = np.minimum(np.floor(x).astype(np.int64), W - 2 if W > 1 else 0)
    y0 = np.minimum(np.floor(y).astype(np.int64), H - 2 if H > 1 else 0)
    x1, y1 = np.minimum(x0 + 1, W - 1), np.minimum(y0 + 1, H - 1)
    fx, fy = (x - x0)[None, :, None], (y - y0)[None, :, None]
    top = maps[:, y0, x0] * (1 - fx) + maps[:, y0, x1] * fx
    bottom = maps[:, y1, x0] * (1 - fx) + maps[:, y1, x1] * fx
    out = top * (1 - fy) + bottom * fy
    return out[..., 0] if squeeze else out


def grid_coordinates(size: int, out: int) -> np.ndarray:
    """Where pixel j = 0..out-1 of an align-corners resampled axis sits on the original axis of
    ``size`` pixels: j·(size−1)/(out−1), float64 (0 for out = 1)."""
    return np.arange(out, dtype=np.float64) * ((size - 1) / (out - 1) if out > 1 else 0.0)


def resize_align_corners(maps: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """Bilinear resampling of ``maps`` (T, H, W, C) or (T, H, W) to ``size`` (Ho, Wo) with
    aligned corners (PyTorch's ``interpolate(..., align_corners=True)``, the DPT's resampling):
    output pixel (j, i) is ``maps`` at (x, y) = (:func:`grid_coordinates`).  Separable: rows
    first, then columns, each a gather of two neighbours (no loop over pixels).  Same dtype as a
    floating input."""
    squeeze = maps.ndim == 3
    if squeeze:
        maps = maps[..., None]
    _, H, W, _ = maps.shape
    Ho, Wo = size

    def taps(n: int, out: int):
        x = grid_coordinates(n, out)
        lo = np.minimum(np.floor(x).astype(np.int64), max(n - 2, 0))
        return lo, np.minimum(lo + 1, n - 1), (x - lo).astype(maps.dtype)

    y0, y1, fy = taps(H, Ho)
    x0, x1, fx = taps(W, Wo)
    rows = maps[:, y0] * (1 - fy)[None, :, None, None] + maps[:, y1] * fy[None, :, None, None]
    out = rows[:, :, x0] * (1 - fx)[None, None, :, None] + rows[:, :, x1] * fx[None, None, :, None]
    return out[..., 0] if squeeze else out
