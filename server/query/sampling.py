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
