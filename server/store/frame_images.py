"""The processed RGB frames of a video, kept beside its latents as per-frame PNG extras.

They are exactly the pixels the encoder saw (lossless PNG of the (H, W, 3) uint8 frame at the
video's ``image_size``): ``GET /videos/{id}/frames/{i}`` answers them, and point maps and tracks
take their ``colors`` from them.  One extra per frame (``rgb{i}``), so a request reads only the
frames it needs.  PNG at OpenCV's compression level 1: on the sample clip ``bikes.mp4`` 40 % of the
raw size (8.8 KB a frame at 112 x 42 px, 121 KB at 504 x 210), encoded in 1 to 12 ms.
"""

from __future__ import annotations

import numpy as np

PNG_LEVEL = 1


def image_name(index: int) -> str:
    """The store extra that holds frame ``index``'s image."""
    return f"rgb{index}"


def encode_png(rgb: np.ndarray) -> bytes:
    """(H, W, 3) uint8 RGB -> PNG bytes."""
    import cv2

    ok, buf = cv2.imencode(".png", np.ascontiguousarray(rgb[..., ::-1]), [cv2.IMWRITE_PNG_COMPRESSION, PNG_LEVEL])
    if not ok:  # pragma: no cover - OpenCV encodes any uint8 image
        raise ValueError("PNG encoding failed")
    return buf.tobytes()


def decode_png(blob: bytes) -> np.ndarray:
    """PNG bytes -> (H, W, 3) uint8 RGB; ValueError if they are not an image."""
    import cv2

    bgr = cv2.imdecode(np.frombuffer(blob, np.uint8), cv2.IMREAD_COLOR)
    if bgr is None:
        raise ValueError("not a PNG image")
    return np.ascontiguousarray(bgr[..., ::-1])


def to_jpeg(rgb: np.ndarray, quality: int) -> bytes:
    """(H, W, 3) uint8 RGB -> JPEG bytes at ``quality`` (1-100)."""
    import cv2

    ok, buf = cv2.imencode(".jpg", np.ascontiguousarray(rgb[..., ::-1]), [cv2.IMWRITE_JPEG_QUALITY, int(quality)])
    if not ok:  # pragma: no cover
        raise ValueError("JPEG encoding failed")
    return buf.tobytes()
