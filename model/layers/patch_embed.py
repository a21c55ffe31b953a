"""Patch embedding: a patch x patch conv with stride patch (DINOv2 ``PatchEmbed``, identity norm)."""

from __future__ import annotations

import torch
from torch import nn


class PatchEmbed(nn.Module):
    """``forward(x (B, 3, H, W)) -> (B, h*w, C)`` tokens row-major, h = H/patch, w = W/patch.

    H and W must be multiples of ``patch_size`` (checked: a silent crop would misalign the
    geometry outputs with the input pixels).
    """

    def __init__(self, patch_size: int = 14, in_chans: int = 3, embed_dim: int = 384) -> None:
        super().__init__()
        self.patch_size = patch_size
        self.proj = nn.Conv2d(in_chans, embed_dim, kernel_size=patch_size, stride=patch_size)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        H, W = x.shape[-2:]
        p = self.patch_size
        if H % p or W % p:
            raise ValueError(f"image size {H}x{W} is not a multiple of the patch size {p}")
        return self.proj(x).flatten(2).transpose(1, 2)
