"""Pre-processing of uint8 RGB frames for the network (DA3 ``InputProcessor``, "upper_bound_resize").

The long side is resized to the requested resolution and each side is then rounded to the nearest
multiple of 14 (the patch size) by a second small resize, with OpenCV: INTER_CUBIC when upscaling,
INTER_AREA when downscaling.  Frames already at a legal size (long side == resolution, both sides
multiples of 14) are not resized.  Then [0, 1] and ImageNet mean/std normalisation.  No torchvision.
"""

from __future__ import annotations

import numpy as np

PATCH = 14
IMAGENET_MEAN = np.array([0.485, 0.456, 0.406], dtype=np.float32)
IMAGENET_STD = np.array([0.229, 0.224, 0.225], dtype=np.float32)


def _nearest_multiple(x: int, p: int = PATCH) -> int:
    # DA3 ``_make_divisible_by_resize``: ties go up (21 -> 28, 35 -> 42), never below one patch.
    down = (x // p) * p
    up = down + p
    return max(p, up if abs(up - x) <= abs(x - down) else down)


def _long_side_size(H0: int, W0: int, resolution: int) -> tuple[int, int]:
    longest = max(H0, W0)
    if longest == resolution:
        return H0, W0
    scale = resolution / float(longest)
    return max(1, int(round(H0 * scale))), max(1, int(round(W0 * scale)))


def processed_size(H0: int, W0: int, resolution: int) -> tuple[int, int]:
    """``(H, W)`` the network sees for an ``H0 x W0`` frame: long side scaled to ``resolution``, each
    side rounded to the nearest multiple of 14.  E.g. 1200x1600 at 504 -> (378, 504)."""
    if resolution < PATCH:
        raise ValueError(f"resolution {resolution} is below the patch size {PATCH}")
    if H0 <= 0 or W0 <= 0:
        raise ValueError(f"invalid frame size {H0}x{W0}")
    h1, w1 = _long_side_size(H0, W0, resolution)
    return _nearest_multiple(h1), _nearest_multiple(w1)


def resize_frame(frame: np.ndarray, resolution: int) -> np.ndarray:
    """One uint8 ``(H0, W0, 3)`` frame -> ``(H, W, 3)`` at :func:`processed_size`.

    Two resizes exactly as DA3 (so the pixels match its pre-processing): long side to
    ``resolution`` (cubic if upscaling, else area), then each side to the nearest multiple of 14
    (cubic if either side grows, else area).  Each step is skipped when the size already fits.
    """
    import cv2

    H0, W0 = frame.shape[:2]
    h1, w1 = _long_side_size(H0, W0, resolution)
    if (h1, w1) != (H0, W0):
        interp = cv2.INTER_CUBIC if resolution > max(H0, W0) else cv2.INTER_AREA
        frame = cv2.resize(frame, (w1, h1), interpolation=interp)
    H, W = _nearest_multiple(h1), _nearest_multiple(w1)
    if (H, W) != (h1, w1):
        interp = cv2.INTER_CUBIC if (W > w1 or H > h1) else cv2.INTER_AREA
        frame = cv2.resize(frame, (W, H), interpolation=interp)
    return np.ascontiguousarray(frame)


def normalize(frames: np.ndarray) -> np.ndarray:
    """uint8 ``(S, H, W, 3)`` RGB -> float32 ``(S, 3, H, W)`` ImageNet-normalised, contiguous."""
    x = frames.astype(np.float32) / 255.0
    x = (x - IMAGENET_MEAN) / IMAGENET_STD
    return np.ascontiguousarray(x.transpose(0, 3, 1, 2))


def preprocess_frames(frames: np.ndarray, resolution: int = 504):
    """uint8 RGB ``(S, H0, W0, 3)`` (or a list of equally sized ``(H0, W0, 3)``) -> float32 torch
    tensor ``(S, 3, H, W)`` with ``(H, W) = processed_size(H0, W0, resolution)``."""
    import torch

    frames = np.asarray(frames) if not isinstance(frames, np.ndarray) else frames
    if frames.ndim != 4 or frames.shape[-1] != 3:
        raise ValueError(f"expected uint8 frames (S, H, W, 3), got shape {frames.shape}")
    if frames.dtype != np.uint8:
        raise ValueError(f"expected uint8 frames, got {frames.dtype}")
    H, W = processed_size(frames.shape[1], frames.shape[2], resolution)
    resized = frames if frames.shape[1:3] == (H, W) else np.stack([resize_frame(f, resolution) for f in frames])
    return torch.from_numpy(normalize(resized))
