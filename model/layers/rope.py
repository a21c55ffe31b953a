"""2-D rotary position embedding (the DA3 / VGGT ``RotaryPositionEmbedding2D``).

Per attention head, the head dimension D is split in two halves: the first D/2 channels are
rotated by the row coordinate y, the last D/2 by the column coordinate x.  Each half uses the
rotate-half convention (not interleaved) with D/4 frequencies ``inv_freq_k = freq^(-2k/(D/2))``
(``freq`` = 100), the angle table duplicated to D/2 entries:
``rope(x) = x * cos + rotate_half(x) * sin`` with ``rotate_half((a, b)) = (-b, a)``.

Unlike the upstream class:

- the angles are computed directly from the positions (``pos * inv_freq``) instead of a table
  lookup up to ``positions.max()``: for integer positions the product is the same single fp32
  multiply, so the result is bit-identical, and it needs no data-dependent size (which keeps the
  module ONNX-exportable);
- both halves are rotated in one pass: with the quarters of D written (q0, q1 | q2, q3), the
  rotated tokens are (-q1, q0 | -q3, q2) = swap(x) * sign, so the sign goes into the sin table
  (``sin_signed``) and the swap is one reversed slice.  ``(-b)·s`` and ``b·(-s)`` are the same
  IEEE product, so this is bit-identical to the per-half formula, and the exported graphs are
  smaller (the tiny motion head: 785 nodes instead of 965; the heads run in ONNX Runtime, where a
  node's dispatch costs about as much as a small kernel).  :meth:`table` is computed once per
  positions and shared by the queries and keys that use them.
"""

from __future__ import annotations

import torch
from torch import nn


class RotaryPositionEmbedding2D(nn.Module):
    """2-D RoPE applied to queries or keys.

    ``forward(tokens (B, heads, N, D), positions (B, N, 2) integer (y, x)) -> (B, heads, N, D)``,
    the same as ``rotate(tokens, table(positions, D, tokens.dtype))``.  D must be a multiple of 4.
    The angles are computed in fp32 and cast to ``tokens.dtype`` before cos/sin (as upstream).
    """

    def __init__(self, frequency: float = 100.0) -> None:
        super().__init__()
        self.frequency = float(frequency)

    def table(
        self, positions: torch.Tensor, head_dim: int, dtype: torch.dtype = torch.float32
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """``(cos, sin_signed)``, each (B, 1, N, head_dim), for ``positions (B, N, 2)``."""
        d = head_dim // 2  # channels per axis
        exponents = torch.arange(0, d, 2, device=positions.device).float() / d
        inv_freq = 1.0 / (self.frequency**exponents)  # (D/4,)
        pos = positions.to(torch.float32)
        ay = pos[..., 0:1] * inv_freq  # (B, N, D/4)
        ax = pos[..., 1:2] * inv_freq
        angles = torch.cat((ay, ay, ax, ax), dim=-1).to(dtype)[:, None]  # (B, 1, N, D)
        quarter = torch.ones(d // 2, dtype=dtype, device=positions.device)
        sign = torch.cat((-quarter, quarter, -quarter, quarter))
        return angles.cos(), angles.sin() * sign

    @staticmethod
    def rotate(tokens: torch.Tensor, table: tuple[torch.Tensor, torch.Tensor]) -> torch.Tensor:
        """``tokens (B, heads, N, D)`` rotated by a :meth:`table` of their positions."""
        cos, sin_signed = table
        D = tokens.shape[-1]
        swapped = tokens.unflatten(-1, (2, 2, D // 4)).flip(-2).flatten(-3)  # (q1, q0, q3, q2)
        return tokens * cos + swapped * sin_signed

    def forward(self, tokens: torch.Tensor, positions: torch.Tensor) -> torch.Tensor:
        return self.rotate(tokens, self.table(positions, tokens.shape[-1], tokens.dtype))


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
