"""2-D rotary position embedding (the DA3 / VGGT ``RotaryPositionEmbedding2D``).

Per attention head, the head dimension D is split in two halves: the first D/2 channels are
rotated by the row coordinate y, the last D/2 by the column coordinate x.  Each half uses the
rotate-half convention (not interleaved) with D/4 frequencies ``inv_freq_k = freq^(-2k/(D/2))``
(``freq`` = 100), the angle table duplicated to D/2 entries:
``rope(x) = x * cos + rotate_half(x) * sin`` with ``rotate_half((a, b)) = (-b, a)``.

Unlike the upstream class, the angles are computed directly from the positions
(``pos * inv_freq``) instead of a table lookup up to ``positions.max()``: for integer positions the
product is the same single fp32 multiply, so the result is bit-identical, and it needs no
data-dependent size (which keeps the module ONNX-exportable).
"""

from __future__ import annotations

import torch
from torch import nn


class RotaryPositionEmbedding2D(nn.Module):
    """2-D RoPE applied to queries or keys.

    ``forward(tokens (B, heads, N, D), positions (B, N, 2) integer (y, x)) -> (B, heads, N, D)``.
    D must be a multiple of 4.  The angles are computed in fp32 and cast to ``tokens.dtype`` (as
    upstream).
    """

    def __init__(self, frequency: float = 100.0) -> None:
        super().__init__()
        self.frequency = float(frequency)

    @staticmethod
    def _rotate_half(x: torch.Tensor) -> torch.Tensor:
        half = x.shape[-1] // 2
        return torch.cat((-x[..., half:], x[..., :half]), dim=-1)

    def _rope_1d(self, x: torch.Tensor, pos: torch.Tensor) -> torch.Tensor:
        # x (B, heads, N, d); pos (B, N) -> angles (B, 1, N, d)
        d = x.shape[-1]
        exponents = torch.arange(0, d, 2, device=x.device).float() / d
        inv_freq = 1.0 / (self.frequency**exponents)
        angles = pos.to(torch.float32)[..., None] * inv_freq
        angles = torch.cat((angles, angles), dim=-1).to(x.dtype)[:, None]
        return x * angles.cos() + self._rotate_half(x) * angles.sin()

    def forward(self, tokens: torch.Tensor, positions: torch.Tensor) -> torch.Tensor:
        d = tokens.shape[-1] // 2
        y_part, x_part = tokens[..., :d], tokens[..., d:]
        return torch.cat(
            (self._rope_1d(y_part, positions[..., 0]), self._rope_1d(x_part, positions[..., 1])),
            dim=-1,
        )


class PositionGetter:
    """Integer (y, x) patch coordinates in row-major order (y outer, x inner).

    ``PositionGetter()(batch, h, w, device) -> (batch, h*w, 2)`` long.  Callers add offsets (DA3
    uses y+1, x+1 for patches and (0, 0) for special tokens).
    """

    def __call__(self, batch: int, h: int, w: int, device: torch.device | str | None = None) -> torch.Tensor:
        ys = torch.arange(h, device=device)
        xs = torch.arange(w, device=device)
        grid = torch.stack(torch.meshgrid(ys, xs, indexing="ij"), dim=-1).reshape(1, h * w, 2)
        return grid.expand(batch, h * w, 2).contiguous()
