"""Photometric augmentations of 4RC's training (appendix A) in plain torch (no torchvision).

Gaussian blur (p = 0.2), ColorJitter (p = 0.1) and RandomGrayscale (p = 0.05), on float RGB in
[0, 1] of shape (S, 3, H, W).  One parameter draw per *clip*: every frame of a video gets the same
transform (a camera's colour response does not change from frame to frame; the geometry and
motion targets are untouched by all three).  Randomness comes only from the ``numpy`` generator
passed in, so a clip's augmentation is reproducible from its (seed, step).

ColorJitter follows torchvision's definition: brightness multiplies by b, contrast blends with the
mean grey level by c, saturation blends with the greyscale image by s (factors uniform in
[max(0, 1 - x), 1 + x]), hue rotates the chroma by h in [-hue, hue] turns (here in YIQ space, a
close and differentiable stand-in for torchvision's HSV shift); the four are applied in a random
order, then the result is clamped to [0, 1].
"""

from __future__ import annotations

import math

import numpy as np
import torch
import torch.nn.functional as F

from .config import AugmentConfig

_LUMA = (0.299, 0.587, 0.114)  # ITU-R 601-2, as torchvision's rgb_to_grayscale


def grayscale(x: torch.Tensor) -> torch.Tensor:
    """(S, 3, H, W) -> (S, 3, H, W), the luma replicated in the three channels."""
    w = x.new_tensor(_LUMA).view(1, 3, 1, 1)
    return (x * w).sum(dim=1, keepdim=True).expand_as(x).contiguous()


def gaussian_blur(x: torch.Tensor, sigma: float) -> torch.Tensor:
    """Separable Gaussian blur, kernel 2·ceil(3σ)+1 (at most the image size), reflect padding."""
    radius = max(1, int(math.ceil(3.0 * sigma)))
    radius = min(radius, (min(x.shape[-2:]) - 1) // 2)
    if radius < 1:
        return x
    t = torch.arange(-radius, radius + 1, dtype=x.dtype, device=x.device)
    k = torch.exp(-0.5 * (t / sigma) ** 2)
    k = k / k.sum()
    C = x.shape[1]
    y = F.pad(x, (radius, radius, radius, radius), mode="reflect")
    y = F.conv2d(y, k.view(1, 1, 1, -1).expand(C, 1, 1, -1), groups=C)
    y = F.conv2d(y, k.view(1, 1, -1, 1).expand(C, 1, -1, 1), groups=C)
    return y


def adjust_hue(x: torch.Tensor, turns: float) -> torch.Tensor:
    """Rotate the chroma of RGB images by ``turns`` of a full turn (YIQ rotation)."""
    to_yiq = x.new_tensor([[0.299, 0.587, 0.114], [0.596, -0.274, -0.322], [0.211, -0.523, 0.312]])
    to_rgb = torch.linalg.inv(to_yiq)
    a = 2.0 * math.pi * turns
    c, s = math.cos(a), math.sin(a)
    rot = x.new_tensor([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    m = to_rgb @ rot @ to_yiq
    return torch.einsum("ij,sjhw->sihw", m, x)


def color_jitter(x: torch.Tensor, rng: np.random.Generator, cfg: AugmentConfig) -> torch.Tensor:
    def factor(v: float) -> float:
        return float(rng.uniform(max(0.0, 1.0 - v), 1.0 + v))

    ops = []
    if cfg.brightness > 0:
        b = factor(cfg.brightness)
        ops.append(lambda y: y * b)
    if cfg.contrast > 0:
        c = factor(cfg.contrast)
        ops.append(lambda y: c * y + (1 - c) * grayscale(y).mean(dim=(1, 2, 3), keepdim=True))
    if cfg.saturation > 0:
        s = factor(cfg.saturation)
        ops.append(lambda y: s * y + (1 - s) * grayscale(y))
    if cfg.hue > 0:
        h = float(rng.uniform(-cfg.hue, cfg.hue))
        ops.append(lambda y: adjust_hue(y, h))
    for i in rng.permutation(len(ops)):
        x = ops[int(i)](x).clamp(0.0, 1.0)
    return x


def augment_clip(x: torch.Tensor, rng: np.random.Generator, cfg: AugmentConfig) -> tuple[torch.Tensor, list[str]]:
    """Apply the augmentations to one clip (S, 3, H, W) in [0, 1].  Returns the clip and the names
    of the augmentations applied.  The random draws happen in a fixed order whatever is applied."""
    u_blur, u_jit, u_gray = rng.uniform(size=3)
    sigma = float(rng.uniform(*cfg.blur_sigma))
    jitter_rng = np.random.default_rng(int(rng.integers(0, 2**63 - 1)))
    applied = []
    if u_jit < cfg.jitter_p:
        x = color_jitter(x, jitter_rng, cfg)
        applied.append("jitter")
    if u_gray < cfg.grayscale_p:
        x = grayscale(x)
        applied.append("grayscale")
    if u_blur < cfg.blur_p:
        x = gaussian_blur(x, sigma)
        applied.append("blur")
    return x.clamp(0.0, 1.0), applied
