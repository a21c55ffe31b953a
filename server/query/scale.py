"""Output resolution of a query (``scale=``): 1, 0.5 or 0.25 of the processed frame.

At scale 1/k a query's dense maps are (Ho, Wo) = (H // k, W // k).  The geometry head runs its
last stages at that size (``geometry_scaled.onnx``); the motion head always decodes the full
frame, and its ΔP and confidence are resampled to the same grid (align-corners bilinear, the
DPT's own resampling), so every map of one answer is on one grid.
"""

from __future__ import annotations

import math
from typing import Any

from fourrc.server.errors import Unprocessable

# scale -> divisor k; scale 1 is the full-resolution geometry head.
DIVISORS = {1.0: 1, 0.5: 2, 0.25: 4}
SCALES = tuple(DIVISORS)
SCALE_TEXTS = ("1", "0.5", "0.25")  # as a query parameter says them

SCALE_DOC = (
    "output resolution: 1 (default), 0.5 or 0.25 of the processed frame (H, W); the dense maps are then "
    "(H // k, W // k) for scale 1/k, their pixel j at processed-frame pixel j·(W−1)/(W//k − 1) (rows alike), "
    "and intrinsics are in pixels of the returned maps. Geometry runs its last stages at that size; motion "
    "is decoded at full size and resampled"
)


def parse_scale(value: Any, text: bool = False) -> int:
    """The divisor k (1, 2 or 4) of a ``scale``: a JSON number (None: 1), or with ``text=True``
    a query parameter's text ("0.5", "0.25", "1", "1.0", ...); 422 ``invalid_scale`` for anything
    else (other numbers, NaN, booleans, words, a number as a string in a JSON body)."""
    if value is None:
        return 1
    number = None
    if isinstance(value, str) and text:
        try:
            number = float(value.strip())
        except ValueError:
            number = None
    elif isinstance(value, (int, float)) and not isinstance(value, bool):
        number = float(value)
    if number is None or not math.isfinite(number) or number not in DIVISORS:
        shown = repr(value)[:40]
        raise Unprocessable(
            f"scale {shown} is not served; choose 1, 0.5 or 0.25 of the processed frame", code="invalid_scale"
        )
    return DIVISORS[number]


def output_size(image_size: tuple[int, int] | list[int], divisor: int) -> tuple[int, int]:
    """(Ho, Wo) = (H // k, W // k) of a processed frame (H, W) at scale 1/k."""
    H, W = image_size
    return H // divisor, W // divisor
