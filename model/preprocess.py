"""Pre-processing of uint8 RGB frames for the network: each checkpoint's own rules.

Two rule sets (:class:`PreprocessSpec`, chosen by :func:`spec_for` from the model's design):

- ``"4rc"``, the released 4RC's ``load_images(size=512, patch_size=14)``: the long side is resized
  to the resolution with Pillow (LANCZOS when shrinking, BICUBIC otherwise; each side
  ``round(side · resolution / long)``), then each side is centre-cropped to a multiple of 14
  (``resize="crop"``); a square frame is cropped to 4:3 (the official ``square_ok=False``).  Pixels
  enter the network in [0, 1].  Default resolution 512, 30 frames per video.
- ``"da3"`` (fourrc's first design and DA3 checkpoints), DA3's ``InputProcessor``
  "upper_bound_resize": the long side is resized to the resolution and each side is then rounded
  to the nearest multiple of 14 by a second small resize, with OpenCV (INTER_CUBIC when upscaling,
  INTER_AREA when downscaling; ``resize="round"``).  Frames already at a legal size are not
  resized.  Then ImageNet mean/std normalisation.

No torchvision.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

PATCH = 14
IMAGENET_MEAN = np.array([0.485, 0.456, 0.406], dtype=np.float32)
IMAGENET_STD = np.array([0.229, 0.224, 0.225], dtype=np.float32)


RESIZES = ("round", "crop")
NORMALIZATIONS = ("imagenet", "unit")


@dataclass(frozen=True)
class PreprocessSpec:
    """How frames become network input.  ``name`` "4rc" | "da3"; ``resize`` "crop" | "round"
    (module docstring); ``normalization`` "unit" ([0, 1]) | "imagenet"; ``resolution`` the default
    long side; ``max_frames`` the default frame count of a video (None: the caller's)."""

    name: str
    resize: str
    normalization: str
    resolution: int
    max_frames: int | None = None

    def to_dict(self) -> dict:
        return asdict(self)


RELEASED_RESOLUTION = 512  # the official inference.py: load_images(size=512)
RELEASED_FRAMES = 30  # the official inference.py samples 30 frames of a video uniformly
DA3_RESOLUTION = 504  # DA3's default processing resolution
# Frames sampled from a video when neither the caller nor the checkpoint's rules name a count
# (POST /videos and `fourrc predict` alike).
DEFAULT_MAX_FRAMES = 32


def default_max_frames(spec: PreprocessSpec) -> int:
    """The frame count a video is sampled to by default under ``spec``: its own (30 for the
    released 4RC), else :data:`DEFAULT_MAX_FRAMES`."""
    return spec.max_frames or DEFAULT_MAX_FRAMES


def default_resolution(config) -> int:
    """The long side a video is encoded at by default for a ``ModelConfig``: its training
    resolution, else the released 4RC's rules (512), else 252 for an untrained fourrc model."""
    if config.default_resolution:
        return config.default_resolution
    return spec_for(config).resolution if config.arch.released_design else 252


def spec_for(config) -> PreprocessSpec:
    """The pre-processing of a ``ModelConfig``: its design's rules, at its ``default_resolution``
    when it has one."""
    if config.arch.released_design:
        return PreprocessSpec("4rc", "crop", "unit", config.default_resolution or RELEASED_RESOLUTION, RELEASED_FRAMES)
    return PreprocessSpec("da3", "round", "imagenet", config.default_resolution or DA3_RESOLUTION)


def _crop_size(h1: int, w1: int) -> tuple[int, int]:
    # The official crop: half-sizes ((2c) // 14) * 14 // 2 around c = side // 2; a square frame
    # keeps 3/4 of its height (there rounded down to a multiple of 14, which 512 px gives exactly).
    W = (2 * (w1 // 2)) // PATCH * PATCH
    H = (2 * (h1 // 2)) // PATCH * PATCH
    if w1 == h1:
        H = int(round(3 * W / 4)) // PATCH * PATCH
    return H, W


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


def processed_size(H0: int, W0: int, resolution: int, resize: str = "round") -> tuple[int, int]:
    """``(H, W)`` the network sees for an ``H0 x W0`` frame: long side scaled to ``resolution``, then
    each side rounded to the nearest multiple of 14 (``"round"``: 1200x1600 at 504 -> (378, 504))
    or centre-cropped to one (``"crop"``: 1200x1600 at 512 -> (378, 504))."""
    if resize not in RESIZES:
        raise ValueError(f"resize must be one of {RESIZES}, got {resize!r}")
    if resolution < PATCH:
        raise ValueError(f"resolution {resolution} is below the patch size {PATCH}")
    if H0 <= 0 or W0 <= 0:
        raise ValueError(f"invalid frame size {H0}x{W0}")
    if resize == "crop":
        return _crop_size(*_pil_size(H0, W0, resolution))
    h1, w1 = _long_side_size(H0, W0, resolution)
    return _nearest_multiple(h1), _nearest_multiple(w1)


def _pil_size(H0: int, W0: int, resolution: int) -> tuple[int, int]:
    long = max(H0, W0)
    return max(1, int(round(H0 * resolution / long))), max(1, int(round(W0 * resolution / long)))


def _resize_crop(frame: np.ndarray, resolution: int) -> np.ndarray:
    from PIL import Image

    H0, W0 = frame.shape[:2]
    h1, w1 = _pil_size(H0, W0, resolution)
    if (h1, w1) != (H0, W0):
        interp = Image.LANCZOS if max(H0, W0) > resolution else Image.BICUBIC
        frame = np.asarray(Image.fromarray(frame).resize((w1, h1), interp))
    H, W = _crop_size(h1, w1)
    top, left = h1 // 2 - H // 2, w1 // 2 - W // 2
    return np.ascontiguousarray(frame[top : top + H, left : left + W])


def resize_frame(frame: np.ndarray, resolution: int, resize: str = "round") -> np.ndarray:
    """One uint8 ``(H0, W0, 3)`` frame -> ``(H, W, 3)`` at :func:`processed_size`.

    ``"crop"``: the released 4RC's Pillow resize and centre crop (module docstring).  ``"round"``:
    two resizes exactly as DA3 (so the pixels match its pre-processing): long side to
    ``resolution`` (cubic if upscaling, else area), then each side to the nearest multiple of 14
    (cubic if either side grows, else area).  Each step is skipped when the size already fits.
    """
    import cv2

    if resize == "crop":
        return _resize_crop(frame, resolution)
    if resize != "round":
        raise ValueError(f"resize must be one of {RESIZES}, got {resize!r}")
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


def normalize(frames: np.ndarray, normalization: str = "imagenet") -> np.ndarray:
    """uint8 ``(S, H, W, 3)`` RGB -> float32 ``(S, 3, H, W)``, contiguous: in [0, 1] (``"unit"``)
    or ImageNet-normalised (``"imagenet"``)."""
    if normalization not in NORMALIZATIONS:
        raise ValueError(f"normalization must be one of {NORMALIZATIONS}, got {normalization!r}")
    x = frames.astype(np.float32) / 255.0
    if normalization == "imagenet":
        x = (x - IMAGENET_MEAN) / IMAGENET_STD
    return np.ascontiguousarray(x.transpose(0, 3, 1, 2))


def preprocess_frames(
    frames: np.ndarray, resolution: int = DA3_RESOLUTION, resize: str = "round", normalization: str = "imagenet"
):
    """uint8 RGB ``(S, H0, W0, 3)`` (or a list of equally sized ``(H0, W0, 3)``) -> float32 torch
    tensor ``(S, 3, H, W)`` with ``(H, W) = processed_size(H0, W0, resolution, resize)``.  Frames
    already at that size are only normalised."""
    import torch

    frames = np.asarray(frames) if not isinstance(frames, np.ndarray) else frames
    if frames.ndim != 4 or frames.shape[-1] != 3:
        raise ValueError(f"expected uint8 frames (S, H, W, 3), got shape {frames.shape}")
    if frames.dtype != np.uint8:
        raise ValueError(f"expected uint8 frames, got {frames.dtype}")
    H, W = processed_size(frames.shape[1], frames.shape[2], resolution, resize)
    resized = frames if frames.shape[1:3] == (H, W) else np.stack([resize_frame(f, resolution, resize) for f in frames])
    return torch.from_numpy(normalize(resized, normalization))
