"""On-the-fly synthetic training clips (``fourrc.synth``), deterministic per (run seed, step).

Each step draws, from ``numpy.random.default_rng([seed, step])`` and in a fixed order:

- the scene seed, uniform in [``TRAIN_SEED_MIN``, ``TRAIN_SEED_MAX``) (evaluation uses seeds
  below ``EVAL_SEED_LIMIT``: disjoint);
- the clip length N in ``data.frames`` and the stride in ``data.stride`` (uniform integers).
  "Frames in strict temporal order with a random interval of 1-5 frames" (appendix A) from the
  scene's 12 fps video is rendered exactly by rendering N consecutive frames at ``12 / stride``
  fps: the synth motion is a closed-form function of time, so frame k is the video's frame
  ``k · stride``.  Clips start at t = 0; every scene has its own random motion phases, so the
  start offset adds nothing;
- the image size: long side uniform in ``data.long_side`` and aspect W/H uniform in
  ``data.aspect`` (paper: "uniformly sampled from [0.5, 2.0]"), each side rounded to a multiple of 14, short side at least
  ``min_short_side``; the scene is rendered at that size (no resampling: GT is exact per pixel);
- static variants (no moving objects / fixed camera) with ``static_*_p``; dynamic-heavy scenes
  (more and larger objects) with ``dynamic_p``, from a stream of their own;
- the query view q, uniform over the N frames (one query per iteration, decoded at all N target
  times; the paper's scheme);
- the photometric augmentation (``augment.py``).

A step of ``batch_size`` > 1 (``sample_batch``) adds clips of clip 0's N, stride and image size
(one tensor for the encoder) whose scene, static variants, query, speeds and augmentation come
from ``default_rng([seed, step, 100 + b])``.

The clip holds GT in the synth world frame; ``targets.py`` moves it into the model's world frame
(the reference view the encoder selected) and normalises the scale.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from fourrc.model.preprocess import IMAGENET_MEAN, IMAGENET_STD, PATCH
from fourrc.synth import generate_scene

from .augment import augment_clip
from .config import TRAIN_SEED_MAX, TRAIN_SEED_MIN, AugmentConfig, DataConfig


@dataclass
class Clip:
    """One training sample (S = N frames of H x W).

    ``images`` (S, 3, H, W) float32 ImageNet-normalised (augmented); ``timestamps`` (S,) float64 s;
    ``depth`` (S, H, W) float32 z-depth (synth metres, 0 where nothing is hit); ``extrinsics``
    (S, 3, 4) float64 world-to-camera (synth world); ``intrinsics`` (S, 3, 3) float64 pixels;
    ``query`` the query frame; ``positions`` (S, H, W, 3) float64: world position at time t_k of
    the surface point seen at each pixel of the query frame (NaN where nothing is seen), so
    ΔP^{t_q→t_k} = positions[k] - positions[q].
    """

    images: torch.Tensor
    timestamps: torch.Tensor
    depth: torch.Tensor
    extrinsics: torch.Tensor
    intrinsics: torch.Tensor
    query: int
    positions: torch.Tensor
    info: dict


def image_size(long_side: int, aspect: float, min_short: int = 2 * PATCH) -> tuple[int, int]:
    """(H, W), multiples of 14, with max(H, W) ~ long_side and W / H ~ aspect."""

    def r14(v: float) -> int:
        return max(PATCH, int(round(v / PATCH)) * PATCH)

    L = r14(long_side)
    short = max(r14(L / max(aspect, 1.0 / aspect)), min(r14(min_short), L))
    return (short, L) if aspect >= 1.0 else (L, short)


def normalize_images(rgb: torch.Tensor) -> torch.Tensor:
    """(S, 3, H, W) float in [0, 1] -> ImageNet-normalised (``fourrc.model.preprocess.normalize``)."""
    mean = torch.as_tensor(IMAGENET_MEAN).view(1, 3, 1, 1)
    std = torch.as_tensor(IMAGENET_STD).view(1, 3, 1, 1)
    return ((rgb - mean) / std).contiguous()


def clip_rng(seed: int, step: int) -> np.random.Generator:
    return np.random.default_rng([int(seed), int(step)])


def sample_clip(data: DataConfig, augment: AugmentConfig | None, seed: int, step: int, member: int = 0) -> Clip:
    """The training clip of ``step`` for run seed ``seed`` (see the module docstring); ``member``
    b > 0 is the b-th further clip of the step's batch (:func:`sample_batch`)."""
    rng = clip_rng(seed, step)
    scene_seed = int(rng.integers(TRAIN_SEED_MIN, TRAIN_SEED_MAX))
    n = int(rng.integers(data.frames[0], data.frames[1] + 1))
    stride = int(rng.integers(data.stride[0], data.stride[1] + 1))
    long_side = float(rng.uniform(data.long_side[0], data.long_side[1]))
    aspect = float(rng.uniform(data.aspect[0], data.aspect[1]))
    H, W = image_size(long_side, aspect, data.min_short_side)
    static_objects = bool(rng.uniform() < data.static_objects_p)
    static_camera = bool(rng.uniform() < data.static_camera_p)
    query = int(rng.integers(0, n))
    aug_rng = np.random.default_rng(int(rng.integers(0, 2**63 - 1)))

    # Its own stream (not ``rng``): a config that keeps the default range draws the same clips as before.
    object_speed = float(np.random.default_rng([int(seed), int(step), 2]).uniform(*data.object_speed))
    camera_speed = float(np.random.default_rng([int(seed), int(step), 3]).uniform(*data.camera_speed))
    dyn_rng = np.random.default_rng([int(seed), int(step), 4])
    dynamic, object_scale = bool(dyn_rng.uniform() < data.dynamic_p), float(dyn_rng.uniform(*data.dynamic_scale))
    if member:
        # A batch's further clips share clip 0's shape (N, stride, H x W: one tensor for the
        # encoder) and draw everything else from a stream of their own, so clip 0 of every step
        # is the batch-1 clip.
        r = np.random.default_rng([int(seed), int(step), 100 + int(member)])
        scene_seed = int(r.integers(TRAIN_SEED_MIN, TRAIN_SEED_MAX))
        static_objects = bool(r.uniform() < data.static_objects_p)
        static_camera = bool(r.uniform() < data.static_camera_p)
        query = int(r.integers(0, n))
        aug_rng = np.random.default_rng(int(r.integers(0, 2**63 - 1)))
        object_speed = float(r.uniform(*data.object_speed))
        camera_speed = float(r.uniform(*data.camera_speed))
        dynamic, object_scale = bool(r.uniform() < data.dynamic_p), float(r.uniform(*data.dynamic_scale))
    if not dynamic:
        object_scale = 1.0
    scene = generate_scene(
        scene_seed,
        n,
        H,
        W,
        fps=data.base_fps / stride,
        static_objects=static_objects,
        static_camera=static_camera,
        object_speed=object_speed,
        camera_speed=camera_speed,
        num_objects=data.dynamic_objects if dynamic else None,
        object_scale=object_scale,
    )
    rgb = torch.from_numpy(scene.rgb).permute(0, 3, 1, 2).float() / 255.0
    applied: list[str] = []
    if augment is not None:
        rgb, applied = augment_clip(rgb, aug_rng, augment)
    positions = scene.positions_multi(query, np.arange(n), dtype=np.float64)
    depth = scene.depth.astype(np.float32)
    depth = np.where(scene.object_id >= 0, depth, 0.0).astype(np.float32)
    info = {
        "step": int(step),
        "member": int(member),
        "scene_seed": scene_seed,
        "frames": n,
        "stride": stride,
        "size": [H, W],
        "static_objects": static_objects,
        "static_camera": static_camera,
        "query": query,
        "augment": applied,
        "object_speed": object_speed,
        "camera_speed": camera_speed,
        "dynamic": dynamic,
        "object_scale": object_scale,
    }
    return Clip(
        images=normalize_images(rgb),
        timestamps=torch.from_numpy(scene.times.astype(np.float64)),
        depth=torch.from_numpy(depth),
        extrinsics=torch.from_numpy(scene.extrinsics.astype(np.float64)),
        intrinsics=torch.from_numpy(scene.intrinsics.astype(np.float64)),
        query=query,
        positions=torch.from_numpy(positions),
        info=info,
    )


def sample_batch(data: DataConfig, augment: AugmentConfig | None, seed: int, step: int, size: int) -> list[Clip]:
    """The ``size`` clips of ``step``: clip 0 is :func:`sample_clip`'s, the others share its frame
    count, stride and image size (VGGT / DA3 batch clips of one shape) with their own scene,
    static variants, query, speeds and augmentation."""
    return [sample_clip(data, augment, seed, step, b) for b in range(size)]
