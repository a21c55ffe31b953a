"""Synthetic training clips and the photometric augmentations."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from fourrc.synth import generate_scene
from fourrc.train.augment import adjust_hue, augment_clip, gaussian_blur, grayscale
from fourrc.train.config import EVAL_SEED_LIMIT, TRAIN_SEED_MIN, AugmentConfig, DataConfig
from fourrc.train.data import image_size, sample_clip

SMALL = DataConfig(frames=[2, 4], long_side=[42, 70], min_short_side=28)


def test_clips_are_deterministic_per_seed_and_step():
    a = sample_clip(SMALL, AugmentConfig(blur_p=1.0, jitter_p=1.0), seed=1, step=5)
    b = sample_clip(SMALL, AugmentConfig(blur_p=1.0, jitter_p=1.0), seed=1, step=5)
    c = sample_clip(SMALL, AugmentConfig(blur_p=1.0, jitter_p=1.0), seed=1, step=6)
    assert (
        a.info == b.info
        and torch.equal(a.images, b.images)
        and torch.equal(a.positions.nan_to_num(), b.positions.nan_to_num())
    )
    assert a.info["scene_seed"] != c.info["scene_seed"]


def test_clip_ranges_and_training_seeds_are_disjoint_from_evaluation():
    sizes = set()
    for step in range(12):
        clip = sample_clip(SMALL, None, seed=0, step=step)
        S, H, W = clip.depth.shape
        info = clip.info
        assert info["scene_seed"] >= TRAIN_SEED_MIN >= EVAL_SEED_LIMIT
        assert SMALL.frames[0] <= S <= SMALL.frames[1] and 1 <= info["stride"] <= 5
        assert H % 14 == 0 and W % 14 == 0 and max(H, W) <= 70 and min(H, W) >= 28
        assert clip.images.shape == (S, 3, H, W) and clip.positions.shape == (S, H, W, 3)
        assert 0 <= clip.query < S
        sizes.add((H, W))
    assert len(sizes) > 2  # resolution and aspect ratio vary


def test_stride_renders_every_kth_frame_of_the_12fps_video():
    clip = sample_clip(SMALL, None, seed=0, step=3)
    k, n, H, W = clip.info["stride"], clip.info["frames"], *clip.info["size"]
    video = generate_scene(clip.info["scene_seed"], (n - 1) * k + 1, H, W)
    assert np.allclose(clip.timestamps.numpy(), video.times[::k])
    assert np.allclose(clip.extrinsics.numpy(), video.extrinsics[::k])
    assert np.allclose(clip.depth.numpy(), np.where(video.object_id[::k] >= 0, video.depth[::k], 0), atol=1e-4)


def test_image_size_aspect_and_multiples_of_14():
    assert image_size(112, 4 / 3) == (84, 112)
    assert image_size(112, 0.5, 56) == (112, 56)
    assert image_size(112, 2.0, 56) == (56, 112)
    assert image_size(84, 2.0, 56) == (56, 84)  # short side floor


def test_augmentations():
    rng = np.random.default_rng(0)
    x = torch.rand(2, 3, 20, 24)
    g = grayscale(x)
    assert torch.equal(g[:, 0], g[:, 1]) and torch.equal(g[:, 1], g[:, 2])
    const = torch.full((1, 3, 16, 16), 0.4)
    assert torch.allclose(gaussian_blur(const, 1.0), const, atol=1e-6)
    blurred = gaussian_blur(x, 1.0)
    assert blurred.shape == x.shape and blurred.std() < x.std()
    assert torch.allclose(adjust_hue(x, 0.0), x, atol=1e-5)
    assert torch.allclose(adjust_hue(g, 0.3), g, atol=1e-5)  # grey has no hue
    out, applied = augment_clip(x, rng, AugmentConfig(blur_p=1.0, jitter_p=1.0, grayscale_p=1.0))
    assert applied == ["jitter", "grayscale", "blur"] and out.min() >= 0 and out.max() <= 1
    same, none = augment_clip(x, rng, AugmentConfig(blur_p=0.0, jitter_p=0.0, grayscale_p=0.0))
    assert none == [] and torch.equal(same, x)


def test_augmentation_frequencies_follow_the_config():
    cfg = AugmentConfig()  # blur 0.2, jitter 0.1, grayscale 0.05
    rng = np.random.default_rng(1)
    x = torch.rand(1, 3, 8, 8)
    counts = {"blur": 0, "jitter": 0, "grayscale": 0}
    n = 600
    for _ in range(n):
        for a in augment_clip(x, rng, cfg)[1]:
            counts[a] += 1
    assert counts["blur"] / n == pytest.approx(0.2, abs=0.05)
    assert counts["jitter"] / n == pytest.approx(0.1, abs=0.04)
    assert counts["grayscale"] / n == pytest.approx(0.05, abs=0.03)


def test_object_speed_range_scales_object_motion_and_leaves_the_rest_of_the_clip_alone():
    fast_cfg = DataConfig(
        frames=[4, 4],
        stride=[1, 1],
        long_side=[56, 56],
        min_short_side=28,
        static_objects_p=0.0,
        static_camera_p=1.0,
        object_speed=[3.0, 3.0],
    )
    slow_cfg = DataConfig(**{**vars(fast_cfg), "object_speed": [1.0, 1.0]})
    fast, slow = sample_clip(fast_cfg, None, seed=3, step=1), sample_clip(slow_cfg, None, seed=3, step=1)
    assert fast.info["object_speed"] == 3.0 and slow.info["object_speed"] == 1.0
    assert fast.info["scene_seed"] == slow.info["scene_seed"] and fast.info["query"] == slow.info["query"]

    def moved(clip):  # mean displacement of the query pixels over the clip (fixed camera)
        d = (clip.positions - clip.positions[clip.query : clip.query + 1]).norm(dim=-1)
        return float(d[torch.isfinite(d)].mean())

    assert moved(fast) > 2.0 * moved(slow) > 0.0
    ranged = DataConfig(**{**vars(slow_cfg), "object_speed": [1.0, 4.0]})
    speeds = {sample_clip(ranged, None, seed=0, step=s).info["object_speed"] for s in range(4)}
    assert len(speeds) == 4 and all(1.0 <= v <= 4.0 for v in speeds)


def test_camera_speed_range_scales_camera_motion_only():
    fast_cfg = DataConfig(
        frames=[4, 4],
        stride=[1, 1],
        long_side=[56, 56],
        min_short_side=28,
        static_objects_p=1.0,
        static_camera_p=0.0,
        camera_speed=[3.0, 3.0],
    )
    slow_cfg = DataConfig(**{**vars(fast_cfg), "camera_speed": [1.0, 1.0]})
    fast, slow = sample_clip(fast_cfg, None, seed=3, step=1), sample_clip(slow_cfg, None, seed=3, step=1)
    assert fast.info["camera_speed"] == 3.0 and slow.info["camera_speed"] == 1.0
    assert fast.info["scene_seed"] == slow.info["scene_seed"] and fast.info["object_speed"] == slow.info["object_speed"]

    def path(clip):  # camera-centre path length over the clip
        c = torch.linalg.solve(clip.extrinsics[:, :, :3], -clip.extrinsics[:, :, 3:])[..., 0]
        return float((c[1:] - c[:-1]).norm(dim=-1).sum())

    assert path(fast) > 2.0 * path(slow) > 0.0
    ranged = DataConfig(**{**vars(slow_cfg), "camera_speed": [1.0, 3.0]})
    speeds = {sample_clip(ranged, None, seed=0, step=s).info["camera_speed"] for s in range(4)}
    assert len(speeds) == 4 and all(1.0 <= v <= 3.0 for v in speeds)


def test_a_batch_is_clip_0_plus_clips_of_the_same_shape_from_their_own_streams():
    from fourrc.train.data import sample_batch

    data = DataConfig(frames=[2, 6], long_side=[42, 84], min_short_side=28)
    for step in range(4):
        batch = sample_batch(data, AugmentConfig(), 5, step, 3)
        one = sample_clip(data, AugmentConfig(), 5, step)
        assert torch.equal(batch[0].images, one.images) and batch[0].query == one.query  # batch 1 unchanged
        assert len({c.images.shape for c in batch}) == 1  # one tensor for the encoder
        assert len({c.info["scene_seed"] for c in batch}) == 3  # three different scenes
        again = sample_batch(data, AugmentConfig(), 5, step, 3)
        assert all(torch.equal(a.images, b.images) and a.query == b.query for a, b in zip(batch, again))
        assert all(c.info["scene_seed"] >= TRAIN_SEED_MIN for c in batch)
