"""Pre-processing: DA3's upper-bound resize to multiples of 14, ImageNet normalisation."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from fourrc.model.preprocess import IMAGENET_MEAN, IMAGENET_STD, preprocess_frames, processed_size, resize_frame


@pytest.mark.parametrize(
    "h0, w0, res, expected",
    [
        ((1200, 1600, 504, (378, 504))),  # a 4:3 photo at the released resolution
        ((1600, 1200, 504, (504, 378))),
        ((150, 200, 112, (84, 112))),  # a small video at a low resolution
        ((100, 100, 518, (518, 518))),
        ((378, 504, 504, (378, 504))),  # already legal
        ((1080, 1920, 504, (280, 504))),  # 283.5 -> 284 -> nearest multiple 280
        ((21, 100, 100, (28, 98))),  # 100 -> 98; 21 is an exact tie 14|28, DA3 goes up
        ((35, 100, 100, (42, 98))),  # tie 28|42 goes up too (not banker's rounding)
    ],
)
def test_processed_size(h0, w0, res, expected):
    assert processed_size(h0, w0, res) == expected


def test_processed_size_rejects_nonsense():
    with pytest.raises(ValueError):
        processed_size(10, 10, 7)
    with pytest.raises(ValueError):
        processed_size(0, 10, 504)


def test_legal_frames_are_not_resized_and_normalisation_is_imagenet():
    rng = np.random.default_rng(0)
    frames = rng.integers(0, 256, (2, 42, 56, 3), dtype=np.uint8)
    x = preprocess_frames(frames, resolution=56)
    assert tuple(x.shape) == (2, 3, 42, 56) and x.dtype.__str__() == "torch.float32" and x.is_contiguous()
    expected = (frames.astype(np.float32) / 255.0 - IMAGENET_MEAN) / IMAGENET_STD
    np.testing.assert_allclose(x.numpy(), expected.transpose(0, 3, 1, 2), rtol=0, atol=1e-6)


def test_resize_is_das_two_step_cv2_resize():
    rng = np.random.default_rng(1)
    small = rng.integers(0, 256, (50, 80, 3), dtype=np.uint8)
    # upscale: long side 80 -> 140 (cubic) gives 88x140 (87.5 rounds to 88), then 88 -> 84 (area)
    up = cv2.resize(small, (140, 88), interpolation=cv2.INTER_CUBIC)
    up = cv2.resize(up, (140, 84), interpolation=cv2.INTER_AREA)
    np.testing.assert_array_equal(resize_frame(small, 140), up)
    big = rng.integers(0, 256, (300, 500, 3), dtype=np.uint8)
    # downscale: 500 -> 112 (area) gives 67x112, then 67 -> 70 grows (cubic)
    down = cv2.resize(big, (112, 67), interpolation=cv2.INTER_AREA)
    down = cv2.resize(down, (112, 70), interpolation=cv2.INTER_CUBIC)
    np.testing.assert_array_equal(resize_frame(big, 112), down)
    x = preprocess_frames(np.stack([big, big]), 112)
    assert tuple(x.shape) == (2, 3, 70, 112)


def test_preprocess_rejects_wrong_inputs():
    with pytest.raises(ValueError, match="uint8"):
        preprocess_frames(np.zeros((1, 28, 28, 3), np.float32), 28)
    with pytest.raises(ValueError, match="shape"):
        preprocess_frames(np.zeros((28, 28, 3), np.uint8), 28)
